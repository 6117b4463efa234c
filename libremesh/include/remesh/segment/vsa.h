// Variational Shape Approximation with the L2,1 metric and tentative teleporting (paper Section 3; Cohen-Steiner et al. 2004).
#pragma once

#include "remesh/core/mesh.h"
#include "remesh/core/progress.h"

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace remesh {

struct VsaOptions {
    int regions = 0;               ///< S: target number of regions; 0 = choose from `tolerance`
    double tolerance = 0.0;        ///< stop inserting regions when the L2,1 energy / total area falls below this (used when regions == 0)
    int max_regions = 0;           ///< with a tolerance: stop inserting at this many regions even above it (noise never gets below); 0 = no cap
    int max_iterations = 200;      ///< Lloyd iterations cap (the loop stops earlier at convergence)
    int max_teleports = -1;        ///< tentative teleports to try; < 0 = as many as regions / 2, 0 = none
    int teleport_relax_steps = 5;  ///< Lloyd steps after a tentative teleport before it is judged
    std::uint64_t seed = 1;        ///< seed of the initial seeding
    bool split_non_disks = true;   ///< split regions that are not topological disks (with holes allowed)
    double hole_min_flatness = 0.5; ///< a region with holes is kept only if |sum_f area_f n_f| / area (its projected area over its proxy plane, the mean cosine of its normals' deviation) is at least this; a band around an axis has about 0 and is split
    double max_normal_deviation_deg = 180.0; ///< a region with a face normal further than this from its proxy is split like a
                                             ///< non-disk (with split_non_disks); 180 = never
    bool smooth_boundaries = true; ///< after relaxation, give every face that juts into a neighbour region (two of its three
                                   ///< neighbours there, one in its own) to that region: zigzag boundaries give spurious
                                   ///< anchors and corners (see VsaSegmenter::smooth_boundaries)
    double smooth_max_deviation_deg = 15.0; ///< ... unless the face's normal is further from the neighbour's proxy than from its
                                            ///< own by more than a deviation of this angle (a face across a sharp edge)
    int insert_relax_steps = 2;    ///< Lloyd steps after each round of seed insertion (not full convergence)
    int coarse_above = 400000;     ///< an input of more faces is segmented on a coarse level first (seed_from_clusters); 0 = never
    int coarse_clusters = 100000;  ///< about how many clusters of faces that coarse level has (at most one per 8 faces)
    int threads = 0;               ///< worker threads of the teleports (0 = those of the task arena); the result does not depend on it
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
    int faces_smoothed = 0;           ///< faces given to a neighbour region by smooth_boundaries
};

/// The steppable VSA: seeding, Lloyd steps, tentative teleports and the splitting of non-disk regions.
/// Deterministic for a given VsaOptions::seed. segment_vsa runs it to the end.
class VsaSegmenter {
public:
    /// Validates the options (InvalidInput as for segment_vsa) and precomputes the face data; no regions yet.
    VsaSegmenter(const TriMesh& mesh, const VsaOptions& options);
    ~VsaSegmenter();
    VsaSegmenter(VsaSegmenter&&) noexcept;
    VsaSegmenter& operator=(VsaSegmenter&&) noexcept;

    /// Incremental seeding: one region per connected component, then new seeds at the worst face of the
    /// worst regions with a few Lloyd steps per round, until S regions (or the tolerance) are reached.
    void seed();
    /// A large input (more than VsaOptions::coarse_above faces, each region at least 8 clusters): seeding, teleports
    /// and relaxation run on about coarse_clusters connected clusters of faces, whose energy is their faces', and
    /// their labels start Lloyd iterations on the faces, to convergence. Returns false (nothing done) otherwise.
    bool seed_from_clusters();
    /// One Lloyd iteration: refit proxies, pick the best face of every region as its seed, flood. Returns the energy.
    double lloyd_step();
    /// Lloyd iterations until the energy stops decreasing (at most `max_steps`); keeps the best labeling. Returns steps run.
    int relax(int max_steps);
    /// One tentative teleport (merge the cheapest adjacent pair, re-seed in the worst region, relax
    /// teleport_relax_steps); kept only if the energy is lower, else rolled back. Returns whether it was kept.
    bool try_teleport();
    /// `count` calls of try_teleport in a row, with the same result, reporting progress ("segmentation"). On a mesh
    /// of 25,000 faces or more and two or more threads (VsaOptions::threads), the try after each one runs beside it
    /// on a copy, as if that one fails (most do), and is kept when it did.
    void try_teleports(int count);
    /// Splits every region that is not a disk (possibly with holes) until none is left; returns the number of splits.
    int split_non_disks();
    /// Gives every face of a region that has one neighbour in its region and two in another to that other
    /// region (until none is left), unless its normal fits the other proxy worse by more than
    /// VsaOptions::smooth_max_deviation_deg; refits the proxies. Returns the number of faces moved.
    int smooth_boundaries();
    /// Takes an existing labeling (one region in [0, num_regions) per face, every region used) instead of
    /// seeding, and fits its proxies. Throws InvalidInput for a labeling that does not fit the mesh.
    void assign(const std::vector<int>& face_region, int num_regions);
    /// Splits each listed region in two (flooded from its best-fitting face and the face that fits its proxy
    /// worst), then every region that is no longer a disk (with split_non_disks). The other regions keep their
    /// index; the new ones are appended. Returns the number of splits. Throws InvalidInput for an unknown region.
    int split_regions(std::span<const int> regions);
    /// Cuts each listed region in two by the plane through its area centroid across its longest extent (the
    /// principal axis of its face centroids); every part left unconnected becomes a region of its own, then every
    /// region that is no longer a disk is split (split_non_disks). Unlike split_regions this halves a region
    /// whatever its normals: it is used on regions that no map to the plane embeds. Returns the regions added.
    int bisect_regions(std::span<const int> regions);

    const std::vector<int>& labels() const;
    int num_regions() const;
    double energy() const;
    const std::vector<Vec3>& proxy_normals() const;
    /// The current state as a Segmentation (with the counters of iterations, teleports and splits).
    Segmentation result() const;

private:
    class Impl;
    std::unique_ptr<Impl> impl_;
};

/// Segments `mesh` into regions (one connected set of faces each, every one a topological disk,
/// possibly with holes). Throws InvalidInput for regions <= 0 with no tolerance, or more regions than faces.
/// A mesh with more connected components than S gets one region per component; splitting non-disks
/// may add regions, so Segmentation::num_regions can exceed S.
Segmentation segment_vsa(const TriMesh& mesh, const VsaOptions& options = {});

/// `segmentation` with the listed regions split in two as VsaSegmenter::split_regions does; used on regions
/// too far from flat to be mapped to the plane. Indices of the other regions are kept.
Segmentation split_regions(const TriMesh& mesh, const Segmentation& segmentation, std::span<const int> regions,
                           VsaOptions options = {});

/// `segmentation` with the listed regions bisected as VsaSegmenter::bisect_regions does. Indices of the other
/// regions are kept.
Segmentation bisect_regions(const TriMesh& mesh, const Segmentation& segmentation, std::span<const int> regions,
                            VsaOptions options = {});

/// The L2,1 energy of a labeling (independent of how it was produced).
double l21_energy(const TriMesh& mesh, const std::vector<int>& face_region, int num_regions);

} // namespace remesh
