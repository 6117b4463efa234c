// Tests of the boundary constraints (paper Section 4): equation (1) in closed form against dense numerical minimization, and the equidistant samples.
#include "remesh/boundary/constraints.h"
#include "remesh/core/errors.h"

#include "synthetic_graphs.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>

namespace remesh {
namespace {

// The polyline at parameter t (linear interpolation between vertices at their s_i).
template <int Dim>
Eigen::Matrix<double, Dim, 1> polyline_at(const std::vector<Eigen::Matrix<double, Dim, 1>>& v, const std::vector<double>& s,
                                          double t)
{
    const auto it = std::upper_bound(s.begin(), s.end(), t);
    const std::size_t i = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - s.begin() - 1, 0), s.size() - 2);
    const double h = s[i + 1] - s[i];
    const double x = h > 0.0 ? (t - s[i]) / h : 0.0;
    return (1.0 - x) * v[i] + x * v[i + 1];
}

// Equation (1) by a dense midpoint rule (independent of the Gauss-Legendre integration of the fit).
template <int Dim>
double dense_energy(const std::vector<Eigen::Matrix<double, Dim, 1>>& v, const std::vector<double>& s,
                    const CubicBezier<Dim>& c, int samples = 20000)
{
    const double length = s.back();
    const double dt = length / samples;
    double e = 0.0;
    for (int k = 0; k < samples; ++k) {
        const double t = (k + 0.5) * dt;
        e += (polyline_at(v, s, t) - c.eval(t / length)).squaredNorm() * dt;
    }
    return e;
}

// Minimizes the dense energy over the inner control points numerically: the energy is quadratic in them, so
// Newton's method with a finite-difference gradient and Hessian, iterated, reaches the minimum.
template <int Dim>
CubicBezier<Dim> dense_minimizer(const std::vector<Eigen::Matrix<double, Dim, 1>>& v, const std::vector<double>& s)
{
    constexpr int n = 2 * Dim;
    CubicBezier<Dim> c;
    c.p[0] = v.front();
    c.p[3] = v.back();
    c.p[1] = (2.0 * v.front() + v.back()) / 3.0;
    c.p[2] = (v.front() + 2.0 * v.back()) / 3.0;
    auto energy_at = [&](const Eigen::Matrix<double, n, 1>& x) {
        CubicBezier<Dim> d = c;
        d.p[1] = x.template head<Dim>();
        d.p[2] = x.template tail<Dim>();
        return dense_energy(v, s, d, 4000);
    };
    Eigen::Matrix<double, n, 1> x;
    x << c.p[1], c.p[2];
    const double h = 1e-2 * s.back();
    for (int iter = 0; iter < 3; ++iter) {
        Eigen::Matrix<double, n, 1> g;
        Eigen::Matrix<double, n, n> hess;
        const double e0 = energy_at(x);
        for (int a = 0; a < n; ++a) {
            Eigen::Matrix<double, n, 1> ea = Eigen::Matrix<double, n, 1>::Zero();
            ea[a] = h;
            g[a] = (energy_at(x + ea) - energy_at(x - ea)) / (2 * h);
            for (int b = 0; b < n; ++b) {
                Eigen::Matrix<double, n, 1> eb = Eigen::Matrix<double, n, 1>::Zero();
                eb[b] = h;
                hess(a, b) = a == b ? (energy_at(x + ea) - 2 * e0 + energy_at(x - ea)) / (h * h)
                                    : (energy_at(x + ea + eb) - energy_at(x + ea - eb) - energy_at(x - ea + eb) +
                                       energy_at(x - ea - eb)) / (4 * h * h);
            }
        }
        x -= hess.ldlt().solve(g);
    }
    c.p[1] = x.template head<Dim>();
    c.p[2] = x.template tail<Dim>();
    return c;
}

std::vector<double> arc_length_2d(const std::vector<Vec2>& v)
{
    std::vector<double> s(v.size(), 0.0);
    for (std::size_t i = 1; i < v.size(); ++i)
        s[i] = s[i - 1] + (v[i] - v[i - 1]).norm();
    return s;
}

