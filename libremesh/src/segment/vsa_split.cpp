// Reshaping VSA regions after relaxation: splitting regions that are not topological disks (closed, with a handle, or in pieces) or too far from flat, smoothing zigzag boundaries, taking a given labeling (paper Section 3).
#include "vsa_impl.h"

#include "remesh/core/errors.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace remesh {

// --- splitting regions that are not disks ---------------------------------------------------------

// A region is kept if it is a disk; with holes only if it is nearly a height field over its proxy plane:
// its projected area |sum a n| must be at least hole_min_flatness times its area. A flat face with holes
// (projected area = area) is kept, an annulus wrapping around a cylinder (projected area about 0) is cut,
// and so is every closed region and every region with a handle.
bool VsaSegmenter::Impl::acceptable(int region, const RegionTopology& topology, const std::vector<Vec3>& sums,
                                    const std::vector<double>& areas) const
{
    if (!topology.is_disk_with_holes())
        return false;
    return topology.boundary_loops == 1 || sums[region].norm() >= options_.hole_min_flatness * areas[region];
}

// Splits a region by flooding it from two seeds: its best-fitting face and its worst one (the farthest
// face from the first where all distortions are equal), each with its own normal as proxy.
void VsaSegmenter::Impl::split_region(int region, int best)
{
    int other = worst_face(region, best);
    if (other < 0)
        return;
    for (int f = 0; f < faces_.size(); ++f)
        if (labels_[f] == region)
            unlabel(f);
    proxies_[region] = faces_.normal[best];
    proxies_.push_back(faces_.normal[other]);
    ++regions_; // before flooding: grow() reads the proxy of every region, the new one included
    grow({{best, region}, {other, regions_ - 1}});
    ++regions_split_;
    label_unreached_parts();
}

// The faces a flood left unlabelled (parts of a region not connected to its seeds) become regions of their
// own, one per part, each with the normal of its first face as proxy.
void VsaSegmenter::Impl::label_unreached_parts()
{
    std::vector<int> stack;
    for (int f = 0; f < faces_.size(); ++f) {
        if (labels_[f] >= 0)
            continue;
        const int r = regions_++;
        proxies_.push_back(faces_.normal[f]);
        labels_[f] = r;
        stack.assign(1, f);
        while (!stack.empty()) {
            const int g = stack.back();
            stack.pop_back();
            for (int h : faces_.adjacent[g])
                if (h >= 0 && labels_[h] < 0) {
                    labels_[h] = r;
                    stack.push_back(h);
                }
        }
    }
}

int VsaSegmenter::Impl::split_non_disks()
{
    if (regions_ == 0)
        seed();
    const int before = regions_split_;
    for (int pass = 0; pass < kMaxSplitPasses; ++pass) {
        const auto topology = region_topology(*mesh_, labels_, regions_);
        const auto sums = segment_detail::weighted_normal_sums(faces_, labels_, regions_);
        std::vector<double> areas(regions_, 0.0);
        for (int f = 0; f < faces_.size(); ++f)
            areas[labels_[f]] += faces_.area[f];
        const auto best = best_faces();
        // The cosine of the largest deviation of a face normal from its region's proxy.
        std::vector<double> min_cos(regions_, 1.0);
        if (options_.max_normal_deviation_deg < 180.0)
            for (int f = 0; f < faces_.size(); ++f)
                min_cos[labels_[f]] = std::min(min_cos[labels_[f]], faces_.normal[f].dot(proxies_[labels_[f]]));
        const double cos_limit = std::cos(options_.max_normal_deviation_deg * std::numbers::pi / 180.0);
        std::vector<int> bad;
        for (int r = 0; r < regions_; ++r)
            if (!acceptable(r, topology[r], sums, areas) || min_cos[r] < cos_limit)
                bad.push_back(r);
        if (bad.empty())
            break;
        for (int r : bad)
            split_region(r, best[r]);
        fit_proxies();
        energy_ = compute_energy();
    }
    return regions_split_ - before;
}

