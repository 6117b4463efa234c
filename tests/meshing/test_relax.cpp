// Tests of the Laplacian relaxation of a region's planar mesh: fixed boundary, no flips, regular grids restored (paper Section 7).
#include "remesh/core/errors.h"
#include "remesh/meshing/meshing.h"

#include <gtest/gtest.h>

#include <cmath>

namespace remesh {
namespace {

/// A regular n x n quad grid over [0, s]^2: border vertices are boundary points (loop 0), the rest interior.
RegionMesh2D make_quad_grid(int n, double s = 1.0)
{
    RegionMesh2D m;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            MeshPoint2D p;
            p.uv = Vec2(s * i / n, s * j / n);
            if (i == 0 || j == 0 || i == n || j == n)
                p.loop = 0, p.index = int(m.points.size());
            m.points.push_back(p);
        }
    const auto id = [n](int i, int j) { return j * (n + 1) + i; };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    return m;
}

double signed_area(const RegionMesh2D& m, const std::vector<int>& f)
{
    double a = 0.0;
    for (std::size_t k = 0; k < f.size(); ++k) {
        const Vec2& p = m.points[f[k]].uv;
        const Vec2& q = m.points[f[(k + 1) % f.size()]].uv;
        a += p.x() * q.y() - p.y() * q.x();
    }
    return 0.5 * a;
}

TEST(Relax, RestoresDisplacedVertexOfRegularGrid)
{
    for (double s : {1e-3, 1.0, 500.0}) {
        const int n = 6;
        const RegionMesh2D reference = make_quad_grid(n, s);
        RegionMesh2D m = reference;
        const int v = 3 * (n + 1) + 2; // interior vertex (2, 3)
        m.points[v].uv += Vec2(0.3, -0.2) * (s / n);
        RelaxOptions opt;
        opt.max_iterations = 2000;
        opt.tolerance = 1e-10;
        const RelaxResult r = relax(m, opt);
        EXPECT_LT(r.iterations, opt.max_iterations);
        for (std::size_t k = 0; k < m.points.size(); ++k)
            EXPECT_NEAR((m.points[k].uv - reference.points[k].uv).norm(), 0.0, 1e-7 * s) << k;
    }
}

TEST(Relax, BoundaryFixedAndNoFaceFlips)
{
    RegionMesh2D m = make_quad_grid(8);
    // Scramble the interior strongly but keep it valid: a shear of the interior towards one corner.
    for (MeshPoint2D& p : m.points)
        if (p.loop == -1)
            p.uv = Vec2(p.uv.x() * p.uv.x(), p.uv.y() * (0.5 + 0.5 * p.uv.y()));
    for (const auto& f : m.faces)
        ASSERT_GT(signed_area(m, f), 0.0);
    const RegionMesh2D before = m;
    relax(m);
    for (std::size_t k = 0; k < m.points.size(); ++k)
        if (m.points[k].loop != -1)
            EXPECT_EQ(m.points[k].uv, before.points[k].uv);
    for (const auto& f : m.faces)
        EXPECT_GT(signed_area(m, f), 0.0);
}

TEST(Relax, NonConvexStarStaysValid)
{
    // A non-convex boundary where the interior vertex's neighbour centroid lies outside its kite: the
    // quad (0, 1, 2, 3) with a reflex vertex; the move towards the centroid must not flip any face.
    RegionMesh2D m;
    const Vec2 pts[] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {3.5, 0.5}};
    for (int k = 0; k < 5; ++k) {
        MeshPoint2D p;
        p.uv = pts[k];
        p.loop = k < 4 ? 0 : -1;
        p.index = k < 4 ? k : -1;
        m.points.push_back(p);
    }
    m.points.push_back(MeshPoint2D{Vec2(0.2, 3.8), -1, -1}); // second interior vertex, near corner 3
    m.faces = {{0, 1, 4}, {1, 2, 4}, {4, 2, 5}, {2, 3, 5}, {3, 0, 5}, {0, 4, 5}};
    for (const auto& f : m.faces)
        ASSERT_GT(signed_area(m, f), 0.0);
    relax(m);
    for (const auto& f : m.faces)
        EXPECT_GT(signed_area(m, f), 0.0);
    EXPECT_EQ(m.points[0].uv, Vec2(0, 0));
}

TEST(Relax, EmptyMeshAndBadOptions)
{
    RegionMesh2D m;
    EXPECT_EQ(relax(m).iterations, 0);
    RelaxOptions bad;
    bad.step = 0.0;
    EXPECT_THROW(relax(m, bad), InvalidInput);
}

} // namespace
} // namespace remesh
