// Cubic Bezier curves in 2D and 3D: evaluation, derivatives and arc length (used by Sections 4 and 5).
#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>

namespace remesh {

/// A cubic Bezier curve b(u) = sum_k p[k] B_k^3(u), u in [0, 1].
template <int Dim>
struct CubicBezier {
    using Point = Eigen::Matrix<double, Dim, 1>;
    std::array<Point, 4> p;

    Point eval(double u) const
    {
        const double v = 1.0 - u;
        return (v * v * v) * p[0] + (3 * v * v * u) * p[1] + (3 * v * u * u) * p[2] + (u * u * u) * p[3];
    }
    /// First derivative db/du.
    Point d1(double u) const
    {
        const double v = 1.0 - u;
        return 3 * ((v * v) * (p[1] - p[0]) + (2 * v * u) * (p[2] - p[1]) + (u * u) * (p[3] - p[2]));
    }
    /// Second derivative d2b/du2.
    Point d2(double u) const
    {
        return 6 * ((1.0 - u) * (p[2] - 2 * p[1] + p[0]) + u * (p[3] - 2 * p[2] + p[1]));
    }
    /// Arc length by composite Gauss-Legendre quadrature over `segments` pieces.
    double length(int segments = 16) const { return length_between(0.0, 1.0, segments); }
    double length_between(double u0, double u1, int segments = 16) const
    {
        static constexpr double x[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
        static constexpr double w[3] = {0.5555555555555556, 0.8888888888888888, 0.5555555555555556};
        double total = 0.0;
        const double h = (u1 - u0) / segments;
        for (int s = 0; s < segments; ++s) {
            const double a = u0 + s * h;
            for (int k = 0; k < 3; ++k)
                total += w[k] * d1(a + 0.5 * h * (x[k] + 1.0)).norm();
        }
        return total * 0.5 * h;
    }
};

using Bezier2 = CubicBezier<2>;
using Bezier3 = CubicBezier<3>;

} // namespace remesh
