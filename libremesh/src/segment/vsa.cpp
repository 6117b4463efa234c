// Variational Shape Approximation with the L2,1 metric: proxies, flooding, Lloyd iterations and incremental seeding (paper Section 3).
#include "vsa_impl.h"

#include "remesh/core/errors.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <random>

namespace remesh {

namespace {

void check_options(const TriMesh& mesh, const VsaOptions& options)
{
    if (mesh.n_faces() == 0)
        throw InvalidInput("segment_vsa: the mesh has no faces");
    if (options.regions <= 0 && !(options.tolerance > 0.0))
        throw InvalidInput("segment_vsa: need a region count S > 0 or a positive error tolerance (got S = " +
                           std::to_string(options.regions) + ")");
    if (options.regions > static_cast<int>(mesh.n_faces()))
        throw InvalidInput("segment_vsa: " + std::to_string(options.regions) + " regions requested for a mesh of " +
                           std::to_string(mesh.n_faces()) + " faces");
    if (!(options.smooth_max_deviation_deg >= 0.0))
        throw InvalidInput("segment_vsa: smooth_max_deviation_deg must not be negative");
    if (options.max_iterations < 1 || options.teleport_relax_steps < 1 || options.insert_relax_steps < 0)
        throw InvalidInput("segment_vsa: max_iterations and teleport_relax_steps must be >= 1, insert_relax_steps >= 0");
}

} // namespace

VsaSegmenter::Impl::Impl(const TriMesh& mesh, const VsaOptions& options)
    : mesh_(&mesh), options_(options), faces_(segment_detail::compute_face_data(mesh)), flood_(pack_flood_faces(faces_))
{
    check_options(mesh, options);
}

VsaSegmenter::Impl::Impl(FaceData clusters, const VsaOptions& options)
    : mesh_(nullptr), options_(options), faces_(std::move(clusters)), flood_(pack_flood_faces(faces_))
{
}

// --- proxies and energies -------------------------------------------------------------------------

void VsaSegmenter::Impl::fit_proxies()
{
    const auto sums = segment_detail::weighted_normal_sums(faces_, labels_, regions_);
    for (int r = 0; r < regions_; ++r) {
        const double len = sums[r].norm();
        if (len > 0.0 && std::isfinite(len))
            proxies_[r] = sums[r] / len; // an empty or zero-sum region keeps its previous proxy
    }
}

double VsaSegmenter::Impl::compute_energy() const
{
    double e = 0.0;
    for (int f = 0; f < faces_.size(); ++f)
        e += distortion(f, labels_[f]);
    return e;
}

std::vector<double> VsaSegmenter::Impl::region_errors() const
{
    std::vector<double> errors(regions_, 0.0);
    for (int f = 0; f < faces_.size(); ++f)
        errors[labels_[f]] += distortion(f, labels_[f]);
    return errors;
}

bool VsaSegmenter::Impl::target_reached() const
{
    if (options_.regions > 0)
        return regions_ >= target_regions();
    return energy_ + faces_.energy_floor <= options_.tolerance * faces_.total_area || regions_ >= faces_.size() ||
           (options_.max_regions > 0 && regions_ >= std::max(options_.max_regions, faces_.num_components));
}

// --- flooding -------------------------------------------------------------------------------------

// The face of least distortion of every region (-1 for an empty region).
std::vector<int> VsaSegmenter::Impl::best_faces() const
{
    std::vector<int> best(regions_, -1);
    std::vector<double> cost(regions_, 0.0);
    for (int f = 0; f < faces_.size(); ++f) {
        const int r = labels_[f];
        const double d = distortion(f, r);
        if (best[r] < 0 || d < cost[r]) {
            best[r] = f;
            cost[r] = d;
        }
    }
    return best;
}

// The face of largest distortion in a region other than `excluded` (ties: farthest from it); -1 if none.
int VsaSegmenter::Impl::worst_face(int region, int excluded) const
{
    int worst = -1;
    double worst_cost = -1.0, worst_dist = -1.0;
    const Vec3 origin = excluded >= 0 ? faces_.centroid[excluded] : Vec3::Zero();
    for (int f = 0; f < faces_.size(); ++f) {
        if (labels_[f] != region || f == excluded)
            continue;
        const double d = distortion(f, region);
        const double dist = (faces_.centroid[f] - origin).squaredNorm();
        if (d > worst_cost || (d == worst_cost && dist > worst_dist)) {
            worst = f;
            worst_cost = d;
            worst_dist = dist;
        }
    }
    return worst;
}

// Priority-queue flooding: faces labeled -1 (by unlabel) are distributed among the seeds (face, region);
// every region grows from its seed through edges, so each stays connected. Other labels are left alone.
void VsaSegmenter::Impl::grow(const std::vector<std::pair<int, int>>& seeds)
{
    if (faces_.neighbour_start.empty())
        flood(seeds, [this](int f) -> const std::array<int, 3>& { return flood_[f].adjacent; });
    else
        flood(seeds, [this](int f) { return faces_.neighbours(f); });
}

template <class Neighbours>
void VsaSegmenter::Impl::flood(const std::vector<std::pair<int, int>>& seeds, Neighbours neighbours)
{
    std::vector<std::array<float, 3>> proxy(regions_);
    for (int r = 0; r < regions_; ++r)
        proxy[r] = {float(proxies_[r].x()), float(proxies_[r].y()), float(proxies_[r].z())};
    // area * |n - N|^2 = area * (2 - 2 n.N) for unit normals; a face is queued again only at a lower cost
    // than its best queued one (a higher entry would be stale when popped).
    // A face labeled here is marked pending -1, below every cost, so its label need not be read again; a face
    // labeled elsewhere may be queued, and is skipped when popped.
    auto push_neighbours = [&](int f, int r) {
        const auto& n = proxy[r];
        for (int g : neighbours(f)) {
            if (g < 0)
                continue;
            FloodFace& face = flood_[g];
            const float dot = face.normal[0] * n[0] + face.normal[1] * n[1] + face.normal[2] * n[2];
            float cost = face.area * std::max(0.0f, 2.0f - 2.0f * dot);
            if (!(cost <= std::numeric_limits<float>::max())) // infinite or NaN: queued last, but every face is reached
                cost = std::numeric_limits<float>::max();
            if (cost < face.pending) {
                face.pending = cost;
                queue_.push(cost, {g, r});
            }
        }
    };
    for (const auto& [f, r] : seeds) {
        labels_[f] = r;
        flood_[f].pending = -1.0f;
    }
    for (const auto& [f, r] : seeds)
        push_neighbours(f, r);
    while (!queue_.empty()) {
        const QueueEntry top = queue_.pop();
        if (labels_[top.face] >= 0)
            continue;
        labels_[top.face] = top.region;
        flood_[top.face].pending = -1.0f;
        push_neighbours(top.face, top.region);
    }
}

// Re-floods the whole mesh from the best face of every non-empty region plus `extra_seeds`.
void VsaSegmenter::Impl::flood_from_best_faces(std::vector<std::pair<int, int>> extra_seeds)
{
    const auto best = best_faces();
    for (int r = 0; r < static_cast<int>(best.size()); ++r)
        if (best[r] >= 0)
            extra_seeds.emplace_back(best[r], r);
    for (int f = 0; f < faces_.size(); ++f)
        unlabel(f);
    grow(extra_seeds);
}

void VsaSegmenter::Impl::finish_step()
{
    fit_proxies();
    energy_ = compute_energy();
    ++iterations_;
}

double VsaSegmenter::Impl::lloyd_step()
{
    if (regions_ == 0)
        seed();
    fit_proxies();
    flood_from_best_faces({});
    finish_step();
    converged_ = false;
    return energy_;
}

int VsaSegmenter::Impl::relax(int max_steps)
{
    Snapshot best = snapshot();
    int steps = 0;
    converged_ = false;
    while (steps < max_steps) {
        lloyd_step();
        ++steps;
        if (energy_ < best.energy * (1.0 - kRelativeDecrease)) {
            best = snapshot();
        } else {
            converged_ = true;
            break;
        }
    }
    if (energy_ > best.energy)
        restore(best);
    return steps;
}

void VsaSegmenter::Impl::restore(const Snapshot& s)
{
    labels_ = s.labels;
    proxies_ = s.proxies;
    regions_ = static_cast<int>(proxies_.size());
    energy_ = s.energy;
}

// --- seeding --------------------------------------------------------------------------------------

// Adds seeds at the worst face of the worst regions (one per region, a quarter of the count per round).
void VsaSegmenter::Impl::insert_round()
{
    const auto errors = region_errors();
    const auto best = best_faces();
    std::vector<int> sizes(regions_, 0);
    for (int r : labels_)
        ++sizes[r];
    std::vector<int> order(regions_);
    for (int r = 0; r < regions_; ++r)
        order[r] = r;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return errors[a] != errors[b] ? errors[a] > errors[b] : sizes[a] > sizes[b];
    });
    int wanted = std::max(1, regions_ / kInsertDivisor);
    if (options_.regions > 0)
        wanted = std::min(wanted, target_regions() - regions_);
    else if (options_.max_regions > 0)
        wanted = std::max(1, std::min(wanted, options_.max_regions - regions_));
    std::vector<std::pair<int, int>> seeds;
    for (int r : order) {
        if (static_cast<int>(seeds.size()) == wanted)
            break;
        const int f = sizes[r] > 1 ? worst_face(r, best[r]) : -1;
        if (f < 0)
            continue;
        seeds.emplace_back(f, regions_ + static_cast<int>(seeds.size()));
        proxies_.push_back(faces_.normal[f]);
    }
    regions_ += static_cast<int>(seeds.size());
    flood_from_best_faces(std::move(seeds));
    finish_step();
}