TEST(FitArcCubic, StraightPolylineWithUnevenSpacingIsReproducedExactly)
{
    const Vec3 a(1, 2, 3), dir = Vec3(2, -1, 0.5).normalized();
    const std::vector<double> along = {0.0, 0.1, 0.15, 0.9, 1.0, 2.5};
    std::vector<Vec3> v;
    for (double x : along)
        v.push_back(a + x * dir);
    const auto c = fit_arc_cubic<3>(v, arc_length_parameters(v));
    // The polyline is t -> a + t dir, a cubic with control points at thirds.
    EXPECT_NEAR((c.p[1] - (a + dir * 2.5 / 3)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((c.p[2] - (a + dir * 5.0 / 3)).norm(), 0.0, 1e-12);
}

TEST(FitArcCubic, InterpolatesBothEnds)
{
    std::vector<Vec3> v = {{0, 0, 0}, {1, 0.3, 0}, {2, -0.2, 0.4}, {3, 0, 1}};
    const auto c = fit_arc_cubic<3>(v, arc_length_parameters(v));
    EXPECT_EQ(c.p[0], v.front());
    EXPECT_EQ(c.p[3], v.back());
}

TEST(FitArcCubic, QuarterCircleHasTheErrorOfTheBestCubic)
{
    const double radius = 3.7;
    std::vector<Vec2> v;
    const int m = 90;
    for (int i = 0; i <= m; ++i) {
        const double a = 0.5 * std::numbers::pi * i / m;
        v.emplace_back(radius * std::cos(a), radius * std::sin(a));
    }
    const auto s = arc_length_2d(v);
    const auto fit = fit_arc_cubic<2>(v, s);
    const auto best = dense_minimizer<2>(v, s);
    const double e_fit = dense_energy(v, s, fit), e_best = dense_energy(v, s, best);
    EXPECT_LE(e_fit, e_best * (1 + 1e-6) + 1e-15);
    EXPECT_NEAR(e_fit, e_best, 1e-4 * e_best);
    for (int k = 1; k <= 2; ++k)
        EXPECT_NEAR((fit.p[k] - best.p[k]).norm(), 0.0, 1e-4 * radius);
    // The quarter circle is symmetric about the diagonal; so is its best cubic.
    EXPECT_NEAR(fit.p[1].x(), fit.p[2].y(), 1e-9 * radius);
    EXPECT_NEAR(fit.p[1].y(), fit.p[2].x(), 1e-9 * radius);
    // Sanity: the fit stays near the circle (the uniform-speed constraint u = t / s_m keeps it from the
    // geometric optimum, about 3e-4 radius, but not by an order of magnitude beyond a percent).
    for (int k = 0; k <= 100; ++k)
        EXPECT_NEAR(fit.eval(k / 100.0).norm(), radius, 1e-2 * radius);
}

TEST(FitArcCubic, ClosedFormAgreesWithDenseMinimizationOnAJaggedArc)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> noise(-0.15, 0.15);
    std::vector<Vec3> v;
    for (int i = 0; i <= 25; ++i) {
        const double x = i / 25.0;
        v.emplace_back(x * 4.0 + noise(rng), std::sin(3 * x) + noise(rng), x * x + noise(rng));
    }
    const auto s = arc_length_parameters(v);
    const auto fit = fit_arc_cubic<3>(v, s);
    const auto best = dense_minimizer<3>(v, s);
    const double e_fit = dense_energy(v, s, fit), e_best = dense_energy(v, s, best);
    EXPECT_NEAR(e_fit, e_best, 1e-5 * e_best);
    for (int k = 1; k <= 2; ++k)
        EXPECT_NEAR((fit.p[k] - best.p[k]).norm(), 0.0, 1e-3);
}

TEST(FitArcCubic, RejectsMismatchedParameters)
{
    std::vector<Vec3> v = {{0, 0, 0}, {1, 0, 0}};
    EXPECT_THROW(fit_arc_cubic<3>(v, {0.0}), InvalidInput);
}

// Arc length of a cubic between two parameters by a dense polyline (independent of the stage's quadrature).
double dense_length(const Bezier3& c, double u0, double u1, int samples = 4000)
{
    double length = 0.0;
    for (int k = 0; k < samples; ++k)
        length += (c.eval(u0 + (u1 - u0) * (k + 1) / samples) - c.eval(u0 + (u1 - u0) * k / samples)).norm();
    return length;
}

struct ConstraintCase {
    test::LabeledGrid grid;
    TriMesh mesh;
    Constraints constraints;
};

ConstraintCase constrain(test::LabeledGrid grid, double delta, bool inner_sample = true)
{
    ConstraintCase c{std::move(grid), {}, {}};
    c.mesh = build_trimesh(c.grid.mesh);
    ConstraintOptions options;
    options.delta = delta;
    options.inner_sample_on_short_arcs = inner_sample;
    c.constraints = compute_constraints(c.mesh, c.grid.graph, options);
    return c;
}

TEST(ComputeConstraints, EveryAnchorOnceAndEveryInnerSampleOnce)
{
    const auto c = constrain(test::make_two_halves(4, 6, 2.0, 3.0), 0.07);
    const auto& k = c.constraints;
    ASSERT_EQ(k.arcs.size(), c.grid.graph.arcs.size());
    ASSERT_EQ(k.points.size(), k.point_vertex.size());
    std::multiset<int> uses;
    for (std::size_t a = 0; a < k.arcs.size(); ++a) {
        const auto& arc = c.grid.graph.arcs[a];
        const auto& ac = k.arcs[a];
        ASSERT_EQ(ac.t.size(), ac.samples.size());
        EXPECT_EQ(k.point_vertex[ac.samples.front()], arc.vertices.front());
        EXPECT_EQ(k.point_vertex[ac.samples.back()], arc.vertices.back());
        for (std::size_t i = 1; i + 1 < ac.samples.size(); ++i) {
            EXPECT_EQ(k.point_vertex[ac.samples[i]], -1);
            uses.insert(ac.samples[i]);
        }
    }
    for (int id : uses)
        EXPECT_EQ(uses.count(id), 1u) << "inner sample " << id << " belongs to more than one arc";
    std::set<int> anchor_points;
    for (std::size_t p = 0; p < k.points.size(); ++p)
        if (k.point_vertex[p] >= 0) {
            EXPECT_TRUE(anchor_points.insert(k.point_vertex[p]).second) << "anchor vertex listed twice";
            EXPECT_EQ(k.points[p], to_eigen(c.mesh.point(TriMesh::VertexHandle(k.point_vertex[p]))));
        }
    EXPECT_EQ(anchor_points.size(), c.grid.graph.anchors.size());
    EXPECT_EQ(anchor_points.size() + uses.size(), k.points.size());
}

// Points of a region loop: every arc contributes its samples but its last (the next arc's first).
int loop_points(const RegionLoop& loop, const std::vector<int>& pieces)
{
    int n = 0;
    for (const LoopArc& la : loop.arcs)
        n += pieces[la.arc];
    return n;
}

// The piece count whose spacing is closest to delta, by trying every count up to a bound; with
// `inner_sample`, the closest count of at least two for arcs no shorter than delta / 2.
int closest_piece_count(double total, double delta, bool inner_sample)
{
    const int first = inner_sample && total >= 0.5 * delta ? 2 : 1;
    int best = first;
    for (int n = first + 1; n <= 4 * static_cast<int>(total / delta) + 4; ++n)
        if (std::abs(total / n - delta) < std::abs(total / best - delta))
            best = n;
    return best;
}

// Every arc has the piece count of spacing closest to delta, unless one piece fewer would leave one of its
// region loops with fewer than `min_points` points.
void expect_closest_spacing_or_loop_minimum(const ConstraintCase& c, int min_points, bool inner_sample)
{
    const double delta = c.constraints.delta;
    std::vector<int> pieces;
    for (const auto& ac : c.constraints.arcs)
        pieces.push_back(static_cast<int>(ac.t.size()) - 1);
    for (const auto& region : c.grid.graph.regions)
        for (const auto& loop : region.loops)
            EXPECT_GE(loop_points(loop, pieces), min_points);
    for (std::size_t a = 0; a < c.constraints.arcs.size(); ++a) {
        const int closest = closest_piece_count(dense_length(c.constraints.arcs[a].curve, 0.0, 1.0), delta, inner_sample);
        if (pieces[a] == closest)
            continue;
        EXPECT_GT(pieces[a], closest) << "arc " << a;
        std::vector<int> fewer = pieces;
        --fewer[a];
        bool needed = false;
        for (const auto& region : c.grid.graph.regions)
            for (const auto& loop : region.loops)
                for (const auto& la : loop.arcs)
                    needed = needed || (la.arc == static_cast<int>(a) && loop_points(loop, fewer) < min_points);
        EXPECT_TRUE(needed) << "arc " << a << " has " << pieces[a] << " pieces, the closest spacing is " << closest;
    }
}

TEST(ComputeConstraints, SamplesAreEquidistantOnTheCubicWithTheClosestSpacing)
{
    const auto grid = test::lift_to_paraboloid(test::make_two_halves(5, 8).mesh, 0.8);
    auto labeled = test::make_two_halves(5, 8);
    labeled.mesh = grid;
    const auto c = constrain(labeled, 0.06);
    const double delta = 0.06 * bounding_box_diagonal(c.grid.mesh.points);
    EXPECT_NEAR(c.constraints.delta, delta, 1e-12);
    expect_closest_spacing_or_loop_minimum(c, ConstraintOptions{}.min_loop_points, true);
    for (const auto& ac : c.constraints.arcs) {
        const double s_m = ac.s.back();
        ASSERT_EQ(ac.t.front(), 0.0);
        ASSERT_EQ(ac.t.back(), s_m);
        const double total = dense_length(ac.curve, 0.0, 1.0);
        const int pieces = static_cast<int>(ac.t.size()) - 1;
        ASSERT_GE(pieces, 1);
        for (int i = 0; i < pieces; ++i) {
            EXPECT_LT(ac.t[i], ac.t[i + 1]);
            EXPECT_NEAR(dense_length(ac.curve, ac.t[i] / s_m, ac.t[i + 1] / s_m), total / pieces, 1e-5 * total);
        }
        for (std::size_t i = 0; i < ac.t.size(); ++i)
            EXPECT_NEAR((c.constraints.points[ac.samples[i]] - ac.curve.eval(ac.t[i] / s_m)).norm(), 0.0, 1e-12);
    }
}

TEST(ComputeConstraints, SpacingIsRelativeToTheBoundingBoxSoScaleDoesNotMatter)
{
    const auto small = constrain(test::make_two_halves(3, 5, 1.0, 1.5), 0.05);
    const auto large = constrain(test::make_two_halves(3, 5, 13.0, 19.5), 0.05);
    ASSERT_EQ(small.constraints.points.size(), large.constraints.points.size());
    for (std::size_t a = 0; a < small.constraints.arcs.size(); ++a) {
        const auto& ts = small.constraints.arcs[a].t;
        const auto& tl = large.constraints.arcs[a].t;
        ASSERT_EQ(ts.size(), tl.size());
        for (std::size_t i = 0; i < ts.size(); ++i)
            EXPECT_NEAR(tl[i], 13.0 * ts[i], 1e-9);
    }
}

TEST(ComputeConstraints, ShortArcsGetTheirInnerSampleAndShortLoopsTheMinimumOnTheirLongestArcs)
{
    // Spacings from far larger than every arc (one piece each, then each loop filled up to the minimum)
    // to a little below the arc lengths, with both sampling rules.
    for (bool inner_sample : {true, false}) {
        for (double delta : {2.0, 0.5, 0.3}) {
            const auto c = constrain(test::make_two_halves(2, 2), delta, inner_sample);
            expect_closest_spacing_or_loop_minimum(c, ConstraintOptions{}.min_loop_points, inner_sample);
        }
        for (double delta : {0.5, 0.2, 0.1, 0.06}) {
            auto labeled = test::make_two_halves(5, 8);
            labeled.mesh = test::lift_to_paraboloid(labeled.mesh, 0.8);
            expect_closest_spacing_or_loop_minimum(constrain(labeled, delta, inner_sample),
                                                   ConstraintOptions{}.min_loop_points, inner_sample);
        }
    }
}

TEST(ComputeConstraints, TwoShortArcsBetweenTheSameAnchorsBothGetAnInnerSample)
{
    // Two arcs from (1/3, 0) to (2/3, 0) of a 3 x 1 grid of the unit square, the straight edge and the path over the top (the boundary of
    // the middle square), at a spacing far above their lengths: alone each would be one piece, and the two would be
    // the one output edge between the anchors. The loops are left out, so no loop minimum adds the samples. A third,
    // unrelated short arc keeps its single piece.
    const PolygonMesh grid = test::make_grid(3, 1);
    const auto v = [](int i, int j) { return j * 4 + i; };
    SegmentationGraph graph;
    graph.anchors = {v(1, 0), v(2, 0), v(0, 0)};
    graph.arcs.push_back({{v(1, 0), v(2, 0)}, 0, 1});
    graph.arcs.push_back({{v(2, 0), v(2, 1), v(1, 1), v(1, 0)}, 0, 1});
    graph.arcs.push_back({{v(0, 0), v(1, 0)}, 1, -1});
    ConstraintOptions options;
    options.delta = 5.0; // 7.1 units: the 2.3 units of the longer arc are below half of it, no inner sample of its own
    const Constraints c = compute_constraints(build_trimesh(grid), graph, options);
    ASSERT_EQ(c.arcs.size(), 3u);
    EXPECT_EQ(c.arcs[0].samples.size(), 3u);
    EXPECT_EQ(c.arcs[1].samples.size(), 3u);
    EXPECT_EQ(c.arcs[2].samples.size(), 2u);
    // The two arcs' inner samples are distinct points: the anchors are joined by two paths.
    EXPECT_NE(c.arcs[0].samples[1], c.arcs[1].samples[1]);
    EXPECT_GT((c.points[c.arcs[0].samples[1]] - c.points[c.arcs[1].samples[1]]).norm(), 0.5);
}

TEST(ComputeConstraints, RejectsNonPositiveSpacing)
{
    const auto grid = test::make_two_halves(2, 2);
    const TriMesh mesh = build_trimesh(grid.mesh);
    ConstraintOptions options;
    options.delta = 0.0;
    EXPECT_THROW(compute_constraints(mesh, grid.graph, options), InvalidInput);
}

} // namespace
} // namespace remesh
