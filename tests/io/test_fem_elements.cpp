// The FEM element split of polygons (io/fem_elements.h): T-joints split, no slivers, orientation kept, and the split the best of all splits by an exhaustive search.
#include "../../libremesh/src/io/fem_elements.h"

#include "remesh/core/math.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

using namespace remesh;
using io::detail::element_quality;
using io::detail::Elements;
using io::detail::split_faces;

namespace {

PolygonMesh one_face(std::vector<Vec3> points)
{
    PolygonMesh m;
    m.points = std::move(points);
    std::vector<int> face;
    for (std::size_t v = 0; v < m.points.size(); ++v)
        face.push_back(static_cast<int>(v));
    m.faces = {face};
    return m;
}

std::vector<std::vector<int>> all_elements(const Elements& e)
{
    std::vector<std::vector<int>> out = e.triangles;
    out.insert(out.end(), e.quads.begin(), e.quads.end());
    return out;
}

/// The smallest quality of a set of elements.
double worst(const PolygonMesh& m, const std::vector<std::vector<int>>& elements)
{
    const Vec3 normal = doubled_vector_area(m.points, m.faces[0]);
    double q = kInf;
    for (const auto& e : elements)
        q = std::min(q, element_quality(m.points, e, normal));
    return q;
}

/// The best smallest quality over every split of the polygon 0..n-1 into triangles and quads by non-crossing
/// diagonals, enumerated by cutting off the element on the side (n-1, 0) in every way (independent of the
/// splitter's table: each sub-polygon is a list of vertex indices).
double best_split(const PolygonMesh& m, const std::vector<int>& polygon)
{
    const std::size_t n = polygon.size();
    if (n < 3)
        return kInf;
    const Vec3 normal = doubled_vector_area(m.points, m.faces[0]);
    auto sub = [&](std::size_t a, std::size_t b) { return std::vector<int>(polygon.begin() + a, polygon.begin() + b + 1); };
    double best = -kInf;
    for (std::size_t k = 1; k + 1 < n; ++k) {
        const double t = element_quality(m.points, {polygon[0], polygon[k], polygon[n - 1]}, normal);
        best = std::max(best, std::min({t, best_split(m, sub(0, k)), best_split(m, sub(k, n - 1))}));
        for (std::size_t l = k + 1; l + 1 < n; ++l) {
            const double q = element_quality(m.points, {polygon[0], polygon[k], polygon[l], polygon[n - 1]}, normal);
            best = std::max(best, std::min({q, best_split(m, sub(0, k)), best_split(m, sub(k, l)),
                                            best_split(m, sub(l, n - 1))}));
        }
    }
    return best;
}

/// The angle at corner c of an element, degrees.
double corner_angle(const PolygonMesh& m, const std::vector<int>& e, std::size_t c)
{
    const std::size_t n = e.size();
    const Vec3 a = m.points[e[(c + n - 1) % n]] - m.points[e[c]];
    const Vec3 b = m.points[e[(c + 1) % n]] - m.points[e[c]];
    return std::atan2(a.cross(b).norm(), a.dot(b)) * kDegPerRad;
}

} // namespace

