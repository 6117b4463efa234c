// Fitting a Catmull-Clark control cage so that its limit surface approximates the input (least squares on limit stencils).
#pragma once

#include "remesh/core/mesh.h"
#include "remesh/core/progress.h"
#include "remesh/subdiv/subdiv.h"

#include <functional>
#include <vector>

namespace remesh {

/// Maps a point to its closest point on the surface being approximated (e.g. eval::SurfaceProjector).
/// Called many times per iteration, always from the calling thread.
using ClosestPointFunction = std::function<Vec3(const Vec3&)>;

struct FitOptions {
    int sample_levels = 2;        ///< the limit points of the level-k refined vertices are the samples (16 per quad at k = 2), in [0, 5]
    int iterations = 5;           ///< project / solve rounds (the least-squares matrix is factored once)
    double lambda = 0.05;         ///< weight of the fairness term |L (P - P_cage)|^2 (umbrella Laplacian of the control-point displacement), >= 0
    double tolerance = 1e-4;      ///< stop when the mean distance improves by less than this fraction
    CreaseOptions sharp;          ///< creases, corners and boundary rule of the surface being fitted
    ProgressCallback progress;    ///< called with stage "cage fitting"
};

/// Mean and maximum distance of the limit samples to their closest points.
struct FitError {
    double mean = 0.0;
    double max = 0.0;
};

struct FitResult {
    PolygonMesh cage;                 ///< the input cage with moved control points (faces, regions, feature edges kept; normals dropped)
    FitError before;                  ///< of the unfitted cage
    FitError after;                   ///< of the returned cage
    std::vector<FitError> history;    ///< after each iteration
    int samples = 0;                  ///< limit samples per iteration
    int iterations = 0;               ///< iterations run
};

/// Moves the control vertices of `cage` so that its Catmull-Clark limit surface approximates the surface
/// behind `closest_point_on_input`: samples the limit surface (as fixed linear combinations of the control
/// points), projects the samples with the callback, and solves the sparse linear least-squares problem
/// with a small fairness term; then re-projects and solves again. Throws what validate_cage() throws,
/// InvalidInput for bad options or an empty callback, SolverFailure if the normal equations are singular.
FitResult fit_cage(const PolygonMesh& cage, const ClosestPointFunction& closest_point_on_input,
                   const FitOptions& options = {});

} // namespace remesh
