// Bending energy of planar cubics and the minimum bending energy cubic between two clamped end points (paper Section 5).
#include "bending.h"
#include "plane_geometry.h"
#include "remesh/candidates/candidates.h"
#include "remesh/core/errors.h"
#include "remesh/core/math.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace remesh {
namespace {

using candidates_detail::segments_intersect;


/// The integrand cross(b', b'')^2 / |b'|^5 of the bending energy at u.
double curvature_density(const Bezier2& b, double u)
{
    const Vec2 d1 = b.d1(u);
    const double c = cross2(d1, b.d2(u));
    const double s2 = d1.squaredNorm();
    if (c == 0.0)
        return 0.0;
    if (s2 == 0.0)
        return kInf;
    return c * c / (s2 * s2 * std::sqrt(s2));
}

/// Five-point Gauss-Legendre rule on [a, b].
double gauss5(const Bezier2& b, double a, double c)
{
    static constexpr double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
    static constexpr double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                                    0.2369268850561891};
    const double h = 0.5 * (c - a), m = 0.5 * (c + a);
    double total = 0.0;
    for (int k = 0; k < 5; ++k)
        total += w[k] * curvature_density(b, m + h * x[k]);
    return total * h;
}

/// Adaptive bisection of the 5-point rule; `budget` caps the number of subdivisions, so a (near) cusp,
/// where the integrand is not integrable, costs bounded work.
double adaptive_gauss(const Bezier2& b, double a, double c, double whole, double tol, int depth, int& budget)
{
    const double m = 0.5 * (a + c);
    const double left = gauss5(b, a, m), right = gauss5(b, m, c);
    if (!std::isfinite(left + right))
        return kInf;
    if (depth <= 0 || budget <= 0 || std::abs(left + right - whole) <= tol)
        return left + right;
    --budget;
    return adaptive_gauss(b, a, m, left, 0.5 * tol, depth - 1, budget) +
           adaptive_gauss(b, m, c, right, 0.5 * tol, depth - 1, budget);
}

// ---------------------------------------------------------------------------------------------------------------
// The minimization, in a normalized frame: c_a at the origin, |c_a - c_b| = 1, so lambda and mu are dimensionless
// and the energy is the true energy times |c_a - c_b|.

/// Composite 4-point Gauss-Legendre nodes on breakpoints graded towards both ends (where small lambda or mu
/// concentrate the curvature). Smooth in (lambda, mu), unlike an adaptive rule, so its gradient is exact.
/// Per node, as one array per quantity (so that the terms of all nodes are computed side by side): the weight,
/// the Bernstein factors of b' and b'' on the control legs, and the derivatives of b' and b'' with respect to
/// lambda (along q_a) and mu (along q_b).
struct GradedRule {
    static constexpr int kSegments = 12;
    static constexpr int kNodes = 4 * kSegments;
    using Column = std::array<double, kNodes>;
    Column w{}, a1{}, a2{}, a3{}, b1{}, b2{}, d1l{}, d2l{}, d1m{}, d2m{};
    GradedRule()
    {
        static constexpr double breaks[kSegments + 1] = {0.0, 0.01, 0.03, 0.07, 0.15, 0.3, 0.5, 0.7, 0.85, 0.93, 0.97, 0.99, 1.0};
        static constexpr double x[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
        static constexpr double wx[4] = {0.3478548451374539, 0.6521451548625461, 0.6521451548625461, 0.3478548451374539};
        for (int s = 0; s < kSegments; ++s) {
            const double h = 0.5 * (breaks[s + 1] - breaks[s]), m = 0.5 * (breaks[s + 1] + breaks[s]);
            for (int k = 0; k < 4; ++k) {
                const double u = m + h * x[k], v = 1.0 - u;
                const int i = 4 * s + k;
                w[i] = h * wx[k];
                a1[i] = 3 * v * v;
                a2[i] = 6 * u * v;
                a3[i] = 3 * u * u;
                b1[i] = 6 * v;
                b2[i] = 6 * u;
                d1l[i] = 3 * v * (1 - 3 * u);
                d2l[i] = 6 * (3 * u - 2);
                d1m[i] = 3 * u * (2 - 3 * u);
                d2m[i] = 6 * (1 - 3 * u);
            }
        }
    }
};

const GradedRule& graded_rule()
{
    static const GradedRule rule; // immutable quadrature table, not state
    return rule;
}

struct EnergyGrad {
    double e = kInf;
    Vec2 g = Vec2::Zero();
};

class CubicProblem {
public:
    CubicProblem(const Vec2& qa, const Vec2& cb, const Vec2& qb, double lo, double hi)
        : qa_(qa), cb_(cb), qb_(qb), lo_(lo), hi_(hi)
    {
    }

