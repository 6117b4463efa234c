// Tests of the defect reduction of a stitched mesh: merges and diagonal splits that lower the count of irregular faces and vertices (beyond the paper).
#include "remesh/core/errors.h"
#include "remesh/core/math.h"
#include "remesh/meshing/meshing.h"
#include "remesh/meshing/near_surface.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

namespace remesh {
namespace {

/// Faces of size other than 4 plus vertices of other than 4 distinct neighbours, counted from scratch.
int count_defects(const PolygonMesh& m)
{
    std::map<int, std::set<int>> neighbours;
    int faces = 0;
    for (const auto& f : m.faces) {
        faces += f.size() != 4;
        for (std::size_t k = 0; k < f.size(); ++k) {
            neighbours[f[k]].insert(f[(k + 1) % f.size()]);
            neighbours[f[(k + 1) % f.size()]].insert(f[k]);
        }
    }
    int vertices = 0;
    for (const auto& [v, n] : neighbours)
        vertices += n.size() != 4;
    return faces + vertices;
}

std::set<std::pair<int, int>> edges_of(const PolygonMesh& m)
{
    std::set<std::pair<int, int>> edges;
    for (const auto& f : m.faces)
        for (std::size_t k = 0; k < f.size(); ++k)
            edges.insert(std::minmax(f[k], f[(k + 1) % f.size()]));
    return edges;
}

/// The (n + 1) x (n + 1) grid of unit squares in the plane z = 0; vertex (i, j) is j * (n + 1) + i.
PolygonMesh grid(int n)
{
    PolygonMesh m;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            m.points.emplace_back(i, j, 0.0);
    const auto id = [n](int i, int j) { return j * (n + 1) + i; };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    return m;
}

/// A 4 x 4 grid with a T-joint v (the last point) at the middle of the edge (1,2) - (2,2): the square below becomes
/// a pentagon through v, the one above is cut from v to (2,3) into a triangle and a quad.
PolygonMesh grid_with_t_joint()
{
    PolygonMesh m = grid(4);
    const auto id = [](int i, int j) { return j * 5 + i; };
    const int v = static_cast<int>(m.points.size());
    m.points.emplace_back(1.5, 2.0, 0.0);
    m.faces[1 * 4 + 1] = {id(1, 1), id(2, 1), id(2, 2), v, id(1, 2)};
    m.faces[2 * 4 + 1] = {v, id(2, 2), id(2, 3)};
    m.faces.push_back({id(2, 3), id(1, 3), id(1, 2), v});
    return m;
}

TEST(ReduceDefects, TwoTrianglesOfAGridSquareBecomeItsQuadAgain)
{
    // The middle square of a 3 x 3 grid cut along its diagonal: two triangles and two interior vertices of valence 5.
    PolygonMesh m = grid(3);
    m.faces[4] = {5, 6, 10};
    m.faces.push_back({5, 10, 9});
    const PolygonMesh before = m;
    const DefectResult r = reduce_defects(m);
    EXPECT_EQ(r.merges, 1);
    EXPECT_EQ(r.splits, 0);
    EXPECT_EQ(r.defects_removed, count_defects(before) - count_defects(m));
    EXPECT_EQ(count_defects(before) - count_defects(m), 4); // two triangles, two vertices of valence 5
    EXPECT_EQ(edges_of(m), edges_of(grid(3)));
    EXPECT_EQ(m.points, before.points);
}

TEST(ReduceDefects, TwoQuadsJoinedAlongTheWrongDiagonalAreRotatedBack)
{
    // Squares (2, 2) and (3, 2) of a 5 x 5 grid replaced by the two quads that split their union, the hexagon
    // (2,2) (3,2) (4,2) (4,3) (3,3) (2,3), along (2,2) - (4,3): its ends have 5 edges, (3,2) and (3,3) three. The
    // rotation back to (3,2) - (3,3) makes all four regular.
    PolygonMesh m = grid(5);
    const auto id = [](int i, int j) { return j * 6 + i; };
    m.faces[12] = {id(2, 2), id(3, 2), id(4, 2), id(4, 3)};
    m.faces[13] = {id(4, 3), id(3, 3), id(2, 3), id(2, 2)};
    const PolygonMesh before = m;
    const DefectResult r = reduce_defects(m);
    EXPECT_EQ(r.rotations, 1);
    EXPECT_EQ(r.merges + r.splits, 0);
    EXPECT_EQ(r.defects_removed, count_defects(before) - count_defects(m));
    EXPECT_EQ(count_defects(before) - count_defects(m), 4);
    EXPECT_EQ(edges_of(m), edges_of(grid(5)));
}

TEST(ReduceDefects, TJointShiftDissolvesTheTJointAndRestoresTheGrid)
{
    // Removing v - (2,3) and dissolving v gives the grid back: two odd faces, v (3 edges) and (2,3) (5 edges) fewer.
    PolygonMesh m = grid_with_t_joint();
    const auto id = [](int i, int j) { return j * 5 + i; };
    m.feature_edges.push_back({id(0, 2), id(1, 2)}); // elsewhere: kept as it is
    const PolygonMesh before = m;
    const DefectResult r = reduce_defects(m);
    EXPECT_EQ(r.shifts, 1);
    EXPECT_EQ(r.vertices_removed, 1);
    EXPECT_EQ(r.defects_removed, count_defects(before) - count_defects(m));
    EXPECT_EQ(r.defects_removed, 4);
    const PolygonMesh g = grid(4);
    EXPECT_EQ(m.points, g.points);
    EXPECT_EQ(edges_of(m), edges_of(g));
    ASSERT_EQ(m.feature_edges.size(), 1u);
    EXPECT_EQ(std::minmax(m.feature_edges[0][0], m.feature_edges[0][1]), std::minmax(id(0, 2), id(1, 2)));
}

TEST(ReduceDefects, TJointShiftJoinsTheFeatureThroughIt)
{
    // The same T-joint on a feature line (1,2) - v - (2,2): the feature becomes the edge (1,2) - (2,2).
    PolygonMesh m = grid_with_t_joint();
    const auto id = [](int i, int j) { return j * 5 + i; };
    const int v = static_cast<int>(m.points.size()) - 1;
    m.feature_edges = {{id(1, 2), v}, {v, id(2, 2)}};
    EXPECT_EQ(reduce_defects(m).shifts, 1);
    ASSERT_EQ(m.feature_edges.size(), 1u);
    EXPECT_EQ(std::minmax(m.feature_edges[0][0], m.feature_edges[0][1]), std::minmax(id(1, 2), id(2, 2)));
    // A feature on one side only would end at the dissolved vertex: no shift there (without the lookahead, none
    // at all), and with the lookahead the feature edge still ends at v's point.
    PolygonMesh half = grid_with_t_joint();
    half.feature_edges = {{id(1, 2), v}};
    DefectOptions direct;
    direct.lookahead_passes = 0;
    PolygonMesh half_direct = half;
    EXPECT_EQ(reduce_defects(half_direct, direct).shifts, 0);
    reduce_defects(half);
    ASSERT_EQ(half.feature_edges.size(), 1u);
    const auto [a, b] = half.feature_edges[0];
    const Vec3 at_v(1.5, 2.0, 0.0);
    EXPECT_TRUE(half.points[a] == at_v || half.points[b] == at_v);
    EXPECT_TRUE(edges_of(half).count(std::minmax(a, b)));
}

TEST(ReduceDefects, AVertexOfTwoEdgesIsDissolved)
{
    // A vertex v in the middle of the edge (1,1) - (2,1) of a 3 x 3 grid makes both squares beside it pentagons.
    PolygonMesh m = grid(3);
    const auto id = [](int i, int j) { return j * 4 + i; };
    const int v = static_cast<int>(m.points.size());
    m.points.emplace_back(1.5, 1.0, 0.0);
    m.faces[0 * 3 + 1] = {id(1, 0), id(2, 0), id(2, 1), v, id(1, 1)};
    m.faces[1 * 3 + 1] = {id(1, 1), v, id(2, 1), id(2, 2), id(1, 2)};
    const PolygonMesh before = m;
    const DefectResult r = reduce_defects(m);
    EXPECT_EQ(r.dissolved, 1);
    EXPECT_EQ(r.vertices_removed, 1);
    EXPECT_EQ(r.defects_removed, 3);
    EXPECT_EQ(r.defects_removed, count_defects(before) - count_defects(m));
    EXPECT_EQ(m.points, grid(3).points);
    EXPECT_EQ(edges_of(m), edges_of(grid(3)));
}

TEST(ReduceDefects, QuadWithTwoTJointsOnNeighbouringSidesLosesBoth)
{
    // The square (0,0)-(2,2) with T-joints at (1,0) and (2,1), which the quads below and to the right of it end at:
    // a hexagon beside two vertices of valence 3. The diagonal between them leaves a triangle and a pentagon.
    PolygonMesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {2, 2, 0}, {0, 2, 0},  // 0-5: the hexagon
                {0, -1, 0}, {1, -1, 0}, {2, -1, 0}, {3, 0, 0}, {3, 1, 0}, {3, 2, 0}}; // 6-11
    m.faces = {{0, 1, 2, 3, 4, 5}, {6, 7, 1, 0}, {7, 8, 2, 1}, {2, 9, 10, 3}, {3, 10, 11, 4}};
    const PolygonMesh before = m;
    const DefectResult r = reduce_defects(m);
    EXPECT_EQ(r.splits, 1); // no move changes a vertex on the mesh boundary (of 2 or 3 edges there)
    EXPECT_EQ(r.merges + r.rotations, 0);
    EXPECT_EQ(r.defects_removed, count_defects(before) - count_defects(m));
    EXPECT_GT(r.defects_removed, 0);
    EXPECT_TRUE(edges_of(m).count({1, 3}));
    for (const auto& f : m.faces)
        EXPECT_LE(f.size(), 5u);
    // Every quad the split makes is convex: no quad has the corner of 180 degrees at (1, 0) or (2, 1).
    EXPECT_FALSE(edges_of(m).count({0, 3}));
    EXPECT_FALSE(edges_of(m).count({1, 4}));
}

TEST(ReduceDefects, FeatureAndBoundaryEdgesStay)
{
    PolygonMesh m = grid(3);
    m.faces[4] = {5, 6, 10};
    m.faces.push_back({5, 10, 9});
    m.feature_edges.push_back({10, 5});
    const PolygonMesh before = m;
    EXPECT_EQ(reduce_defects(m).merges, 0);
    EXPECT_EQ(edges_of(m), edges_of(before));
    // A boundary edge has one face: nothing to merge across. A corner square cut into two triangles has its
    // diagonal's ends on the boundary with two and three edges; removing it would leave them fewer than three.
    PolygonMesh corner = grid(2);
    corner.faces[0] = {0, 1, 4};
    corner.faces.push_back({0, 4, 3});
    const PolygonMesh corner_before = corner;
    EXPECT_EQ(reduce_defects(corner).merges, 0);
    EXPECT_EQ(corner.faces, corner_before.faces);
}

TEST(ReduceDefects, SharpBendsAndFoldedResultsAreRefused)
{
    // The two triangles of the middle square, one of them folded up by 90 degrees around the diagonal.
    PolygonMesh m = grid(3);
    m.faces[4] = {5, 6, 10};
    m.faces.push_back({5, 10, 9});
    m.points[9] = Vec3(1.5, 1.5, 1.0);
    DefectOptions o;
    o.max_dihedral_deg = 40.0;
    EXPECT_EQ(reduce_defects(m, o).merges, 0);
    o.max_dihedral_deg = 179.0; // allowed by the bend, but the merged quad's corner at 9 is no longer convex
    PolygonMesh n = m;
    n.points[9] = Vec3(1.6, 1.4, 0.0); // the corner at 9 pushed across the diagonal: the union is not convex
    EXPECT_EQ(reduce_defects(n, o).merges, 0);
}

TEST(ReduceDefects, TrianglesTradedForIrregularVerticesOnlyWhenQuadsArePreferred)
{
    // A unit cube with one side cut along its diagonal: two triangles, the diagonal's ends of valence 4, the other
    // six corners of valence 3. Merging the triangles removes two irregular faces and makes those two ends irregular
    // (3 edges): the same count, fewer irregular faces. Every other edge bends by 90 degrees.
    PolygonMesh cube;
    for (int k = 0; k < 8; ++k)
        cube.points.emplace_back(k & 1, (k >> 1) & 1, (k >> 2) & 1);
    cube.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7}, {1, 7, 5}};
    const auto irregular_faces = [](const PolygonMesh& m) {
        return std::count_if(m.faces.begin(), m.faces.end(), [](const auto& f) { return f.size() != 4; });
    };
    DefectOptions o;
    o.prefer_quads = false;
    PolygonMesh kept = cube;
    const DefectResult none = reduce_defects(kept, o);
    EXPECT_EQ(none.merges + none.rotations + none.splits + none.shifts + none.dissolved, 0);
    EXPECT_EQ(kept.faces, cube.faces);

    o.prefer_quads = true;
    PolygonMesh merged = cube;
    const DefectResult r = reduce_defects(merged, o);
    EXPECT_EQ(r.merges, 1);
    EXPECT_EQ(r.defects_removed, 0);
    EXPECT_EQ(r.defects_removed, count_defects(cube) - count_defects(merged));
    EXPECT_EQ(r.face_defects_removed, irregular_faces(cube) - irregular_faces(merged));
    EXPECT_EQ(irregular_faces(merged), 0);
    EXPECT_EQ(merged.faces.size(), 6u);
}

