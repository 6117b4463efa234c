// A program built against the installed remesh package: remeshes a mesh (paper Sections 3-7) and prints Table 1's columns of the result.
#include <remesh/remesh.h>

#include <iostream>

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::cerr << "usage: consumer INPUT OUTPUT\n";
        return 2;
    }
    try {
        const remesh::PolygonMesh input = remesh::read_mesh(argv[1]);
        remesh::RemeshOptions options;
        options.delta = 0.05;
        const remesh::RemeshResult result = remesh::remesh(input, options); // repairs, triangulates, remeshes
        remesh::write_mesh(result.mesh, argv[2]);
        const remesh::eval::TopologyStats t = remesh::eval::evaluate(result.mesh, nullptr).topology;
        std::cout << "consumer: " << t.faces << " faces, " << t.vertices << " vertices, regular faces "
                  << t.regular_faces_percent << "%, regular vertices " << t.regular_vertices_percent << "%\n";
    } catch (const remesh::Error& e) {
        std::cerr << "consumer: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
