// The method on a surface whose components all fit the sample spacing: segmentation (Sec. 3), constraints and parametrization (Sec. 4), candidates (Sec. 5), selection (Sec. 6), relaxation, lifting and stitching (Sec. 7).
#include "remesh/compose/pipeline.h"

#include "compose/earlier_round.h"
#include "compose/pipeline_stages.h"
#include "core/dearest_first.h"
#include "remesh/compose/far_regions.h"
#include "remesh/compose/stitch.h"
#include "remesh/core/errors.h"
#include "remesh/core/math.h"
#include "remesh/meshing/near_surface.h"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <mutex>
#include <numbers>
#include <optional>
#include <span>
#include <string>

namespace remesh {

namespace {

using detail::Clock;
using detail::EarlierRound;
using detail::seconds_since;
using detail::StageProgress;

// The automatic region count is at most the expected output face count (area / delta^2) over this. The paper's
// own counts give 6 (feline 5%) to 16 (fandisk 5%) faces per region; with 16 the feline at 5% got 30 regions and
// a Hausdorff distance of 5.3% of the diagonal, with 8 46 regions and 2.0% (and a selection twice as fast).
constexpr double kFacesPerRegion = 8.0;

} // namespace

namespace {

/// Output faces whose normal (their area vector) points against the area-weighted normal of their region's
/// input faces.
int faces_against_regions(const TriMesh& input, const Segmentation& segmentation, const PolygonMesh& mesh)
{
    std::vector<Vec3> region_normal(segmentation.num_regions, Vec3::Zero());
    for (auto f : input.faces()) {
        const auto h = input.halfedge_handle(f);
        const Vec3 a = to_eigen(input.point(input.from_vertex_handle(h)));
        const Vec3 b = to_eigen(input.point(input.to_vertex_handle(h)));
        const Vec3 c = to_eigen(input.point(input.to_vertex_handle(input.next_halfedge_handle(h))));
        region_normal[segmentation.face_region[f.idx()]] += (b - a).cross(c - a);
    }
    int against = 0;
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        const auto& face = mesh.faces[f];
        const Vec3 n = doubled_vector_area(mesh.points, face);
        const int r = f < mesh.face_region.size() ? mesh.face_region[f] : -1;
        if (r >= 0 && r < segmentation.num_regions && n.dot(region_normal[r]) < 0.0)
            ++against;
    }
    return against;
}

/// Uses a given labeling: checks it and renumbers its labels to 0..n-1 in order of first appearance.
Segmentation given_segmentation(const TriMesh& mesh, const std::vector<int>& labels)
{
    Segmentation seg;
    std::vector<int> remap;
    seg.face_region.resize(labels.size());
    for (std::size_t f = 0; f < labels.size(); ++f) {
        const int l = labels[f];
        if (l < 0)
            throw InvalidInput("segmentation label of face " + std::to_string(f) + " is negative");
        if (l >= static_cast<int>(remap.size()))
            remap.resize(l + 1, -1);
        if (remap[l] < 0)
            remap[l] = seg.num_regions++;
        seg.face_region[f] = remap[l];
    }
    seg.energy = l21_energy(mesh, seg.face_region, seg.num_regions);
    return seg;
}

/// Runs body(r) for every region in parallel; exceptions are collected per region and the one of the
/// lowest region index is rethrown, so the outcome does not depend on the thread schedule. With a `cost` per
/// region the regions are started dearest first, each by the next free worker, so that a dear region does not
/// start last or wait behind another on the same worker.
template <typename Body>
void for_each_region(int n, const Body& body, const std::vector<double>* cost = nullptr)
{
    std::vector<std::exception_ptr> errors(n);
    const auto run = [&](int r) {
        try {
            body(r);
        } catch (...) {
            errors[r] = std::current_exception();
        }
    };
    if (cost) {
        detail::run_dearest_first(*cost, run);
    } else {
        tbb::parallel_for(0, n, run);
    }
    for (auto& e : errors)
        if (e)
            std::rethrow_exception(e);
}

std::string region_context(int r, const std::exception& e) { return "region " + std::to_string(r) + ": " + e.what(); }

/// Whether the method may split and bisect the regions: VSA's always, given labels only with refine_segmentation.
bool refines_regions(const RemeshOptions& options) { return !options.segmentation || options.refine_segmentation; }

} // namespace

