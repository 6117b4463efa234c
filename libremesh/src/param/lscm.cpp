// Least-squares conformal maps (Levy et al. 2002) of single regions, solved on the normal equations (paper Section 4).
#include "remesh/param/lscm.h"

#include "region_mesh.h"

#include "remesh/core/errors.h"

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <cmath>
#include <string>

namespace remesh {

namespace param_detail {

namespace {

// The triangle's corners in an orthonormal frame of its plane (counter-clockwise seen from its normal side).
std::array<Vec2, 3> planar_corners(const Vec3& p0, const Vec3& p1, const Vec3& p2)
{
    const Vec3 e1 = p1 - p0, e2 = p2 - p0;
    const double l1 = e1.norm();
    const Vec3 x = e1 / l1;
    const double a = e2.dot(x);
    return {Vec2(0.0, 0.0), Vec2(l1, 0.0), Vec2(a, (e2 - a * x).norm())};
}

} // namespace

std::optional<std::vector<Vec2>> solve_lscm(const RegionMesh& r, int pin_a, int pin_b)
{
    const int n = static_cast<int>(r.vertices.size());
    if (pin_a == pin_b || n < 3)
        return std::nullopt;
    // Pinned values: pin_a at the origin, pin_b at its 3D distance on the u axis.
    std::vector<Vec2> pinned(n, Vec2::Zero());
    pinned[pin_b] = Vec2((r.points[pin_b] - r.points[pin_a]).norm(), 0.0);
    std::vector<int> column(2 * n, -1); // variable (u_i = 2i, v_i = 2i + 1) -> free column
    int free = 0;
    for (int i = 0; i < n; ++i)
        if (i != pin_a && i != pin_b) {
            column[2 * i] = free++;
            column[2 * i + 1] = free++;
        }

    // Two rows per triangle: Re and Im of sum_j W_j (u_j + i v_j) / sqrt(2A), W_j = w_{j+2} - w_{j+1}.
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(r.triangles.size() * 12);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * static_cast<Eigen::Index>(r.triangles.size()));
    for (std::size_t f = 0; f < r.triangles.size(); ++f) {
        const auto& t = r.triangles[f];
        const auto w = planar_corners(r.points[t[0]], r.points[t[1]], r.points[t[2]]);
        const double twice_area = w[1].x() * w[2].y();
        if (!(twice_area > 0.0) || !std::isfinite(twice_area))
            continue; // a degenerate triangle constrains nothing
        const double scale = 1.0 / std::sqrt(twice_area);
        const int row = 2 * static_cast<int>(f);
        for (int j = 0; j < 3; ++j) {
            const Vec2 wj = (w[(j + 2) % 3] - w[(j + 1) % 3]) * scale;
            const int v = t[j];
            // Re row: a u - b v; Im row: b u + a v.
            const double coef[2][2] = {{wj.x(), -wj.y()}, {wj.y(), wj.x()}};
            for (int k = 0; k < 2; ++k)
                for (int c = 0; c < 2; ++c) {
                    const int col = column[2 * v + c];
                    if (col >= 0)
                        entries.emplace_back(row + k, col, coef[k][c]);
                    else
                        rhs[row + k] -= coef[k][c] * pinned[v][c];
                }
        }
    }
    Eigen::SparseMatrix<double> a(rhs.size(), free);
    a.setFromTriplets(entries.begin(), entries.end());
    const Eigen::SparseMatrix<double> normal = a.transpose() * a;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
    if (solver.info() != Eigen::Success)
        return std::nullopt;
    const Eigen::VectorXd x = solver.solve(a.transpose() * rhs);
    if (solver.info() != Eigen::Success || !x.allFinite())
        return std::nullopt;

    std::vector<Vec2> uv = pinned;
    for (int i = 0; i < n; ++i)
        for (int c = 0; c < 2; ++c)
            if (column[2 * i + c] >= 0)
                uv[i][c] = x[column[2 * i + c]];
    return uv;
}

} // namespace param_detail

RegionParam lscm_region(const TriMesh& mesh, const std::vector<int>& face_region, int region, const LscmOptions& options)
{
    if (face_region.size() != mesh.n_faces())
        throw InvalidInput("lscm_region: face_region has " + std::to_string(face_region.size()) + " entries for " +
                           std::to_string(mesh.n_faces()) + " faces");
    std::vector<int> faces;
    for (int f = 0; f < static_cast<int>(face_region.size()); ++f)
        if (face_region[f] == region)
            faces.push_back(f);
    const auto r = param_detail::build_region_mesh(mesh, face_region, region, std::move(faces));
    return param_detail::parametrize_region_mesh(r, options);
}

} // namespace remesh
