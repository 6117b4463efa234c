// Tests of the stitching of per-region planar meshes into one conforming mesh (paper Section 7).
#include "remesh/compose/stitch.h"

#include "remesh/core/errors.h"

#include <gtest/gtest.h>

using namespace remesh;

namespace {

/// Two unit squares side by side in z = 0 sharing the edge x = 1, which carries an inner sample at y = 0.5.
/// The left region is one pentagon (the sample is a T-joint), the right region two quads split at y = 0.5.
struct TwoRegions {
    Constraints constraints;
    RegionDomain left, right;
    RegionMesh2D left_mesh, right_mesh;

    TwoRegions()
    {
        // Constraint points: 0 (0,0) 1 (1,0) 2 (1,0.5) 3 (1,1) 4 (0,1) 5 (2,0) 6 (2,0.5) 7 (2,1).
        const std::vector<Vec2> p = {{0, 0}, {1, 0}, {1, 0.5}, {1, 1}, {0, 1}, {2, 0}, {2, 0.5}, {2, 1}};
        for (const Vec2& q : p)
            constraints.points.emplace_back(q.x(), q.y(), 0.0);
        ArcConstraint shared;
        shared.samples = {1, 2, 3};
        constraints.arcs.push_back(shared);
        left = domain(0, {0, 1, 2, 3, 4}, p);
        right = domain(1, {1, 5, 6, 7, 3, 2}, p);
        left_mesh = boundary_mesh(left);
        left_mesh.faces = {{0, 1, 2, 3, 4}};
        right_mesh = boundary_mesh(right);
        right_mesh.faces = {{0, 1, 2, 5}, {5, 2, 3, 4}};
    }

    static RegionDomain domain(int region, const std::vector<int>& ids, const std::vector<Vec2>& p)
    {
        RegionDomain d;
        d.region = region;
        d.loops.resize(1);
        for (int id : ids) {
            BoundaryPoint b;
            b.uv = p[id];
            b.sample = id;
            d.loops[0].points.push_back(b);
        }
        return d;
    }

    static RegionMesh2D boundary_mesh(const RegionDomain& d)
    {
        RegionMesh2D m;
        for (std::size_t i = 0; i < d.loops[0].points.size(); ++i)
            m.points.push_back({d.loops[0].points[i].uv, 0, static_cast<int>(i)});
        return m;
    }

    std::vector<LiftedRegion> lifted() const
    {
        std::vector<LiftedRegion> out(2);
        out[0] = {&left, &left_mesh, {}};
        out[1] = {&right, &right_mesh, {}};
        return out;
    }
};

} // namespace

TEST(Stitch, SharedSamplesBecomeOneVertex)
{
    TwoRegions t;
    const PolygonMesh m = stitch_regions(t.constraints, SegmentationGraph{}, t.lifted());
    EXPECT_EQ(m.faces.size(), 3u);
    EXPECT_EQ(m.points.size(), 8u); // every constraint point once
    EXPECT_EQ(count_non_manifold_edges(m), 0);
    // The outline of the 2 x 1 rectangle: 2 + 2 (bottom, top) + 2 (right side: two edges) + 1 (left) = 7... count directly.
    EXPECT_EQ(count_boundary_edges(m), 7);
    // The T-joint sample (1, 0.5) is a vertex of all three faces.
    int uses = 0;
    for (const auto& f : m.faces)
        for (int v : f)
            uses += m.points[v].isApprox(Vec3(1, 0.5, 0));
    EXPECT_EQ(uses, 3);
    ASSERT_EQ(m.face_region.size(), 3u);
    EXPECT_EQ(m.face_region[0], 0);
    EXPECT_EQ(m.face_region[1], 1);
}

TEST(Stitch, FeatureArcGivesFeatureEdges)
{
    TwoRegions t;
    StitchOptions opt;
    opt.feature_arc = {true};
    const PolygonMesh m = stitch_regions(t.constraints, SegmentationGraph{}, t.lifted(), opt);
    ASSERT_EQ(m.feature_edges.size(), 2u);
    for (const auto& e : m.feature_edges) {
        EXPECT_DOUBLE_EQ(m.points[e[0]].x(), 1.0);
        EXPECT_DOUBLE_EQ(m.points[e[1]].x(), 1.0);
    }
}

