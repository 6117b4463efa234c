// The segmentation graph: anchors, the arcs between them and every region's ordered boundary loops (paper Section 4, "Segmentation connectivity").
#include "remesh/boundary/graph.h"
#include "remesh/boundary/constraints.h"

#include "remesh/core/errors.h"
#include "remesh/core/math.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace remesh {
namespace {

using Halfedge = TriMesh::HalfedgeHandle;
using Path = std::vector<Halfedge>; ///< consecutive halfedges of one arc, its left region on their faces

constexpr int kCornerWindow = 3; ///< edges on each side over which an arc's turn angle is measured

class GraphBuilder {
public:
    GraphBuilder(const TriMesh& mesh, const std::vector<int>& labels, int num_regions, const GraphOptions& options)
        : mesh_(mesh), labels_(labels), num_regions_(num_regions), options_(options)
    {
    }

    SegmentationGraph run()
    {
        mark_anchors();
        trace_arcs_from_anchors();
        trace_anchorless_cycles();
        split_corners();
        split_badly_fitted();
        auto loops = build_loops();
        for (int pass = 0; pass < 8 && split_short_loops(loops); ++pass)
            loops = build_loops();
        return assemble(std::move(loops));
    }

private:
    struct Use {
        int arc = -1;
        bool reversed = false;
    };

    // --- halfedge predicates ------------------------------------------------------------------------

    int region(Halfedge h) const
    {
        const auto f = mesh_.face_handle(h);
        return f.is_valid() ? labels_[f.idx()] : -1;
    }
    Halfedge opposite(Halfedge h) const { return mesh_.opposite_halfedge_handle(h); }
    bool separating(Halfedge h) const { return region(h) != region(opposite(h)); }
    int from(Halfedge h) const { return mesh_.from_vertex_handle(h).idx(); }
    int to(Halfedge h) const { return mesh_.to_vertex_handle(h).idx(); }
    Vec3 point(int v) const { return to_eigen(mesh_.point(TriMesh::VertexHandle(v))); }

    // The orientation an arc is walked in: a region on its left, the smaller one where both sides are regions.
    bool canonical(Halfedge h) const
    {
        const int l = region(h), r = region(opposite(h));
        return l >= 0 && (r < 0 || l < r);
    }

    // The next boundary halfedge of region(h) after h, turning around h's end vertex inside the region.
    Halfedge next_boundary(Halfedge h) const
    {
        auto g = mesh_.next_halfedge_handle(h);
        while (!separating(g))
            g = mesh_.next_halfedge_handle(opposite(g));
        return g;
    }

    // --- anchors and arcs ---------------------------------------------------------------------------

    // An anchor is a vertex with three or more separating edges: three regions meet there, or two at the
    // mesh boundary (which counts as a region), or one region touches itself there.
    void mark_anchors()
    {
        anchor_.assign(mesh_.n_vertices(), 0);
        for (auto v : mesh_.vertices()) {
            int degree = 0;
            for (auto h : mesh_.voh_range(v))
                degree += separating(h) ? 1 : 0;
            anchor_[v.idx()] = degree >= 3;
        }
    }

    Path trace_from(Halfedge h, std::vector<char>& used) const
    {
        Path path;
        for (;;) {
            path.push_back(h);
            used[mesh_.edge_handle(h).idx()] = 1;
            if (anchor_[to(h)])
                break;
            h = next_boundary(h);
            if (used[mesh_.edge_handle(h).idx()])
                break; // back at the start of a closed cycle
        }
        return path;
    }

    void trace_arcs_from_anchors()
    {
        used_.assign(mesh_.n_edges(), 0);
        for (auto v : mesh_.vertices()) {
            if (!anchor_[v.idx()])
                continue;
            for (auto h : mesh_.voh_range(v))
                if (separating(h) && canonical(h) && !used_[mesh_.edge_handle(h).idx()])
                    paths_.push_back(trace_from(h, used_));
        }
    }

