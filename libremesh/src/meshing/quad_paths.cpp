// All-quad output without a global split: odd faces matched in pairs through strips of quads that are cut along their length, even faces cut into quads by diagonals (beyond the paper, after Section 7).
#include "remesh/meshing/quads.h"

#include "remesh/core/errors.h"
#include "remesh/core/math.h"

#include <algorithm>
#include <functional>
#include <optional>
#include <queue>
#include <tuple>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace remesh {

namespace {

/// The faces on either side of an edge and where the edge starts in each (face[k] -> face[k + 1]).
struct EdgeSides {
    int face[2] = {-1, -1};
    int slot[2] = {-1, -1};
    int other(int f) const { return face[0] == f ? face[1] : face[0]; }
    int slot_in(int f) const { return face[0] == f ? slot[0] : slot[1]; }
};

/// A strip from an odd face to another (or to the mesh boundary, end -1): the quads it crosses and the edges it
/// crosses, in order; no quads and one edge for two odd faces side by side, which are merged.
struct Strip {
    int start = -1, end = -1;
    std::vector<int> quads; ///< the even faces it crosses (quads mostly)
    std::vector<int> axes;  ///< per face: 0 or 1 for a quad crossed straight through its sides 0 and 2 or 1 and 3, -1
                            ///< for a turn (in and out by sides that are not opposite) or a crossed face of 6 or more sides
    std::vector<std::uint64_t> edges;
};

/// A quad that strips cross already costs this much more per strip (its cut gets thinner).
constexpr double kCrossingCost = 2.0;
/// A turn in a face (in and out by sides that are not opposite) costs this: its cut leaves an irregular vertex.
constexpr double kTurnCost = 4.0;
/// A search stops after this many steps (a strip longer than any mesh here).
constexpr std::size_t kMaxSteps = 1u << 20;

/// A face a strip search entered: by the side at slot `entry`, through `edge`, from step `parent`.
struct StripStep {
    int face, entry, parent;
    std::uint64_t edge;
};

class StripMatcher {
public:
    explicit StripMatcher(const PolygonMesh& mesh) : mesh_(mesh)
    {
        const std::size_t nf = mesh.faces.size();
        for (std::size_t f = 0; f < nf; ++f) {
            const std::vector<int>& face = mesh.faces[f];
            for (std::size_t k = 0; k < face.size(); ++k) {
                EdgeSides& e = edges_[undirected_edge_key(face[k], face[(k + 1) % face.size()])];
                const int side = e.face[0] < 0 ? 0 : 1;
                e.face[side] = static_cast<int>(f);
                e.slot[side] = static_cast<int>(k);
                ++valence_[face[k]];
            }
        }
        for (const auto& [a, b] : mesh.feature_edges)
            features_.insert(undirected_edge_key(a, b));
        matched_.assign(nf, 0);
        for (std::size_t f = 0; f < nf; ++f)
            if (mesh.faces[f].size() % 2 == 1)
                odd_.push_back(static_cast<int>(f));
    }

    /// Matches the odd faces in rounds: each round finds every unmatched face's cheapest strip and keeps those of the
    /// lowest cost whose ends are still free; returns the odd faces left unmatched.
    int match(std::vector<Strip>& strips)
    {
        int left = static_cast<int>(odd_.size());
        while (left > 0) {
            std::vector<std::pair<double, Strip>> found;
            double cheapest = kInf;
            for (int s : odd_)
                if (!matched_[s])
                    if (std::optional<std::pair<double, Strip>> strip = cheapest_strip(s)) {
                        cheapest = std::min(cheapest, strip->first);
                        found.push_back(std::move(*strip));
                    }
            if (found.empty())
                break;
            for (auto& [cost, strip] : found)
                if (cost <= cheapest && take(strip)) {
                    left -= strip.end >= 0 ? 2 : 1;
                    strips.push_back(std::move(strip));
                }
        }
        return left;
    }

