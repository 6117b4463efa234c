// Tests of the per-region conformal map (paper Section 4): similarity on planar regions, low distortion on developable ones, no flips, oriented loops.
#include "remesh/core/errors.h"
#include "remesh/param/lscm.h"

#include "synthetic_graphs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace remesh {
namespace {

double signed_area_2d(const Vec2& a, const Vec2& b, const Vec2& c)
{
    const Vec2 e1 = b - a, e2 = c - a;
    return 0.5 * (e1.x() * e2.y() - e1.y() * e2.x());
}

void expect_all_counter_clockwise(const RegionParam& p)
{
    EXPECT_EQ(p.flipped, 0);
    ASSERT_EQ(p.triangles.size(), p.faces.size());
    for (const auto& t : p.triangles)
        EXPECT_GT(signed_area_2d(p.uv[t[0]], p.uv[t[1]], p.uv[t[2]]), 0.0);
}

// Signed areas of the boundary loops of the parameter triangles, found from edges used by one triangle only.
std::vector<double> boundary_loop_areas(const RegionParam& p)
{
    std::map<std::pair<int, int>, int> directed;
    for (const auto& t : p.triangles)
        for (int k = 0; k < 3; ++k)
            directed[{t[k], t[(k + 1) % 3]}] += 1;
    std::map<int, int> next; // boundary edge a -> b (interior on the left)
    for (const auto& [e, count] : directed)
        if (!directed.count({e.second, e.first}))
            next[e.first] = e.second;
    std::vector<double> areas;
    while (!next.empty()) {
        const int start = next.begin()->first;
        double area = 0.0;
        for (int v = start;;) {
            const int w = next.at(v);
            next.erase(v);
            area += 0.5 * (p.uv[v].x() * p.uv[w].y() - p.uv[v].y() * p.uv[w].x());
            v = w;
            if (v == start)
                break;
        }
        areas.push_back(area);
    }
    return areas;
}

TEST(Lscm, PlanarRegionMapsByASimilarity)
{
    const auto grid = test::make_two_halves(4, 6, 2.0, 3.0);
    const TriMesh mesh = build_trimesh(grid.mesh);
    const RegionParam p = lscm_region(mesh, grid.face_region, 0);
    expect_all_counter_clockwise(p);
    EXPECT_LT(p.angle_distortion, 1e-9);
    EXPECT_LT(p.area_distortion, 1e-9);
    EXPECT_FALSE(p.fallback);
    // Every edge is scaled by the same factor.
    double ratio = -1.0;
    for (const auto& t : p.triangles)
        for (int k = 0; k < 3; ++k) {
            const int a = t[k], b = t[(k + 1) % 3];
            const double l3 = (grid.mesh.points[p.vertices[a]] - grid.mesh.points[p.vertices[b]]).norm();
            const double r = (p.uv[a] - p.uv[b]).norm() / l3;
            if (ratio < 0)
                ratio = r;
            EXPECT_NEAR(r, ratio, 1e-9 * ratio);
        }
}

TEST(Lscm, LocalVerticesAndFacesDescribeTheRegion)
{
    const auto grid = test::make_two_halves(3, 4);
    const TriMesh mesh = build_trimesh(grid.mesh);
    const RegionParam p = lscm_region(mesh, grid.face_region, 1);
    EXPECT_EQ(p.region, 1);
    EXPECT_EQ(p.faces.size(), 3u * 4u * 2u);
    EXPECT_EQ(p.vertices.size(), 4u * 5u);
    EXPECT_EQ(p.uv.size(), p.vertices.size());
    for (std::size_t i = 0; i < p.faces.size(); ++i) {
        EXPECT_EQ(grid.face_region[p.faces[i]], 1);
        // Local triangle i lists the face's vertices in mesh order.
        for (int k = 0; k < 3; ++k)
            EXPECT_EQ(p.vertices[p.triangles[i][k]], grid.mesh.faces[p.faces[i]][k]);
    }
}

TEST(Lscm, DevelopableCylinderPatchHasSmallDistortion)
{
    const int nr = 32, nh = 10;
    const PolygonMesh cylinder = test::make_cylinder(nr, nh, 1.5, 3.0);
    std::vector<int> labels;
    for (int j = 0; j < nh; ++j)
        for (int i = 0; i < nr; ++i) {
            labels.push_back(i < nr / 4 ? 0 : 1);
            labels.push_back(i < nr / 4 ? 0 : 1);
        }
    const TriMesh mesh = build_trimesh(cylinder);
    for (int region : {0, 1}) {
        const RegionParam p = lscm_region(mesh, labels, region);
        expect_all_counter_clockwise(p);
        EXPECT_LT(p.angle_distortion, 1e-6) << "region " << region;
        EXPECT_LT(p.area_distortion, 1e-6) << "region " << region;
    }
}

TEST(Lscm, CurvedCapMapsWithoutFlipsAndWithSomeDistortion)
{
    const PolygonMesh sphere = test::make_sphere(16, 2.0);
    std::vector<int> labels;
    for (const auto& f : sphere.faces) {
        Vec3 c = Vec3::Zero();
        for (int v : f)
            c += sphere.points[v] / 3.0;
        labels.push_back(c.z() > 0.6 ? 0 : 1);
    }
    const TriMesh mesh = build_trimesh(sphere);
    const RegionParam p = lscm_region(mesh, labels, 0);
    expect_all_counter_clockwise(p);
    EXPECT_GT(p.angle_distortion, 0.0);
    EXPECT_LT(p.angle_distortion, 0.05);
}

LscmOptions complex_form()
{
    LscmOptions options;
    options.complex_above = 0; // every region, however small
    return options;
}

TEST(Lscm, ComplexFormMapsDevelopableRegionsIsometricallyToo)
{
    const auto grid = test::make_two_halves(4, 6, 2.0, 3.0);
    const RegionParam planar = lscm_region(build_trimesh(grid.mesh), grid.face_region, 0, complex_form());
    expect_all_counter_clockwise(planar);
    EXPECT_LT(planar.angle_distortion, 1e-9);
    EXPECT_LT(planar.area_distortion, 1e-9);
    const int nr = 32, nh = 10;
    std::vector<int> labels;
    for (int j = 0; j < nh; ++j)
        for (int i = 0; i < 2 * nr; ++i)
            labels.push_back(i < nr / 2 ? 0 : 1);
    const RegionParam curved = lscm_region(build_trimesh(test::make_cylinder(nr, nh, 1.5, 3.0)), labels, 0, complex_form());
    expect_all_counter_clockwise(curved);
    EXPECT_LT(curved.angle_distortion, 1e-6);
    EXPECT_LT(curved.area_distortion, 1e-6);
}

TEST(Lscm, ComplexAndRealFormsGiveTheSameMap)
{
    const PolygonMesh sphere = test::make_sphere(24, 2.0);
    std::vector<int> labels;
    for (const auto& f : sphere.faces)
        labels.push_back(sphere.points[f[0]].z() + sphere.points[f[1]].z() + sphere.points[f[2]].z() > 0.0 ? 0 : 1);
    const TriMesh mesh = build_trimesh(sphere);
    LscmOptions real_form;
    real_form.complex_above = 1 << 30;
    const RegionParam a = lscm_region(mesh, labels, 0, real_form);
    const RegionParam b = lscm_region(mesh, labels, 0, complex_form());
    ASSERT_EQ(a.uv.size(), b.uv.size());
    EXPECT_FALSE(a.fallback);
    EXPECT_FALSE(b.fallback);
    double size = 0.0;
    for (const Vec2& p : a.uv)
        size = std::max(size, p.norm());
    for (std::size_t i = 0; i < a.uv.size(); ++i)
        EXPECT_NEAR((a.uv[i] - b.uv[i]).norm(), 0.0, 1e-9 * size) << "vertex " << i;
    EXPECT_NEAR(a.angle_distortion, b.angle_distortion, 1e-9);
}

TEST(Lscm, RegionWithAHoleKeepsItsLoopsOriented)
{
    auto grid = test::make_frame_with_hole(8, 3, 5, 2.0);
    grid.mesh = test::lift_to_paraboloid(grid.mesh, 0.7);
    const TriMesh mesh = build_trimesh(grid.mesh);
    for (bool fallback : {false, true}) {
        LscmOptions options;
        options.force_fallback = fallback;
        const RegionParam p = lscm_region(mesh, grid.face_region, 0, options);
        expect_all_counter_clockwise(p);
        EXPECT_EQ(p.fallback, fallback);
        const auto areas = boundary_loop_areas(p);
        ASSERT_EQ(areas.size(), 2u);
        const int positive = (areas[0] > 0) + (areas[1] > 0);
        EXPECT_EQ(positive, 1) << "one counter-clockwise outer loop and one clockwise hole";
        EXPECT_GT(std::max(areas[0], areas[1]), -std::min(areas[0], areas[1]));
    }
}

TEST(Lscm, FallbackEmbeddingPutsTheOuterLoopOnACircle)
{
    const auto grid = test::make_two_halves(3, 5);
    const TriMesh mesh = build_trimesh(grid.mesh);
    LscmOptions options;
    options.force_fallback = true;
    const RegionParam p = lscm_region(mesh, grid.face_region, 0, options);
    expect_all_counter_clockwise(p);
    // Boundary vertices of the half: columns 0 and 3, rows 0 and 5. The circle's circumference is the 3D perimeter.
    const double perimeter = 2 * (0.5 + 1.0);
    const double radius = perimeter / (2 * std::numbers::pi);
    for (std::size_t i = 0; i < p.vertices.size(); ++i) {
        const Vec3& q = grid.mesh.points[p.vertices[i]];
        const bool boundary = q.x() < 1e-12 || std::abs(q.x() - 0.5) < 1e-12 || q.y() < 1e-12 || q.y() > 1 - 1e-12;
        if (boundary)
            EXPECT_NEAR(p.uv[i].norm(), radius, 1e-9);
        else
            EXPECT_LT(p.uv[i].norm(), radius);
    }
}

TEST(Lscm, FoldedInputIsMappedWithoutFlips)
{
    // An inner vertex of a planar grid pushed past its two right neighbours: the triangles between them fold over
    // (their normals point down), so no orientation-preserving conformal map exists and LSCM folds too.
    for (int row : {3, 1}) { // inside, and next to the boundary
        auto grid = test::make_grid(6, 6);
        grid.points[row * 7 + 3].x() += 0.45;
        const TriMesh mesh = build_trimesh(grid);
        const RegionParam p = lscm_region(mesh, std::vector<int>(grid.faces.size(), 0), 0);
        expect_all_counter_clockwise(p);
        EXPECT_TRUE(p.repaired || p.fallback) << "row " << row;
    }
}

TEST(Lscm, StripWithoutInnerVerticesMapsWithBothMethods)
{
    // One row of quads: every vertex lies on the boundary, so the mean-value embedding has nothing to solve
    // (Eigen's sparse LU divided by zero on the empty system).
    const PolygonMesh strip = test::make_grid(5, 1);
    const TriMesh mesh = build_trimesh(strip);
    for (bool fallback : {false, true}) {
        LscmOptions options;
        options.force_fallback = fallback;
        const RegionParam p = lscm_region(mesh, std::vector<int>(strip.faces.size(), 0), 0, options);
        expect_all_counter_clockwise(p);
        EXPECT_EQ(p.vertices.size(), 12u);
    }
}

TEST(Lscm, ClosedSurfaceCannotBeMapped)
{
    const PolygonMesh sphere = test::make_sphere(6);
    const TriMesh mesh = build_trimesh(sphere);
    EXPECT_THROW(lscm_region(mesh, std::vector<int>(sphere.faces.size(), 0), 0), TopologyError);
}

TEST(Lscm, RejectsLabelsOfTheWrongSize)
{
    const TriMesh mesh = build_trimesh(test::make_grid(2, 2));
    EXPECT_THROW(lscm_region(mesh, {0, 0}, 0), InvalidInput);
}

} // namespace
} // namespace remesh
