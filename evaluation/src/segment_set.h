// Private: distances to the union of a set of 3D segments through a CGAL AABB tree (feature preservation measure).
#pragma once

#include "remesh/core/mesh.h"

#include <array>
#include <memory>
#include <vector>

namespace remesh::eval {

/// Distance queries to a fixed set of segments (zero-length segments are ignored). Thread-safe for queries.
class SegmentSet {
public:
    explicit SegmentSet(const std::vector<std::array<Vec3, 2>>& segments);
    ~SegmentSet();
    SegmentSet(SegmentSet&&) noexcept;
    SegmentSet& operator=(SegmentSet&&) noexcept;

    bool empty() const;
    /// The distance from p to the nearest segment (+infinity for an empty set).
    double distance(const Vec3& p) const;
    /// Whether some segment passes within distance r of p (a box test first, so far points are cheap).
    bool within(const Vec3& p, double r) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace remesh::eval
