// Tests of cage fitting against analytic surfaces: a sphere (closest point p / |p| * r) and a plane.
#include "cages.h"

#include "remesh/core/errors.h"
#include "remesh/subdiv/fit.h"
#include "remesh/subdiv/subdiv.h"

#include <gtest/gtest.h>

namespace remesh {
namespace {

ClosestPointFunction sphere(double r, const Vec3& center = Vec3::Zero())
{
    return [=](const Vec3& p) -> Vec3 { return center + (p - center).normalized() * r; };
}

/// Mean and max of | |p - c| - r | over the limit points of `cage` at level 3, independent of the fitter.
FitError sphere_error(const PolygonMesh& cage, double r, const Vec3& center = Vec3::Zero())
{
    SubdivOptions o;
    o.levels = 3;
    o.limit = true;
    const SubdivResult s = subdivide(cage, o);
    FitError e;
    for (const Vec3& p : s.mesh.points) {
        const double d = std::abs((p - center).norm() - r);
        e.mean += d / static_cast<double>(s.mesh.num_vertices());
        e.max = std::max(e.max, d);
    }
    return e;
}

TEST(FitCage, SphereErrorDropsByAFactorOfFive)
{
    const double r = 2.5;
    const PolygonMesh cage = test::quad_sphere_cage(3, r);
    const FitResult fit = fit_cage(cage, sphere(r));
    EXPECT_EQ(fit.cage.faces, cage.faces);
    EXPECT_GT(fit.before.mean, 0.0);
    EXPECT_LE(fit.after.mean * 5, fit.before.mean);
    EXPECT_LE(fit.after.max * 5, fit.before.max);

    const FitError unfitted = sphere_error(cage, r), fitted = sphere_error(fit.cage, r);
    EXPECT_LE(fitted.mean * 5, unfitted.mean);
    EXPECT_LE(fitted.max * 5, unfitted.max);
}

TEST(FitCage, TriangleCageOfASphereAlsoImproves)
{
    const Vec3 center(3, -1, 2);
    PolygonMesh cage = test::make_sphere(5, 1.0);
    for (auto& p : cage.points)
        p += center;
    const FitResult fit = fit_cage(cage, sphere(1.0, center));
    EXPECT_LE(sphere_error(fit.cage, 1.0, center).mean * 5, sphere_error(cage, 1.0, center).mean);
}

TEST(FitCage, ReportedErrorIsTheDistanceOfTheLimitSamples)
{
    const double r = 1.0;
    const PolygonMesh cage = test::quad_sphere_cage(2, r);
    FitOptions o;
    o.iterations = 0;
    const FitResult fit = fit_cage(cage, sphere(r), o);
    SubdivOptions s;
    s.levels = o.sample_levels;
    s.limit = true;
    const SubdivResult limit = subdivide(cage, s);
    ASSERT_EQ(fit.samples, static_cast<int>(limit.mesh.num_vertices()));
    FitError e;
    for (const Vec3& p : limit.mesh.points) {
        e.mean += std::abs(p.norm() - r) / fit.samples;
        e.max = std::max(e.max, std::abs(p.norm() - r));
    }
    EXPECT_NEAR(fit.before.mean, e.mean, 1e-12);
    EXPECT_NEAR(fit.before.max, e.max, 1e-12);
    EXPECT_EQ(fit.iterations, 0);
    EXPECT_EQ(fit.cage.points, cage.points);
}

TEST(FitCage, ResultDoesNotDependOnScale)
{
    const PolygonMesh small = test::quad_sphere_cage(2, 1.0), large = test::quad_sphere_cage(2, 1000.0);
    const FitResult a = fit_cage(small, sphere(1.0)), b = fit_cage(large, sphere(1000.0));
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_NEAR(a.after.mean, b.after.mean / 1000.0, 1e-9);
    for (std::size_t v = 0; v < small.num_vertices(); ++v)
        EXPECT_NEAR((a.cage.points[v] - b.cage.points[v] / 1000.0).norm(), 0.0, 1e-9);
}

TEST(FitCage, PlanarGridOnItsPlaneStaysPut)
{
    const PolygonMesh grid = test::make_grid(4, 3, 2.0, 1.0, true);
    const FitResult fit = fit_cage(grid, [](const Vec3& p) { return Vec3(p.x(), p.y(), 0.0); });
    EXPECT_NEAR(fit.before.max, 0.0, 1e-14);
    EXPECT_NEAR(fit.after.max, 0.0, 1e-14);
    for (std::size_t v = 0; v < grid.num_vertices(); ++v)
        EXPECT_NEAR((fit.cage.points[v] - grid.points[v]).norm(), 0.0, 1e-12);
}

TEST(FitCage, HistoryAndProgress)
{
    FitOptions o;
    o.iterations = 4;
    o.tolerance = 0.0;
    int calls = 0;
    o.progress = [&](std::string_view stage, double f) {
        EXPECT_EQ(stage, "cage fitting");
        EXPECT_GE(f, 0.0);
        EXPECT_LE(f, 1.0);
        ++calls;
    };
    const FitResult fit = fit_cage(test::quad_sphere_cage(2), sphere(1.0), o);
    EXPECT_EQ(fit.iterations, 4);
    ASSERT_EQ(fit.history.size(), 4u);
    for (const auto& e : fit.history)
        EXPECT_GE(e.mean, fit.after.mean);
    EXPECT_GE(calls, 5);
}

/// The closest point on the surface of the cube [0, 1]^3.
Vec3 closest_on_unit_cube(const Vec3& p)
{
    const Vec3 c = p.cwiseMax(0.0).cwiseMin(1.0);
    if (c != p)
        return c; // outside: the clamped point is on the surface
    int axis = 0;
    double best = 2.0, side = 0.0;
    for (int k = 0; k < 3; ++k)
        for (double s : {0.0, 1.0})
            if (std::abs(p[k] - s) < best) {
                best = std::abs(p[k] - s);
                axis = k;
                side = s;
            }
    Vec3 q = p;
    q[axis] = side;
    return q;
}

/// The largest distance of the cube's corners to the level-4 limit points of a cage (a dense proxy of the surface).
double corner_distance(const PolygonMesh& cage)
{
    SubdivOptions o;
    o.levels = 4;
    o.limit = true;
    const SubdivResult r = subdivide(cage, o);
    double worst = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3 c(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
        double d = 1e300;
        for (const Vec3& p : r.mesh.points)
            d = std::min(d, (p - c).norm());
        worst = std::max(worst, d);
    }
    return worst;
}

TEST(FitCage, ZeroInputWeightIsTheOneSidedFit)
{
    const PolygonMesh cage = test::quad_sphere_cage(2);
    const std::vector<Vec3> samples = test::make_sphere(10).points;
    FitOptions o;
    o.input_weight = 0.0;
    const FitResult one = fit_cage(cage, sphere(1.0)), two = fit_cage(cage, sphere(1.0), samples, o);
    EXPECT_EQ(one.iterations, two.iterations);
    for (std::size_t v = 0; v < cage.num_vertices(); ++v)
        EXPECT_NEAR((one.cage.points[v] - two.cage.points[v]).norm(), 0.0, 1e-12);
}

TEST(FitCage, InputSamplesPullTheSmoothSurfaceIntoTheCubesCorners)
{
    // A smooth (uncreased) cage of the unit cube rounds the corners; the corners of the input, which no
    // limit sample projects onto, are reached only when the input's points pull the surface.
    const PolygonMesh cage = test::make_cube(2, 1.0, true);
    const std::vector<Vec3> samples = test::make_cube(8, 1.0).points;
    const FitResult one = fit_cage(cage, closest_on_unit_cube);
    const FitResult two = fit_cage(cage, closest_on_unit_cube, samples);
    const double unfitted = corner_distance(cage), one_sided = corner_distance(one.cage),
                 two_sided = corner_distance(two.cage);
    EXPECT_LT(one_sided, unfitted);
    EXPECT_LT(two_sided, 0.8 * one_sided) << "unfitted " << unfitted << ", one-sided " << one_sided;
    EXPECT_GT(two.before.input_max, 0.0);
    EXPECT_LT(two.after.input_max, two.before.input_max);
}

TEST(FitCage, ReturnsTheBestIterate)
{
    const PolygonMesh cage = test::make_cube(2, 1.0, true);
    const std::vector<Vec3> samples = test::make_cube(6, 1.0).points;
    for (const double k : {0.0, 1.0}) {
        FitOptions o;
        o.max_weighting = k;
        o.iterations = 8;
        const FitResult fit = fit_cage(cage, closest_on_unit_cube, samples, o);
        auto score = [&](const FitError& e) { return k > 0 ? std::max(e.max, e.input_max) : e.mean + e.input_mean; };
        double best = score(fit.before);
        for (const FitError& e : fit.history)
            best = std::min(best, score(e));
        EXPECT_EQ(score(fit.after), best) << "max_weighting " << k;
        EXPECT_LT(score(fit.after), score(fit.before)) << "max_weighting " << k;
    }
}

/// The scaled Jacobian of a quad as VERDICT defines it, computed here apart from the fitter: the smallest
/// corner sine alpha_k / (|L_{k-1}| |L_k|), alpha_k the corner's cross product along the unit cross product of
/// the principal axes (P1 - P0) + (P2 - P3) and (P2 - P1) + (P3 - P0).
double verdict_scaled_jacobian(const std::array<Vec3, 4>& p)
{
    const Vec3 axes = ((p[1] - p[0]) + (p[2] - p[3])).cross((p[2] - p[1]) + (p[3] - p[0]));
    double sj = 1.0;
    for (int k = 0; k < 4; ++k) {
        const Vec3 in = p[k] - p[(k + 3) % 4], out = p[(k + 1) % 4] - p[k];
        sj = std::min(sj, axes.normalized().dot(in.cross(out)) / (in.norm() * out.norm()));
    }
    return sj;
}

std::vector<double> quad_scaled_jacobians(const PolygonMesh& cage)
{
    std::vector<double> sj;
    for (const auto& f : cage.faces)
        sj.push_back(verdict_scaled_jacobian({cage.points[f[0]], cage.points[f[1]], cage.points[f[2]], cage.points[f[3]]}));
    return sj;
}

/// A surface that pulls everything near `pinch` into that one point and the rest onto the plane z = 0: the
/// least squares folds the quads of a planar grid there unless something stops it.
Vec3 pinched_plane(const Vec3& p)
{
    const Vec3 pinch(1.3, 0.9, 0.0);
    return (p - pinch).norm() < 0.6 ? pinch : Vec3(p.x(), p.y(), 0.0);
}

TEST(FitCage, FoldGuardKeepsEveryQuadAboveItsFloor)
{
    PolygonMesh grid = test::make_grid(6, 4, 3.0, 2.0, true);
    for (auto& p : grid.points) // a little off the regular grid, so that the quads differ
        p.x() += 0.05 * std::sin(7.0 * p.y());
    FitOptions guarded;
    guarded.min_scaled_jacobian = 0.3;
    FitOptions unguarded = guarded;
    unguarded.prevent_folds = false;
    const std::vector<double> before = quad_scaled_jacobians(grid);
    const std::vector<double> free_fit = quad_scaled_jacobians(fit_cage(grid, pinched_plane, unguarded).cage);
    const FitResult fit = fit_cage(grid, pinched_plane, guarded);
    const std::vector<double> after = quad_scaled_jacobians(fit.cage);
    int below_without = 0;
    double smallest = 1.0;
    for (std::size_t f = 0; f < grid.num_faces(); ++f) {
        const double floor = std::min(guarded.min_scaled_jacobian, before[f] / 2.0);
        below_without += free_fit[f] < floor;
        EXPECT_GE(after[f], floor) << "quad " << f;
        smallest = std::min(smallest, after[f]);
    }
    ASSERT_GT(below_without, 0) << "the unguarded fit leaves every quad above its floor: nothing to guard against";
    EXPECT_NEAR(fit.shape_after.min_scaled_jacobian, smallest, 1e-9);
    EXPECT_EQ(fit.shape_after.folded_quads, 0);
    EXPECT_GT(fit.stiffened_faces, 0);
    EXPECT_LT(fit.after.max, fit.before.max); // it still fits (the score with reweighting is the maximum)
}

TEST(FitCage, TheSecondPassStartsFromTheFirstsBest)
{
    // The first pass of a two-pass fit is the one-pass fit with its share of the rounds; the second can only
    // improve on it, since the best iterate is kept.
    const PolygonMesh cage = test::make_cube(2, 1.0, true);
    const std::vector<Vec3> samples = test::make_cube(6, 1.0).points;
    FitOptions two;
    two.iterations = 10;
    FitOptions one = two;
    one.passes = 1;
    one.iterations = 6; // 3/5 of 10
    const FitResult a = fit_cage(cage, closest_on_unit_cube, samples, one);
    const FitResult b = fit_cage(cage, closest_on_unit_cube, samples, two);
    const auto score = [](const FitError& e) { return std::max(e.max, e.input_max); };
    ASSERT_GE(b.history.size(), a.history.size());
    for (std::size_t i = 0; i < a.history.size(); ++i)
        EXPECT_DOUBLE_EQ(score(a.history[i]), score(b.history[i])) << "round " << i;
    EXPECT_LE(score(b.after), score(a.after));
    EXPECT_LE(b.iterations, two.iterations);
}

TEST(FitCage, BadInputsThrow)
{
    const PolygonMesh cage = test::quad_sphere_cage(2);
    EXPECT_THROW(fit_cage(cage, ClosestPointFunction{}), InvalidInput);
    FitOptions o;
    o.sample_levels = 0;
    EXPECT_THROW(fit_cage(cage, sphere(1.0), o), InvalidInput);
    o = {};
    o.lambda = -1;
    EXPECT_THROW(fit_cage(cage, sphere(1.0), o), InvalidInput);
    o = {};
    o.iterations = -2;
    EXPECT_THROW(fit_cage(cage, sphere(1.0), o), InvalidInput);
    EXPECT_THROW(fit_cage(PolygonMesh{}, sphere(1.0)), InvalidInput);
    const auto nan = [](const Vec3&) { return Vec3(std::nan(""), 0, 0); };
    EXPECT_THROW(fit_cage(cage, nan), InvalidInput);
    o = {};
    o.input_weight = -1;
    EXPECT_THROW(fit_cage(cage, sphere(1.0), o), InvalidInput);
    o = {};
    o.max_weighting = -1;
    EXPECT_THROW(fit_cage(cage, sphere(1.0), o), InvalidInput);
    o = {};
    o.passes = 0;
    EXPECT_THROW(fit_cage(cage, sphere(1.0), o), InvalidInput);
    o.passes = 5;
    EXPECT_THROW(fit_cage(cage, sphere(1.0), o), InvalidInput);
    o = {};
    o.min_scaled_jacobian = 1.0;
    EXPECT_THROW(fit_cage(cage, sphere(1.0), o), InvalidInput);
    o.min_scaled_jacobian = -0.1;
    EXPECT_THROW(fit_cage(cage, sphere(1.0), o), InvalidInput);
    const std::vector<Vec3> bad_samples = {Vec3(0, 0, std::nan(""))};
    EXPECT_THROW(fit_cage(cage, sphere(1.0), bad_samples), InvalidInput);
}

} // namespace
} // namespace remesh
