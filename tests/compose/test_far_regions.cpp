// Tests of the regions a remeshed surface leaves far from its input and of the regions at the edges that keep it from being a closed manifold (beyond the paper: the refinement of the segmentation of Section 3 that Section 7's stitch drives).
#include "remesh/compose/far_regions.h"
#include "remesh/compose/stitch.h"

#include "remesh/core/errors.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

using namespace remesh;

namespace {

/// The unit square in z = 0 as a 4 x 2 grid of triangles, its left half (x < 0.5) region 0, its right half region 1.
struct Square {
    TriMesh input;
    std::vector<int> labels;

    Square() : input(build_trimesh(test::make_grid(4, 2)))
    {
        for (auto f : input.faces()) {
            Vec3 c = Vec3::Zero();
            for (auto v : input.fv_range(f))
                c += to_eigen(input.point(v)) / 3.0;
            labels.push_back(c.x() < 0.5 ? 0 : 1);
        }
    }
};

/// Two quads over the square, the left one region 0 and the right one region 1; `lift` raises the right quad's
/// corner (1, 1).
PolygonMesh two_quads(double lift)
{
    PolygonMesh m;
    m.points = {{0, 0, 0}, {0.5, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5, 1, 0}, {1, 1, lift}};
    m.faces = {{0, 1, 4, 3}, {1, 2, 5, 4}};
    m.face_region = {0, 1};
    return m;
}

TEST(FarRegions, AMeshOnItsInputHasNone)
{
    const Square s;
    EXPECT_TRUE(far_from_input(s.input, s.labels, two_quads(0.0), 0.01).regions.empty());
}

TEST(FarRegions, AQuadLeavingTheInputNamesItsRegion)
{
    // The raised corner is 0.3 above the plane: the right quad is farther than 0.1 from the input there, and the
    // input's corner (1, 1, 0) is farther than 0.1 from the raised quad (whose nearest point is above it).
    const Square s;
    EXPECT_EQ(far_from_input(s.input, s.labels, two_quads(0.3), 0.1).regions, (std::vector<int>{1}));
    EXPECT_TRUE(far_from_input(s.input, s.labels, two_quads(0.3), 0.35).regions.empty());
    // The counts: the raised quad alone, and at least the input faces at the corner (1, 1, 0).
    const FarFromInput far = far_from_input(s.input, s.labels, two_quads(0.3), 0.1);
    EXPECT_EQ(far.faces, 1);
    int at_corner = 0;
    for (auto f : s.input.faces())
        for (auto v : s.input.fv_range(f))
            at_corner += (to_eigen(s.input.point(v)) - Vec3(1, 1, 0)).norm() < 1e-12;
    EXPECT_GE(far.input_faces, at_corner);
    EXPECT_GT(at_corner, 0);
}

TEST(FarRegions, AnInputPartTheMeshDoesNotCoverNamesItsRegion)
{
    // Only the left quad: the input's right half lies up to 0.5 from it, the output itself on the input.
    const Square s;
    PolygonMesh left = two_quads(0.0);
    left.faces.pop_back();
    left.face_region.pop_back();
    EXPECT_EQ(far_from_input(s.input, s.labels, left, 0.2).regions, (std::vector<int>{1}));
    EXPECT_TRUE(far_from_input(s.input, s.labels, left, 0.6).regions.empty());
}

TEST(FarRegions, ProbesBetweenTheCornersOfALargeFace)
{
    // A quad whose corners lie on the input but whose middle is far from it: the input is a tent over the unit
    // square with its ridge raised to z = 0.4 along x = 0.5, the quad spans it flat. Its centre lies 0.2 / 0.64 =
    // 0.31 from the tent's slopes, the ridge 0.4 above the quad. The input's label (3) differs from the quad's (7),
    // so each direction of the check shows on its own: the quad is named only if it is probed between its corners.
    PolygonMesh tent;
    tent.points = {{0, 0, 0}, {0.5, 0, 0.4}, {1, 0, 0}, {0, 1, 0}, {0.5, 1, 0.4}, {1, 1, 0}};
    tent.faces = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}};
    const TriMesh input = build_trimesh(tent);
    PolygonMesh flat;
    flat.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    flat.faces = {{0, 1, 2, 3}};
    flat.face_region = {7};
    const std::vector<int> labels(input.n_faces(), 3);
    EXPECT_EQ(far_from_input(input, labels, flat, 0.25).regions, (std::vector<int>{3, 7}));
    EXPECT_EQ(far_from_input(input, labels, flat, 0.35).regions, (std::vector<int>{3}));
    EXPECT_TRUE(far_from_input(input, labels, flat, 0.45).regions.empty());
}

