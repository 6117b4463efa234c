// quadmesh remesh: the main job, a triangle mesh in and a conforming quad-dominant mesh out (paper Sections 3-7).
#include "cage_steps.h"
#include "commands.h"
#include "input.h"
#include "progress_bar.h"
#include "remesh_settings.h"

#include "remesh/compose/pipeline.h"
#include "remesh/core/errors.h"
#include "remesh/evaluation/report.h"
#include "remesh/evaluation/topology.h"
#include "remesh/io/io.h"

#include <nlohmann/json.hpp>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

namespace quadmesh {

namespace {

struct RemeshArgs {
    std::string input, output, segmentation_file, stats_file;
    bool refine_segmentation = false;
    RemeshSettings method;       ///< the options of the method (shared with quadmesh batch)
    bool quiet = false;
    int subdiv = 0;              ///< --subdiv K: write the level-K limit surface of the result instead of the result
    std::string cage_file;       ///< --cage FILE: with --subdiv, the control cage
    bool no_creases = false, fit = false;
    bool fem_elements = false;   ///< --fem-elements: .msh and .vtk get finite elements (triangles and quads)
};

/// Writes the result, or with --subdiv K its level-K limit surface (creases from the feature edges and the
/// input's sharp lines unless --no-creases, fitted to the input with --fit) and the cage to --cage.
void write_result(const remesh::PolygonMesh& mesh, const LoadedInput& in, const RemeshArgs& args, ProgressBar& bar)
{
    if (args.subdiv <= 0) {
        remesh::io::WriteOptions options;
        options.fem_elements = args.fem_elements;
        remesh::io::write_mesh(mesh, args.output, options);
        return;
    }
    CageSteps steps;
    steps.levels = args.subdiv;
    steps.limit = true;
    steps.creases = !args.no_creases;
    steps.fit = args.fit;
    steps.quiet = args.quiet;
    const remesh::PolygonMesh cage = prepare_cage(mesh, &in.polygons, args.input, steps, bar);
    if (!args.cage_file.empty())
        remesh::io::write_mesh(cage, args.cage_file);
    refine_and_write(cage, steps, args.output, bar);
}

std::vector<int> read_labels(const std::string& path)
{
    std::ifstream in(path);
    if (!in)
        throw remesh::IoError("cannot open the segmentation file " + path);
    std::vector<int> labels;
    std::string line;
    int line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        std::istringstream ls(line);
        int v;
        if (line.empty() || line[0] == '#')
            continue;
        if (!(ls >> v))
            throw remesh::IoError(path + ":" + std::to_string(line_no) + ": expected one integer region label per face");
        labels.push_back(v);
    }
    return labels;
}

double peak_memory_mb()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss / 1024.0;
}

/// The Table 1 columns of the result under the names of the first --stats files (scripts read them).
nlohmann::json legacy_table1_row(const remesh::eval::TopologyStats& t, int regions)
{
    return {{"regions", regions},
            {"output_faces", t.faces},
            {"output_vertices", t.vertices},
            {"regular_faces_pct", t.regular_faces_percent},
            {"regular_vertices_pct", t.regular_vertices_percent},
            {"max_face_valence", t.max_face_valence},
            {"max_vertex_valence", t.max_vertex_valence}};
}

