// quadmesh report: measures a remeshing result (Table 1 columns, element quality), against its input when given (distances, features).
#include "commands.h"
#include "progress_bar.h"

#include "remesh/core/errors.h"
#include "remesh/evaluation/report.h"
#include "remesh/io/io.h"

#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace quadmesh {

namespace {

struct ReportArgs {
    std::vector<std::string> meshes; ///< RESULT, or INPUT RESULT
    std::string json_file, cells_file;
    std::size_t samples = 100000;
    double feature_angle = 40.0;
    double feature_tolerance = 0.5; ///< percent of the input's diagonal
    double w_tri = remesh::ElementEnergyOptions{}.w_tri;
    double w_pent = remesh::ElementEnergyOptions{}.w_pent;
    double w_t = remesh::ElementEnergyOptions{}.w_t;
    std::uint64_t seed = 1;
    int threads = 0;
    bool per_element = false, quiet = false;
};

void write_text(const std::string& path, const std::string& text)
{
    if (path == "-") {
        std::cout << text << "\n";
        return;
    }
    std::ofstream out(path);
    out << text << "\n";
    if (!out)
        throw remesh::IoError("cannot write " + path);
}

/// The result mesh with every per-face metric as cell data (for .vtk and .msh).
void write_cells(const remesh::PolygonMesh& result, const remesh::eval::Report& report, const std::string& path)
{
    remesh::io::WriteOptions options;
    for (remesh::eval::NamedField& f : remesh::eval::face_fields(report.faces))
        options.cell_fields.push_back({std::move(f.name), std::move(f.values)});
    remesh::io::write_mesh(result, path, options);
}

int run_report(const ReportArgs& args)
{
    const bool with_input = args.meshes.size() == 2;
    const remesh::PolygonMesh result = remesh::io::read_mesh(args.meshes.back());
    std::unique_ptr<remesh::PolygonMesh> input;
    if (with_input)
        input = std::make_unique<remesh::PolygonMesh>(remesh::io::read_mesh(args.meshes.front()));

    remesh::eval::ReportOptions options;
    options.samples = args.samples;
    options.seed = args.seed;
    options.threads = args.threads;
    options.feature_angle_deg = args.feature_angle;
    options.feature_tolerance = args.feature_tolerance / 100.0;
    options.energy.w_tri = args.w_tri;
    options.energy.w_pent = args.w_pent;
    options.energy.w_t = args.w_t;
    ProgressBar bar(!args.quiet);
    options.progress = bar.callback();
    const remesh::eval::Report report = remesh::eval::evaluate(result, input.get(), options);
    bar.finish();

    const bool json_to_stdout = args.json_file == "-";
    if (!args.quiet && !json_to_stdout) {
        std::cout << "quadmesh report: " << args.meshes.back();
        if (with_input)
            std::cout << " against " << args.meshes.front();
        std::cout << "\n" << remesh::eval::format_table(report);
    }
    if (!args.json_file.empty())
        write_text(args.json_file, remesh::eval::to_json(report, args.per_element));
    if (!args.cells_file.empty())
        write_cells(result, report, args.cells_file);
    return 0;
}

} // namespace

Command register_report(CLI::App& parent)
{
    auto args = std::make_shared<ReportArgs>();
    Command cmd;
    CLI::App* app = parent.add_subcommand(
        "report", "measure a result: Table 1 columns and element quality; with INPUT also distances and features");
    app->add_option("meshes", args->meshes, "RESULT, or INPUT RESULT (.obj .off .ply .stl)")->required()->expected(1, 2);
    app->add_option("--json", args->json_file, "write every number as JSON to this file ('-' for stdout, no table)");
    app->add_flag("--per-element", args->per_element, "include the per-face and per-vertex arrays in the JSON");
    app->add_option("--cells", args->cells_file, "write RESULT with the per-face metrics as cell data (.vtk .msh)");
    app->add_option("--samples", args->samples, "area-uniform samples per side for the distances");
    app->add_option("--feature-angle", args->feature_angle, "input edges with a dihedral angle above this (degrees) are sharp")
        ->check(CLI::Range(0.0, 179.999));
    app->add_option("--feature-tolerance", args->feature_tolerance,
                    "a sharp edge is kept within this distance of RESULT's edges, % of the input's diagonal")
        ->check(CLI::PositiveNumber);
    app->add_option("--w-tri", args->w_tri, "w_Delta of E(f): weight of triangles");
    app->add_option("--w-pent", args->w_pent, "w_PT of E(f): weight of pentagons");
    app->add_option("--w-t", args->w_t, "w_T of E(f): weight of a T-joint");
    app->add_option("--seed", args->seed, "seed of the distance sampling");
    app->add_option("--threads", args->threads, "worker threads (0 = all cores); the result does not depend on it")
        ->check(CLI::NonNegativeNumber);
    app->add_flag("--quiet", args->quiet, "print nothing but errors");
    cmd.app = app;
    cmd.run = [args] { return run_report(*args); };
    return cmd;
}

} // namespace quadmesh
