// Tests that bad cages and options are refused with typed errors naming the problem, before OpenSubdiv sees them.
#include "cages.h"

#include "remesh/core/errors.h"
#include "remesh/subdiv/subdiv.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace remesh {
namespace {

/// Runs subdivide and expects exception E whose message contains `needle`.
template <class E>
void expect_refused(const PolygonMesh& cage, const std::string& needle, SubdivOptions options = {})
{
    try {
        subdivide(cage, options);
        ADD_FAILURE() << "no exception; expected one mentioning '" << needle << "'";
    } catch (const E& e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "wrong exception type: " << e.what();
    }
}

TEST(ValidateCage, AcceptsClosedAndOpenManifolds)
{
    EXPECT_NO_THROW(validate_cage(test::cube_cage(1.0, true)));
    EXPECT_NO_THROW(validate_cage(test::make_grid(3, 2, 1, 1, true)));
    EXPECT_NO_THROW(validate_cage(test::make_sphere(6)));
    EXPECT_NO_THROW(validate_cage(test::t_joint_cage(true)));
}

TEST(ValidateCage, EmptyCage) { expect_refused<InvalidInput>(PolygonMesh{}, "empty"); }

TEST(ValidateCage, NonFiniteCoordinate)
{
    PolygonMesh cage = test::cube_cage();
    cage.points[3].y() = std::numeric_limits<double>::quiet_NaN();
    expect_refused<InvalidInput>(cage, "vertex 3");
}

TEST(ValidateCage, IndexOutOfRange)
{
    PolygonMesh cage = test::cube_cage();
    cage.faces[2][1] = 8;
    expect_refused<InvalidInput>(cage, "face 2");
    cage.faces[2][1] = -1;
    expect_refused<InvalidInput>(cage, "out of range");
}

TEST(ValidateCage, FaceWithTooFewVertices)
{
    PolygonMesh cage = test::cube_cage();
    cage.faces.push_back({0, 1});
    expect_refused<InvalidInput>(cage, "face 6 has 2 vertices");
}

TEST(ValidateCage, RepeatedVertexInAFace)
{
    PolygonMesh cage = test::cube_cage();
    cage.faces[4] = {cage.faces[4][0], cage.faces[4][1], cage.faces[4][0], cage.faces[4][3]};
    expect_refused<TopologyError>(cage, "face 4 uses vertex");
}

TEST(ValidateCage, NonManifoldEdge)
{
    PolygonMesh cage = test::make_grid(2, 1, 1, 1, true); // two quads sharing edge (1, 4)
    cage.points.emplace_back(0.5, 0.5, 1.0);
    cage.points.emplace_back(0.5, 0.5, 1.0);
    cage.faces.push_back({1, 4, 7, 6});
    expect_refused<TopologyError>(cage, "non-manifold edge (1, 4)");
}

TEST(ValidateCage, InconsistentOrientation)
{
    PolygonMesh cage = test::cube_cage();
    std::reverse(cage.faces[5].begin(), cage.faces[5].end());
    expect_refused<TopologyError>(cage, "inconsistent orientation");
}

TEST(ValidateCage, NonManifoldVertex)
{
    // Two cubes touching at one corner: the shared vertex has two fans.
    PolygonMesh a = test::cube_cage(1.0);
    const PolygonMesh b = test::cube_cage(1.0);
    const int offset = static_cast<int>(a.points.size());
    int corner_a = -1, corner_b = -1; // (1, 1, 1) of a and (0, 0, 0) of b, moved to touch it
    for (std::size_t v = 0; v < a.points.size(); ++v) {
        if (a.points[v].isApprox(Vec3(1, 1, 1)))
            corner_a = static_cast<int>(v);
        if (b.points[v].isZero())
            corner_b = static_cast<int>(v);
    }
    for (const auto& p : b.points)
        a.points.push_back(p + Vec3(1, 1, 1));
    for (auto f : b.faces) {
        for (int& v : f)
            v = v == corner_b ? corner_a : v + offset;
        a.faces.push_back(f);
    }
    a.points.erase(a.points.begin() + offset + corner_b); // would be unused
    for (std::size_t f = 6; f < a.faces.size(); ++f)
        for (int& v : a.faces[f])
            if (v > offset + corner_b)
                --v;
    expect_refused<TopologyError>(a, "non-manifold vertex " + std::to_string(corner_a));
}

TEST(ValidateCage, UnusedVertex)
{
    PolygonMesh cage = test::cube_cage();
    cage.points.emplace_back(5, 5, 5);
    expect_refused<InvalidInput>(cage, "vertex 8 is used by no face");
}

TEST(ValidateCage, FeatureEdgeThatIsNoEdge)
{
    PolygonMesh cage = test::make_grid(2, 2, 1, 1, true);
    cage.feature_edges = {{0, 1}, {0, 4}}; // 0-4 is a diagonal
    expect_refused<InvalidInput>(cage, "feature edge 1 (0, 4) is not an edge");
    cage.feature_edges = {{0, 9}};
    expect_refused<InvalidInput>(cage, "out of range");
}

TEST(ValidateCage, BadOptions)
{
    SubdivOptions o;
    o.levels = -1;
    expect_refused<InvalidInput>(test::cube_cage(), "levels", o);
    o.levels = 11;
    expect_refused<InvalidInput>(test::cube_cage(), "levels", o);
    o.levels = 0;
    o.limit = true;
    expect_refused<InvalidInput>(test::t_joint_cage(true), "all-quad", o);
    EXPECT_NO_THROW(subdivide(test::cube_cage(), o));
}

} // namespace
} // namespace remesh
