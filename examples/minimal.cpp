// The library in a few lines (the README's example): read a mesh, repair it, remesh it (paper Sections 3-7), measure the result, write it.
#include <remesh/remesh.h>

#include <iostream>
#include <string>

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::cerr << "usage: example_minimal INPUT OUTPUT\n";
        return 2;
    }
    try {
        const remesh::PolygonMesh input = remesh::read_mesh(argv[1]); // .obj .off .ply .stl .msh .vtk .inp

        remesh::RemeshOptions options;
        options.regions = 30;  // S, the number of VSA regions (0: chosen from the surface)
        options.delta = 0.05;  // boundary sample spacing: 5% of the bounding-box diagonal
        // Repairs the mesh as read (options.repair; strict: refuse instead), triangulates it and remeshes it.
        const remesh::RemeshResult result = remesh::remesh(input, options);
        for (const std::string& line : result.repair.messages)
            std::cerr << "repaired: " << line << "\n";
        remesh::write_mesh(result.mesh, argv[2]); // .obj .off .ply .glb .gltf .msh .vtk

        const remesh::eval::Report report = remesh::eval::evaluate(result.mesh, &input);
        std::cout << report.topology.faces << " faces, " << report.topology.regular_faces_percent
                  << "% quads, Hausdorff distance " << report.distances->percent(report.distances->hausdorff)
                  << "% of the diagonal\n";
    } catch (const remesh::Error& e) { // every error of the library: IoError, InvalidInput, ...
        std::cerr << e.what() << "\n";
        return 1;
    }
    return 0;
}
