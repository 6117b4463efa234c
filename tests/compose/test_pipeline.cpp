// Tests of the pipeline's own jobs (paper Sections 3-7 in one call): the face count target, the one-call API that repairs, components too small for the spacing.
#include "remesh/compose/pipeline.h"
#include "remesh/core/errors.h"
#include "remesh/io/io.h"
#include "remesh/io/validate.h"

#include "test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>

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
