// The state of a VSA segmentation shared by its three parts: Lloyd iterations and seeding (vsa.cpp), tentative teleporting (vsa_teleport.cpp), splitting, smoothing and given labelings (vsa_split.cpp) (paper Section 3).
#pragma once

#include "bucket_queue.h"
#include "face_data.h"
#include "remesh/segment/topology.h"
#include "remesh/segment/vsa.h"

#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <utility>
#include <vector>

namespace remesh {

namespace segment_detail {

inline constexpr double kRelativeDecrease = 1e-6; ///< a Lloyd step must lower the energy by this fraction to count as progress
inline constexpr int kMaxSplitPasses = 16;
inline constexpr int kInsertDivisor = 4; ///< a seeding round adds one seed per region to the worst quarter of the regions
inline constexpr int kClustersPerRegion = 8; ///< the coarse level is used when every region can take this many clusters
inline constexpr int kFacesPerCluster = 8;   ///< a coarse level has clusters of this many faces or more
inline constexpr int kTeleportsAheadFrom = 25000; ///< faces from which the next teleport is tried beside the current one

struct QueueEntry {
    int face;
    int region;
};

/// What the flooding reads of a face, packed into half a cache line.
struct FloodFace {
    float normal[3];
    float area;
    std::array<int, 3> adjacent;
    float pending; ///< lowest cost at which the face is queued in the current flood; -1 once the flood labeled it
};

/// Areas are packed relative to the mean face area, rounded to a power of two: the flood only compares costs, an
/// absolute area of a mesh at 1e20 overflows a float (one at 1e-20 underflows), and a power of two keeps every
/// cost's mantissa, so the flood's order (and the segmentation) is that of the unscaled areas.
inline std::vector<FloodFace> pack_flood_faces(const FaceData& faces)
{
    std::vector<FloodFace> packed(faces.size());
    const double mean = faces.size() > 0 ? faces.total_area / faces.size() : 0.0;
    const double scale = mean > 0.0 && std::isfinite(mean) ? std::ldexp(1.0, -std::ilogb(mean)) : 1.0;
    for (int f = 0; f < faces.size(); ++f) {
        const Vec3& n = faces.normal[f];
        const std::array<int, 3> adjacent = faces.adjacent.empty() ? std::array<int, 3>{-1, -1, -1} : faces.adjacent[f];
        packed[f] = {{float(n.x()), float(n.y()), float(n.z())}, float(faces.area[f] * scale), adjacent, 0.0f};
    }
    return packed;
}

struct Snapshot {
    std::vector<int> labels;
    std::vector<Vec3> proxies;
    double energy = 0.0;
};

/// The paper's VSA up to its last relaxation (VsaSegmenter or its Impl on a coarse level): seeding, the tentative
/// teleports (VsaOptions::max_teleports, < 0: half the regions) and a global relaxation after them.
template <class Vsa> void seed_teleport_relax(Vsa& vsa, const VsaOptions& options)
{
    vsa.seed();
    const int teleports = options.max_teleports < 0 ? vsa.num_regions() / 2 : options.max_teleports;
    vsa.try_teleports(teleports);
    if (teleports > 0)
        vsa.relax(options.max_iterations); // the teleports relaxed locally; settle globally
}

} // namespace segment_detail

using segment_detail::FaceData;
using segment_detail::FloodFace;
using segment_detail::QueueEntry;
using segment_detail::Snapshot;
using segment_detail::kInsertDivisor;
using segment_detail::kMaxSplitPasses;
using segment_detail::kRelativeDecrease;

class VsaSegmenter::Impl {
public:
    Impl(const TriMesh& mesh, const VsaOptions& options);
    /// The coarse level of a large input: clusters of its faces (cluster_faces), with no mesh to split regions on.
    Impl(FaceData clusters, const VsaOptions& options);

    void seed();
    bool seed_from_clusters();
    double lloyd_step();
    int relax(int max_steps);
    bool try_teleport();
    /// VsaSegmenter::try_teleports.
    void try_teleports(int count);
    int split_non_disks();
    int smooth_boundaries();
    void assign(const std::vector<int>& face_region, int num_regions);
    int split_regions(std::span<const int> regions);
    int bisect_regions(std::span<const int> regions);

    const std::vector<int>& labels() const { return labels_; }
    int num_regions() const { return regions_; }
    double energy() const { return energy_; }
    const std::vector<Vec3>& proxies() const { return proxies_; }
    Segmentation result() const;

private:
    int target_regions() const { return std::max(options_.regions, faces_.num_components); }
    bool target_reached() const;
    void unlabel(int f)
    {
        labels_[f] = -1;
        flood_[f].pending = std::numeric_limits<float>::infinity();
    }
    double distortion(int f, int r) const { return faces_.area[f] * (faces_.normal[f] - proxies_[r]).squaredNorm(); }

    void fit_proxies();
    double compute_energy() const;
    std::vector<double> region_errors() const;
    std::vector<int> best_faces() const;
    int worst_face(int region, int excluded) const;
    void grow(const std::vector<std::pair<int, int>>& seeds);
    template <class Neighbours> void flood(const std::vector<std::pair<int, int>>& seeds, Neighbours neighbours);
    void flood_from_best_faces(std::vector<std::pair<int, int>> extra_seeds);
    void finish_step();
    void take_state_of(Impl& other);
    void take_copy_of(const Impl& other);
    void copy_counters_of(const Impl& other);
    void insert_round();
    std::pair<int, int> merge_candidate(int rank) const;
    struct ActiveSet {
        std::vector<char> regions; ///< flags over the region indices
        std::vector<int> faces;    ///< the faces of those regions (they keep to this set)
        double frozen_energy = 0.0; ///< energy of all other faces
    };
    std::vector<char> neighbourhood(const std::vector<int>& centres) const;
    ActiveSet make_active(std::vector<char> regions) const;
    void local_lloyd_step(const ActiveSet& active);
    void local_relax(const ActiveSet& active, int max_steps);
    Snapshot snapshot() const { return {labels_, proxies_, energy_}; }
    void restore(const Snapshot& s);
    bool acceptable(int region, const RegionTopology& topology, const std::vector<Vec3>& sums,
                    const std::vector<double>& areas) const;
    void split_region(int region, int best);
    void label_unreached_parts();
    void separate_disconnected_parts();

    const TriMesh* mesh_; ///< null on a coarse level
    VsaOptions options_;
    FaceData faces_;
    std::vector<FloodFace> flood_;
    std::vector<int> labels_;
    std::vector<Vec3> proxies_;
    int regions_ = 0;
    double energy_ = 0.0;
    bool converged_ = false;
    int iterations_ = 0, teleports_tried_ = 0, teleports_kept_ = 0, regions_split_ = 0, faces_smoothed_ = 0;
    int rejected_in_a_row_ = 0;
    segment_detail::BucketQueue<QueueEntry> queue_; // scratch of grow()
};

} // namespace remesh
