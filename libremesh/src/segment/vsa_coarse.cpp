// The coarse level of a large input's VSA: faces grouped into clusters whose L2,1 energy is exact, segmented as the paper segments faces, their labels then relaxed on the faces (beyond the paper, Section 3).
#include "vsa_impl.h"

#include <algorithm>
#include <cmath>

namespace remesh {

namespace segment_detail {

namespace {

/// A face joins a cluster when its normal is within about 26 degrees of the cluster's mean normal: clusters do not
/// straddle sharp edges, which the regions' boundaries must be free to follow (on the fandisk, clusters grown without
/// this bound left the relaxed faces at twice the one-level energy).
constexpr double kClusterCosine = 0.9;

/// Grows the clusters breadth first, each one from the first face not yet in one, while it has fewer than `size`
/// faces; returns the faces cluster by cluster (`start` gets each one's first index).
std::vector<int> grow_clusters(const FaceData& faces, int size, std::vector<int>& cluster_of, std::vector<int>& start)
{
    const int n = faces.size();
    cluster_of.assign(n, -1);
    std::vector<int> order;
    order.reserve(n);
    start.assign(1, 0);
    for (int seed = 0; seed < n; ++seed) {
        if (cluster_of[seed] >= 0)
            continue;
        const int c = static_cast<int>(start.size()) - 1;
        const std::size_t first = order.size();
        const auto full = [&] { return order.size() - first >= static_cast<std::size_t>(size); };
        Vec3 moment = faces.area[seed] * faces.normal[seed];
        cluster_of[seed] = c;
        order.push_back(seed);
        for (std::size_t i = first; i < order.size() && !full(); ++i)
            for (int g : faces.adjacent[order[i]])
                if (g >= 0 && cluster_of[g] < 0 && !full() && faces.normal[g].dot(moment.normalized()) >= kClusterCosine) {
                    moment += faces.area[g] * faces.normal[g];
                    cluster_of[g] = c;
                    order.push_back(g);
                }
        start.push_back(static_cast<int>(order.size()));
    }
    return order;
}

} // namespace

FaceClusters cluster_faces(const FaceData& faces, int size)
{
    FaceClusters out;
    std::vector<int> start;
    const std::vector<int> order = grow_clusters(faces, std::max(size, 1), out.cluster_of, start);
    const int count = static_cast<int>(start.size()) - 1;
    FaceData& c = out.clusters;
    c.normal.resize(count);
    c.area.resize(count);
    c.centroid.resize(count);
    c.component.resize(count);
    c.num_components = faces.num_components;
    c.total_area = faces.total_area;
    c.neighbour_start.assign(1, 0);
    std::vector<int> stamp(count, -1); // the cluster whose neighbours are being listed, per neighbour
    for (int k = 0; k < count; ++k) {
        double area = 0.0;
        Vec3 moment = Vec3::Zero(), centre = Vec3::Zero();
        for (int i = start[k]; i < start[k + 1]; ++i) {
            const int f = order[i];
            area += faces.area[f];
            moment += faces.area[f] * faces.normal[f];
            centre += faces.area[f] * faces.centroid[f];
            for (int g : faces.adjacent[f])
                if (g >= 0 && out.cluster_of[g] != k && stamp[out.cluster_of[g]] != k) {
                    stamp[out.cluster_of[g]] = k;
                    c.neighbour_list.push_back(out.cluster_of[g]);
                }
        }
        c.neighbour_start.push_back(static_cast<int>(c.neighbour_list.size()));
        const double projected = moment.norm();
        c.area[k] = projected;
        c.normal[k] = projected > 0.0 ? Vec3(moment / projected) : Vec3::Zero();
        c.centroid[k] = area > 0.0 ? Vec3(centre / area) : faces.centroid[order[start[k]]];
        c.component[k] = faces.component[order[start[k]]];
        c.energy_floor += 2.0 * std::max(0.0, area - projected);
    }
    return out;
}

} // namespace segment_detail

bool VsaSegmenter::Impl::seed_from_clusters()
{
    const int clusters = std::min(options_.coarse_clusters, faces_.size() / segment_detail::kFacesPerCluster);
    if (options_.coarse_above <= 0 || faces_.size() <= options_.coarse_above || clusters < 1)
        return false;
    const int size = (faces_.size() + clusters - 1) / clusters;
    segment_detail::FaceClusters level = segment_detail::cluster_faces(faces_, size);
    if (std::max(options_.regions, options_.max_regions) > level.clusters.size() / segment_detail::kClustersPerRegion)
        return false; // regions of a few clusters each: the coarse level would decide their shapes
    VsaOptions coarse = options_;
    coarse.coarse_above = 0;
    Impl vsa(std::move(level.clusters), coarse);
    segment_detail::seed_teleport_relax(vsa, coarse);
    labels_.resize(faces_.size());
    for (int f = 0; f < faces_.size(); ++f)
        labels_[f] = vsa.labels_[level.cluster_of[f]];
    proxies_ = vsa.proxies_;
    regions_ = vsa.regions_;
    iterations_ = vsa.iterations_;
    teleports_tried_ = vsa.teleports_tried_;
    teleports_kept_ = vsa.teleports_kept_;
    fit_proxies();
    energy_ = compute_energy();
    relax(options_.max_iterations);
    return true;
}

} // namespace remesh
