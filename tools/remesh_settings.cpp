// The settings of the method on the command line, shared by `quadmesh remesh` and `quadmesh batch`: one registration, one translation to RemeshOptions.
#include "remesh_settings.h"

#include "commands.h"

namespace quadmesh {

std::vector<CLI::Option*> RemeshSettings::add_to(CLI::App* app)
{
    std::vector<CLI::Option*> all;
    const auto keep = [&all](CLI::Option* o) {
        all.push_back(o);
        return o;
    };
    keep(app->add_option("--regions", regions, "S: number of regions (0 = chosen from the surface)"));
    keep(app->add_option("--delta", delta, "delta: boundary sample spacing, fraction (0.05) or percent (5%) of the bbox diagonal"));
    keep(app->add_option("--faces", faces, "ask for about this many output faces (chooses delta)"));
    keep(app->add_flag("--quads-only", quads_only,
                       "only quads: remesh at twice the spacing and split every face into quads at its centre and edge midpoints, on the input surface"));
    keep(app->add_option("--w-tri", w_tri, "w_Delta: weight of triangles"));
    keep(app->add_option("--w-pent", w_pent, "w_PT: weight of pentagons"));
    keep(app->add_option("--w-t", w_t, "w_T: weight of a T-joint"));
    for (CLI::Option* o : repair.add_to(app))
        keep(o);
    keep(app->add_option("--seed", seed, "random seed"));
    keep(app->add_option("--threads", threads, "worker threads (0 = all cores); the result does not depend on it"));
    app->add_flag("--help-all", help_all, "list the experiment switches too");
    // The experiment switches (what each step beyond the paper buys: docs/experiments.md): listed by --help-all.
    const char* experimental = experimental_group();
    keep(app->add_option("--odd-offset", odd_offset,
                         "radians added to a triangle's or pentagon's angle deviation before its weight (0 = the paper's measure as printed)"))
        ->check(CLI::Range(0.0, 10.0))->group(experimental);
    keep(app->add_option("--psi", psi, "psi: smallest boundary angle (degrees) that takes a curve"))->group(experimental);
    keep(app->add_option("--corner-window", corner_window,
                         "split region boundaries where they turn by over 60 degrees measured over this times delta (0 = three edges)"))
        ->check(CLI::NonNegativeNumber)->group(experimental);
    keep(app->add_option("--arc-fit", arc_fit,
                         "split region boundaries whose cubic misses them by more than this times delta (0 = never)"))
        ->check(CLI::NonNegativeNumber)->group(experimental);
    keep(app->add_flag("--no-boundary-smoothing", rough_boundaries,
                       "keep the segmentation's zigzag boundaries (no smoothing of faces that jut into a neighbour region)"))
        ->group(experimental);
    keep(app->add_flag("--paper-spacing", paper_spacing,
                       "sample every boundary arc at the spacing closest to delta, none inside arcs under 1.5 delta (default: one at least)"))
        ->group(experimental);
    keep(app->add_flag("--no-pairing", unpaired,
                       "keep the selection's triangles and pentagons (default: two neighbouring ones whose union splits into quads of less energy become those quads)"))
        ->group(experimental);
    keep(app->add_flag("--no-cross-pairing", no_cross_pairing,
                       "pair triangles and pentagons only within a region (default: also across region boundaries that are no sharp feature)"))
        ->group(experimental);
    keep(app->add_flag("--no-defect-reduction", keep_defects,
                       "no merges and diagonal splits after pairing (default: those that lower the count of faces and vertices of valence other than 4)"))
        ->group(experimental);
    keep(app->add_option("--defect-tolerance", defect_tolerance,
                         "every face the defect reduction makes stays within this times the sample spacing of the stitched mesh"))
        ->check(CLI::PositiveNumber)->group(experimental);
    keep(app->add_option("--refine-distance", refine_distance,
                         "bisect and remesh the regions where the output and the input stray farther than this times the sample spacing from one another (0 = never)"))
        ->check(CLI::NonNegativeNumber)->group(experimental);
    keep(app->add_option("--region-tolerance", region_tolerance,
                         "with --regions 0: the L2,1 energy per area at which the segmentation stops adding regions (0 = 0.05), kept between a quarter of the cap and the cap"))
        ->check(CLI::NonNegativeNumber)->group(experimental);
    keep(app->add_option("--coarse-above", coarse_above,
                         "segment an input of more faces on clusters of its faces first, then relax on the faces (0 = never)"))
        ->check(CLI::NonNegativeNumber)->group(experimental);
    keep(app->add_flag("--no-prefer-quads", no_prefer_quads,
                       "defect reduction: no move that trades two triangles or pentagons for two irregular vertices (default: such a move is made, quads count first at an equal defect count)"))
        ->group(experimental);
    keep(app->add_option("--anneal", anneal,
                         "rounds of an annealing search after the paper's phase III (kick, descend, keep the best; 0 = off)"))
        ->check(CLI::NonNegativeNumber)->group(experimental);
    keep(app->add_option("--selection-budget", budget, "time budget of the curve selection per region, seconds"))
        ->group(experimental);
    // The earlier spellings of three switches, kept for scripts, never listed.
    keep(app->add_flag("--rough-boundaries", rough_boundaries))->group("");
    keep(app->add_flag("--unpaired", unpaired))->group("");
    keep(app->add_flag("--keep-defects", keep_defects))->group("");
    return all;
}

remesh::RemeshOptions RemeshSettings::options() const
{
    remesh::RemeshOptions opt;
    opt.regions = regions;
    opt.delta = parse_fraction(delta, "--delta");
    opt.target_faces = faces; // 0: delta as given
    opt.quads_only = quads_only;
    opt.energy.w_tri = w_tri;
    opt.energy.w_pent = w_pent;
    opt.energy.w_t = w_t;
    opt.energy.odd_face_offset = odd_offset;
    opt.psi_deg = psi;
    opt.experimental.corner_window_fraction = corner_window;
    opt.experimental.arc_fit_fraction = arc_fit;
    opt.experimental.paper_spacing = paper_spacing;
    opt.experimental.pair_irregular_faces = !unpaired;
    opt.experimental.pair_across_regions = !no_cross_pairing;
    opt.experimental.reduce_defects = !keep_defects;
    opt.experimental.defect_prefer_quads = !no_prefer_quads;
    opt.experimental.defect_surface_tolerance = defect_tolerance;
    opt.experimental.max_distance_fraction = refine_distance;
    opt.vsa.tolerance = region_tolerance;
    opt.vsa.coarse_above = coarse_above;
    opt.experimental.anneal_rounds = anneal;
    opt.vsa.smooth_boundaries = !rough_boundaries;
    opt.seed = seed;
    opt.threads = threads;
    opt.selection_time_budget_s = budget;
    opt.repair = repair.options();
    return opt;
}

std::vector<std::string> given_arguments(const std::vector<CLI::Option*>& options)
{
    std::vector<std::string> args;
    for (const CLI::Option* o : options) {
        if (o->count() == 0)
            continue;
        const std::string name = "--" + o->get_lnames().front();
        if (o->get_expected_min() == 0) { // a flag
            for (std::size_t i = 0; i < o->count(); ++i)
                args.push_back(name);
            continue;
        }
        for (const std::string& value : o->results()) {
            args.push_back(name);
            args.push_back(value);
        }
    }
    return args;
}

} // namespace quadmesh
