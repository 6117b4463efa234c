// quadmesh subdiv: Catmull-Clark refinement of a control cage (creases from its feature edges), optionally fitted to an input surface first.
#include "cage_steps.h"
#include "commands.h"
#include "input.h"
#include "progress_bar.h"

#include "remesh/core/errors.h"
#include "remesh/io/io.h"

#include <memory>

namespace quadmesh {

namespace {

struct SubdivArgs {
    std::string control, output, fit_input, cage_output;
    CageSteps steps;
};

int run_subdiv(SubdivArgs args)
{
    const remesh::PolygonMesh cage = remesh::io::read_mesh(args.control);
    if (!args.cage_output.empty() && args.fit_input.empty())
        throw remesh::InvalidInput("--cage-out needs --fit");
    ProgressBar bar(!args.steps.quiet);
    remesh::PolygonMesh prepared = cage;
    if (!args.fit_input.empty()) {
        const LoadedInput input = load_input(args.fit_input);
        args.steps.fit = true;
        prepared = prepare_cage(cage, &input.polygons, args.fit_input, args.steps, bar);
        if (!args.cage_output.empty())
            remesh::io::write_mesh(prepared, args.cage_output);
    }
    refine_and_write(prepared, args.steps, args.output, bar);
    return 0;
}

} // namespace

Command register_subdiv(CLI::App& parent)
{
    auto args = std::make_shared<SubdivArgs>();
    CageSteps& s = args->steps;
    Command cmd;
    CLI::App* app = parent.add_subcommand("subdiv", "Catmull-Clark refinement of a quad-dominant control cage");
    app->add_option("control", args->control,
                    "control cage (.obj .off .ply .stl .msh .vtk .inp; OBJ 'l' lines and PLY edge elements are its feature edges)")
        ->required();
    app->add_option("-o,--output", args->output, "refined mesh (.obj .off .ply .glb .gltf .msh .vtk)")->required();
    app->add_option("--levels", s.levels, "K: uniform refinement levels (0 to 10)");
    app->add_flag("--limit", s.limit, "put the refined vertices on the limit surface and write limit normals");
    app->add_flag("--creases", s.creases,
                  "feature edges become infinitely sharp creases; where 3 or more meet, or one ends, a corner");
    app->add_option("--fit", args->fit_input,
                    "first fit the cage so its limit surface approximates this mesh; with --creases, cage edges along "
                    "its sharp lines become creases too");
    app->add_option("--feature-angle", s.feature_angle,
                    "with --fit and --creases: dihedral angle (degrees) of the input above which a line is sharp")
        ->check(CLI::Range(1.0, 179.0));
    app->add_option("--fit-levels", s.fit_levels, "fitting samples: limit points of this refinement level (1 to 5)");
    app->add_option("--fit-iterations", s.fit_iterations,
                    "fitting: at most this many project / solve rounds in all, 3/5 of them for the first pass");
    app->add_option("--fit-passes", s.fit_passes,
                    "fitting: passes, each from the best cage of the one before with the reweighting exponent doubled "
                    "(1 to 4)");
    app->add_option("--fit-lambda", s.fit_lambda, "fitting: weight of the fairness of the control-point displacement");
    app->add_option("--fit-input-weight", s.fit_input_weight,
                    "fitting: weight of the input's points pulling the limit surface against the limit samples pulled "
                    "onto the input (0 = one-sided)");
    app->add_option("--fit-max-weighting", s.fit_max_weighting,
                    "fitting: weigh each sample by 1 + (its distance / the mean)^X, towards a smaller maximum "
                    "distance (0 = plain least squares)");
    app->add_option("--fit-min-scaled-jacobian", s.fit_min_scaled_jacobian,
                    "fitting: no face's scaled Jacobian falls below this, or below its value in CAGE when that is "
                    "smaller (0 to 1)")
        ->check(CLI::Range(0.0, 0.999));
    app->add_flag("--fit-allow-folds", s.fit_allow_folds,
                  "fitting: let the least squares fold faces of the cage (no floor on the scaled Jacobian)");
    app->add_option("--cage-out", args->cage_output,
                    "write the fitted cage here, with its feature edges (those detected from --fit too)");
    app->add_flag("--quiet", s.quiet, "print nothing but errors");
    cmd.app = app;
    cmd.run = [args] { return run_subdiv(*args); };
    return cmd;
}

} // namespace quadmesh
