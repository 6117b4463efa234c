// Tests of build_trimesh on clean and broken meshes: it refuses bad topology with TopologyError and never prints.
#include "remesh/core/errors.h"
#include "remesh/io/io.h"
#include "remesh/io/validate.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

using namespace remesh;

namespace {

/// Runs build_trimesh with stderr captured; returns whether it threw TopologyError, and checks nothing was printed.
bool refuses(const PolygonMesh& mesh, const std::string& what)
{
    bool threw = false;
    ::testing::internal::CaptureStderr();
    try {
        build_trimesh(mesh);
    } catch (const TopologyError&) {
        threw = true;
    }
    const std::string printed = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(printed, "") << what << ": build_trimesh printed";
    return threw;
}

} // namespace

TEST(BuildTrimesh, CleanMeshesBuildWithTheRightCounts)
{
    const PolygonMesh quads = test::make_cube(3, 1.0, true);
    const TriMesh t = build_trimesh(quads);
    EXPECT_EQ(t.n_vertices(), quads.points.size());
    EXPECT_EQ(t.n_faces(), 2 * quads.faces.size());
    EXPECT_FALSE(refuses(test::make_sphere(7), "sphere"));
    EXPECT_FALSE(refuses(test::make_grid(4, 4), "grid"));
}

TEST(BuildTrimesh, RefusesBadTopologyWithoutPrinting)
{
    PolygonMesh pinch;
    pinch.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
    pinch.faces = {{0, 1, 2}, {0, 3, 4}};
    EXPECT_TRUE(refuses(pinch, "pinched vertex"));
    PolygonMesh fin;
    fin.points = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}};
    fin.faces = {{0, 1, 2}, {1, 0, 3}, {1, 0, 4}};
    EXPECT_TRUE(refuses(fin, "three faces on an edge"));
    PolygonMesh flipped = test::make_sphere(5);
    std::swap(flipped.faces[3][1], flipped.faces[3][2]);
    EXPECT_TRUE(refuses(flipped, "flipped face"));
    PolygonMesh repeated = test::make_grid(1, 1);
    repeated.faces[0] = {0, 1, 1};
    EXPECT_TRUE(refuses(repeated, "repeated vertex"));
    PolygonMesh out_of_range = test::make_grid(1, 1);
    out_of_range.faces[0][2] = 17;
    EXPECT_THROW(build_trimesh(out_of_range), InvalidInput);
}

TEST(BuildTrimesh, AgreesWithValidateOnTheSharedBadMeshes)
{
    for (const char* name : {"bad_conrod_stl.ply", "bad_moebius.ply", "bad_non_manif_hole.ply",
                             "bad_thingi37989_nonmanifold.ply", "bad_chair_soup.ply", "bad_broken_multicomp.ply",
                             "chassis_upright.ply", "bad_bunny_zipper_holes.ply"}) {
        const PolygonMesh mesh = io::read_mesh(test::data_path(name));
        const io::MeshDiagnosis d = io::validate(mesh);
        const bool buildable = d.non_manifold_edges == 0 && d.non_manifold_vertices == 0 &&
                               d.inconsistent_orientation_edges == 0 && d.degenerate_faces == 0;
        EXPECT_EQ(refuses(mesh, name), !buildable) << name;
    }
}
