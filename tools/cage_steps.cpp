// The control-cage steps shared by `quadmesh subdiv` and `quadmesh remesh --subdiv`: creases from the input, fitting, refinement.
#include "cage_steps.h"

#include "remesh/core/errors.h"
#include "remesh/evaluation/projector.h"
#include "remesh/io/io.h"
#include "remesh/subdiv/creases.h"
#include "remesh/subdiv/fit.h"

#include <algorithm>
#include <iostream>

namespace quadmesh {

namespace {

remesh::CreaseOptions sharp_options(const CageSteps& steps)
{
    remesh::CreaseOptions sharp;
    sharp.creases = steps.creases;
    return sharp;
}

/// Fits the cage to the input and prints the errors (relative to the input's bounding box diagonal).
remesh::PolygonMesh fit(const remesh::PolygonMesh& cage, const remesh::PolygonMesh& input, const std::string& name,
                        const CageSteps& steps, ProgressBar& bar)
{
    const remesh::eval::SurfaceProjector projector(input);
    remesh::FitOptions options;
    options.sample_levels = steps.fit_levels;
    options.iterations = steps.fit_iterations;
    options.passes = steps.fit_passes;
    options.lambda = steps.fit_lambda;
    options.input_weight = steps.fit_input_weight;
    options.max_weighting = steps.fit_max_weighting;
    options.prevent_folds = !steps.fit_allow_folds;
    options.min_scaled_jacobian = steps.fit_min_scaled_jacobian;
    options.sharp = sharp_options(steps);
    options.progress = bar.callback();
    const std::vector<remesh::Vec3> samples = remesh::surface_points(input);
    const remesh::FitResult result = remesh::fit_cage(
        cage, [&](const remesh::Vec3& p) { return projector.closest_point(p); }, samples, options);
    bar.finish();
    if (!steps.quiet) {
        const double diag = remesh::bounding_box_diagonal(input.points);
        const double pct = diag > 0 ? 100.0 / diag : 0.0;
        std::cout << "fit to " << name << ": " << result.samples << " limit samples, " << samples.size()
                  << " input points, " << result.iterations << " iterations; limit to input mean "
                  << result.before.mean * pct << "% -> " << result.after.mean * pct << "%, max "
                  << result.before.max * pct << "% -> " << result.after.max * pct << "%; input to limit mean "
                  << result.before.input_mean * pct << "% -> " << result.after.input_mean * pct << "%, max "
                  << result.before.input_max * pct << "% -> " << result.after.input_max * pct
                  << "% of the bounding box diagonal\n"
                  << "fitted cage: smallest scaled Jacobian of a quad " << result.shape_before.min_scaled_jacobian
                  << " -> " << result.shape_after.min_scaled_jacobian << ", quads with scaled Jacobian <= 0 "
                  << result.shape_before.folded_quads << " -> " << result.shape_after.folded_quads << " ("
                  << result.stiffened_faces << " faces held in shape, " << result.held_back_vertices
                  << " vertex steps cut short)\n";
    }
    return result.cage;
}

} // namespace

remesh::PolygonMesh prepare_cage(remesh::PolygonMesh cage, const remesh::PolygonMesh* input,
                                 const std::string& input_name, const CageSteps& steps, ProgressBar& bar)
{
    if (steps.fit && !input)
        throw remesh::InvalidInput("fitting needs the input surface");
    if (steps.creases && input) {
        remesh::FeatureEdgeOptions options;
        options.angle_deg = steps.feature_angle;
        options.continue_angle_deg = std::min(options.continue_angle_deg, steps.feature_angle);
        const std::size_t recorded = cage.feature_edges.size();
        const int added = remesh::add_detected_feature_edges(cage, *input, options);
        if (!steps.quiet)
            std::cout << "creases: " << recorded << " feature edges of the cage, " << added
                      << " more cage edges along sharp lines of " << input_name << "\n";
    }
    if (steps.fit)
        cage = fit(cage, *input, input_name, steps, bar);
    return cage;
}

remesh::SubdivResult refine_and_write(const remesh::PolygonMesh& cage, const CageSteps& steps,
                                      const std::string& output, ProgressBar& bar)
{
    remesh::SubdivOptions options;
    options.levels = steps.levels;
    options.limit = steps.limit;
    options.sharp = sharp_options(steps);
    options.progress = bar.callback();
    remesh::SubdivResult result = remesh::subdivide(cage, options);
    bar.finish();

    remesh::io::WriteOptions write;
    write.vertex_normals = steps.limit;
    remesh::io::write_mesh(result.mesh, output, write);
    if (!steps.quiet) {
        std::cout << "cage F/V " << cage.num_faces() << " / " << cage.num_vertices() << " -> level " << steps.levels
                  << (steps.limit ? " limit" : "") << " F/V " << result.mesh.num_faces() << " / "
                  << result.mesh.num_vertices() << ", " << result.crease_edges << " crease edges, "
                  << result.corner_vertices << " corners\n";
        for (const auto& w : result.warnings)
            std::cerr << "opensubdiv warning: " << w << "\n";
    }
    return result;
}

} // namespace quadmesh
