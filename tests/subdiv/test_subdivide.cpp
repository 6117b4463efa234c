// Tests of Catmull-Clark refinement: counts, creases on a cube, planarity, limit as the fixed point, a conforming T-joint.
#include "cages.h"

#include "remesh/core/errors.h"
#include "remesh/subdiv/subdiv.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <set>

namespace remesh {
namespace {

using test::cube_cage;

SubdivOptions limit_options(int levels, bool creases = true)
{
    SubdivOptions o;
    o.levels = levels;
    o.limit = true;
    o.sharp.creases = creases;
    return o;
}

std::set<int> feature_vertices(const PolygonMesh& m)
{
    std::set<int> vs;
    for (const auto& [a, b] : m.feature_edges) {
        vs.insert(a);
        vs.insert(b);
    }
    return vs;
}

TEST(Subdivide, FaceCountsAndEulerCharacteristicOfAMixedCage)
{
    const PolygonMesh cage = test::t_joint_cage(true); // 5 quads, 2 pentagons
    for (int k = 0; k <= 3; ++k) {
        SubdivOptions o;
        o.levels = k;
        const SubdivResult r = subdivide(cage, o);
        std::size_t corners = 0;
        for (const auto& f : cage.faces)
            corners += f.size();
        const std::size_t expected = k == 0 ? cage.num_faces() : corners << (2 * (k - 1));
        EXPECT_EQ(r.mesh.num_faces(), expected) << "level " << k;
        EXPECT_EQ(test::euler_characteristic(r.mesh), 2) << "level " << k;
        if (k >= 1)
            for (const auto& f : r.mesh.faces)
                EXPECT_EQ(f.size(), 4u);
        ASSERT_EQ(r.parent_face.size(), r.mesh.num_faces());
    }
}

TEST(Subdivide, ParentFacesAndRegionsFollowTheCage)
{
    PolygonMesh cage = cube_cage();
    for (std::size_t f = 0; f < cage.num_faces(); ++f)
        cage.face_region.push_back(static_cast<int>(10 + f));
    SubdivOptions o;
    o.levels = 2;
    const SubdivResult r = subdivide(cage, o);
    std::vector<int> children(cage.num_faces(), 0);
    for (std::size_t f = 0; f < r.mesh.num_faces(); ++f) {
        const int p = r.parent_face[f];
        ASSERT_GE(p, 0);
        ++children[p];
        EXPECT_EQ(r.mesh.face_region[f], cage.face_region[p]);
        // A child face lies within its parent face's plane on this cube only approximately, but its centroid
        // is nearer to the parent's center than to any other cage face's center.
        Vec3 c = Vec3::Zero();
        for (int v : r.mesh.faces[f])
            c += r.mesh.points[v] / 4.0;
        auto center = [&](int g) {
            Vec3 s = Vec3::Zero();
            for (int v : cage.faces[g])
                s += cage.points[v] / 4.0;
            return s;
        };
        for (std::size_t g = 0; g < cage.num_faces(); ++g)
            EXPECT_LE((c - center(p)).norm(), (c - center(static_cast<int>(g))).norm() + 1e-12);
    }
    for (int n : children)
        EXPECT_EQ(n, 16);
}

TEST(Subdivide, CreasedCubeLimitIsTheCube)
{
    const double s = 3.0;
    const PolygonMesh cage = cube_cage(s, true);
    const SubdivResult r = subdivide(cage, limit_options(3));
    EXPECT_EQ(r.crease_edges, 12);
    EXPECT_EQ(r.corner_vertices, 8);
    EXPECT_EQ(r.mesh.feature_edges.size(), 12u * 8u);
    auto on_face_plane = [&](double x) { return std::abs(x) < 1e-12 * s || std::abs(x - s) < 1e-12 * s; };
    for (const Vec3& p : r.mesh.points) {
        const int planes = on_face_plane(p.x()) + on_face_plane(p.y()) + on_face_plane(p.z());
        EXPECT_GE(planes, 1) << p.transpose();
        EXPECT_TRUE((p.array() >= -1e-12).all() && (p.array() <= s + 1e-12).all()) << p.transpose();
    }
    // Every vertex of a refined crease edge lies on an edge of the cube: on two face planes.
    const auto crease_vertices = feature_vertices(r.mesh);
    EXPECT_EQ(crease_vertices.size(), 12u * 7u + 8u);
    for (int v : crease_vertices) {
        const Vec3& p = r.mesh.points[v];
        EXPECT_GE(on_face_plane(p.x()) + on_face_plane(p.y()) + on_face_plane(p.z()), 2) << p.transpose();
    }
}

TEST(Subdivide, SmoothCubeLimitIsStrictlyInsideWithOutwardNormals)
{
    const double s = 2.0;
    const SubdivResult r = subdivide(cube_cage(s, true), limit_options(3, false));
    EXPECT_EQ(r.crease_edges, 0);
    EXPECT_TRUE(r.mesh.feature_edges.empty());
    ASSERT_EQ(r.mesh.normals.size(), r.mesh.num_vertices());
    const Vec3 center(s / 2, s / 2, s / 2);
    for (std::size_t v = 0; v < r.mesh.num_vertices(); ++v) {
        const Vec3& p = r.mesh.points[v];
        EXPECT_TRUE((p.array() > 1e-3 * s).all() && (p.array() < s - 1e-3 * s).all()) << p.transpose();
        EXPECT_NEAR(r.mesh.normals[v].norm(), 1.0, 1e-12);
        EXPECT_GT(r.mesh.normals[v].dot(p - center), 0.0);
    }
}

TEST(Subdivide, LimitOfAPlanarGridIsPlanar)
{
    PolygonMesh grid = test::make_grid(5, 4, 2.0, 1.5, true);
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    const Vec3 offset(10, -4, 7);
    for (auto& p : grid.points)
        p = rot * p + offset;
    const Vec3 normal = rot * Vec3::UnitZ();
    const SubdivResult r = subdivide(grid, limit_options(3));
    for (std::size_t v = 0; v < r.mesh.num_vertices(); ++v) {
        EXPECT_NEAR((r.mesh.points[v] - offset).dot(normal), 0.0, 1e-11);
        EXPECT_NEAR(r.mesh.normals[v].dot(normal), 1.0, 1e-9);
    }
    // With boundary corners, the grid's four corners are interpolated.
    for (int corner : {0, 5, 24, 29})
        EXPECT_NEAR((r.mesh.points[corner] - grid.points[corner]).norm(), 0.0, 1e-12);
}

/// Far orders the child vertices of vertices first, so vertex i of a level is vertex i of every finer level.
TEST(Subdivide, LimitIsTheFixedPointOfRefinement)
{
    PolygonMesh cage = test::t_joint_cage(true);
    cage.feature_edges = {{4, 8}, {8, 5}}; // a crease that ends at two corners
    const SubdivResult limit1 = subdivide(cage, limit_options(1));
    const SubdivResult limit3 = subdivide(cage, limit_options(3));
    const std::size_t n = limit1.mesh.num_vertices();
    for (std::size_t v = 0; v < n; ++v)
        EXPECT_NEAR((limit1.mesh.points[v] - limit3.mesh.points[v]).norm(), 0.0, 1e-12) << v;

    double previous = 1e300;
    for (int k : {3, 5, 7}) {
        SubdivOptions o;
        o.levels = k;
        const SubdivResult refined = subdivide(cage, o);
        double worst = 0;
        for (std::size_t v = 0; v < n; ++v)
            worst = std::max(worst, (refined.mesh.points[v] - limit1.mesh.points[v]).norm());
        EXPECT_LT(worst, previous / 8) << "level " << k;
        previous = worst;
    }
    EXPECT_LT(previous, 1e-4);
}

TEST(Subdivide, ConformingTJointLeavesNoCrack)
{
    SubdivOptions o;
    o.levels = 3;
    o.limit = true;
    const SubdivResult conforming = subdivide(test::t_joint_cage(true), o);
    EXPECT_TRUE(test::is_closed_and_oriented(conforming.mesh));
    EXPECT_NO_THROW(validate_cage(conforming.mesh));

    // The same cage with the T vertices left out of the front and back faces has a crack.
    const SubdivResult cracked = subdivide(test::t_joint_cage(false), o);
    EXPECT_FALSE(test::is_closed_and_oriented(cracked.mesh));
}

TEST(Subdivide, RefinedFeatureEdgesAreEdgesOfTheRefinedMesh)
{
    PolygonMesh cage = test::t_joint_cage(true);
    cage.feature_edges = {{4, 8}, {8, 5}, {5, 6}};
    SubdivOptions o;
    o.levels = 2;
    const SubdivResult r = subdivide(cage, o);
    EXPECT_EQ(r.mesh.feature_edges.size(), 3u * 4u);
    const auto edges = test::count_edges(r.mesh).undirected;
    for (const auto& [a, b] : r.mesh.feature_edges)
        EXPECT_EQ(edges.count({std::min(a, b), std::max(a, b)}), 1u);
    o.sharp.creases = false;
    EXPECT_TRUE(subdivide(cage, o).mesh.feature_edges.empty());
}

TEST(Subdivide, ProgressIsReported)
{
    SubdivOptions o;
    std::vector<double> fractions;
    o.progress = [&](std::string_view stage, double f) {
        EXPECT_EQ(stage, "subdivision");
        fractions.push_back(f);
    };
    subdivide(cube_cage(), o);
    ASSERT_FALSE(fractions.empty());
    EXPECT_EQ(fractions.back(), 1.0);
}

} // namespace
} // namespace remesh
