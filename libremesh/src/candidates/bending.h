// The two halves of min_bending_cubic, so that candidate generation can test a curve against the boundary before paying for its energy (paper Section 5).
#pragma once

#include "remesh/candidates/candidates.h"

namespace remesh::candidates_detail {

/// A minimum of the bending energy before its acceptance tests: the curve (lambda, mu, the cubic; no energy yet)
/// and the same cubic in the frame normalized to unit chord length, where the tests are made.
struct BendingMinimum {
    CandidateCurve curve;
    Bezier2 unit;
};

/// The minimization of min_bending_cubic; false where no admissible start exists.
bool minimize_bending(const Vec2& c_a, const Vec2& q_a, const Vec2& c_b, const Vec2& q_b, BendingMinimum& out,
                      const CandidateOptions& options);

/// The acceptance of min_bending_cubic: no self-intersection, no loop, a finite energy (which it sets).
bool accept_bending(BendingMinimum& minimum, const CandidateOptions& options);

} // namespace remesh::candidates_detail
