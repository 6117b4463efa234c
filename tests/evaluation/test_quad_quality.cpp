// Tests of the VERDICT quad metrics against values worked out by hand from VERDICT's definitions (tests/tools/vtk_cells.py compares them with VTK).
#include "remesh/core/math.h"
#include "remesh/evaluation/quad_quality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace remesh;
using namespace remesh::eval;

namespace {
constexpr double kDeg = 180.0 / remesh::kPi;
} // namespace

TEST(QuadQuality, UnitSquareIsIdeal)
{
    const QuadQuality q = quad_quality({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)});
    EXPECT_NEAR(q.scaled_jacobian, 1.0, 1e-12);
    EXPECT_NEAR(q.aspect_ratio, 1.0, 1e-12);
    EXPECT_NEAR(q.skew, 0.0, 1e-12);
    EXPECT_NEAR(q.taper, 0.0, 1e-12);
    EXPECT_NEAR(q.warpage, 1.0, 1e-12); // VERDICT: 1 for a planar quad
    EXPECT_NEAR(q.min_angle_deg, 90.0, 1e-9);
    EXPECT_NEAR(q.max_angle_deg, 90.0, 1e-9);
}

TEST(QuadQuality, RectangleTwoToOne)
{
    // Aspect ratio L_max * perimeter / (4 area) = 2 * 6 / (4 * 2) = 1.5; a rectangle is otherwise ideal.
    const QuadQuality q = quad_quality({Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(0, 1, 0)});
    EXPECT_NEAR(q.aspect_ratio, 1.5, 1e-12);
    EXPECT_NEAR(q.scaled_jacobian, 1.0, 1e-12);
    EXPECT_NEAR(q.skew, 0.0, 1e-12);
    EXPECT_NEAR(q.taper, 0.0, 1e-12);
}

TEST(QuadQuality, Rhombus45)
{
    // Unit sides, angles 45 and 135 degrees: scaled Jacobian sin 45, skew cos 45, aspect ratio
    // 1 * 4 / (4 sin 45) = sqrt 2, taper 0 (a parallelogram).
    const double c = std::cos(kPi / 4), s = std::sin(kPi / 4);
    const QuadQuality q = quad_quality({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1 + c, s, 0), Vec3(c, s, 0)});
    EXPECT_NEAR(q.scaled_jacobian, s, 1e-12);
    EXPECT_NEAR(q.skew, c, 1e-12);
    EXPECT_NEAR(q.aspect_ratio, std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(q.taper, 0.0, 1e-12);
    EXPECT_NEAR(q.min_angle_deg, 45.0, 1e-9);
    EXPECT_NEAR(q.max_angle_deg, 135.0, 1e-9);
}

TEST(QuadQuality, TrapezoidTaper)
{
    // X1 = (2,0) + (1,0) = (3,0), X2 = (-0.5,1) + (0.5,1) = (0,2), X12 = (-2,0) + (1,0) = (-1,0):
    // taper = 1 / min(3, 2) = 0.5, skew 0.
    const QuadQuality q = quad_quality({Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(1.5, 1, 0), Vec3(0.5, 1, 0)});
    EXPECT_NEAR(q.taper, 0.5, 1e-12);
    EXPECT_NEAR(q.skew, 0.0, 1e-12);
    // The base angles are atan(1 / 0.5) = 63.43 degrees, the top ones 180 minus that.
    EXPECT_NEAR(q.min_angle_deg, std::atan(2.0) * kDeg, 1e-9);
    EXPECT_NEAR(q.max_angle_deg, 180.0 - std::atan(2.0) * kDeg, 1e-9);
}

TEST(QuadQuality, DartIsNonConvex)
{
    // Reflex corner at P2: L1 = (-0.75, 0.25), L2 = (-0.25, 0.75), L1 x L2 = -0.5, |L1| |L2| = 0.625, so the
    // scaled Jacobian is -0.8; the angle acos(-0.6) at P2 is reflex, so the max angle is 360 minus it.
    const QuadQuality q = quad_quality({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.25, 0.25, 0), Vec3(0, 1, 0)});
    EXPECT_NEAR(q.scaled_jacobian, -0.8, 1e-12);
    EXPECT_NEAR(q.max_angle_deg, 360.0 - std::acos(-0.6) * kDeg, 1e-9);
    EXPECT_NEAR(q.min_angle_deg, std::atan(0.25 / 0.75) * kDeg, 1e-9);
}

