// All-quad output: every face split into quads at its centre and edge midpoints, new points snapped to the input surface and its sharp edges, then a relaxation on the surface that keeps every quad convex (beyond the paper; its Section 7 ends at a quad-dominant mesh).
#pragma once

#include "remesh/core/mesh.h"

#include <functional>

namespace remesh {

/// Where points of the all-quad mesh belong: the closest point of the input surface, and the closest point of its
/// sharp edges (the input's feature lines). Both must be safe to call from several threads.
struct SurfaceSnap {
    std::function<Vec3(const Vec3&)> onto_surface; ///< the closest point of the surface (empty: points stay put)
    std::function<Vec3(const Vec3&)> onto_feature; ///< the closest point of the sharp edges (empty: as onto_surface)
};

struct QuadSplitOptions {
    const SurfaceSnap* snap = nullptr; ///< if given, every point (the mesh's own, face centres, edge midpoints, relaxed
                                       ///< ones) is put on the surface, and points on feature edges on the features
    double max_feature_snap = 0.5;     ///< a midpoint of a feature edge moves to the features only when its closest
                                       ///< feature point lies within this times the edge's length (else: the surface)
    bool move_old_points = false;      ///< the relaxation moves the mesh's own points too (false: only the new ones)
    int relax_rounds = 10;             ///< rounds of the relaxation after the split (0 = none)
    double good_scaled_jacobian = 0.5; ///< relaxation: a move is kept when no quad around the point falls below this
                                       ///< or below its scaled Jacobian before the move
};

struct QuadSplitResult {
    int dissolved = 0;        ///< points of two edges removed from their two faces before the split
    int faces_split = 0;      ///< faces of the mesh before the split (each gives as many quads as it has sides)
    int odd_centres = 0;      ///< centres of faces of other than 4 sides: the split's irregular vertices
    int moves = 0;            ///< relaxation moves kept
    int non_convex_quads = 0; ///< quads left not convex or nearly degenerate (scaled Jacobian <= 1e-3) after the relaxation
};

/// Splits every face of n sides into n quads (its centre joined to the midpoints of its sides, as a Catmull-Clark
/// step does), then relaxes the points on the surface. A point of two edges inside the mesh is dissolved from its
/// two faces first (a triangle among them goes), since its two quads would share two sides. A midpoint of a feature
/// edge (PolygonMesh::feature_edges) goes onto the features and both halves are feature edges. In the relaxation
/// only points with a quad below good_scaled_jacobian around them move: the new points first, the mesh's own too
/// where a quad stays not convex; points of two feature edges along the features, and points of features off them
/// a little only to mend a quad that is not convex; points on the mesh boundary stay. Each goes to the candidate
/// that improves the worst quad around it most (scaled Jacobian in VERDICT's sense, the corners signed by the quad's
/// centre normal), so no quad gets worse than it was made. face_region follows the faces; normals are dropped.
/// Throws InvalidInput for a face of fewer than three vertices or an index out of range.
QuadSplitResult split_into_quads(PolygonMesh& mesh, const QuadSplitOptions& options = {});

/// The relaxation alone, on a mesh of quads (other faces are left as they are and count as fixed corners):
/// `rounds` sweeps, the rules of split_into_quads; points of index below first_movable stay. Returns the moves kept.
int relax_quads_on_surface(PolygonMesh& mesh, const QuadSplitOptions& options, int rounds, int first_movable = 0);

/// VERDICT's scaled Jacobian of the quad a b c d: the smallest sine of its corner angles, each signed by the
/// normal of the quad's centre (<= 0: inverted or not convex); 0 for a quad with a side of zero length.
double quad_scaled_jacobian(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

} // namespace remesh
