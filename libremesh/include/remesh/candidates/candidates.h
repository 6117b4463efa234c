// Candidate curves: minimum bending energy cubics between pairs of constraint points (paper Section 5).
#pragma once

#include "remesh/core/bezier.h"
#include "remesh/core/progress.h"
#include "remesh/param/domain.h"

#include <numbers>
#include <vector>

namespace remesh {

/// A place where a curve may leave the boundary: one tangent of one constraint point. A concave point
/// with two tangents gives two ports at the same position (Section 6.1 counts them as two points).
struct Port {
    int loop = -1;
    int point = -1;   ///< index in RegionDomain::loops[loop].points
    int tangent = -1; ///< index in BoundaryPoint::tangents
};

struct CandidateCurve {
    int port_a = -1, port_b = -1; ///< indices into CandidateSet::ports
    Bezier2 bezier;               ///< c_a, c_a + lambda q_a, c_b + mu q_b, c_b
    double lambda = 0.0, mu = 0.0;
    double bending_energy = 0.0;  ///< integral of curvature^2 over arc length
};

struct CandidateOptions {
    double max_tangent_scale = 4.0; ///< upper bound of lambda and mu, as a multiple of |c_a - c_b|
    double min_tangent_scale = 0.01; ///< lower bound of lambda and mu, as a multiple of |c_a - c_b| (the energy diverges at 0)
    double max_turning = 1.5 * std::numbers::pi; ///< a cubic whose tangent turns more than this in total (radians) is a loop: rejected
    bool parallel_pairs = false;    ///< minimize the pairs on the free workers too (the same result); pays off for a region
                                    ///< that takes most of the stage's time, costs a little for others
    ProgressCallback progress;      ///< called with stage "candidates"
};

struct CandidateSet {
    std::vector<Port> ports;
    std::vector<CandidateCurve> curves;
    int discarded_crossing = 0; ///< curves that crossed a boundary loop or left the domain
    int discarded_failed = 0;   ///< pairs for which no admissible cubic exists (e.g. tangents pointing apart)
};

/// The bending energy integral of curvature^2 ds of a 2D cubic (accurate quadrature).
double bending_energy(const Bezier2& curve);

/// The minimum bending energy cubic between two points with unit tangents q_a, q_b (pointing into the
/// curve), over lambda, mu >= 0 with the control polygon's end segments kept from intersecting.
/// Returns false where no admissible minimum exists.
bool min_bending_cubic(const Vec2& c_a, const Vec2& q_a, const Vec2& c_b, const Vec2& q_b, CandidateCurve& out,
                       const CandidateOptions& options = {});

/// All candidate curves of a region: every pair of ports of different points, minus the curves that
/// cross a boundary loop (holes included) or leave the domain.
CandidateSet compute_candidates(const RegionDomain& domain, const CandidateOptions& options = {});

} // namespace remesh
