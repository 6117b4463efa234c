// Tests of the splitting of faces that visit a vertex twice (split_bridged_faces, split_pinched_faces), against independent counts of the faces, their areas and their sides (paper Section 7).
#include "remesh/core/errors.h"
#include "remesh/io/validate.h"
#include "remesh/meshing/meshing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

namespace remesh {
namespace {

double bridged_face_area(const RegionMesh2D& m, const std::vector<int>& f)
{
    double a = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i)
        a += cross2(m.points[f[i]].uv, m.points[f[(i + 1) % f.size()]].uv);
    return 0.5 * a;
}

/// Every face simple and counter-clockwise, every side used once each way at most (an oriented manifold).
void expect_simple_ccw_manifold(const RegionMesh2D& m)
{
    std::map<std::pair<int, int>, int> directed;
    for (const auto& f : m.faces) {
        EXPECT_EQ(std::set<int>(f.begin(), f.end()).size(), f.size()) << "a face visits a vertex twice";
        EXPECT_GT(bridged_face_area(m, f), 0.0);
        for (std::size_t i = 0; i < f.size(); ++i)
            {
                const std::pair<int, int> side(f[i], f[(i + 1) % f.size()]);
                EXPECT_EQ(++directed[side], 1);
            }
    }
}

/// A square annulus: outer loop 0-3 (counter-clockwise), hole 4-7 (clockwise), one face around the hole joined to
/// the outer loop by the bridge 0 - 4, as the selection leaves it when no curve reaches the hole.
RegionMesh2D bridged_annulus()
{
    RegionMesh2D m;
    for (const Vec2& p : {Vec2(0, 0), Vec2(4, 0), Vec2(4, 4), Vec2(0, 4)})
        m.points.push_back({p, 0, static_cast<int>(m.points.size())});
    for (const Vec2& p : {Vec2(1, 1), Vec2(1, 3), Vec2(3, 3), Vec2(3, 1)})
        m.points.push_back({p, 1, static_cast<int>(m.points.size()) - 4});
    m.faces = {{0, 1, 2, 3, 0, 4, 5, 6, 7, 4}};
    return m;
}

TEST(SplitBridgedFaces, AnnulusFaceBecomesTwoSimplePolygonsOfTheSameArea)
{
    RegionMesh2D m = bridged_annulus();
    const double before = bridged_face_area(m, m.faces[0]); // the bridge cancels: 16 - 4
    ASSERT_DOUBLE_EQ(before, 12.0);
    EXPECT_EQ(split_bridged_faces(m), 1);
    ASSERT_EQ(m.faces.size(), 2u);
    expect_simple_ccw_manifold(m);
    EXPECT_DOUBLE_EQ(bridged_face_area(m, m.faces[0]) + bridged_face_area(m, m.faces[1]), before);
    EXPECT_EQ(m.points.size(), 8u); // a chord, no new point
}

TEST(SplitBridgedFaces, HoleTouchingTheOuterLoopAtOneVertex)
{
    // Outer square 0-3 and a triangular hole 0 5 4 that touches it at corner 0: the face is 0 1 2 3 0 4 5.
    RegionMesh2D m;
    for (const Vec2& p : {Vec2(0, 0), Vec2(4, 0), Vec2(4, 4), Vec2(0, 4), Vec2(2, 1), Vec2(1, 2)})
        m.points.push_back({p, -1, -1});
    m.faces = {{0, 1, 2, 3, 0, 5, 4}};
    const double before = bridged_face_area(m, m.faces[0]);
    EXPECT_EQ(split_bridged_faces(m), 1);
    ASSERT_EQ(m.faces.size(), 2u);
    expect_simple_ccw_manifold(m);
    EXPECT_DOUBLE_EQ(bridged_face_area(m, m.faces[0]) + bridged_face_area(m, m.faces[1]), before);
}

TEST(SplitBridgedFaces, InvertedHoleIsStillSplitOff)
{
    // A hole whose points a degenerate map turned counter-clockwise (as it does to holes of almost no area): no
    // chord leaves two counter-clockwise parts, yet the face must become faces that visit no vertex twice, with
    // every side of the region used once (what the stitching needs).
    RegionMesh2D m;
    for (const Vec2& p : {Vec2(0, 0), Vec2(4, 0), Vec2(4, 4), Vec2(0, 4)})
        m.points.push_back({p, 0, static_cast<int>(m.points.size())});
    for (const Vec2& p : {Vec2(5, 5), Vec2(7, 5), Vec2(7, 7), Vec2(5, 7)})
        m.points.push_back({p, 1, static_cast<int>(m.points.size()) - 4});
    m.faces = {{0, 1, 2, 3, 0, 4, 5, 6, 7, 4}};
    std::multiset<std::pair<int, int>> sides; // of the region: the outer loop and the hole, not the bridge
    for (int i = 0; i < 4; ++i) {
        sides.insert({i, (i + 1) % 4});
        sides.insert({4 + i, 4 + (i + 1) % 4});
    }
    EXPECT_GE(split_bridged_faces(m), 1);
    std::map<std::pair<int, int>, int> directed;
    for (const auto& f : m.faces) {
        EXPECT_EQ(std::set<int>(f.begin(), f.end()).size(), f.size()) << "a face visits a vertex twice";
        for (std::size_t i = 0; i < f.size(); ++i)
            ++directed[std::make_pair(f[i], f[(i + 1) % f.size()])];
    }
    for (const auto& side : sides)
        EXPECT_EQ(directed[side], 1) << side.first << " -> " << side.second;
    for (const auto& [side, count] : directed) // a chord is used once each way
        if (!sides.count(side))
            EXPECT_EQ(directed[std::make_pair(side.second, side.first)], count) << side.first << " -> " << side.second;
}

TEST(SplitBridgedFaces, SimpleFacesAreLeftAsTheyAre)
{
    RegionMesh2D m = bridged_annulus();
    m.faces = {{0, 1, 2, 3}};
    EXPECT_EQ(split_bridged_faces(m), 0);
    EXPECT_EQ(m.faces, (std::vector<std::vector<int>>{{0, 1, 2, 3}}));
}

TEST(SplitPinchedFaces, StitchedFaceTouchingItselfIsSplitInItsPlane)
{
    // The same pinched face in 3D, tilted out of z = 0, with a region label that both parts keep, and the face of
    // the region in its hole (0 4 5), which touches the outer loop at vertex 0.
    PolygonMesh m;
    for (const Vec3& p : {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(4, 4, 4), Vec3(0, 4, 4), Vec3(2, 1, 1), Vec3(1, 2, 2)})
        m.points.push_back(p);
    m.faces = {{0, 1, 2, 3, 0, 5, 4}, {0, 4, 5}};
    m.face_region = {7, 8};
    const Vec3 before = doubled_vector_area(m.points, m.faces[0]);
    EXPECT_EQ(split_pinched_faces(m), 1);
    ASSERT_EQ(m.faces.size(), 3u);
    EXPECT_EQ(m.faces[1], (std::vector<int>{0, 4, 5}));
    EXPECT_EQ(m.face_region, (std::vector<int>{7, 8, 7}));
    Vec3 after = Vec3::Zero();
    for (const auto& f : {m.faces[0], m.faces[2]}) {
        EXPECT_EQ(std::set<int>(f.begin(), f.end()).size(), f.size());
        after += doubled_vector_area(m.points, f);
        EXPECT_GT(doubled_vector_area(m.points, f).dot(before), 0.0) << "a part turned over";
    }
    EXPECT_LT((after - before).norm(), 1e-12);
    const io::MeshDiagnosis d = io::validate(m);
    EXPECT_EQ(d.non_manifold_vertices, 0);
    EXPECT_EQ(d.inconsistent_orientation_edges, 0);
}

/// The faces that have the side a b (either way).
int faces_on_side(const PolygonMesh& m, int a, int b)
{
    int n = 0;
    for (const auto& f : m.faces)
        for (std::size_t i = 0; i < f.size(); ++i) {
            const int s = f[i], t = f[(i + 1) % f.size()];
            if ((s == a && t == b) || (s == b && t == a))
                ++n;
        }
    return n;
}

TEST(SplitPinchedFaces, NoChordDoublesAnEdgeOtherFacesHave)
{
    // The pinched square with its hole (0 5 4) in z = 0: the chords 1-4 and 3-5 are the shortest (both sqrt 5), and
    // 1-4 is tried first. Another face already has the side 1-4; a chord there would give that edge three faces.
    PolygonMesh m;
    for (const Vec3& p : {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(4, 4, 0), Vec3(0, 4, 0), Vec3(2, 1, 0), Vec3(1, 2, 0),
                          Vec3(3, 0.5, 3)})
        m.points.push_back(p);
    m.faces = {{0, 1, 2, 3, 0, 5, 4}, {0, 4, 5}, {1, 6, 4}};
    ASSERT_EQ(faces_on_side(m, 1, 4), 1);
    const double before = doubled_vector_area(m.points, m.faces[0]).norm();
    EXPECT_EQ(split_pinched_faces(m), 1);
    ASSERT_EQ(m.faces.size(), 4u);
    EXPECT_EQ(faces_on_side(m, 1, 4), 1) << "the chord doubled the side 1-4";
    EXPECT_EQ(faces_on_side(m, 3, 5), 2) << "the other shortest chord, 3-5, splits the face";
    double after = 0.0;
    for (const std::size_t f : {std::size_t{0}, std::size_t{3}}) {
        EXPECT_EQ(std::set<int>(m.faces[f].begin(), m.faces[f].end()).size(), m.faces[f].size());
        after += doubled_vector_area(m.points, m.faces[f]).norm();
    }
    EXPECT_NEAR(after, before, 1e-12);
}

TEST(SplitLargeFaces, AFaceOfTwelveSidesBecomesFacesOfAtMostEight)
{
    // A regular 12-gon in a tilted plane, and a triangle on one of its chords (0-6, the one that halves it) so that
    // the split must take another.
    PolygonMesh m;
    const Vec3 u = Vec3(1, 0, 1).normalized(), v(0, 1, 0);
    std::vector<int> face;
    for (int k = 0; k < 12; ++k) {
        const double t = 2.0 * std::numbers::pi * k / 12;
        m.points.push_back(std::cos(t) * u + std::sin(t) * v);
        face.push_back(k);
    }
    m.points.push_back(Vec3(0, 0, 5));
    m.faces = {face, {6, 0, 12}};
    m.face_region = {3, 4};
    const Vec3 before = doubled_vector_area(m.points, m.faces[0]);
    const int chords = split_large_faces(m, 8);
    EXPECT_GE(chords, 1);
    ASSERT_EQ(m.faces.size(), static_cast<std::size_t>(2 + chords));
    EXPECT_EQ(faces_on_side(m, 0, 6), 1) << "a chord doubled the side of the other face";
    Vec3 after = Vec3::Zero();
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        if (f == 1)
            continue;
        EXPECT_LE(m.faces[f].size(), 8u);
        EXPECT_EQ(std::set<int>(m.faces[f].begin(), m.faces[f].end()).size(), m.faces[f].size());
        EXPECT_GT(doubled_vector_area(m.points, m.faces[f]).dot(before), 0.0) << "a part turned over";
        EXPECT_EQ(m.face_region[f], 3);
        after += doubled_vector_area(m.points, m.faces[f]);
    }
    EXPECT_LT((after - before).norm(), 1e-12);
    const io::MeshDiagnosis d = io::validate(m);
    EXPECT_EQ(d.non_manifold_edges, 0);
    EXPECT_EQ(d.inconsistent_orientation_edges, 0);
    EXPECT_THROW(split_large_faces(m, 2), InvalidInput);
}

} // namespace
/// The smallest scaled Jacobian of a quad, by VERDICT's definition: each corner's two sides, crossed and normalized,
/// along the normal of the quad's two principal axes.
double min_scaled_jacobian(const PolygonMesh& m, const std::vector<int>& q)
{
    const Vec3 &p0 = m.points[q[0]], &p1 = m.points[q[1]], &p2 = m.points[q[2]], &p3 = m.points[q[3]];
    const Vec3 centre_normal = ((p1 - p0) + (p2 - p3)).cross((p2 - p1) + (p3 - p0)).normalized();
    double smallest = 1.0;
    for (int k = 0; k < 4; ++k) {
        const Vec3 a = m.points[q[(k + 1) % 4]] - m.points[q[k]], b = m.points[q[(k + 3) % 4]] - m.points[q[k]];
        smallest = std::min(smallest, a.cross(b).dot(centre_normal) / (a.norm() * b.norm()));
    }
    return smallest;
}