    double lo() const { return lo_; }
    double hi() const { return hi_; }

    /// Whether the control polygon's end legs [c_a, c_a + x q_a] and [c_b, c_b + y q_b] are disjoint.
    bool admissible(const Vec2& x) const { return !segments_intersect(Vec2::Zero(), x[0] * qa_, cb_, cb_ + x[1] * qb_); }

    Bezier2 bezier(const Vec2& x) const { return Bezier2{{Vec2::Zero(), x[0] * qa_, cb_ + x[1] * qb_, cb_}}; }

    double energy(const Vec2& x) const { return evaluate(x, false).e; }

    /// Energy and its analytic gradient with respect to (lambda, mu).
    EnergyGrad evaluate(const Vec2& x, bool with_gradient = true) const
    {
        // Control legs: b' = a1 l1 + a2 l2 + a3 l3, b'' = b1 (l2 - l1) + b2 (l3 - l2). The terms of every node are
        // computed first, in loops without dependences between nodes, then summed in node order.
        constexpr int n = GradedRule::kNodes;
        const GradedRule& r = graded_rule();
        const Vec2 l1 = x[0] * qa_, l3 = -x[1] * qb_, l2 = cb_ - l3 - l1;
        const Vec2 e1 = l2 - l1, e2 = l3 - l2;
        GradedRule::Column d1x, d1y, d2x, d2y, c, s2, inv;
        bool degenerate = false;
        for (int k = 0; k < n; ++k) {
            d1x[k] = r.a1[k] * l1.x() + r.a2[k] * l2.x() + r.a3[k] * l3.x();
            d1y[k] = r.a1[k] * l1.y() + r.a2[k] * l2.y() + r.a3[k] * l3.y();
            d2x[k] = r.b1[k] * e1.x() + r.b2[k] * e2.x();
            d2y[k] = r.b1[k] * e1.y() + r.b2[k] * e2.y();
            c[k] = d1x[k] * d2y[k] - d1y[k] * d2x[k];
            s2[k] = d1x[k] * d1x[k] + d1y[k] * d1y[k];
            inv[k] = 1.0 / (s2[k] * s2[k] * std::sqrt(s2[k]));
            degenerate |= s2[k] <= 1e-300;
        }
        if (degenerate)
            return {};
        EnergyGrad out{0.0, Vec2::Zero()};
        for (int k = 0; k < n; ++k)
            out.e += r.w[k] * c[k] * c[k] * inv[k];
        if (!with_gradient)
            return out;
        GradedRule::Column g0, g1;
        for (int k = 0; k < n; ++k) {
            const double cross_qa_d2 = qa_.x() * d2y[k] - qa_.y() * d2x[k], cross_d1_qa = d1x[k] * qa_.y() - d1y[k] * qa_.x();
            const double cross_qb_d2 = qb_.x() * d2y[k] - qb_.y() * d2x[k], cross_d1_qb = d1x[k] * qb_.y() - d1y[k] * qb_.x();
            const double cl = r.d1l[k] * cross_qa_d2 + r.d2l[k] * cross_d1_qa;
            const double cm = r.d1m[k] * cross_qb_d2 + r.d2m[k] * cross_d1_qb;
            const double k5 = 5.0 * c[k] * c[k] * inv[k] / s2[k];
            g0[k] = r.w[k] * (2 * c[k] * cl * inv[k] - k5 * r.d1l[k] * (d1x[k] * qa_.x() + d1y[k] * qa_.y()));
            g1[k] = r.w[k] * (2 * c[k] * cm * inv[k] - k5 * r.d1m[k] * (d1x[k] * qb_.x() + d1y[k] * qb_.y()));
        }
        for (int k = 0; k < n; ++k) {
            out.g[0] += g0[k];
            out.g[1] += g1[k];
        }
        return out;
    }

private:
    Vec2 qa_, cb_, qb_;
    double lo_, hi_;
};

Vec2 clamp_box(const Vec2& x, double lo, double hi) { return x.cwiseMax(lo).cwiseMin(hi); }

/// Descent direction of projected Newton: variables held at a bound by the gradient are fixed; the
/// Hessian (finite differences of the analytic gradient) is used where positive definite.
Vec2 newton_direction(const CubicProblem& p, const Vec2& x, const Vec2& g)
{
    bool free[2];
    for (int i = 0; i < 2; ++i)
        free[i] = !((x[i] <= p.lo() && g[i] > 0) || (x[i] >= p.hi() && g[i] < 0));
    const double h = 1e-7;
    Eigen::Matrix2d hess;
    for (int i = 0; i < 2; ++i) {
        Vec2 xp = x;
        xp[i] += x[i] + h <= p.hi() ? h : -h;
        hess.col(i) = (p.evaluate(xp).g - g) / (xp[i] - x[i]);
    }
    hess = 0.5 * (hess + hess.transpose()).eval();
    Vec2 d = Vec2::Zero();
    if (free[0] && free[1] && hess(0, 0) > 0 && hess.determinant() > 0)
        return -hess.ldlt().solve(g);
    for (int i = 0; i < 2; ++i)
        if (free[i])
            d[i] = hess(i, i) > 0 ? -g[i] / hess(i, i) : -g[i];
    if (!(free[0] && free[1]) || d.dot(g) < 0)
        return d;
    return -g;
}

/// Projected Newton with an Armijo backtracking line search; trial points whose end legs intersect are
/// ignored, as the paper prescribes.
Vec2 minimize_from(const CubicProblem& p, Vec2 x)
{
    EnergyGrad cur = p.evaluate(x);
    for (int it = 0; it < 60 && std::isfinite(cur.e); ++it) {
        Vec2 d = newton_direction(p, x, cur.g);
        if (std::abs(d.dot(cur.g)) <= 1e-24 + 1e-20 * cur.e)
            break; // the predicted decrease is below rounding: converged
        if (d.norm() > 1.0)
            d *= 1.0 / d.norm(); // a trust bound: lambda and mu are O(1) in the normalized frame
        bool moved = false;
        for (double t = 1.0; t > 1e-10; t *= 0.5) {
            const Vec2 xn = clamp_box(x + t * d, p.lo(), p.hi());
            if ((xn - x).norm() < 1e-13)
                break;
            if (!p.admissible(xn))
                continue;
            const EnergyGrad next = p.evaluate(xn);
            if (next.e <= cur.e + 1e-4 * cur.g.dot(xn - x)) {
                moved = (xn - x).norm() > 1e-9 && next.e < cur.e;
                x = xn;
                cur = next;
                break;
            }
        }
        if (!moved)
            break;
    }
    return x;
}

/// Starting points of the minimization: the local minima of the energy on a small log-spaced grid of
/// admissible (lambda, mu), best first, at most two (one per basin found).
std::vector<Vec2> starting_points(const CubicProblem& p)
{
    constexpr int n = 4;
    static constexpr double seeds[n] = {0.12, 0.3, 0.6, 1.2};
    double e[n][n];
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const Vec2 x = clamp_box(Vec2(seeds[i], seeds[j]), p.lo(), p.hi());
            e[i][j] = p.admissible(x) ? p.energy(x) : kInf;
        }
    std::vector<std::pair<double, Vec2>> minima;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            bool local = std::isfinite(e[i][j]);
            for (int di = -1; di <= 1 && local; ++di)
                for (int dj = -1; dj <= 1 && local; ++dj) {
                    const int a = i + di, b = j + dj;
                    if ((di || dj) && a >= 0 && b >= 0 && a < n && b < n && e[a][b] < e[i][j])
                        local = false;
                }
            if (local)
                minima.emplace_back(e[i][j], clamp_box(Vec2(seeds[i], seeds[j]), p.lo(), p.hi()));
        }
    std::sort(minima.begin(), minima.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Vec2> out;
    for (std::size_t k = 0; k < minima.size() && k < 2; ++k)
        out.push_back(minima[k].second);
    return out;
}

