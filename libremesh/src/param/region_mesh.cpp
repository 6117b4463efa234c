// A region as a local triangle mesh: local indexing, boundary loops, pin choice and distortion measures (paper Section 4).
#include "region_mesh.h"

#include "remesh/core/errors.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace remesh::param_detail {

namespace {

bool in_region(const TriMesh& mesh, const std::vector<int>& face_region, int region, TriMesh::HalfedgeHandle h)
{
    const auto f = mesh.face_handle(h);
    return f.is_valid() && face_region[f.idx()] == region;
}

int local_index(const RegionMesh& r, int vertex)
{
    const auto it = std::lower_bound(r.vertices.begin(), r.vertices.end(), vertex);
    return static_cast<int>(it - r.vertices.begin());
}

double loop_length(const RegionMesh& r, const std::vector<int>& loop)
{
    double length = 0.0;
    for (std::size_t i = 0; i < loop.size(); ++i)
        length += (r.points[loop[(i + 1) % loop.size()]] - r.points[loop[i]]).norm();
    return length;
}

// Walks every boundary loop of the region: halfedges of its faces whose opposite face lies outside it.
std::vector<std::vector<int>> boundary_loops(const TriMesh& mesh, const std::vector<int>& face_region,
                                             const RegionMesh& r)
{
    auto is_boundary = [&](TriMesh::HalfedgeHandle h) {
        return !in_region(mesh, face_region, r.region, mesh.opposite_halfedge_handle(h));
    };
    // The boundary halfedge that follows h around the region: rotate about h's end through region faces.
    auto next_boundary = [&](TriMesh::HalfedgeHandle h) {
        TriMesh::HalfedgeHandle g = mesh.next_halfedge_handle(h);
        while (!is_boundary(g))
            g = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(g));
        return g;
    };
    std::vector<char> visited(mesh.n_halfedges(), 0);
    std::vector<std::vector<int>> loops;
    for (int f : r.faces)
        for (auto h : mesh.fh_range(TriMesh::FaceHandle(f))) {
            if (visited[h.idx()] || !is_boundary(h))
                continue;
            std::vector<int> loop;
            for (TriMesh::HalfedgeHandle g = h; !visited[g.idx()]; g = next_boundary(g)) {
                visited[g.idx()] = 1;
                loop.push_back(local_index(r, mesh.from_vertex_handle(g).idx()));
            }
            loops.push_back(std::move(loop));
        }
    std::vector<double> length(loops.size());
    for (std::size_t i = 0; i < loops.size(); ++i)
        length[i] = loop_length(r, loops[i]);
    std::vector<std::size_t> order(loops.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return length[a] > length[b]; });
    std::vector<std::vector<int>> sorted;
    for (std::size_t i : order)
        sorted.push_back(std::move(loops[i]));
    return sorted;
}

// Singular values of the 2x2 Jacobian of a triangle's map from its 3D frame to the plane: returns
// (|J|_F^2, det J).
std::array<double, 2> jacobian_invariants(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec2& q0, const Vec2& q1,
                                          const Vec2& q2)
{
    const Vec3 e1 = p1 - p0, e2 = p2 - p0;
    const double l1 = e1.norm();
    const Vec3 x = e1 / l1;
    const double a = e2.dot(x), b = (e2 - a * x).norm(); // p2 in the frame: (a, b); p1: (l1, 0)
    Eigen::Matrix2d w, q;
    w << l1, a, 0.0, b;
    q.col(0) = q1 - q0;
    q.col(1) = q2 - q0;
    const Eigen::Matrix2d j = q * w.inverse();
    return {j.squaredNorm(), j.determinant()};
}

} // namespace

RegionMesh build_region_mesh(const TriMesh& mesh, const std::vector<int>& face_region, int region,
                             std::vector<int> faces)
{
    RegionMesh r;
    r.region = region;
    r.faces = std::move(faces);
    if (r.faces.empty())
        throw InvalidInput("lscm: region " + std::to_string(region) + " has no faces");
    for (int f : r.faces)
        for (auto v : mesh.fv_range(TriMesh::FaceHandle(f)))
            r.vertices.push_back(v.idx());
    std::sort(r.vertices.begin(), r.vertices.end());
    r.vertices.erase(std::unique(r.vertices.begin(), r.vertices.end()), r.vertices.end());
    for (int v : r.vertices)
        r.points.push_back(to_eigen(mesh.point(TriMesh::VertexHandle(v))));
    for (int f : r.faces) {
        std::array<int, 3> t{};
        int k = 0;
        for (auto v : mesh.fv_range(TriMesh::FaceHandle(f)))
            t[k++] = local_index(r, v.idx());
        r.triangles.push_back(t);
    }
    r.loops = boundary_loops(mesh, face_region, r);
    if (r.loops.empty())
        throw TopologyError("lscm: region " + std::to_string(region) + " has no boundary (a closed surface)");
    return r;
}