TEST(SplitLargeFaces, NeverCutsOffAQuadThatIsNotConvex)
{
    // A heptagon dented at corner 1. The chords from corner 1 and the chord 3-6 are sides of other faces, so the
    // balanced chords left are 0-3 and 6-2, which cut off a quad around the dent, and 2-5 and 4-0, which do not.
    PolygonMesh m;
    m.points = {{0, 0, 0}, {1, 0.2, 0}, {2, 0, 0}, {2.2, 1.5, 0}, {1.5, 2.5, 0}, {0.5, 2.5, 0}, {-0.2, 1.5, 0},
                {1, 1, 5}, {1, 1, -5}, {1, 3, 5}};
    m.faces = {{0, 1, 2, 3, 4, 5, 6}, {4, 1, 7}, {1, 5, 8}, {6, 3, 9}};
    const int chords = split_large_faces(m, 6);
    EXPECT_EQ(chords, 1);
    int quads = 0;
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        if (f == 1 || f == 2 || f == 3)
            continue;
        EXPECT_LE(m.faces[f].size(), 6u);
        if (m.faces[f].size() == 4) {
            ++quads;
            EXPECT_GT(min_scaled_jacobian(m, m.faces[f]), 0.0);
        }
    }
    EXPECT_EQ(quads, 1);
}

} // namespace remesh
