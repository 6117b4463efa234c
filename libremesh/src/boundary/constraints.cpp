// Boundary constraints: closed-form least-squares arc cubics of equation (1) and their equidistant samples (paper Section 4).
#include "remesh/boundary/constraints.h"

#include "remesh/core/errors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

namespace remesh {

namespace {

// Gram matrix of the cubic Bernstein basis on [0, 1]: G[j][k] = C(3,j) C(3,k) / (7 C(6,j+k)).
constexpr double bernstein_gram(int j, int k)
{
    constexpr double binom3[4] = {1, 3, 3, 1};
    constexpr double binom6[7] = {1, 6, 15, 20, 15, 6, 1};
    return binom3[j] * binom3[k] / (7.0 * binom6[j + k]);
}

// 3-point Gauss-Legendre on [0, 1]: exact for polynomials up to degree 5 (cubic times linear is degree 4).
constexpr std::array<double, 3> gauss_x = {0.1127016653792583, 0.5, 0.8872983346207417};
constexpr std::array<double, 3> gauss_w = {0.2777777777777778, 0.4444444444444444, 0.2777777777777778};

std::array<double, 4> bernstein(double u)
{
    const double v = 1.0 - u;
    return {v * v * v, 3 * v * v * u, 3 * v * u * u, u * u * u};
}

// Cumulative arc length of a cubic at `pieces` uniform parameter steps, for inverting the arc length.
class ArcLengthTable {
public:
    explicit ArcLengthTable(const Bezier3& curve, int pieces = 128) : curve_(curve), cumulative_(pieces + 1, 0.0)
    {
        for (int k = 0; k < pieces; ++k)
            cumulative_[k + 1] = cumulative_[k] + curve.length_between(step(k), step(k + 1), 1);
    }

    double total() const { return cumulative_.back(); }
    const Bezier3& curve() const { return curve_; }

    // The parameter u in [0, 1] at which the arc length from u = 0 equals `length`.
    double parameter_at(double length) const
    {
        const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), length);
        const int k = std::clamp(static_cast<int>(it - cumulative_.begin()) - 1, 0, pieces() - 1);
        double lo = step(k), hi = step(k + 1);
        for (int iter = 0; iter < 48; ++iter) {
            const double mid = 0.5 * (lo + hi);
            if (cumulative_[k] + curve_.length_between(step(k), mid, 1) < length)
                lo = mid;
            else
                hi = mid;
        }
        return 0.5 * (lo + hi);
    }

private:
    int pieces() const { return static_cast<int>(cumulative_.size()) - 1; }
    double step(int k) const { return static_cast<double>(k) / pieces(); }

    const Bezier3& curve_;
    std::vector<double> cumulative_;
};

// Number of pieces n (n - 1 inner samples) whose spacing length / n is closest to delta, at least one; with
// `inner_sample` at least two (one inner sample) unless the arc is shorter than delta / 2.
int sample_pieces(double length, double delta, bool inner_sample)
{
    const double ratio = length / delta;
    const int lo = std::max(1, static_cast<int>(std::floor(ratio)));
    const int hi = lo + 1;
    const int closest = std::abs(length / lo - delta) <= std::abs(length / hi - delta) ? lo : hi;
    return inner_sample && length >= 0.5 * delta ? std::max(closest, 2) : closest;
}

std::vector<Vec3> arc_polyline(const TriMesh& mesh, const Arc& arc)
{
    std::vector<Vec3> polyline;
    polyline.reserve(arc.vertices.size());
    for (int v : arc.vertices) {
        if (v < 0 || v >= static_cast<int>(mesh.n_vertices()))
            throw InvalidInput("compute_constraints: arc vertex " + std::to_string(v) + " is not a mesh vertex");
        polyline.push_back(to_eigen(mesh.point(TriMesh::VertexHandle(v))));
    }
    return polyline;
}

class ConstraintBuilder {
public:
    ConstraintBuilder(const TriMesh& mesh, const SegmentationGraph& graph, const ConstraintOptions& options)
        : mesh_(mesh), graph_(graph), options_(options), anchor_point_(mesh.n_vertices(), -1)
    {
    }

