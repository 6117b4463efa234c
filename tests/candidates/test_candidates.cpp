// Tests of candidate generation on synthetic domains: straight lines of a square, holes, concave corners (paper Section 5).
#include "remesh/candidates/candidates.h"
#include "test_domains.h"
#include "remesh/core/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace remesh {
namespace {

const BoundaryPoint& point_of(const RegionDomain& d, const Port& p) { return d.loops[p.loop].points[p.point]; }

/// Dense samples of a candidate (independent of the library's 24-segment flattening).
std::vector<Vec2> samples(const CandidateCurve& c, int n = 400)
{
    std::vector<Vec2> out;
    for (int k = 1; k < n; ++k)
        out.push_back(c.bezier.eval(double(k) / n));
    return out;
}

int pair_count(const CandidateSet& set)
{
    int pairs = 0;
    for (std::size_t i = 0; i < set.ports.size(); ++i)
        for (std::size_t j = i + 1; j < set.ports.size(); ++j)
            if (set.ports[i].loop != set.ports[j].loop || set.ports[i].point != set.ports[j].point)
                ++pairs;
    return pairs;
}

TEST(Candidates, SquareHasEveryStraightLine)
{
    const int n = 6;
    const double s = 3.0;
    const RegionDomain d = test::make_square_domain(n, s);
    const CandidateSet set = compute_candidates(d);
    EXPECT_EQ(int(set.ports.size()), 4 * (n - 1)); // corners (90 degrees < psi) take no curve
    EXPECT_EQ(int(set.curves.size()) + set.discarded_crossing + set.discarded_failed, pair_count(set));

    int straight = 0;
    for (const CandidateCurve& c : set.curves) {
        const Vec2 a = point_of(d, set.ports[c.port_a]).uv, b = point_of(d, set.ports[c.port_b]).uv;
        // Between opposite sides: the same x from bottom to top, or the same y from left to right.
        const bool vertical = std::abs(a.x() - b.x()) < 1e-12 && std::abs(std::abs(a.y() - b.y()) - s) < 1e-12;
        const bool horizontal = std::abs(a.y() - b.y()) < 1e-12 && std::abs(std::abs(a.x() - b.x()) - s) < 1e-12;
        if (vertical || horizontal) {
            ++straight;
            EXPECT_LT(c.bending_energy, 1e-10 / s);
        }
    }
    EXPECT_EQ(straight, 2 * (n - 1)); // n-1 horizontal and n-1 vertical lines between opposite sides
}

TEST(Candidates, CurvesStayInsideTheSquareAndJoinTheirPorts)
{
    const double s = 0.02; // nothing assumes a scale
    const RegionDomain d = test::make_square_domain(5, s);
    const CandidateSet set = compute_candidates(d);
    ASSERT_FALSE(set.curves.empty());
    for (const CandidateCurve& c : set.curves) {
        ASSERT_LT(c.port_a, c.port_b);
        EXPECT_EQ(c.bezier.p[0], point_of(d, set.ports[c.port_a]).uv);
        EXPECT_EQ(c.bezier.p[3], point_of(d, set.ports[c.port_b]).uv);
        for (const Vec2& p : samples(c)) {
            EXPECT_GT(p.x(), 0.0);
            EXPECT_GT(p.y(), 0.0);
            EXPECT_LT(p.x(), s);
            EXPECT_LT(p.y(), s);
        }
    }
}

TEST(Candidates, DeterministicOrder)
{
    const RegionDomain d = test::make_disk_domain(24);
    const CandidateSet a = compute_candidates(d), b = compute_candidates(d);
    ASSERT_EQ(a.curves.size(), b.curves.size());
    for (std::size_t i = 0; i < a.curves.size(); ++i) {
        EXPECT_EQ(a.curves[i].port_a, b.curves[i].port_a);
        EXPECT_EQ(a.curves[i].port_b, b.curves[i].port_b);
        EXPECT_EQ(a.curves[i].bending_energy, b.curves[i].bending_energy);
    }
    for (std::size_t i = 1; i < a.curves.size(); ++i)
        EXPECT_LT(std::pair(a.curves[i - 1].port_a, a.curves[i - 1].port_b), std::pair(a.curves[i].port_a, a.curves[i].port_b));
}

TEST(Candidates, DiskDiametersAreStraight)
{
    const int m = 20;
    const double r = 7.0;
    const RegionDomain d = test::make_disk_domain(m, r);
    const CandidateSet set = compute_candidates(d);
    int diameters = 0;
    for (const CandidateCurve& c : set.curves)
        if (set.ports[c.port_b].point - set.ports[c.port_a].point == m / 2) {
            ++diameters;
            EXPECT_LT(c.bending_energy, 1e-10 / r);
        }
    EXPECT_EQ(diameters, m / 2);
}

TEST(Candidates, CurveThroughHoleIsDiscarded)
{
    const int n = 2; // outer points every 0.5: the lines y = 0.5 and y = 1.5 exist
    const RegionDomain d = test::make_holed_square_domain(n, 1.0);
    const CandidateSet set = compute_candidates(d);
    EXPECT_GT(set.discarded_crossing, 0);
    bool found_clear_line = false;
    for (const CandidateCurve& c : set.curves) {
        const Vec2 a = point_of(d, set.ports[c.port_a]).uv, b = point_of(d, set.ports[c.port_b]).uv;
        // The horizontal line y = 1.5 from the left side to the right side runs through the hole.
        EXPECT_FALSE(std::abs(a.y() - 1.5) < 1e-12 && std::abs(b.y() - 1.5) < 1e-12 && a.x() * b.x() == 0.0 &&
                     std::abs(a.x() - b.x()) == 3.0);
        if (std::abs(a.y() - 0.5) < 1e-12 && std::abs(b.y() - 0.5) < 1e-12)
            found_clear_line = true;
        for (const Vec2& p : samples(c)) {
            const bool in_hole = p.x() > 1 && p.x() < 2 && p.y() > 1 && p.y() < 2;
            EXPECT_FALSE(in_hole) << p.transpose();
        }
    }
    EXPECT_TRUE(found_clear_line);
}

TEST(Candidates, ConcaveCornerHasTwoPortsAndCurvesStayInTheL)
{
    const int n = 3;
    const RegionDomain d = test::make_l_domain(n, 1.0);
    const CandidateSet set = compute_candidates(d);
    int corner_ports = 0;
    for (const Port& p : set.ports)
        if ((point_of(d, p).uv - Vec2(1, 1)).norm() < 1e-12)
            ++corner_ports;
    EXPECT_EQ(corner_ports, 2);
    ASSERT_FALSE(set.curves.empty());
    for (const CandidateCurve& c : set.curves)
        for (const Vec2& p : samples(c)) {
            const bool in_l = p.x() > 0 && p.y() > 0 && p.x() < 2 && p.y() < 2 && !(p.x() > 1 && p.y() > 1);
            EXPECT_TRUE(in_l) << p.transpose();
        }
}

/// Even-odd point in polygon, written independently of the library.
bool in_polygon(const DomainLoop& loop, const Vec2& q)
{
    bool in = false;
    const auto& p = loop.points;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec2& a = p[i].uv;
        const Vec2& b = p[(i + 1) % p.size()].uv;
        if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < a.x() + (q.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x()))
            in = !in;
    }
    return in;
}