/// The --stats file's parts beside the Table 1 row: the row as `report --json` counts it, stage times, memory,
/// repairs and what each step beyond the paper did.
void add_stats(nlohmann::json& row, const remesh::eval::TopologyStats& topology, const LoadedInput& in,
               const remesh::RemeshResult& res, const std::string& input, double total)
{
    const auto& t = res.times;
    // The row as `quadmesh report INPUT OUTPUT --json` prints it, counted by the evaluation module.
    remesh::eval::Table1Row table1 = remesh::eval::table1_row(topology);
    table1.input_faces = in.read_faces;
    table1.input_vertices = in.read_vertices;
    row["table1"] = nlohmann::json::parse(remesh::eval::to_json(table1));
    row["stages"] = {{"segmentation_s", t.segmentation_s}, {"constraints_s", t.constraints_s},
                     {"parametrization_s", t.parametrization_s}, {"candidates_s", t.candidates_s},
                     {"selection_s", t.selection_s}, {"compose_s", t.compose_s}};
    row["total_s"] = total;
    row["peak_memory_mb"] = peak_memory_mb();
    row["input"] = input;
    row["repairs"] = in.repairs;
    row["repair"] = repair_json(in.repair);
    row["components_remeshed_apart"] = res.components_remeshed_apart; // components too small for delta: own spacing
    row["components_kept_as_triangles"] = res.components_kept_as_triangles; // components no spacing could remesh
    row["folded_quads_split"] = res.folded_quads_split; // quads the lifting folded, split into two triangles
    row["faces_paired"] = res.faces_paired; // pairs of triangles / pentagons replaced by quads
    row["faces_split"] = res.faces_split;   // faces of 6 or 8 vertices split into quads
    row["faces_paired_across"] = res.faces_paired_across; // pairs of odd faces of two regions replaced by quads
    row["defect_merges"] = res.defect_merges;             // edges removed to lower the count of irregular elements
    row["defect_splits"] = res.defect_splits;             // diagonals added to lower it
    row["defect_rotations"] = res.defect_rotations;       // edges turned to another diagonal of their faces
    row["defect_shifts"] = res.defect_shifts;             // T-joints moved on and dissolved
    row["defect_dissolved"] = res.defect_dissolved;       // vertices of two edges dissolved
    row["regions_split_for_flatness"] = res.regions_split_for_flatness; // VSA regions too far from flat to map
    row["regions_bisected_for_stitch"] = res.regions_bisected_for_stitch; // regions whose meshes did not stitch
    row["regions_bisected_for_distance"] = res.regions_bisected_for_distance; // regions too far from the input
    row["large_faces_split"] = res.large_faces_split;                   // chords added to faces of too many sides
    row["faces_against_input"] = res.faces_against_input; // faces turned against their region's input normal
    if (res.quad_split.faces_split > 0) // --quads-only: the split of the mesh at twice the spacing
        row["quad_split"] = {{"faces_split", res.quad_split.faces_split}, {"odd_centres", res.quad_split.odd_centres},
                             {"dissolved", res.quad_split.dissolved}, {"moves", res.quad_split.moves},
                             {"non_convex_quads", res.quad_split.non_convex_quads}};
    // E(L) summed over the regions, after phase III and at the end (they differ with --anneal).
    double energy = 0.0, energy_phase3 = 0.0;
    int improved = 0;
    long long evaluated = 0;
    int refuted = 0;
    for (const auto& sel : res.selections) {
        energy += sel.energy;
        energy_phase3 += sel.stats.energy_phase3;
        improved += sel.stats.anneal_improvements;
        evaluated += sel.stats.moves_evaluated;
        refuted += sel.stats.moves_refuted;
    }
    row["selection"] = {{"energy", energy}, {"energy_phase3", energy_phase3}, {"anneal_improvements", improved},
                        {"moves_evaluated", evaluated}, {"moves_refuted", refuted}};
}

