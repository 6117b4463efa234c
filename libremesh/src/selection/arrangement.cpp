// Planar arrangement of flattened candidate curves and boundary polylines, with cached pairwise intersections (paper Section 6, "Meshing").
#include "arrangement.h"

#include "remesh/core/errors.h"
#include "remesh/core/math.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>

namespace remesh::selection_detail {

namespace {

constexpr double kParamEps = 1e-12; // slack on segment parameters, so a crossing at a polyline vertex is not missed
constexpr double kEndEps = 1e-7;    // polyline parameter (in segments) below which a contact counts as an end point


/// A number in [0, 4) increasing with the direction's angle in [0, 2pi) (cheaper than atan2, same order).
double pseudo_angle(const Vec2& d)
{
    const double p = d.y() / (std::abs(d.x()) + std::abs(d.y()));
    return d.x() < 0.0 ? 2.0 - p : (d.y() < 0.0 ? 4.0 + p : p);
}

/// Crossing of segments [a0, a1] and [b0, b1]: their parameters t, u in [0, 1] when they cross.
bool segment_hit(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1, double& t, double& u)
{
    const Vec2 r = a1 - a0, s = b1 - b0;
    const double den = cross2(r, s);
    if (!(std::abs(den) > 1e-14 * r.norm() * s.norm()))
        return false; // parallel or degenerate
    const Vec2 d = b0 - a0;
    t = cross2(d, s) / den;
    u = cross2(d, r) / den;
    return t >= -kParamEps && t <= 1 + kParamEps && u >= -kParamEps && u <= 1 + kParamEps;
}

Box2 segment_box(const Vec2& a, const Vec2& b)
{
    Box2 box(a);
    box.extend(b);
    return box;
}

std::uint64_t mix(std::uint64_t h, std::uint64_t v)
{
    v += 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    v ^= v >> 30;
    v *= 0xbf58476d1ce4e5b9ULL;
    v ^= v >> 27;
    v *= 0x94d049bb133111ebULL;
    v ^= v >> 31;
    return h ^ v;
}

} // namespace

CurveGeometry::CurveGeometry(const RegionDomain& domain, const CandidateSet& candidates, int segments)
    : segments_(std::max(2, segments))
{
    std::vector<int> loop_start;
    for (std::size_t l = 0; l < domain.loops.size(); ++l) {
        const auto& points = domain.loops[l].points;
        const int first = boundary_count();
        loop_start.push_back(first);
        const int n = static_cast<int>(points.size());
        for (int i = 0; i < n; ++i) {
            boundary_uv_.push_back(points[i].uv);
            boundary_next_.push_back(first + (i + 1) % n);
            boundary_prev_.push_back(first + (i + n - 1) % n);
            loop_of_.push_back(static_cast<int>(l));
            index_in_loop_.push_back(i);
        }
    }
    if (!boundary_uv_.empty()) {
        Box2 box(boundary_uv_.front());
        for (const Vec2& p : boundary_uv_)
            box.extend(p);
        scale_ = box.diagonal().norm();
    }
    for (const Port& port : candidates.ports) {
        if (port.loop < 0 || port.loop >= static_cast<int>(domain.loops.size()) || port.point < 0 ||
            port.point >= static_cast<int>(domain.loops[port.loop].points.size()))
            throw InvalidInput("selection: a port refers to a missing boundary point");
        port_vertex_.push_back(loop_start[port.loop] + port.point);
    }
    flatten(candidates);
}

void CurveGeometry::flatten(const CandidateSet& candidates)
{
    const int n = static_cast<int>(candidates.curves.size());
    polylines_.resize(n);
    boxes_.resize(n);
    ports_.resize(n);
    usable_.assign(n, 0);
    for (int c = 0; c < n; ++c) {
        const CandidateCurve& curve = candidates.curves[c];
        if (curve.port_a < 0 || curve.port_b < 0 || curve.port_a >= port_count() || curve.port_b >= port_count())
            throw InvalidInput("selection: candidate curve " + std::to_string(c) + " refers to a missing port");
        ports_[c] = {curve.port_a, curve.port_b};
        auto& pts = polylines_[c];
        pts.resize(segments_ + 1);
        const Vec2 a = boundary_uv_[port_vertex_[curve.port_a]], b = boundary_uv_[port_vertex_[curve.port_b]];
        // A cubic with a collinear control polygon is the segment, whatever its parametrization (the
        // bending energy does not fix lambda and mu there, and they may make the parameter run back and forth).
        const bool straight = std::abs(cross2(curve.bezier.p[1] - a, b - a)) <= 1e-9 * (b - a).squaredNorm() &&
                              std::abs(cross2(curve.bezier.p[2] - a, b - a)) <= 1e-9 * (b - a).squaredNorm();
        for (int k = 0; k <= segments_; ++k) {
            const double t = static_cast<double>(k) / segments_;
            pts[k] = straight ? Vec2((1 - t) * a + t * b) : Vec2(curve.bezier.eval(t));
        }
        pts.front() = a;
        pts.back() = b;
        boxes_[c] = Box2(pts.front());
        for (const Vec2& p : pts)
            boxes_[c].extend(p);
    }
    for (int c = 0; c < n; ++c)
        usable_[c] = check_usable(c) ? 1 : 0;
}

bool CurveGeometry::check_usable(int c) const
{
    const auto& pts = polylines_[c];
    if (port_vertex_[ports_[c][0]] == port_vertex_[ports_[c][1]])
        return false;
    for (int i = 0; i < segments_; ++i)
        if (!((pts[i + 1] - pts[i]).norm() > 0.0))
            return false;
    for (int i = 0; i + 1 < segments_; ++i) { // a turn of more than 120 degrees between segments: a cusp
        const Vec2 u = pts[i + 1] - pts[i], v = pts[i + 2] - pts[i + 1];
        if (u.dot(v) < -0.5 * u.norm() * v.norm())
            return false;
    }
    double t = 0, u = 0;
    for (int i = 0; i < segments_; ++i) // self-crossings of non-adjacent segments
        for (int j = i + 2; j < segments_; ++j)
            if (segment_hit(pts[i], pts[i + 1], pts[j], pts[j + 1], t, u))
                return false;
    for (int b = 0; b < boundary_count(); ++b) {
        const Vec2& q0 = boundary_uv_[b];
        const Vec2& q1 = boundary_uv_[boundary_next_[b]];
        if (!boxes_[c].intersects(segment_box(q0, q1)))
            continue;
        for (int i = 0; i < segments_; ++i) {
            if (!segment_hit(pts[i], pts[i + 1], q0, q1, t, u))
                continue;
            const double s = i + t;
            if (s > kEndEps && s < segments_ - kEndEps)
                return false; // touches or crosses the boundary away from its own end points
        }
    }
    // The middle of the curve must lie strictly inside (a curve along a boundary edge is not a crossing).
    const Vec2 mid = point_at(c, 0.5 * segments_);
    const double tiny = 1e-9 * boxes_[c].diagonal().norm();
    for (int b = 0; b < boundary_count(); ++b) {
        const Vec2& q0 = boundary_uv_[b];
        const Vec2 e = boundary_uv_[boundary_next_[b]] - q0;
        const double f = e.squaredNorm() > 0.0 ? std::clamp((mid - q0).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
        if ((q0 + f * e - mid).norm() <= tiny)
            return false;
    }
    return inside_domain(mid);
}

bool CurveGeometry::inside_domain(const Vec2& p) const
{
    bool inside = false;
    for (int b = 0; b < boundary_count(); ++b) {
        const Vec2& a = boundary_uv_[b];
        const Vec2& c = boundary_uv_[boundary_next_[b]];
        if ((a.y() > p.y()) != (c.y() > p.y())) {
            const double x = a.x() + (p.y() - a.y()) / (c.y() - a.y()) * (c.x() - a.x());
            if (x > p.x())
                inside = !inside;
        }
    }
    return inside;
}

Vec2 CurveGeometry::point_at(int c, double s) const
{
    const auto& pts = polylines_[c];
    const int k = std::clamp(static_cast<int>(std::floor(s)), 0, segments_ - 1);
    const double f = s - k;
    return (1.0 - f) * pts[k] + f * pts[k + 1];
}

Vec2 CurveGeometry::forward_direction(int c, double s) const
{
    const auto& pts = polylines_[c];
    const int k = std::clamp(static_cast<int>(std::floor(s)), 0, segments_ - 1);
    return pts[k + 1] - pts[k];
}

Vec2 CurveGeometry::backward_direction(int c, double s) const
{
    const auto& pts = polylines_[c];
    const int k = std::clamp(static_cast<int>(std::ceil(s)) - 1, 0, segments_ - 1);
    return pts[k] - pts[k + 1];
}

const std::vector<Hit>& CurveGeometry::hits(int lo, int hi, HitScratch* scratch)
{
    const std::uint64_t key = static_cast<std::uint64_t>(lo) * static_cast<std::uint64_t>(curve_count()) + hi;
    if (const std::uint32_t* known = hit_index_.find(key))
        return hit_cache_[*known];
    KeyMap<std::uint32_t>& index = scratch ? scratch->index : hit_index_;
    std::deque<std::vector<Hit>>& cache = scratch ? scratch->computed : hit_cache_;
    if (scratch)
        if (const std::uint32_t* mine = index.find(key))
            return cache[*mine];
    index.insert(key, static_cast<std::uint32_t>(cache.size()));
    return cache.emplace_back(compute_hits(lo, hi));
}

void CurveGeometry::absorb(HitScratch& scratch)
{
    // Two workers may have computed one pair: the values are equal, the first is kept.
    scratch.index.for_each([&](std::uint64_t key, std::uint32_t at) {
        if (hit_index_.insert(key, static_cast<std::uint32_t>(hit_cache_.size())))
            hit_cache_.push_back(std::move(scratch.computed[at]));
    });
    scratch.index.clear();
    scratch.computed.clear();
}

std::vector<Hit> CurveGeometry::compute_hits(int a, int b) const
{
    std::vector<Hit> found;
    if (!boxes_[a].intersects(boxes_[b]))
        return found;
    const auto& pa = polylines_[a];
    const auto& pb = polylines_[b];
    double t = 0, u = 0;
    for (int i = 0; i < segments_; ++i) {
        const Box2 box_a = segment_box(pa[i], pa[i + 1]);
        if (!box_a.intersects(boxes_[b]))
            continue;
        for (int j = 0; j < segments_; ++j) {
            if (!box_a.intersects(segment_box(pb[j], pb[j + 1])) || !segment_hit(pa[i], pa[i + 1], pb[j], pb[j + 1], t, u))
                continue;
            const double sa = i + std::clamp(t, 0.0, 1.0), sb = j + std::clamp(u, 0.0, 1.0);
            if (sa < kEndEps || sa > segments_ - kEndEps || sb < kEndEps || sb > segments_ - kEndEps)
                continue; // curves meeting at an end point (a shared boundary point) do not cross there
            found.push_back({sa, sb, pa[i] + std::clamp(t, 0.0, 1.0) * (pa[i + 1] - pa[i])});
        }
    }
    std::sort(found.begin(), found.end(), [](const Hit& x, const Hit& y) { return x.sa < y.sa; });
    std::vector<Hit> unique;
    for (const Hit& h : found) // a crossing at a polyline vertex is found on two segments
        if (unique.empty() || std::abs(h.sa - unique.back().sa) > 1e-9 || std::abs(h.sb - unique.back().sb) > 1e-9)
            unique.push_back(h);
    return unique;
}

std::uint64_t Arrangement::face_hash(int f) const
{
    const std::span<const int> cycle = face(f);
    const int n = static_cast<int>(cycle.size());
    // Each half-edge's (vertex key, source), looked up once: the rotation search compares them many times.
    using Item = std::pair<std::uint64_t, int>;
    constexpr int kSmall = 32;
    std::array<Item, kSmall> small;
    std::vector<Item> large;
    Item* items = small.data();
    if (n > kSmall) {
        large.resize(n);
        items = large.data();
    }
    for (int i = 0; i < n; ++i)
        items[i] = Item(vertices[origin(cycle[i])].key, source(cycle[i]));
    auto item = [&](int i) -> const Item& { return items[i]; };
    int best = 0;
    for (int i = 1; i < n; ++i) { // the lexicographically smallest rotation
        for (int k = 0; k < n; ++k) {
            const auto x = item((i + k) % n), y = item((best + k) % n);
            if (x != y) {
                if (x < y)
                    best = i;
                break;
            }
        }
    }
    std::uint64_t h = static_cast<std::uint64_t>(n);
    for (int k = 0; k < n; ++k) {
        const auto [key, src] = item((best + k) % n);
        h = mix(mix(h, key), static_cast<std::uint64_t>(static_cast<std::int64_t>(src)));
    }
    return h;
}

std::vector<int> Arrangement::face_vertices(int f) const
{
    std::vector<int> out;
    out.reserve(face(f).size());
    for (int h : face(f))
        out.push_back(origin(h));
    return out;
}

namespace {

/// Builds vertices, edges, the angular order around vertices and the face cycles.
class ArrangementBuilder {
public:
    using Stop = ArrangementBuffers::Stop;
    using Out = ArrangementBuffers::Out;

    ArrangementBuilder(CurveGeometry& geometry, Arrangement& out, ArrangementBuffers& buffers, HitScratch* scratch)
        : g_(geometry), a_(out), b_(buffers), scratch_(scratch)
    {
        if (b_.local.size() != static_cast<std::size_t>(g_.boundary_count()))
            b_.local.assign(g_.boundary_count(), -1);
        a_.vertices.clear();
        a_.edges.clear();
        a_.next.clear();
        a_.face_of.clear();
        a_.face_start.assign(1, 0);
        a_.face_edges.clear();
        a_.kinds.clear();
    }

    ~ArrangementBuilder()
    {
        for (const Arrangement::Vertex& v : a_.vertices) // leave the map all -1 for the next build
            if (v.boundary >= 0)
                b_.local[v.boundary] = -1;
    }

    void run(std::span<const int> curves, std::span<const int> boundary_edges)
    {
        a_.vertices.reserve(boundary_edges.size() + curves.size());
        a_.edges.reserve(boundary_edges.size() + 2 * curves.size());
        for (int b : boundary_edges) {
            Arrangement::Edge e;
            e.u = boundary_vertex(b);
            e.v = boundary_vertex(g_.boundary_next(b));
            e.bedge = b;
            a_.edges.push_back(e);
        }
        split_curves(curves);
        link_half_edges();
        trace_faces();
    }

private:
    int boundary_vertex(int b)
    {
        if (b_.local[b] < 0) {
            b_.local[b] = static_cast<int>(a_.vertices.size());
            a_.vertices.push_back({g_.boundary_uv(b), static_cast<std::uint64_t>(b), b});
        }
        return b_.local[b];
    }

    void split_curves(std::span<const int> curves)
    {
        const int n = static_cast<int>(curves.size());
        const double end = g_.segments();
        std::vector<Stop>& stops = b_.stops; // every curve's end points and crossings
        stops.clear();
        for (int i = 0; i < n; ++i) {
            stops.push_back({i, 0.0, boundary_vertex(g_.curve_vertex(curves[i], 0))});
            stops.push_back({i, end, boundary_vertex(g_.curve_vertex(curves[i], 1))});
        }
        const auto nc = static_cast<std::uint64_t>(g_.curve_count());
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j) {
                if (!g_.box(curves[i]).intersects(g_.box(curves[j])))
                    continue;
                const bool ordered = curves[i] < curves[j];
                const int lo = ordered ? curves[i] : curves[j], hi = ordered ? curves[j] : curves[i];
                const auto& hits = g_.hits(lo, hi, scratch_);
                for (std::size_t k = 0; k < hits.size(); ++k) {
                    const int v = static_cast<int>(a_.vertices.size());
                    const std::uint64_t key = (1ULL << 63) | ((static_cast<std::uint64_t>(lo) * nc + hi) << 10) | k;
                    a_.vertices.push_back({hits[k].p, key, -1});
                    stops.push_back({i, ordered ? hits[k].sa : hits[k].sb, v});
                    stops.push_back({j, ordered ? hits[k].sb : hits[k].sa, v});
                }
            }
        // The stops of each curve along it: bucketed by curve, then each curve's few ordered by (s, vertex).
        std::vector<int>& count = b_.count;
        count.assign(n + 1, 0);
        for (const Stop& stop : stops)
            ++count[stop.curve + 1];
        std::partial_sum(count.begin(), count.end(), count.begin());
        std::vector<Stop>& sorted = b_.sorted;
        sorted.resize(stops.size());
        {
            std::vector<int>& fill = b_.fill;
            fill.assign(count.begin(), count.end() - 1);
            for (const Stop& stop : stops)
                sorted[fill[stop.curve]++] = stop;
        }
        for (int i = 0; i < n; ++i)
            std::sort(sorted.begin() + count[i], sorted.begin() + count[i + 1],
                      [](const Stop& x, const Stop& y) { return x.s != y.s ? x.s < y.s : x.vertex < y.vertex; });
        a_.edges.reserve(a_.edges.size() + sorted.size());
        for (std::size_t k = 0; k + 1 < sorted.size(); ++k) {
            if (sorted[k].curve != sorted[k + 1].curve)
                continue; // the last stop of one curve and the first of the next
            Arrangement::Edge e;
            e.u = sorted[k].vertex;
            e.v = sorted[k + 1].vertex;
            e.curve = curves[sorted[k].curve];
            e.s0 = sorted[k].s;
            e.s1 = sorted[k + 1].s;
            a_.edges.push_back(e);
        }
    }

    Vec2 direction(int h) const
    {
        const Arrangement::Edge& e = a_.edges[h >> 1];
        const bool forward = (h & 1) == 0;
        if (e.curve < 0) {
            const Vec2 d = g_.boundary_uv(g_.boundary_next(e.bedge)) - g_.boundary_uv(e.bedge);
            return forward ? d : Vec2(-d);
        }
        return forward ? g_.forward_direction(e.curve, e.s0) : g_.backward_direction(e.curve, e.s1);
    }

    /// next(h) = the outgoing half-edge just before twin(h) in counter-clockwise order around target(h).
    void link_half_edges()
    {
        const int nh = 2 * static_cast<int>(a_.edges.size());
        // Bucket the outgoing half-edges by origin (counting sort), then order each vertex's few by angle.
        std::vector<int>& first = b_.first;
        first.assign(a_.vertices.size() + 1, 0);
        for (int h = 0; h < nh; ++h)
            ++first[a_.origin(h) + 1];
        std::partial_sum(first.begin(), first.end(), first.begin());
        std::vector<Out>& outs = b_.outs;
        outs.resize(nh);
        {
            std::vector<int>& fill = b_.fill;
            fill.assign(first.begin(), first.end() - 1);
            for (int h = 0; h < nh; ++h) {
                const int v = a_.origin(h);
                outs[fill[v]++] = {v, pseudo_angle(direction(h)), h};
            }
        }
        for (std::size_t v = 0; v + 1 < first.size(); ++v)
            std::sort(outs.begin() + first[v], outs.begin() + first[v + 1], [](const Out& x, const Out& y) {
                return x.angle != y.angle ? x.angle < y.angle : x.h < y.h;
            });
        std::vector<int>& position = b_.position;
        position.resize(nh);
        for (int k = 0; k < nh; ++k)
            position[outs[k].h] = k;
        a_.next.assign(nh, -1);
        for (int h = 0; h < nh; ++h) {
            const int twin = h ^ 1;
            const int v = a_.origin(twin);
            const int lo = first[v], count = first[v + 1] - lo;
            const int k = position[twin] - lo;
            a_.next[h] = outs[lo + (k + count - 1) % count].h;
        }
    }

    void trace_faces()
    {
        const int nh = static_cast<int>(a_.next.size());
        a_.face_of.assign(nh, -1);
        a_.face_edges.reserve(nh);
        for (int start = 0; start < nh; ++start) {
            if (a_.face_of[start] >= 0)
                continue;
            const int f = a_.face_count();
            for (int h = start; a_.face_of[h] < 0; h = a_.next[h]) {
                a_.face_of[h] = f;
                a_.face_edges.push_back(h);
            }
            a_.face_start.push_back(static_cast<int>(a_.face_edges.size()));
            a_.kinds.push_back(classify(f));
        }
    }

    FaceKind classify(int f) const
    {
        const std::span<const int> cycle = a_.face(f);
        double chord_area = 0.0;
        for (int h : cycle) {
            if ((h & 1) && a_.edges[h >> 1].bedge >= 0)
                return FaceKind::Exterior;
            chord_area += cross2(a_.vertices[a_.origin(h)].p, a_.vertices[a_.target(h)].p);
        }
        if (chord_area > 0.0)
            return FaceKind::Regular;
        return polyline_area(cycle) < 0.0 ? FaceKind::Outline : FaceKind::Regular;
    }

    /// Twice the signed area enclosed by the true (polyline) sides of a face.
    double polyline_area(std::span<const int> cycle) const
    {
        double area = 0.0;
        for (int h : cycle) {
            const Arrangement::Edge& e = a_.edges[h >> 1];
            if (e.curve < 0) {
                area += cross2(a_.vertices[a_.origin(h)].p, a_.vertices[a_.target(h)].p);
                continue;
            }
            // The edge's polyline: its two end points and the curve's polyline vertices strictly between them,
            // walked forwards or (for the twin) backwards.
            const auto& line = g_.polyline(e.curve);
            const Vec2 p0 = g_.point_at(e.curve, e.s0), p1 = g_.point_at(e.curve, e.s1);
            const int first = static_cast<int>(std::floor(e.s0)) + 1;
            int last = first;
            while (last < e.s1)
                ++last; // inner vertices are line[first .. last)
            const int count = last - first + 2;
            auto point = [&](int i) -> const Vec2& { return i == 0 ? p0 : (i == count - 1 ? p1 : line[first + i - 1]); };
            for (int k = 0; k + 1 < count; ++k)
                area += (h & 1) ? cross2(point(count - 1 - k), point(count - 2 - k)) : cross2(point(k), point(k + 1));
        }
        return area;
    }

    CurveGeometry& g_;
    Arrangement& a_;
    ArrangementBuffers& b_;
    HitScratch* scratch_;
};

} // namespace

void build_arrangement(CurveGeometry& geometry, std::span<const int> curves, std::span<const int> boundary_edges,
                       Arrangement& out, ArrangementBuffers& buffers, HitScratch* scratch)
{
    ArrangementBuilder(geometry, out, buffers, scratch).run(curves, boundary_edges);
}

double crossing_angle(const CurveGeometry& geometry, int a, int b, const Hit& hit)
{
    const Vec2 da = geometry.forward_direction(a, hit.sa).normalized();
    const Vec2 db = geometry.forward_direction(b, hit.sb).normalized();
    return std::acos(std::clamp(std::abs(da.dot(db)), 0.0, 1.0));
}

} // namespace remesh::selection_detail