/// A wobbly star-shaped loop: radius 1 + 0.35 sin(5 phi) with a seeded jitter; concave and convex parts.
RegionDomain star_domain()
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> jitter(-0.02, 0.02);
    RegionDomain d;
    d.loops.emplace_back();
    const int m = 48;
    for (int i = 0; i < m; ++i) {
        const double phi = 2 * std::numbers::pi * i / m;
        const double r = 1.0 + 0.35 * std::sin(5 * phi) + jitter(rng);
        BoundaryPoint p;
        p.uv = Vec2(r * std::cos(phi), r * std::sin(phi));
        d.loops[0].points.push_back(p);
    }
    test::set_tangents(d);
    return d;
}

TEST(Candidates, IrregularStarShapedDomainKeepsOnlyInteriorCurves)
{
    const RegionDomain d = star_domain();
    const CandidateSet set = compute_candidates(d);
    EXPECT_GT(set.discarded_crossing, 0);
    ASSERT_GT(set.curves.size(), 100u);
    for (const CandidateCurve& c : set.curves)
        for (const Vec2& p : samples(c))
            ASSERT_TRUE(in_polygon(d.loops[0], p)) << c.port_a << " " << c.port_b << " at " << p.transpose();
}

TEST(Candidates, PointsWithoutTangentsGiveNoCurves)
{
    RegionDomain d = test::make_square_domain(2);
    for (BoundaryPoint& p : d.loops[0].points)
        p.tangents.clear();
    const CandidateSet set = compute_candidates(d);
    EXPECT_TRUE(set.ports.empty());
    EXPECT_TRUE(set.curves.empty());
}