/// Total absolute turning of the tangent, integral of |kappa| ds (radians).
double total_turning(const Bezier2& b)
{
    const int n = 64;
    double total = 0.0;
    for (int k = 0; k < n; ++k) {
        const double u = (k + 0.5) / n;
        const Vec2 d1 = b.d1(u);
        total += std::abs(cross2(d1, b.d2(u))) / std::max(d1.squaredNorm(), 1e-300) / n;
    }
    return total;
}

bool self_intersects(const Bezier2& b)
{
    const int n = 32;
    std::array<Vec2, n + 1> pts;
    for (int k = 0; k <= n; ++k)
        pts[k] = b.eval(double(k) / n);
    for (int i = 0; i < n; ++i)
        for (int j = i + 2; j < n; ++j)
            if (segments_intersect(pts[i], pts[i + 1], pts[j], pts[j + 1]))
                return true;
    return false;
}

} // namespace

double bending_energy(const Bezier2& curve)
{
    constexpr int pieces = 8;
    std::array<double, pieces> coarse{}; // each piece's 5-point estimate, the refinement's starting value
    double total = 0.0;
    for (int s = 0; s < pieces; ++s) {
        const double a = double(s) / pieces, c = double(s + 1) / pieces;
        coarse[s] = gauss5(curve, a, c);
        total += coarse[s];
    }
    if (!std::isfinite(total))
        return kInf;
    // Relative tolerance, with an absolute floor for (near) straight curves: energy scales as 1 / length.
    const double length = (curve.p[1] - curve.p[0]).norm() + (curve.p[2] - curve.p[1]).norm() + (curve.p[3] - curve.p[2]).norm();
    const double tol = 1e-10 * std::max(total, 1e-6 / std::max(length, 1e-300)) / pieces;
    double refined = 0.0;
    int budget = 600;
    for (int s = 0; s < pieces; ++s) {
        const double a = double(s) / pieces, c = double(s + 1) / pieces;
        refined += adaptive_gauss(curve, a, c, coarse[s], tol, 40, budget);
    }
    return refined;
}

