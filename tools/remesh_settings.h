// The settings of the method on the command line, shared by `quadmesh remesh` and `quadmesh batch`: one registration, one translation to RemeshOptions.
#pragma once

#include "input.h"

#include "remesh/compose/pipeline.h"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace quadmesh {

struct RemeshSettings {
    std::string delta = "5%";
    // The library's defaults, so that the help text and the library agree.
    static inline const remesh::RemeshOptions defaults{};
    int regions = defaults.regions, faces = 0, threads = defaults.threads, anneal = defaults.experimental.anneal_rounds;
    double w_tri = defaults.energy.w_tri, w_pent = defaults.energy.w_pent, w_t = defaults.energy.w_t,
           psi = defaults.psi_deg, odd_offset = defaults.energy.odd_face_offset,
           budget = defaults.selection_time_budget_s;
    double corner_window = defaults.experimental.corner_window_fraction, arc_fit = defaults.experimental.arc_fit_fraction;
    bool paper_spacing = defaults.experimental.paper_spacing, rough_boundaries = !defaults.vsa.smooth_boundaries;
    bool unpaired = !defaults.experimental.pair_irregular_faces, no_cross_pairing = !defaults.experimental.pair_across_regions;
    bool keep_defects = !defaults.experimental.reduce_defects, no_prefer_quads = !defaults.experimental.defect_prefer_quads;
    double defect_tolerance = defaults.experimental.defect_surface_tolerance;
    double refine_distance = defaults.experimental.max_distance_fraction;
    double region_tolerance = defaults.vsa.tolerance;
    int coarse_above = defaults.vsa.coarse_above;
    bool quads_only = defaults.quads_only;
    std::uint64_t seed = defaults.seed;
    RepairArgs repair;     ///< --strict, --fill-holes
    bool help_all = false; ///< never set: main turns --help-all into --help with the experiment switches listed

    /// Registers --regions, --delta, --faces, the weights, the repair options, --seed, --threads and the
    /// experiment switches (listed by --help-all) on `app`; returns them (--help-all aside) in that order.
    std::vector<CLI::Option*> add_to(CLI::App* app);

    /// The library's options for these settings (no progress callback, no segmentation). Throws InvalidInput
    /// for a malformed --delta or --fill-holes.
    remesh::RemeshOptions options() const;
};

/// The command-line arguments that give the options of `options` that were set on the parsed command line, as
/// they were spelled there (flags once per use), to hand them on to another quadmesh process.
std::vector<std::string> given_arguments(const std::vector<CLI::Option*>& options);

} // namespace quadmesh