// A face of region a whose three neighbours are one of a and two of b is a tooth of a into b (flooding
// leaves such zigzags on smooth parts, where the two proxies fit about equally well). Giving it to b shortens
// the boundary by one edge, so the passes end; a stays connected (the face hangs on a by one edge). A face that
// fits b's proxy much worse than a's (across a sharp feature) stays.
int VsaSegmenter::Impl::smooth_boundaries()
{
    if (regions_ == 0)
        seed();
    const double deviation = 2.0 * std::sin(0.5 * options_.smooth_max_deviation_deg * std::numbers::pi / 180.0);
    const double slack = deviation * deviation; // |n - N|^2 of a normal that far from a proxy
    std::vector<int> size(regions_, 0);
    for (int r : labels_)
        ++size[r];
    int moved = 0;
    for (bool changed = true; changed;) {
        changed = false;
        for (int f = 0; f < faces_.size(); ++f) {
            const int a = labels_[f];
            // The labels across the three edges (-1 on the mesh boundary): one a, and twice the same b.
            int same = 0, other[3] = {-1, -1, -1}, k = 0;
            for (int g : faces_.adjacent[f]) {
                const int l = g >= 0 ? labels_[g] : -1;
                if (l == a)
                    ++same;
                else
                    other[k++] = l;
            }
            const int b = other[0];
            if (same != 1 || size[a] < 2 || b < 0 || other[1] != b)
                continue;
            const Vec3& n = faces_.normal[f];
            if ((n - proxies_[b]).squaredNorm() > (n - proxies_[a]).squaredNorm() + slack)
                continue;
            labels_[f] = b;
            --size[a];
            ++size[b];
            ++moved;
            changed = true;
        }
    }
    faces_smoothed_ += moved;
    if (moved > 0) {
        fit_proxies();
        energy_ = compute_energy();
    }
    return moved;
}

void VsaSegmenter::Impl::assign(const std::vector<int>& face_region, int num_regions)
{
    if (face_region.size() != static_cast<std::size_t>(faces_.size()))
        throw InvalidInput("VsaSegmenter::assign: " + std::to_string(face_region.size()) + " labels for a mesh of " +
                           std::to_string(faces_.size()) + " faces");
    std::vector<char> used(std::max(num_regions, 0), 0);
    for (int r : face_region) {
        if (r < 0 || r >= num_regions)
            throw InvalidInput("VsaSegmenter::assign: region label " + std::to_string(r) + " outside [0, " +
                               std::to_string(num_regions) + ")");
        used[r] = 1;
    }
    if (std::find(used.begin(), used.end(), 0) != used.end())
        throw InvalidInput("VsaSegmenter::assign: a region of the " + std::to_string(num_regions) + " has no face");
    labels_ = face_region;
    regions_ = num_regions;
    proxies_.assign(regions_, Vec3::UnitZ());
    fit_proxies();
    energy_ = compute_energy();
}

int VsaSegmenter::Impl::split_regions(std::span<const int> regions)
{
    if (regions_ == 0)
        seed();
    std::vector<char> chosen(regions_, 0);
    for (int r : regions) {
        if (r < 0 || r >= regions_)
            throw InvalidInput("VsaSegmenter::split_regions: no region " + std::to_string(r) + " among " +
                               std::to_string(regions_));
        chosen[r] = 1;
    }
    const int before = regions_split_;
    const auto best = best_faces();
    for (int r = 0; r < static_cast<int>(chosen.size()); ++r)
        if (chosen[r])
            split_region(r, best[r]);
    fit_proxies();
    energy_ = compute_energy();
    if (options_.split_non_disks)
        split_non_disks();
    return regions_split_ - before;
}