    Constraints run()
    {
        if (!(options_.delta > 0.0))
            throw InvalidInput("compute_constraints: the sample spacing delta must be positive");
        if (options_.min_loop_points < 3)
            throw InvalidInput("compute_constraints: a boundary loop needs at least 3 points");
        result_.delta = options_.delta * bounding_box_diagonal(mesh_);
        for (int v : graph_.anchors)
            anchor_point(v);

        // Equation (1) for every arc and the piece count of spacing closest to delta.
        std::vector<Bezier3> curves;
        std::vector<ArcLengthTable> tables; // refers to curves, which never reallocates
        std::vector<std::vector<double>> s(graph_.arcs.size());
        std::vector<double> length(graph_.arcs.size());
        std::vector<int> pieces(graph_.arcs.size());
        curves.reserve(graph_.arcs.size());
        tables.reserve(graph_.arcs.size());
        for (std::size_t a = 0; a < graph_.arcs.size(); ++a) {
            const Arc& arc = graph_.arcs[a];
            if (arc.vertices.size() < 2)
                throw InvalidInput("compute_constraints: an arc needs at least two vertices");
            const std::vector<Vec3> polyline = arc_polyline(mesh_, arc);
            s[a] = arc_length_parameters(polyline);
            curves.push_back(fit_arc_cubic<3>(polyline, s[a]));
            tables.emplace_back(curves.back());
            length[a] = tables.back().total();
            pieces[a] = sample_pieces(length[a], result_.delta, options_.inner_sample_on_short_arcs);
        }
        add_pieces_to_parallel_arcs(pieces);
        add_pieces_to_short_loops(length, pieces);

        result_.arcs.reserve(graph_.arcs.size());
        for (std::size_t a = 0; a < graph_.arcs.size(); ++a) {
            result_.arcs.push_back(sample_arc(graph_.arcs[a], tables[a], std::move(s[a]), pieces[a]));
            report_progress(options_.progress, "constraints", double(a + 1) / graph_.arcs.size());
        }
        return std::move(result_);
    }

private:
    // The constraint point id of an anchor vertex, created on first use.
    int anchor_point(int vertex)
    {
        if (vertex < 0 || vertex >= static_cast<int>(anchor_point_.size()))
            throw InvalidInput("compute_constraints: anchor " + std::to_string(vertex) + " is not a mesh vertex");
        if (anchor_point_[vertex] < 0) {
            anchor_point_[vertex] = add_point(to_eigen(mesh_.point(TriMesh::VertexHandle(vertex))), vertex);
        }
        return anchor_point_[vertex];
    }

    int add_point(const Vec3& p, int vertex)
    {
        result_.points.push_back(p);
        result_.point_vertex.push_back(vertex);
        return static_cast<int>(result_.points.size()) - 1;
    }

    // Two arcs between the same two anchors, neither with an inner sample, would both be the one output edge
    // between those anchors, which four faces would then share (seen where a small region sits in a notch
    // of another): every such arc gets an inner sample.
    void add_pieces_to_parallel_arcs(std::vector<int>& pieces) const
    {
        std::map<std::pair<int, int>, std::vector<int>> unsampled; // anchor pair -> arcs of one piece
        for (std::size_t a = 0; a < graph_.arcs.size(); ++a) {
            const Arc& arc = graph_.arcs[a];
            const int u = arc.vertices.front(), v = arc.vertices.back();
            if (pieces[a] == 1 && u != v)
                unsampled[std::minmax(u, v)].push_back(static_cast<int>(a));
        }
        for (const auto& [ends, arcs] : unsampled)
            if (arcs.size() > 1)
                for (int a : arcs)
                    pieces[a] = 2;
    }

    // A region's boundary loop with fewer than min_loop_points points (arcs shorter than delta) could only be
    // a triangle or less: its longest arcs, by length per piece, get one more piece each until it has enough.
    // Both regions of an arc see the added sample.
    void add_pieces_to_short_loops(const std::vector<double>& length, std::vector<int>& pieces) const
    {
        for (const RegionBoundary& region : graph_.regions) {
            for (const RegionLoop& loop : region.loops) {
                if (loop.arcs.empty())
                    continue;
                auto points = [&] {
                    int n = 0;
                    for (const LoopArc& la : loop.arcs)
                        n += pieces.at(la.arc);
                    return n;
                };
                while (points() < options_.min_loop_points) {
                    const auto longest = std::max_element(loop.arcs.begin(), loop.arcs.end(),
                        [&](const LoopArc& x, const LoopArc& y) {
                            return length[x.arc] / pieces[x.arc] < length[y.arc] / pieces[y.arc];
                        });
                    ++pieces[longest->arc];
                }
            }
        }
    }