    // A closed cycle of separating edges with no anchor (a circle between two regions, a hole rim, the
    // boundary of a one-region mesh). On the mesh boundary, anchors go to its corners (turns above
    // corner_angle_deg), then into the middle of the longest pieces until it has min_arcs_per_loop arcs.
    // Otherwise, or without corners, it is cut at points spread by arc length (corners are then found by
    // split_corners; between two regions a corner test over the whole cycle finds the stairs of anisotropic
    // meshes, e.g. around a thin cylinder, whose extra anchors fold the output at a coarse spacing).
    void trace_anchorless_cycles()
    {
        for (auto e : mesh_.edges()) {
            if (used_[e.idx()])
                continue;
            Halfedge h = mesh_.halfedge_handle(e, 0);
            if (!separating(h))
                continue;
            if (!canonical(h))
                h = opposite(h);
            const bool on_mesh_boundary = region(opposite(h)) < 0;
            Path cycle = trace_from(h, used_);
            std::vector<int> cuts = on_mesh_boundary ? cycle_corners(cycle) : std::vector<int>{};
            if (cuts.empty()) {
                const int pieces = std::clamp(options_.min_arcs_per_loop, 1, static_cast<int>(cycle.size()));
                cuts = spread_cuts(cycle, pieces);
            } else {
                const int shift = cuts.front();
                std::rotate(cycle.begin(), cycle.begin() + shift, cycle.end());
                for (int& c : cuts)
                    c -= shift;
                split_longest_pieces(cycle, cuts);
            }
            for (std::size_t k = 0; k < cuts.size(); ++k) {
                const int end = k + 1 < cuts.size() ? cuts[k + 1] : static_cast<int>(cycle.size());
                paths_.emplace_back(cycle.begin() + cuts[k], cycle.begin() + end);
                anchor_[from(cycle[cuts[k]])] = 1;
            }
        }
    }

    // The corners of a closed cycle, increasing: vertices (from(cycle[j])) where it turns by more than
    // corner_angle_deg both over a window of a sixteenth of the cycle's length and over twice that (so
    // zigzags of edges are no corners), the sharpest within its window. A window reaches the chord end at
    // that distance, at least one edge and less than half the cycle away, so short and long edges are
    // treated alike; a circle turns by 22.5 and 45 degrees over the two windows.
    std::vector<int> cycle_corners(const Path& cycle) const
    {
        const int n = static_cast<int>(cycle.size());
        std::vector<int> corners;
        if (n < 3)
            return corners;
        auto vertex = [&](int j) { return point(from(cycle[((j % n) + n) % n])); };
        const double window = lengths(cycle).back() / 16.0;
        // The turn at j over `w`, and the reach (edges back and ahead) of its chords.
        auto turn_over = [&](int j, double w, int& back, int& ahead) {
            const Vec3 p = vertex(j);
            back = ahead = 1;
            while (2 * (back + 1) < n && (p - vertex(j - back)).norm() < w)
                ++back;
            while (2 * (ahead + 1) < n && (vertex(j + ahead) - p).norm() < w)
                ++ahead;
            return turn_between(p - vertex(j - back), vertex(j + ahead) - p);
        };
        std::vector<int> back(n), ahead(n);
        std::vector<double> turn(n);
        for (int j = 0; j < n; ++j) {
            int b2 = 0, a2 = 0;
            turn[j] = std::min(turn_over(j, window, back[j], ahead[j]), turn_over(j, 2.0 * window, b2, a2));
        }
        for (int j = 0; j < n; ++j) {
            bool sharpest = turn[j] > options_.corner_angle_deg;
            for (int d = 1; d < back[j] && sharpest; ++d)
                sharpest = turn[j] > turn[(j - d + n) % n];
            for (int d = 1; d < ahead[j] && sharpest; ++d)
                sharpest = turn[j] >= turn[(j + d) % n];
            if (sharpest)
                corners.push_back(j);
        }
        return corners;
    }

    // Adds cuts (increasing edge indices into the closed `cycle`, the first 0) in the middle (by length) of
    // the longest piece until there are min_arcs_per_loop pieces or no piece has two edges.
    void split_longest_pieces(const Path& cycle, std::vector<int>& cuts) const
    {
        const auto s = lengths(cycle);
        const int n = static_cast<int>(cycle.size());
        while (static_cast<int>(cuts.size()) < options_.min_arcs_per_loop) {
            int best = -1;
            double best_length = 0.0;
            for (std::size_t k = 0; k < cuts.size(); ++k) {
                const int end = k + 1 < cuts.size() ? cuts[k + 1] : n;
                if (end - cuts[k] >= 2 && s[end] - s[cuts[k]] > best_length) {
                    best = static_cast<int>(k);
                    best_length = s[end] - s[cuts[k]];
                }
            }
            if (best < 0)
                return;
            const int begin = cuts[best], end = best + 1 < static_cast<int>(cuts.size()) ? cuts[best + 1] : n;
            const double middle = 0.5 * (s[begin] + s[end]);
            int cut = begin + 1;
            while (cut + 1 < end && std::abs(s[cut + 1] - middle) < std::abs(s[cut] - middle))
                ++cut;
            cuts.insert(cuts.begin() + best + 1, cut);
        }
    }