TEST(ReduceDefects, AMergeThatLeavesTheSurfaceIsRefused)
{
    // The two triangles of the middle square of a 3 x 3 grid, its corner 6 raised by 0.5: the merged quad's diagonal
    // 6 - 9 passes 0.25 above the old diagonal 5 - 10, at least 0.2 from both triangles (the distance to the tilted
    // one's plane is 0.25 / sqrt(1.5)).
    PolygonMesh m = grid(3);
    m.faces[4] = {5, 6, 10};
    m.faces.push_back({5, 10, 9});
    m.points[6].z() = 0.5;
    const Vec3 midpoint = 0.5 * (m.points[6] + m.points[9]);
    const Vec3 tilted = (m.points[6] - m.points[5]).cross(m.points[10] - m.points[5]).normalized();
    ASSERT_GT(std::abs(tilted.dot(midpoint - m.points[5])), 0.2);
    ASSERT_GT(midpoint.z(), 0.2);
    DefectOptions o;
    o.max_surface_distance = 0.1;
    PolygonMesh refused = m;
    EXPECT_EQ(reduce_defects(refused, o).merges, 0);
    EXPECT_EQ(refused.faces, m.faces);
    o.max_surface_distance = 0.3; // every sample of the quad lies within 0.25 of the triangles
    PolygonMesh made = m;
    EXPECT_EQ(reduce_defects(made, o).merges, 1);
    EXPECT_EQ(edges_of(made), edges_of(grid(3)));
}