TEST(QuadQuality, WarpageOfLiftedCorner)
{
    // Lifting P2 of the unit square by h: n0 . n2 = 1 / sqrt(1 + 2h^2), n1 . n3 = 1 / (1 + h^2), the smaller
    // one is the latter, so VERDICT's warpage min(n0 . n2, n1 . n3)^3 = (1 + h^2)^-3.
    for (double h : {0.1, 0.5, 1.0}) {
        const QuadQuality q = quad_quality({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, h), Vec3(0, 1, 0)});
        EXPECT_NEAR(q.warpage, std::pow(1.0 + h * h, -3.0), 1e-12) << "h = " << h;
    }
}

TEST(QuadQuality, BowtieIsFoldedOntoItself)
{
    // P0 (0,0) P1 (1,1) P2 (1,0) P3 (0,1): the corner normals N0 = L3 x L0 and N3 point up, N1 and N2 down, so
    // n0 . n2 = n1 . n3 = -1 and the warpage is -1. The principal axis X2 = (0,-1) + (0,1) vanishes: skew 0 and
    // taper VERDICT's maximum 1e30.
    const QuadQuality q = quad_quality({Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)});
    EXPECT_NEAR(q.warpage, -1.0, 1e-12);
    EXPECT_EQ(q.skew, 0.0);
    EXPECT_EQ(q.taper, 1e30);
}

TEST(QuadQuality, CollinearQuadGetsVerdictsBounds)
{
    // Zero area: aspect ratio and taper are capped at 1e30 (X2 = 0), warpage is 1e-30 (no corner normal),
    // the scaled Jacobian is 0 (every signed corner area is 0), the corners are 0 and 180 degrees.
    const QuadQuality q = quad_quality({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)});
    EXPECT_EQ(q.aspect_ratio, 1e30);
    EXPECT_EQ(q.taper, 1e30);
    EXPECT_EQ(q.warpage, 1e-30);
    EXPECT_EQ(q.scaled_jacobian, 0.0);
    EXPECT_EQ(q.skew, 0.0);
    EXPECT_NEAR(q.min_angle_deg, 0.0, 1e-9);
    EXPECT_NEAR(q.max_angle_deg, 180.0, 1e-9);
}

TEST(QuadQuality, CollapsedQuadIsRatedAsItsTriangle)
{
    // P2 == P3: the triangle (0,0) (1,0) (1,1), scaled Jacobian 2/sqrt(3) |e0 x e1| / max |ei| |ej| =
    // 2/sqrt(3) / sqrt(2), angles 45 and 90 degrees; the warpage has no normal at P3 (1e-30).
    const QuadQuality q = quad_quality({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(1, 1, 0)});
    EXPECT_NEAR(q.scaled_jacobian, 2.0 / std::sqrt(3.0) / std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(q.min_angle_deg, 45.0, 1e-9);
    EXPECT_NEAR(q.max_angle_deg, 90.0, 1e-9);
    EXPECT_EQ(q.warpage, 1e-30);
}

TEST(QuadQuality, InvariantUnderSimilarity)
{
    // Rotating, scaling and translating a quad leaves every metric unchanged.
    const std::array<Vec3, 4> p = {Vec3(0, 0, 0), Vec3(2, 0.2, 0), Vec3(1.7, 1.1, 0.3), Vec3(0.1, 0.9, -0.1)};
    const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    std::array<Vec3, 4> t;
    for (int i = 0; i < 4; ++i)
        t[i] = 13.0 * (r * p[i]) + Vec3(5, -4, 2);
    const QuadQuality a = quad_quality(p), b = quad_quality(t);
    EXPECT_NEAR(a.scaled_jacobian, b.scaled_jacobian, 1e-12);
    EXPECT_NEAR(a.aspect_ratio, b.aspect_ratio, 1e-12);
    EXPECT_NEAR(a.skew, b.skew, 1e-12);
    EXPECT_NEAR(a.taper, b.taper, 1e-12);
    EXPECT_NEAR(a.warpage, b.warpage, 1e-12);
    EXPECT_NEAR(a.min_angle_deg, b.min_angle_deg, 1e-9);
    EXPECT_NEAR(a.max_angle_deg, b.max_angle_deg, 1e-9);
}

TEST(QuadQuality, ZeroLengthSideIsDegenerate)
{
    // VERDICT: scaled Jacobian 0, and the angles it gives a quad with a zero-length side: min 360, max 0.
    const QuadQuality q = quad_quality({Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)});
    EXPECT_EQ(q.scaled_jacobian, 0.0);
    EXPECT_EQ(q.min_angle_deg, 360.0);
    EXPECT_EQ(q.max_angle_deg, 0.0);
}
