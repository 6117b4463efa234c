// Region parameter domains: LSCM of every region, 2D pre-image cubics of the arcs, constraint points with angles and tangents (paper Sections 4 and 5).
#include "remesh/param/domain.h"

#include "region_mesh.h"

#include "core/dearest_first.h"
#include "remesh/core/errors.h"

#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>
#include <optional>
#include <string>
#include <unordered_map>

namespace remesh {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

Vec2 rotate(const Vec2& d, double angle)
{
    const double c = std::cos(angle), s = std::sin(angle);
    return {c * d.x() - s * d.y(), s * d.x() + c * d.y()};
}

// Internal angle at p between the loop neighbours, swept counter-clockwise from the outgoing edge to the
// incoming one: the side on the loop's left, where the region lies. In (0, 2pi].
double internal_angle(const Vec2& prev, const Vec2& p, const Vec2& next)
{
    const Vec2 out = next - p, in = prev - p;
    double alpha = std::atan2(cross(out, in), out.dot(in));
    if (alpha <= 0.0)
        alpha += 2.0 * std::numbers::pi;
    return alpha;
}

// Angles and tangents of one loop; `curve_direction[i]`, where present, is the boundary curve's derivative
// at point i in loop direction (its inward normal then replaces the bisector).
void assign_loop(DomainLoop& loop, const DomainOptions& options, const std::vector<std::optional<Vec2>>& curve_direction)
{
    const std::size_t n = loop.points.size();
    for (std::size_t i = 0; i < n; ++i) {
        BoundaryPoint& p = loop.points[i];
        const Vec2& prev = loop.points[(i + n - 1) % n].uv;
        const Vec2& next = loop.points[(i + 1) % n].uv;
        p.tangents.clear();
        p.alpha = n >= 3 ? internal_angle(prev, p.uv, next) : 0.0;
        const Vec2 out = next - p.uv;
        if (p.alpha < options.psi || !(out.norm() > 0.0))
            continue;
        const Vec2 out_dir = out.normalized();
        if (p.alpha > options.concave_alpha) {
            p.tangents.push_back(rotate(out_dir, p.alpha / 3.0));
            p.tangents.push_back(rotate(out_dir, 2.0 * p.alpha / 3.0));
        } else if (i < curve_direction.size() && curve_direction[i] && curve_direction[i]->norm() > 0.0) {
            const Vec2 d = curve_direction[i]->normalized();
            p.tangents.push_back(Vec2(-d.y(), d.x())); // the region lies on the loop's left
        } else {
            p.tangents.push_back(rotate(out_dir, 0.5 * p.alpha));
        }
    }
}

class RegionDomainBuilder {
public:
    RegionDomainBuilder(const SegmentationGraph& graph, const Constraints& constraints, const DomainOptions& options,
                        const RegionParam& param)
        : graph_(graph), constraints_(constraints), options_(options), param_(param)
    {
    }

    // The loops in graph order, except that the loop that is outermost in the parameter domain comes first
    // (for an annulus-like region the map may turn the graph's hole, the shorter loop in 3D, outside).
    RegionDomain build()
    {
        RegionDomain domain;
        domain.region = param_.region;
        const auto& loops = graph_.regions[param_.region].loops;
        std::size_t outer = 0;
        double outer_area = -std::numeric_limits<double>::infinity();
        for (std::size_t l = 0; l < loops.size(); ++l) {
            domain.loops.push_back(build_loop(loops[l]));
            const double area = vertex_loop_area(loops[l]);
            if (area > outer_area) {
                outer_area = area;
                outer = l;
            }
        }
        if (outer > 0)
            std::rotate(domain.loops.begin(), domain.loops.begin() + outer, domain.loops.begin() + outer + 1);
        return domain;
    }

    // Signed area of a graph loop's vertex polygon in the parameter domain.
    double vertex_loop_area(const RegionLoop& loop) const
    {
        double area = 0.0;
        for (const LoopArc& la : loop.arcs) {
            const auto& v = graph_.arcs[la.arc].vertices;
            double along = 0.0; // the arc's share in its own direction; walking it backwards negates it
            for (std::size_t i = 0; i + 1 < v.size(); ++i)
                along += 0.5 * cross(vertex_uv(v[i]), vertex_uv(v[i + 1]));
            area += la.reversed ? -along : along;
        }
        return area;
    }

private:
    const Vec2& vertex_uv(int vertex) const
    {
        const auto it = std::lower_bound(param_.vertices.begin(), param_.vertices.end(), vertex);
        if (it == param_.vertices.end() || *it != vertex)
            throw TopologyError("parametrize_regions: arc vertex " + std::to_string(vertex) + " is not in region " +
                                std::to_string(param_.region));
        return param_.uv[it - param_.vertices.begin()];
    }

