// The control-cage steps shared by `quadmesh subdiv` and `quadmesh remesh --subdiv`: creases from the input, fitting, refinement.
#pragma once

#include "progress_bar.h"

#include "remesh/core/math.h"
#include "remesh/core/mesh.h"
#include "remesh/subdiv/fit.h"
#include "remesh/subdiv/subdiv.h"

#include <string>

namespace quadmesh {

struct CageSteps {
    int levels = 2;                ///< K: refinement levels
    bool limit = false;            ///< refined vertices on the limit surface, with limit normals
    bool creases = false;          ///< feature edges become creases (plus, when the input is known, cage edges along its sharp lines)
    double feature_angle = remesh::kFeatureAngleDeg;   ///< dihedral angle of the input above which a line is sharp (degrees)
    bool fit = false;              ///< fit the cage to the input first
    int fit_levels = remesh::FitOptions{}.sample_levels; ///< fitting samples: limit points of this level
    int fit_iterations = remesh::FitOptions{}.iterations; ///< fitting: at most this many project / solve rounds
    int fit_passes = remesh::FitOptions{}.passes; ///< fitting: passes, each from the last one's cage, reweighted harder
    double fit_lambda = remesh::FitOptions{}.lambda; ///< fitting: fairness weight
    double fit_input_weight = remesh::FitOptions{}.input_weight; ///< fitting: weight of the input points (0 = one-sided)
    double fit_max_weighting = remesh::FitOptions{}.max_weighting; ///< fitting: reweighting exponent towards a smaller maximum (0 = least squares)
    bool fit_allow_folds = !remesh::FitOptions{}.prevent_folds; ///< fitting: no fold guard
    double fit_min_scaled_jacobian = remesh::FitOptions{}.min_scaled_jacobian; ///< fitting: floor of the faces' scaled Jacobian
    bool quiet = false;            ///< print nothing but errors
};

/// The cage to refine: with `creases` and an input, the cage edges along the input's sharp lines join its
/// feature edges; with `fit`, the control points are fitted to the input (which must then be given).
/// Prints one line per step unless quiet.
remesh::PolygonMesh prepare_cage(remesh::PolygonMesh cage, const remesh::PolygonMesh* input,
                                 const std::string& input_name, const CageSteps& steps, ProgressBar& bar);

/// Refines the cage, writes the refined mesh (with limit normals when `limit`) and prints its summary unless quiet.
remesh::SubdivResult refine_and_write(const remesh::PolygonMesh& cage, const CageSteps& steps,
                                      const std::string& output, ProgressBar& bar);

} // namespace quadmesh