TEST(Candidates, RejectsEmptyDomain)
{
    EXPECT_THROW(compute_candidates(RegionDomain{}), InvalidInput);
}

TEST(Candidates, EachCurveIsTheMinimumBendingCubicOfItsPorts)
{
    // Candidate generation tests a curve against the boundary before computing its energy; each candidate kept
    // must still be exactly what min_bending_cubic gives for its two ports, energy included, and every pair is
    // either kept or counted as discarded.
    const RegionDomain d = star_domain();
    const CandidateSet set = compute_candidates(d);
    ASSERT_FALSE(set.curves.empty());
    EXPECT_GT(set.discarded_crossing, 0);
    EXPECT_EQ(static_cast<int>(set.curves.size()) + set.discarded_crossing + set.discarded_failed, pair_count(set));
    for (const CandidateCurve& c : set.curves) {
        const Port& pa = set.ports[c.port_a];
        const Port& pb = set.ports[c.port_b];
        CandidateCurve alone;
        ASSERT_TRUE(min_bending_cubic(point_of(d, pa).uv, point_of(d, pa).tangents[pa.tangent], point_of(d, pb).uv,
                                      point_of(d, pb).tangents[pb.tangent], alone));
        EXPECT_EQ(c.bending_energy, alone.bending_energy);
        EXPECT_EQ(c.lambda, alone.lambda);
        EXPECT_EQ(c.mu, alone.mu);
        for (int k = 0; k < 4; ++k)
            EXPECT_EQ(c.bezier.p[k], alone.bezier.p[k]);
    }
}

TEST(Candidates, PairsMinimizedOnSeveralWorkersGiveTheSameCandidates)
{
    // The rows of port pairs shared among the free workers (each with marks of its own over the boundary) must
    // give the candidates, in the same order, and the counts of the serial run.
    const RegionDomain d = star_domain();
    const CandidateSet serial = compute_candidates(d);
    CandidateOptions o;
    o.parallel_pairs = true;
    const CandidateSet parallel = compute_candidates(d, o);
    ASSERT_GT(serial.curves.size(), 100u);
    ASSERT_EQ(parallel.curves.size(), serial.curves.size());
    EXPECT_EQ(parallel.discarded_crossing, serial.discarded_crossing);
    EXPECT_EQ(parallel.discarded_failed, serial.discarded_failed);
    for (std::size_t k = 0; k < serial.curves.size(); ++k) {
        EXPECT_EQ(parallel.curves[k].port_a, serial.curves[k].port_a);
        EXPECT_EQ(parallel.curves[k].port_b, serial.curves[k].port_b);
        EXPECT_EQ(parallel.curves[k].bending_energy, serial.curves[k].bending_energy);
        for (int i = 0; i < 4; ++i)
            EXPECT_EQ(parallel.curves[k].bezier.p[i], serial.curves[k].bezier.p[i]);
    }
}

} // namespace
} // namespace remesh
