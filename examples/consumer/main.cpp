// A program built against the installed remesh package: remeshes a mesh (paper Sections 3-7) and prints Table 1's columns of the result.
#include "remesh/compose/pipeline.h"
#include "remesh/core/errors.h"
#include "remesh/evaluation/report.h"
#include "remesh/io/io.h"
#include "remesh/io/validate.h"

#include <iostream>

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::cerr << "usage: consumer INPUT OUTPUT\n";
        return 2;
    }
    try {
        remesh::PolygonMesh input = remesh::io::read_mesh(argv[1]);
        remesh::io::repair(input);
        remesh::RemeshOptions options;
        options.regions = 30;
        options.delta = 0.05;
        const remesh::RemeshResult result = remesh::remesh(remesh::build_trimesh(input), options);
        remesh::io::write_mesh(result.mesh, argv[2]);
        const remesh::eval::TopologyStats t = remesh::eval::evaluate(result.mesh, nullptr).topology;
        std::cout << "consumer: " << t.faces << " faces, " << t.vertices << " vertices, regular faces "
                  << t.regular_faces_percent << "%, regular vertices " << t.regular_vertices_percent << "%\n";
    } catch (const remesh::Error& e) {
        std::cerr << "consumer: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