std::array<int, 2> far_apart_boundary_pair(const RegionMesh& r)
{
    auto farthest_from = [&](int from) {
        int best = from;
        double best_d = -1.0;
        for (const auto& loop : r.loops)
            for (int v : loop) {
                const double d = (r.points[v] - r.points[from]).squaredNorm();
                if (d > best_d) {
                    best_d = d;
                    best = v;
                }
            }
        return best;
    };
    const int a = farthest_from(r.loops.front().front());
    return {a, farthest_from(a)};
}

double signed_area(const std::vector<Vec2>& uv, const std::array<int, 3>& t)
{
    const Vec2 e1 = uv[t[1]] - uv[t[0]], e2 = uv[t[2]] - uv[t[0]];
    return 0.5 * (e1.x() * e2.y() - e1.y() * e2.x());
}

void measure(const RegionMesh& r, RegionParam& param, const LscmOptions& options)
{
    double total_3d = 0.0, total_2d = 0.0;
    std::vector<double> area_3d(r.triangles.size()), area_2d(r.triangles.size());
    for (std::size_t i = 0; i < r.triangles.size(); ++i) {
        const auto& t = r.triangles[i];
        area_3d[i] = 0.5 * (r.points[t[1]] - r.points[t[0]]).cross(r.points[t[2]] - r.points[t[0]]).norm();
        area_2d[i] = signed_area(param.uv, t);
        total_3d += area_3d[i];
        total_2d += area_2d[i];
    }
    const double flip_threshold = options.flip_tolerance * std::abs(total_2d) / std::max<std::size_t>(1, r.triangles.size());
    double angle = 0.0, area = 0.0, weight = 0.0;
    param.flipped = 0;
    for (std::size_t i = 0; i < r.triangles.size(); ++i) {
        if (area_2d[i] <= flip_threshold)
            ++param.flipped;
        if (!(area_3d[i] > 0.0) || !(area_2d[i] > 0.0))
            continue; // degenerate in 3D, or flipped: counted above, no finite distortion
        const auto& t = r.triangles[i];
        const auto [frobenius2, det] = jacobian_invariants(r.points[t[0]], r.points[t[1]], r.points[t[2]], param.uv[t[0]],
                                                           param.uv[t[1]], param.uv[t[2]]);
        angle += area_3d[i] * (frobenius2 / (2.0 * std::abs(det)) - 1.0);
        area += area_3d[i] * std::abs(std::log(area_2d[i] / area_3d[i] * total_3d / total_2d));
        weight += area_3d[i];
    }
    param.angle_distortion = weight > 0.0 ? angle / weight : 0.0;
    param.area_distortion = weight > 0.0 ? area / weight : 0.0;
}

RegionParam parametrize_region_mesh(const RegionMesh& r, const LscmOptions& options)
{
    RegionParam lscm;
    lscm.region = r.region;
    lscm.faces = r.faces;
    lscm.vertices = r.vertices;
    lscm.triangles = r.triangles;
    RegionParam fallback = lscm;

    if (!options.force_fallback) {
        const auto pins = far_apart_boundary_pair(r);
        if (auto uv = solve_lscm(r, pins[0], pins[1], options.complex_above)) {
            double total = 0.0;
            for (const auto& t : r.triangles)
                total += signed_area(*uv, t);
            if (total < 0.0) // came out clockwise: mirror the whole map
                for (auto& p : *uv)
                    p.x() = -p.x();
            lscm.uv = std::move(*uv);
            measure(r, lscm, options);
            if (lscm.flipped == 0 && is_embedding(r, lscm.uv))
                return lscm;
            if (untangle(r, lscm.uv)) {
                lscm.repaired = true;
                measure(r, lscm, options);
                return lscm;
            }
        }
    }
    if (auto uv = solve_mean_value_embedding(r)) {
        fallback.uv = std::move(*uv);
        fallback.fallback = true;
        measure(r, fallback, options);
    }
    // The mean-value map embeds every disk with holes; a region that is not one (a pinched boundary) may
    // still flip there, and then a flip-free LSCM (even one overlapping itself) is the lesser evil.
    const bool have_lscm = !lscm.uv.empty(), have_fallback = !fallback.uv.empty();
    if (!have_lscm && !have_fallback)
        throw SolverFailure("lscm: region " + std::to_string(r.region) + " could not be mapped to the plane");
    RegionParam& best = (!have_fallback || (have_lscm && lscm.flipped < fallback.flipped)) ? lscm : fallback;
    best.embedding = best.flipped == 0 && is_embedding(r, best.uv);
    return std::move(best);
}

} // namespace remesh::param_detail
