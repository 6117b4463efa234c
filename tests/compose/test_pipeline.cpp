// Tests of the pipeline's own jobs (paper Sections 3-7 in one call): the face count target, the one-call API that repairs, components too small for the spacing.
#include "remesh/compose/pipeline.h"
#include "remesh/core/errors.h"
#include "remesh/io/io.h"
#include "remesh/io/validate.h"
#include "remesh/meshing/near_surface.h"

#include "test_meshes.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>

namespace remesh {
namespace {

const TriMesh& fandisk()
{
    static const TriMesh mesh = build_trimesh(io::read_mesh(test::sample_path("fandisk.obj")));
    return mesh;
}

TEST(Pipeline, TargetFacesReachesTheCountWithinTenPercent)
{
    for (int target : {250, 600}) {
        SCOPED_TRACE(target);
        RemeshOptions o;
        o.target_faces = target;
        const RemeshResult r = remesh::remesh(fandisk(), o);
        EXPECT_LE(std::abs(static_cast<double>(r.mesh.faces.size()) - target), 0.1 * target);
        EXPECT_GT(r.delta, 0.0);
        EXPECT_NE(r.delta, o.delta); // chosen, not the default
        EXPECT_GE(r.runs, 1);
        // The delta it reports is the one that made the mesh: one run at it with the same regions gives the same faces.
        RemeshOptions again;
        again.delta = r.delta;
        again.segmentation = r.segmentation.face_region;
        EXPECT_EQ(remesh::remesh(fandisk(), again).mesh.faces, r.mesh.faces);
    }
}

TEST(Pipeline, TargetFacesOnACubeGivesTheSquaresItsSamplesPredict)
{
    // A cube whose six faces are the regions: k samples along every edge give k x k squares on every face, so the
    // count 6 k^2 exists for every k, and the samples' prediction, scaled by the first run, must reach it by the
    // second run at the latest.
    const TriMesh cube = build_trimesh(test::make_cube(12));
    for (int k : {4, 5, 6, 7}) {
        SCOPED_TRACE(k);
        RemeshOptions o;
        o.target_faces = 6 * k * k;
        const RemeshResult r = remesh::remesh(cube, o);
        EXPECT_EQ(r.mesh.faces.size(), static_cast<std::size_t>(6 * k * k));
        EXPECT_LE(r.runs, 2);
        for (const auto& f : r.mesh.faces)
            EXPECT_EQ(f.size(), 4u);
    }
}

/// The distance from p to the surface of the cube [0, 1]^3.
double distance_to_unit_cube(const Vec3& p)
{
    const Vec3 outside = (p - Vec3::Ones()).cwiseMax(-p).cwiseMax(0.0);
    if (outside.norm() > 0.0)
        return outside.norm();
    return std::min({p.x(), p.y(), p.z(), 1 - p.x(), 1 - p.y(), 1 - p.z()});
}

/// The largest distance to the surface of the cube [0, 1]^3 of the points of `mesh`: a barycentric grid of step 1/8
/// on every triangle of each face's fan from its first corner.
double farthest_from_unit_cube(const PolygonMesh& mesh)
{
    double farthest = 0.0;
    for (const auto& face : mesh.faces)
        for (std::size_t k = 1; k + 1 < face.size(); ++k) {
            const Vec3 &a = mesh.points[face[0]], &b = mesh.points[face[k]], &c = mesh.points[face[k + 1]];
            for (int i = 0; i <= 8; ++i)
                for (int j = 0; i + j <= 8; ++j)
                    farthest = std::max(farthest, distance_to_unit_cube(a + (b - a) * (i / 8.0) + (c - a) * (j / 8.0)));
        }
    return farthest;
}

TEST(Pipeline, AGivenSegmentationIsRefinedOnlyWhenAskedTo)
{
    // Two regions of three cube faces each: a region around a corner folds its mesh into the cube, away from the
    // surface, and refining it bisects such regions until the faces follow the surface.
    const TriMesh cube = build_trimesh(test::make_cube(12));
    std::vector<int> labels;
    for (int face = 0; face < 6; ++face)
        labels.insert(labels.end(), 2 * 12 * 12, face % 2 == 0 ? 0 : 1);
    RemeshOptions o;
    o.delta = 0.1;
    o.segmentation = labels;
    const RemeshResult kept = remesh::remesh(cube, o);
    o.refine_segmentation = true;
    const RemeshResult refined = remesh::remesh(cube, o);

    EXPECT_EQ(kept.segmentation.num_regions, 2);
    EXPECT_EQ(kept.regions_bisected_for_distance + kept.regions_bisected_for_stitch + kept.regions_split_for_flatness, 0);
    EXPECT_EQ(kept.unrefined_face_region, labels);
    EXPECT_EQ(refined.unrefined_face_region, labels);
    EXPECT_GT(refined.segmentation.num_regions, 2);
    EXPECT_GT(refined.regions_bisected_for_distance + refined.regions_bisected_for_stitch + refined.regions_split_for_flatness, 0);
    const double spacing = o.delta * std::sqrt(3.0);
    EXPECT_GT(farthest_from_unit_cube(kept.mesh), 0.5 * spacing);
    EXPECT_LE(farthest_from_unit_cube(refined.mesh), 0.5 * spacing);
    EXPECT_EQ(io::validate(refined.mesh).boundary_edges, 0);
}

/// The distance from p to the nearest triangle of `mesh` (every triangle tried).
double distance_to(const TriMesh& mesh, const Vec3& p)
{
    double best = kInf;
    for (auto f : mesh.faces()) {
        std::array<Vec3, 3> t;
        int i = 0;
        for (auto v : mesh.fv_range(f))
            t[i++] = to_eigen(mesh.point(v));
        best = std::min(best, point_triangle_distance(p, t[0], t[1], t[2]));
    }
    return best;
}

TEST(Pipeline, QuadsOnlyGivesAClosedMeshOfConvexQuadsOnTheInput)
{
    RemeshOptions o;
    o.delta = 0.06;
    o.quads_only = true;
    const RemeshResult r = remesh::remesh(fandisk(), o);
    const PolygonMesh& m = r.mesh;
    ASSERT_GT(m.faces.size(), 100u);
    std::map<std::pair<int, int>, int> sides;
    for (const auto& q : m.faces) {
        ASSERT_EQ(q.size(), 4u);
        const Vec3 normal = (m.points[q[2]] - m.points[q[0]]).cross(m.points[q[3]] - m.points[q[1]]);
        for (int k = 0; k < 4; ++k) { // convex: every corner turns along the diagonals' normal
            const Vec3& p = m.points[q[k]];
            EXPECT_GT((m.points[q[(k + 1) % 4]] - p).cross(m.points[q[(k + 3) % 4]] - p).dot(normal), 0.0);
            ++sides[{std::min(q[k], q[(k + 1) % 4]), std::max(q[k], q[(k + 1) % 4])}];
        }
    }
    for (const auto& [edge, faces] : sides)
        EXPECT_EQ(faces, 2); // closed, manifold
    const io::MeshDiagnosis d = io::validate(m);
    EXPECT_EQ(d.boundary_edges + d.non_manifold_edges + d.non_manifold_vertices + d.inconsistent_orientation_edges, 0);
    EXPECT_EQ(d.genus, 0);
    const double diagonal = bounding_box_diagonal(fandisk());
    for (const Vec3& p : m.points) // every point on the input
        EXPECT_LT(distance_to(fandisk(), p), 1e-6 * diagonal);
    for (const auto& [a, b] : m.feature_edges) // feature edges are edges of the quads
        EXPECT_EQ(sides.count({std::min(a, b), std::max(a, b)}), 1u);
    EXPECT_FALSE(m.feature_edges.empty());
    EXPECT_EQ(r.delta, o.delta); // the output's spacing, not the one of the run at twice it
}

TEST(Pipeline, QuadsOnlyRefusesADeltaOfHalfTheDiagonal)
{
    RemeshOptions o;
    o.delta = 0.5;
    o.quads_only = true;
    EXPECT_THROW(remesh::remesh(fandisk(), o), InvalidInput);
}

TEST(Pipeline, TargetFacesMustNotBeNegative)
{
    RemeshOptions o;
    o.target_faces = -1;
    EXPECT_THROW(remesh::remesh(fandisk(), o), InvalidInput);
}

TEST(Pipeline, OneCallRepairsAnUnweldedSoupAndSaysSo)
{
    const PolygonMesh cube = test::make_cube(6);
    PolygonMesh soup;
    for (const auto& face : cube.faces) {
        std::vector<int> own;
        for (int v : face) {
            own.push_back(static_cast<int>(soup.points.size()));
            soup.points.push_back(cube.points[v]);
        }
        soup.faces.push_back(own);
    }
    RemeshOptions o;
    o.delta = 0.1;
    const RemeshResult r = remesh::remesh(soup, o);
    EXPECT_EQ(r.repair.duplicate_vertices_merged, static_cast<int>(soup.points.size() - cube.points.size()));
    EXPECT_FALSE(r.repair.messages.empty());
    const io::MeshDiagnosis d = io::validate(r.mesh);
    EXPECT_EQ(d.components, 1);
    EXPECT_EQ(d.boundary_edges, 0);
    EXPECT_EQ(d.non_manifold_edges + d.non_manifold_vertices + d.inconsistent_orientation_edges, 0);
    EXPECT_EQ(d.genus, 0);

    o.repair.strict = true; // welding is what strict allows
    EXPECT_NO_THROW(remesh::remesh(soup, o));
}

TEST(Pipeline, TargetFacesStopsWhereComponentsOfTheirOwnHoldTheCount)
{
    // A cube of side 1 and 40 cubes of side 0.02 beside it: each small one is remeshed at a spacing of its own into
    // faces of its own whatever delta is, about 760 in all, so no delta reaches 380 faces. The search must see that
    // the count stopped moving instead of running to its limit, and keep the closest result.
    PolygonMesh mesh = test::make_cube(8);
    for (int k = 0; k < 40; ++k)
        mesh = test::make_union(mesh, test::make_cube(2, 0.02), Vec3(1.5 + 0.05 * (k % 10), 0.1 * (k / 10), 0));
    RemeshOptions o;
    o.target_faces = 380;
    const RemeshResult r = remesh::remesh(build_trimesh(mesh), o);
    EXPECT_GT(r.components_remeshed_apart + r.components_kept_as_triangles, 0);
    EXPECT_GT(r.mesh.faces.size(), 418u); // out of reach
    EXPECT_LE(r.runs, 4); // delta would otherwise grow run by run to its largest, 0.5
    EXPECT_EQ(io::validate(r.mesh).boundary_edges, 0);
}

TEST(Pipeline, ComponentsTooSmallForTheSpacingAreRemeshedApart)
{
    // A cube of side 1 and one of side 0.05 far away: at delta 5% of a diagonal of about 17, the small cube is 20
    // times smaller than the spacing.
    const PolygonMesh both = test::make_union(test::make_cube(8), test::make_cube(4, 0.05), Vec3(9, 9, 9));
    RemeshOptions o;
    const RemeshResult r = remesh::remesh(build_trimesh(both), o);
    EXPECT_EQ(r.components_remeshed_apart + r.components_kept_as_triangles, 1);
    const io::MeshDiagnosis d = io::validate(r.mesh);
    EXPECT_EQ(d.components, 2);
    EXPECT_EQ(d.boundary_edges, 0);
    EXPECT_EQ(d.non_manifold_edges + d.non_manifold_vertices + d.inconsistent_orientation_edges, 0);
    // Every output vertex lies in the box of one of the two cubes, within 2% of that cube's side (lifting extrapolates
    // a little across sharp edges).
    for (const Vec3& p : r.mesh.points) {
        const bool big = (p.array() >= -0.02).all() && (p.array() <= 1.02).all();
        const bool small = (p.array() >= 9 - 0.001).all() && (p.array() <= 9.051).all();
        EXPECT_TRUE(big || small) << p.transpose();
    }
}

} // namespace
} // namespace remesh
