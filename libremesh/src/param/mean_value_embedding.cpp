// Mean-value (Floater) maps of a region: local repair of LSCM folds, and the flip-free global embedding with holes (paper Section 4).
#include "region_mesh.h"

#include <Eigen/Sparse>

#include <cmath>
#include <numbers>

namespace remesh::param_detail {

namespace {

// The region with every hole closed by a fan around a virtual vertex at the hole's centroid.
struct ClosedDisk {
    std::vector<Vec3> points;
    std::vector<std::array<int, 3>> triangles;
};

ClosedDisk close_holes(const RegionMesh& r)
{
    ClosedDisk d{r.points, r.triangles};
    for (std::size_t h = 1; h < r.loops.size(); ++h) {
        const auto& loop = r.loops[h];
        Vec3 centroid = Vec3::Zero();
        for (int v : loop)
            centroid += r.points[v];
        const int center = static_cast<int>(d.points.size());
        d.points.push_back(centroid / static_cast<double>(loop.size()));
        // The loop walks with the region on its left, so the fan (on its right) runs against it.
        for (std::size_t i = 0; i < loop.size(); ++i)
            d.triangles.push_back({loop[(i + 1) % loop.size()], loop[i], center});
    }
    return d;
}

// Mean-value weights w_ij = (tan(a/2) + tan(b/2)) / |p_j - p_i| summed per triangle corner, plus a tiny
// uniform share so every weight stays positive (Floater's theorem needs positive weights only).
Eigen::SparseMatrix<double, Eigen::RowMajor> mean_value_weights(const ClosedDisk& d)
{
    double mean_edge = 0.0;
    for (const auto& t : d.triangles)
        mean_edge += (d.points[t[1]] - d.points[t[0]]).norm();
    mean_edge /= std::max<std::size_t>(1, d.triangles.size());
    const double floor_weight = 1e-9 / std::max(mean_edge, 1e-300);

    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(d.triangles.size() * 6);
    for (const auto& t : d.triangles)
        for (int c = 0; c < 3; ++c) {
            const int i = t[c], j = t[(c + 1) % 3], k = t[(c + 2) % 3];
            const Vec3 eij = d.points[j] - d.points[i], eik = d.points[k] - d.points[i];
            const double lij = eij.norm(), lik = eik.norm();
            double half_tan = 0.0;
            if (lij > 0.0 && lik > 0.0) {
                const double angle = std::atan2(eij.cross(eik).norm(), eij.dot(eik));
                half_tan = std::tan(0.5 * angle);
            }
            entries.emplace_back(i, j, (lij > 0.0 ? half_tan / lij : 0.0) + floor_weight);
            entries.emplace_back(i, k, (lik > 0.0 ? half_tan / lik : 0.0) + floor_weight);
        }
    Eigen::SparseMatrix<double, Eigen::RowMajor> w(static_cast<Eigen::Index>(d.points.size()),
                                                   static_cast<Eigen::Index>(d.points.size()));
    w.setFromTriplets(entries.begin(), entries.end());
    return w;
}

using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

// Solves sum_j w_ij (x_i - x_j) = 0 for the vertices with free[i] >= 0 (their unknown index), the others
// fixed at `uv`; writes the solution into uv. False if the solve fails.
bool solve_harmonic(const RowMatrix& w, const std::vector<int>& free, int num_free, std::vector<Vec2>& uv)
{
    if (num_free == 0) // every vertex is fixed (a region of one strip of triangles): nothing to solve, and
        return true;   // Eigen's SparseLU divides by zero on an empty matrix
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(num_free, 2);
    for (int i = 0; i < static_cast<int>(free.size()); ++i) {
        if (free[i] < 0)
            continue;
        double sum = 0.0;
        for (RowMatrix::InnerIterator it(w, i); it; ++it) {
            const int j = static_cast<int>(it.col());
            if (j == i)
                continue;
            sum += it.value();
            if (free[j] >= 0)
                entries.emplace_back(free[i], free[j], -it.value());
            else
                rhs.row(free[i]) += it.value() * uv[j].transpose();
        }
        entries.emplace_back(free[i], free[i], sum);
    }
    Eigen::SparseMatrix<double> a(num_free, num_free);
    a.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> solver;
    solver.compute(a);
    if (solver.info() != Eigen::Success)
        return false;
    const Eigen::MatrixX2d x = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !x.allFinite())
        return false;
    for (int i = 0; i < static_cast<int>(free.size()); ++i)
        if (free[i] >= 0)
            uv[i] = x.row(free[i]).transpose();
    return true;
}

// A flipped triangle, or one squashed to almost nothing relative to its 3D area (a repair that pulls a
// boundary vertex onto the line of its neighbours).
bool has_flip_or_sliver(const RegionMesh& r, const std::vector<Vec2>& uv)
{
    std::vector<double> area_3d(r.triangles.size());
    double total_3d = 0.0, total_2d = 0.0;
    for (std::size_t i = 0; i < r.triangles.size(); ++i) {
        const auto& t = r.triangles[i];
        area_3d[i] = 0.5 * (r.points[t[1]] - r.points[t[0]]).cross(r.points[t[2]] - r.points[t[0]]).norm();
        total_3d += area_3d[i];
        total_2d += signed_area(uv, t);
    }
    const double scale = total_3d > 0.0 ? total_2d / total_3d : 0.0;
    for (std::size_t i = 0; i < r.triangles.size(); ++i)
        if (!(signed_area(uv, r.triangles[i]) > 1e-6 * scale * area_3d[i]) || !(signed_area(uv, r.triangles[i]) > 0.0))
            return true;
    return false;
}

// The outer loop on a circle whose circumference is the loop's 3D length, spaced by 3D arc length.
std::vector<Vec2> circle_positions(const RegionMesh& r)
{
    const auto& loop = r.loops.front();
    std::vector<double> s(loop.size() + 1, 0.0);
    for (std::size_t i = 0; i < loop.size(); ++i)
        s[i + 1] = s[i] + (r.points[loop[(i + 1) % loop.size()]] - r.points[loop[i]]).norm();
    const double total = s.back();
    const double radius = total / (2.0 * std::numbers::pi);
    std::vector<Vec2> positions(loop.size());
    for (std::size_t i = 0; i < loop.size(); ++i) {
        const double angle = total > 0.0 ? 2.0 * std::numbers::pi * s[i] / total
                                         : 2.0 * std::numbers::pi * double(i) / double(loop.size());
        positions[i] = radius * Vec2(std::cos(angle), std::sin(angle));
    }
    return positions;
}

} // namespace

