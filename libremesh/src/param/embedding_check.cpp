// Whether a flip-free map of a region is also globally one-to-one: one counter-clockwise loop, the others clockwise, no boundary crossings (paper Section 4).
#include "region_mesh.h"

#include <algorithm>
#include <cmath>

namespace remesh::param_detail {

namespace {

struct Segment {
    int a, b;        // local vertex indices
    double x0, x1;   // x extent
};

double orient(const Vec2& p, const Vec2& q, const Vec2& r)
{
    return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
}

bool on_segment(const Vec2& p, const Vec2& q, const Vec2& r) // r collinear with pq: within its box?
{
    return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) && std::min(p.y(), q.y()) <= r.y() &&
           r.y() <= std::max(p.y(), q.y());
}

bool segments_meet(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2)
{
    const double d1 = orient(q1, q2, p1), d2 = orient(q1, q2, p2), d3 = orient(p1, p2, q1), d4 = orient(p1, p2, q2);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
        return true;
    return (d1 == 0 && on_segment(q1, q2, p1)) || (d2 == 0 && on_segment(q1, q2, p2)) ||
           (d3 == 0 && on_segment(p1, p2, q1)) || (d4 == 0 && on_segment(p1, p2, q2));
}

} // namespace

std::vector<int> boundary_crossings(const RegionMesh& r, const std::vector<Vec2>& uv)
{
    std::vector<int> ends;
    std::vector<Segment> segments;
    for (const auto& loop : r.loops)
        for (std::size_t i = 0; i < loop.size(); ++i) {
            const int a = loop[i], b = loop[(i + 1) % loop.size()];
            segments.push_back({a, b, std::min(uv[a].x(), uv[b].x()), std::max(uv[a].x(), uv[b].x())});
        }
    std::sort(segments.begin(), segments.end(), [](const Segment& s, const Segment& t) { return s.x0 < t.x0; });
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const Segment& s = segments[i];
        for (std::size_t j = i + 1; j < segments.size() && segments[j].x0 <= s.x1; ++j) {
            const Segment& t = segments[j];
            if (s.a == t.a || s.a == t.b || s.b == t.a || s.b == t.b)
                continue;
            if (segments_meet(uv[s.a], uv[s.b], uv[t.a], uv[t.b]))
                ends.insert(ends.end(), {s.a, s.b, t.a, t.b});
        }
    }
    return ends;
}

double loop_signed_area(const std::vector<Vec2>& uv, const std::vector<int>& loop)
{
    double area = 0.0;
    for (std::size_t i = 0; i < loop.size(); ++i) {
        const Vec2& a = uv[loop[i]];
        const Vec2& b = uv[loop[(i + 1) % loop.size()]];
        area += 0.5 * (a.x() * b.y() - a.y() * b.x());
    }
    return area;
}

bool is_embedding(const RegionMesh& r, const std::vector<Vec2>& uv)
{
    int counter_clockwise = 0;
    for (const auto& loop : r.loops)
        counter_clockwise += loop_signed_area(uv, loop) > 0.0;
    return counter_clockwise == 1 && boundary_crossings(r, uv).empty();
}

} // namespace remesh::param_detail
