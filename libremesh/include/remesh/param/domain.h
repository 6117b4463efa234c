// A region's parameter domain as seen by curve generation and selection: constraint points with angles and tangents (paper Sections 4 and 5).
#pragma once

#include "remesh/boundary/constraints.h"
#include "remesh/core/progress.h"
#include "remesh/param/lscm.h"

#include <numbers>
#include <span>
#include <vector>

namespace remesh {

/// A constraint point on a region's boundary, in the region's parameter domain.
struct BoundaryPoint {
    Vec2 uv = Vec2::Zero();     ///< tilde c_i: the 2D pre-image cubic evaluated at the 3D sample's parameter
    int sample = -1;            ///< global constraint point id (Constraints::points); -1 in synthetic domains
    double alpha = 0.0;         ///< internal angle at the point between its loop neighbours, measured inside the region (radians, (0, 2pi))
    std::vector<Vec2> tangents; ///< unit directions into the region at which curves may leave: none (alpha < psi), one, or two (concave)
};

/// A closed loop of constraint points, with the region on the left: counter-clockwise for the outer loop,
/// clockwise for holes. Consecutive points are joined by a straight boundary edge of the output mesh.
struct DomainLoop {
    std::vector<BoundaryPoint> points;

    /// One boundary curve of the loop, in loop order (empty in synthetic domains).
    struct Curve {
        int arc = -1;           ///< index into SegmentationGraph::arcs
        bool reversed = false;  ///< the loop walks the arc against Arc::vertices
        Bezier2 curve;          ///< tilde C in the arc's own direction (u = t / s_m, as ArcConstraint::curve)
        int first_point = 0;    ///< index in `points` of the curve's first point in loop order
    };
    std::vector<Curve> curves;
};

struct RegionDomain {
    int region = -1;
    std::vector<DomainLoop> loops; ///< loops[0] outer, others holes
};

struct DomainOptions {
    double psi = 100.0 * std::numbers::pi / 180.0;       ///< psi: a point takes curves only if alpha > psi
    double concave_alpha = 240.0 * std::numbers::pi / 180.0; ///< alpha above which a point gets two trisecting tangents
};

struct ParamOptions {
    LscmOptions lscm;
    DomainOptions domain;
    int threads = 0;          ///< worker threads over regions; 0 = hardware concurrency (results do not depend on it)
    ProgressCallback progress; ///< called with stage "parametrization"
    std::span<const RegionParam> reuse; ///< maps of an earlier run on the same mesh: a region with exactly the faces of one
                                        ///< of them takes that map instead of solving LSCM again (the result is the same)
};

struct ParamResult {
    std::vector<RegionParam> params;    ///< one per region
    std::vector<RegionDomain> domains;  ///< one per region
};

/// LSCM of every region, the 2D pre-image cubic of every arc in each adjacent region (equation 1 with the
/// 3D arc-length parameters), the constraint points, their angles and tangents.
ParamResult parametrize_regions(const TriMesh& mesh, const std::vector<int>& face_region, const SegmentationGraph& graph,
                                const Constraints& constraints, const ParamOptions& options = {});

/// Angle and tangents of every point of a domain from its loops alone (used by parametrize_regions, and by
/// tests on synthetic domains): alpha from the neighbours, one tangent along the inward normal of the
/// boundary (bisector of the two boundary edges), two trisecting tangents where alpha > concave_alpha.
void assign_tangents(RegionDomain& domain, const DomainOptions& options = {});

} // namespace remesh
