// VERDICT quadrilateral metrics (scaled Jacobian, aspect ratio, skew, taper, warpage, min/max angle), implemented from their definitions.
//
// Notation of the Verdict manual (Stimpson, Ernst, Knupp, Pebay, Thompson 2007): corners P0..P3, sides
// L0 = P1 - P0, L1 = P2 - P1, L2 = P3 - P2, L3 = P0 - P3; principal axes X1 = (P1 - P0) + (P2 - P3),
// X2 = (P2 - P1) + (P3 - P0); cross derivative X12 = (P0 - P1) + (P2 - P3); corner normals
// N0 = L3 x L0, N1 = L0 x L1, N2 = L1 x L2, N3 = L2 x L3 (unit: n_k); center unit normal nc = X1 x X2 / |X1 x X2|;
// signed corner areas alpha_k = nc . N_k.
#include "remesh/evaluation/quad_quality.h"
#include "remesh/core/math.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace remesh::eval {

namespace {


struct QuadFrame {
    std::array<Vec3, 4> side;    // L0..L3
    std::array<double, 4> len;   // |L_k|
    Vec3 x1, x2, x12;            // principal axes and cross derivative
    std::array<Vec3, 4> normal;  // N_k (not normalized)
    std::array<double, 4> alpha; // signed corner areas
};

QuadFrame make_frame(const std::array<Vec3, 4>& p)
{
    QuadFrame q;
    for (int k = 0; k < 4; ++k) {
        q.side[k] = p[(k + 1) % 4] - p[k];
        q.len[k] = q.side[k].norm();
    }
    q.x1 = (p[1] - p[0]) + (p[2] - p[3]);
    q.x2 = (p[2] - p[1]) + (p[3] - p[0]);
    q.x12 = (p[0] - p[1]) + (p[2] - p[3]);
    const Vec3 nc = q.x1.cross(q.x2).normalized(); // zero vector when the axes are parallel
    for (int k = 0; k < 4; ++k) {
        q.normal[k] = q.side[(k + 3) % 4].cross(q.side[k]);
        q.alpha[k] = nc.dot(q.normal[k]);
    }
    return q;
}

/// Scaled Jacobian: min_k alpha_k / (|L_{k-1}| |L_k|), the sine of each corner angle signed by the center
/// normal; 1 for a rectangle, sin(theta) for a rhombus of angle theta, <= 0 for inverted or non-convex quads.
double scaled_jacobian(const QuadFrame& q)
{
    double sj = kInf;
    for (int k = 0; k < 4; ++k) {
        const double l = q.len[(k + 3) % 4] * q.len[k];
        if (l <= 0.0)
            return 0.0; // Verdict: a zero-length side gives 0
        sj = std::min(sj, q.alpha[k] / l);
    }
    return sj;
}

/// Aspect ratio: L_max (|L0| + |L1| + |L2| + |L3|) / (2 (|L0 x L1| + |L2 x L3|)), i.e. L_max * perimeter /
/// (4 area) for a planar convex quad; 1 for a square, 1.5 for a 2:1 rectangle.
double aspect_ratio(const QuadFrame& q)
{
    const double lmax = *std::max_element(q.len.begin(), q.len.end());
    const double perimeter = q.len[0] + q.len[1] + q.len[2] + q.len[3];
    const double denom = q.side[0].cross(q.side[1]).norm() + q.side[2].cross(q.side[3]).norm();
    return denom > 0.0 ? 0.5 * lmax * perimeter / denom : kInf;
}

/// Skew: |x1 . x2| for the unit principal axes; 0 for a rectangle, |cos theta| for a rhombus of angle theta.
double skew(const QuadFrame& q)
{
    const double a = q.x1.norm(), b = q.x2.norm();
    return (a > 0.0 && b > 0.0) ? std::abs(q.x1.dot(q.x2)) / (a * b) : 0.0;
}

/// Taper: |X12| / min(|X1|, |X2|); 0 for a parallelogram.
double taper(const QuadFrame& q)
{
    const double m = std::min(q.x1.norm(), q.x2.norm());
    return m > 0.0 ? q.x12.norm() / m : kInf;
}

/// Warpage: 1 - min(n0 . n2, n1 . n3)^3 as the Verdict manual defines it; 0 for a planar convex quad.
/// (VTK's vtkMeshQuality returns min(n0 . n2, n1 . n3)^3 itself, i.e. 1 minus this value.)
double warpage(const QuadFrame& q)
{
    std::array<Vec3, 4> n;
    for (int k = 0; k < 4; ++k) {
        const double l = q.normal[k].norm();
        if (l <= 0.0)
            return 2.0;
        n[k] = q.normal[k] / l;
    }
    const double m = std::min(n[0].dot(n[2]), n[1].dot(n[3]));
    return 1.0 - m * m * m;
}

/// Min and max angle: the corner angles acos(-L_{k-1} . L_k / (|L_{k-1}| |L_k|)) in degrees; when any signed
/// corner area is negative (a reflex corner), the maximum becomes 360 degrees minus it, as in Verdict.
void angles(const QuadFrame& q, double& min_deg, double& max_deg)
{
    min_deg = 360.0;
    max_deg = 0.0;
    for (int k = 0; k < 4; ++k) {
        const Vec3& a = q.side[(k + 3) % 4];
        const Vec3& b = q.side[k];
        const double l = q.len[(k + 3) % 4] * q.len[k];
        if (l <= 0.0) {
            min_deg = 0.0, max_deg = 180.0;
            return;
        }
        const double angle = std::acos(std::clamp(-a.dot(b) / l, -1.0, 1.0)) * kDegPerRad;
        min_deg = std::min(min_deg, angle);
        max_deg = std::max(max_deg, angle);
    }
    if (std::any_of(q.alpha.begin(), q.alpha.end(), [](double a) { return a < 0.0; }))
        max_deg = 360.0 - max_deg;
}

} // namespace

QuadQuality quad_quality(const std::array<Vec3, 4>& corners)
{
    const QuadFrame q = make_frame(corners);
    QuadQuality r;
    r.scaled_jacobian = scaled_jacobian(q);
    r.aspect_ratio = aspect_ratio(q);
    r.skew = skew(q);
    r.taper = taper(q);
    r.warpage = warpage(q);
    angles(q, r.min_angle_deg, r.max_angle_deg);
    return r;
}

} // namespace remesh::eval
