// Floater's mean-value embedding of a region with holes: the flip-free fallback where LSCM folds (paper Section 4).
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
Eigen::SparseMatrix<double> mean_value_weights(const ClosedDisk& d)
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
    Eigen::SparseMatrix<double> w(static_cast<Eigen::Index>(d.points.size()), static_cast<Eigen::Index>(d.points.size()));
    w.setFromTriplets(entries.begin(), entries.end());
    return w;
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
    std::vector<int> fixed(n, -1);
    const auto circle = circle_positions(r);
    for (std::size_t i = 0; i < r.loops.front().size(); ++i)
        fixed[r.loops.front()[i]] = static_cast<int>(i);

    // Row i: sum_j w_ij (x_i - x_j) = 0 for a free vertex, x_i = circle position for a fixed one.
    const Eigen::SparseMatrix<double> w = mean_value_weights(d);
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(n, 2);
    for (int i = 0; i < n; ++i) {
        if (fixed[i] >= 0) {
            entries.emplace_back(i, i, 1.0);
            rhs.row(i) = circle[fixed[i]].transpose();
        }
    }
    const Eigen::SparseMatrix<double, Eigen::RowMajor> rows = w;
    for (int i = 0; i < n; ++i) {
        if (fixed[i] >= 0)
            continue;
        double sum = 0.0;
        for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(rows, i); it; ++it) {
            if (it.col() == i)
                continue;
            entries.emplace_back(i, static_cast<int>(it.col()), -it.value());
            sum += it.value();
        }
        entries.emplace_back(i, i, sum);
    }
    Eigen::SparseMatrix<double> a(n, n);
    a.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> solver;
    solver.compute(a);
    if (solver.info() != Eigen::Success)
        return std::nullopt;
    const Eigen::MatrixX2d x = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !x.allFinite())
        return std::nullopt;
    std::vector<Vec2> uv(r.points.size());
    for (std::size_t i = 0; i < uv.size(); ++i)
        uv[i] = x.row(static_cast<Eigen::Index>(i)).transpose();
    return uv;
}

} // namespace remesh::param_detail
