// Small numeric helpers shared by every stage: constants, the 2D cross product, hash keys of mesh edges, polygon area vectors, joining two faces.
#pragma once

#include "remesh/core/mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

namespace remesh {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kInf = std::numeric_limits<double>::infinity();
/// Degrees per radian.
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;
/// Radians per degree.
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;

/// The z component of the cross product of two plane vectors: positive when b is counter-clockwise of a.
inline double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// A hash key of the half-edge a -> b (vertex indices >= 0).
inline std::uint64_t directed_edge_key(int a, int b)
{
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

/// A hash key of the edge {a, b}, the same for both directions.
inline std::uint64_t undirected_edge_key(int a, int b)
{
    if (a > b)
        std::swap(a, b);
    return directed_edge_key(a, b);
}

/// The two vertices of an edge key, in the order they were given (smaller first for an undirected key).
inline std::pair<int, int> edge_key_vertices(std::uint64_t key)
{
    return {static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffu)};
}

/// Twice the vector area of a face of distinct in-range vertices, from the edge vectors at its lowest-index vertex,
/// which does not depend on where the face is (Newell's sum of p_k x p_{k+1} loses a small face far from the origin).
/// The traversal starts at that vertex towards its lower-index neighbor, so a reversed or rotated face gives
/// exactly the negated or the same sum: flipping a face never changes whether it has zero area.
inline Vec3 doubled_vector_area(const std::vector<Vec3>& points, const std::vector<int>& face)
{
    Vec3 sum = Vec3::Zero();
    const int n = static_cast<int>(face.size());
    if (n < 3)
        return sum;
    const int s = static_cast<int>(std::min_element(face.begin(), face.end()) - face.begin());
    const int dir = face[(s + 1) % n] < face[(s + n - 1) % n] ? 1 : -1;
    auto at = [&](int k) -> const Vec3& { return points[face[((s + dir * k) % n + n) % n]]; };
    const Vec3& o = at(0);
    for (int k = 1; k + 1 < n; ++k)
        sum += (at(k) - o).cross(at(k + 1) - o);
    return dir > 0 ? sum : Vec3(-sum);
}

/// Newell's unit normal of a polygon (the sum of p_k x p_{k+1}, normalized), zero when it is degenerate.
inline Vec3 unit_newell_normal(const std::vector<Vec3>& points, const std::vector<int>& face)
{
    Vec3 n = Vec3::Zero();
    for (std::size_t i = 0; i < face.size(); ++i)
        n += points[face[i]].cross(points[face[(i + 1) % face.size()]]);
    const double l = n.norm();
    return l > 0.0 ? Vec3(n / l) : Vec3::Zero();
}

/// Even-odd test of a point against a polygon given by its vertices (closed implicitly).
inline bool inside_polygon(const std::vector<Vec2>& poly, const Vec2& q)
{
    bool inside = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const Vec2& a = poly[i];
        const Vec2& b = poly[j];
        if ((a.y() > q.y()) != (b.y() > q.y())) {
            const double x = a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
            if (q.x() < x)
                inside = !inside;
        }
    }
    return inside;
}

/// One step of the 64-bit FNV-1a hash: h, then value mixed in.
inline std::uint64_t fnv1a_mix(std::uint64_t h, std::uint64_t value) { return (h ^ value) * 1099511628211ULL; }
inline constexpr std::uint64_t kFnv1aBasis = 1469598103934665603ULL;

/// The dihedral angle (degrees) above which an edge is a feature: the one default of the remesher, the pairing,
/// the defect reduction, the creases and the evaluation.
inline constexpr double kFeatureAngleDeg = 40.0;

/// Angle between two vectors in [0, pi]; pi when either is zero.
inline double angle_between(const Vec3& u, const Vec3& v)
{
    const double nu = u.norm(), nv = v.norm();
    if (!(nu > 0.0 && nv > 0.0))
        return std::numbers::pi;
    return std::atan2(u.cross(v).norm(), u.dot(v)); // accurate near 0 and pi, unlike acos of the cosine
}

/// The polygon of two consistently oriented faces f and g joined along their common edge a -> b of f (b -> a of g):
/// b ... a of f, then g's vertices between a and b. Empty when g does not walk b -> a or the result would repeat a
/// vertex (the faces share more than that edge).
inline std::vector<int> join_faces(const std::vector<int>& f, const std::vector<int>& g, int a, int b)
{
    const auto rotated = [](const std::vector<int>& face, int first) {
        std::vector<int> r(face.size());
        const auto it = std::find(face.begin(), face.end(), first);
        if (it != face.end())
            std::rotate_copy(face.begin(), it, face.end(), r.begin());
        return r;
    };
    const std::vector<int> fr = rotated(f, b); // b ... a
    const std::vector<int> gr = rotated(g, a); // a ... b
    if (fr.empty() || gr.empty() || fr.front() != b || fr.back() != a || gr.front() != a || gr.back() != b)
        return {};
    std::vector<int> out(fr.begin(), fr.end());
    out.insert(out.end(), gr.begin() + 1, gr.end() - 1);
    std::vector<int> sorted = out;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
        return {};
    return out;
}

} // namespace remesh
