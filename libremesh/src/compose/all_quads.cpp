// The all-quad output of RemeshOptions::quads_only: the quad-dominant mesh at twice the spacing, split into quads whose new points lie on the input surface and its sharp edges (beyond the paper, after Section 7).
#include "compose/pipeline_stages.h"

#include "remesh/compose/stitch.h"
#include "remesh/core/errors.h"
#include "remesh/evaluation/features.h"
#include "remesh/evaluation/projector.h"

#include <string>

namespace remesh::detail {

namespace {

/// The input's edges sharper than the feature angle, as segments.
std::vector<std::array<Vec3, 2>> sharp_segments(const PolygonMesh& input, double feature_angle_deg)
{
    std::vector<std::array<Vec3, 2>> segments;
    for (const auto& [a, b] : eval::sharp_edges(input, feature_angle_deg))
        segments.push_back({input.points[a], input.points[b]});
    return segments;
}

} // namespace

void split_into_quads_on_input(const TriMesh& input, const RemeshOptions& options, RemeshResult& res)
{
    const auto t0 = Clock::now();
    const PolygonMesh surface = to_polygon_mesh(input);
    const eval::SurfaceProjector projector(surface);
    const eval::SegmentSet features(sharp_segments(surface, options.feature_angle_deg));
    SurfaceSnap snap;
    snap.onto_surface = [&projector](const Vec3& p) { return projector.closest_point(p); };
    if (!features.empty())
        snap.onto_feature = [&features](const Vec3& p) { return features.closest_point(p); };
    QuadSplitOptions split;
    split.snap = &snap;
    res.quad_split = split_into_quads(res.mesh, split);
    res.times.compose_s += seconds_since(t0);
}

RemeshResult remesh_all_quads(const TriMesh& input, const RemeshOptions& options)
{
    if (!(options.delta < 0.5))
        throw InvalidInput("with quads_only, delta must be below 0.5 (the method remeshes at twice the spacing), got " +
                           std::to_string(options.delta));
    const auto t0 = Clock::now();
    RemeshOptions coarse = options;
    coarse.quads_only = false;
    coarse.delta = 2.0 * options.delta;
    if (coarse.regions == 0 && !coarse.segmentation) {
        RemeshOptions regions = options;
        coarse.regions = segment_surface(input, regions).num_regions;
    }
    RemeshResult res = remesh_components(input, coarse);
    split_into_quads_on_input(input, options, res);
    refuse_non_manifold(res.mesh, "the all-quad mesh"); // the split keeps a manifold one: never hand back one that is not
    res.delta = options.delta;
    res.times.total_s = seconds_since(t0);
    return res;
}

} // namespace remesh::detail