TEST(FarRegions, RejectsABadToleranceOrLabelCount)
{
    const Square s;
    EXPECT_THROW(far_from_input(s.input, s.labels, two_quads(0.0), 0.0), InvalidInput);
    EXPECT_THROW(far_from_input(s.input, {0, 1}, two_quads(0.0), 0.1), InvalidInput);
}

TEST(RegionsAtBadEdges, NamesTheRegionsOfAnEdgeOfThreeFacesAndOfATurnedFace)
{
    // A fan of three triangles on the edge (0, 1) (regions 4, 5, 6), and apart from it two triangles on the edge
    // (3, 4) walked the same way (regions 8, 9); a clean pair (regions 1, 2) and the boundary edges.
    PolygonMesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}};
    m.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
    m.face_region = {4, 5, 6};
    PolygonMesh n;
    n.points = {{5, 0, 0}, {6, 0, 0}, {5.5, 1, 0}, {5.5, -1, 0}};
    n.faces = {{0, 1, 2}, {0, 1, 3}};
    n.face_region = {8, 9};
    for (const auto& f : n.faces) {
        std::vector<int> g = f;
        for (int& v : g)
            v += static_cast<int>(m.points.size());
        m.faces.push_back(g);
    }
    m.points.insert(m.points.end(), n.points.begin(), n.points.end());
    m.face_region.insert(m.face_region.end(), n.face_region.begin(), n.face_region.end());
    EXPECT_EQ(regions_at_bad_edges(m), (std::vector<int>{4, 5, 6, 8, 9}));
    // Every face has a boundary edge too.
    EXPECT_EQ(regions_at_bad_edges(m, true), (std::vector<int>{4, 5, 6, 8, 9}));
    PolygonMesh clean;
    clean.points = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}};
    clean.faces = {{0, 1, 2}, {1, 0, 3}};
    clean.face_region = {1, 2};
    EXPECT_TRUE(regions_at_bad_edges(clean).empty());
    EXPECT_EQ(regions_at_bad_edges(clean, true), (std::vector<int>{1, 2}));
}

TEST(PinchedVertices, TwoFansOnOneVertexPinchItAndOneFanDoesNot)
{
    // A bowtie: two triangles meeting at vertex 0 only (regions 2 and 3); then a closed fan of four triangles
    // around vertex 0 and an open fan of two, both single fans.
    PolygonMesh bowtie;
    bowtie.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
    bowtie.faces = {{0, 1, 2}, {0, 3, 4}};
    bowtie.face_region = {2, 3};
    EXPECT_EQ(pinched_vertices(bowtie), (std::vector<int>{0}));
    EXPECT_EQ(regions_around(bowtie, pinched_vertices(bowtie)), (std::vector<int>{2, 3}));
    PolygonMesh fan;
    fan.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
    fan.faces = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}};
    EXPECT_TRUE(pinched_vertices(fan).empty());
    fan.faces.resize(2);
    EXPECT_TRUE(pinched_vertices(fan).empty());
    // Opposite triangles of the closed fan alone share vertex 0 and nothing else.
    fan.faces = {{0, 1, 2}, {0, 3, 4}};
    EXPECT_EQ(pinched_vertices(fan), (std::vector<int>{0}));
}

} // namespace
