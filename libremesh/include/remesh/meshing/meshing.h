// Post-processing of a region's planar mesh: Laplacian relaxation in the parameter domain and lifting to 3D (paper Section 7).
#pragma once

#include "remesh/param/lscm.h"
#include "remesh/selection/selection.h"

#include <memory>
#include <vector>

namespace remesh {

struct RelaxOptions {
    int max_iterations = 100;   ///< cap on Laplacian sweeps
    double step = 0.5;          ///< damping of each move towards the neighbours' average
    double tolerance = 1e-6;    ///< stop when the largest move is below this times the mean edge length
};

struct RelaxResult {
    int iterations = 0;
    int moves_rejected = 0;     ///< moves undone because they would flip a face
};

/// Laplacian smoothing of the interior vertices (loop == -1) of `mesh`; boundary points are fixed and no
/// face is ever flipped.
RelaxResult relax(RegionMesh2D& mesh, const RelaxOptions& options = {});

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