double surface_area(const TriMesh& mesh)
{
    double area = 0.0;
    for (auto f : mesh.faces())
        area += mesh.calc_face_area(f);
    return area;
}

int region_cap(const TriMesh& mesh, double delta)
{
    const double spacing = delta * bounding_box_diagonal(mesh);
    if (!(spacing > 0.0))
        return 1;
    const double expected_faces = surface_area(mesh) / (spacing * spacing);
    return std::max(1, static_cast<int>(std::lround(expected_faces / kFacesPerRegion)));
}

GraphOptions detail::graph_options(const RemeshOptions& options, double spacing)
{
    GraphOptions gopt;
    gopt.corner_window = options.experimental.corner_window_fraction * spacing;
    gopt.min_corner_window = options.experimental.min_corner_window_fraction * spacing;
    gopt.fit_tolerance = options.experimental.arc_fit_fraction * spacing;
    return gopt;
}

ConstraintOptions detail::constraint_options(const RemeshOptions& options)
{
    ConstraintOptions copt;
    copt.delta = options.delta;
    copt.inner_sample_on_short_arcs = !options.experimental.paper_spacing;
    return copt;
}

Segmentation detail::segment_surface(const TriMesh& input, const RemeshOptions& options)
{
    Segmentation seg;
    if (options.segmentation) {
        seg = given_segmentation(input, *options.segmentation);
    } else {
        VsaOptions vsa = detail::vsa_options(options);
        vsa.regions = options.regions;
        vsa.progress = options.progress;
        if (vsa.regions == 0) {
            // The count follows the surface's structure (an L2,1 tolerance), kept between a quarter of the
            // cap and the cap: a region should carry at least about 8 output faces at this delta (or its
            // samples leave no room for curves), and not so many that it is far from flat (organic shapes).
            if (!(vsa.tolerance > 0.0))
                vsa.tolerance = 0.05;
            // A region holds at least one face: a tiny mesh (a tetrahedron) caps the count at its faces.
            const int cap = std::min(region_cap(input, options.delta), static_cast<int>(input.n_faces()));
            vsa.max_regions = cap; // a noisy surface never reaches the tolerance
            seg = segment_vsa(input, vsa);
            const int floor = std::max(1, cap / 4);
            if (seg.num_regions > cap || seg.num_regions < floor) {
                vsa.regions = std::clamp(seg.num_regions, floor, cap);
                vsa.tolerance = 0.0;
                seg = segment_vsa(input, vsa);
            }
        } else {
            seg = segment_vsa(input, vsa);
        }
    }
    return seg;
}

