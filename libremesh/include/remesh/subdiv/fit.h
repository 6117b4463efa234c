// Fitting a Catmull-Clark control cage so that its limit surface approximates the input (least squares on limit stencils).
#pragma once

#include "remesh/core/mesh.h"
#include "remesh/core/progress.h"
#include "remesh/subdiv/subdiv.h"

#include <functional>
#include <span>
#include <vector>

namespace remesh {

/// Maps a point to its closest point on the surface being approximated (e.g. eval::SurfaceProjector).
/// Called many times per iteration, always from the calling thread.
using ClosestPointFunction = std::function<Vec3(const Vec3&)>;

struct FitOptions {
    int sample_levels = 3;        ///< the limit points of the level-k refined vertices are the samples (64 per quad at k = 3), in [1, 5];
                                  ///< level 2 is about three times faster (rocker arm 3%: 0.50% Hausdorff against 0.48% at level 3)
    int iterations = 25;          ///< at most this many project / solve rounds in all, 3/5 of them (rounded up) for the first pass, the rest shared by the others (the sparsity pattern is analyzed once)
    int passes = 2;               ///< fits run one after another, each from the best cage of the one before, its fairness measured from that cage, with the reweighting exponent doubled (beyond the paper), in [1, 4]
    double lambda = 0.05;         ///< weight of the fairness term |L (P - P_cage)|^2 (umbrella Laplacian of the control-point displacement), >= 0
    double tolerance = 1e-4;      ///< stop when two iterations in a row improve the best score (see fit_cage) by less than this fraction
    double input_weight = 1.0;    ///< weight of the input-to-limit term (input samples pulling their nearest limit sample) against the limit-to-input term, >= 0
    double max_weighting = 1.0;   ///< reweighting towards a smaller maximum distance: each sample's weight is 1 + (its last distance / the mean)^this; 0 = plain least squares
    bool prevent_folds = true;    ///< no fitted face's scaled Jacobian falls below min_scaled_jacobian, or below half its value in the unfitted cage when that is smaller (beyond the paper)
    double min_scaled_jacobian = 0.1; ///< ... that floor, in [0, 1) (1 for a rectangle, <= 0 for a folded or non-convex face)
    CreaseOptions sharp;          ///< creases, corners and boundary rule of the surface being fitted
    ProgressCallback progress;    ///< called with stage "cage fitting"
};

/// Mean and maximum distance of the limit samples to their closest points, and (when input samples
/// were given) of the input samples to the plane, through their nearest limit sample, of the quad around it
/// that passes closest (see fit_cage).
struct FitError {
    double mean = 0.0;
    double max = 0.0;
    double input_mean = 0.0;
    double input_max = 0.0;
};

/// The quads of a cage by their scaled Jacobian (as VERDICT rates quads; <= 0: folded or non-convex).
struct CageShape {
    double min_scaled_jacobian = 1.0; ///< the smallest over the cage's quads (1 without quads)
    int folded_quads = 0;             ///< quads with scaled Jacobian <= 0
};

struct FitResult {
    PolygonMesh cage;                 ///< the input cage with moved control points (faces, regions, feature edges kept; normals dropped)
    FitError before;                  ///< of the unfitted cage
    FitError after;                   ///< of the returned cage
    std::vector<FitError> history;    ///< after each iteration
    int samples = 0;                  ///< limit samples per iteration
    int iterations = 0;               ///< iterations run
    CageShape shape_before;           ///< of the unfitted cage
    CageShape shape_after;            ///< of the returned cage
    int stiffened_faces = 0;          ///< faces the fold guard held in shape (a solve took them below their floor)
    int held_back_vertices = 0;       ///< over all iterations, vertices that stopped short of the solve's points to keep their faces valid
};

/// Moves the control vertices of `cage` so that its Catmull-Clark limit surface approximates the surface
/// behind `closest_point_on_input`: samples the limit surface (as fixed linear combinations of the control
/// points), projects the samples with the callback, and solves the sparse linear least-squares problem
/// with a small fairness term; then re-projects and solves again (one-sided: limit to input), in
/// options.passes passes, each from the best cage of the one before, reweighted harder. With
/// options.prevent_folds no step takes a quad below its scaled-Jacobian floor or turns it over: such a quad
/// gets a growing term that holds its shape, and a step that still would is cut short vertex by vertex (so
/// the returned cage's quads are valid whenever the input cage's are). Throws what validate_cage() throws,
/// InvalidInput for bad options (min_scaled_jacobian outside [0, 1) among them) or an empty callback,
/// SolverFailure if the normal equations are singular.
FitResult fit_cage(const PolygonMesh& cage, const ClosestPointFunction& closest_point_on_input,
                   const FitOptions& options = {});

/// The same, with points sampled on the input surface (its vertices, say) for the other direction of the
/// symmetric distance: each pulls its nearest limit sample towards it (weight options.input_weight in
/// total against the limit samples) along that sample's normal, so that ridges and tight fillets of the
/// input, which no limit sample projects onto, are reached too. The returned cage is the iterate with the
/// smallest sum of the two mean distances (with max_weighting, the smallest of the two maxima). Also
/// throws InvalidInput for a non-finite input sample.
FitResult fit_cage(const PolygonMesh& cage, const ClosestPointFunction& closest_point_on_input,
                   std::span<const Vec3> input_samples, const FitOptions& options = {});

/// Points on a polygon mesh for the input side of fit_cage(): its vertices, then its face centroids.
/// Throws InvalidInput for an index out of range.
std::vector<Vec3> surface_points(const PolygonMesh& mesh);

} // namespace remesh
