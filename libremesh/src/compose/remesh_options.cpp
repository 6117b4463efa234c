// The checks of RemeshOptions and of the input that every run makes before the method starts (paper Sections 3-7 take their parameters from here).
#include "compose/pipeline_stages.h"

#include "remesh/core/errors.h"
#include "remesh/core/math.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace remesh {

namespace {
constexpr double kMinDiagonal = 1e-50, kMaxDiagonal = 1e50;
} // namespace

void detail::check_remesh_options(const TriMesh& input, const RemeshOptions& o)
{
    if (input.n_faces() == 0)
        throw InvalidInput("the input mesh has no faces");
    if (!(o.delta > 0.0) || !(o.delta < 1.0))
        throw InvalidInput("delta must be in (0, 1) as a fraction of the bounding-box diagonal, got " + std::to_string(o.delta));
    if (o.regions < 0)
        throw InvalidInput("the region count must be positive (or 0 to choose it automatically)");
    if (!(o.psi_deg > 0.0) || !(o.psi_deg < 180.0))
        throw InvalidInput("psi must be in (0, 180) degrees, got " + std::to_string(o.psi_deg));
    if (o.energy.w_tri < 0 || o.energy.w_pent < 0 || o.energy.w_t < 0)
        throw InvalidInput("the weights energy.w_tri, energy.w_pent and energy.w_t must not be negative");
    if (!(o.energy.odd_face_offset >= 0 && o.energy.odd_face_offset <= 10))
        throw InvalidInput("energy.odd_face_offset must lie in [0, 10] radians");
    if (!(o.experimental.corner_window_fraction >= 0.0) || !(o.experimental.arc_fit_fraction >= 0.0) || !(o.experimental.collapse_fraction >= 0.0) || !(o.experimental.collapse_fraction < 0.5))
        throw InvalidInput("experimental.corner_window_fraction and arc_fit_fraction must not be negative and experimental.collapse_fraction must be in [0, 0.5)");
    if (!(o.experimental.min_corner_window_fraction >= 0.0))
        throw InvalidInput("experimental.min_corner_window_fraction must not be negative");
    if (o.experimental.anneal_rounds < 0)
        throw InvalidInput("experimental.anneal_rounds must not be negative");
    if (!(o.experimental.defect_surface_tolerance > 0.0)) // infinity is allowed: no bound
        throw InvalidInput("experimental.defect_surface_tolerance must be positive");
    if (!(o.experimental.max_angle_distortion > 0.0) || o.experimental.max_flatness_splits < 0 || o.experimental.max_refine_rounds < 0)
        throw InvalidInput("experimental.max_angle_distortion must be positive and experimental.max_flatness_splits and max_refine_rounds not negative");
    if (!(o.experimental.max_distance_fraction >= 0.0) || !std::isfinite(o.experimental.max_distance_fraction))
        throw InvalidInput("experimental.max_distance_fraction must be finite and not negative");
    if (o.experimental.max_face_sides != 0 && o.experimental.max_face_sides < 3)
        throw InvalidInput("experimental.max_face_sides must be 0 (no split) or at least 3");
    // Squared lengths and areas reach the fourth power of the size and more: outside [1e-50, 1e50] they overflow or
    // lose all precision (a coordinate of 1e308 made every face's area infinite and left faces unlabelled).
    const double diagonal = bounding_box_diagonal(input);
    if (!(diagonal >= kMinDiagonal && diagonal <= kMaxDiagonal)) {
        char text[32];
        std::snprintf(text, sizeof text, "%.3g", diagonal);
        throw InvalidInput(std::string("the input's bounding-box diagonal is ") + text +
                           ": sizes outside [1e-50, 1e50] overflow the squared lengths and areas the method computes;"
                           " scale the mesh");
    }
    if (o.segmentation && o.segmentation->size() != input.n_faces())
        throw InvalidInput("the given segmentation has " + std::to_string(o.segmentation->size()) + " labels for " +
                           std::to_string(input.n_faces()) + " faces");
}

} // namespace remesh