    const std::unordered_map<std::uint64_t, EdgeSides>& edges() const { return edges_; }

private:
    const std::vector<int>& face(int f) const { return mesh_.faces[f]; }
    std::uint64_t edge_at(int f, int k) const
    {
        const std::vector<int>& v = face(f);
        const int n = static_cast<int>(v.size());
        return undirected_edge_key(v[(k % n + n) % n], v[((k + 1) % n + n) % n]);
    }

    /// Two odd faces side by side are merged when their union is a simple polygon that leaves both ends of the
    /// edge three edges at least and the edge is no feature.
    bool can_merge(int s, int t, std::uint64_t edge) const
    {
        const auto [a, b] = edge_key_vertices(edge);
        if (features_.count(edge) || valence_.at(a) < 4 || valence_.at(b) < 4)
            return false;
        int shared = 0;
        for (int v : face(s))
            shared += std::count(face(t).begin(), face(t).end(), v) > 0 ? 1 : 0;
        return shared == 2;
    }

    /// Marks the ends of a strip matched and counts its crossings, unless an end is matched already.
    bool take(const Strip& strip)
    {
        if (matched_[strip.start] || (strip.end >= 0 && matched_[strip.end]))
            return false;
        matched_[strip.start] = 1;
        if (strip.end >= 0)
            matched_[strip.end] = 1;
        for (std::size_t i = 0; i < strip.quads.size(); ++i)
            if (strip.axes[i] >= 0)
                ++crossings_[2 * strip.quads[i] + strip.axes[i]];
        return true;
    }

    bool open_odd(int g, int s) const { return g >= 0 && g != s && !matched_[g] && face(g).size() % 2 == 1; }

    /// The cheapest strip from odd face s to an unmatched odd face or the boundary through even faces: a quad crossed
    /// straight (in by one side, out by the opposite one) costs 1, and kCrossingCost more for every strip that
    /// crosses it the same way already; a turn costs kTurnCost; a merge with an odd face beside s costs nothing.
    std::optional<std::pair<double, Strip>> cheapest_strip(int s) const
    {
        for (int k = 0; k < static_cast<int>(face(s).size()); ++k) {
            const std::uint64_t e = edge_at(s, k);
            const int g = edges_.at(e).other(s);
            if (open_odd(g, s) && can_merge(s, g, e))
                return std::pair<double, Strip>{0.0, Strip{s, g, {}, {}, {e}}};
        }
        std::vector<StripStep> steps;
        std::unordered_map<std::uint64_t, double> best; // directed entry edge -> cost
        using Item = std::pair<double, int>;             // cost, step
        std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
        const auto enter = [&](std::uint64_t edge, int from, int parent, double cost) {
            const EdgeSides& sides = edges_.at(edge);
            const int g = sides.other(from);
            if (g < 0 || face(g).size() % 2 == 1)
                return;
            const std::uint64_t state = directed_edge_key(g, sides.slot_in(g));
            if (const auto b = best.find(state); b != best.end() && b->second <= cost)
                return;
            best[state] = cost;
            steps.push_back({g, sides.slot_in(g), parent, edge});
            queue.emplace(cost, static_cast<int>(steps.size()) - 1);
        };
        for (int k = 0; k < static_cast<int>(face(s).size()); ++k)
            enter(edge_at(s, k), s, -1, 0.0);
        while (!queue.empty() && steps.size() < kMaxSteps) {
            const auto [cost, i] = queue.top();
            queue.pop();
            const StripStep step = steps[i];
            if (best.at(directed_edge_key(step.face, step.entry)) < cost)
                continue;
            const int n = static_cast<int>(face(step.face).size());
            for (int exit = 0; exit < n; ++exit) {
                if (exit == step.entry)
                    continue;
                const std::uint64_t out = edge_at(step.face, exit);
                const int axis = n == 4 && (exit - step.entry + 4) % 4 == 2 ? step.entry % 2 : -1;
                const bool straight = n % 2 == 0 && (exit - step.entry + n) % n == n / 2;
                const auto crossed = crossings_.find(2 * step.face + std::max(axis, 0));
                const double step_cost = !straight ? kTurnCost
                                                   : 1.0 + (axis >= 0 && crossed != crossings_.end() ? kCrossingCost * crossed->second : 0.0);
                const int g = edges_.at(out).other(step.face);
                if (g < 0 || open_odd(g, s)) {
                    if (straight) // a strip ends straight, so that its end point gets its fourth edge
                        return std::pair<double, Strip>{cost + step_cost, trace(steps, i, s, g, out, axis)};
                    continue;
                }
                enter(out, step.face, i, cost + step_cost);
            }
        }
        return std::nullopt;
    }

