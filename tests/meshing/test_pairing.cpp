// Tests of the joining of neighbouring triangles and pentagons into quads (beyond the paper's Section 7).
#include "remesh/core/element_energy.h"
#include "remesh/core/errors.h"
#include "remesh/meshing/meshing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <map>
#include <set>

namespace remesh {
namespace {

RegionMesh2D make_mesh(const std::vector<Vec2>& uv, std::vector<std::vector<int>> faces, const std::set<int>& interior = {})
{
    RegionMesh2D m;
    for (std::size_t i = 0; i < uv.size(); ++i) {
        MeshPoint2D p;
        p.uv = uv[i];
        if (!interior.count(static_cast<int>(i)))
            p.loop = 0, p.index = static_cast<int>(i);
        m.points.push_back(p);
    }
    m.faces = std::move(faces);
    return m;
}

double area(const RegionMesh2D& m)
{
    double a = 0.0;
    for (const auto& f : m.faces) {
        std::vector<Vec2> p;
        for (int v : f)
            p.push_back(m.points[v].uv);
        a += signed_area(std::span<const Vec2>(p));
    }
    return a;
}

double energy(const RegionMesh2D& m, const ElementEnergyOptions& o)
{
    double e = 0.0;
    for (const auto& f : m.faces) {
        std::vector<Vec2> p;
        for (int v : f)
            p.push_back(m.points[v].uv);
        e += element_energy(std::span<const Vec2>(p), o).energy;
    }
    return e;
}

/// Directed edges that only one face has: the region's boundary.
std::set<std::pair<int, int>> boundary_edges(const RegionMesh2D& m)
{
    std::map<std::pair<int, int>, int> count;
    for (const auto& f : m.faces)
        for (std::size_t k = 0; k < f.size(); ++k)
            ++count[{std::min(f[k], f[(k + 1) % f.size()]), std::max(f[k], f[(k + 1) % f.size()])}];
    std::set<std::pair<int, int>> b;
    for (const auto& f : m.faces)
        for (std::size_t k = 0; k < f.size(); ++k) {
            const std::pair<int, int> e{std::min(f[k], f[(k + 1) % f.size()]), std::max(f[k], f[(k + 1) % f.size()])};
            if (count[e] == 1)
                b.insert({f[k], f[(k + 1) % f.size()]});
        }
    return b;
}

/// `m` consists of `count` quads with the area and the boundary edges of `before`.
void expect_quads_covering(const RegionMesh2D& m, const RegionMesh2D& before, std::size_t count)
{
    ASSERT_EQ(m.faces.size(), count);
    for (const auto& f : m.faces)
        EXPECT_EQ(f.size(), 4u);
    EXPECT_NEAR(area(m), area(before), 1e-12);
    EXPECT_EQ(boundary_edges(m), boundary_edges(before));
}

/// Whether `face` is the cycle `cycle` (any rotation, same orientation).
bool same_cycle(std::vector<int> face, const std::vector<int>& cycle)
{
    for (std::size_t r = 0; r < face.size(); ++r) {
        if (face == cycle)
            return true;
        std::rotate(face.begin(), face.begin() + 1, face.end());
    }
    return false;
}

// A 2 x 1 rectangle with the midpoints of its long sides, cut from (1, 0) to (0, 1): a triangle and a pentagon.
const std::vector<Vec2> kRectangle = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}};

TEST(Pairing, TriangleAndPentagonBecomeTwoSquares)
{
    for (double s : {1e-3, 1.0, 1e3}) {
        std::vector<Vec2> uv;
        for (const Vec2& p : kRectangle)
            uv.push_back(s * p);
        RegionMesh2D m = make_mesh(uv, {{0, 1, 5}, {1, 2, 3, 4, 5}});
        const RegionMesh2D before = m;
        const PairingOptions opt;
        const PairingResult r = pair_irregular_faces(m, opt);
        EXPECT_EQ(r.pairs, 1);
        ASSERT_EQ(m.faces.size(), 2u);
        for (const auto& f : m.faces)
            EXPECT_TRUE(same_cycle(f, {0, 1, 4, 5}) || same_cycle(f, {1, 2, 3, 4})) << s;
        EXPECT_EQ(m.points.size(), before.points.size());
        EXPECT_NEAR(area(m), area(before), 1e-12 * s * s);
        EXPECT_EQ(boundary_edges(m), boundary_edges(before));
        EXPECT_NEAR(energy(m, opt.energy), 0.0, 1e-9); // two squares
        EXPECT_LT(energy(m, opt.energy), energy(before, opt.energy));
    }
}

