// Validation and repair of input meshes: says what is wrong instead of crashing or producing garbage.
#pragma once

#include "remesh/core/mesh.h"

#include <string>
#include <vector>

namespace remesh::io {

/// Everything found wrong (or notable) in a polygon mesh, with the first offending element of each kind.
///
/// All counts are computed on the raw indexed face list (no half-edge mesh is built). A face is *usable*
/// when its indices are in range and it has at least three distinct vertices; only usable faces take part
/// in the edge and vertex counts. These definitions reproduce every row of ../shared/data/MANIFEST.tsv:
/// - an edge is an unordered vertex pair that is a side of a usable face; a *boundary* edge has one face,
///   a *non-manifold* edge more than two, an *inconsistent orientation* edge exactly two faces that
///   traverse it in the same direction;
/// - a *non-manifold vertex* is one whose incident faces, joined whenever two of them share an edge at the
///   vertex (any edge, non-manifold ones included), fall into more than one fan (a pinch); a vertex that
///   is merely an end of a non-manifold edge is not counted again;
/// - *boundary loops* are the connected components of the graph of boundary edges;
/// - *components* are the classes of referenced vertices connected through faces (faces touching at a
///   single vertex are one component); unreferenced vertices are not components;
/// - *euler_characteristic* is V - E + F with V the referenced vertices and F the usable faces;
/// - *genus* is (2 - chi - boundary_loops) / 2 for one component that is orientable and manifold (no
///   non-manifold edge or vertex), with or without boundary; -1 (the manifest's "n/a") otherwise.
/// - *orientable* means the faces can be flipped so that every two-face edge is traversed in opposite
///   directions (found by 2-coloring the faces across two-face edges).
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
    int genus = -1;                 ///< of an orientable manifold single component (boundary allowed); -1 where undefined
    int euler_characteristic = 0;
    bool orientable = true;
    std::vector<std::string> messages; ///< one human-readable line per problem, naming the first offending element

    /// No problem at all (boundary and several components allowed): no non-manifold edge or vertex, no
    /// inconsistent edge, duplicate or unreferenced vertex, degenerate face, non-finite coordinate or
    /// out-of-range index, orientable and at least one face.
    bool is_clean_manifold() const;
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
