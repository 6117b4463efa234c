// Tests of the report on the meshes of data/: counts against MANIFEST.tsv, zero error against itself, scale invariance.
#include "remesh/evaluation/report.h"

#include "remesh/io/io.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

using namespace remesh;
using namespace remesh::eval;

namespace {

ReportOptions quick()
{
    ReportOptions o;
    o.samples = 5000;
    return o;
}

PolygonMesh scaled(PolygonMesh m, double s)
{
    for (Vec3& p : m.points)
        p *= s;
    return m;
}

} // namespace

TEST(DataReport, FandiskCountsMatchManifest)
{
    // MANIFEST.tsv: 6475 vertices, 12946 triangles, closed, genus 0, one component, manifold.
    const PolygonMesh m = io::read_mesh(test::data_path("fandisk.ply"));
    const TopologyStats t = topology_stats(m);
    EXPECT_EQ(t.vertices, 6475u);
    EXPECT_EQ(t.faces, 12946u);
    EXPECT_EQ(t.boundary_edges, 0u);
    EXPECT_EQ(t.non_manifold_edges, 0u);
    EXPECT_EQ(t.components, 1u);
    EXPECT_EQ(t.euler_characteristic, 2);
    EXPECT_EQ(t.max_face_valence, 3);
}

TEST(DataReport, BunnyWithHolesCountsMatchManifest)
{
    // MANIFEST.tsv: 1113 unreferenced vertices, 223 boundary edges, one component.
    const PolygonMesh m = io::read_mesh(test::data_path("bad_bunny_zipper_holes.ply"));
    const TopologyStats t = topology_stats(m);
    EXPECT_EQ(t.unreferenced_vertices, 1113u);
    EXPECT_EQ(t.vertices, 35947u - 1113u);
    EXPECT_EQ(t.boundary_edges, 223u);
    EXPECT_EQ(t.components, 1u);
    EXPECT_EQ(t.euler_characteristic, -3);
}

TEST(DataReport, FandiskAgainstItself)
{
    const PolygonMesh m = io::read_mesh(test::data_path("fandisk.ply"));
    const Report r = evaluate(m, &m, quick());
    ASSERT_TRUE(r.distances && r.features);
    EXPECT_NEAR(r.distances->hausdorff, 0.0, 1e-9 * r.distances->diagonal);
    EXPECT_NEAR(r.distances->diagonal, 7.616, 5e-4); // MANIFEST bbox_diag
    EXPECT_GT(r.features->sharp_edges, 0u);
    EXPECT_EQ(r.features->covered_edges, r.features->sharp_edges);
}

TEST(DataReport, PercentagesDoNotDependOnScale)
{
    // The two rocker arms differ by 13x: nothing may assume a unit. Scaling both meshes by 13 leaves every
    // relative number unchanged.
    const PolygonMesh input = test::make_sphere(12, 1.0);
    PolygonMesh result = test::make_cube(3, 1.2, true);
    for (Vec3& p : result.points)
        p -= Vec3(0.6, 0.6, 0.6);
    const Report a = evaluate(result, &input, quick());
    const PolygonMesh big_input = scaled(input, 13.0);
    const Report b = evaluate(scaled(result, 13.0), &big_input, quick());
    EXPECT_NEAR(a.distances->percent(a.distances->hausdorff), b.distances->percent(b.distances->hausdorff), 1e-9);
    EXPECT_NEAR(a.distances->percent(a.distances->result_to_reference.rms),
                b.distances->percent(b.distances->result_to_reference.rms), 1e-9);
    EXPECT_EQ(a.features->covered_edges, b.features->covered_edges);
    EXPECT_NEAR(a.quality.quad_energy.mean, b.quality.quad_energy.mean, 1e-9);
    EXPECT_NEAR(a.quality.aspect_ratio.max, b.quality.aspect_ratio.max, 1e-9);
}
