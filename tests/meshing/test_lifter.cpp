// Tests of lifting parameter positions to 3D: exact at vertices, barycentric inside, linear extrapolation outside (paper Section 7).
#include "remesh/core/errors.h"
#include "remesh/meshing/meshing.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <random>

namespace remesh {
namespace {

/// A bumpy grid surface z = sin(3x) cos(2y) and its parameter map uv = an affine image of (x, y).
struct Fixture {
    TriMesh mesh;
    RegionParam param;
    Eigen::Matrix2d a;
    Vec2 t;

    explicit Fixture(int n, double scale)
    {
        PolygonMesh pm = test::make_grid(n, n, 2.0 * scale, 1.0 * scale);
        for (Vec3& p : pm.points)
            p.z() = scale * std::sin(3 * p.x() / scale) * std::cos(2 * p.y() / scale);
        mesh = build_trimesh(pm);
        a << 0.8, -0.6, 0.6, 0.8; // rotation
        a *= 1.7;
        t = Vec2(-3.0, 11.0) * scale;
        param.region = 0;
        for (int v = 0; v < int(pm.points.size()); ++v) {
            param.vertices.push_back(v);
            param.uv.push_back(to_uv(pm.points[v]));
        }
        for (int f = 0; f < int(pm.faces.size()); ++f) {
            param.faces.push_back(f);
            param.triangles.push_back({pm.faces[f][0], pm.faces[f][1], pm.faces[f][2]});
        }
    }
    Vec2 to_uv(const Vec3& p) const { return a * Vec2(p.x(), p.y()) + t; }
    Vec3 point(int v) const { return to_eigen(mesh.point(TriMesh::VertexHandle(v))); }
};

TEST(RegionLifter, VerticesMapExactly)
{
    const Fixture fx(12, 1.0);
    const RegionLifter lifter(fx.mesh, fx.param);
    for (int v = 0; v < int(fx.param.uv.size()); ++v)
        EXPECT_NEAR((lifter.lift(fx.param.uv[v]) - fx.point(v)).norm(), 0.0, 1e-12) << v;
}

TEST(RegionLifter, InteriorPointsAreBarycentric)
{
    for (double scale : {1e-3, 1.0, 1e3}) {
        const Fixture fx(10, scale);
        const RegionLifter lifter(fx.mesh, fx.param);
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> w(0.0, 1.0);
        for (int trial = 0; trial < 200; ++trial) {
            const auto& tri = fx.param.triangles[rng() % fx.param.triangles.size()];
            double b0 = w(rng), b1 = w(rng);
            if (b0 + b1 > 1)
                b0 = 1 - b0, b1 = 1 - b1;
            const double b2 = 1 - b0 - b1;
            const Vec2 uv = b0 * fx.param.uv[tri[0]] + b1 * fx.param.uv[tri[1]] + b2 * fx.param.uv[tri[2]];
            const Vec3 expect = b0 * fx.point(tri[0]) + b1 * fx.point(tri[1]) + b2 * fx.point(tri[2]);
            EXPECT_NEAR((lifter.lift(uv) - expect).norm(), 0.0, 1e-10 * scale);
        }
    }
}

TEST(RegionLifter, OutsidePointExtrapolatesLinearly)
{
    const Fixture fx(8, 1.0);
    const RegionLifter lifter(fx.mesh, fx.param);
    // The corner triangle at (0, 0) (alternating diagonals: face 0 is (0,0) (1,0) (1,1) of the grid);
    // a point just beyond the edge y = 0 below its middle extrapolates that triangle's affine map.
    const auto& tri = fx.param.triangles[0];
    const Vec3 p0 = fx.point(tri[0]), p1 = fx.point(tri[1]), p2 = fx.point(tri[2]);
    const double eps = 0.01 / 8;
    const Vec3 xy(0.5 * (p0.x() + p1.x()), -eps, 0.0);
    // Barycentric coordinates of (x, y) in the 3D triangle's (x, y) projection: exactly those in uv (affine map).
    Eigen::Matrix3d m;
    m << p0.x(), p1.x(), p2.x(), p0.y(), p1.y(), p2.y(), 1, 1, 1;
    const Vec3 bary = m.inverse() * Vec3(xy.x(), xy.y(), 1.0);
    ASSERT_LT(bary.minCoeff(), 0.0); // outside
    const Vec3 expect = bary[0] * p0 + bary[1] * p1 + bary[2] * p2;
    const Vec3 got = lifter.lift(fx.to_uv(Vec3(xy.x(), xy.y(), 0.0)));
    EXPECT_NEAR((got - expect).norm(), 0.0, 1e-12);
    EXPECT_LT(got.y(), 0.0);
}

TEST(RegionLifter, FarPointUsesClosestTriangle)
{
    const Fixture fx(8, 1.0);
    const RegionLifter lifter(fx.mesh, fx.param);
    // Far beyond the corner (2, 1): the closest triangle is one touching that corner vertex, whose lift
    // is exact at the corner; the far point's lift stays finite.
    const Vec3 got = lifter.lift(fx.to_uv(Vec3(2.0 + 5.0, 1.0 + 5.0, 0.0)));
    EXPECT_TRUE(got.allFinite());
    EXPECT_GT(got.x(), 2.0);
    EXPECT_GT(got.y(), 1.0);
}

TEST(RegionLifter, RejectsEmptyRegion)
{
    const Fixture fx(2, 1.0);
    RegionParam empty;
    EXPECT_THROW(RegionLifter(fx.mesh, empty), InvalidInput);
}

} // namespace
} // namespace remesh