int run_remesh(const RemeshArgs& args)
{
    if (args.subdiv <= 0 && (!args.cage_file.empty() || args.fit || args.no_creases))
        throw remesh::InvalidInput("--cage, --fit and --no-creases need --subdiv K");
    LoadedInput in = load_input(args.input, args.method.repair.options());
    if (!args.quiet)
        for (const auto& r : in.repairs)
            std::cerr << "repaired: " << r << "\n";

    ProgressBar bar(!args.quiet);
    remesh::RemeshOptions opt = args.method.options();
    opt.progress = bar.callback();
    if (!args.segmentation_file.empty())
        opt.segmentation = read_labels(args.segmentation_file);
    opt.refine_segmentation = args.refine_segmentation;

    const auto t0 = std::chrono::steady_clock::now();
    remesh::RemeshResult res = remesh::remesh(in.mesh, opt);
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    bar.finish();

    write_result(res.mesh, in, args, bar);

    const remesh::eval::TopologyStats topology = remesh::eval::topology_stats(res.mesh);
    nlohmann::json row = legacy_table1_row(topology, res.segmentation.num_regions);
    row["time_s"] = total;
    row["delta"] = res.delta;
    row["runs"] = res.runs;
    if (!args.quiet)
        std::cout << "regions " << row["regions"] << ", output F/V " << row["output_faces"] << " / " << row["output_vertices"]
                  << ", regular F/V " << std::round(row["regular_faces_pct"].get<double>()) << "% / "
                  << std::round(row["regular_vertices_pct"].get<double>()) << "%, max valence F/V "
                  << row["max_face_valence"] << " / " << row["max_vertex_valence"] << ", " << total << " s\n";
    if (!args.quiet && res.faces_against_input > 0)
        std::cerr << "warning: " << res.faces_against_input
                  << (res.faces_against_input == 1 ? " face turns" : " faces turn")
                  << " against the input's normal (their region's map to the plane folded); a smaller"
                     " --delta or more --regions may avoid them\n";
    if (const int asked = args.method.faces, got = static_cast<int>(res.mesh.faces.size());
        !args.quiet && asked > 0 && std::abs(got - asked) > asked / 10)
        std::cerr << "warning: " << got << " faces where --faces asked for " << asked << " (not within 10% after "
                  << res.runs << " runs at delta " << 100.0 * res.delta << "%; small or thin components keep faces of their own)\n";
    if (!args.quiet && res.quad_split.non_convex_quads > 0)
        std::cerr << "warning: " << res.quad_split.non_convex_quads
                  << (res.quad_split.non_convex_quads == 1 ? " quad is" : " quads are")
                  << " not convex or nearly degenerate (scaled Jacobian <= 0.001)\n";
    if (!args.stats_file.empty()) {
        add_stats(row, topology, in, res, args.input, total);
        std::ofstream(args.stats_file) << row.dump(2) << "\n";
    }
    return 0;
}

} // namespace

Command register_remesh(CLI::App& parent)
{
    auto args = std::make_shared<RemeshArgs>();
    Command cmd;
    CLI::App* app = parent.add_subcommand("remesh", "Remesh a triangle mesh into a quad-dominant mesh");
    app->option_defaults()->always_capture_default(); // --help shows every default
    app->add_option("input", args->input, "input mesh (.obj .off .ply .stl .msh .vtk .inp)")->required();
    app->add_option("-o,--output", args->output,
                    "output mesh (.obj .off .ply .glb .gltf .msh .vtk, or .inp: Abaqus/CalculiX S4 and S3 shell elements "
                    "in ELSET=EALL, an ELSET per region, to *INCLUDE in a deck)")
        ->required();
    app->add_flag("--fem-elements", args->fem_elements,
                  ".msh and .vtk: write finite elements, triangles and quads only, each pentagon or larger face split "
                  "at its T-joint so that no element is a sliver (.inp always does)");
    args->method.add_to(app);
    CLI::Option* segmentation =
        app->add_option("--segmentation", args->segmentation_file, "use this segmentation (one region label per face and line)");
    app->add_flag("--refine-segmentation", args->refine_segmentation,
                  "with --segmentation: split and bisect its regions where they are too far from flat, do not stitch "
                  "or stray from the input, as the regions of VSA are (default: keep them as given)")
        ->needs(segmentation)
        ->group(experimental_group());
    app->add_option("--stats", args->stats_file, "write the Table 1 row and stage times as JSON");
    app->add_option("--subdiv", args->subdiv,
                    "K: write the level-K Catmull-Clark limit surface of the result (with limit normals) to OUTPUT "
                    "instead of the result; feature edges and the input's sharp lines become creases")
        ->check(CLI::Range(1, 10));
    app->add_option("--cage", args->cage_file, "with --subdiv: write the control cage (the result) here, with its feature edges");
    app->add_flag("--fit", args->fit, "with --subdiv: fit the cage so that its limit surface approximates INPUT");
    app->add_flag("--no-creases", args->no_creases, "with --subdiv: a smooth limit surface, no creases");
    app->add_flag("--quiet", args->quiet, "print nothing but errors");
    cmd.app = app;
    cmd.run = [args] { return run_remesh(*args); };
    return cmd;
}

} // namespace quadmesh
