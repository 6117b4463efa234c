// The face-count search of target_faces: the delta at which the boundary samples of a segmentation predict the count asked for (around paper Sections 3-4).
#include "compose/pipeline_stages.h"

#include "remesh/core/errors.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace remesh {
namespace {

using detail::Clock;
using detail::seconds_since;

/// The area of every region of a labeling.
std::vector<double> region_areas(const TriMesh& input, const std::vector<int>& face_region, std::size_t regions)
{
    std::vector<double> area(regions, 0.0);
    for (auto f : input.faces())
        area[face_region[f.idx()]] += input.calc_face_area(f);
    return area;
}

/// The face count that the boundary samples at `delta` (a fraction of the diagonal) predict for the regions of a
/// segmentation graph (of areas `area`): every region its area over the square of its boundary's mean sample
/// spacing, the faces of a quad patch whose edges are as long as its boundary's. The constraints are computed at
/// that spacing (they are cheap beside the rest of a run); the regions and their arcs stay those given. Corners and
/// short arcs, which keep a minimum of samples, raise the count as they raise the output's.
double sampled_face_count(const TriMesh& input, const std::vector<double>& area, const SegmentationGraph& graph,
                          const RemeshOptions& options, double delta)
{
    ConstraintOptions copt = detail::constraint_options(options);
    copt.delta = delta;
    const Constraints constraints = compute_constraints(input, graph, copt);
    std::vector<double> length(area.size(), 0.0), points(area.size(), 0.0);
    for (std::size_t a = 0; a < constraints.arcs.size(); ++a) {
        const std::vector<int>& samples = constraints.arcs[a].samples;
        double arc_length = 0.0;
        for (std::size_t k = 1; k < samples.size(); ++k)
            arc_length += (constraints.points[samples[k]] - constraints.points[samples[k - 1]]).norm();
        for (int r : {graph.arcs[a].left_region, graph.arcs[a].right_region})
            if (r >= 0) {
                length[r] += arc_length;
                points[r] += static_cast<double>(samples.size() - 1);
            }
    }
    double faces = 0.0;
    for (std::size_t r = 0; r < area.size(); ++r)
        if (length[r] > 0.0)
            faces += area[r] * (points[r] / length[r]) * (points[r] / length[r]);
    return faces;
}

/// Output faces per predicted face before any run: the median (and geometric mean) over 54 runs at delta 3 to 10% of
/// the paper's models and the CAD parts and scans of data/, where it ranges from 0.60 (the bunny, coarse) to 1.11;
/// organic shapes lie near 0.8, CAD parts near 0.9. A fit to the predicted faces per region did no better on the
/// face-count rows (docs/performance.md).
constexpr double kPriorCalibration = 0.85;

/// Runs of the method that target_faces makes at most.
constexpr int kMaxFaceCountRuns = 7;

/// The regions whose samples predict the face count, with the factor that turns the prediction into output faces.
struct FaceCountModel {
    const TriMesh& input;
    const SegmentationGraph& graph;
    const RemeshOptions& options;
    std::vector<double> area;  ///< of every region of the graph
    double sample_scale = 1.0; ///< the samples' spacing over the output's delta (2 with quads_only)
    double calibration = kPriorCalibration; ///< output faces per predicted face

    FaceCountModel(const TriMesh& mesh, const std::vector<int>& face_region, const SegmentationGraph& g, const RemeshOptions& o)
        : input(mesh), graph(g), options(o), area(region_areas(mesh, face_region, g.regions.size()))
    {
    }

    double predicted(double delta) const { return sampled_face_count(input, area, graph, options, sample_scale * delta); }
    double faces(double delta) const { return calibration * predicted(delta); }

