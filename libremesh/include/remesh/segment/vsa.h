// Variational Shape Approximation with the L2,1 metric and tentative teleporting (paper Section 3; Cohen-Steiner et al. 2004).
#pragma once

#include "remesh/core/mesh.h"
#include "remesh/core/progress.h"

#include <cstdint>
#include <vector>

namespace remesh {

struct VsaOptions {
    int regions = 0;               ///< S: target number of regions; 0 = choose from `tolerance`
    double tolerance = 0.0;        ///< stop inserting regions when the L2,1 energy / total area falls below this (used when regions == 0)
    int max_iterations = 200;      ///< Lloyd iterations cap (the loop stops earlier at convergence)
    int max_teleports = 0;         ///< tentative teleports to try; < 0 = as many as regions / 2
    int teleport_relax_steps = 5;  ///< Lloyd steps after a tentative teleport before it is judged
    std::uint64_t seed = 1;        ///< seed of the initial seeding
    bool split_non_disks = true;   ///< split regions that are not topological disks (with holes allowed)
    ProgressCallback progress;     ///< called with stage "segmentation"
};

struct Segmentation {
    std::vector<int> face_region;     ///< region index of every face of the input, in [0, num_regions)
    int num_regions = 0;
    std::vector<Vec3> proxy_normals;  ///< the L2,1 proxy (unit normal) of every region
    double energy = 0.0;              ///< total L2,1 energy sum_f area_f * |n_f - N_region|^2
    int iterations = 0;               ///< Lloyd iterations run
    int teleports_tried = 0;
    int teleports_kept = 0;
    int regions_split = 0;            ///< regions split because they were not disks
};

/// Segments `mesh` into regions (one connected set of faces each, every one a topological disk,
/// possibly with holes). Throws InvalidInput for regions <= 0 with no tolerance, or more regions than faces.
Segmentation segment_vsa(const TriMesh& mesh, const VsaOptions& options = {});

/// The L2,1 energy of a labeling (independent of how it was produced).
double l21_energy(const TriMesh& mesh, const std::vector<int>& face_region, int num_regions);

} // namespace remesh