    // Cumulative lengths at the vertices of a path (entry i at from(path[i]), the last at its end).
    std::vector<double> lengths(const Path& path) const
    {
        std::vector<double> s(1, 0.0);
        for (Halfedge h : path)
            s.push_back(s.back() + (point(to(h)) - point(from(h))).norm());
        return s;
    }

    // `pieces` strictly increasing halfedge indices (the first 0) that cut the path into pieces of about equal length.
    std::vector<int> spread_cuts(const Path& path, int pieces) const
    {
        const auto s = lengths(path);
        const int n = static_cast<int>(path.size());
        std::vector<int> cuts(1, 0);
        for (int k = 1; k < pieces; ++k) {
            const double target = s.back() * k / pieces;
            int i = cuts.back() + 1;
            while (i + 1 < n && std::abs(s[i + 1] - target) < std::abs(s[i] - target))
                ++i;
            cuts.push_back(std::min(i, n - (pieces - k))); // leave at least one edge per later piece
        }
        return cuts;
    }

    // --- corners --------------------------------------------------------------------------------------

    // The angle (degrees) by which a path turns from the chord `in` to the chord `out`.
    static double turn_between(const Vec3& in, const Vec3& out)
    {
        const double c = in.dot(out) / std::max(in.norm() * out.norm(), 1e-300);
        return std::acos(std::clamp(c, -1.0, 1.0)) * kDegPerRad;
    }

    // The turn angle (degrees) at the start of path[i]: between the chords to the path points a window
    // before and after it, the window being corner_window long (at least one edge; truncated at the path's
    // ends) or, when that is 0, kCornerWindow edges each side (fewer, the same both sides, near the ends), more
    // where those are shorter than min_corner_window.
    double turn_angle(const Path& path, int i) const
    {
        const int n = static_cast<int>(path.size());
        const Vec3 p = point(from(path[i]));
        int back = 1, ahead = 1;
        if (options_.corner_window > 0.0) {
            while (back < i && (p - point(from(path[i - back]))).norm() < options_.corner_window)
                ++back;
            while (ahead < n - i && (point(to(path[i + ahead - 1])) - p).norm() < options_.corner_window)
                ++ahead;
        } else {
            back = ahead = std::min({kCornerWindow, i, n - i});
            // On a fine mesh three edges are a short stretch: widen both sides alike up to min_corner_window.
            const auto chord_back = [&] { return (p - point(from(path[i - back]))).norm(); };
            const auto chord_ahead = [&] { return (point(to(path[i + ahead - 1])) - p).norm(); };
            while (options_.min_corner_window > 0.0 && back < i && ahead < n - i &&
                   std::min(chord_back(), chord_ahead()) < options_.min_corner_window) {
                ++back;
                ++ahead;
            }
        }
        return turn_between(p - point(from(path[i - back])), point(to(path[i + ahead - 1])) - p);
    }

    // Splits arcs at the vertices where they turn by more than corner_angle_deg (the sharpest vertex of
    // each run of such vertices; at least two edges from either end).
    void split_corners()
    {
        std::vector<Path> result;
        for (const Path& path : paths_) {
            const int n = static_cast<int>(path.size());
            std::vector<int> cuts(1, 0);
            int run_best = -1;
            double run_angle = 0.0;
            for (int i = 2; i <= n - 2; ++i) {
                const double a = turn_angle(path, i);
                if (a > options_.corner_angle_deg) {
                    if (run_best < 0 || a > run_angle) {
                        run_best = i;
                        run_angle = a;
                    }
                    continue;
                }
                if (run_best >= 0)
                    cuts.push_back(run_best);
                run_best = -1;
            }
            if (run_best >= 0)
                cuts.push_back(run_best);
            for (std::size_t k = 0; k < cuts.size(); ++k) {
                const int end = k + 1 < cuts.size() ? cuts[k + 1] : n;
                result.emplace_back(path.begin() + cuts[k], path.begin() + end);
                anchor_[from(path[cuts[k]])] = 1;
            }
        }
        paths_ = std::move(result);
    }

