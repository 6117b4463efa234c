// Tests of the Section 6 element energies against values computed by hand from equation (2).
#include "remesh/core/element_energy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace remesh;

namespace {
constexpr double kPi = std::numbers::pi;

std::vector<Vec2> regular_polygon(int n, double r = 1.0)
{
    std::vector<Vec2> p;
    for (int i = 0; i < n; ++i)
        p.emplace_back(r * std::cos(2 * kPi * i / n), r * std::sin(2 * kPi * i / n));
    return p;
}
} // namespace

TEST(ElementEnergy, SquareIsZero)
{
    const std::vector<Vec2> sq = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    EXPECT_NEAR(element_energy(std::span<const Vec2>(sq)).energy, 0.0, 1e-12);
}

TEST(ElementEnergy, RectangleTwoToOne)
{
    // E_rhombus = (2 - 1)(2 - 1/2)(2 - 1)(2 - 1/2) = 2.25, E_rect = 1, angles exact: E_q = 1.25.
    const std::vector<Vec2> r = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
    EXPECT_NEAR(element_energy(std::span<const Vec2>(r)).energy, 1.25, 1e-12);
}

TEST(ElementEnergy, Rhombus45IsPi)
{
    // Angles pi/4, 3pi/4: E_perp = pi, E_par = 0, equal sides: E_q = (1 + pi) - 1 = pi.
    const double c = std::cos(kPi / 4), s = std::sin(kPi / 4);
    const std::vector<Vec2> q = {{0, 0}, {1, 0}, {1 + c, s}, {c, s}};
    EXPECT_NEAR(element_energy(std::span<const Vec2>(q)).energy, kPi, 1e-12);
}

TEST(ElementEnergy, RegularTriangleAndPentagonAreZeroUnderTheMeasureAsPrinted)
{
    const auto t = regular_polygon(3), p = regular_polygon(5);
    ElementEnergyOptions printed;
    printed.odd_face_offset = 0.0;
    EXPECT_NEAR(element_energy(std::span<const Vec2>(t), printed).energy, 0.0, 1e-12);
    EXPECT_NEAR(element_energy(std::span<const Vec2>(p), printed).energy, 0.0, 1e-12);
    // The default offset (the one remesh uses) makes them cost w times it.
    const ElementEnergyOptions defaults;
    EXPECT_NEAR(element_energy(std::span<const Vec2>(t)).energy, defaults.w_tri * defaults.odd_face_offset, 1e-12);
    EXPECT_NEAR(element_energy(std::span<const Vec2>(p)).energy, defaults.w_pent * defaults.odd_face_offset, 1e-12);
}

TEST(ElementEnergy, TriangleWeight)
{
    // Right isosceles triangle: deviations |pi/2 - pi/3| + 2 |pi/4 - pi/3| = pi/6 + pi/6 = pi/3.
    const std::vector<Vec2> t = {{0, 0}, {1, 0}, {0, 1}};
    ElementEnergyOptions opt;
    opt.w_tri = 7.0;
    opt.odd_face_offset = 0.0; // the measure as printed
    EXPECT_NEAR(element_energy(std::span<const Vec2>(t), opt).energy, 7.0 * kPi / 3, 1e-12);
}

TEST(ElementEnergy, OddFaceOffsetIsAddedToTheAngleDeviationOfTrianglesAndPentagonsOnly)
{
    ElementEnergyOptions opt;
    opt.w_tri = 7.0;
    opt.w_pent = 3.0;
    opt.odd_face_offset = 0.5;
    // Isometric faces deviate by 0: they cost w * offset.
    const auto t = regular_polygon(3), p = regular_polygon(5);
    EXPECT_NEAR(element_energy(std::span<const Vec2>(t), opt).energy, 7.0 * 0.5, 1e-12);
    EXPECT_NEAR(element_energy(std::span<const Vec2>(p), opt).energy, 3.0 * 0.5, 1e-12);
    // The right isosceles triangle deviates by pi/3 (see TriangleWeight).
    const std::vector<Vec2> right = {{0, 0}, {1, 0}, {0, 1}};
    EXPECT_NEAR(element_energy(std::span<const Vec2>(right), opt).energy, 7.0 * (0.5 + kPi / 3), 1e-12);
    // Quads, with or without T-joints, are rated as before.
    const std::vector<Vec2> r = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
    EXPECT_NEAR(element_energy(std::span<const Vec2>(r), opt).energy, 1.25, 1e-12);
    const std::vector<Vec2> tj = {{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0.5, 1}, {0, 1}};
    EXPECT_NEAR(element_energy(std::span<const Vec2>(tj), opt).energy, 2 * opt.w_t, 1e-12);
}

TEST(ElementEnergy, SquareWithTJointsRatedAsSquarePlusWt)
{
    // A unit square with one extra vertex in the middle of its bottom side and one on its top: valence 6,
    // two T-joints, rated as the square (0) plus 2 w_t.
    const std::vector<Vec2> f = {{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0.5, 1}, {0, 1}};
    ElementEnergyOptions opt;
    opt.w_t = 3.0;
    const ElementEnergy e = element_energy(std::span<const Vec2>(f), opt);
    EXPECT_EQ(e.valence, 6);
    EXPECT_EQ(e.t_joints, 2);
    EXPECT_EQ(e.effective_valence, 4);
    EXPECT_NEAR(e.energy, 6.0, 1e-12);
}

TEST(ElementEnergy, ClockwiseIsFlipped)
{
    const std::vector<Vec2> sq = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
    const ElementEnergy e = element_energy(std::span<const Vec2>(sq));
    EXPECT_TRUE(e.flipped);
    EXPECT_TRUE(std::isinf(e.energy));
}

TEST(ElementEnergy, ThreeDimensionalSquareMatchesPlanar)
{
    // A square tilted in 3D rates as the planar square.
    const Vec3 u = Vec3(1, 1, 0).normalized(), v = Vec3(0, 0, 1);
    const std::vector<Vec3> sq = {Vec3::Zero(), u, u + v, v};
    EXPECT_NEAR(element_energy(std::span<const Vec3>(sq)).energy, 0.0, 1e-12);
}
