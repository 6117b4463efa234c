// Laplacian relaxation of a region's planar mesh in the parameter domain (paper Section 7).
#pragma once

#include "remesh/selection/selection.h"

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

} // namespace remesh
