// Tests of evaluate(): Table 1 columns, E_q and VERDICT values of known meshes, distances and features, JSON output.
#include "remesh/evaluation/report.h"

#include "remesh/core/errors.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include <cmath>
#include <numbers>

using namespace remesh;
using namespace remesh::eval;

namespace {

ReportOptions quick_report_options()
{
    ReportOptions o;
    o.samples = 3000;
    return o;
}

/// An n x n grid of unit rhombi with a 45-degree angle (every face the same sheared square).
PolygonMesh rhombus_grid(int n)
{
    PolygonMesh m = test::make_grid(n, n, n, n, true);
    const double c = std::cos(std::numbers::pi / 4), s = std::sin(std::numbers::pi / 4);
    for (Vec3& p : m.points)
        p = Vec3(p.x() + c * p.y(), s * p.y(), 0.0);
    return m;
}

} // namespace

TEST(Report, SquareGridIsRegularAndIdeal)
{
    const Report r = evaluate(test::make_grid(6, 4, 6.0, 4.0, true), nullptr, quick_report_options());
    EXPECT_DOUBLE_EQ(r.topology.regular_faces_percent, 100.0);
    EXPECT_DOUBLE_EQ(r.topology.boundary_regular_vertices_percent, 100.0);
    for (int v = 0; v < static_cast<int>(r.topology.vertex_valence.size()); ++v)
        if (!r.topology.vertex_on_boundary[v])
            EXPECT_EQ(r.topology.vertex_valence[v], 4);
    EXPECT_EQ(r.quality.quads, 24u);
    EXPECT_NEAR(r.quality.quad_energy.max, 0.0, 1e-12);
    EXPECT_NEAR(r.quality.scaled_jacobian.min, 1.0, 1e-12);
    EXPECT_NEAR(r.quality.aspect_ratio.max, 1.0, 1e-12);
    EXPECT_EQ(r.quality.inverted_quads, 0u);
    EXPECT_FALSE(r.distances.has_value());
    EXPECT_FALSE(r.features.has_value());
    EXPECT_EQ(r.faces.energy.size(), 24u);
}

TEST(Report, RhombusGridMatchesClosedForms)
{
    // E_q of a 45-degree rhombus is pi (core test), its scaled Jacobian sin 45 and its skew cos 45.
    const Report r = evaluate(rhombus_grid(3), nullptr, quick_report_options());
    EXPECT_NEAR(r.quality.quad_energy.median, std::numbers::pi, 1e-9);
    EXPECT_NEAR(r.quality.scaled_jacobian.max, std::sin(std::numbers::pi / 4), 1e-12);
    EXPECT_NEAR(r.quality.scaled_jacobian.min, std::sin(std::numbers::pi / 4), 1e-12);
    EXPECT_NEAR(r.quality.skew.median, std::cos(std::numbers::pi / 4), 1e-12);
}

TEST(Report, TrianglesAndRectangles)
{
    // The triangulated grid: right isosceles triangles deviate by |90-60| + 2 |45-60| = 60 degrees.
    const Report tri = evaluate(test::make_grid(4, 4), nullptr, quick_report_options());
    EXPECT_EQ(tri.quality.triangle_deviation_deg.count, 32u);
    EXPECT_NEAR(tri.quality.triangle_deviation_deg.max, 60.0, 1e-9);
    EXPECT_NEAR(tri.quality.triangle_deviation_deg.min, 60.0, 1e-9);
    EXPECT_EQ(tri.quality.quads, 0u);
    EXPECT_DOUBLE_EQ(tri.topology.regular_faces_percent, 0.0);
    // 2:1 rectangles: E_q = 1.25 (equation 2 by hand), aspect ratio 1.5.
    const Report rect = evaluate(test::make_grid(3, 3, 6.0, 3.0, true), nullptr, quick_report_options());
    EXPECT_NEAR(rect.quality.quad_energy.mean, 1.25, 1e-12);
    EXPECT_NEAR(rect.quality.aspect_ratio.p99, 1.5, 1e-12);
}

TEST(Report, QuadCubeAgainstTriangulatedCube)
{
    const PolygonMesh input = test::make_cube(4, 3.0);
    const Report r = evaluate(test::make_cube(1, 3.0, true), &input, quick_report_options());
    ASSERT_TRUE(r.distances && r.features);
    EXPECT_NEAR(r.distances->hausdorff, 0.0, 1e-9); // the same surface
    EXPECT_EQ(r.features->sharp_edges, 48u);
    EXPECT_DOUBLE_EQ(r.features->share_percent(), 100.0);
    EXPECT_EQ(r.reference_faces, 6u * 16 * 2);
    EXPECT_EQ(r.reference_vertices, 6u * 16 + 2);
    EXPECT_EQ(r.topology.vertices, 8u);
    EXPECT_EQ(r.topology.max_vertex_valence, 3);
    EXPECT_DOUBLE_EQ(r.topology.regular_vertices_percent, 0.0);
    for (double d : r.vertices.distance)
        EXPECT_NEAR(d, 0.0, 1e-9);
}

