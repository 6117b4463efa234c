// Tests of the segmentation graph: anchors, arcs and ordered region boundary loops (paper Section 4).
#include "remesh/boundary/graph.h"
#include "remesh/core/errors.h"
#include "remesh/io/io.h"
#include "remesh/segment/topology.h"
#include "remesh/segment/vsa.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace remesh {
namespace {

int face_region_of(const TriMesh& mesh, const std::vector<int>& labels, TriMesh::HalfedgeHandle h)
{
    const auto f = mesh.face_handle(h);
    return f.is_valid() ? labels[f.idx()] : -1;
}

// Checks the graph against the mesh: arcs are edge paths with the stated regions on their sides, every
// separating edge is on exactly one arc, the arc ends are the anchors, loops are closed and walked with
// their region on the left.
void expect_valid_graph(const TriMesh& mesh, const std::vector<int>& labels, int regions, const SegmentationGraph& g,
                        int min_arcs = 3)
{
    std::map<int, int> edge_use; // edge -> number of arcs on it
    std::set<int> ends;
    for (const Arc& arc : g.arcs) {
        ASSERT_GE(arc.vertices.size(), 2u);
        EXPECT_GE(arc.left_region, 0);
        EXPECT_NE(arc.left_region, arc.right_region);
        ends.insert(arc.vertices.front());
        ends.insert(arc.vertices.back());
        for (std::size_t i = 0; i + 1 < arc.vertices.size(); ++i) {
            const auto h = mesh.find_halfedge(TriMesh::VertexHandle(arc.vertices[i]), TriMesh::VertexHandle(arc.vertices[i + 1]));
            ASSERT_TRUE(h.is_valid()) << "arc vertices " << arc.vertices[i] << ", " << arc.vertices[i + 1] << " share no edge";
            EXPECT_EQ(face_region_of(mesh, labels, h), arc.left_region);
            EXPECT_EQ(face_region_of(mesh, labels, mesh.opposite_halfedge_handle(h)), arc.right_region);
            ++edge_use[mesh.edge_handle(h).idx()];
        }
    }
    for (auto e : mesh.edges()) {
        const int a = face_region_of(mesh, labels, mesh.halfedge_handle(e, 0));
        const int b = face_region_of(mesh, labels, mesh.halfedge_handle(e, 1));
        EXPECT_EQ(edge_use[e.idx()], a != b ? 1 : 0) << "edge " << e.idx();
    }
    EXPECT_EQ(std::set<int>(g.anchors.begin(), g.anchors.end()), ends);
    ASSERT_EQ(static_cast<int>(g.regions.size()), regions);
    for (int r = 0; r < regions; ++r) {
        double outer = -1.0;
        for (const RegionLoop& loop : g.regions[r].loops) {
            ASSERT_FALSE(loop.arcs.empty());
            EXPECT_GE(static_cast<int>(loop.arcs.size()), min_arcs);
            double length = 0.0;
            for (std::size_t k = 0; k < loop.arcs.size(); ++k) {
                const LoopArc& u = loop.arcs[k];
                const LoopArc& next = loop.arcs[(k + 1) % loop.arcs.size()];
                const Arc& a = g.arcs[u.arc];
                const Arc& b = g.arcs[next.arc];
                EXPECT_EQ(u.reversed ? a.right_region : a.left_region, r);
                EXPECT_EQ(u.reversed ? a.vertices.front() : a.vertices.back(), next.reversed ? b.vertices.back() : b.vertices.front());
                for (std::size_t i = 0; i + 1 < a.vertices.size(); ++i)
                    length += (mesh.point(TriMesh::VertexHandle(a.vertices[i])) - mesh.point(TriMesh::VertexHandle(a.vertices[i + 1]))).norm();
            }
            if (outer < 0.0)
                outer = length;
            EXPECT_LE(length, outer + 1e-12) << "the outer loop of region " << r << " is not the longest";
        }
    }
}

std::vector<int> cube_side_labels(const TriMesh& mesh)
{
    std::vector<int> labels;
    for (auto f : mesh.faces()) {
        const auto n = mesh.calc_face_normal(f);
        int axis = 0;
        for (int k = 1; k < 3; ++k)
            if (std::abs(n[k]) > std::abs(n[axis]))
                axis = k;
        labels.push_back(2 * axis + (n[axis] > 0 ? 1 : 0));
    }
    return labels;
}

TEST(SegmentationGraph, CubeSidesGiveTheCubeGraph)
{
    const TriMesh mesh = build_trimesh(test::make_cube(5));
    const auto labels = cube_side_labels(mesh);
    const SegmentationGraph g = build_segmentation_graph(mesh, labels, 6);
    expect_valid_graph(mesh, labels, 6, g, 4);
    EXPECT_EQ(g.anchors.size(), 8u);
    EXPECT_EQ(g.arcs.size(), 12u);
    for (const auto& region : g.regions) {
        ASSERT_EQ(region.loops.size(), 1u);
        EXPECT_EQ(region.loops[0].arcs.size(), 4u);
    }
    for (int v : g.anchors) { // the anchors are the cube's corners
        const auto p = mesh.point(TriMesh::VertexHandle(v));
        for (int k = 0; k < 3; ++k)
            EXPECT_TRUE(p[k] == 0.0 || p[k] == 1.0);
    }
}

TEST(SegmentationGraph, SingleSquareRegionIsSplitAtItsCorners)
{
    const TriMesh mesh = build_trimesh(test::make_grid(10, 10));
    const std::vector<int> labels(mesh.n_faces(), 0);
    const SegmentationGraph g = build_segmentation_graph(mesh, labels, 1);
    expect_valid_graph(mesh, labels, 1, g);
    for (const Arc& arc : g.arcs)
        EXPECT_EQ(arc.right_region, -1);
    std::set<int> anchors(g.anchors.begin(), g.anchors.end());
    for (int corner : {0, 10, 110, 120})
        EXPECT_TRUE(anchors.count(corner)) << "square corner " << corner << " is not an anchor";
    ASSERT_EQ(g.regions[0].loops.size(), 1u);
}

// The unit square z = 0 with a fan from (0.5, 0.5) to a bottom side of `n` edges, closed by three large
// triangles: edges of length 1/n and about 1 meet at the square's corners.
PolygonMesh uneven_square(int n)
{
    PolygonMesh m;
    m.points.emplace_back(0.5, 0.5, 0.0);
    for (int i = 0; i <= n; ++i)
        m.points.emplace_back(static_cast<double>(i) / n, 0.0, 0.0);
    m.points.emplace_back(1.0, 1.0, 0.0);
    m.points.emplace_back(0.0, 1.0, 0.0);
    for (int i = 0; i < n; ++i)
        m.faces.push_back({0, 1 + i, 2 + i});
    m.faces.push_back({0, n + 1, n + 2});
    m.faces.push_back({0, n + 2, n + 3});
    m.faces.push_back({0, n + 3, 1});
    return m;
}

// Arcs that do not lie on the segment between their end anchors (that turn a corner of a flat square).
int bent_arcs(const TriMesh& mesh, const SegmentationGraph& g)
{
    int bent = 0;
    for (const Arc& arc : g.arcs) {
        const Vec3 a = to_eigen(mesh.point(TriMesh::VertexHandle(arc.vertices.front())));
        const Vec3 b = to_eigen(mesh.point(TriMesh::VertexHandle(arc.vertices.back())));
        bool straight = true;
        for (int v : arc.vertices) {
            const Vec3 p = to_eigen(mesh.point(TriMesh::VertexHandle(v)));
            straight = straight && (p - a).cross(b - a).norm() < 1e-12;
        }
        bent += straight ? 0 : 1;
    }
    return bent;
}

TEST(SegmentationGraph, CornersOfAnAnchorlessLoopAreItsAnchorsWhateverItsEdgeLengths)
{
    // One region whose boundary has no anchor: a square of two triangles (four edges), and a square whose
    // bottom side has 40 edges and the other sides one each. Every arc must be one straight side.
    for (const PolygonMesh& square : {test::make_grid(1, 1), uneven_square(40)}) {
        const TriMesh mesh = build_trimesh(square);
        const std::vector<int> labels(mesh.n_faces(), 0);
        const SegmentationGraph g = build_segmentation_graph(mesh, labels, 1);
        expect_valid_graph(mesh, labels, 1, g);
        EXPECT_EQ(g.anchors.size(), 4u);
        EXPECT_EQ(g.arcs.size(), 4u);
        EXPECT_EQ(bent_arcs(mesh, g), 0);
    }
}

TEST(SegmentationGraph, ArcsTheirCubicMissesAreSplitWhereTheTurnTestCannotSee)
{
    // The uneven square in two regions (the left half of the fan, and the rest): the rest's boundary arc runs
    // from (0.5, 0) over 20 short edges and three long ones to (0, 0); its corner at (0, 1) is one edge from
    // the end, where the turn test does not look. The fit test splits it there.
    const int n = 40;
    const TriMesh mesh = build_trimesh(uneven_square(n));
    std::vector<int> labels(mesh.n_faces(), 0);
    for (int f = 0; f < n / 2; ++f)
        labels[f] = 1;
    const SegmentationGraph loose = build_segmentation_graph(mesh, labels, 2);
    expect_valid_graph(mesh, labels, 2, loose);
    EXPECT_GT(bent_arcs(mesh, loose), 0);
    GraphOptions options;
    options.fit_tolerance = 0.01;
    const SegmentationGraph fitted = build_segmentation_graph(mesh, labels, 2, options);
    expect_valid_graph(mesh, labels, 2, fitted);
    EXPECT_EQ(bent_arcs(mesh, fitted), 0);
}

TEST(SegmentationGraph, CircleWithoutAnchorsGetsInsertedSharedAnchors)
{
    // A disk region inside an annulus region of a planar grid; with the corner split disabled, the circle
    // gets exactly min_arcs_per_loop arcs from inserted anchors.
    const TriMesh mesh = build_trimesh(test::make_grid(40, 40));
    std::vector<int> labels;
    for (auto f : mesh.faces()) {
        const auto c = mesh.calc_face_centroid(f);
        labels.push_back((c[0] - 0.5) * (c[0] - 0.5) + (c[1] - 0.5) * (c[1] - 0.5) < 0.09 ? 1 : 0);
    }
    GraphOptions options;
    options.corner_angle_deg = 180.0;
    options.min_arcs_per_loop = 4;
    const SegmentationGraph g = build_segmentation_graph(mesh, labels, 2, options);
    expect_valid_graph(mesh, labels, 2, g, 4);
    ASSERT_EQ(g.regions[1].loops.size(), 1u);
    ASSERT_EQ(g.regions[0].loops.size(), 2u);
    EXPECT_EQ(g.regions[1].loops[0].arcs.size(), 4u);
    // The hole loop of the annulus uses the same arcs as the disk's loop, walked the other way.
    std::set<int> disk, hole;
    for (const LoopArc& u : g.regions[1].loops[0].arcs) {
        disk.insert(u.arc);
        EXPECT_EQ(g.arcs[u.arc].right_region == 1, u.reversed);
    }
    for (const LoopArc& u : g.regions[0].loops[1].arcs)
        hole.insert(u.arc);
    EXPECT_EQ(disk, hole);
    for (const LoopArc& u : g.regions[0].loops[0].arcs)
        EXPECT_EQ(g.arcs[u.arc].right_region, -1);
}

// Arcs between two regions (not along the mesh boundary).
int inner_arc_count(const SegmentationGraph& g)
{
    return static_cast<int>(std::count_if(g.arcs.begin(), g.arcs.end(), [](const Arc& a) { return a.right_region >= 0; }));
}

TEST(SegmentationGraph, ArcsAreSplitAtCornersButNotAtStaircaseNoise)
{
    // Lower-left quadrant against the rest: the arc between them turns by 90 degrees at (0.5, 0.5).
    const int n = 20;
    const TriMesh mesh = build_trimesh(test::make_grid(n, n));
    std::vector<int> quadrant, diagonal;
    for (auto f : mesh.faces()) {
        const auto c = mesh.calc_face_centroid(f);
        quadrant.push_back(c[0] < 0.5 && c[1] < 0.5 ? 1 : 0);
        diagonal.push_back(c[0] + c[1] < 1.0 ? 1 : 0);
    }
    const SegmentationGraph q = build_segmentation_graph(mesh, quadrant, 2);
    expect_valid_graph(mesh, quadrant, 2, q);
    const int centre = (n / 2) * (n + 1) + n / 2;
    EXPECT_TRUE(std::count(q.anchors.begin(), q.anchors.end(), centre));
    // The diagonal boundary is a staircase of grid edges: one arc between the two mesh-boundary anchors.
    const SegmentationGraph d = build_segmentation_graph(mesh, diagonal, 2);
    expect_valid_graph(mesh, diagonal, 2, d);
    EXPECT_EQ(inner_arc_count(d), 1);
}

TEST(SegmentationGraph, ACornerWindowIgnoresStairsShorterThanItButNotARealCorner)
{
    // Stairs of three cells (0.1) up to y = 0.8, then flat to the right side: over three edges every step is a
    // 90-degree corner; over a window of 0.3 the stairs are a straight 45-degree line that meets the flat
    // part at 45 degrees, so the arc stays whole. The quadrant's 90-degree corner is found either way.
    const int n = 30;
    const TriMesh mesh = build_trimesh(test::make_grid(n, n));
    std::vector<int> stairs, quadrant;
    for (auto f : mesh.faces()) {
        const auto c = mesh.calc_face_centroid(f);
        stairs.push_back(c[1] < std::min(std::floor(c[0] * 10.0), 7.0) / 10.0 + 0.1 ? 1 : 0);
        quadrant.push_back(c[0] < 0.5 && c[1] < 0.5 ? 1 : 0);
    }
    auto inner_arcs = [&](const std::vector<int>& labels, double window) {
        GraphOptions options;
        options.corner_window = window;
        const SegmentationGraph g = build_segmentation_graph(mesh, labels, 2, options);
        expect_valid_graph(mesh, labels, 2, g);
        return inner_arc_count(g);
    };
    EXPECT_GE(inner_arcs(stairs, 0.0), 8);
    EXPECT_EQ(inner_arcs(stairs, 0.3), 1);
    EXPECT_EQ(inner_arcs(quadrant, 0.0), 2);
    EXPECT_EQ(inner_arcs(quadrant, 0.3), 2);
}

TEST(SegmentationGraph, VsaSegmentationsGiveValidGraphs)
{
    for (const auto& input : {test::make_cylinder(48, 10, 1.0, 1.0), test::make_torus(40, 16), test::make_sphere(16)}) {
        const TriMesh mesh = build_trimesh(input);
        VsaOptions options;
        options.regions = 5;
        const Segmentation s = segment_vsa(mesh, options);
        const SegmentationGraph g = build_segmentation_graph(mesh, s.face_region, s.num_regions);
        expect_valid_graph(mesh, s.face_region, s.num_regions, g);
    }
}

TEST(SegmentationGraph, FandiskGraphSatisfiesEulersFormula)
{
    const TriMesh mesh = build_trimesh(io::read_mesh(test::data_path("fandisk.ply")));
    VsaOptions options;
    options.regions = 30;
    const Segmentation s = segment_vsa(mesh, options);
    const SegmentationGraph g = build_segmentation_graph(mesh, s.face_region, s.num_regions);
    expect_valid_graph(mesh, s.face_region, s.num_regions, g);
    // A closed genus-0 surface cut into disks: anchors - arcs + regions = 2 (holes disconnect the
    // graph: each adds one component, V - E + F = 1 + components).
    int holes = 0;
    for (const auto& region : g.regions)
        holes += static_cast<int>(region.loops.size()) - 1;
    EXPECT_EQ(static_cast<int>(g.anchors.size()) - static_cast<int>(g.arcs.size()) + s.num_regions, 2 + holes);
}

TEST(SegmentationGraph, BadLabelsAreInvalidInput)
{
    const TriMesh mesh = build_trimesh(test::make_grid(2, 2));
    EXPECT_THROW(build_segmentation_graph(mesh, std::vector<int>(3, 0), 1), InvalidInput);
    EXPECT_THROW(build_segmentation_graph(mesh, std::vector<int>(8, 2), 2), InvalidInput);
    GraphOptions options;
    options.min_arcs_per_loop = 0;
    EXPECT_THROW(build_segmentation_graph(mesh, std::vector<int>(8, 0), 1, options), InvalidInput);
}

} // namespace
} // namespace remesh
