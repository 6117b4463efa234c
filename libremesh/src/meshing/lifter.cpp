// Lifting of parameter positions to 3D through a region's parameter triangles, with a uniform grid for point location (paper Section 7).
#include "remesh/core/errors.h"
#include "remesh/meshing/lifter.h"
#include "remesh/core/math.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace remesh {
namespace {


/// Squared distance from q to the segment [a, b].
double segment_distance2(const Vec2& q, const Vec2& a, const Vec2& b)
{
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab - q).squaredNorm();
}

} // namespace

struct RegionLifter::Impl {
    std::vector<std::array<Vec2, 3>> uv;  ///< parameter triangle corners
    std::vector<std::array<Vec3, 3>> xyz; ///< their 3D mesh vertices
    std::vector<std::vector<int>> cells;  ///< triangles overlapping each grid cell (by bounding box)
    Vec2 origin = Vec2::Zero();
    double cell = 1.0;
    int nx = 1, ny = 1;

    // Clamped in floating point first: a far-away query must not overflow the int conversion.
    int cell_x(double x) const { return int(std::clamp(std::floor((x - origin.x()) / cell), 0.0, double(nx - 1))); }
    int cell_y(double y) const { return int(std::clamp(std::floor((y - origin.y()) / cell), 0.0, double(ny - 1))); }

    /// Barycentric coordinates of q in triangle t (they extrapolate outside it).
    Vec3 barycentric(int t, const Vec2& q) const
    {
        const auto& [a, b, c] = uv[t];
        const double area = cross2(b - a, c - a);
        const double wb = cross2(q - a, c - a) / area, wc = cross2(b - a, q - a) / area;
        return {1.0 - wb - wc, wb, wc};
    }

    /// Squared distance from q to triangle t (0 inside).
    double distance2(int t, const Vec2& q) const
    {
        const Vec3 w = barycentric(t, q);
        if (w.minCoeff() >= 0)
            return 0.0;
        const auto& [a, b, c] = uv[t];
        return std::min({segment_distance2(q, a, b), segment_distance2(q, b, c), segment_distance2(q, c, a)});
    }

    /// The triangle containing q, or else the closest: rings of grid cells around q's (clamped) cell until
    /// no unvisited cell can hold a closer triangle.
    int locate(const Vec2& q) const
    {
        const int cx = cell_x(q.x()), cy = cell_y(q.y());
        int best = -1;
        double best_d2 = std::numeric_limits<double>::infinity();
        const int max_ring = std::max(nx, ny);
        for (int ring = 0; ring <= max_ring; ++ring) {
            for (int y = cy - ring; y <= cy + ring; ++y)
                for (int x = cx - ring; x <= cx + ring; ++x) {
                    if (std::max(std::abs(x - cx), std::abs(y - cy)) != ring || x < 0 || y < 0 || x >= nx || y >= ny)
                        continue;
                    for (int t : cells[std::size_t(y) * nx + x]) {
                        const double d2 = distance2(t, q);
                        if (d2 < best_d2 || (d2 == best_d2 && t < best))
                            best = t, best_d2 = d2;
                    }
                }
            // Cells of the next ring are at least ring * cell away from q (also when q lies outside the grid).
            if (best >= 0 && best_d2 <= (ring * cell) * (ring * cell))
                break;
        }
        return best;
    }
};

RegionLifter::RegionLifter(const TriMesh& mesh, const RegionParam& param)
{
    auto impl = std::make_shared<Impl>();
    if (param.triangles.empty())
        throw InvalidInput("RegionLifter: region " + std::to_string(param.region) + " has no parameter triangles");
    Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    double edge_sum = 0.0;
    for (const auto& tri : param.triangles) {
        std::array<Vec2, 3> t2;
        std::array<Vec3, 3> t3;
        for (int k = 0; k < 3; ++k) {
            if (tri[k] < 0 || tri[k] >= int(param.uv.size()) || tri[k] >= int(param.vertices.size()))
                throw InvalidInput("RegionLifter: triangle vertex out of range");
            const int v = param.vertices[tri[k]];
            if (v < 0 || v >= int(mesh.n_vertices()))
                throw InvalidInput("RegionLifter: mesh vertex out of range");
            t2[k] = param.uv[tri[k]];
            t3[k] = to_eigen(mesh.point(TriMesh::VertexHandle(v)));
            lo = lo.cwiseMin(t2[k]);
            hi = hi.cwiseMax(t2[k]);
        }
        if (!(std::abs(cross2(t2[1] - t2[0], t2[2] - t2[0])) > 0))
            continue; // a degenerate parameter triangle has no barycentric coordinates
        edge_sum += (t2[1] - t2[0]).norm() + (t2[2] - t2[1]).norm() + (t2[0] - t2[2]).norm();
        impl->uv.push_back(t2);
        impl->xyz.push_back(t3);
    }
    if (impl->uv.empty() || !lo.allFinite() || !hi.allFinite())
        throw InvalidInput("RegionLifter: region " + std::to_string(param.region) + " has only degenerate parameter triangles");
    // About one triangle per cell: cell size near the mean edge length, capped so the grid stays small.
    const Vec2 extent = hi - lo;
    const double mean_edge = edge_sum / (3.0 * impl->uv.size());
    const double cap = std::max(extent.x(), extent.y()) / 512.0;
    impl->cell = std::max({mean_edge, cap, 1e-300});
    impl->origin = lo;
    impl->nx = std::max(1, int(std::ceil(extent.x() / impl->cell)));
    impl->ny = std::max(1, int(std::ceil(extent.y() / impl->cell)));
    impl->cells.assign(std::size_t(impl->nx) * impl->ny, {});
    for (int t = 0; t < int(impl->uv.size()); ++t) {
        const auto& [a, b, c] = impl->uv[t];
        const int x0 = impl->cell_x(std::min({a.x(), b.x(), c.x()})), x1 = impl->cell_x(std::max({a.x(), b.x(), c.x()}));
        const int y0 = impl->cell_y(std::min({a.y(), b.y(), c.y()})), y1 = impl->cell_y(std::max({a.y(), b.y(), c.y()}));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                impl->cells[std::size_t(y) * impl->nx + x].push_back(t);
    }
    impl_ = std::move(impl);
}

Vec3 RegionLifter::lift(const Vec2& uv) const
{
    if (!uv.allFinite())
        throw InvalidInput("RegionLifter::lift: non-finite parameter position");
    const int t = impl_->locate(uv);
    const Vec3 w = impl_->barycentric(t, uv);
    const auto& p = impl_->xyz[t];
    return w[0] * p[0] + w[1] * p[1] + w[2] * p[2];
}

} // namespace remesh