void VsaSegmenter::Impl::seed()
{
    // One region per connected component, at a face drawn from the seeded generator.
    std::mt19937_64 rng(options_.seed);
    std::vector<std::vector<int>> members(faces_.num_components);
    for (int f = 0; f < faces_.size(); ++f)
        members[faces_.component[f]].push_back(f);
    labels_.assign(faces_.size(), 0);
    for (int f = 0; f < faces_.size(); ++f)
        unlabel(f);
    proxies_.clear();
    std::vector<std::pair<int, int>> seeds;
    for (const auto& m : members) {
        const int f = m[std::uniform_int_distribution<std::size_t>(0, m.size() - 1)(rng)];
        seeds.emplace_back(f, static_cast<int>(proxies_.size()));
        proxies_.push_back(faces_.normal[f]);
    }
    regions_ = static_cast<int>(proxies_.size());
    grow(seeds);
    finish_step();
    while (!target_reached()) {
        const int before = regions_;
        insert_round();
        if (regions_ == before)
            break; // every region is a single face
        for (int k = 0; k < options_.insert_relax_steps; ++k)
            lloyd_step();
        const double done = options_.regions > 0 ? double(regions_) / target_regions() : 0.5;
        report_progress(options_.progress, "segmentation", 0.5 * std::min(done, 1.0));
    }
    relax(options_.max_iterations);
}

