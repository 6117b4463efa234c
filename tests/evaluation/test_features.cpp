// Tests of feature preservation: a 6-quad cube follows all 12 sharp edges of a triangulated cube; a shifted one none.
#include "remesh/evaluation/features.h"

#include "test_meshes.h"

#include <gtest/gtest.h>

using namespace remesh;
using namespace remesh::eval;

TEST(Features, SharpEdgesOfCube)
{
    // The cube's 12 edges, each split into n mesh edges; the face diagonals and inner edges are flat.
    for (int n : {1, 3})
        EXPECT_EQ(sharp_edges(test::make_cube(n), 40.0).size(), std::size_t(12 * n));
    EXPECT_TRUE(sharp_edges(test::make_grid(4, 4), 40.0).empty());
    // A UV sphere with 8 rings has dihedral angles of about 180/8 = 22.5 degrees: sharp at 10, not at 40.
    EXPECT_TRUE(sharp_edges(test::make_sphere(8), 40.0).empty());
    EXPECT_FALSE(sharp_edges(test::make_sphere(8), 10.0).empty());
}

TEST(Features, SixQuadCubeCoversTriangulatedCube)
{
    const PolygonMesh reference = test::make_cube(5, 2.0);
    const FeatureStats f = measure_features(test::make_cube(1, 2.0, true), reference);
    EXPECT_EQ(f.sharp_edges, 60u);
    EXPECT_EQ(f.covered_edges, 60u);
    EXPECT_NEAR(f.sharp_length, 12 * 2.0, 1e-12);
    EXPECT_DOUBLE_EQ(f.share_percent(), 100.0);
    EXPECT_DOUBLE_EQ(f.length_share_percent(), 100.0);
}

TEST(Features, ShiftedCubeCoversNothing)
{
    // Shifted by d = 2% of the diagonal along each axis: a shifted edge keeps two of its coordinates in
    // {d, s + d}, so every point of a reference edge is at least d (4 times the tolerance) away from it.
    const double s = 1.0, shift = 0.02 * std::sqrt(3.0) * s;
    PolygonMesh result = test::make_cube(1, s, true);
    for (Vec3& p : result.points)
        p += Vec3(shift, shift, shift);
    const FeatureStats f = measure_features(result, test::make_cube(2, s));
    EXPECT_EQ(f.sharp_edges, 24u);
    EXPECT_EQ(f.covered_edges, 0u);
}

TEST(Features, PartialCoverageCountsEdgesAndLength)
{
    // A result made of the cube's bottom face alone follows the 4 bottom edges: 4 of 12.
    PolygonMesh bottom;
    bottom.points = {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}};
    bottom.faces = {{0, 1, 2, 3}};
    const FeatureStats f = measure_features(bottom, test::make_cube(1));
    EXPECT_EQ(f.sharp_edges, 12u);
    EXPECT_EQ(f.covered_edges, 4u);
    EXPECT_NEAR(f.length_share_percent(), 100.0 * 4 / 12, 1e-9);
}

TEST(Features, ToleranceIsRelativeToDiagonal)
{
    // The same configuration at 13 times the scale gives the same share.
    PolygonMesh small_result = test::make_cube(1, 1.0, true), big_result = test::make_cube(1, 13.0, true);
    for (Vec3& p : small_result.points)
        p.x() += 0.004;
    for (Vec3& p : big_result.points)
        p.x() += 0.004 * 13.0;
    const FeatureStats a = measure_features(small_result, test::make_cube(3, 1.0));
    const FeatureStats b = measure_features(big_result, test::make_cube(3, 13.0));
    EXPECT_EQ(a.covered_edges, b.covered_edges);
    EXPECT_EQ(a.sharp_edges, b.sharp_edges);
}