    // The largest distance of a path's inner vertices from its least-squares cubic (equation 1), and the
    // index of the path vertex where it is reached (-1 for a single edge).
    std::pair<double, int> fit_deviation(const Path& path) const
    {
        std::vector<Vec3> polyline{point(from(path.front()))};
        for (Halfedge h : path)
            polyline.push_back(point(to(h)));
        const Bezier3 cubic = fit_arc_cubic<3>(polyline, arc_length_parameters(polyline));
        constexpr int kSamples = 64;
        std::vector<Vec3> dense;
        for (int k = 0; k <= kSamples; ++k)
            dense.push_back(cubic.eval(static_cast<double>(k) / kSamples));
        double worst = 0.0;
        int at = -1;
        for (int i = 1; i + 1 < static_cast<int>(polyline.size()); ++i) {
            double d = std::numeric_limits<double>::infinity();
            for (int k = 0; k < kSamples; ++k) {
                const Vec3 e = dense[k + 1] - dense[k];
                const double u = std::clamp((polyline[i] - dense[k]).dot(e) / std::max(e.squaredNorm(), 1e-300), 0.0, 1.0);
                d = std::min(d, (polyline[i] - dense[k] - u * e).norm());
            }
            if (d > worst) {
                worst = d;
                at = i;
            }
        }
        return {worst, at};
    }

    // Splits every arc whose cubic misses its edge path by more than fit_tolerance at its worst vertex, until
    // every arc is fitted. This catches corners the turn test cannot see (next to an arc's end, or between
    // edges of very different lengths).
    void split_badly_fitted()
    {
        if (!(options_.fit_tolerance > 0.0))
            return;
        std::vector<Path> result, todo = std::move(paths_);
        while (!todo.empty()) {
            Path path = std::move(todo.back());
            todo.pop_back();
            const auto [deviation, cut] = fit_deviation(path);
            if (cut < 0 || deviation <= options_.fit_tolerance) {
                result.push_back(std::move(path));
                continue;
            }
            anchor_[from(path[cut])] = 1;
            todo.emplace_back(path.begin() + cut, path.end());
            todo.emplace_back(path.begin(), path.begin() + cut);
        }
        paths_ = std::move(result);
    }

    // --- loops ----------------------------------------------------------------------------------------

    Halfedge first_of(const Use& u) const { return u.reversed ? opposite(paths_[u.arc].back()) : paths_[u.arc].front(); }
    Halfedge last_of(const Use& u) const { return u.reversed ? opposite(paths_[u.arc].front()) : paths_[u.arc].back(); }

    // Every region's loops, each a cycle of arc uses with the region on the left.
    std::vector<std::vector<std::vector<Use>>> build_loops() const
    {
        std::vector<int> use_at(mesh_.n_halfedges(), -1); // first halfedge of a use -> 2 * arc + reversed
        std::vector<std::vector<Use>> uses(num_regions_);
        for (int a = 0; a < static_cast<int>(paths_.size()); ++a)
            for (bool reversed : {false, true}) {
                const Use u{a, reversed};
                const int r = region(first_of(u));
                if (r < 0)
                    continue;
                use_at[first_of(u).idx()] = 2 * a + (reversed ? 1 : 0);
                uses[r].push_back(u);
            }
        std::vector<std::vector<std::vector<Use>>> loops(num_regions_);
        std::vector<char> walked(2 * paths_.size(), 0);
        for (int r = 0; r < num_regions_; ++r)
            for (const Use& start : uses[r]) {
                if (walked[2 * start.arc + start.reversed])
                    continue;
                std::vector<Use> loop;
                for (Use u = start; !walked[2 * u.arc + u.reversed];) {
                    walked[2 * u.arc + u.reversed] = 1;
                    loop.push_back(u);
                    const int next = use_at[next_boundary(last_of(u)).idx()];
                    if (next < 0)
                        throw Error("build_segmentation_graph: a region boundary loop does not close");
                    u = Use{next / 2, next % 2 == 1};
                }
                loops[r].push_back(std::move(loop));
            }
        return loops;
    }

