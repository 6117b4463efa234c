// Synthetic region domains and hand-made candidate sets for the curve selection tests (paper Section 6).
#pragma once

#include "remesh/candidates/candidates.h"
#include "remesh/param/domain.h"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace remesh::test {

/// A closed polygon loop with `per_side[i]` equally spaced points strictly inside side i (corners included as
/// points), optionally jittered along the side by up to `jitter` of the spacing.
inline DomainLoop polygon_loop(const std::vector<Vec2>& corners, const std::vector<int>& per_side, double jitter = 0.0,
                               unsigned seed = 1)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    DomainLoop loop;
    const int n = static_cast<int>(corners.size());
    for (int i = 0; i < n; ++i) {
        const Vec2 a = corners[i], b = corners[(i + 1) % n];
        const int k = per_side[i];
        BoundaryPoint corner;
        corner.uv = a;
        loop.points.push_back(corner);
        for (int j = 1; j <= k; ++j) {
            BoundaryPoint p;
            p.uv = a + (b - a) * ((j + u(rng)) / (k + 1));
            loop.points.push_back(p);
        }
    }
    return loop;
}

/// Angles and tangents from the loops alone, as Section 5 prescribes: a point takes curves only if its
/// internal angle exceeds psi; one tangent along the bisector, two trisecting ones above concave_alpha.
inline void set_tangents(RegionDomain& domain, double psi = 100.0 * std::numbers::pi / 180.0,
                         double concave_alpha = 240.0 * std::numbers::pi / 180.0)
{
    for (auto& loop : domain.loops) {
        const int n = static_cast<int>(loop.points.size());
        for (int i = 0; i < n; ++i) {
            BoundaryPoint& p = loop.points[i];
            const Vec2 next = loop.points[(i + 1) % n].uv - p.uv, prev = loop.points[(i + n - 1) % n].uv - p.uv;
            // interior on the left of the loop: the angle from `next` counter-clockwise to `prev`
            double alpha = std::atan2(next.x() * prev.y() - next.y() * prev.x(), next.dot(prev));
            if (alpha < 0)
                alpha += 2 * std::numbers::pi;
            p.alpha = alpha;
            p.tangents.clear();
            const double base = std::atan2(next.y(), next.x());
            auto dir = [&](double t) { return Vec2(std::cos(base + t), std::sin(base + t)); };
            if (alpha <= psi)
                continue;
            if (alpha > concave_alpha) {
                p.tangents.push_back(dir(alpha / 3));
                p.tangents.push_back(dir(2 * alpha / 3));
            } else
                p.tangents.push_back(dir(alpha / 2));
        }
    }
}

/// The region of one loop (plus holes), with tangents.
inline RegionDomain make_domain(std::vector<DomainLoop> loops)
{
    RegionDomain d;
    d.region = 0;
    d.loops = std::move(loops);
    set_tangents(d);
    return d;
}

/// Square [0, s]^2 with n points strictly inside each side.
inline RegionDomain square_domain(int n, double s = 1.0, double jitter = 0.0, unsigned seed = 1)
{
    return make_domain({polygon_loop({{0, 0}, {s, 0}, {s, s}, {0, s}}, {n, n, n, n}, jitter, seed)});
}

/// Every port of the domain, in loop / point / tangent order.
inline std::vector<Port> all_ports(const RegionDomain& domain)
{
    std::vector<Port> ports;
    for (int l = 0; l < static_cast<int>(domain.loops.size()); ++l)
        for (int i = 0; i < static_cast<int>(domain.loops[l].points.size()); ++i)
            for (int t = 0; t < static_cast<int>(domain.loops[l].points[i].tangents.size()); ++t)
                ports.push_back({l, i, t});
    return ports;
}

/// A hand-made stand-in for compute_candidates: between every two ports of different points, the cubic
/// c_a, c_a + d/3 q_a, c_b + d/3 q_b, c_b (d = |c_a - c_b|). Between facing points with opposite tangents it
/// is the straight segment with control points at 1/3 and 2/3; all others are curved distractors.
inline CandidateSet tangent_cubics(const RegionDomain& domain)
{
    CandidateSet set;
    set.ports = all_ports(domain);
    const int n = static_cast<int>(set.ports.size());
    auto point = [&](const Port& p) -> const BoundaryPoint& { return domain.loops[p.loop].points[p.point]; };
    for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b) {
            const Port& pa = set.ports[a];
            const Port& pb = set.ports[b];
            if (pa.loop == pb.loop && pa.point == pb.point)
                continue;
            const Vec2 ca = point(pa).uv, cb = point(pb).uv;
            const Vec2 qa = point(pa).tangents[pa.tangent], qb = point(pb).tangents[pb.tangent];
            const double d = (cb - ca).norm();
            CandidateCurve c;
            c.port_a = a;
            c.port_b = b;
            c.lambda = c.mu = d / 3;
            c.bezier.p = {ca, ca + c.lambda * qa, cb + c.mu * qb, cb};
            c.bending_energy = (qa + qb).norm(); // a stand-in ordering: 0 for facing opposite tangents
            set.curves.push_back(c);
        }
    return set;
}

/// The candidate between the ports of two boundary points (first tangents), or -1.
inline int find_curve(const CandidateSet& set, int loop_a, int point_a, int loop_b, int point_b)
{
    for (int c = 0; c < static_cast<int>(set.curves.size()); ++c) {
        const Port& a = set.ports[set.curves[c].port_a];
        const Port& b = set.ports[set.curves[c].port_b];
        if ((a.loop == loop_a && a.point == point_a && b.loop == loop_b && b.point == point_b) ||
            (a.loop == loop_b && a.point == point_b && b.loop == loop_a && b.point == point_a))
            return c;
    }
    return -1;
}

} // namespace remesh::test