TEST(FemElements, QualityOfKnownShapes)
{
    const PolygonMesh square = one_face({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    const Vec3 up(0, 0, 1);
    EXPECT_DOUBLE_EQ(element_quality(square.points, {0, 1, 2, 3}, up), 1.0);
    EXPECT_EQ(element_quality(square.points, {0, 3, 2, 1}, up), -1) << "clockwise: inverted";
    EXPECT_NEAR(element_quality(square.points, {0, 1, 2}, up), 0.5, 1e-12) << "right isosceles: 45 degrees";
    const PolygonMesh trapezoid = one_face({{0, 0, 0}, {2, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    EXPECT_NEAR(element_quality(trapezoid.points, {0, 1, 2, 3}, up), 0.5, 1e-12) << "45 degrees from 0 and 180";
    const PolygonMesh obtuse = one_face({{0, 0, 0}, {2, 0, 0}, {1, 0.2, 0}});
    EXPECT_NEAR(element_quality(obtuse.points, {0, 1, 2}, up), std::atan(0.2) / (kPi / 2), 1e-12)
        << "an obtuse triangle: its smallest angle, the largest is further from 180";
    const PolygonMesh equilateral = one_face({{0, 0, 0}, {1, 0, 0}, {0.5, std::sqrt(0.75), 0}});
    EXPECT_NEAR(element_quality(equilateral.points, {0, 1, 2}, up), 2.0 / 3.0, 1e-12);
}

// A pentagon that is a 2 x 1 rectangle with a T-joint at (1, 1): the split cuts at the T vertex and never keeps
// it as a corner of 180 degrees.
TEST(FemElements, PentagonWithTJointSplitsAtTheT)
{
    const PolygonMesh m = one_face({{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {0, 1, 0}});
    const Elements e = split_faces(m, true);
    EXPECT_EQ(e.split_polygons, 1);
    const auto elements = all_elements(e);
    ASSERT_GE(elements.size(), 2u);
    for (const auto& el : elements)
        for (std::size_t c = 0; c < el.size(); ++c)
            EXPECT_LT(corner_angle(m, el, c), 150.0) << "no corner at the straight T vertex";
    EXPECT_GT(worst(m, elements), 0.4) << "no sliver";
    EXPECT_NEAR(worst(m, elements), best_split(m, m.faces[0]), 1e-9);
    // The naive fan from the first vertex, here (2, 1), makes the zero-area triangle (2, 1) (1, 1) (0, 1) at the T.
    PolygonMesh rotated = m;
    rotated.faces = {{2, 3, 4, 0, 1}};
    EXPECT_LT(worst(rotated, all_elements(split_faces(rotated, false))), 0.01) << "the naive fan makes a sliver";
    EXPECT_GT(worst(rotated, all_elements(split_faces(rotated, true))), 0.4);
}

// Every split keeps the face's orientation and covers it once: the elements' vector areas add up to the face's.
TEST(FemElements, SplitsAreTheBestAndCoverTheFaceOnce)
{
    std::vector<PolygonMesh> faces;
    for (int n = 5; n <= 9; ++n) { // regular polygons, slightly bent out of the plane
        std::vector<Vec3> p;
        for (int k = 0; k < n; ++k)
            p.emplace_back(std::cos(2 * kPi * k / n), std::sin(2 * kPi * k / n), 0.05 * (k % 2));
        faces.push_back(one_face(p));
    }
    faces.push_back(one_face({{0, 0, 0}, {3, 0, 0}, {3, 1, 0}, {2, 1, 0}, {1, 1, 0}, {0, 1, 0}})); // two T-joints
    faces.push_back(one_face({{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {1, 1.5, 0}, {0, 2, 0}}));          // non-convex
    for (const PolygonMesh& m : faces) {
        SCOPED_TRACE(m.points.size());
        const auto elements = all_elements(split_faces(m, true));
        Vec3 area = Vec3::Zero();
        for (const auto& el : elements)
            area += doubled_vector_area(m.points, el);
        EXPECT_LT((area - doubled_vector_area(m.points, m.faces[0])).norm(), 1e-12);
        EXPECT_NEAR(worst(m, elements), best_split(m, m.faces[0]), 1e-9);
        EXPECT_GT(worst(m, elements), 0) << "every element turns with the face";
    }
}

TEST(FemElements, HexagonBecomesTwoQuads)
{
    const PolygonMesh m = one_face({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {0, 1, 0}});
    const Elements e = split_faces(m, true);
    EXPECT_EQ(e.quads.size(), 2u);
    EXPECT_TRUE(e.triangles.empty());
    EXPECT_DOUBLE_EQ(worst(m, all_elements(e)), 1.0);
}

TEST(FemElements, TrianglesAndQuadsStayAsTheyAre)
{
    PolygonMesh m = one_face({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    m.faces.push_back({0, 1, 2});
    for (bool fem : {false, true}) {
        const Elements e = split_faces(m, fem);
        EXPECT_EQ(e.quads, (std::vector<std::vector<int>>{{0, 1, 2, 3}}));
        EXPECT_EQ(e.triangles, (std::vector<std::vector<int>>{{0, 1, 2}}));
        EXPECT_EQ(e.quad_face, (std::vector<int>{0}));
        EXPECT_EQ(e.triangle_face, (std::vector<int>{1}));
        EXPECT_EQ(e.split_polygons, 0);
    }
}

// A polygon too large for the exhaustive split (a circle of 300 vertices) is fanned, each element still a
// triangle turning with it.
TEST(FemElements, LargePolygonsAreFanned)
{
    std::vector<Vec3> p;
    for (int k = 0; k < 300; ++k)
        p.emplace_back(std::cos(2 * kPi * k / 300), std::sin(2 * kPi * k / 300), 0);
    const PolygonMesh m = one_face(p);
    const Elements e = split_faces(m, true);
    EXPECT_EQ(e.triangles.size(), 298u);
    EXPECT_GT(worst(m, all_elements(e)), -1) << "no element is inverted";
}

// A quad with a straight corner is a triangle with a T-joint on a side, no valid element: with fem it is cut at
// that corner into two triangles (also when the corner is 179.9 degrees); without, it stays.
TEST(FemElements, QuadWithAStraightCornerIsSplitAtIt)
{
    const PolygonMesh m = one_face({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 0}});
    const Elements e = split_faces(m, true);
    EXPECT_TRUE(e.quads.empty());
    ASSERT_EQ(e.triangles.size(), 2u);
    for (const auto& t : e.triangles)
        EXPECT_NE(std::find(t.begin(), t.end(), 1), t.end()) << "both triangles have the straight corner";
    EXPECT_NEAR(worst(m, e.triangles), 0.5, 1e-12) << "two right isosceles triangles";
    EXPECT_EQ(split_faces(m, false).quads.size(), 1u);
    const PolygonMesh nearly = one_face({{0, 0, 0}, {1, -1e-3, 0}, {2, 0, 0}, {1, 1, 0}});
    EXPECT_EQ(split_faces(nearly, true).triangles.size(), 2u);
    const PolygonMesh kite = one_face({{0, 0, 0}, {1, -0.2, 0}, {2, 0, 0}, {1, 1, 0}}); // 157 degrees: kept
    EXPECT_EQ(split_faces(kite, true).quads.size(), 1u);
}