TEST(Stitch, TwoRegionsCuttingOffTheSameSampleCancel)
{
    // Both regions cut off the shared sample 2 = (1, 0.5) by a chord 1 - 3: the two triangles (1, 2, 3) and
    // (3, 2, 1) would close up into a pillow on the chord. Stitching drops both; the quad and the pentagon
    // beside the chord share it in opposite directions.
    TwoRegions t;
    t.left_mesh.faces = {{1, 2, 3}, {0, 1, 3, 4}};          // local ids = global ids 0..4
    t.right_mesh.faces = {{4, 5, 0}, {0, 1, 2, 3, 4}};       // local: 0=1 1=5 2=6 3=7 4=3 5=2
    StitchOptions opt;
    opt.feature_arc = {true};
    const PolygonMesh m = stitch_regions(t.constraints, SegmentationGraph{}, t.lifted(), opt);
    EXPECT_EQ(count_non_manifold_edges(m), 0);
    ASSERT_EQ(m.faces.size(), 2u);
    EXPECT_EQ(m.faces[0].size() + m.faces[1].size(), 9u);
    EXPECT_EQ(m.points.size(), 7u); // the cut-off sample is gone
    for (const Vec3& p : m.points)
        EXPECT_FALSE(p.isApprox(Vec3(1, 0.5, 0)));
    // The feature chain 1 - 2 - 3 of the shared arc is rejoined as the chord.
    ASSERT_EQ(m.feature_edges.size(), 1u);
    EXPECT_DOUBLE_EQ(m.points[m.feature_edges[0][0]].x(), 1.0);
    EXPECT_DOUBLE_EQ(m.points[m.feature_edges[0][1]].x(), 1.0);
    EXPECT_EQ(count_boundary_edges(m), 7); // the outline: 0-1, 1-5, 5-6, 6-7, 7-3, 3-4, 4-0
}

TEST(Stitch, ShortEdgesCollapse)
{
    // Move the shared sample 2 next to sample 3: the edge 2 - 3 (length 0.001) collapses, the left pentagon
    // becomes a quad, the right upper quad a triangle, and the two samples meet halfway.
    TwoRegions t;
    t.constraints.points[2] = Vec3(1, 0.999, 0);
    StitchOptions opt;
    opt.collapse_length = 0.01;
    const PolygonMesh m = stitch_regions(t.constraints, SegmentationGraph{}, t.lifted(), opt);
    EXPECT_EQ(count_non_manifold_edges(m), 0);
    EXPECT_EQ(m.points.size(), 7u);
    std::vector<std::size_t> sizes;
    for (const auto& f : m.faces)
        sizes.push_back(f.size());
    std::sort(sizes.begin(), sizes.end());
    EXPECT_EQ(sizes, (std::vector<std::size_t>{3, 4, 4}));
    int near_top = 0;
    for (const Vec3& p : m.points)
        if ((p - Vec3(1, 1, 0)).norm() < 0.01) {
            ++near_top;
            EXPECT_NEAR(p.y(), 0.9995, 1e-12);
        }
    EXPECT_EQ(near_top, 1);
    // Without the option nothing collapses.
    EXPECT_EQ(stitch_regions(t.constraints, SegmentationGraph{}, t.lifted()).points.size(), 8u);
}

TEST(Stitch, FoldedQuadsAreSplitAlongTheGoodDiagonal)
{
    // Quad 0-3 has a reflex corner at (0.6, 0.3): only the diagonal through it leaves two counter-clockwise
    // triangles. The convex unit square 4-7 is left alone.
    PolygonMesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0.6, 0.3, 0}, {2, 0, 0}, {3, 0, 0}, {3, 1, 0}, {2, 1, 0}};
    m.faces = {{0, 1, 2, 3}, {4, 5, 6, 7}};
    m.face_region = {0, 1};
    EXPECT_EQ(split_folded_quads(m), 1);
    ASSERT_EQ(m.faces.size(), 3u);
    EXPECT_EQ(m.faces[1], (std::vector<int>{4, 5, 6, 7}));
    for (const int f : {0, 2}) {
        ASSERT_EQ(m.faces[f].size(), 3u);
        const auto& t = m.faces[f];
        const Vec3 n = (m.points[t[1]] - m.points[t[0]]).cross(m.points[t[2]] - m.points[t[0]]);
        EXPECT_GT(n.z(), 0.0);
        EXPECT_EQ(m.face_region[f], 0);
    }
    EXPECT_EQ(count_non_manifold_edges(m), 0);
    EXPECT_EQ(split_folded_quads(m), 0); // nothing left to split
}

