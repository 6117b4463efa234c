// quadmesh subdiv: Catmull-Clark refinement of a control cage (creases from its feature edges), optionally fitted to an input surface first.
#include "commands.h"
#include "input.h"
#include "progress_bar.h"

#include "remesh/core/errors.h"
#include "remesh/evaluation/projector.h"
#include "remesh/io/io.h"
#include "remesh/subdiv/fit.h"
#include "remesh/subdiv/subdiv.h"

#include <iostream>
#include <memory>

namespace quadmesh {

namespace {

struct SubdivArgs {
    std::string control, output, fit_input, cage_output;
    int levels = 2, fit_levels = 2, fit_iterations = 5;
    double fit_lambda = 0.05;
    bool limit = false, creases = false, quiet = false;
};

remesh::CreaseOptions sharp_options(const SubdivArgs& args)
{
    remesh::CreaseOptions sharp;
    sharp.creases = args.creases;
    return sharp;
}

/// Fits the cage to the input surface and prints the errors (relative to the input's bounding box diagonal).
remesh::PolygonMesh fit(const remesh::PolygonMesh& cage, const SubdivArgs& args, ProgressBar& bar)
{
    const LoadedInput input = load_input(args.fit_input);
    const remesh::eval::SurfaceProjector projector(input.polygons);
    remesh::FitOptions options;
    options.sample_levels = args.fit_levels;
    options.iterations = args.fit_iterations;
    options.lambda = args.fit_lambda;
    options.sharp = sharp_options(args);
    options.progress = bar.callback();
    const remesh::FitResult result =
        remesh::fit_cage(cage, [&](const remesh::Vec3& p) { return projector.closest_point(p); }, options);
    bar.finish();
    if (!args.quiet) {
        const double diag = remesh::bounding_box_diagonal(input.polygons.points);
        const double pct = diag > 0 ? 100.0 / diag : 0.0;
        std::cout << "fit to " << args.fit_input << ": " << result.samples << " limit samples, " << result.iterations
                  << " iterations; mean distance " << result.before.mean * pct << "% -> " << result.after.mean * pct
                  << "%, max " << result.before.max * pct << "% -> " << result.after.max * pct
                  << "% of the bounding box diagonal\n";
    }
    if (!args.cage_output.empty())
        remesh::io::write_mesh(result.cage, args.cage_output);
    return result.cage;
}

int run_subdiv(const SubdivArgs& args)
{
    remesh::PolygonMesh cage = remesh::io::read_mesh(args.control);
    ProgressBar bar(!args.quiet);
    if (!args.fit_input.empty())
        cage = fit(cage, args, bar);
    else if (!args.cage_output.empty())
        throw remesh::InvalidInput("--cage-out needs --fit");

    remesh::SubdivOptions options;
    options.levels = args.levels;
    options.limit = args.limit;
    options.sharp = sharp_options(args);
    options.progress = bar.callback();
    const remesh::SubdivResult result = remesh::subdivide(cage, options);
    bar.finish();

    remesh::io::WriteOptions write;
    write.vertex_normals = args.limit;
    remesh::io::write_mesh(result.mesh, args.output, write);
    if (!args.quiet) {
        std::cout << "cage F/V " << cage.num_faces() << " / " << cage.num_vertices() << " -> level " << args.levels
                  << (args.limit ? " limit" : "") << " F/V " << result.mesh.num_faces() << " / "
                  << result.mesh.num_vertices() << ", " << result.crease_edges << " crease edges, "
                  << result.corner_vertices << " corners\n";
        for (const auto& w : result.warnings)
            std::cerr << "opensubdiv warning: " << w << "\n";
    }
    return 0;
}

} // namespace

Command register_subdiv(CLI::App& parent)
{
    auto args = std::make_shared<SubdivArgs>();
    Command cmd;
    CLI::App* app = parent.add_subcommand("subdiv", "Catmull-Clark refinement of a quad-dominant control cage");
    app->add_option("control", args->control, "control cage (.obj .off .ply .stl; OBJ 'l' lines are feature edges)")
        ->required();
    app->add_option("-o,--output", args->output, "refined mesh (.obj .off .ply .glb .gltf .msh .vtk)")->required();
    app->add_option("--levels", args->levels, "K: uniform refinement levels (0 to 10)");
    app->add_flag("--limit", args->limit, "put the refined vertices on the limit surface and write limit normals");
    app->add_flag("--creases", args->creases,
                  "feature edges become infinitely sharp creases; where 3 or more meet, or one ends, a corner");
    app->add_option("--fit", args->fit_input, "first fit the cage so its limit surface approximates this mesh");
    app->add_option("--fit-levels", args->fit_levels, "fitting samples: limit points of this refinement level (1 to 5)");
    app->add_option("--fit-iterations", args->fit_iterations, "fitting: project / solve rounds");
    app->add_option("--fit-lambda", args->fit_lambda, "fitting: weight of the fairness of the control-point displacement");
    app->add_option("--cage-out", args->cage_output, "write the fitted cage here (with --fit)");
    app->add_flag("--quiet", args->quiet, "print nothing but errors");
    cmd.app = app;
    cmd.run = [args] { return run_subdiv(*args); };
    return cmd;
}

} // namespace quadmesh
