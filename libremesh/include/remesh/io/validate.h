// Validation and repair of input meshes: says what is wrong instead of crashing or producing garbage.
#pragma once

#include "remesh/core/mesh.h"

#include <string>
#include <vector>

namespace remesh::io {

/// Everything found wrong (or notable) in a polygon mesh, with the first offending element of each kind.
struct MeshDiagnosis {
    int vertices = 0, faces = 0;
    int non_manifold_edges = 0, non_manifold_vertices = 0;
    int inconsistent_orientation_edges = 0;
    int boundary_edges = 0, boundary_loops = 0;
    int components = 0;
    int duplicate_vertices = 0;     ///< vertices at exactly the position of an earlier vertex
    int unreferenced_vertices = 0;
    int degenerate_faces = 0;       ///< zero area, repeated vertex, or fewer than 3 vertices
    int non_finite_coordinates = 0; ///< vertices with a NaN or infinite coordinate
    int out_of_range_indices = 0;
    int genus = -1;                 ///< of a closed orientable manifold single component; -1 where undefined
    int euler_characteristic = 0;
    bool orientable = true;
    std::vector<std::string> messages; ///< one human-readable line per problem, naming the first offending element

    bool is_clean_manifold() const; ///< no problem at all (boundary and several components allowed)
};

MeshDiagnosis validate(const PolygonMesh& mesh);

struct RepairReport {
    int duplicate_vertices_merged = 0;
    int unreferenced_vertices_removed = 0;
    int degenerate_faces_removed = 0;
    int orientation_flips = 0;
    std::vector<std::string> messages;
    bool changed() const;
};

/// Repairs what can be repaired without changing the surface: merges duplicate vertices, removes
/// unreferenced vertices and degenerate faces, makes orientation consistent where the surface is orientable.
/// Throws TopologyError (with counts and the first offending element) if the result is still non-manifold.
RepairReport repair(PolygonMesh& mesh);

} // namespace remesh::io
