// VSA teleporting as the paper modifies it: a region is moved tentatively and kept only if the energy is lower after a few local relaxation steps (paper Section 3).
#include "vsa_impl.h"

#include "remesh/core/errors.h"

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace remesh {

// --- tentative teleporting ------------------------------------------------------------------------

// The adjacent region pair (kept, removed) of the `rank`-th smallest merge cost; (-1, -1) if none.
// With fitted proxies a region's energy is 2 (A - |sum a n|), so merging i and j costs 2 (|s_i| + |s_j| - |s_i + s_j|).
std::pair<int, int> VsaSegmenter::Impl::merge_candidate(int rank) const
{
    const auto sums = segment_detail::weighted_normal_sums(faces_, labels_, regions_);
    std::vector<std::pair<int, int>> pairs;
    for (int f = 0; f < faces_.size(); ++f)
        for (int g : faces_.neighbours(f))
            if (g >= 0 && labels_[f] < labels_[g])
                pairs.emplace_back(labels_[f], labels_[g]);
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    if (rank >= static_cast<int>(pairs.size()))
        return {-1, -1};
    auto cost = [&](const std::pair<int, int>& p) {
        return sums[p.first].norm() + sums[p.second].norm() - (sums[p.first] + sums[p.second]).norm();
    };
    std::stable_sort(pairs.begin(), pairs.end(), [&](const auto& a, const auto& b) { return cost(a) < cost(b); });
    return pairs[rank];
}

// The regions in `centres` and their neighbours, as flags over the region indices.
std::vector<char> VsaSegmenter::Impl::neighbourhood(const std::vector<int>& centres) const
{
    std::vector<char> active(regions_, 0);
    for (int r : centres)
        active[r] = 1;
    for (int f = 0; f < faces_.size(); ++f)
        for (int g : faces_.neighbours(f))
            if (g >= 0 && labels_[f] != labels_[g] && std::count(centres.begin(), centres.end(), labels_[f]))
                active[labels_[g]] = 1;
    return active;
}

// The faces of the active regions and the (fixed) energy of all the others.
VsaSegmenter::Impl::ActiveSet VsaSegmenter::Impl::make_active(std::vector<char> regions) const
{
    ActiveSet a;
    a.regions = std::move(regions);
    for (int f = 0; f < faces_.size(); ++f) {
        if (a.regions[labels_[f]])
            a.faces.push_back(f);
        else
            a.frozen_energy += distortion(f, labels_[f]);
    }
    return a;
}

// A Lloyd step on the faces of the active regions only: their proxies are refit, their faces re-flooded
// among themselves from their best faces; the other regions keep their faces and proxies.
void VsaSegmenter::Impl::local_lloyd_step(const ActiveSet& a)
{
    auto refit = [&] {
        std::vector<Vec3> sums(regions_, Vec3::Zero());
        for (int f : a.faces)
            sums[labels_[f]] += faces_.area[f] * faces_.normal[f];
        for (int r = 0; r < regions_; ++r)
            if (a.regions[r] && sums[r].norm() > 0.0)
                proxies_[r] = sums[r].normalized();
    };
    refit();
    std::vector<int> best(regions_, -1);
    std::vector<double> cost(regions_, 0.0);
    for (int f : a.faces) {
        const int r = labels_[f];
        const double d = distortion(f, r);
        if (best[r] < 0 || d < cost[r]) {
            best[r] = f;
            cost[r] = d;
        }
    }
    std::vector<std::pair<int, int>> seeds;
    for (int r = 0; r < regions_; ++r)
        if (best[r] >= 0)
            seeds.emplace_back(best[r], r);
    for (int f : a.faces)
        unlabel(f);
    grow(seeds);
    refit();
    energy_ = a.frozen_energy;
    for (int f : a.faces)
        energy_ += distortion(f, labels_[f]);
    ++iterations_;
}

// The paper's tentative teleport: merge the adjacent pair of least merge cost, put the freed region at
// the worst face of the worst region, relax locally teleport_relax_steps times; keep it only if the
// global energy went down (then relax on to a local minimum), otherwise roll back to the saved labeling.
bool VsaSegmenter::Impl::try_teleport()
{
    if (regions_ == 0)
        seed();
    const auto [kept, removed] = merge_candidate(rejected_in_a_row_);
    if (kept < 0)
        return false;
    const Snapshot before = snapshot();
    for (int& r : labels_)
        if (r == removed)
            r = kept;
    fit_proxies();
    const auto errors = region_errors();
    const auto best = best_faces();
    int worst = -1;
    for (int r = 0; r < regions_; ++r)
        if (r != removed && (worst < 0 || errors[r] > errors[worst]))
            worst = r;
    const int f = worst >= 0 ? worst_face(worst, best[worst]) : -1;
    if (f < 0) {
        restore(before);
        return false;
    }
    ++teleports_tried_;
    // Active: the merged region, the split one and their neighbours (the new region lies inside the latter).
    auto regions = neighbourhood({kept, worst});
    regions[removed] = 1;
    const ActiveSet active = make_active(std::move(regions));
    for (int g = 0; g < faces_.size(); ++g)
        if (labels_[g] == worst)
            unlabel(g);
    proxies_[removed] = faces_.normal[f];
    grow({{f, removed}, {best[worst], worst}});
    for (int k = 0; k < options_.teleport_relax_steps; ++k)
        local_lloyd_step(active);
    if (energy_ < before.energy * (1.0 - kRelativeDecrease)) {
        ++teleports_kept_;
        rejected_in_a_row_ = 0;
        local_relax(active, options_.max_iterations);
        return true;
    }
    restore(before);
    ++rejected_in_a_row_;
    return false;
}

// Local Lloyd steps until the energy stops decreasing; keeps the best state.
void VsaSegmenter::Impl::local_relax(const ActiveSet& active, int max_steps)
{
    Snapshot best = snapshot();
    for (int step = 0; step < max_steps; ++step) {
        local_lloyd_step(active);
        if (!(energy_ < best.energy * (1.0 - kRelativeDecrease)))
            break;
        best = snapshot();
    }
    if (energy_ > best.energy)
        restore(best);
    converged_ = false; // only locally: a global relax() may still improve
}

// The mutable state of a segmentation (what a teleport changes), from another of the same faces: taken (the other's
// is left in exchange) or copied.
void VsaSegmenter::Impl::take_state_of(Impl& other)
{
    std::swap(flood_, other.flood_);
    std::swap(labels_, other.labels_);
    std::swap(proxies_, other.proxies_);
    copy_counters_of(other);
}

void VsaSegmenter::Impl::take_copy_of(const Impl& other)
{
    flood_ = other.flood_;
    labels_ = other.labels_;
    proxies_ = other.proxies_;
    copy_counters_of(other);
}

void VsaSegmenter::Impl::copy_counters_of(const Impl& other)
{
    regions_ = other.regions_;
    energy_ = other.energy_;
    converged_ = other.converged_;
    iterations_ = other.iterations_;
    teleports_tried_ = other.teleports_tried_;
    teleports_kept_ = other.teleports_kept_;
    rejected_in_a_row_ = other.rejected_in_a_row_;
}

// A try that fails leaves the state as it was but for its counters (it is rolled back) and moves on to the next
// merge candidate; the try after it is therefore known before it ends, and runs on a copy meanwhile. A try that
// is kept, or fails before it counts (no face to re-seed), makes the copy's try stale: it is run again. On small
// meshes the copy and the hand-off cost more than they save (the fandisk's 13K faces: 1.09 of the time).
void VsaSegmenter::Impl::try_teleports(int count)
{
    const int threads = options_.threads > 0 ? options_.threads : tbb::this_task_arena::max_concurrency();
    std::optional<Impl> ahead;
    if (count > 1 && faces_.size() >= segment_detail::kTeleportsAheadFrom && threads > 1)
        ahead.emplace(*this);
    tbb::task_arena arena(2);
    for (int k = 0; k < count;) {
        bool ahead_valid = false;
        if (ahead && k + 1 < count) {
            ahead->take_copy_of(*this);
            const int rank = rejected_in_a_row_, tried = teleports_tried_, iterations = iterations_;
            // As after a failed try: the next merge candidate, one more try and its relaxation steps.
            ahead->rejected_in_a_row_ = rank + 1;
            ahead->teleports_tried_ = tried + 1;
            ahead->iterations_ = iterations + options_.teleport_relax_steps;
            bool kept = false;
            arena.execute([&] {
                tbb::task_group group;
                group.run([&] { ahead->try_teleport(); });
                kept = try_teleport();
                group.wait();
            });
            ahead_valid = !kept && rejected_in_a_row_ == rank + 1 && teleports_tried_ == tried + 1 &&
                          iterations_ == iterations + options_.teleport_relax_steps;
        } else {
            try_teleport();
        }
        ++k;
        if (ahead_valid) {
            take_state_of(*ahead);
            ++k;
        }
        report_progress(options_.progress, "segmentation", 0.5 + 0.45 * std::min(k, count) / count);
    }
}

} // namespace remesh
