// Hand-built segmentation graphs of labeled grids (two halves; a frame around a square hole), independent of build_segmentation_graph, for the Section 4 tests.
#pragma once

#include "remesh/boundary/graph.h"
#include "test_meshes.h"

#include <utility>
#include <vector>

namespace remesh::test {

/// A labeled grid of make_grid(nx, ny, w, h) with its segmentation graph written out by hand.
struct LabeledGrid {
    PolygonMesh mesh;
    std::vector<int> face_region;
    int num_regions = 0;
    SegmentationGraph graph;
};

namespace detail {

inline int grid_vertex(int nx, int i, int j) { return j * (nx + 1) + i; }

/// The straight grid path from (i0, j0) to (i1, j1) (axis-parallel).
inline std::vector<int> grid_path(int nx, int i0, int j0, int i1, int j1)
{
    std::vector<int> path;
    const int di = (i1 > i0) - (i1 < i0), dj = (j1 > j0) - (j1 < j0);
    for (int i = i0, j = j0;; i += di, j += dj) {
        path.push_back(grid_vertex(nx, i, j));
        if (i == i1 && j == j1)
            break;
    }
    return path;
}

/// Region of each triangle of make_grid: the label of the square it lies in.
template <class Label>
std::vector<int> grid_labels(int nx, int ny, Label label)
{
    std::vector<int> regions;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            regions.push_back(label(i, j));
            regions.push_back(label(i, j));
        }
    return regions;
}

inline int add_arc(SegmentationGraph& g, std::vector<int> vertices, int left, int right)
{
    g.arcs.push_back({std::move(vertices), left, right});
    return static_cast<int>(g.arcs.size()) - 1;
}

} // namespace detail

/// A 2m x n grid split into a left half (region 0, squares i < m) and a right half (region 1); anchors at the
/// four corners and where the middle line meets the boundary; each region's loop has four arcs.
inline LabeledGrid make_two_halves(int m, int n, double w = 1.0, double h = 1.0)
{
    using namespace detail;
    const int nx = 2 * m;
    LabeledGrid g;
    g.mesh = make_grid(nx, n, w, h);
    g.face_region = grid_labels(nx, n, [&](int i, int) { return i < m ? 0 : 1; });
    g.num_regions = 2;
    auto& gr = g.graph;
    gr.anchors = {grid_vertex(nx, 0, 0), grid_vertex(nx, m, 0), grid_vertex(nx, nx, 0),
                  grid_vertex(nx, nx, n), grid_vertex(nx, m, n), grid_vertex(nx, 0, n)};
    const int middle = add_arc(gr, grid_path(nx, m, 0, m, n), 0, 1); // walking +y: region 0 on the left
    const int bl = add_arc(gr, grid_path(nx, 0, 0, m, 0), 0, -1);
    const int tl = add_arc(gr, grid_path(nx, m, n, 0, n), 0, -1);
    const int left = add_arc(gr, grid_path(nx, 0, n, 0, 0), 0, -1);
    const int br = add_arc(gr, grid_path(nx, m, 0, nx, 0), 1, -1);
    const int right = add_arc(gr, grid_path(nx, nx, 0, nx, n), 1, -1);
    const int tr = add_arc(gr, grid_path(nx, nx, n, m, n), 1, -1);
    gr.regions.resize(2);
    gr.regions[0].loops = {RegionLoop{{{bl, false}, {middle, false}, {tl, false}, {left, false}}}};
    gr.regions[1].loops = {RegionLoop{{{br, false}, {right, false}, {tr, false}, {middle, true}}}};
    return g;
}

/// An n x n grid whose squares with i, j in [a, b) form region 1, surrounded by region 0 (a frame with one
/// hole). The outer loop of region 0 is split at the grid corners, the hole at the inner square's corners.
inline LabeledGrid make_frame_with_hole(int n, int a, int b, double size = 1.0)
{
    using namespace detail;
    LabeledGrid g;
    g.mesh = make_grid(n, n, size, size);
    g.face_region = grid_labels(n, n, [&](int i, int j) { return (i >= a && i < b && j >= a && j < b) ? 1 : 0; });
    g.num_regions = 2;
    auto& gr = g.graph;
    gr.anchors = {grid_vertex(n, 0, 0), grid_vertex(n, n, 0), grid_vertex(n, n, n), grid_vertex(n, 0, n),
                  grid_vertex(n, a, a), grid_vertex(n, b, a), grid_vertex(n, b, b), grid_vertex(n, a, b)};
    const int s0 = add_arc(gr, grid_path(n, 0, 0, n, 0), 0, -1);
    const int s1 = add_arc(gr, grid_path(n, n, 0, n, n), 0, -1);
    const int s2 = add_arc(gr, grid_path(n, n, n, 0, n), 0, -1);
    const int s3 = add_arc(gr, grid_path(n, 0, n, 0, 0), 0, -1);
    // The inner square walked counter-clockwise: region 1 on the left, the frame on the right.
    const int h0 = add_arc(gr, grid_path(n, a, a, b, a), 1, 0);
    const int h1 = add_arc(gr, grid_path(n, b, a, b, b), 1, 0);
    const int h2 = add_arc(gr, grid_path(n, b, b, a, b), 1, 0);
    const int h3 = add_arc(gr, grid_path(n, a, b, a, a), 1, 0);
    gr.regions.resize(2);
    gr.regions[0].loops = {RegionLoop{{{s0, false}, {s1, false}, {s2, false}, {s3, false}}},
                           RegionLoop{{{h3, true}, {h2, true}, {h1, true}, {h0, true}}}};
    gr.regions[1].loops = {RegionLoop{{{h0, false}, {h1, false}, {h2, false}, {h3, false}}}};
    return g;
}

/// Lifts a mesh onto the paraboloid z = k (x^2 + y^2) (a curved, non-developable surface).
inline PolygonMesh lift_to_paraboloid(PolygonMesh m, double k)
{
    for (auto& p : m.points)
        p.z() = k * (p.x() * p.x() + p.y() * p.y());
    return m;
}

} // namespace remesh::test
