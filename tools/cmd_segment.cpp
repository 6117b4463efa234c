// quadmesh segment: VSA segmentation of a triangle mesh, written with per-face region colors (paper Section 3).
#include "commands.h"
#include "input.h"
#include "param_svg.h"
#include "progress_bar.h"

#include "remesh/boundary/constraints.h"
#include "remesh/io/io.h"
#include "remesh/param/domain.h"
#include "remesh/segment/vsa.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

namespace quadmesh {

namespace {

struct SegmentArgs {
    std::string input, output, param_svg_dir, delta = "5%";
    int regions = 0, teleports = -1;
    double tolerance = 0.0;
    std::uint64_t seed = 1;
    bool quiet = false;
};

int run_segment(const SegmentArgs& args)
{
    LoadedInput in = load_input(args.input);
    if (!args.quiet)
        for (const auto& r : in.repairs)
            std::cerr << "repaired: " << r << "\n";
    ProgressBar bar(!args.quiet);
    remesh::VsaOptions options;
    options.regions = args.regions;
    options.tolerance = args.tolerance;
    options.max_teleports = args.teleports;
    options.seed = args.seed;
    options.progress = bar.callback();
    const auto start = std::chrono::steady_clock::now();
    const remesh::Segmentation s = remesh::segment_vsa(in.mesh, options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    bar.finish();

    remesh::PolygonMesh out = remesh::to_polygon_mesh(in.mesh);
    out.face_region = s.face_region;
    remesh::io::write_mesh(out, args.output);
    std::printf("regions %d (requested %d, %d split)  L2,1 energy %.6g  teleports kept %d of %d  iterations %d  time %.3f s\n",
                s.num_regions, args.regions, s.regions_split, s.energy, s.teleports_kept, s.teleports_tried, s.iterations,
                seconds);
    if (!args.param_svg_dir.empty()) {
        // Section 4 debug view: the segmentation graph, constraints and LSCM domains of every region.
        const remesh::SegmentationGraph graph = remesh::build_segmentation_graph(in.mesh, s.face_region, s.num_regions);
        remesh::ConstraintOptions copt;
        copt.delta = parse_fraction(args.delta, "--delta");
        const remesh::Constraints constraints = remesh::compute_constraints(in.mesh, graph, copt);
        const remesh::ParamResult param = remesh::parametrize_regions(in.mesh, s.face_region, graph, constraints);
        write_param_svgs(args.param_svg_dir, param);
        if (!args.quiet)
            std::printf("wrote %zu parameter-domain SVGs to %s\n", param.domains.size(), args.param_svg_dir.c_str());
    }
    return 0;
}

} // namespace

Command register_segment(CLI::App& parent)
{
    auto args = std::make_shared<SegmentArgs>();
    Command cmd;
    cmd.app = parent.add_subcommand("segment", "VSA segmentation (L2,1, tentative teleports); writes per-face region colors");
    cmd.app->add_option("input", args->input, "input triangle mesh (.obj .off .ply .stl .msh .vtk .inp)")->required();
    cmd.app->add_option("-o,--output", args->output, "output mesh with region colors (.ply .glb .gltf .obj .off ...)")->required();
    cmd.app->add_option("-r,--regions", args->regions, "S: number of regions (0: choose from --tolerance)");
    cmd.app->add_option("--tolerance", args->tolerance, "with --regions 0: stop when L2,1 energy / area is below this");
    cmd.app->add_option("--teleports", args->teleports, "tentative teleports to try (-1: regions / 2)");
    cmd.app->add_option("--seed", args->seed, "seed of the initial seeding");
    cmd.app->add_option("--param-svg", args->param_svg_dir, "write one SVG per region of its parameter domain to this folder");
    cmd.app->add_option("--delta", args->delta, "with --param-svg: constraint spacing, fraction (0.05) or percent (5%)");
    cmd.app->add_flag("-q,--quiet", args->quiet, "no progress bar");
    cmd.run = [args] { return run_segment(*args); };
    return cmd;
}

} // namespace quadmesh