bool candidates_detail::minimize_bending(const Vec2& c_a, const Vec2& q_a, const Vec2& c_b, const Vec2& q_b,
                                         BendingMinimum& out, const CandidateOptions& options)
{
    if (!c_a.allFinite() || !c_b.allFinite() || !q_a.allFinite() || !q_b.allFinite() || q_a.norm() == 0 || q_b.norm() == 0)
        throw InvalidInput("min_bending_cubic: non-finite point or zero tangent");
    if (!(options.max_tangent_scale > options.min_tangent_scale) || !(options.min_tangent_scale > 0))
        throw InvalidInput("min_bending_cubic: need 0 < min_tangent_scale < max_tangent_scale");
    const double dist = (c_b - c_a).norm();
    if (dist <= 1e-12 * std::max(c_a.norm(), c_b.norm())) // relative: coincident points at any scale
        return false;
    const CubicProblem problem(q_a.normalized(), (c_b - c_a) / dist, q_b.normalized(), options.min_tangent_scale,
                               options.max_tangent_scale);

    const std::vector<Vec2> starts = starting_points(problem);
    if (starts.empty())
        return false;
    Vec2 x = minimize_from(problem, starts[0]);
    for (std::size_t k = 1; k < starts.size(); ++k) {
        const Vec2 y = minimize_from(problem, starts[k]);
        if (problem.energy(y) < problem.energy(x))
            x = y;
    }

    out.unit = problem.bezier(x);
    CandidateCurve& curve = out.curve;
    curve.lambda = x[0] * dist;
    curve.mu = x[1] * dist;
    curve.bezier = Bezier2{{c_a, c_a + curve.lambda * q_a.normalized(), c_b + curve.mu * q_b.normalized(), c_b}};
    return true;
}

bool candidates_detail::accept_bending(BendingMinimum& minimum, const CandidateOptions& options)
{
    if (self_intersects(minimum.unit) || total_turning(minimum.unit) > options.max_turning)
        return false;
    minimum.curve.bending_energy = bending_energy(minimum.curve.bezier);
    return std::isfinite(minimum.curve.bending_energy);
}

bool min_bending_cubic(const Vec2& c_a, const Vec2& q_a, const Vec2& c_b, const Vec2& q_b, CandidateCurve& out,
                       const CandidateOptions& options)
{
    candidates_detail::BendingMinimum minimum;
    if (!candidates_detail::minimize_bending(c_a, q_a, c_b, q_b, minimum, options) ||
        !candidates_detail::accept_bending(minimum, options))
        return false;
    out.lambda = minimum.curve.lambda;
    out.mu = minimum.curve.mu;
    out.bezier = minimum.curve.bezier;
    out.bending_energy = minimum.curve.bending_energy;
    return true;
}

} // namespace remesh
