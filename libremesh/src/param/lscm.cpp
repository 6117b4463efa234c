// Least-squares conformal maps (Levy et al. 2002) of single regions, solved on the normal equations, in real or complex numbers (paper Section 4).
#include "remesh/param/lscm.h"

#include "region_mesh.h"

#include "remesh/core/errors.h"

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <cmath>
#include <complex>
#include <string>

namespace remesh {

namespace param_detail {

namespace {

using Complex = std::complex<double>;

// The triangle's corners in an orthonormal frame of its plane (counter-clockwise seen from its normal side).
std::array<Vec2, 3> planar_corners(const Vec3& p0, const Vec3& p1, const Vec3& p2)
{
    const Vec3 e1 = p1 - p0, e2 = p2 - p0;
    const double l1 = e1.norm();
    const Vec3 x = e1 / l1;
    const double a = e2.dot(x);
    return {Vec2(0.0, 0.0), Vec2(l1, 0.0), Vec2(a, (e2 - a * x).norm())};
}

/// LSCM's system in the form of complex numbers: one row per triangle, sum_j W_j z_j / sqrt(2A) with
/// W_j = w_{j+2} - w_{j+1} and z = u + i v, one column per vertex not pinned (`column`), the pinned vertices' part
/// moved to the right-hand side.
struct ComplexSystem {
    std::vector<Eigen::Triplet<Complex>> entries; ///< (triangle, column, coefficient)
    Eigen::VectorXcd rhs;
};

ComplexSystem complex_system(const RegionMesh& r, const std::vector<int>& column, const std::vector<Complex>& pinned)
{
    ComplexSystem system;
    system.entries.reserve(r.triangles.size() * 3);
    system.rhs = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(r.triangles.size()));
    for (std::size_t f = 0; f < r.triangles.size(); ++f) {
        const auto& t = r.triangles[f];
        const auto w = planar_corners(r.points[t[0]], r.points[t[1]], r.points[t[2]]);
        const double twice_area = w[1].x() * w[2].y();
        if (!(twice_area > 0.0) || !std::isfinite(twice_area))
            continue; // a degenerate triangle constrains nothing
        const double scale = 1.0 / std::sqrt(twice_area);
        for (int j = 0; j < 3; ++j) {
            const Vec2 wj = (w[(j + 2) % 3] - w[(j + 1) % 3]) * scale;
            const Complex coefficient(wj.x(), wj.y());
            if (const int col = column[t[j]]; col >= 0)
                system.entries.emplace_back(static_cast<int>(f), col, coefficient);
            else
                system.rhs[static_cast<Eigen::Index>(f)] -= coefficient * pinned[t[j]];
        }
    }
    return system;
}

/// Solves the normal equations A^H A z = A^H b in complex numbers: the Hermitian matrix of one unknown per vertex.
std::optional<Eigen::VectorXcd> solve_complex(const ComplexSystem& system, int unknowns)
{
    Eigen::SparseMatrix<Complex> a(system.rhs.size(), unknowns);
    a.setFromTriplets(system.entries.begin(), system.entries.end());
    const Eigen::SparseMatrix<Complex> normal = a.adjoint() * a;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<Complex>> solver(normal);
    if (solver.info() != Eigen::Success)
        return std::nullopt;
    Eigen::VectorXcd x = solver.solve(a.adjoint() * system.rhs);
    if (solver.info() != Eigen::Success || !x.allFinite())
        return std::nullopt;
    return x;
}

/// The same normal equations in real numbers, u and v of every vertex side by side: Re(W z) = a u - b v and
/// Im(W z) = b u + a v for W = a + i b give two rows per triangle and 2 x 2 blocks per entry.
std::optional<Eigen::VectorXcd> solve_real(const ComplexSystem& system, int unknowns)
{
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(system.entries.size() * 4);
    for (const auto& e : system.entries) {
        const double a = e.value().real(), b = e.value().imag();
        const int row = 2 * e.row(), col = 2 * e.col();
        entries.emplace_back(row, col, a);
        entries.emplace_back(row, col + 1, -b);
        entries.emplace_back(row + 1, col, b);
        entries.emplace_back(row + 1, col + 1, a);
    }
    Eigen::VectorXd rhs(2 * system.rhs.size());
    for (Eigen::Index f = 0; f < system.rhs.size(); ++f)
        rhs.segment<2>(2 * f) = Eigen::Vector2d(system.rhs[f].real(), system.rhs[f].imag());
    Eigen::SparseMatrix<double> a(rhs.size(), 2 * unknowns);
    a.setFromTriplets(entries.begin(), entries.end());
    const Eigen::SparseMatrix<double> normal = a.transpose() * a;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
    if (solver.info() != Eigen::Success)
        return std::nullopt;
    const Eigen::VectorXd x = solver.solve(a.transpose() * rhs);
    if (solver.info() != Eigen::Success || !x.allFinite())
        return std::nullopt;
    Eigen::VectorXcd z(unknowns);
    for (int i = 0; i < unknowns; ++i)
        z[i] = Complex(x[2 * i], x[2 * i + 1]);
    return z;
}

} // namespace

std::optional<std::vector<Vec2>> solve_lscm(const RegionMesh& r, int pin_a, int pin_b, int complex_above)
{
    const int n = static_cast<int>(r.vertices.size());
    if (pin_a == pin_b || n < 3)
        return std::nullopt;
    // Pinned values: pin_a at the origin, pin_b at its 3D distance on the u axis.
    std::vector<Complex> pinned(n, Complex(0.0));
    pinned[pin_b] = Complex((r.points[pin_b] - r.points[pin_a]).norm(), 0.0);
    std::vector<int> column(n, -1); // vertex -> unknown
    int unknowns = 0;
    for (int i = 0; i < n; ++i)
        if (i != pin_a && i != pin_b)
            column[i] = unknowns++;
    const ComplexSystem system = complex_system(r, column, pinned);
    const auto z = n > complex_above ? solve_complex(system, unknowns) : solve_real(system, unknowns);
    if (!z)
        return std::nullopt;
    std::vector<Vec2> uv(n);
    for (int i = 0; i < n; ++i) {
        const Complex value = column[i] >= 0 ? (*z)[column[i]] : pinned[i];
        uv[i] = Vec2(value.real(), value.imag());
    }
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