namespace {

/// A closed input gives a closed output: a boundary edge after stitching is a hole that a region's selection
/// left unconnected, or a face lost to it. Throws RegionTopologyError naming the regions whose selection kept a
/// face that is not a simple polygon (energy at or above the topology penalty), and listing those and the
/// regions at the boundary edges.
void refuse_opened_surface(const TriMesh& input, const RemeshResult& res)
{
    for (auto e : input.edges())
        if (input.is_boundary(e))
            return;
    const int open = count_boundary_edges(res.mesh);
    if (open == 0)
        return;
    const double penalty = SelectionOptions{}.topology_penalty; // the pipeline's selections keep the default
    std::string named;
    std::vector<int> regions = regions_at_bad_edges(res.mesh, true);
    for (std::size_t r = 0; r < res.selections.size(); ++r)
        if (!(res.selections[r].energy < penalty)) {
            const int label = res.param.domains[r].region;
            named += (named.empty() ? "" : ", ") + std::to_string(label);
            regions.push_back(label);
        }
    std::sort(regions.begin(), regions.end());
    regions.erase(std::unique(regions.begin(), regions.end()), regions.end());
    throw RegionTopologyError("the input is closed but the stitched mesh has " + std::to_string(open) + " boundary edges" +
                                  (named.empty() ? std::string() : "; the selection left a hole unconnected or a face invalid in regions " + named),
                              std::move(regions));
}

/// Section 3: the VSA segmentation (its region count chosen from the surface when options.regions is 0), or the
/// given labels.
void segment(const TriMesh& input, const RemeshOptions& options, RemeshResult& res)
{
    const auto t0 = Clock::now();
    res.segmentation = detail::segment_surface(input, options);
    res.times.segmentation_s = seconds_since(t0);
}

/// Section 4: the segmentation graph, its arc cubics and their samples, an LSCM map of every region with its 2D
/// pre-image cubics, angles and tangents; regions too far from flat are split first.
void map_regions_to_plane(const TriMesh& input, const RemeshOptions& options, double spacing, int threads,
                          std::span<const RegionParam> earlier_maps, RemeshResult& res)
{
    const GraphOptions gopt = detail::graph_options(options, spacing);
    ConstraintOptions copt = detail::constraint_options(options);
    copt.progress = options.progress;
    ParamOptions popt;
    popt.domain.psi = options.psi_deg * std::numbers::pi / 180.0;
    popt.threads = threads;
    popt.progress = options.progress;
    const auto map_regions = [&] {
        auto t = Clock::now();
        res.graph = build_segmentation_graph(input, res.segmentation.face_region, res.segmentation.num_regions, gopt);
        res.constraints = compute_constraints(input, res.graph, copt);
        res.times.constraints_s += seconds_since(t);
        t = Clock::now();
        res.param = parametrize_regions(input, res.segmentation.face_region, res.graph, res.constraints, popt);
        res.times.parametrization_s += seconds_since(t);
    };
    popt.reuse = earlier_maps; // regions of an earlier round left whole keep their map
    map_regions();
    popt.reuse = {};
    // A VSA region too far from flat for a conformal map (its angle distortion is above the limit, which the
    // mean-value embedding that replaces a folded LSCM map reaches on such regions) gives faces folded over
    // in 3D: it is split in two and everything from the graph on is computed again.
    for (int round = 0; refines_regions(options) && round < options.experimental.max_flatness_splits; ++round) {
        // A region without a one-to-one map, or one whose LSCM map failed and whose mean-value replacement is
        // too distorted, is halved whatever its normals say (split by them, such regions, a plate with walls
        // around holes, lost a few faces a round); one too far from flat otherwise is split by its normals.
        std::vector<int> bent, unmapped;
        for (const RegionParam& p : res.param.params) {
            const bool distorted = p.angle_distortion > options.experimental.max_angle_distortion;
            if (!p.embedding || (p.fallback && distorted))
                unmapped.push_back(p.region);
            else if (distorted)
                bent.push_back(p.region);
        }
        if (bent.empty() && unmapped.empty())
            break;
        const auto t = Clock::now();
        const VsaOptions vsa = detail::vsa_options(options);
        if (!bent.empty())
            res.segmentation = split_regions(input, res.segmentation, bent, vsa);
        if (!unmapped.empty())
            res.segmentation = bisect_regions(input, res.segmentation, unmapped, vsa);
        res.regions_split_for_flatness += static_cast<int>(bent.size() + unmapped.size());
        res.times.segmentation_s += seconds_since(t);
        const std::vector<RegionParam> earlier = std::move(res.param.params); // regions left whole keep their map
        popt.reuse = earlier;
        map_regions();
        popt.reuse = {};
    }
}

/// The regions likely to take more than one worker's share of a stage, given each region's cost (0 for those
/// that an earlier round computed): their pairs or moves are shared among the workers, so that the stage does not
/// wait for one region on one worker while the others are idle.
std::vector<char> dominant_regions(const std::vector<double>& cost, int threads)
{
    double total = 0.0;
    for (double c : cost)
        total += c;
    std::vector<char> dominant(cost.size(), 0);
    for (std::size_t r = 0; r < cost.size() && threads > 1; ++r)
        dominant[r] = cost[r] * threads > total;
    return dominant;
}

/// A stage's cost taken to grow with the square of a count per region (ports for the candidates, candidates for the
/// selection); regions that an earlier round computed cost nothing.
std::vector<double> squared_counts(const std::vector<int>& earlier, const std::vector<std::size_t>& counts)
{
    std::vector<double> cost(counts.size(), 0.0);
    for (std::size_t r = 0; r < counts.size(); ++r)
        if (earlier[r] < 0)
            cost[r] = static_cast<double>(counts[r]) * static_cast<double>(counts[r]);
    return cost;
}

/// Section 5: the candidate curves of every region; a region whose domain an earlier round had (`earlier[r]`)
/// takes its candidates from there.
void generate_candidates(const RemeshOptions& options, int threads, const std::vector<int>& earlier, EarlierRound& round,
                         RemeshResult& res)
{
    const auto t0 = Clock::now();
    const int n = static_cast<int>(res.param.domains.size());
    res.candidates.assign(n, {});
    {
        StageProgress progress(options.progress, "candidates", n);
        std::vector<std::size_t> ports(n, 0);
        for (int r = 0; r < n; ++r)
            for (const DomainLoop& loop : res.param.domains[r].loops)
                for (const BoundaryPoint& p : loop.points)
                    ports[r] += p.tangents.size();
        const std::vector<double> cost = squared_counts(earlier, ports);
        const std::vector<char> dominant = dominant_regions(cost, threads);
        for_each_region(n, [&](int r) {
            try {
                CandidateOptions copt;
                copt.parallel_pairs = dominant[r] != 0;
                res.candidates[r] = earlier[r] >= 0 ? std::move(round.candidates[earlier[r]])
                                                    : compute_candidates(res.param.domains[r], copt);
            } catch (const Error& e) {
                throw Error(region_context(r, e));
            }
            progress.step();
        }, &cost);
    }
    res.times.candidates_s += seconds_since(t0);
}

/// Section 6: the curve selection of every region (phases I-III); a region whose domain an earlier round had
/// (`earlier[r]`) takes its selection from there.
void select_region_curves(const RemeshOptions& options, int threads, const std::vector<int>& earlier, EarlierRound& round,
                          RemeshResult& res)
{
    const auto t0 = Clock::now();
    const int n = static_cast<int>(res.param.domains.size());
    const ElementEnergyOptions& energy = options.energy; // pairing rates faces the same way
    res.selections.assign(n, {});
    {
        StageProgress progress(options.progress, "selection", n);
        SelectionOptions sopt;
        sopt.energy = energy;
        sopt.seed = options.seed;
        sopt.time_budget_s = options.selection_time_budget_s;
        sopt.anneal_rounds = options.experimental.anneal_rounds;
        std::vector<std::size_t> curves(n);
        for (int r = 0; r < n; ++r)
            curves[r] = res.candidates[r].curves.size();
        const std::vector<double> cost = squared_counts(earlier, curves);
        const std::vector<char> dominant = dominant_regions(cost, threads);
        for_each_region(n, [&](int r) {
            try {
                SelectionOptions region_options = sopt;
                region_options.parallel_moves = dominant[r] != 0;
                res.selections[r] = earlier[r] >= 0 ? std::move(round.selections[earlier[r]])
                                                    : select_curves(res.param.domains[r], res.candidates[r], region_options);
            } catch (const Error& e) {
                throw Error(region_context(r, e));
            }
            progress.step();
        }, &cost);
    }
    res.times.selection_s += seconds_since(t0);
}

PairingOptions pairing_options(const RemeshOptions& options)
{
    PairingOptions pairing;
    pairing.energy = options.energy;
    pairing.max_dihedral_deg = options.feature_angle_deg; // a sharper bend is a feature: no quad across it
    return pairing;
}

/// Section 7: every region's mesh with its odd faces paired, relaxed in the parameter domain and lifted to 3D;
/// chords that two regions lay on one input edge are separated.
std::vector<LiftedRegion> lift_regions(const TriMesh& input, const RemeshOptions& options, RemeshResult& res)
{
    const int n = static_cast<int>(res.param.domains.size());
    std::vector<LiftedRegion> lifted(n);
    const PairingOptions pairing = pairing_options(options);
    {
        StageProgress progress(options.progress, "compose", n);
        std::vector<PairingResult> paired(n);
        std::vector<int> bridges(n, 0);
        for_each_region(n, [&](int r) {
            RegionMesh2D& m = res.selections[r].mesh;
            bridges[r] = split_bridged_faces(m); // an annulus face no curve reached is no polygon: split it
            if (options.experimental.pair_irregular_faces)
                paired[r] = pair_irregular_faces(m, pairing);
            relax(m);
            const RegionLifter lifter(input, res.param.params[r]);
            LiftedRegion& out = lifted[r];
            out.domain = &res.param.domains[r];
            out.mesh = &m;
            out.positions.resize(m.points.size());
            for (std::size_t i = 0; i < m.points.size(); ++i) {
                const MeshPoint2D& p = m.points[i];
                out.positions[i] = p.loop >= 0 ? res.constraints.points.at(out.domain->loops[p.loop].points[p.index].sample)
                                               : lifter.lift(p.uv);
            }
            progress.step();
        });
        for (int b : bridges)
            res.bridged_faces_split += b;
        for (const PairingResult& p : paired) {
            res.faces_paired += p.pairs;
            res.faces_split += p.splits;
        }
    }
    {
        std::vector<RegionMesh2D*> meshes(n);
        for (int r = 0; r < n; ++r)
            meshes[r] = &res.selections[r].mesh;
        res.shared_chords_split = separate_shared_chords(meshes, lifted, [&](int r, const Vec2& uv) {
            return RegionLifter(input, res.param.params[r]).lift(uv);
        });
    }
    return lifted;
}

/// Section 7: the regions stitched into one conforming mesh.
void stitch_mesh(const TriMesh& input, const RemeshOptions& options, double spacing, const std::vector<LiftedRegion>& lifted,
                 RemeshResult& res)
{
    StitchOptions stitch;
    stitch.feature_arc = feature_arcs(input, res.graph, options.feature_angle_deg);
    stitch.collapse_length = options.experimental.collapse_fraction * spacing;
    res.mesh = stitch_regions(res.constraints, res.graph, lifted, stitch);
    res.bridged_faces_split += split_pinched_faces(res.mesh);
    refuse_opened_surface(input, res);
}

/// Beyond the paper: odd faces paired across regions, folded quads split, and the defect reduction.
void reduce_irregular_elements(const TriMesh& input, const RemeshOptions& options, double spacing, RemeshResult& res)
{
    const PairingOptions pairing = pairing_options(options);
    if (options.experimental.pair_irregular_faces && options.experimental.pair_across_regions)
        res.faces_paired_across = pair_odd_faces_across_regions(res.mesh, pairing).pairs;
    res.folded_quads_split = split_folded_quads(res.mesh);
    if (options.experimental.reduce_defects) { // it makes no folded quad (its corners all turn the same way in 3D)
        DefectOptions defects;
        defects.max_dihedral_deg = options.feature_angle_deg;
        defects.max_surface_distance = options.experimental.defect_surface_tolerance * spacing;
        std::optional<NearSurface> near_input;
        if (std::isfinite(defects.max_surface_distance)) {
            near_input.emplace(input, defects.max_surface_distance);
            defects.surface = &*near_input;
        }
        defects.prefer_quads = options.experimental.defect_prefer_quads;
        const DefectResult reduced = reduce_defects(res.mesh, defects);
        res.defect_merges = reduced.merges;
        res.defect_splits = reduced.splits;
        res.defect_rotations = reduced.rotations;
        res.defect_shifts = reduced.shifts;
        res.defect_dissolved = reduced.dissolved;
    }
}

/// Sections 4-7 and the steps beyond the paper on the segmentation of `res`: the mesh of every region, stitched.
/// The regions of `round` (an earlier round's, emptied by the call) whose map or domain is unchanged take what was
/// computed for them; `round` is then left with this round's domains and selections as selected, for the next.
/// Throws RegionTopologyError where the regions' meshes do not stitch into a closed manifold.
void compose_surface(const TriMesh& input, const RemeshOptions& options, double spacing, int threads, EarlierRound& round,
                     RemeshResult& res)
{
    map_regions_to_plane(input, options, spacing, threads, round.params, res);
    const std::vector<int> earlier = round.match(res.param.domains);
    generate_candidates(options, threads, earlier, round, res);
    select_region_curves(options, threads, earlier, round, res);
    round = {};
    round.domains = res.param.domains;
    round.selections = res.selections; // the lifting edits the meshes of res.selections
    const auto t0 = Clock::now();
    const std::vector<LiftedRegion> lifted = lift_regions(input, options, res);
    stitch_mesh(input, options, spacing, lifted, res);
    reduce_irregular_elements(input, options, spacing, res);
    if (options.experimental.max_face_sides > 0)
        res.large_faces_split = split_large_faces(res.mesh, options.experimental.max_face_sides);
    // The stitch checked its edges; the splits and edits after it must keep it a manifold, and no vertex may pinch
    // it (a collapse that joined two fans): never hand one back that is not.
    refuse_non_manifold(res.mesh, "the remeshed surface after the splits and edits that follow the stitching");
#ifdef REMESH_CHECK_INVARIANTS
    check_feature_edges(res.mesh, "remesh");
#endif
    res.faces_against_input = faces_against_regions(input, res.segmentation, res.mesh);
    res.times.compose_s += seconds_since(t0);
}

/// A fresh result on the segmentation of `res` with `regions` bisected, keeping the stage times and counters of
/// the segmentation; `for_distance` says which counter the bisections add to.
RemeshResult with_regions_bisected(const TriMesh& input, const RemeshOptions& options, const std::vector<int>& regions,
                                   bool for_distance, const RemeshResult& res)
{
    const auto t = Clock::now();
    const VsaOptions vsa = detail::vsa_options(options);
    RemeshResult next;
    next.segmentation = bisect_regions(input, res.segmentation, regions, vsa);
    next.unrefined_face_region = res.unrefined_face_region;
    next.times = res.times;
    next.times.segmentation_s += seconds_since(t);
    next.regions_split_for_flatness = res.regions_split_for_flatness;
    next.regions_bisected_for_stitch = res.regions_bisected_for_stitch;
    next.regions_bisected_for_distance = res.regions_bisected_for_distance;
    (for_distance ? next.regions_bisected_for_distance : next.regions_bisected_for_stitch) += static_cast<int>(regions.size());
    return next;
}

/// Sections 4-7 on the segmentation of `res`, refined where the regions' meshes do not stitch into a closed manifold
/// or stray from the input: such regions are bisected and everything from the graph on is computed again, at most
/// experimental.max_refine_rounds times. Of the results that stitched, the one with the fewest faces (of the output
/// and of the input) farther than the tolerance from the other is kept.
void compose_refined(const TriMesh& input, const RemeshOptions& options, double spacing, int threads, RemeshResult& res)
{
    const bool refine = refines_regions(options);
    const double tolerance = options.experimental.max_distance_fraction * spacing;
    std::optional<RemeshResult> best; // of the results that stitched, before a refinement for distance
    int best_far = 0;
    EarlierRound earlier;
    for (int round = 0;; ++round) {
        const bool last = !refine || round >= options.experimental.max_refine_rounds;
        try {
            compose_surface(input, options, spacing, threads, earlier, res);
        } catch (const RegionTopologyError& e) {
            if (!last && !e.regions().empty()) {
                earlier.keep(res);
                res = with_regions_bisected(input, options, e.regions(), false, res);
                continue;
            }
            if (!best)
                throw;
            res = std::move(*best);
            return;
        }
        if (!refine || !(tolerance > 0.0))
            return;
        const auto t = Clock::now();
        const FarFromInput far = far_from_input(input, res.segmentation.face_region, res.mesh, tolerance);
        res.times.compose_s += seconds_since(t);
        const int count = far.faces + far.input_faces;
        const bool better = !best || count < best_far;
        if (far.regions.empty() || (last && better))
            return;
        if (last) {
            res = std::move(*best);
            return;
        }
        RemeshResult next = with_regions_bisected(input, options, far.regions, true, res);
        earlier.keep(res);
        if (better) {
            best = std::move(res);
            best_far = count;
        }
        res = std::move(next);
    }
}

} // namespace

RemeshResult detail::remesh_fitting(const TriMesh& input, const RemeshOptions& options)
{
    detail::check_remesh_options(input, options);
    const double spacing = options.delta * bounding_box_diagonal(input); // delta in mesh units
    const auto t_total = Clock::now();
    RemeshResult res;

    // The arena bounds the worker threads; every parallel loop writes per-region results only.
    const int threads = options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
    tbb::task_arena arena(threads);

    arena.execute([&] {
        segment(input, options, res);
        res.unrefined_face_region = res.segmentation.face_region;
        compose_refined(input, options, spacing, threads, res);
        // Never hand back an empty mesh as a result: say why instead (regions thinner than the sample spacing).
        if (res.mesh.faces.empty())
            throw InvalidInput("remeshing left no faces: the sample spacing (delta " + std::to_string(options.delta) +
                               " of the bounding-box diagonal, " + std::to_string(spacing) +
                               ") is too coarse for the regions of this surface; use a smaller delta or target_faces");
    });

    res.times.total_s = seconds_since(t_total);
    res.delta = options.delta;
    return res;
}

} // namespace remesh