    DomainLoop build_loop(const RegionLoop& loop) const
    {
        DomainLoop out;
        std::vector<std::optional<Vec2>> direction;
        for (const LoopArc& la : loop.arcs) {
            if (la.arc < 0 || la.arc >= static_cast<int>(graph_.arcs.size()))
                throw InvalidInput("parametrize_regions: loop refers to arc " + std::to_string(la.arc));
            const Arc& arc = graph_.arcs[la.arc];
            const ArcConstraint& c = constraints_.arcs[la.arc];
            std::vector<Vec2> polyline;
            polyline.reserve(arc.vertices.size());
            for (int v : arc.vertices)
                polyline.push_back(vertex_uv(v));
            const Bezier2 curve = fit_arc_cubic<2>(polyline, c.s);
            out.curves.push_back({la.arc, la.reversed, curve, static_cast<int>(out.points.size())});

            const int count = static_cast<int>(c.t.size());
            const double s_m = c.s.back();
            for (int k = 0; k + 1 < count; ++k) { // the last point is the next arc's first
                const int j = la.reversed ? count - 1 - k : k;
                BoundaryPoint p;
                p.sample = c.samples[j];
                if (j == 0 || j == count - 1) {
                    p.uv = vertex_uv(j == 0 ? arc.vertices.front() : arc.vertices.back());
                    direction.emplace_back();
                } else {
                    const double u = s_m > 0.0 ? c.t[j] / s_m : 0.0;
                    p.uv = curve.eval(u);
                    direction.emplace_back(la.reversed ? Vec2(-curve.d1(u)) : Vec2(curve.d1(u)));
                }
                out.points.push_back(std::move(p));
            }
        }
        assign_loop(out, options_, direction);
        return out;
    }

    const SegmentationGraph& graph_;
    const Constraints& constraints_;
    const DomainOptions& options_;
    const RegionParam& param_;
};

void check_inputs(const TriMesh& mesh, const std::vector<int>& face_region, const SegmentationGraph& graph,
                  const Constraints& constraints)
{
    if (face_region.size() != mesh.n_faces())
        throw InvalidInput("parametrize_regions: face_region has " + std::to_string(face_region.size()) +
                           " entries for " + std::to_string(mesh.n_faces()) + " faces");
    if (constraints.arcs.size() != graph.arcs.size())
        throw InvalidInput("parametrize_regions: the constraints do not belong to this graph (" +
                           std::to_string(constraints.arcs.size()) + " arcs, graph has " +
                           std::to_string(graph.arcs.size()) + ")");
    for (int r : face_region)
        if (r < 0 || r >= static_cast<int>(graph.regions.size()))
            throw InvalidInput("parametrize_regions: face label " + std::to_string(r) + " has no region in the graph");
}

#ifdef REMESH_CHECK_INVARIANTS
// The map is flip-free and every constraint point refers to a constraint (the loops' orientation is that of
// the map, checked by the param stage; the constraint polygons of very thin regions may legitimately fold).
void check_invariants(const RegionParam& param, const RegionDomain& domain, const Constraints& constraints)
{
    if (param.flipped != 0)
        throw Error("parametrize_regions: region " + std::to_string(param.region) + " has flipped triangles");
    for (const auto& loop : domain.loops)
        for (const auto& p : loop.points)
            if (p.sample < 0 || p.sample >= static_cast<int>(constraints.points.size()))
                throw Error("parametrize_regions: region " + std::to_string(param.region) +
                            " refers to a missing constraint point");
}
#endif

} // namespace

void assign_tangents(RegionDomain& domain, const DomainOptions& options)
{
    for (DomainLoop& loop : domain.loops)
        assign_loop(loop, options, {});
}

ParamResult parametrize_regions(const TriMesh& mesh, const std::vector<int>& face_region, const SegmentationGraph& graph,
                                const Constraints& constraints, const ParamOptions& options)
{
    check_inputs(mesh, face_region, graph, constraints);
    const int num_regions = static_cast<int>(graph.regions.size());
    std::vector<std::vector<int>> faces(num_regions);
    for (int f = 0; f < static_cast<int>(face_region.size()); ++f)
        faces[face_region[f]].push_back(f);

    ParamResult result;
    result.params.resize(num_regions);
    result.domains.resize(num_regions);
    std::mutex progress_mutex;
    int done = 0;
    // Earlier maps by their first face (a face is in one region of each run).
    std::unordered_map<int, const RegionParam*> earlier;
    for (const RegionParam& p : options.reuse)
        if (!p.faces.empty())
            earlier.emplace(p.faces.front(), &p);
    auto run_region = [&](int r) {
        const auto it = faces[r].empty() ? earlier.end() : earlier.find(faces[r].front());
        if (it != earlier.end() && it->second->faces == faces[r]) {
            result.params[r] = *it->second;
            result.params[r].region = r;
        } else {
            const auto local = param_detail::build_region_mesh(mesh, face_region, r, faces[r]);
            result.params[r] = param_detail::parametrize_region_mesh(local, options.lscm);
        }
        result.domains[r] = RegionDomainBuilder(graph, constraints, options.domain, result.params[r]).build();
#ifdef REMESH_CHECK_INVARIANTS
        check_invariants(result.params[r], result.domains[r], constraints);
#endif
        const std::lock_guard<std::mutex> lock(progress_mutex);
        report_progress(options.progress, "parametrization", double(++done) / num_regions);
    };
    // The dearest first: a region's map costs about its face count to the power 1.5 (a sparse factorization).
    std::vector<double> cost(num_regions, 0.0);
    for (int r = 0; r < num_regions; ++r)
        cost[r] = std::pow(static_cast<double>(faces[r].size()), 1.5);
    tbb::task_arena arena(options.threads > 0 ? options.threads : tbb::task_arena::automatic);
    arena.execute([&] { detail::run_dearest_first(cost, run_region); });
    return result;
}

} // namespace remesh