    /// The strip that ends by leaving step `last` through `out` into `end` (-1: the boundary).
    Strip trace(const std::vector<StripStep>& steps, int last, int s, int end, std::uint64_t out, int last_axis) const
    {
        Strip strip;
        strip.start = s;
        strip.end = end;
        strip.edges.push_back(out);
        int axis = last_axis;
        for (int i = last; i >= 0; i = steps[i].parent) {
            strip.quads.push_back(steps[i].face);
            strip.axes.push_back(axis);
            strip.edges.push_back(steps[i].edge);
            if (steps[i].parent >= 0) { // the axis of the face before: straight through a quad, or not
                const StripStep& before = steps[steps[i].parent];
                const int n = static_cast<int>(face(before.face).size());
                const int exit = slot_of(before.face, steps[i].edge);
                axis = n == 4 && (exit - before.entry + 4) % 4 == 2 ? before.entry % 2 : -1;
            }
        }
        std::reverse(strip.quads.begin(), strip.quads.end());
        std::reverse(strip.axes.begin(), strip.axes.end());
        std::reverse(strip.edges.begin(), strip.edges.end());
        return strip;
    }

    int slot_of(int f, std::uint64_t edge) const
    {
        for (int k = 0; k < static_cast<int>(face(f).size()); ++k)
            if (edge_at(f, k) == edge)
                return k;
        return -1;
    }

    const PolygonMesh& mesh_;
    std::unordered_map<std::uint64_t, EdgeSides> edges_;
    std::unordered_map<int, int> valence_;
    std::unordered_set<std::uint64_t> features_;
    std::vector<char> matched_;
    std::unordered_map<int, int> crossings_; ///< face * 2 + axis -> strips crossing that quad that way
    std::vector<int> odd_;
};

/// The sine of the corner at v between the sides to prev and next, signed by the normal (negative: reflex).
double corner_sine(const Vec3& prev, const Vec3& v, const Vec3& next, const Vec3& normal)
{
    const Vec3 a = next - v, b = prev - v;
    const double l = a.norm() * b.norm();
    return l > 0.0 ? normal.dot(a.cross(b)) / l : 0.0;
}

/// Cuts an even polygon into quads by diagonals, one at a time: the diagonal whose four new corners are least
/// flat or reflex (a sine of 0.2 at least), then the one that leaves the fewest vertices of other than 4 edges.
void cut_even_polygon(const std::vector<Vec3>& points, const std::vector<int>& polygon, std::unordered_map<int, int>& valence,
                      std::vector<std::vector<int>>& quads)
{
    const int n = static_cast<int>(polygon.size());
    if (n <= 4) {
        quads.push_back(polygon);
        return;
    }
    const Vec3 normal = unit_newell_normal(points, polygon);
    const auto p = [&](int k) -> const Vec3& { return points[polygon[((k % n) + n) % n]]; };
    int best_i = -1, best_j = -1;
    std::tuple<int, int, double> best{2, 3, -kInf};
    for (int i = 0; i < n; ++i)
        for (int j = i + 3; j <= i + n - 3; j += 2) {
            if (j >= n && (j % n) < i)
                continue; // each diagonal once
            const double worst = std::min({corner_sine(p(j), p(i), p(i + 1), normal), corner_sine(p(j - 1), p(j), p(i), normal),
                                           corner_sine(p(i), p(j), p(j + 1), normal), corner_sine(p(i - 1), p(i), p(j), normal)});
            const auto irregular_change = [&](int v) { return (valence[v] + 1 != 4) - (valence[v] != 4); };
            const int change = irregular_change(polygon[i]) + irregular_change(polygon[j % n]);
            const std::tuple<int, int, double> score{worst >= 0.2 ? 0 : 1, change, -worst};
            if (score < best) {
                best = score;
                best_i = i;
                best_j = j % n;
            }
        }
    ++valence[polygon[best_i]];
    ++valence[polygon[best_j]];
    std::vector<int> first, second;
    for (int k = best_i; k != best_j; k = (k + 1) % n)
        first.push_back(polygon[k]);
    first.push_back(polygon[best_j]);
    for (int k = best_j; k != best_i; k = (k + 1) % n)
        second.push_back(polygon[k]);
    second.push_back(polygon[best_i]);
    cut_even_polygon(points, first, valence, quads);
    cut_even_polygon(points, second, valence, quads);
}

} // namespace

