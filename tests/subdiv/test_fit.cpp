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
}

} // namespace
} // namespace remesh