TEST(Stitch, InconsistentOrientationIsRefused)
{
    TwoRegions t;
    // Reverse the right region's faces: the shared edges are then used twice in the same direction.
    for (auto& f : t.right_mesh.faces)
        std::reverse(f.begin(), f.end());
    EXPECT_THROW(stitch_regions(t.constraints, SegmentationGraph{}, t.lifted()), TopologyError);
}

TEST(Stitch, EdgeCounts)
{
    PolygonMesh m;
    m.points = {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
    m.faces = {{0, 1, 2}, {0, 2, 3}, {0, 2, 1}};
    // Edge 0-2 is in three faces; 0->1->2 and 0->2->1 use edges in both directions.
    EXPECT_GT(count_non_manifold_edges(m), 0);
}

namespace {

/// Two regions that both join samples 0 and 2 by a chord inside them (two regions meeting along two arcs at a narrow
/// place): a square 0 1 2 3 split by the chord 0 - 2 in each.
TEST(SeparateSharedChords, TheSecondRegionsChordGetsALiftedMidpoint)
{
    std::vector<RegionDomain> domains(2);
    std::vector<RegionMesh2D> meshes(2);
    const std::vector<Vec2> corners = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int r = 0; r < 2; ++r) {
        domains[r].region = r;
        domains[r].loops.resize(1);
        for (int i = 0; i < 4; ++i) {
            BoundaryPoint p;
            p.uv = corners[i];
            p.sample = r == 0 ? i : (4 - i) % 4; // the second region walks the samples the other way
            domains[r].loops[0].points.push_back(p);
            meshes[r].points.push_back({corners[i], 0, i});
        }
        meshes[r].faces = {{0, 1, 2}, {0, 2, 3}};
    }
    std::vector<LiftedRegion> lifted(2);
    std::vector<RegionMesh2D*> pointers;
    for (int r = 0; r < 2; ++r) {
        lifted[r].domain = &domains[r];
        lifted[r].mesh = &meshes[r];
        for (const Vec2& c : corners)
            lifted[r].positions.emplace_back(c.x(), c.y(), r);
        pointers.push_back(&meshes[r]);
    }
    std::vector<std::pair<int, Vec2>> lifts;
    const int added = separate_shared_chords(pointers, lifted, [&](int r, const Vec2& uv) {
        lifts.emplace_back(r, uv);
        return Vec3(uv.x(), uv.y(), 10.0 + r);
    });
    EXPECT_EQ(added, 1);
    ASSERT_EQ(lifts.size(), 1u);
    EXPECT_EQ(lifts[0].first, 1);
    EXPECT_TRUE(lifts[0].second.isApprox(Vec2(0.5, 0.5)));
    EXPECT_EQ(meshes[0].faces, (std::vector<std::vector<int>>{{0, 1, 2}, {0, 2, 3}})); // the first keeps its chord
    ASSERT_EQ(meshes[1].points.size(), 5u);
    EXPECT_EQ(meshes[1].points[4].loop, -1);
    EXPECT_EQ(lifted[1].positions.size(), 5u);
    EXPECT_EQ(meshes[1].faces, (std::vector<std::vector<int>>{{0, 1, 2, 4}, {0, 4, 2, 3}}));
}

TEST(SeparateSharedChords, ArcSidesAreLeftAlone)
{
    // The same two squares without chords: their shared sides are used once per region and stay.
    std::vector<RegionDomain> domains(2);
    std::vector<RegionMesh2D> meshes(2);
    std::vector<LiftedRegion> lifted(2);
    std::vector<RegionMesh2D*> pointers;
    for (int r = 0; r < 2; ++r) {
        domains[r].loops.resize(1);
        for (int i = 0; i < 4; ++i) {
            BoundaryPoint p;
            p.sample = r == 0 ? i : (4 - i) % 4;
            domains[r].loops[0].points.push_back(p);
            meshes[r].points.push_back({Vec2(i, 0), 0, i});
        }
        meshes[r].faces = {{0, 1, 2, 3}};
        lifted[r].domain = &domains[r];
        lifted[r].mesh = &meshes[r];
        lifted[r].positions.assign(4, Vec3::Zero());
        pointers.push_back(&meshes[r]);
    }
    EXPECT_EQ(separate_shared_chords(pointers, lifted, [](int, const Vec2&) { return Vec3::Zero(); }), 0);
    EXPECT_EQ(meshes[1].faces, (std::vector<std::vector<int>>{{0, 1, 2, 3}}));
}

} // namespace
