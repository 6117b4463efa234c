// VERDICT quadrilateral metrics (scaled Jacobian, aspect ratio, skew, taper, warpage, min/max angle) as VERDICT and VTK's vtkMeshQuality compute them, degenerate quads included (evaluation of results; not a stage of the paper).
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

// VERDICT's bounds (verdict.h): a length or area below kVerdictMin counts as zero, an unbounded metric is
// capped at kVerdictMax.
constexpr double kVerdictMin = 1.0e-30;
constexpr double kVerdictMax = 1.0e+30;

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

/// VERDICT takes a quad whose last two corners coincide for the triangle P0 P1 P2 in its scaled Jacobian and
/// its angles.
bool collapsed(const std::array<Vec3, 4>& p) { return p[3] == p[2]; }

/// The triangle's scaled Jacobian as VERDICT defines it: 2/sqrt(3) |e0 x e1| over the largest product of two
/// side lengths; 1 for an equilateral triangle, 0 when a product vanishes.
double triangle_scaled_jacobian(const Vec3& a, const Vec3& b, const Vec3& c)
{
    const Vec3 e0 = b - a, e1 = c - a, e2 = c - b;
    const double l0 = e0.squaredNorm(), l1 = e1.squaredNorm(), l2 = e2.squaredNorm();
    const double product = std::max({l0 * l1, l1 * l2, l0 * l2});
    if (product < kVerdictMin)
        return 0.0;
    return 2.0 / std::sqrt(3.0) * e0.cross(e1).norm() / std::sqrt(product);
}

/// The triangle's smallest and largest corner angles in degrees; both 0 when a side has zero length (VERDICT).
void triangle_angles(const Vec3& a, const Vec3& b, const Vec3& c, double& min_deg, double& max_deg)
{
    const std::array<Vec3, 3> corner = {a, b, c};
    min_deg = 360.0, max_deg = 0.0;
    for (int k = 0; k < 3; ++k) {
        const Vec3 u = corner[(k + 1) % 3] - corner[k], v = corner[(k + 2) % 3] - corner[k];
        const double l = u.norm() * v.norm();
        if (!(l > 0.0)) {
            min_deg = max_deg = 0.0;
            return;
        }
        const double angle = std::acos(std::clamp(u.dot(v) / l, -1.0, 1.0)) * kDegPerRad;
        min_deg = std::min(min_deg, angle);
        max_deg = std::max(max_deg, angle);
    }
}

/// Scaled Jacobian: min_k alpha_k / (|L_{k-1}| |L_k|), the sine of each corner angle signed by the center
/// normal; 1 for a rectangle, sin(theta) for a rhombus of angle theta, <= 0 for inverted or non-convex quads;
/// 0 when a side is shorter than VERDICT's minimum.
double scaled_jacobian(const QuadFrame& q)
{
    for (int k = 0; k < 4; ++k)
        if (q.len[k] < kVerdictMin)
            return 0.0;
    double sj = kVerdictMax;
    for (int k = 0; k < 4; ++k)
        sj = std::min(sj, q.alpha[k] / (q.len[(k + 3) % 4] * q.len[k]));
    return sj;
}

/// Aspect ratio: L_max (|L0| + |L1| + |L2| + |L3|) / (2 (|L0 x L1| + |L2 x L3|)), i.e. L_max * perimeter /
/// (4 area) for a planar convex quad; 1 for a square, 1.5 for a 2:1 rectangle; VERDICT's maximum at zero area.
double aspect_ratio(const QuadFrame& q)
{
    const double lmax = *std::max_element(q.len.begin(), q.len.end());
    const double perimeter = q.len[0] + q.len[1] + q.len[2] + q.len[3];
    const double denom = q.side[0].cross(q.side[1]).norm() + q.side[2].cross(q.side[3]).norm();
    return denom < kVerdictMin ? kVerdictMax : std::min(0.5 * lmax * perimeter / denom, kVerdictMax);
}

/// Skew: |x1 . x2| for the unit principal axes; 0 for a rectangle, |cos theta| for a rhombus of angle theta,
/// and 0 when an axis vanishes.
double skew(const QuadFrame& q)
{
    const double a = q.x1.norm(), b = q.x2.norm();
    if (a < kVerdictMin || b < kVerdictMin)
        return 0.0;
    return std::abs((q.x1 / a).dot(q.x2 / b));
}

/// Taper: |X12| / min(|X1|, |X2|); 0 for a parallelogram, VERDICT's maximum when an axis vanishes.
double taper(const QuadFrame& q)
{
    const double m = std::min(q.x1.norm(), q.x2.norm());
    return m < kVerdictMin ? kVerdictMax : std::min(q.x12.norm() / m, kVerdictMax);
}

/// Warpage as VERDICT defines it (and VTK's vtkMeshQuality reports it): min(n0 . n2, n1 . n3)^3 over the unit
/// corner normals; 1 for a planar convex quad, smaller the more the quad is warped, -1 for a quad folded onto
/// itself; VERDICT's minimum (1e-30) when a corner normal vanishes.
double warpage(const QuadFrame& q)
{
    std::array<Vec3, 4> n;
    for (int k = 0; k < 4; ++k) {
        const double l = q.normal[k].norm();
        if (l < kVerdictMin)
            return kVerdictMin;
        n[k] = q.normal[k] / l;
    }
    return std::pow(std::min(n[0].dot(n[2]), n[1].dot(n[3])), 3.0);
}

/// Min and max angle: the corner angles acos(-L_{k-1} . L_k / (|L_{k-1}| |L_k|)) in degrees; when any signed
/// corner area is negative (a reflex corner), the maximum becomes 360 degrees minus it, as in VERDICT. A side
/// of zero length gives VERDICT's min 360 and max 0.
void angles(const QuadFrame& q, double& min_deg, double& max_deg)
{
    min_deg = 360.0;
    max_deg = 0.0;
    for (int k = 0; k < 4; ++k)
        if (q.len[k] <= kVerdictMin)
            return;
    for (int k = 0; k < 4; ++k) {
        const Vec3& a = q.side[(k + 3) % 4];
        const Vec3& b = q.side[k];
        const double l = q.len[(k + 3) % 4] * q.len[k];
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
    r.aspect_ratio = aspect_ratio(q);
    r.skew = skew(q);
    r.taper = taper(q);
    r.warpage = warpage(q);
    if (collapsed(corners)) {
        r.scaled_jacobian = triangle_scaled_jacobian(corners[0], corners[1], corners[2]);
        triangle_angles(corners[0], corners[1], corners[2], r.min_angle_deg, r.max_angle_deg);
    } else {
        r.scaled_jacobian = scaled_jacobian(q);
        angles(q, r.min_angle_deg, r.max_angle_deg);
    }
    return r;
}

} // namespace remesh::eval
