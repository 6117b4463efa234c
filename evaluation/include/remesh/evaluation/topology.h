// Combinatorial statistics of a polygon mesh: the Table 1 columns of the paper (regularity, max valences) and mesh sanity counts.
#pragma once

#include "remesh/core/mesh.h"

#include <cstddef>
#include <map>
#include <vector>

namespace remesh::eval {

/// Counts of a polygon mesh. Only referenced vertices count; the valence of a vertex is its number of
/// distinct incident edges; an edge is an unordered pair of consecutive face vertices.
struct TopologyStats {
    std::size_t faces = 0;
    std::size_t vertices = 0;              ///< referenced vertices (Table 1 "output V")
    std::size_t unreferenced_vertices = 0; ///< points no face uses (not counted anywhere else)
    std::size_t edges = 0;
    std::size_t boundary_edges = 0;        ///< edges with exactly one incident face
    std::size_t non_manifold_edges = 0;    ///< edges with three or more incident faces
    std::size_t components = 0;            ///< connected components (through shared edges)
    long euler_characteristic = 0;         ///< V - E + F

    double regular_faces_percent = 0.0;    ///< Table 1 "regularity F%": faces with 4 vertices
    double regular_vertices_percent = 0.0; ///< Table 1 "regularity V%": vertices of valence 4
    /// Boundary-aware regularity: interior vertices of valence 4, boundary vertices of valence 3, and boundary
    /// corners (valence 2, incident face angles summing to at most 135 degrees) count as regular.
    double boundary_regular_vertices_percent = 0.0;
    int max_face_valence = 0;              ///< Table 1 "max val. F": vertices per face, T-joints included
    int max_vertex_valence = 0;            ///< Table 1 "max val. V"

    std::map<int, std::size_t> face_sizes;      ///< vertices per face -> number of faces
    std::map<int, std::size_t> vertex_valences; ///< valence -> number of referenced vertices

    std::vector<int> vertex_valence;         ///< per point; 0 for unreferenced points
    std::vector<bool> vertex_on_boundary;    ///< per point: touches a boundary edge
    std::vector<bool> vertex_regular;        ///< per point: regular in the boundary-aware sense
};

/// The statistics of a mesh whose indices are valid (throws InvalidInput otherwise).
TopologyStats topology_stats(const PolygonMesh& mesh);

/// Bounding-box diagonal of the points that faces reference (unreferenced points are ignored).
double referenced_diagonal(const PolygonMesh& mesh);

/// Throws InvalidInput if the mesh is empty, has non-finite coordinates, an index out of range or a face
/// with fewer than three vertices; `what` names the mesh in the message.
void check_polygon_mesh(const PolygonMesh& mesh, const char* what);

} // namespace remesh::eval
