// Closest-point queries on a polygon mesh through a CGAL AABB tree (used by the error measures and by cage fitting).
#pragma once

#include "remesh/core/mesh.h"

#include <memory>
#include <span>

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

} // namespace remesh::eval
