// Tests of the bending energy and of the minimum bending energy cubic against closed forms and a grid search (paper Section 5).
#include "remesh/candidates/candidates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace remesh {
namespace {

constexpr double kPi = std::numbers::pi;

Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

/// The cubic of a quadratic Bezier (degree elevation).
Bezier2 elevate(const Vec2& p0, const Vec2& p1, const Vec2& p2)
{
    return Bezier2{{p0, (p0 + 2 * p1) / 3, (2 * p1 + p2) / 3, p2}};
}

/// The bending energy by a dense composite Simpson rule on the power-basis derivatives (independent of
/// the library's Bernstein derivatives and adaptive quadrature).
double simpson_energy(const Bezier2& b, int intervals = 20000)
{
    // b(u) = a0 + a1 u + a2 u^2 + a3 u^3
    const Vec2 a1 = 3 * (b.p[1] - b.p[0]);
    const Vec2 a2 = 3 * (b.p[2] - 2 * b.p[1] + b.p[0]);
    const Vec2 a3 = b.p[3] - 3 * b.p[2] + 3 * b.p[1] - b.p[0];
    const auto f = [&](double u) {
        const Vec2 d1 = a1 + 2 * u * a2 + 3 * u * u * a3;
        const Vec2 d2 = 2 * a2 + 6 * u * a3;
        const double c = d1.x() * d2.y() - d1.y() * d2.x();
        return c * c / std::pow(d1.squaredNorm(), 2.5);
    };
    const double h = 1.0 / intervals;
    double total = f(0) + f(1);
    for (int k = 1; k < intervals; ++k)
        total += (k % 2 ? 4 : 2) * f(k * h);
    return total * h / 3;
}

TEST(BendingEnergy, ParabolaMatchesClosedForm)
{
    // y = x^2 on [-1, 1]: kappa = 2 / (1 + 4x^2)^(3/2), ds = sqrt(1 + 4x^2) dx, E = 88 / (15 sqrt 5).
    const Bezier2 b = elevate({-1, 1}, {0, -1}, {1, 1});
    EXPECT_NEAR(bending_energy(b), 88.0 / (15.0 * std::sqrt(5.0)), 1e-9);
}

TEST(BendingEnergy, CircularArcIsAngleOverRadius)
{
    for (double theta : {kPi / 6, kPi / 3, kPi / 2}) {
        for (double r : {0.01, 1.0, 250.0}) {
            const double k = 4.0 / 3.0 * std::tan(theta / 4) * r; // the classical cubic arc approximation
            const Bezier2 b{{Vec2(r, 0), Vec2(r, k), r * unit(theta) + k * unit(theta - kPi / 2), r * unit(theta)}};
            EXPECT_NEAR(bending_energy(b) * r / theta, 1.0, 2e-3) << theta << " " << r;
        }
    }
}

TEST(BendingEnergy, MatchesDenseSimpsonAndScalesInversely)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> coord(-1.0, 1.0);
    for (int trial = 0; trial < 20; ++trial) {
        // A well-conditioned cubic: end points apart, inner control points near the chord's thirds.
        const Vec2 p0(0, 0), p3(1, 0);
        const Vec2 p1 = Vec2(1.0 / 3, 0) + 0.4 * Vec2(coord(rng), coord(rng));
        const Vec2 p2 = Vec2(2.0 / 3, 0) + 0.4 * Vec2(coord(rng), coord(rng));
        const Bezier2 b{{p0, p1, p2, p3}};
        const double e = bending_energy(b);
        EXPECT_NEAR(e, simpson_energy(b), 1e-7 * std::max(1.0, e)) << trial;
        const double s = 37.0;
        const Bezier2 scaled{{s * p0, s * p1, s * p2, s * p3}};
        EXPECT_NEAR(bending_energy(scaled) * s, e, 1e-9 * std::max(1.0, e));
    }
}

TEST(BendingEnergy, StraightCubicHasZeroEnergy)
{
    const Bezier2 b{{Vec2(1, 2), Vec2(2, 3), Vec2(4, 5), Vec2(7, 8)}};
    EXPECT_NEAR(bending_energy(b), 0.0, 1e-12);
}

