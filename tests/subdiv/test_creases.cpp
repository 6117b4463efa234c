// Tests of crease detection from the input: sharp lines by dihedral angle with hysteresis, and the cage edges that follow them.
#include "cages.h"

#include "remesh/core/errors.h"
#include "remesh/subdiv/creases.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <set>

namespace remesh {
namespace {

using Edge = std::array<int, 2>;

/// Whether p lies on an edge of the cube [0, s]^3 (two coordinates at 0 or s).
bool on_cube_edge(const Vec3& p, double s)
{
    int extreme = 0;
    for (int k = 0; k < 3; ++k)
        extreme += std::abs(p[k]) < 1e-9 * s || std::abs(p[k] - s) < 1e-9 * s;
    return extreme >= 2;
}

/// The edges of a mesh whose two end points and midpoint lie on the cube's edges.
std::set<Edge> cube_edge_edges(const PolygonMesh& m, double s)
{
    std::set<Edge> edges;
    for (const auto& [e, n] : test::count_edges(m).undirected) {
        const Vec3 &a = m.points[e[0]], &b = m.points[e[1]];
        if (on_cube_edge(a, s) && on_cube_edge(b, s) && on_cube_edge((a + b) / 2, s))
            edges.insert(e);
    }
    return edges;
}

std::set<Edge> as_set(const std::vector<Edge>& v) { return {v.begin(), v.end()}; }

TEST(SharpInputEdges, TriangulatedCubeHasItsTwelveEdges)
{
    const double s = 2.5;
    const PolygonMesh cube = test::make_cube(4, s);
    const auto sharp = sharp_input_edges(cube);
    EXPECT_EQ(sharp.size(), 12u * 4u);
    EXPECT_EQ(as_set(sharp), cube_edge_edges(cube, s));
}

TEST(SharpInputEdges, SmoothSphereHasNone)
{
    EXPECT_TRUE(sharp_input_edges(test::make_sphere(24)).empty());
}

/// A folded strip along x: ridge points (i, 0, 0), flank points (i, +-1, -tan(a_i / 2)) where the fold turns
/// by a_i, falling linearly from `first` to `last` degrees. Returns the strip and the ridge edges in order.
struct FadingRidge {
    PolygonMesh mesh;
    std::vector<Edge> ridge;
};

FadingRidge fading_ridge(int n, double first, double last)
{
    FadingRidge r;
    auto& m = r.mesh;
    for (int i = 0; i <= n; ++i) {
        const double a = (first + (last - first) * i / n) * std::numbers::pi / 180.0;
        const double drop = std::tan(a / 2);
        m.points.emplace_back(i, 0, 0);
        m.points.emplace_back(i, -1, -drop);
        m.points.emplace_back(i, 1, -drop);
    }
    for (int i = 0; i < n; ++i) {
        const int c = 3 * i, l = c + 1, rr = c + 2, c2 = c + 3, l2 = c + 4, r2 = c + 5;
        m.faces.push_back({c, l, l2});
        m.faces.push_back({c, l2, c2});
        m.faces.push_back({c, c2, r2});
        m.faces.push_back({c, r2, rr});
        r.ridge.push_back({c, c2});
    }
    return r;
}

/// The dihedral angle (degrees between the face normals) of an edge with two triangles, computed directly.
double dihedral_deg(const PolygonMesh& m, const Edge& e)
{
    std::vector<Vec3> normals;
    for (const auto& f : m.faces)
        for (std::size_t i = 0; i < 3; ++i)
            if (std::min(f[i], f[(i + 1) % 3]) == e[0] && std::max(f[i], f[(i + 1) % 3]) == e[1])
                normals.push_back((m.points[f[1]] - m.points[f[0]]).cross(m.points[f[2]] - m.points[f[0]]).normalized());
    EXPECT_EQ(normals.size(), 2u);
    return std::acos(std::clamp(normals[0].dot(normals[1]), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

TEST(SharpInputEdges, FadingRidgeIsFollowedDownToTheContinuationAngle)
{
    const FadingRidge r = fading_ridge(20, 70.0, 5.0);
    FeatureEdgeOptions o; // 40 degrees to start, 30 to continue
    // Expected: the ridge edges from the start while their own angle exceeds 30 degrees.
    std::set<Edge> expected;
    bool above_start = false;
    for (const Edge& e : r.ridge) {
        const double angle = dihedral_deg(r.mesh, e);
        if (angle > o.angle_deg)
            above_start = true;
        if (angle <= o.continue_angle_deg)
            break;
        if (above_start)
            expected.insert(e);
    }
    const auto sharp = as_set(sharp_input_edges(r.mesh, o));
    EXPECT_EQ(sharp, expected);
    ASSERT_GT(expected.size(), 3u);
    // More than the edges above 40 degrees alone: the continuation is what follows the fading part.
    o.continue_angle_deg = o.angle_deg;
    const auto strict = as_set(sharp_input_edges(r.mesh, o));
    EXPECT_LT(strict.size(), expected.size());
    for (const Edge& e : strict)
        EXPECT_GT(dihedral_deg(r.mesh, e), o.angle_deg);
}

TEST(SharpInputEdges, WeakEdgesAloneAreNotSharp)
{
    const FadingRidge r = fading_ridge(10, 35.0, 31.0); // above 30 everywhere, never above 40
    EXPECT_TRUE(sharp_input_edges(r.mesh).empty());
}

TEST(DetectFeatureEdges, CubeCageOnAFineCube)
{
    for (const double s : {1.0, 1000.0}) {
        const PolygonMesh input = test::make_cube(12, s);
        const PolygonMesh cage = test::make_cube(3, s, true);
        const auto detected = detect_feature_edges(cage, input);
        EXPECT_EQ(detected.size(), 12u * 3u) << "scale " << s;
        EXPECT_EQ(as_set(detected), cube_edge_edges(cage, s)) << "scale " << s;
    }
}

TEST(DetectFeatureEdges, CageEdgesAcrossOrBesideAFeatureAreNot)
{
    // A cage of the cube turned by 45 degrees about z: its top and bottom edges cross the input's cube
    // edges at 45 degrees, its vertical edges stand well outside the input's vertical edges.
    const PolygonMesh input = test::make_cube(12, 1.0);
    PolygonMesh cage = test::make_cube(3, 1.0, true);
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitZ()).toRotationMatrix();
    for (auto& p : cage.points)
        p = rot * (p - Vec3(0.5, 0.5, 0.5)) + Vec3(0.5, 0.5, 0.5);
    for (const auto& [a, b] : detect_feature_edges(cage, input))
        ADD_FAILURE() << "edge (" << a << ", " << b << ") at " << ((cage.points[a] + cage.points[b]) / 2).transpose()
                      << " detected";
}

TEST(DetectFeatureEdges, SmoothInputGivesNone)
{
    const PolygonMesh cage = test::quad_sphere_cage(3);
    EXPECT_TRUE(detect_feature_edges(cage, test::make_sphere(24)).empty());
}

TEST(DetectFeatureEdges, BadInputsThrow)
{
    const PolygonMesh cage = test::cube_cage(), input = test::make_cube(4);
    FeatureEdgeOptions o;
    o.angle_deg = 0;
    EXPECT_THROW(detect_feature_edges(cage, input, o), InvalidInput);
    o = {};
    o.continue_angle_deg = 50; // above angle_deg
    EXPECT_THROW(detect_feature_edges(cage, input, o), InvalidInput);
    o = {};
    o.tolerance = 0;
    EXPECT_THROW(detect_feature_edges(cage, input, o), InvalidInput);
    o = {};
    o.min_share = 1.5;
    EXPECT_THROW(detect_feature_edges(cage, input, o), InvalidInput);
    PolygonMesh bad = input;
    bad.faces[3][1] = 99999;
    EXPECT_THROW(detect_feature_edges(cage, bad), InvalidInput);
    EXPECT_THROW(sharp_input_edges(bad), InvalidInput);
}

} // namespace
} // namespace remesh