    // Splits the longest arcs of every loop with fewer than min_arcs_per_loop arcs at their middle.
    // Returns whether an arc was split.
    bool split_short_loops(const std::vector<std::vector<std::vector<Use>>>& loops)
    {
        std::vector<char> split(paths_.size(), 0);
        bool any = false;
        for (const auto& region_loops : loops)
            for (const auto& loop : region_loops) {
                std::vector<int> arcs;
                for (const Use& u : loop)
                    arcs.push_back(u.arc);
                std::stable_sort(arcs.begin(), arcs.end(),
                                 [&](int a, int b) { return lengths(paths_[a]).back() > lengths(paths_[b]).back(); });
                int missing = options_.min_arcs_per_loop - static_cast<int>(loop.size());
                for (int a : arcs)
                    if (missing > 0 && paths_[a].size() >= 2) {
                        any = any || !split[a];
                        split[a] = 1;
                        --missing;
                    }
            }
        for (std::size_t a = 0; a < split.size(); ++a)
            if (split[a]) {
                const Path path = paths_[a];
                const int cut = spread_cuts(path, 2)[1];
                paths_[a].assign(path.begin(), path.begin() + cut);
                paths_.emplace_back(path.begin() + cut, path.end());
                anchor_[from(path[cut])] = 1;
            }
        return any;
    }

    double loop_length(const std::vector<Use>& loop) const
    {
        double len = 0.0;
        for (const Use& u : loop)
            len += lengths(paths_[u.arc]).back();
        return len;
    }

    // --- output ---------------------------------------------------------------------------------------

    SegmentationGraph assemble(std::vector<std::vector<std::vector<Use>>> loops) const
    {
        SegmentationGraph graph;
        for (const Path& path : paths_) {
            Arc arc;
            arc.vertices.push_back(from(path.front()));
            for (Halfedge h : path)
                arc.vertices.push_back(to(h));
            arc.left_region = region(path.front());
            arc.right_region = region(opposite(path.front()));
            graph.anchors.push_back(arc.vertices.front());
            graph.anchors.push_back(arc.vertices.back());
            graph.arcs.push_back(std::move(arc));
        }
        std::sort(graph.anchors.begin(), graph.anchors.end());
        graph.anchors.erase(std::unique(graph.anchors.begin(), graph.anchors.end()), graph.anchors.end());
        graph.regions.resize(num_regions_);
        for (int r = 0; r < num_regions_; ++r) {
            auto& region_loops = loops[r];
            std::stable_sort(region_loops.begin(), region_loops.end(),
                             [&](const auto& a, const auto& b) { return loop_length(a) > loop_length(b); });
            for (const auto& loop : region_loops) {
                RegionLoop out;
                for (const Use& u : loop)
                    out.arcs.push_back({u.arc, u.reversed});
                graph.regions[r].loops.push_back(std::move(out));
            }
        }
        return graph;
    }

    const TriMesh& mesh_;
    const std::vector<int>& labels_;
    int num_regions_;
    GraphOptions options_;
    std::vector<char> anchor_;
    std::vector<char> used_;
    std::vector<Path> paths_;
};

#ifdef REMESH_CHECK_INVARIANTS
void check_graph(const SegmentationGraph& graph)
{
    for (std::size_t r = 0; r < graph.regions.size(); ++r)
        for (const auto& loop : graph.regions[r].loops)
            for (std::size_t k = 0; k < loop.arcs.size(); ++k) {
                const auto& a = graph.arcs[loop.arcs[k].arc];
                const auto& b = graph.arcs[loop.arcs[(k + 1) % loop.arcs.size()].arc];
                const int end = loop.arcs[k].reversed ? a.vertices.front() : a.vertices.back();
                const int start = loop.arcs[(k + 1) % loop.arcs.size()].reversed ? b.vertices.back() : b.vertices.front();
                const int side = loop.arcs[k].reversed ? a.right_region : a.left_region;
                if (end != start || side != static_cast<int>(r))
                    throw Error("build_segmentation_graph: a boundary loop of region " + std::to_string(r) + " is broken");
            }
}
#endif

} // namespace

SegmentationGraph build_segmentation_graph(const TriMesh& mesh, const std::vector<int>& face_region, int num_regions,
                                           const GraphOptions& options)
{
    if (face_region.size() != mesh.n_faces())
        throw InvalidInput("build_segmentation_graph: " + std::to_string(face_region.size()) + " labels for " +
                           std::to_string(mesh.n_faces()) + " faces");
    for (int r : face_region)
        if (r < 0 || r >= num_regions)
            throw InvalidInput("build_segmentation_graph: label " + std::to_string(r) + " outside [0, " +
                               std::to_string(num_regions) + ")");
    if (options.min_arcs_per_loop < 1)
        throw InvalidInput("build_segmentation_graph: min_arcs_per_loop must be at least 1");
    SegmentationGraph graph = GraphBuilder(mesh, face_region, num_regions, options).run();
#ifdef REMESH_CHECK_INVARIANTS
    check_graph(graph);
#endif
    return graph;
}

} // namespace remesh