namespace detail {

/// Defined in quads.cpp: the point at t from a to b, on the surface, or on the features for a feature edge.
Vec3 snapped_point_on_edge(const PolygonMesh& mesh, int a, int b, double t, bool feature, const QuadSplitOptions& options);

} // namespace detail

namespace {

/// The polygon of two faces that share the edge `edge`: f from the edge's second vertex round to its first, then g
/// on from there.
std::vector<int> merged_faces(const std::vector<int>& f, const std::vector<int>& g, std::uint64_t edge)
{
    const int nf = static_cast<int>(f.size()), ng = static_cast<int>(g.size());
    int k = 0;
    while (undirected_edge_key(f[k], f[(k + 1) % nf]) != edge)
        ++k;
    std::vector<int> merged;
    for (int i = 0; i < nf; ++i)
        merged.push_back(f[(k + 1 + i) % nf]);
    const int j = static_cast<int>(std::find(g.begin(), g.end(), f[(k + 1) % nf]) - g.begin());
    for (int i = 2; i < ng; ++i)
        merged.push_back(g[(j + i) % ng]);
    return merged;
}

/// The points the strips put on the edges they cross, evenly spaced, in order from the edge's lower vertex index.
class EdgePoints {
public:
    EdgePoints(PolygonMesh& out, const PolygonMesh& mesh, const QuadSplitOptions& options) : out_(out), mesh_(mesh), options_(options) {}

    void add_crossings(const std::unordered_map<std::uint64_t, int>& counts, const std::unordered_set<std::uint64_t>& features)
    {
        std::vector<std::uint64_t> keys;
        for (const auto& [key, count] : counts)
            keys.push_back(key);
        std::sort(keys.begin(), keys.end()); // the points' order does not depend on the hash map
        for (std::uint64_t key : keys) {
            const auto [a, b] = edge_key_vertices(key);
            const int k = counts.at(key);
            std::vector<int>& along = points_[key];
            for (int i = 1; i <= k; ++i) {
                along.push_back(static_cast<int>(out_.points.size()));
                out_.points.push_back(detail::snapped_point_on_edge(mesh_, a, b, static_cast<double>(i) / (k + 1),
                                                                    features.count(key) > 0, options_));
            }
        }
    }

    /// The side a -> b with its points: a, the points from a towards b, b.
    std::vector<int> side(int a, int b) const
    {
        std::vector<int> run = {a};
        if (const auto it = points_.find(undirected_edge_key(a, b)); it != points_.end()) {
            if (a < b)
                run.insert(run.end(), it->second.begin(), it->second.end());
            else
                run.insert(run.end(), it->second.rbegin(), it->second.rend());
        }
        run.push_back(b);
        return run;
    }

