// Repair of real input meshes before remeshing (soups, non-manifold edges and vertices, non-orientable sheets, holes, specks), on CGAL's Polygon Mesh Processing; the paper assumes a clean manifold input (Section 2).
#pragma once

#include "remesh/core/mesh.h"
#include "remesh/core/progress.h"

#include <string>
#include <vector>

namespace remesh {

struct RepairOptions {
    bool strict = false;              ///< only weld coincident points, drop degenerate faces and unused vertices and orient
                                      ///< consistently; any other defect is refused with a TopologyError naming it
    double fill_holes = 0.05;         ///< holes whose boundary's bounding-box diagonal is below this fraction of the
                                      ///< mesh's diagonal are filled (triangulated, refined and faired); 0 = keep all holes
    double min_component_area = 1e-6; ///< components with less than this fraction of the total area are dropped
    bool stitch_borders = true;       ///< close cracks: boundary edges with coincident end points are joined
    ProgressCallback progress;        ///< stage name and fraction
};

struct RepairResult {
    PolygonMesh mesh;                  ///< an oriented manifold triangle mesh (boundary and several components allowed)
    int duplicate_vertices_merged = 0; ///< points at exactly the position of an earlier one, welded
    int degenerate_faces_removed = 0;  ///< zero area, repeated or missing vertices
    int slits_zipped = 0;              ///< slits left by removed zero-area triangles, closed
    int unreferenced_vertices_removed = 0;
    int duplicate_faces_removed = 0;   ///< faces on the same vertices as another face
    int orientation_flips = 0;         ///< faces whose vertex order was reversed
    int points_duplicated = 0;         ///< copies made to cut non-manifold edges and vertices and non-orientable seams
    int border_edges_stitched = 0;     ///< pairs of coincident boundary edges joined
    int components_removed = 0;        ///< components of negligible area dropped
    double removed_area = 0.0;         ///< their total area
    int holes_filled = 0;              ///< holes closed (fill_holes)
    int hole_faces_added = 0;          ///< triangles added in them
    int holes_kept = 0;                ///< holes larger than fill_holes, kept as boundary
    int components = 0;                ///< sheets of the repaired mesh (no vertex is shared between two of them)
    std::vector<std::string> messages; ///< one line per kind of repair that was made

    /// Whether anything beyond welding, degenerate-face and unused-vertex removal was changed.
    bool changed_surface() const;
};

/// Repairs a polygon mesh as read from a file into an oriented manifold triangle mesh, in this order:
/// 1. welds points at exactly the same position, drops degenerate faces (closing the slits they leave) and unused
///    vertices (io::repair's first steps);
/// 2. fan-triangulates polygons, removes duplicate faces (CGAL repair_polygon_soup);
/// 3. orients the soup (CGAL orient_polygon_soup): points are duplicated along non-manifold edges and vertices and
///    along a seam of a non-orientable surface, so sheets that touched are separate afterwards;
/// 4. duplicates remaining non-manifold vertices, stitches coincident boundary edges (cracks), drops components of
///    negligible area and fills holes below `fill_holes` of the diagonal;
/// 5. turns every closed component outward (positive enclosed volume).
/// With `strict`, only step 1 and consistent orientation are made, as io::repair does, and anything else (a
/// non-manifold edge or vertex, a non-orientable surface) throws TopologyError naming the first offending element.
/// Throws InvalidInput for an empty mesh, indices out of range or a used vertex with non-finite coordinates.
/// Feature edges, normals and region labels of the input are not kept.
RepairResult repair_mesh(const PolygonMesh& input, const RepairOptions& options = {});

} // namespace remesh
