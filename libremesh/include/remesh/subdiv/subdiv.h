// Catmull-Clark refinement of a quad-dominant control cage with OpenSubdiv, sharp features as creases (the paper's purpose, Section 1).
#pragma once

#include "remesh/core/mesh.h"
#include "remesh/core/progress.h"

#include <string>
#include <vector>

namespace remesh {

/// How the feature edges and the boundary of a cage shape the Catmull-Clark surface.
struct CreaseOptions {
    bool creases = true;               ///< PolygonMesh::feature_edges become infinitely sharp creases
    bool corners_at_crease_ends = true;///< vertices where 3 or more creases meet, or where a crease ends, become corners
    bool boundary_corners = true;      ///< boundary vertices of valence 2 are corners (else only boundary edges are sharp)
};

struct SubdivOptions {
    int levels = 2;                ///< K: uniform refinement levels, in [0, 10]
    bool limit = false;            ///< place the vertices of level K on the exact limit surface, with limit normals
    CreaseOptions sharp;           ///< creases, corners and boundary rule
    ProgressCallback progress;     ///< called with stage "subdivision"
};

struct SubdivResult {
    /// The refined mesh: quads at level K >= 1 (an n-gon of the cage becomes n quads), the cage itself at
    /// K = 0. Orientation follows the cage. `normals` holds unit limit normals when `limit` was set;
    /// `feature_edges` are the refined edges of the creased cage edges; `face_region` is copied from the cage's parent face.
    PolygonMesh mesh;
    std::vector<int> parent_face;      ///< per refined face, the cage face it lies in
    int crease_edges = 0;              ///< cage edges tagged as creases
    int corner_vertices = 0;           ///< cage vertices tagged as corners
    std::vector<std::string> warnings; ///< warnings OpenSubdiv reported (none for a valid cage)
};

/// Uniform Catmull-Clark refinement of `cage` to level K. The cage is validated first: throws
/// InvalidInput for an empty cage, non-finite coordinates, an index out of range, a face with fewer than
/// 3 vertices, an unused vertex or a feature edge that is no cage edge, and TopologyError for a repeated
/// vertex in a face, a non-manifold edge or vertex, or inconsistent orientation (each naming the first
/// offending element). `limit` with K = 0 needs an all-quad cage (InvalidInput otherwise).
SubdivResult subdivide(const PolygonMesh& cage, const SubdivOptions& options = {});

/// The validation subdivide() and fit_cage() run on a cage: returns normally or throws as described above.
void validate_cage(const PolygonMesh& cage);

} // namespace remesh
