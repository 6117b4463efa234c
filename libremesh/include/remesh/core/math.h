// Small numeric helpers shared by every stage: constants, the 2D cross product, and hash keys of mesh edges.
#pragma once

#include "remesh/core/mesh.h"

#include <cstdint>
#include <limits>
#include <numbers>
#include <utility>

namespace remesh {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kInf = std::numeric_limits<double>::infinity();
/// Degrees per radian.
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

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

} // namespace remesh
