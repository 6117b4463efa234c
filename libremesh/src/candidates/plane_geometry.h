// Small exact-predicate-free 2D helpers of candidate generation: orientation, segment tests, point in polygon (paper Section 5).
#pragma once

#include "remesh/core/mesh.h"
#include "remesh/core/math.h"

#include <algorithm>
#include <vector>

namespace remesh::candidates_detail {


/// Twice the signed area of (a, b, c): positive when counter-clockwise.
inline double orient(const Vec2& a, const Vec2& b, const Vec2& c) { return cross2(b - a, c - a); }

/// Whether c, known collinear with [a, b], lies within the segment's bounding box.
inline bool on_segment(const Vec2& a, const Vec2& b, const Vec2& c)
{
    return std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= c.y() &&
           c.y() <= std::max(a.y(), b.y());
}

/// Whether the closed segments [a, b] and [c, d] share a point (touching and collinear overlap included).
inline bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d)
{
    const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
        return true;
    return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) || (o3 == 0 && on_segment(c, d, a)) ||
           (o4 == 0 && on_segment(c, d, b));
}

/// Whether two segments that share the end point p = a = c meet anywhere else: only if they overlap.
inline bool overlap_beyond_shared_end(const Vec2& p, const Vec2& b, const Vec2& d)
{
    return orient(p, b, d) == 0 && (b - p).dot(d - p) > 0;
}

using remesh::inside_polygon; // core/math.h

} // namespace remesh::candidates_detail
