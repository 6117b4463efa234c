// Synthetic region parameter domains (square, disk, L shape, square with a hole) for the tests of Sections 5-7.
#pragma once

#include "remesh/param/domain.h"

#include <cmath>
#include <numbers>
#include <vector>

namespace remesh::test {

/// Angle and tangents of every point from its two loop neighbours, independently of assign_tangents: alpha
/// is measured on the region's side (left of the loop), one tangent along the bisector into the region,
/// two trisecting tangents above concave_alpha, none below psi.
inline void set_tangents(RegionDomain& domain, double psi = 100.0 * std::numbers::pi / 180.0,
                         double concave_alpha = 240.0 * std::numbers::pi / 180.0)
{
    for (DomainLoop& loop : domain.loops) {
        const int n = static_cast<int>(loop.points.size());
        for (int i = 0; i < n; ++i) {
            BoundaryPoint& p = loop.points[i];
            const Vec2 to_next = (loop.points[(i + 1) % n].uv - p.uv).normalized();
            const Vec2 to_prev = (loop.points[(i + n - 1) % n].uv - p.uv).normalized();
            // Counter-clockwise angle from to_next to to_prev: the region lies on the left of the loop.
            double alpha = std::atan2(to_next.x() * to_prev.y() - to_next.y() * to_prev.x(), to_next.dot(to_prev));
            if (alpha <= 0)
                alpha += 2 * std::numbers::pi;
            p.alpha = alpha;
            p.tangents.clear();
            const auto rotated = [&](double a) {
                return Vec2(std::cos(a) * to_next.x() - std::sin(a) * to_next.y(),
                            std::sin(a) * to_next.x() + std::cos(a) * to_next.y());
            };
            if (alpha <= psi)
                continue;
            if (alpha > concave_alpha) {
                p.tangents.push_back(rotated(alpha / 3));
                p.tangents.push_back(rotated(2 * alpha / 3));
            } else {
                p.tangents.push_back(rotated(alpha / 2));
            }
        }
    }
}

/// Appends the polygon through `corners`, each side split into `per_side` equal edges.
inline void add_polygon_loop(RegionDomain& domain, const std::vector<Vec2>& corners, int per_side)
{
    DomainLoop loop;
    for (std::size_t c = 0; c < corners.size(); ++c) {
        const Vec2& a = corners[c];
        const Vec2& b = corners[(c + 1) % corners.size()];
        for (int k = 0; k < per_side; ++k) {
            BoundaryPoint p;
            p.uv = a + (b - a) * (double(k) / per_side);
            loop.points.push_back(p);
        }
    }
    domain.loops.push_back(loop);
}

/// The square [0, s]^2 with every side split into n edges (4n points, corners included; corners get no tangent).
inline RegionDomain make_square_domain(int n, double s = 1.0)
{
    RegionDomain d;
    add_polygon_loop(d, {{0, 0}, {s, 0}, {s, s}, {0, s}}, n);
    set_tangents(d);
    return d;
}

/// The disk of radius r with m equally spaced points, all with the inward radial tangent.
inline RegionDomain make_disk_domain(int m, double r = 1.0)
{
    RegionDomain d;
    d.loops.emplace_back();
    for (int i = 0; i < m; ++i) {
        const double a = 2 * std::numbers::pi * i / m;
        BoundaryPoint p;
        p.uv = Vec2(r * std::cos(a), r * std::sin(a));
        d.loops[0].points.push_back(p);
    }
    set_tangents(d);
    return d;
}

/// The L shape [0, 2s]^2 minus (s, 2s]^2, every side of length s split into n edges; the reflex corner
/// (s, s) is concave and gets two ports.
inline RegionDomain make_l_domain(int n, double s = 1.0)
{
    RegionDomain d;
    add_polygon_loop(d, {{0, 0}, {s, 0}, {2 * s, 0}, {2 * s, s}, {s, s}, {s, 2 * s}, {0, 2 * s}, {0, s}}, n);
    set_tangents(d);
    return d;
}

/// The square [0, 3s]^2 (each side split into 3n edges) with the clockwise square hole [s, 2s]^2 (n per side).
inline RegionDomain make_holed_square_domain(int n, double s = 1.0)
{
    RegionDomain d;
    add_polygon_loop(d, {{0, 0}, {3 * s, 0}, {3 * s, 3 * s}, {0, 3 * s}}, 3 * n);
    add_polygon_loop(d, {{s, s}, {s, 2 * s}, {2 * s, 2 * s}, {2 * s, s}}, n);
    set_tangents(d);
    return d;
}

} // namespace remesh::test