    const std::unordered_map<std::uint64_t, std::vector<int>>& all() const { return points_; }

private:
    PolygonMesh& out_;
    const PolygonMesh& mesh_;
    const QuadSplitOptions& options_;
    std::unordered_map<std::uint64_t, std::vector<int>> points_;
};

/// A quad whose sides carry points (the same count on opposite sides) cut into the grid they span, its inner points
/// blended from the sides (Coons) and put on the surface.
std::vector<std::vector<int>> cut_quad(const std::vector<int>& q, const EdgePoints& sides, PolygonMesh& out,
                                       const QuadSplitOptions& options)
{
    const std::vector<int> ab = sides.side(q[0], q[1]), dc = sides.side(q[3], q[2]);
    const std::vector<int> ad = sides.side(q[0], q[3]), bc = sides.side(q[1], q[2]);
    if (ab.size() != dc.size() || ad.size() != bc.size())
        throw Error("quads_by_strips: opposite sides of a crossed quad carry different point counts");
    const int nu = static_cast<int>(ab.size()), nv = static_cast<int>(ad.size());
    std::vector<std::vector<int>> grid(nu, std::vector<int>(nv, -1));
    for (int i = 0; i < nu; ++i) {
        grid[i][0] = ab[i];
        grid[i][nv - 1] = dc[i];
    }
    for (int j = 0; j < nv; ++j) {
        grid[0][j] = ad[j];
        grid[nu - 1][j] = bc[j];
    }
    const auto p = [&](int v) -> const Vec3& { return out.points[v]; };
    for (int i = 1; i + 1 < nu; ++i)
        for (int j = 1; j + 1 < nv; ++j) {
            const double u = static_cast<double>(i) / (nu - 1), v = static_cast<double>(j) / (nv - 1);
            const Vec3 coons = (1 - v) * p(ab[i]) + v * p(dc[i]) + (1 - u) * p(ad[j]) + u * p(bc[j]) -
                               ((1 - u) * (1 - v) * p(q[0]) + u * (1 - v) * p(q[1]) + u * v * p(q[2]) + (1 - u) * v * p(q[3]));
            grid[i][j] = static_cast<int>(out.points.size());
            out.points.push_back(options.snap && options.snap->onto_surface ? options.snap->onto_surface(coons) : coons);
        }
    std::vector<std::vector<int>> quads;
    for (int i = 0; i + 1 < nu; ++i)
        for (int j = 0; j + 1 < nv; ++j)
            quads.push_back({grid[i][j], grid[i + 1][j], grid[i + 1][j + 1], grid[i][j + 1]});
    return quads;
}

/// Per edge the strips that cross it, with the features and merges of the strips applied to `features` and `faces`.
std::unordered_map<std::uint64_t, int> crossings_of(const std::vector<Strip>& strips, std::vector<std::vector<int>>& faces,
                                                    std::vector<char>& removed)
{
    std::unordered_map<std::uint64_t, int> count;
    for (const Strip& s : strips) {
        if (s.quads.empty()) { // side by side: the end face merged into the start face
            faces[s.start] = merged_faces(faces[s.start], faces[s.end], s.edges[0]);
            removed[s.end] = 1;
            continue;
        }
        for (std::uint64_t e : s.edges)
            ++count[e];
    }
    return count;
}

/// The mesh with every strip cut: points on the crossed edges, each crossed quad cut into a grid, the end faces one
/// corner more, side-by-side pairs merged; every face then has an even count of corners.
PolygonMesh cut_strips(const PolygonMesh& mesh, const std::vector<Strip>& strips, const QuadSplitOptions& options)
{
    PolygonMesh out;
    out.points = mesh.points;
    std::unordered_set<std::uint64_t> features;
    for (const auto& [a, b] : mesh.feature_edges)
        features.insert(undirected_edge_key(a, b));
    std::vector<std::vector<int>> faces = mesh.faces;
    std::vector<char> removed(faces.size(), 0);
    std::unordered_map<int, bool> crossed; // face -> cut into a grid (a quad that every strip crosses straight)
    for (const Strip& s : strips)
        for (std::size_t i = 0; i < s.quads.size(); ++i) {
            const auto [it, added] = crossed.try_emplace(s.quads[i], true);
            it->second = it->second && s.axes[i] >= 0;
        }
    EdgePoints points(out, mesh, options);
    points.add_crossings(crossings_of(strips, faces, removed), features);
    const bool regions = mesh.face_region.size() == mesh.faces.size();
    for (std::size_t f = 0; f < faces.size(); ++f) {
        if (removed[f])
            continue;
        const std::vector<int>& face = faces[f];
        std::vector<std::vector<int>> made;
        if (const auto c = crossed.find(static_cast<int>(f)); c != crossed.end() && c->second) {
            made = cut_quad(face, points, out, options);
        } else {
            std::vector<int> bigger;
            for (std::size_t k = 0; k < face.size(); ++k) {
                const std::vector<int> run = points.side(face[k], face[(k + 1) % face.size()]);
                bigger.insert(bigger.end(), run.begin(), run.end() - 1);
            }
            made.push_back(std::move(bigger));
        }
        for (std::vector<int>& polygon : made) {
            out.faces.push_back(std::move(polygon));
            if (regions)
                out.face_region.push_back(mesh.face_region[f]);
        }
    }
    for (std::uint64_t e : features) {
        const auto [a, b] = edge_key_vertices(e);
        const std::vector<int> run = points.side(a, b);
        for (std::size_t i = 0; i + 1 < run.size(); ++i)
            out.feature_edges.push_back({run[i], run[i + 1]});
    }
    return out;
}

} // namespace