std::optional<std::vector<Vec2>> solve_mean_value_embedding(const RegionMesh& r)
{
    const ClosedDisk d = close_holes(r);
    const int n = static_cast<int>(d.points.size());
    std::vector<Vec2> uv(n, Vec2::Zero());
    std::vector<int> free(n, 0);
    const auto circle = circle_positions(r);
    for (std::size_t i = 0; i < r.loops.front().size(); ++i) {
        uv[r.loops.front()[i]] = circle[i];
        free[r.loops.front()[i]] = -1;
    }
    int num_free = 0;
    for (int& f : free)
        if (f >= 0)
            f = num_free++;
    if (!solve_harmonic(mean_value_weights(d), free, num_free, uv))
        return std::nullopt;
    uv.resize(r.points.size()); // drop the virtual hole centres
    return uv;
}

bool untangle(const RegionMesh& r, std::vector<Vec2>& uv)
{
    const int n = static_cast<int>(r.points.size());
    std::vector<char> boundary(n, 0);
    for (const auto& loop : r.loops)
        for (int v : loop)
            boundary[v] = 1;
    std::vector<int> valence(n, 0); // triangles at each vertex: a boundary vertex in one triangle stays put
    for (const auto& t : r.triangles)
        for (int v : t)
            ++valence[v];
    const RowMatrix w = mean_value_weights(ClosedDisk{r.points, r.triangles});
    std::vector<char> seeds(n, 0);
    for (const auto& t : r.triangles)
        if (!(signed_area(uv, t) > 0.0))
            for (int v : t)
                seeds[v] = 1;
    for (int v : boundary_crossings(r, uv))
        seeds[v] = 1;
    // Free the vertices within a growing number of rings around the defects: inner vertices only first, then
    // boundary vertices too (a fold along the region's boundary cannot be undone with its boundary fixed).
    for (bool move_boundary : {false, true})
        for (int rings : {1, 2, 4, 8, 16}) {
            std::vector<char> grown = seeds;
            for (int ring = 0; ring < rings; ++ring) {
                std::vector<char> next = grown;
                for (const auto& t : r.triangles)
                    if (grown[t[0]] || grown[t[1]] || grown[t[2]])
                        next[t[0]] = next[t[1]] = next[t[2]] = 1;
                grown.swap(next);
            }
            std::vector<int> free(n, -1);
            int num_free = 0;
            for (int i = 0; i < n; ++i)
                if (grown[i] && (!boundary[i] || (move_boundary && valence[i] > 1)))
                    free[i] = num_free++;
            if (num_free == 0 || num_free == n)
                continue;
            std::vector<Vec2> trial = uv;
            if (solve_harmonic(w, free, num_free, trial) && !has_flip_or_sliver(r, trial) && is_embedding(r, trial)) {
                uv = std::move(trial);
                return true;
            }
        }
    return false;
}

} // namespace remesh::param_detail