    /// The delta whose predicted count is within 2% of `target`, from `delta` on (a few Newton steps on a count
    /// that goes as delta^-2; the count is a step function of delta, so the search stops after four).
    double solve(double delta, double target, double max_delta) const
    {
        for (int step = 0; step < 4; ++step) {
            const double predicted = faces(delta);
            if (!(predicted > 0.0) || std::abs(predicted - target) <= 0.02 * target)
                break;
            delta = std::clamp(delta * std::sqrt(predicted / target), 1e-4, max_delta);
        }
        return delta;
    }
};

/// The delta at which a run like `res` (at `delta`) gives about `target` faces: the samples' prediction on the
/// regions of `res`, scaled to the faces `res` has. Where `res` has no graph for the whole input (components
/// remeshed apart), delta goes as the inverse square root of the face count.
double corrected_delta(const TriMesh& input, const RemeshResult& res, const RemeshOptions& options, double delta,
                       double target, double max_delta)
{
    const double faces = static_cast<double>(std::max<std::size_t>(res.mesh.faces.size(), 1));
    const double power_law = std::clamp(delta * std::sqrt(faces / target), 1e-4, max_delta);
    if (res.components_remeshed_apart + res.components_kept_as_triangles > 0 || res.graph.arcs.empty() ||
        !(res.constraints.delta > 0.0))
        return power_law;
    FaceCountModel model(input, res.segmentation.face_region, res.graph, options);
    model.sample_scale = res.constraints.delta / (delta * bounding_box_diagonal(input));
    const double at_run = model.predicted(delta);
    if (!(at_run > 0.0))
        return power_law;
    model.calibration = faces / at_run;
    return model.solve(power_law, target, max_delta);
}

/// The first delta: VSA's regions at the delta of faces covering delta^2 / 2 each, then the delta their samples
/// predict for `target` (with kPriorCalibration). Leaves options.segmentation set to those regions, to be refined
/// by the runs; returns their segmentation time. Inputs with components too small for the spacing (remeshed on
/// their own), all-quad runs (which sample at twice the spacing) and given segmentations keep the first delta.
double predict_first_delta(const TriMesh& input, double target, double max_delta, RemeshOptions& o)
{
    const double diag = bounding_box_diagonal(input);
    o.delta = std::clamp(std::sqrt(2.0 * surface_area(input) / target) / diag, 1e-4, max_delta);
    const double widest = detail::widest_spacing_all_components_fit(input);
    if (o.segmentation || o.quads_only || o.delta * diag > widest)
        return 0.0;
    const auto t = Clock::now();
    Segmentation seg = detail::segment_surface(input, o);
    const double seconds = seconds_since(t);
    const SegmentationGraph graph = build_segmentation_graph(
        input, seg.face_region, seg.num_regions, detail::graph_options(o, o.delta * diag));
    const FaceCountModel model(input, seg.face_region, graph, o);
    const double delta = model.solve(o.delta, target, max_delta);
    if (delta * diag > widest)
        return seconds; // the regions stay unused: the run at the first delta segments on its own
    o.delta = delta;
    o.segmentation = std::move(seg.face_region);
    o.refine_segmentation = true;
    return seconds;
}

} // namespace

/// The later runs start from the regions of the first (before it refined them) while delta is corrected by the
/// samples' prediction, until the face count is within 10%.
RemeshResult detail::remesh_to_face_count(const TriMesh& input, const RemeshOptions& options)
{
    const auto t_total = Clock::now();
    RemeshOptions o = options;
    o.target_faces = 0;
    const double target = options.target_faces;
    if (!(bounding_box_diagonal(input) > 0.0))
        throw InvalidInput("the input's bounding-box diagonal is 0");
    // All quads remesh at twice the spacing, which must stay below the diagonal.
    const double max_delta = options.quads_only ? 0.49 : 0.5;
    const bool own_regions = !options.segmentation;
    const double segmentation_s = predict_first_delta(input, target, max_delta, o);
    // A run on the regions of an earlier one that does not stitch runs again on regions of its own.
    const auto run = [&] {
        try {
            return remesh_once(input, o);
        } catch (const RegionTopologyError&) {
            if (!own_regions || !o.segmentation)
                throw;
            o.segmentation.reset();
            return remesh_once(input, o);
        }
    };
    RemeshResult last = run();
    last.times.segmentation_s += segmentation_s;
    // Components split off leave labels of the others only: every run then segments on its own.
    if (own_regions && !o.segmentation && last.components_remeshed_apart + last.components_kept_as_triangles == 0) {
        o.segmentation = last.unrefined_face_region;
        o.refine_segmentation = true;
    }
    // The count falls with delta, in steps: the runs narrow the bracket of deltas known to give too many faces (up to
    // `fine`) and too few (from `coarse`), and a prediction outside it is replaced by its geometric middle. The run
    // closest to the target is kept, so a count that no delta reaches ends at the nearest one found.
    const auto miss = [&](const RemeshResult& r) { return std::abs(static_cast<double>(r.mesh.faces.size()) - target); };
    double fine = 0.0, coarse = kInf;
    std::optional<RemeshResult> best;
    int runs = 1;
    double previous_delta = 0.0, previous_faces = 0.0;
    for (;; ++runs) {
        const double faces = static_cast<double>(last.mesh.faces.size());
        if (faces > target)
            fine = std::max(fine, o.delta);
        else
            coarse = std::min(coarse, o.delta);
        if (miss(last) <= 0.1 * target || runs == kMaxFaceCountRuns || coarse <= 1.01 * fine)
            break;
        // A count that moved far less than delta^-2 when delta moved by a fifth or more (as delta^-0.25 or less) is
        // held by parts that keep their faces whatever delta is (components remeshed at a spacing of their own):
        // more runs would hardly move it.
        if (previous_delta > 0.0 && faces > 0.0 && previous_faces > 0.0) {
            const double delta_step = std::abs(std::log(o.delta / previous_delta));
            if (delta_step >= std::log(1.2) && std::abs(std::log(faces / previous_faces)) <= 0.25 * delta_step)
                break;
        }
        previous_delta = o.delta;
        previous_faces = faces;
        double next = corrected_delta(input, last, o, o.delta, target, max_delta);
        if (!(next > fine && next < coarse) && fine > 0.0 && coarse < kInf)
            next = std::sqrt(fine * coarse);
        if (next == o.delta)
            break; // clamped: another run would give the same mesh
        if (!best || miss(last) < miss(*best))
            best = std::move(last);
        o.delta = next;
        last = run();
    }
    if (best && miss(*best) < miss(last))
        last = std::move(*best);
    last.runs = runs;
    last.times.total_s = seconds_since(t_total);
    return last;
}

} // namespace remesh