QuadSplitResult quads_by_strips(PolygonMesh& mesh, const QuadSplitOptions& options)
{
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
        for (int v : mesh.faces[f])
            if (mesh.faces[f].size() < 3 || v < 0 || v >= static_cast<int>(mesh.points.size()))
                throw InvalidInput("quads_by_strips: face " + std::to_string(f) + " is no polygon of the mesh's points");
    QuadSplitResult result;
    StripMatcher matcher(mesh);
    std::vector<Strip> strips;
    result.unmatched_odd_faces = matcher.match(strips);
    if (result.unmatched_odd_faces > 0)
        return result;
    PolygonMesh cut = cut_strips(mesh, strips, options);
    std::unordered_map<int, int> valence;
    for (const std::vector<int>& face : cut.faces)
        for (int v : face)
            ++valence[v];
    std::vector<std::vector<int>> faces;
    std::vector<int> regions;
    const bool labelled = cut.face_region.size() == cut.faces.size();
    for (std::size_t f = 0; f < cut.faces.size(); ++f) {
        const std::size_t before = faces.size();
        cut_even_polygon(cut.points, cut.faces[f], valence, faces);
        if (labelled)
            regions.insert(regions.end(), faces.size() - before, cut.face_region[f]);
    }
    cut.faces = std::move(faces);
    cut.face_region = std::move(regions);
    result.strips = static_cast<int>(strips.size());
    for (const Strip& s : strips)
        result.strip_quads += static_cast<int>(s.quads.size());
    result.faces_split = static_cast<int>(mesh.faces.size());
    mesh = std::move(cut);
    result.moves = relax_quads_on_surface(mesh, options, options.relax_rounds, 0);
    for (const std::vector<int>& q : mesh.faces)
        if (!(quad_scaled_jacobian(mesh.points[q[0]], mesh.points[q[1]], mesh.points[q[2]], mesh.points[q[3]]) > 0.0))
            ++result.non_convex_quads;
    return result;
}

} // namespace remesh