// Every part of a region not connected through edges to the region's first face becomes a region of its own.
void VsaSegmenter::Impl::separate_disconnected_parts()
{
    std::vector<char> seen(regions_, 0), reached(faces_.size(), 0);
    std::vector<int> stack;
    for (int f = 0; f < faces_.size(); ++f) {
        const int r = labels_[f];
        if (seen[r])
            continue;
        seen[r] = 1;
        reached[f] = 1;
        stack.assign(1, f);
        while (!stack.empty()) {
            const int g = stack.back();
            stack.pop_back();
            for (int h : faces_.adjacent[g])
                if (h >= 0 && !reached[h] && labels_[h] == r) {
                    reached[h] = 1;
                    stack.push_back(h);
                }
        }
    }
    for (int f = 0; f < faces_.size(); ++f)
        if (!reached[f])
            unlabel(f);
    label_unreached_parts();
}

int VsaSegmenter::Impl::bisect_regions(std::span<const int> regions)
{
    if (regions_ == 0)
        seed();
    const int before = regions_;
    std::vector<int> slot(regions_, -1); // index into members of each listed region
    std::vector<std::vector<int>> members;
    for (int r : regions) {
        if (r < 0 || r >= before)
            throw InvalidInput("VsaSegmenter::bisect_regions: no region " + std::to_string(r) + " among " +
                               std::to_string(before));
        if (slot[r] < 0) {
            slot[r] = static_cast<int>(members.size());
            members.emplace_back();
        }
    }
    for (int f = 0; f < faces_.size(); ++f)
        if (slot[labels_[f]] >= 0)
            members[slot[labels_[f]]].push_back(f);
    for (const std::vector<int>& faces : members) {
        double area = 0.0;
        Vec3 centre = Vec3::Zero();
        for (int f : faces) {
            area += faces_.area[f];
            centre += faces_.area[f] * faces_.centroid[f];
        }
        if (!(area > 0.0))
            continue;
        centre /= area;
        Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
        for (int f : faces) {
            const Vec3 d = faces_.centroid[f] - centre;
            scatter += faces_.area[f] * d * d.transpose();
        }
        const Vec3 axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(2);
        // Both sides keep a face (rounding can put every centroid of a sliver region on one side of its centre).
        std::vector<char> side(faces.size());
        for (std::size_t i = 0; i < faces.size(); ++i)
            side[i] = (faces_.centroid[faces[i]] - centre).dot(axis) > 0.0;
        const auto across = std::count(side.begin(), side.end(), 1);
        if (across == 0 || across == static_cast<std::ptrdiff_t>(faces.size()))
            continue;
        const int r = labels_[faces.front()], added = regions_;
        for (std::size_t i = 0; i < faces.size(); ++i)
            if (side[i])
                labels_[faces[i]] = added;
        proxies_.push_back(proxies_[r]);
        ++regions_;
        ++regions_split_;
    }
    separate_disconnected_parts();
    fit_proxies();
    energy_ = compute_energy();
    if (options_.split_non_disks)
        split_non_disks();
    return regions_ - before;
}

namespace {

template <typename Reshape>
Segmentation reshaped(const TriMesh& mesh, const Segmentation& segmentation, VsaOptions options, const Reshape& reshape)
{
    options.regions = std::max(1, std::min(segmentation.num_regions, static_cast<int>(mesh.n_faces())));
    VsaSegmenter vsa(mesh, options);
    vsa.assign(segmentation.face_region, segmentation.num_regions);
    reshape(vsa);
    Segmentation s = vsa.result();
    s.iterations = segmentation.iterations;
    s.teleports_tried = segmentation.teleports_tried;
    s.teleports_kept = segmentation.teleports_kept;
    s.regions_split += segmentation.regions_split;
    s.faces_smoothed += segmentation.faces_smoothed;
    return s;
}

} // namespace

Segmentation split_regions(const TriMesh& mesh, const Segmentation& segmentation, std::span<const int> regions,
                           VsaOptions options)
{
    return reshaped(mesh, segmentation, std::move(options), [&](VsaSegmenter& vsa) { vsa.split_regions(regions); });
}

Segmentation bisect_regions(const TriMesh& mesh, const Segmentation& segmentation, std::span<const int> regions,
                            VsaOptions options)
{
    return reshaped(mesh, segmentation, std::move(options), [&](VsaSegmenter& vsa) { vsa.bisect_regions(regions); });
}

} // namespace remesh
