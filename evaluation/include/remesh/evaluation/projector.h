// Closest-point queries on a polygon mesh and on a set of segments through CGAL AABB trees (used by the error measures, the feature measure and the all-quad output's snapping to the input).
#pragma once

#include "remesh/core/mesh.h"

#include <array>
#include <memory>
#include <span>
#include <vector>

namespace remesh::eval {

/// Closest points on a fixed polygon mesh (polygons are fan-triangulated from their first vertex; triangles of
/// zero area are left out). Throws InvalidInput for an index out of range or a surface without area.
/// Thread-safe for queries.
class SurfaceProjector {
public:
    explicit SurfaceProjector(const PolygonMesh& surface);
    ~SurfaceProjector();
    SurfaceProjector(SurfaceProjector&&) noexcept;
    SurfaceProjector& operator=(SurfaceProjector&&) noexcept;

    /// A closest point with the face it lies on.
    struct Projection {
        Vec3 point = Vec3::Zero();
        int face = -1;        ///< index of the face (of the polygon mesh) holding the point
        double distance = 0.0;
    };
    /// The closest point of the surface to p, its face and its distance.
    Projection project(const Vec3& p) const;
    /// The closest point of the surface to p.
    Vec3 closest_point(const Vec3& p) const;
    /// The distance from p to the surface.
    double distance(const Vec3& p) const;
    /// The distances of a run of points (out[i] for points[i]); each query starts from the previous answer,
    /// which is faster than distance() when consecutive points are close. Same values up to rounding in ties.
    void distances(std::span<const Vec3> points, std::span<double> out) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Distance and closest-point queries to a fixed set of segments (zero-length segments are ignored). Thread-safe for
/// queries.
class SegmentSet {
public:
    explicit SegmentSet(const std::vector<std::array<Vec3, 2>>& segments);
    ~SegmentSet();
    SegmentSet(SegmentSet&&) noexcept;
    SegmentSet& operator=(SegmentSet&&) noexcept;

    bool empty() const;
    /// The distance from p to the nearest segment (+infinity for an empty set).
    double distance(const Vec3& p) const;
    /// The closest point of the segments to p (p itself for an empty set).
    Vec3 closest_point(const Vec3& p) const;
    /// Whether some segment passes within distance r of p (a box test first, so far points are cheap).
    bool within(const Vec3& p, double r) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace remesh::eval