TEST(Report, FacesTurnedAgainstTheInputAreCounted)
{
    // A quad cube against the triangulated cube: none turned; with every face reversed: all; with three
    // reversed: those three. Without an input there is no count.
    const PolygonMesh input = test::make_cube(4);
    PolygonMesh cage = test::make_cube(3, 1.0, true);
    EXPECT_EQ(evaluate(cage, &input, quick_report_options()).faces_against_reference, 0u);
    for (int f : {0, 7, 20})
        std::reverse(cage.faces[f].begin(), cage.faces[f].end());
    EXPECT_EQ(evaluate(cage, &input, quick_report_options()).faces_against_reference, 3u);
    for (auto& f : cage.faces)
        std::reverse(f.begin(), f.end());
    EXPECT_EQ(evaluate(cage, &input, quick_report_options()).faces_against_reference, cage.faces.size() - 3);
    EXPECT_FALSE(evaluate(cage, nullptr, quick_report_options()).faces_against_reference.has_value());
}

TEST(Report, TranslatedGridDistanceInPercentOfDiagonal)
{
    const PolygonMesh input = test::make_grid(5, 5, 3.0, 4.0);
    PolygonMesh result = test::make_grid(2, 3, 3.0, 4.0, true);
    for (Vec3& p : result.points)
        p.z() += 0.25;
    const Report r = evaluate(result, &input, quick_report_options());
    ASSERT_TRUE(r.distances);
    EXPECT_NEAR(r.distances->percent(r.distances->hausdorff), 100.0 * 0.25 / 5.0, 1e-9);
    EXPECT_NEAR(r.distances->percent(r.distances->result_to_reference.mean), 5.0, 1e-9);
}

TEST(Report, FlippedAndNonConvexQuadsAreCounted)
{
    PolygonMesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {0.25, 0.25, 0}, {0, 1, 0}, {3, 0, 0}, {4, 0, 0}, {4, 1, 0}, {3, 1, 0}};
    m.faces = {{0, 1, 2, 3}, {4, 5, 6, 7}};
    const Report r = evaluate(m, nullptr, quick_report_options());
    EXPECT_EQ(r.quality.inverted_quads, 1u);
    EXPECT_LT(r.faces.scaled_jacobian[0], 0.0);
    EXPECT_NEAR(r.faces.scaled_jacobian[1], 1.0, 1e-12);
}

TEST(Report, JsonHoldsTheNumbers)
{
    const PolygonMesh input = test::make_cube(2, 1.0);
    const Report r = evaluate(test::make_cube(2, 1.0, true), &input, quick_report_options());
    const nlohmann::json j = nlohmann::json::parse(to_json(r, true));
    EXPECT_EQ(j["topology"]["faces"].get<std::size_t>(), 24u);
    EXPECT_EQ(j["topology"]["face_sizes"]["4"].get<std::size_t>(), 24u);
    EXPECT_DOUBLE_EQ(j["topology"]["regular_faces_percent"].get<double>(), 100.0);
    EXPECT_NEAR(j["distance"]["hausdorff_percent"].get<double>(), 0.0, 1e-9);
    EXPECT_DOUBLE_EQ(j["features"]["covered_percent"].get<double>(), 100.0);
    EXPECT_EQ(j["per_element"]["faces"]["scaled_jacobian"].size(), 24u);
    EXPECT_FALSE(format_table(r).empty());
}

TEST(Report, FaceFieldsOnePerFace)
{
    const PolygonMesh m = test::make_sphere(6);
    const Report r = evaluate(m, nullptr, quick_report_options());
    for (const NamedField& f : face_fields(r.faces))
        EXPECT_EQ(f.values.size(), m.faces.size()) << f.name;
}

TEST(Report, ProgressAndErrors)
{
    int calls = 0;
    ReportOptions o = quick_report_options();
    o.progress = [&](std::string_view, double f) {
        EXPECT_GE(f, 0.0);
        EXPECT_LE(f, 1.0);
        ++calls;
    };
    const PolygonMesh m = test::make_grid(2, 2);
    evaluate(m, &m, o);
    EXPECT_GT(calls, 0);
    EXPECT_THROW(evaluate(PolygonMesh{}, nullptr, o), InvalidInput);
    PolygonMesh bad = m;
    bad.points[0].x() = std::nan("");
    EXPECT_THROW(evaluate(bad, nullptr, o), InvalidInput);
    EXPECT_THROW(evaluate(m, &bad, o), InvalidInput);
}