TEST(MinBendingCubic, StraightConfigurationGivesStraightLine)
{
    const Vec2 a(0.3, -2.0), b(5.0, 1.5);
    const Vec2 q = (b - a).normalized();
    CandidateCurve c;
    ASSERT_TRUE(min_bending_cubic(a, q, b, -q, c));
    EXPECT_LT(c.bending_energy, 1e-12);
    EXPECT_GT(c.lambda, 0.0);
    EXPECT_GT(c.mu, 0.0);
    for (double u : {0.1, 0.5, 0.9}) {
        const Vec2 p = c.bezier.eval(u) - a;
        EXPECT_NEAR(p.x() * q.y() - p.y() * q.x(), 0.0, 1e-12);
    }
}

TEST(MinBendingCubic, ClampedEndsAndTangents)
{
    const Vec2 a(0, 0), b(2, 1), qa = unit(1.2), qb = unit(2.0);
    CandidateCurve c;
    ASSERT_TRUE(min_bending_cubic(a, qa, b, qb, c));
    EXPECT_EQ(c.bezier.p[0], a);
    EXPECT_EQ(c.bezier.p[3], b);
    EXPECT_NEAR((c.bezier.p[1] - (a + c.lambda * qa)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((c.bezier.p[2] - (b + c.mu * qb)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(c.bending_energy, bending_energy(c.bezier), 1e-12);
}

/// Whether the end legs [a, a + l qa] and [b, b + m qb] of the control polygon intersect.
bool legs_intersect(const Vec2& a, const Vec2& qa, double l, const Vec2& b, const Vec2& qb, double m)
{
    // Solve a + s l qa = b + t m qb for s, t in [0, 1].
    Eigen::Matrix2d mat;
    mat.col(0) = l * qa;
    mat.col(1) = -m * qb;
    if (std::abs(mat.determinant()) < 1e-14)
        return false;
    const Vec2 st = mat.inverse() * (b - a);
    return st.x() >= 0 && st.x() <= 1 && st.y() >= 0 && st.y() <= 1;
}

/// The least energy on a dense grid over the admissible (lambda, mu), refined once around its best node.
double grid_minimum(const Vec2& a, const Vec2& qa, const Vec2& b, const Vec2& qb, const CandidateOptions& opt)
{
    const double d = (b - a).norm();
    const double lo = opt.min_tangent_scale * d, hi = opt.max_tangent_scale * d;
    double best = INFINITY, best_l = lo, best_m = lo;
    const auto visit = [&](double l, double m) {
        if (l < lo || m < lo || l > hi || m > hi || legs_intersect(a, qa, l, b, qb, m))
            return;
        const double e = bending_energy(Bezier2{{a, a + l * qa, b + m * qb, b}});
        if (e < best)
            best = e, best_l = l, best_m = m;
    };
    const int n = 100;
    const double h = (hi - lo) / n;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j)
            visit(lo + i * h, lo + j * h);
    const double l0 = best_l, m0 = best_m;
    for (int i = -20; i <= 20; ++i)
        for (int j = -20; j <= 20; ++j)
            visit(l0 + i * h / 20, m0 + j * h / 20);
    return best;
}

TEST(MinBendingCubic, NoWorseThanDenseGridSearch)
{
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> angle(-1.2, 1.2), pos(-3.0, 3.0);
    const CandidateOptions opt;
    int compared = 0;
    for (int trial = 0; trial < 10; ++trial) {
        const Vec2 a(pos(rng), pos(rng)), b(pos(rng), pos(rng));
        const double chord = std::atan2((b - a).y(), (b - a).x());
        const Vec2 qa = unit(chord + angle(rng)), qb = unit(chord + kPi + angle(rng));
        CandidateCurve c;
        const double grid = grid_minimum(a, qa, b, qb, opt);
        if (!min_bending_cubic(a, qa, b, qb, c, opt))
            continue;
        ++compared;
        EXPECT_FALSE(legs_intersect(a, qa, c.lambda, b, qb, c.mu));
        EXPECT_LE(c.bending_energy, grid * (1 + 1e-4) + 1e-12) << "trial " << trial << " grid " << grid;
    }
    EXPECT_GE(compared, 8);
}

TEST(MinBendingCubic, TangentsPointingApartHaveNoAdmissibleCurve)
{
    CandidateCurve c;
    EXPECT_FALSE(min_bending_cubic({0, 0}, {-1, 0}, {1, 0}, {1, 0}, c));
    EXPECT_FALSE(min_bending_cubic({0, 0}, unit(kPi - 0.3), {1, 0}, unit(0.3), c));
}

TEST(MinBendingCubic, CoincidentEndPointsFail)
{
    CandidateCurve c;
    EXPECT_FALSE(min_bending_cubic({1, 1}, {1, 0}, {1, 1}, {0, 1}, c));
}

} // namespace
} // namespace remesh