    ArcConstraint sample_arc(const Arc& arc, const ArcLengthTable& table, std::vector<double> s, int pieces)
    {
        ArcConstraint c;
        c.s = std::move(s);
        c.curve = table.curve();
        const double s_m = c.s.back();
        c.t.push_back(0.0);
        c.samples.push_back(anchor_point(arc.vertices.front()));
        for (int k = 1; k < pieces; ++k) {
            const double u = table.parameter_at(table.total() * k / pieces);
            c.t.push_back(u * s_m);
            c.samples.push_back(add_point(c.curve.eval(u), -1));
        }
        c.t.push_back(s_m);
        c.samples.push_back(anchor_point(arc.vertices.back()));
        return c;
    }

    const TriMesh& mesh_;
    const SegmentationGraph& graph_;
    const ConstraintOptions& options_;
    std::vector<int> anchor_point_; // mesh vertex -> constraint point id, -1 where none
    Constraints result_;
};

} // namespace

template <int Dim>
CubicBezier<Dim> fit_arc_cubic(const std::vector<Eigen::Matrix<double, Dim, 1>>& polyline, const std::vector<double>& s)
{
    using Point = Eigen::Matrix<double, Dim, 1>;
    if (polyline.size() < 2 || polyline.size() != s.size())
        throw InvalidInput("fit_arc_cubic: needs at least two vertices and one parameter per vertex");
    CubicBezier<Dim> c;
    c.p[0] = polyline.front();
    c.p[3] = polyline.back();
    const double length = s.back() - s.front();
    if (!(length > 0.0)) { // a degenerate arc: every point at its (single) position
        c.p[1] = c.p[0];
        c.p[2] = c.p[3];
        return c;
    }

    // Right-hand side: integrals of B_1 and B_2 against the piecewise-linear polyline, exact per segment.
    Point rhs1 = Point::Zero(), rhs2 = Point::Zero();
    for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
        const double h = s[i + 1] - s[i];
        if (!(h > 0.0))
            continue;
        for (int q = 0; q < 3; ++q) {
            const double x = gauss_x[q];
            const Point lin = (1.0 - x) * polyline[i] + x * polyline[i + 1];
            const auto b = bernstein((s[i] - s.front() + x * h) / length);
            rhs1 += (gauss_w[q] * h * b[1]) * lin;
            rhs2 += (gauss_w[q] * h * b[2]) * lin;
        }
    }
    // Move the fixed end points' share to the right; the Gram entries scale by the length of [0, s_m].
    rhs1 -= length * (bernstein_gram(1, 0) * c.p[0] + bernstein_gram(1, 3) * c.p[3]);
    rhs2 -= length * (bernstein_gram(2, 0) * c.p[0] + bernstein_gram(2, 3) * c.p[3]);
    const double g11 = length * bernstein_gram(1, 1), g12 = length * bernstein_gram(1, 2),
                 g22 = length * bernstein_gram(2, 2);
    const double det = g11 * g22 - g12 * g12;
    c.p[1] = (g22 * rhs1 - g12 * rhs2) / det;
    c.p[2] = (g11 * rhs2 - g12 * rhs1) / det;
    return c;
}

template CubicBezier<2> fit_arc_cubic<2>(const std::vector<Eigen::Matrix<double, 2, 1>>&, const std::vector<double>&);
template CubicBezier<3> fit_arc_cubic<3>(const std::vector<Eigen::Matrix<double, 3, 1>>&, const std::vector<double>&);

std::vector<double> arc_length_parameters(const std::vector<Vec3>& polyline)
{
    std::vector<double> s(polyline.size(), 0.0);
    for (std::size_t i = 1; i < polyline.size(); ++i)
        s[i] = s[i - 1] + (polyline[i] - polyline[i - 1]).norm();
    return s;
}

Constraints compute_constraints(const TriMesh& mesh, const SegmentationGraph& graph, const ConstraintOptions& options)
{
    return ConstraintBuilder(mesh, graph, options).run();
}

} // namespace remesh