TEST(Pairing, QuadWithTwoOppositeTJointsIsSplitAlongThem)
{
    // The 2 x 1 rectangle as one face: a quad with T-joints at (1, 0) and (1, 1). Its split into two squares rates 0
    // against 2 w_t; the diagonal joins the T-joints.
    RegionMesh2D m = make_mesh(kRectangle, {{0, 1, 2, 3, 4, 5}});
    const RegionMesh2D before = m;
    const PairingOptions opt;
    const PairingResult r = pair_irregular_faces(m, opt);
    EXPECT_EQ(r.pairs, 0);
    EXPECT_EQ(r.splits, 1);
    ASSERT_EQ(m.faces.size(), 2u);
    for (const auto& f : m.faces)
        EXPECT_TRUE(same_cycle(f, {0, 1, 4, 5}) || same_cycle(f, {1, 2, 3, 4}));
    EXPECT_NEAR(area(m), area(before), 1e-12);
    EXPECT_EQ(boundary_edges(m), boundary_edges(before));
    EXPECT_LT(energy(m, opt.energy), energy(before, opt.energy));
}

TEST(Pairing, HexagonWithoutTJointsIsSplitIntoTwoQuads)
{
    // A regular hexagon has no T-joint: it is rated with the high-valence penalty, and either long diagonal splits
    // it into two trapezoids of far less energy.
    std::vector<Vec2> uv;
    for (int k = 0; k < 6; ++k)
        uv.emplace_back(std::cos(k * std::numbers::pi / 3), std::sin(k * std::numbers::pi / 3));
    RegionMesh2D m = make_mesh(uv, {{0, 1, 2, 3, 4, 5}});
    const RegionMesh2D before = m;
    EXPECT_EQ(pair_irregular_faces(m).splits, 1);
    expect_quads_covering(m, before, 2);
}

// Three rows of a 2 x 3 grid (y from -1 to 2): squares below and above, and in the middle row a triangle of region 0
// and a pentagon of region 1, cut from (1, 0) to (0, 1). `lift` raises the middle row's top right vertices (7, 8) in z,
// which tilts the pentagon against the triangle.
PolygonMesh two_region_strip(double lift = 0.0, bool with_top_row = true)
{
    PolygonMesh m;
    for (int y = -1; y <= 2; ++y)
        for (int x = 0; x <= 2; ++x)
            m.points.emplace_back(x, y, 0.0);
    m.points[7].z() = m.points[8].z() = lift;
    m.faces = {{0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 6}, {4, 5, 8, 7, 6}};
    m.face_region = {0, 1, 0, 1};
    if (with_top_row) {
        m.faces.push_back({6, 7, 10, 9});
        m.faces.push_back({7, 8, 11, 10});
        m.face_region.push_back(0);
        m.face_region.push_back(1);
    }
    return m;
}

TEST(PairingAcrossRegions, TriangleAndPentagonOfTwoRegionsBecomeTwoSquares)
{
    PolygonMesh m = two_region_strip();
    const PolygonMesh before = m;
    EXPECT_EQ(pair_odd_faces_across_regions(m).pairs, 1);
    ASSERT_EQ(m.faces.size(), before.faces.size());
    ASSERT_EQ(m.face_region.size(), m.faces.size());
    EXPECT_EQ(m.points, before.points);
    int squares = 0;
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        EXPECT_EQ(m.faces[f].size(), 4u);
        if (same_cycle(m.faces[f], {3, 4, 7, 6}) || same_cycle(m.faces[f], {4, 5, 8, 7})) {
            ++squares;
            EXPECT_EQ(m.face_region[f], 0); // the first face's region
        }
    }
    EXPECT_EQ(squares, 2);
}

TEST(PairingAcrossRegions, FeatureEdgesSameRegionsAndSharpBendsStay)
{
    PolygonMesh feature = two_region_strip();
    feature.feature_edges.push_back({6, 4});
    EXPECT_EQ(pair_odd_faces_across_regions(feature).pairs, 0);

    PolygonMesh same = two_region_strip();
    same.face_region.assign(same.faces.size(), 0); // within a region the planar pass decides
    EXPECT_EQ(pair_odd_faces_across_regions(same).pairs, 0);

    PolygonMesh unlabelled = two_region_strip();
    unlabelled.face_region.clear();
    EXPECT_EQ(pair_odd_faces_across_regions(unlabelled).pairs, 0);

    // Raising 7 and 8 by 2 tilts the pentagon by far more than 40 degrees against the triangle; by 0.1, by less.
    PairingOptions opt;
    opt.max_dihedral_deg = 40.0;
    PolygonMesh sharp = two_region_strip(2.0);
    const PolygonMesh before = sharp;
    EXPECT_EQ(pair_odd_faces_across_regions(sharp, opt).pairs, 0);
    EXPECT_EQ(sharp.faces, before.faces);
    PolygonMesh gentle = two_region_strip(0.1);
    EXPECT_EQ(pair_odd_faces_across_regions(gentle, opt).pairs, 1);
}

