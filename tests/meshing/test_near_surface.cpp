// Tests of NearSurface and point_triangle_distance: the queries within a radius of a triangle mesh that bound the defect reduction to the input (beyond the paper's Section 7).
#include "remesh/core/errors.h"
#include "remesh/meshing/near_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace remesh {
namespace {

/// The distance from p to the triangle by dense barycentric sampling (an upper bound, at most h times the longest
/// edge above the exact one for a grid of step h).
double sampled_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, int steps)
{
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= steps; ++i)
        for (int j = 0; i + j <= steps; ++j) {
            const double u = static_cast<double>(i) / steps, v = static_cast<double>(j) / steps;
            best = std::min(best, (p - (a + u * (b - a) + v * (c - a))).norm());
        }
    return best;
}

TEST(PointTriangleDistance, AgreesWithDenseSampling)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
    const auto random_point = [&] { return Vec3(coordinate(rng), coordinate(rng), coordinate(rng)); };
    const int steps = 400;
    for (int trial = 0; trial < 200; ++trial) {
        const Vec3 a = random_point(), b = random_point(), c = random_point(), p = 2.0 * random_point();
        const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
        const double exact = point_triangle_distance(p, a, b, c), sampled = sampled_distance(p, a, b, c, steps);
        EXPECT_LE(exact, sampled + 1e-12);
        EXPECT_GE(exact, sampled - 2.0 * longest / steps);
    }
    // The corners, an edge's midpoint and the centroid are on the triangle.
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    EXPECT_DOUBLE_EQ(point_triangle_distance(b, a, b, c), 0.0);
    EXPECT_NEAR(point_triangle_distance(0.5 * (b + c), a, b, c), 0.0, 1e-15);
    EXPECT_NEAR(point_triangle_distance(Vec3(0.25, 0.25, 2.0), a, b, c), 2.0, 1e-15);
}

/// A bumpy n x n height field over the unit square, two triangles per cell, with one large triangle beside it.
TriMesh bumpy_sheet(int n)
{
    PolygonMesh m;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const double x = static_cast<double>(i) / n, y = static_cast<double>(j) / n;
            m.points.emplace_back(x, y, 0.1 * std::sin(6.0 * x) * std::cos(5.0 * y));
        }
    const auto id = [n](int i, int j) { return j * (n + 1) + i; };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            m.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    const int k = static_cast<int>(m.points.size());
    m.points.emplace_back(2.0, 0.0, 0.5);
    m.points.emplace_back(4.0, 0.0, 0.5);
    m.points.emplace_back(2.0, 2.0, 1.5);
    m.faces.push_back({k, k + 1, k + 2});
    return build_trimesh(m);
}

TEST(NearSurface, AnswersAsABruteForceSearchDoes)
{
    const TriMesh mesh = bumpy_sheet(20);
    std::vector<std::array<Vec3, 3>> triangles;
    for (auto f : mesh.faces()) {
        std::array<Vec3, 3> t;
        int k = 0;
        for (auto v : mesh.fv_range(f))
            t[k++] = to_eigen(mesh.point(v));
        triangles.push_back(t);
    }
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> x(-0.5, 4.5), z(-0.5, 2.0), unit(0.0, 1.0), offset(-1.0, 1.0);
    std::uniform_int_distribution<std::size_t> pick(0, triangles.size() - 1);
    for (double radius : {0.01, 0.05, 0.3}) {
        const NearSurface near(mesh, radius);
        EXPECT_EQ(near.radius(), radius);
        int inside = 0;
        for (int q = 0; q < 2000; ++q) {
            Vec3 p(x(rng), x(rng) * 0.5, z(rng) * 0.3); // anywhere, or (every other query) near a triangle
            if (q % 2 == 1) {
                const auto& t = triangles[pick(rng)];
                const double u = unit(rng), v = unit(rng) * (1.0 - u);
                p = t[0] + u * (t[1] - t[0]) + v * (t[2] - t[0]) + 2.0 * radius * Vec3(offset(rng), offset(rng), offset(rng));
            }
            double best = std::numeric_limits<double>::infinity();
            std::vector<double> distance;
            for (const auto& t : triangles) {
                distance.push_back(point_triangle_distance(p, t[0], t[1], t[2]));
                best = std::min(best, distance.back());
            }
            ASSERT_EQ(near.within(p), best <= radius) << "at " << p.transpose() << ", distance " << best;
            const std::optional<Vec3> n = near.normal_within(p);
            ASSERT_EQ(n.has_value(), best <= radius);
            if (!n)
                continue;
            ++inside;
            // The normal of a closest triangle (several tie where the closest point is a shared corner or edge).
            bool found = false;
            for (std::size_t i = 0; i < triangles.size(); ++i) {
                const auto& t = triangles[i];
                found = found || (distance[i] <= best + 1e-12 && ((*n) - (t[1] - t[0]).cross(t[2] - t[0]).normalized()).norm() < 1e-12);
            }
            EXPECT_TRUE(found) << "at " << p.transpose();
        }
        EXPECT_GT(inside, 20); // the queries test both answers
    }
}

TEST(NearSurface, ASmallerQueryRadiusAsksForLessAndALargerOneIsTheGrids)
{
    // One triangle list: the unit right triangle in z = 0; points 0.3 and 0.7 above its centroid.
    const NearSurface near({{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}}, 0.5);
    const Vec3 low(1.0 / 3, 1.0 / 3, 0.3), high(1.0 / 3, 1.0 / 3, 0.7);
    EXPECT_TRUE(near.within(low));
    EXPECT_TRUE(near.within(low, 0.35));
    EXPECT_FALSE(near.within(low, 0.25));
    EXPECT_FALSE(near.within(high));
    EXPECT_FALSE(near.within(high, 1.0)); // at most the radius the grid was built for
}

TEST(NearSurface, RejectsABadRadiusAndAnswersNothingForAnEmptyMesh)
{
    const TriMesh mesh = bumpy_sheet(2);
    EXPECT_THROW(NearSurface(mesh, 0.0), InvalidInput);
    EXPECT_THROW(NearSurface(mesh, std::numeric_limits<double>::infinity()), InvalidInput);
    EXPECT_THROW(NearSurface(mesh, std::nan("")), InvalidInput);
    const NearSurface empty(TriMesh{}, 1.0);
    EXPECT_FALSE(empty.within(Vec3::Zero()));
    const NearSurface near(mesh, 0.1);
    EXPECT_FALSE(near.within(Vec3(std::nan(""), 0, 0)));
}

} // namespace
} // namespace remesh
