// NearSurface: a uniform grid of a mesh's triangles for queries within a radius (the defect reduction's bound to the input, beyond the paper's Section 7).
#include "remesh/meshing/near_surface.h"

#include "remesh/core/errors.h"
#include "remesh/core/math.h"

#include <algorithm>
#include <cmath>

namespace remesh {

double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
    // The closest point by the Voronoi regions of the triangle's corners, edges and face.
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0)
        return ap.norm();
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3)
        return bp.norm();
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
        return (p - (a + ab * (d1 / (d1 - d3)))).norm();
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6)
        return cp.norm();
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
        return (p - (a + ac * (d2 / (d2 - d6)))).norm();
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
        return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
    const double sum = va + vb + vc;
    if (!(sum > 0.0)) // degenerate: the nearest corner
        return std::min({ap.norm(), bp.norm(), cp.norm()});
    return (p - (a + ab * (vb / sum) + ac * (vc / sum))).norm();
}

namespace {

std::vector<std::array<Vec3, 3>> mesh_triangles(const TriMesh& mesh)
{
    std::vector<std::array<Vec3, 3>> triangles;
    triangles.reserve(mesh.n_faces());
    for (auto f : mesh.faces()) {
        std::array<Vec3, 3> t;
        int k = 0;
        for (auto v : mesh.fv_range(f))
            if (k < 3)
                t[k++] = to_eigen(mesh.point(v));
        if (k == 3)
            triangles.push_back(t);
    }
    return triangles;
}

} // namespace

NearSurface::NearSurface(const TriMesh& mesh, double radius) : NearSurface(mesh_triangles(mesh), radius) {}

NearSurface::NearSurface(std::vector<std::array<Vec3, 3>> triangles, double radius) : radius_(radius)
{
    if (!(radius > 0.0) || !std::isfinite(radius))
        throw InvalidInput("NearSurface: the radius must be positive and finite");
    build(std::move(triangles));
}

void NearSurface::build(std::vector<std::array<Vec3, 3>> triangles)
{
    double edges = 0.0;
    std::size_t kept = 0; // the triangles with an area, moved to the front in their order
    normals_.reserve(triangles.size());
    for (const auto& t : triangles) {
        const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
        if (!(n.norm() > 0.0))
            continue; // no area: no normal, and the triangles around it cover its points
        triangles[kept++] = t;
        normals_.push_back(n.normalized());
        edges += (t[1] - t[0]).norm() + (t[2] - t[1]).norm() + (t[0] - t[2]).norm();
    }
    triangles.resize(kept);
    triangles_ = std::move(triangles);
    if (triangles_.empty())
        return;
    // Cells as wide as the radius, or as the mean edge where the triangles are larger.
    cell_ = std::max(radius_, edges / (3.0 * static_cast<double>(triangles_.size())));
    origin_ = triangles_[0][0];
    for (const auto& t : triangles_)
        for (const Vec3& p : t)
            origin_ = origin_.cwiseMin(p);
    for (int i = 0; i < static_cast<int>(triangles_.size()); ++i) {
        const auto& t = triangles_[i];
        const Vec3 lo = t[0].cwiseMin(t[1]).cwiseMin(t[2]), hi = t[0].cwiseMax(t[1]).cwiseMax(t[2]);
        const auto a = cell_of(lo), b = cell_of(hi);
        if (b[0] - a[0] > 4 || b[1] - a[1] > 4 || b[2] - a[2] > 4) {
            large_.push_back(i);
            continue;
        }
        for (std::int64_t x = a[0]; x <= b[0]; ++x)
            for (std::int64_t y = a[1]; y <= b[1]; ++y)
                for (std::int64_t z = a[2]; z <= b[2]; ++z)
                    cells_[key({x, y, z})].push_back(i);
    }
}

std::array<std::int64_t, 3> NearSurface::cell_of(const Vec3& p) const
{
    const Vec3 q = (p - origin_) / cell_;
    return {static_cast<std::int64_t>(std::floor(q.x())), static_cast<std::int64_t>(std::floor(q.y())),
            static_cast<std::int64_t>(std::floor(q.z()))};
}

std::uint64_t NearSurface::key(const std::array<std::int64_t, 3>& cell)
{
    // 21 bits per axis. Cells further out alias others, which costs time but no answer: distances are exact.
    std::uint64_t k = 0;
    for (std::int64_t c : cell)
        k = (k << 21) | (static_cast<std::uint64_t>(c + (1 << 20)) & ((1u << 21) - 1));
    return k;
}

template <class Visit> bool NearSurface::for_each_near(const Vec3& p, Visit&& visit) const
{
    if (triangles_.empty() || !p.allFinite())
        return false;
    const auto in_cell = [&](const std::array<std::int64_t, 3>& cell) {
        const auto it = cells_.find(key(cell));
        if (it != cells_.end())
            for (int i : it->second)
                if (visit(i))
                    return true;
        return false;
    };
    const auto home = cell_of(p);
    if (in_cell(home))
        return true;
    const auto a = cell_of(p - Vec3::Constant(radius_)), b = cell_of(p + Vec3::Constant(radius_));
    if (b[0] - a[0] <= 2 && b[1] - a[1] <= 2 && b[2] - a[2] <= 2) // always, but for points far off the grid
        for (std::int64_t x = a[0]; x <= b[0]; ++x)
            for (std::int64_t y = a[1]; y <= b[1]; ++y)
                for (std::int64_t z = a[2]; z <= b[2]; ++z)
                    if (std::array<std::int64_t, 3>{x, y, z} != home && in_cell({x, y, z}))
                        return true;
    for (int i : large_)
        if (visit(i))
            return true;
    return false;
}

std::optional<Vec3> NearSurface::normal_within(const Vec3& p) const
{
    double best = radius_;
    int closest = -1;
    for_each_near(p, [&](int i) {
        const auto& t = triangles_[i];
        const double d = point_triangle_distance(p, t[0], t[1], t[2]);
        if (d <= best) {
            best = d;
            closest = i;
        }
        return false;
    });
    if (closest < 0)
        return std::nullopt;
    return normals_[closest];
}

bool NearSurface::within(const Vec3& p, double r) const
{
    r = std::min(r, radius_);
    return for_each_near(p, [&](int i) {
        const auto& t = triangles_[i];
        return point_triangle_distance(p, t[0], t[1], t[2]) <= r;
    });
}

} // namespace remesh