TEST(PairingAcrossRegions, AnEndOfTheSharedEdgeKeepsThreeEdges)
{
    // Without the top row, (0, 1) has three edges; removing the shared edge would leave it two.
    PolygonMesh m = two_region_strip(0.0, false);
    EXPECT_EQ(pair_odd_faces_across_regions(m).pairs, 0);
}

TEST(Pairing, TwoTrianglesOfASquareBecomeOneQuad)
{
    RegionMesh2D m = make_mesh({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 1, 2}, {0, 2, 3}});
    EXPECT_EQ(pair_irregular_faces(m).pairs, 1);
    ASSERT_EQ(m.faces.size(), 1u);
    EXPECT_TRUE(same_cycle(m.faces[0], {0, 1, 2, 3}));
}

TEST(Pairing, TwoPentagonsOfARectangleBecomeThreeSquares)
{
    // A 3 x 1 rectangle with its long sides sampled at 1 and 2, cut from (1, 0) to (2, 1).
    RegionMesh2D m = make_mesh({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {2, 1}, {1, 1}, {0, 1}},
                               {{0, 1, 5, 6, 7}, {1, 2, 3, 4, 5}});
    const RegionMesh2D before = m;
    EXPECT_EQ(pair_irregular_faces(m).pairs, 1);
    expect_quads_covering(m, before, 3);
}

TEST(Pairing, PairWhoseQuadsWouldBeWorseIsKept)
{
    // A regular pentagon and the equilateral triangle on its bottom edge both rate 0: any quads rate more.
    std::vector<Vec2> uv;
    for (int k = 0; k < 5; ++k) {
        const double a = (90.0 + 72.0 * k) * std::numbers::pi / 180.0;
        uv.emplace_back(std::cos(a), std::sin(a));
    }
    const double edge = (uv[3] - uv[2]).norm();
    uv.emplace_back(0.0, uv[2].y() - edge * std::sqrt(3.0) / 2.0);
    RegionMesh2D m = make_mesh(uv, {{0, 1, 2, 3, 4}, {3, 2, 5}});
    const RegionMesh2D before = m;
    EXPECT_EQ(pair_irregular_faces(m).pairs, 0);
    EXPECT_EQ(m.faces, before.faces);
    // A triangle next to a quad is no pair.
    RegionMesh2D tq = make_mesh({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 1.8}}, {{0, 1, 2, 3}, {3, 2, 4}});
    EXPECT_EQ(pair_irregular_faces(tq).pairs, 0);
}

TEST(Pairing, EachFaceJoinsOnePairAtMost)
{
    // Pentagon A (its left side bent out to (-0.5, 0.5)), triangle T, pentagon B (a T-joint at (2, 1)). T pairs with
    // B into two squares and with A into a parallelogram and a kite, both lower than the faces they replace; the
    // better pair (B) wins and A stays.
    RegionMesh2D m = make_mesh({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {2, 1}, {1, 1}, {0, 1}, {-0.5, 0.5}},
                               {{0, 1, 6, 7, 8}, {1, 2, 6}, {2, 3, 4, 5, 6}});
    const RegionMesh2D before = m;
    EXPECT_EQ(pair_irregular_faces(m).pairs, 1);
    ASSERT_EQ(m.faces.size(), 3u);
    EXPECT_EQ(std::count(m.faces.begin(), m.faces.end(), before.faces[0]), 1);
    int squares = 0;
    for (const auto& f : m.faces)
        squares += same_cycle(f, {1, 2, 5, 6}) || same_cycle(f, {2, 3, 4, 5});
    EXPECT_EQ(squares, 2);
    EXPECT_NEAR(area(m), area(before), 1e-12);
    EXPECT_EQ(boundary_edges(m), boundary_edges(before));
}

TEST(Pairing, NoDiagonalWhereAnEdgeIsAlready)
{
    // The rectangle's pair splits well only along (1, 0) - (1, 1); with those two points joined by another face's
    // edge, that split would make a double edge, and the other splits keep a corner of 180 degrees.
    RegionMesh2D m = make_mesh({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}, {1.5, 0.5}},
                               {{0, 1, 5}, {1, 2, 3, 4, 5}, {4, 1, 6}}, {6});
    EXPECT_EQ(pair_irregular_faces(m).pairs, 0);
}

TEST(Pairing, RejectsBadInput)
{
    RegionMesh2D m = make_mesh({{0, 0}, {1, 0}, {1, 1}}, {{0, 1, 3}});
    EXPECT_THROW(pair_irregular_faces(m), InvalidInput);
    RegionMesh2D ok = make_mesh({{0, 0}, {1, 0}, {1, 1}}, {{0, 1, 2}});
    PairingOptions o;
    o.min_angle_deg = 120.0;
    o.max_angle_deg = 90.0;
    EXPECT_THROW(pair_irregular_faces(ok, o), InvalidInput);
}

} // namespace
} // namespace remesh