Segmentation VsaSegmenter::Impl::result() const
{
    Segmentation s;
    s.face_region = labels_;
    s.num_regions = regions_;
    s.proxy_normals = proxies_;
    s.energy = energy_;
    s.iterations = iterations_;
    s.teleports_tried = teleports_tried_;
    s.teleports_kept = teleports_kept_;
    s.regions_split = regions_split_;
    s.faces_smoothed = faces_smoothed_;
    return s;
}

// --- public interface -----------------------------------------------------------------------------

VsaSegmenter::VsaSegmenter(const TriMesh& mesh, const VsaOptions& options) : impl_(std::make_unique<Impl>(mesh, options)) {}
VsaSegmenter::~VsaSegmenter() = default;
VsaSegmenter::VsaSegmenter(VsaSegmenter&&) noexcept = default;
VsaSegmenter& VsaSegmenter::operator=(VsaSegmenter&&) noexcept = default;

void VsaSegmenter::seed() { impl_->seed(); }
bool VsaSegmenter::seed_from_clusters() { return impl_->seed_from_clusters(); }
double VsaSegmenter::lloyd_step() { return impl_->lloyd_step(); }
int VsaSegmenter::relax(int max_steps) { return impl_->relax(max_steps); }
bool VsaSegmenter::try_teleport() { return impl_->try_teleport(); }
void VsaSegmenter::try_teleports(int count) { impl_->try_teleports(count); }
int VsaSegmenter::split_non_disks() { return impl_->split_non_disks(); }
int VsaSegmenter::smooth_boundaries() { return impl_->smooth_boundaries(); }
void VsaSegmenter::assign(const std::vector<int>& face_region, int num_regions) { impl_->assign(face_region, num_regions); }
int VsaSegmenter::split_regions(std::span<const int> regions) { return impl_->split_regions(regions); }
int VsaSegmenter::bisect_regions(std::span<const int> regions) { return impl_->bisect_regions(regions); }
const std::vector<int>& VsaSegmenter::labels() const { return impl_->labels(); }
int VsaSegmenter::num_regions() const { return impl_->num_regions(); }
double VsaSegmenter::energy() const { return impl_->energy(); }
const std::vector<Vec3>& VsaSegmenter::proxy_normals() const { return impl_->proxies(); }
Segmentation VsaSegmenter::result() const { return impl_->result(); }

Segmentation segment_vsa(const TriMesh& mesh, const VsaOptions& options)
{
    VsaSegmenter vsa(mesh, options);
    if (!vsa.seed_from_clusters())
        segment_detail::seed_teleport_relax(vsa, options);
    if (options.smooth_boundaries)
        vsa.smooth_boundaries();
    if (options.split_non_disks)
        vsa.split_non_disks();
    report_progress(options.progress, "segmentation", 1.0);
    Segmentation result = vsa.result();
#ifdef REMESH_CHECK_INVARIANTS
    if (options.split_non_disks)
        for (const auto& t : region_topology(mesh, result.face_region, result.num_regions))
            if (!t.is_disk_with_holes())
                throw Error("segment_vsa: a region is not a disk after splitting");
#endif
    return result;
}

double l21_energy(const TriMesh& mesh, const std::vector<int>& face_region, int num_regions)
{
    if (face_region.size() != mesh.n_faces())
        throw InvalidInput("l21_energy: " + std::to_string(face_region.size()) + " labels for " +
                           std::to_string(mesh.n_faces()) + " faces");
    for (int r : face_region)
        if (r < 0 || r >= num_regions)
            throw InvalidInput("l21_energy: label " + std::to_string(r) + " outside [0, " + std::to_string(num_regions) + ")");
    const FaceData faces = segment_detail::compute_face_data(mesh);
    auto proxies = segment_detail::weighted_normal_sums(faces, face_region, num_regions);
    for (Vec3& n : proxies)
        if (n.norm() > 0.0)
            n.normalize();
    double e = 0.0;
    for (int f = 0; f < faces.size(); ++f)
        e += faces.area[f] * (faces.normal[f] - proxies[face_region[f]]).squaredNorm();
    return e;
}

} // namespace remesh
