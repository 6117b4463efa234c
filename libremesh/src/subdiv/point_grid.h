// Private to remesh_subdiv: nearest-point queries on a fixed point set through a uniform hash grid.
#pragma once

#include "remesh/core/mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

namespace remesh::subdiv_detail {

/// The points in cubic cells of a given size; nearest() searches shells of cells around the query.
class PointGrid {
public:
    /// `cell` > 0; about one point per cell area on a surface keeps queries short.
    PointGrid(const std::vector<Vec3>& points, double cell) : points_(points), cell_(cell)
    {
        cells_.reserve(points_.size());
        for (std::size_t i = 0; i < points_.size(); ++i)
            cells_[key(cell_of(points_[i]))].push_back(static_cast<int>(i));
    }

    /// The index of a point nearest to p (-1 for an empty set).
    int nearest(const Vec3& p) const
    {
        if (points_.empty())
            return -1;
        const Cell c = cell_of(p);
        int best = -1;
        double best_d2 = std::numeric_limits<double>::infinity();
        for (long r = 0; r <= max_shell_; ++r) {
            for (long x = -r; x <= r; ++x)
                for (long y = -r; y <= r; ++y)
                    for (long z = -r; z <= r; ++z) {
                        if (std::max({std::labs(x), std::labs(y), std::labs(z)}) != r)
                            continue;
                        const auto it = cells_.find(key({c[0] + x, c[1] + y, c[2] + z}));
                        if (it == cells_.end())
                            continue;
                        for (int i : it->second) {
                            const double d2 = (points_[i] - p).squaredNorm();
                            if (d2 < best_d2) {
                                best_d2 = d2;
                                best = i;
                            }
                        }
                    }
            // Every point not yet seen lies outside the block of shells 0..r around p's cell.
            double margin = std::numeric_limits<double>::infinity();
            for (int k = 0; k < 3; ++k) {
                const double lo = static_cast<double>(c[k] - r) * cell_, hi = static_cast<double>(c[k] + r + 1) * cell_;
                margin = std::min({margin, p[k] - lo, hi - p[k]});
            }
            if (best >= 0 && best_d2 <= margin * margin)
                return best;
        }
        return brute_force(p);
    }

private:
    using Cell = std::array<long, 3>;
    static constexpr long max_shell_ = 8; ///< beyond this many shells, fall back to a linear scan

    Cell cell_of(const Vec3& p) const
    {
        return {static_cast<long>(std::floor(p.x() / cell_)), static_cast<long>(std::floor(p.y() / cell_)),
                static_cast<long>(std::floor(p.z() / cell_))};
    }
    static std::uint64_t key(const Cell& c)
    {
        return static_cast<std::uint64_t>(c[0]) * 73856093u ^ static_cast<std::uint64_t>(c[1]) * 19349663u ^
               static_cast<std::uint64_t>(c[2]) * 83492791u;
    }
    int brute_force(const Vec3& p) const
    {
        int best = 0;
        for (std::size_t i = 1; i < points_.size(); ++i)
            if ((points_[i] - p).squaredNorm() < (points_[best] - p).squaredNorm())
                best = static_cast<int>(i);
        return best;
    }

    const std::vector<Vec3>& points_;
    double cell_;
    std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

} // namespace remesh::subdiv_detail
