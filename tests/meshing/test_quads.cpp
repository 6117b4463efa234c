// Tests of the all-quad output's split into quads and its relaxation on the surface (beyond the paper, after Section 7).
#include "remesh/core/errors.h"
#include "remesh/core/math.h"
#include "remesh/meshing/quads.h"

#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <utility>

namespace remesh {
namespace {

/// Faces per undirected edge and uses per directed edge.
struct EdgeCounts {
    std::map<std::pair<int, int>, int> undirected, directed;
};

EdgeCounts edge_counts(const PolygonMesh& m)
{
    EdgeCounts c;
    for (const auto& f : m.faces)
        for (std::size_t k = 0; k < f.size(); ++k) {
            const int a = f[k], b = f[(k + 1) % f.size()];
            ++c.undirected[{std::min(a, b), std::max(a, b)}];
            ++c.directed[{a, b}];
        }
    return c;
}

/// Convex and turning one way: each corner's cross product points along the quad's diagonal normal.
bool convex_quad(const PolygonMesh& m, const std::vector<int>& q)
{
    const Vec3 normal = (m.points[q[2]] - m.points[q[0]]).cross(m.points[q[3]] - m.points[q[1]]);
    for (int k = 0; k < 4; ++k) {
        const Vec3& p = m.points[q[k]];
        const Vec3 corner = (m.points[q[(k + 1) % 4]] - p).cross(m.points[q[(k + 3) % 4]] - p);
        if (!(corner.dot(normal) > 0.0))
            return false;
    }
    return true;
}

void expect_closed_convex_quads(const PolygonMesh& m)
{
    for (const auto& f : m.faces) {
        ASSERT_EQ(f.size(), 4u);
        EXPECT_TRUE(convex_quad(m, f));
    }
    const EdgeCounts c = edge_counts(m);
    for (const auto& [edge, count] : c.undirected)
        EXPECT_EQ(count, 2);
    for (const auto& [edge, count] : c.directed)
        EXPECT_EQ(count, 1); // orientation kept
}

TEST(QuadSplit, SphereTrianglesBecomeClosedConvexQuadsOnTheSphere)
{
    PolygonMesh m = test::make_sphere(6);
    const std::size_t triangles = m.faces.size();
    SurfaceSnap snap;
    snap.onto_surface = [](const Vec3& p) { return Vec3(p.normalized()); };
    QuadSplitOptions o;
    o.snap = &snap;
    const QuadSplitResult r = split_into_quads(m, o);
    EXPECT_EQ(m.faces.size(), 3 * triangles);
    EXPECT_EQ(r.odd_centres, static_cast<int>(triangles));
    expect_closed_convex_quads(m);
    for (const Vec3& p : m.points)
        EXPECT_NEAR(p.norm(), 1.0, 1e-12);
}

/// The closest point of the unit cube's twelve edges.
Vec3 onto_cube_edges(const Vec3& p)
{
    Vec3 best = p;
    double best_d = kInf;
    for (int axis = 0; axis < 3; ++axis)
        for (int corner = 0; corner < 4; ++corner) {
            Vec3 q;
            q[axis] = std::clamp(p[axis], 0.0, 1.0);
            q[(axis + 1) % 3] = corner & 1 ? 1.0 : 0.0;
            q[(axis + 2) % 3] = corner & 2 ? 1.0 : 0.0;
            if ((q - p).norm() < best_d)
                best_d = (q - p).norm(), best = q;
        }
    return best;
}

double distance_to_cube_edges(const Vec3& p) { return (onto_cube_edges(p) - p).norm(); }

TEST(QuadSplit, FeatureMidpointsStayOnTheFeaturesAndTheirHalvesAreFeatureEdges)
{
    PolygonMesh m = test::make_cube(3, 1.0, true);
    for (const auto& [edge, count] : edge_counts(m).undirected) { // the cube's edges: both ends on one of them
        const Vec3 mid = 0.5 * (m.points[edge.first] + m.points[edge.second]);
        if (distance_to_cube_edges(mid) < 1e-12)
            m.feature_edges.push_back({edge.first, edge.second});
    }
    ASSERT_EQ(m.feature_edges.size(), 36u);
    SurfaceSnap snap;
    snap.onto_surface = [](const Vec3& p) { return p; }; // the cube's faces are flat: midpoints lie on them
    snap.onto_feature = onto_cube_edges;
    QuadSplitOptions o;
    o.snap = &snap;
    split_into_quads(m, o);
    expect_closed_convex_quads(m);
    EXPECT_EQ(m.feature_edges.size(), 72u);
    const EdgeCounts c = edge_counts(m);
    for (const auto& [a, b] : m.feature_edges) {
        EXPECT_EQ(c.undirected.count({std::min(a, b), std::max(a, b)}), 1u); // an edge of the mesh
        EXPECT_LT(distance_to_cube_edges(m.points[a]), 1e-12);
        EXPECT_LT(distance_to_cube_edges(m.points[b]), 1e-12);
    }
}

TEST(QuadSplit, RelaxationMendsAQuadThatIsNotConvex)
{
    // A flat 3 x 3 grid of quads whose middle point is pushed across its neighbours: two quads are not convex.
    PolygonMesh m = test::make_grid(4, 4, 1.0, 1.0, true);
    PolygonMesh split = m;
    split_into_quads(split); // no snap: a plane
    int inner = -1;
    for (std::size_t v = 0; v < split.points.size(); ++v)
        if ((split.points[v] - Vec3(0.5, 0.5, 0.0)).norm() < 1e-12)
            inner = static_cast<int>(v);
    ASSERT_GE(inner, 0);
    split.points[inner] += Vec3(0.2, 0.0, 0.0);
    const auto convex = [&] {
        return std::count_if(split.faces.begin(), split.faces.end(), [&](const auto& q) { return convex_quad(split, q); });
    };
    ASSERT_LT(convex(), static_cast<long>(split.faces.size()));
    relax_quads_on_surface(split, {}, 10);
    EXPECT_EQ(convex(), static_cast<long>(split.faces.size()));
    for (const Vec3& p : split.points)
        EXPECT_EQ(p.z(), 0.0);
}

TEST(QuadSplit, APointOfTwoEdgesStaysWhereDissolvingItWouldGiveAnEdgeAThirdFace)
{
    // Two quads a v b x and b v a y share both edges of v, which the split dissolves first: they become the
    // triangles a b x and b a y. With a third face on a b (the triangle a b z, another sheet there), that edge
    // would have three faces, so v stays.
    PolygonMesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {0.5, 0.1, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}}; // a b v x y z
    m.faces = {{0, 2, 1, 3}, {1, 2, 0, 4}};
    PolygonMesh alone = m;
    EXPECT_EQ(split_into_quads(alone).dissolved, 1);
    m.faces.push_back({0, 1, 5});
    EXPECT_EQ(split_into_quads(m).dissolved, 0);
    const EdgeCounts c = edge_counts(m);
    for (const auto& [edge, count] : c.undirected)
        EXPECT_LE(count, 2);
    for (const auto& [edge, count] : c.directed)
        EXPECT_EQ(count, 1);
}

TEST(QuadSplit, RefusesAFaceOfTwoVertices)
{
    PolygonMesh m = test::make_grid(2, 2, 1.0, 1.0, true);
    m.faces.push_back({0, 1});
    EXPECT_THROW(split_into_quads(m), InvalidInput);
}

TEST(QuadSplit, ScaledJacobianIsTheSmallestCornerSine)
{
    EXPECT_NEAR(quad_scaled_jacobian({0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}), 1.0, 1e-15);
    // A rhombus of 60 degrees: sin 60.
    const Vec3 a(0, 0, 0), b(1, 0, 0), d(0.5, std::sqrt(3.0) / 2, 0);
    EXPECT_NEAR(quad_scaled_jacobian(a, b, b + d, d), std::sqrt(3.0) / 2, 1e-12);
    // A dart: one reflex corner.
    EXPECT_LT(quad_scaled_jacobian({0, 0, 0}, {2, 0, 0}, {1, 0.5, 0}, {1, 2, 0}), 0.0);
}

} // namespace
} // namespace remesh