TEST(ReduceDefects, AGivenSurfaceBoundsTheMovesAndTheirOrientation)
{
    // The two triangles of the middle square of a flat 3 x 3 grid, and as the surface the same grid 0.05 above it
    // (triangulated): the merged quad lies 0.05 from it, so a radius of 0.1 lets it be made and one of 0.01 does
    // not; the surface turned upside down refuses it too (the quad would point against it).
    PolygonMesh m = grid(3);
    m.faces[4] = {5, 6, 10};
    m.faces.push_back({5, 10, 9});
    PolygonMesh above = grid(3);
    for (Vec3& p : above.points)
        p.z() = 0.05;
    PolygonMesh triangles;
    triangles.points = above.points;
    for (const auto& f : above.faces) {
        triangles.faces.push_back({f[0], f[1], f[2]});
        triangles.faces.push_back({f[0], f[2], f[3]});
    }
    PolygonMesh flipped = triangles;
    for (auto& f : flipped.faces)
        std::swap(f[1], f[2]);
    const TriMesh surface = build_trimesh(triangles), upside_down = build_trimesh(flipped);
    const auto merges = [&](const TriMesh& s, double radius) {
        const NearSurface near(s, radius);
        DefectOptions o;
        o.surface = &near;
        PolygonMesh copy = m;
        return reduce_defects(copy, o).merges;
    };
    EXPECT_EQ(merges(surface, 0.1), 1);
    EXPECT_EQ(merges(surface, 0.01), 0);
    EXPECT_EQ(merges(upside_down, 0.1), 0);
}

TEST(ReduceDefects, RejectsBadOptionsAndIndices)
{
    PolygonMesh m = grid(1);
    DefectOptions o;
    o.min_angle_deg = 200.0;
    EXPECT_THROW(reduce_defects(m, o), InvalidInput);
    o = {};
    o.max_face_size = 2;
    EXPECT_THROW(reduce_defects(m, o), InvalidInput);
    o = {};
    o.max_surface_distance = 0.0;
    EXPECT_THROW(reduce_defects(m, o), InvalidInput);
    o = {};
    o.lookahead_depth = 3;
    EXPECT_THROW(reduce_defects(m, o), InvalidInput);
    m.faces[0][2] = 99;
    EXPECT_THROW(reduce_defects(m), InvalidInput);
}

} // namespace
} // namespace remesh
