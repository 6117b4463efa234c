// Lifting of parameter positions of a region to 3D through its parameter triangles (paper Section 7).
#pragma once

#include "remesh/core/math.h"
#include "remesh/core/mesh.h"
#include "remesh/param/lscm.h"

#include <memory>

namespace remesh {

/// Locates parameter positions in a region's parameter triangles and maps them to 3D.
class RegionLifter {
public:
    RegionLifter(const TriMesh& mesh, const RegionParam& param);
    /// The 3D point of a parameter position: barycentric in the containing triangle, or the barycentric
    /// extrapolation of the closest triangle for a point outside the domain.
    Vec3 lift(const Vec2& uv) const;

private:
    struct Impl;
    std::shared_ptr<const Impl> impl_;
};

} // namespace remesh
