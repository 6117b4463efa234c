// Tests of the region domains (paper Sections 4 and 5): shared samples, 2D pre-image cubics, oriented loops, angles and tangents.
#include "remesh/core/errors.h"
#include "remesh/param/domain.h"

#include "synthetic_graphs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

namespace remesh {
namespace {

constexpr double pi = std::numbers::pi;

struct Pipeline {
    test::LabeledGrid grid;
    TriMesh mesh;
    Constraints constraints;
    ParamResult result;
};

Pipeline run(test::LabeledGrid grid, double delta = 0.05, int threads = 0)
{
    Pipeline p{std::move(grid), {}, {}, {}};
    p.mesh = build_trimesh(p.grid.mesh);
    ConstraintOptions c;
    c.delta = delta;
    p.constraints = compute_constraints(p.mesh, p.grid.graph, c);
    ParamOptions options;
    options.threads = threads;
    p.result = parametrize_regions(p.mesh, p.grid.face_region, p.grid.graph, p.constraints, options);
    return p;
}

double loop_area(const DomainLoop& loop)
{
    double area = 0.0;
    for (std::size_t i = 0; i < loop.points.size(); ++i) {
        const Vec2& a = loop.points[i].uv;
        const Vec2& b = loop.points[(i + 1) % loop.points.size()].uv;
        area += 0.5 * (a.x() * b.y() - a.y() * b.x());
    }
    return area;
}

// The sample ids of the points of one curve of a loop, in loop order, both ends included.
std::vector<int> curve_samples(const DomainLoop& loop, std::size_t curve)
{
    const int begin = loop.curves[curve].first_point;
    const int end = curve + 1 < loop.curves.size() ? loop.curves[curve + 1].first_point
                                                    : static_cast<int>(loop.points.size());
    std::vector<int> ids;
    for (int i = begin; i <= end; ++i)
        ids.push_back(loop.points[i % loop.points.size()].sample);
    return ids;
}

const Vec2& vertex_uv(const RegionParam& p, int vertex)
{
    const auto it = std::find(p.vertices.begin(), p.vertices.end(), vertex);
    return p.uv[it - p.vertices.begin()];
}

TEST(ParametrizeRegions, BothRegionsOfAnArcUseTheSameSamples)
{
    auto grid = test::make_two_halves(5, 8, 1.0, 1.6);
    grid.mesh = test::lift_to_paraboloid(grid.mesh, 0.6);
    const auto p = run(grid, 0.04);
    const auto& d0 = p.result.domains[0].loops[0];
    const auto& d1 = p.result.domains[1].loops[0];
    ASSERT_EQ(d0.curves.size(), 4u);
    ASSERT_EQ(d1.curves.size(), 4u);
    // The middle arc (arc 0) is the second curve of region 0 (forward) and the last of region 1 (reversed).
    ASSERT_EQ(d0.curves[1].arc, 0);
    ASSERT_EQ(d1.curves[3].arc, 0);
    EXPECT_FALSE(d0.curves[1].reversed);
    EXPECT_TRUE(d1.curves[3].reversed);
    const auto forward = curve_samples(d0, 1);
    auto backward = curve_samples(d1, 3);
    std::reverse(backward.begin(), backward.end());
    EXPECT_EQ(forward, p.constraints.arcs[0].samples);
    EXPECT_EQ(backward, p.constraints.arcs[0].samples);
    EXPECT_GE(forward.size(), 3u);
}

TEST(ParametrizeRegions, EveryLoopListsEachConstraintPointOnceAndAnchorsAtTheirVertex)
{
    const auto p = run(test::make_frame_with_hole(9, 3, 6), 0.03);
    for (std::size_t r = 0; r < p.result.domains.size(); ++r) {
        const auto& param = p.result.params[r];
        for (const auto& loop : p.result.domains[r].loops) {
            std::vector<int> ids;
            for (const auto& pt : loop.points) {
                ids.push_back(pt.sample);
                const int vertex = p.constraints.point_vertex[pt.sample];
                if (vertex >= 0)
                    EXPECT_EQ(pt.uv, vertex_uv(param, vertex)) << "an anchor sits at its vertex's parameter position";
            }
            std::sort(ids.begin(), ids.end());
            EXPECT_EQ(std::adjacent_find(ids.begin(), ids.end()), ids.end()) << "a point listed twice in a loop";
            for (std::size_t c = 0; c < loop.curves.size(); ++c) {
                const auto samples = curve_samples(loop, c);
                const int arc = loop.curves[c].arc;
                auto expected = p.constraints.arcs[arc].samples;
                if (loop.curves[c].reversed)
                    std::reverse(expected.begin(), expected.end());
                EXPECT_EQ(samples, expected);
            }
        }
    }
}

TEST(ParametrizeRegions, PlanarRegionsCarryTheSimilarityImageOfThe3dConstraints)
{
    // On a plane LSCM is a similarity z -> a z + b, equation (1) is equivariant under it, and the 2D cubic uses
    // the 3D parameters: every 2D constraint point must be the similarity image of its 3D point.
    const auto p = run(test::make_two_halves(4, 7, 2.0, 3.5), 0.05);
    for (std::size_t r = 0; r < 2; ++r) {
        const auto& param = p.result.params[r];
        auto z = [&](int local) {
            const Vec3& q = p.grid.mesh.points[param.vertices[local]];
            return std::complex<double>(q.x(), q.y());
        };
        auto w = [&](int local) { return std::complex<double>(param.uv[local].x(), param.uv[local].y()); };
        const int i = 0, j = static_cast<int>(param.vertices.size()) - 1;
        const auto a = (w(j) - w(i)) / (z(j) - z(i));
        const auto b = w(i) - a * z(i);
        for (const auto& pt : p.result.domains[r].loops[0].points) {
            const Vec3& c = p.constraints.points[pt.sample];
            const auto image = a * std::complex<double>(c.x(), c.y()) + b;
            EXPECT_NEAR(pt.uv.x(), image.real(), 1e-9);
            EXPECT_NEAR(pt.uv.y(), image.imag(), 1e-9);
        }
    }
}

TEST(ParametrizeRegions, RegionWithAHoleHasACounterClockwiseOuterLoopAndAClockwiseHole)
{
    auto grid = test::make_frame_with_hole(10, 3, 7, 1.0);
    grid.mesh = test::lift_to_paraboloid(grid.mesh, 0.8);
    const auto p = run(grid, 0.03);
    const auto& frame = p.result.domains[0];
    ASSERT_EQ(frame.loops.size(), 2u);
    EXPECT_GT(loop_area(frame.loops[0]), 0.0);
    EXPECT_LT(loop_area(frame.loops[1]), 0.0);
    EXPECT_GT(loop_area(frame.loops[0]), -loop_area(frame.loops[1]));
    ASSERT_EQ(p.result.domains[1].loops.size(), 1u);
    EXPECT_GT(loop_area(p.result.domains[1].loops[0]), 0.0);
    for (const auto& param : p.result.params) {
        EXPECT_EQ(param.flipped, 0);
        for (const auto& t : param.triangles) {
            const Vec2 e1 = param.uv[t[1]] - param.uv[t[0]], e2 = param.uv[t[2]] - param.uv[t[0]];
            EXPECT_GT(e1.x() * e2.y() - e1.y() * e2.x(), 0.0);
        }
    }
    // The hole's corners are concave seen from the frame: two tangents each.
    int concave = 0;
    for (const auto& pt : frame.loops[1].points)
        concave += pt.tangents.size() == 2;
    EXPECT_EQ(concave, 4);
}

TEST(ParametrizeRegions, ResultsDoNotDependOnTheThreadCount)
{
    auto grid = test::make_frame_with_hole(12, 4, 8, 3.0);
    grid.mesh = test::lift_to_paraboloid(grid.mesh, 0.3);
    const auto one = run(grid, 0.03, 1);
    const auto two = run(grid, 0.03, 2);
    for (std::size_t r = 0; r < one.result.params.size(); ++r) {
        EXPECT_EQ(one.result.params[r].uv, two.result.params[r].uv);
        const auto& la = one.result.domains[r].loops;
        const auto& lb = two.result.domains[r].loops;
        ASSERT_EQ(la.size(), lb.size());
        for (std::size_t l = 0; l < la.size(); ++l)
            for (std::size_t i = 0; i < la[l].points.size(); ++i) {
                EXPECT_EQ(la[l].points[i].uv, lb[l].points[i].uv);
                EXPECT_EQ(la[l].points[i].tangents, lb[l].points[i].tangents);
            }
    }
}

TEST(ParametrizeRegions, ReusedMapsGiveTheSameResult)
{
    // Maps of an earlier run are taken for regions with the same faces; a map of a region whose faces differ
    // (here: offered under a shifted face list) is solved again. Either way the result is the fresh one.
    auto grid = test::make_frame_with_hole(12, 4, 8, 3.0);
    grid.mesh = test::lift_to_paraboloid(grid.mesh, 0.3);
    const auto fresh = run(grid, 0.03);
    std::vector<RegionParam> earlier = fresh.result.params;
    ASSERT_GE(earlier.size(), 2u);
    earlier.back().faces.pop_back(); // no longer the region's faces: must not be taken
    earlier.back().uv.assign(earlier.back().uv.size(), Vec2::Zero());
    ParamOptions options;
    options.reuse = earlier;
    const ParamResult again = parametrize_regions(fresh.mesh, fresh.grid.face_region, fresh.grid.graph, fresh.constraints, options);
    ASSERT_EQ(again.params.size(), fresh.result.params.size());
    for (std::size_t r = 0; r < again.params.size(); ++r) {
        EXPECT_EQ(again.params[r].region, static_cast<int>(r));
        EXPECT_EQ(again.params[r].faces, fresh.result.params[r].faces);
        EXPECT_EQ(again.params[r].uv, fresh.result.params[r].uv) << "region " << r;
        ASSERT_EQ(again.domains[r].loops.size(), fresh.result.domains[r].loops.size());
        for (std::size_t l = 0; l < again.domains[r].loops.size(); ++l)
            for (std::size_t i = 0; i < again.domains[r].loops[l].points.size(); ++i)
                EXPECT_EQ(again.domains[r].loops[l].points[i].uv, fresh.result.domains[r].loops[l].points[i].uv);
    }
    // A map offered for the same faces is taken as it is (not solved again): a scaled copy comes back scaled.
    std::vector<RegionParam> scaled = fresh.result.params;
    for (Vec2& uv : scaled.front().uv)
        uv *= 2.0;
    options.reuse = scaled;
    const ParamResult taken = parametrize_regions(fresh.mesh, fresh.grid.face_region, fresh.grid.graph, fresh.constraints, options);
    EXPECT_EQ(taken.params.front().uv, scaled.front().uv);
}

TEST(ParametrizeRegions, InnerSampleTangentsAreTheInwardCurveNormals)
{
    const auto p = run(test::make_two_halves(4, 6, 1.0, 1.5), 0.04);
    for (const auto& domain : p.result.domains)
        for (const auto& loop : domain.loops)
            for (std::size_t i = 0; i < loop.points.size(); ++i) {
                const auto& pt = loop.points[i];
                if (p.constraints.point_vertex[pt.sample] >= 0)
                    continue;
                // On a straight boundary the inner samples have alpha = pi and one tangent normal to the edge.
                EXPECT_NEAR(pt.alpha, pi, 1e-9);
                ASSERT_EQ(pt.tangents.size(), 1u);
                const Vec2 edge = loop.points[(i + 1) % loop.points.size()].uv - pt.uv;
                EXPECT_NEAR(pt.tangents[0].dot(edge.normalized()), 0.0, 1e-9);
                EXPECT_GT(edge.x() * pt.tangents[0].y() - edge.y() * pt.tangents[0].x(), 0.0) << "points left, inward";
            }
}

TEST(ParametrizeRegions, RejectsConstraintsOfAnotherGraph)
{
    const auto grid = test::make_two_halves(2, 2);
    const TriMesh mesh = build_trimesh(grid.mesh);
    EXPECT_THROW(parametrize_regions(mesh, grid.face_region, grid.graph, Constraints{}), InvalidInput);
}

// A synthetic domain from a list of loops.
RegionDomain synthetic(const std::vector<std::vector<Vec2>>& loops)
{
    RegionDomain d;
    for (const auto& pts : loops) {
        DomainLoop loop;
        for (const auto& q : pts)
            loop.points.push_back({q, -1, 0.0, {}});
        d.loops.push_back(loop);
    }
    assign_tangents(d);
    return d;
}

double angle_between(const Vec2& a, const Vec2& b) { return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)); }

