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
/// in the edge and vertex counts. These definitions reproduce every row of data/MANIFEST.tsv:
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
    int orientation_flips = 0; ///< faces whose vertex order was reversed
    int slits_zipped = 0;      ///< slits left by removed zero-area triangles, closed by splitting the face across
    std::vector<std::string> messages;
    bool changed() const;
};

/// Repairs what can be repaired without changing the surface, in this order:
/// 1. merges vertices at exactly the same (finite) position into the first of them;
/// 2. drops a vertex repeated right after itself in a face, then removes faces that are still degenerate
///    (fewer than three distinct vertices, an index out of range, or exactly zero area); where a removed
///    zero-area triangle (a, m, b) leaves a slit (its neighbours use a -> m -> b on one side and b -> a on
///    the other), the face across is split at m, so the surface stays closed;
/// 3. removes unreferenced vertices (renumbering faces, normals and feature edges; face_region follows
///    the faces that are kept);
/// 4. orients faces consistently: faces connected across two-face edges are flipped together so that each
///    such edge is traversed both ways; a patch without boundary or non-manifold edges is turned so that
///    its enclosed volume is positive (outward), an open patch keeps the orientation of most of its faces.
/// Throws InvalidInput if a vertex used by a face has a non-finite coordinate, and TopologyError (with
/// counts and the first offending element) if the surface is not orientable or still non-manifold
/// afterwards. On a throw the mesh is left unchanged.
RepairReport repair(PolygonMesh& mesh);

/// Steps 1 to 3 of repair() alone (welding, degenerate faces and their slits, unused vertices), which leave the
/// surface as it is; throws InvalidInput if a vertex used by a face has a non-finite coordinate (the mesh is then
/// left partly cleaned: clean works in place). Topology is not checked: the repair stage (remesh/repair/repair.h)
/// takes it from here.
RepairReport clean(PolygonMesh& mesh);

} // namespace remesh::io
