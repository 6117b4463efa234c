// quadmesh report: measures a remeshing result (Table 1 columns, element quality), against its input when given (distances, features); --html writes the visual page.
#include "commands.h"
#include "progress_bar.h"

#include "remesh/core/errors.h"
#include "remesh/evaluation/html_report.h"
#include "remesh/evaluation/report.h"
#include "remesh/io/io.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace quadmesh {

namespace {

struct ReportArgs {
    std::vector<std::string> meshes; ///< RESULT, or INPUT RESULT
    std::string json_file, cells_file;
    std::string html_file, title, viewer_dir; ///< --html page, its heading, the three.js package folder
    bool no_viewer = false;
    std::size_t samples = 100000;
    double feature_angle = remesh::kFeatureAngleDeg;
    double feature_tolerance = 0.5; ///< percent of the input's diagonal
    double w_tri = remesh::ElementEnergyOptions{}.w_tri;
    double w_pent = remesh::ElementEnergyOptions{}.w_pent;
    double w_t = remesh::ElementEnergyOptions{}.w_t;
    double odd_offset = remesh::ElementEnergyOptions{}.odd_face_offset;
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

std::string read_file(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw remesh::IoError("cannot read " + path.string());
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// The three.js files the page inlines, below the folder of the npm package three@0.147 (the last release with
/// the classic-script examples/js folder).
const char* const kViewerFiles[] = {"build/three.min.js", "examples/js/controls/OrbitControls.js",
                                    "examples/js/loaders/GLTFLoader.js"};

std::string environment(const char* name)
{
    const char* value = std::getenv(name);
    return value ? value : "";
}

/// The folder of the viewer: --viewer, else where scripts/install-viewer puts it (the npm cache of the project's
/// scripts: $QUADMESH_TOOLS_CACHE, else $XDG_CACHE_HOME/quadmesh-tools, else ~/.cache/quadmesh-tools).
std::string viewer_folder(const ReportArgs& args)
{
    if (!args.viewer_dir.empty())
        return args.viewer_dir;
    std::filesystem::path cache = environment("QUADMESH_TOOLS_CACHE");
    if (cache.empty()) {
        const std::string xdg = environment("XDG_CACHE_HOME"), home = environment("HOME");
        if (!xdg.empty())
            cache = std::filesystem::path(xdg) / "quadmesh-tools";
        else if (!home.empty())
            cache = std::filesystem::path(home) / ".cache" / "quadmesh-tools";
        else
            return "";
    }
    return (cache / "node_modules" / "three").string();
}

/// The result as .glb bytes (written through the glTF writer to a temporary file).
std::string glb_bytes(const remesh::PolygonMesh& result)
{
    const std::filesystem::path tmp = std::filesystem::temp_directory_path() /
                                      ("quadmesh-report-" + std::to_string(::getpid()) + ".glb");
    remesh::io::write_mesh(result, tmp.string());
    std::string bytes;
    std::error_code ignored;
    try {
        bytes = read_file(tmp);
    } catch (...) {
        std::filesystem::remove(tmp, ignored);
        throw;
    }
    std::filesystem::remove(tmp, ignored);
    return bytes;
}

void write_html(const ReportArgs& args, const remesh::PolygonMesh& result, const remesh::PolygonMesh* input,
                const remesh::eval::Report& report)
{
    ProgressBar bar(!args.quiet);
    remesh::eval::HtmlReportOptions options;
    options.title = args.title.empty() ? "quadmesh report: " + std::filesystem::path(args.meshes.back()).filename().string()
                                       : args.title;
    if (input)
        options.facts.push_back({"input", args.meshes.front()});
    options.facts.push_back({"result", args.meshes.back()});
    options.region_color = remesh::io::region_color; // the colors of the written OBJ/PLY/glTF files
    options.progress = bar.callback();
    const std::string folder = args.no_viewer ? std::string() : viewer_folder(args);
    bool found = !folder.empty();
    for (const char* file : kViewerFiles)
        found = found && std::filesystem::is_regular_file(std::filesystem::path(folder) / file);
    if (args.no_viewer) {
        options.viewer_note = "Left out (--no-viewer).";
    } else if (!found) {
        if (!args.viewer_dir.empty())
            throw remesh::IoError("--viewer " + args.viewer_dir + ": no three.js r147 files there (" +
                                  kViewerFiles[0] + "...)");
        options.viewer_note = "Left out: three.js was not found (scripts/install-viewer installs it; or --viewer DIR).";
        if (!args.quiet)
            std::cerr << "quadmesh report: no three.js at '" << folder
                      << "' (scripts/install-viewer), the page has no interactive view\n";
    } else {
        for (const char* file : kViewerFiles)
            options.viewer_scripts.push_back(read_file(std::filesystem::path(folder) / file));
        options.result_glb = glb_bytes(result);
    }
    const std::string page = remesh::eval::html_report(report, result, input, options);
    bar.finish();
    // Written beside the target and renamed, so a failure never leaves a partial page.
    const std::string tmp = args.html_file + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(tmp, std::ios::binary);
        out << page;
        out.close();
        if (!out) {
            std::error_code ignored;
            std::filesystem::remove(tmp, ignored);
            throw remesh::IoError("cannot write " + args.html_file);
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, args.html_file, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw remesh::IoError("cannot write " + args.html_file + ": " + ec.message());
    }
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
    options.energy.odd_face_offset = args.odd_offset;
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
    if (!args.html_file.empty())
        write_html(args, result, input.get(), report);
    return 0;
}

} // namespace

Command register_report(CLI::App& parent)
{
    auto args = std::make_shared<ReportArgs>();
    Command cmd;
    CLI::App* app = parent.add_subcommand(
        "report", "measure a result: Table 1 columns and element quality; with INPUT also distances and features");
    app->add_option("meshes", args->meshes, "RESULT, or INPUT RESULT (.obj .off .ply .stl .msh .vtk .inp)")->required()->expected(1, 2);
    app->add_option("--json", args->json_file, "write every number as JSON to this file ('-' for stdout, no table)");
    app->add_flag("--per-element", args->per_element, "include the per-face and per-vertex arrays in the JSON");
    app->add_option("--cells", args->cells_file, "write RESULT with the per-face metrics as cell data (.vtk .msh)");
    app->add_option("--html", args->html_file,
                    "write a self-contained HTML page: the numbers, histograms, pictures and a 3D view");
    app->add_option("--title", args->title, "heading of the --html page");
    app->add_option("--viewer", args->viewer_dir,
                    "folder of the npm package three@0.147 inlined for the 3D view (default: scripts/install-viewer's)");
    app->add_flag("--no-viewer", args->no_viewer, "leave the interactive 3D view out of the --html page");
    app->add_option("--samples", args->samples, "area-uniform samples per side for the distances");
    app->add_option("--feature-angle", args->feature_angle, "input edges with a dihedral angle above this (degrees) are sharp")
        ->check(CLI::Range(0.0, 179.999));
    app->add_option("--feature-tolerance", args->feature_tolerance,
                    "a sharp edge is kept within this distance of RESULT's edges, % of the input's diagonal")
        ->check(CLI::PositiveNumber);
    app->add_option("--w-tri", args->w_tri, "w_Delta of E(f): weight of triangles");
    app->add_option("--w-pent", args->w_pent, "w_PT of E(f): weight of pentagons");
    app->add_option("--w-t", args->w_t, "w_T of E(f): weight of a T-joint");
    app->add_option("--odd-offset", args->odd_offset,
                    "radians added to a triangle's or pentagon's angle deviation before its weight (as remesh's option)")
        ->check(CLI::Range(0.0, 10.0));
    app->add_option("--seed", args->seed, "seed of the distance sampling");
    app->add_option("--threads", args->threads, "worker threads (0 = all cores); the result does not depend on it")
        ->check(CLI::NonNegativeNumber);
    app->add_flag("--quiet", args->quiet, "print nothing but errors");
    cmd.app = app;
    cmd.run = [args] { return run_report(*args); };
    return cmd;
}

} // namespace quadmesh