TEST(AssignTangents, LShapeCornersGetNoneOneOrTwoTangents)
{
    // Counter-clockwise L: convex corners (pi/2 < psi) get none, the reflex corner (3pi/2) two trisecting
    // tangents, the straight midpoints one along the inward normal.
    const std::vector<Vec2> l = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}, {0, 1}};
    const auto d = synthetic({l});
    const auto& pts = d.loops[0].points;
    for (int i : {0, 2, 3, 5, 6}) {
        EXPECT_NEAR(pts[i].alpha, pi / 2, 1e-12);
        EXPECT_TRUE(pts[i].tangents.empty());
    }
    EXPECT_NEAR(pts[1].alpha, pi, 1e-12);
    ASSERT_EQ(pts[1].tangents.size(), 1u);
    EXPECT_NEAR((pts[1].tangents[0] - Vec2(0, 1)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(pts[7].alpha, pi, 1e-12);
    ASSERT_EQ(pts[7].tangents.size(), 1u);
    EXPECT_NEAR((pts[7].tangents[0] - Vec2(1, 0)).norm(), 0.0, 1e-12);

    const auto& reflex = pts[4];
    EXPECT_NEAR(reflex.alpha, 3 * pi / 2, 1e-12);
    ASSERT_EQ(reflex.tangents.size(), 2u);
    const Vec2 to_next = pts[5].uv - reflex.uv, to_prev = pts[3].uv - reflex.uv;
    EXPECT_NEAR(angle_between(reflex.tangents[0], to_next), pi / 2, 1e-12);
    EXPECT_NEAR(angle_between(reflex.tangents[1], to_prev), pi / 2, 1e-12);
    EXPECT_NEAR(angle_between(reflex.tangents[0], reflex.tangents[1]), pi / 2, 1e-12);
    // Both point into the L (the quadrant x < 1, y < 1 seen from the reflex corner (1, 1)).
    for (const auto& t : reflex.tangents) {
        EXPECT_NEAR(t.norm(), 1.0, 1e-12);
        EXPECT_LT(t.x() + t.y(), 0.0);
    }
}

TEST(AssignTangents, ModeratelyObtuseCornerGetsTheBisector)
{
    // A corner of 150 degrees: above psi (100), below the concave threshold (240): one bisecting tangent.
    const double a = 150.0 * pi / 180.0;
    const std::vector<Vec2> loop = {{0, 0}, {1, 0}, {1 + std::cos(pi - a), std::sin(pi - a)}, {0, 2}};
    const auto d = synthetic({loop});
    const auto& corner = d.loops[0].points[1];
    EXPECT_NEAR(corner.alpha, a, 1e-12);
    ASSERT_EQ(corner.tangents.size(), 1u);
    const Vec2 to_next = d.loops[0].points[2].uv - corner.uv, to_prev = d.loops[0].points[0].uv - corner.uv;
    EXPECT_NEAR(angle_between(corner.tangents[0], to_next), a / 2, 1e-12);
    EXPECT_NEAR(angle_between(corner.tangents[0], to_prev), a / 2, 1e-12);
}

TEST(AssignTangents, HoleCornersAreConcaveAndPointAwayFromTheHole)
{
    const std::vector<Vec2> outer = {{-3, -3}, {3, -3}, {3, 3}, {-3, 3}};
    const std::vector<Vec2> hole = {{-1, -1}, {-1, 1}, {1, 1}, {1, -1}}; // clockwise
    const auto d = synthetic({outer, hole});
    for (const auto& pt : d.loops[1].points) {
        EXPECT_NEAR(pt.alpha, 3 * pi / 2, 1e-12);
        ASSERT_EQ(pt.tangents.size(), 2u);
        for (const auto& t : pt.tangents) // away from the hole: outside the square [-1, 1]^2
            EXPECT_GT(std::max(std::abs(pt.uv.x() + 0.1 * t.x()), std::abs(pt.uv.y() + 0.1 * t.y())), 1.0);
    }
    for (const auto& pt : d.loops[0].points)
        EXPECT_TRUE(pt.tangents.empty());
}

} // namespace
} // namespace remesh
