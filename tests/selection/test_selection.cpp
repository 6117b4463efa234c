// Tests of the curve selection (paper Section 6): grids on squares and rectangles, L-shapes, Figure 5 swaps, incremental energy.
#include "remesh/selection/selection.h"

#include "remesh/core/errors.h"
#include "synthetic_regions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace remesh {
namespace {

using test::find_curve;
using test::make_domain;
using test::polygon_loop;
using test::square_domain;
using test::tangent_cubics;

std::vector<Vec2> face_polygon(const RegionMesh2D& mesh, const std::vector<int>& face)
{
    std::vector<Vec2> poly;
    for (int v : face)
        poly.push_back(mesh.points[v].uv);
    return poly;
}

double mesh_area(const RegionMesh2D& mesh)
{
    double area = 0.0;
    for (const auto& f : mesh.faces) {
        const auto poly = face_polygon(mesh, f);
        area += signed_area(poly);
    }
    return area;
}

/// The energy of the output mesh recomputed face by face with element_energy.
double mesh_energy(const RegionMesh2D& mesh, const SelectionOptions& options = {})
{
    double e = 0.0;
    for (const auto& f : mesh.faces) {
        const auto poly = face_polygon(mesh, f);
        e += element_energy(std::span<const Vec2>(poly), options.energy).energy;
    }
    return e;
}

TEST(Selection, EmptySelectionIsTheWholeDomain)
{
    const RegionDomain d = square_domain(3);
    const CandidateSet c = tangent_cubics(d);
    const SelectionResult r = evaluate_selection(d, c, {});
    ASSERT_EQ(r.mesh.faces.size(), 1u);
    EXPECT_EQ(r.mesh.faces[0].size(), 16u);
    EXPECT_NEAR(mesh_area(r.mesh), 1.0, 1e-12);
    // A square with 12 T-joints: rated as the square plus 12 w_t.
    EXPECT_NEAR(r.energy, 12 * SelectionOptions{}.energy.w_t, 1e-9);
}

TEST(Selection, UnconnectedHoleIsSplicedIntoItsFace)
{
    DomainLoop outer = polygon_loop({{0, 0}, {3, 0}, {3, 3}, {0, 3}}, {2, 2, 2, 2});
    DomainLoop hole = polygon_loop({{1, 1}, {1, 2}, {2, 2}, {2, 1}}, {0, 0, 0, 0});
    const RegionDomain d = make_domain({outer, hole});
    const SelectionResult r = evaluate_selection(d, tangent_cubics(d), {});
    ASSERT_EQ(r.mesh.faces.size(), 1u);
    EXPECT_EQ(r.mesh.faces[0].size(), 12u + 4u + 2u); // both cycles, joined through a doubled edge
    EXPECT_NEAR(mesh_area(r.mesh), 8.0, 1e-12);
    std::vector<Vec2> outline;
    for (const auto& p : d.loops[0].points)
        outline.push_back(p.uv);
    const SelectionOptions o;
    EXPECT_NEAR(r.energy, element_energy(std::span<const Vec2>(outline)).energy + o.topology_penalty, 1e-9);
}

TEST(Selection, GridSelectionFromScratch)
{
    const int n = 3;
    const RegionDomain d = square_domain(n);
    const CandidateSet c = tangent_cubics(d);
    // Loop order: corner 0, bottom 1..n, corner n+1, right, corner, top (reversed), corner, left (reversed).
    std::vector<int> grid;
    for (int i = 1; i <= n; ++i) {
        grid.push_back(find_curve(c, 0, i, 0, 3 * (n + 1) - i));         // bottom i to top
        grid.push_back(find_curve(c, 0, (n + 1) + i, 0, 4 * (n + 1) - i)); // right to left
    }
    ASSERT_TRUE(std::none_of(grid.begin(), grid.end(), [](int x) { return x < 0; }));
    const SelectionResult r = evaluate_selection(d, c, grid);
    EXPECT_EQ(r.mesh.faces.size(), static_cast<std::size_t>((n + 1) * (n + 1)));
    EXPECT_NEAR(r.energy, 0.0, 1e-9);
    EXPECT_NEAR(mesh_area(r.mesh), 1.0, 1e-12);
    for (const auto& f : r.mesh.faces)
        EXPECT_EQ(f.size(), 4u);
}

TEST(Selection, SharedPortIsRejected)
{
    const RegionDomain d = square_domain(2);
    const CandidateSet c = tangent_cubics(d);
    const int a = find_curve(c, 0, 1, 0, 8), b = find_curve(c, 0, 1, 0, 7);
    EXPECT_THROW(evaluate_selection(d, c, {a, b}), InvalidInput);
}

TEST(Selection, SquareSelectsTheGrid)
{
    for (int n : {1, 3, 5}) {
        const RegionDomain d = square_domain(n, 7.5); // any scale
        const CandidateSet c = tangent_cubics(d);
        const SelectionResult r = select_curves(d, c);
        EXPECT_EQ(r.selected.size(), static_cast<std::size_t>(2 * n)) << n;
        EXPECT_EQ(r.mesh.faces.size(), static_cast<std::size_t>((n + 1) * (n + 1))) << n;
        EXPECT_NEAR(r.energy, 0.0, 1e-9) << n;
        EXPECT_NEAR(mesh_energy(r.mesh), r.energy, 1e-9);
        EXPECT_NEAR(mesh_area(r.mesh), 7.5 * 7.5, 1e-9);
        for (const auto& f : r.mesh.faces)
            EXPECT_EQ(f.size(), 4u);
    }
}

TEST(Selection, RectangleGivesAGridOfRectangles)
{
    const int n = 3; // 2n points on the long sides, n on the short ones
    const double w = 2.0, h = 1.0;
    const RegionDomain d = make_domain({polygon_loop({{0, 0}, {w, 0}, {w, h}, {0, h}}, {2 * n, n, 2 * n, n})});
    const CandidateSet c = tangent_cubics(d);
    const SelectionResult r = select_curves(d, c);
    ASSERT_EQ(r.mesh.faces.size(), static_cast<std::size_t>((2 * n + 1) * (n + 1)));
    const double lw = w / (2 * n + 1), lh = h / (n + 1);
    const double cell = quad_energy({std::numbers::pi / 2, std::numbers::pi / 2, std::numbers::pi / 2, std::numbers::pi / 2},
                                    {lw, lh, lw, lh});
    EXPECT_NEAR(r.energy, cell * r.mesh.faces.size(), 1e-9 * r.mesh.faces.size());
    for (const auto& f : r.mesh.faces)
        EXPECT_EQ(f.size(), 4u);
}

TEST(Selection, LShapeGivesQuadsAndTJointsOnly)
{
    // An L of three unit squares, 3 points inside each unit side: the reflex corner has two tangents.
    const std::vector<Vec2> corners{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    const RegionDomain d = make_domain({polygon_loop(corners, {7, 3, 3, 3, 3, 7})});
    ASSERT_EQ(d.loops[0].points[16].tangents.size(), 2u); // the reflex corner (1, 1)
    const CandidateSet c = tangent_cubics(d);
    const SelectionResult r = select_curves(d, c);
    EXPECT_NEAR(mesh_area(r.mesh), 3.0, 1e-9);
    EXPECT_TRUE(std::isfinite(r.energy));
    for (const auto& f : r.mesh.faces) {
        const auto poly = face_polygon(r.mesh, f);
        const ElementEnergy e = element_energy(std::span<const Vec2>(poly));
        EXPECT_FALSE(e.flipped);
        EXPECT_EQ(e.effective_valence, 4) << "face of " << f.size() << " vertices";
    }
}

TEST(Selection, PhaseTwoSwapsTheCrossedLinesOfFigure5)
{
    // Points only on the bottom and the top side: two on each.
    const RegionDomain d = make_domain({polygon_loop({{0, 0}, {3, 0}, {3, 1}, {0, 1}}, {2, 0, 2, 0})});
    const CandidateSet c = tangent_cubics(d);
    // Loop: 0 corner, 1, 2 bottom, 3 corner, 4 corner, 5, 6 top (5 above 2, 6 above 1), 7 corner.
    const int wrong_a = find_curve(c, 0, 1, 0, 5), wrong_b = find_curve(c, 0, 2, 0, 6);
    const int right_a = find_curve(c, 0, 1, 0, 6), right_b = find_curve(c, 0, 2, 0, 5);
    CurveSelector s(d, c);
    ASSERT_TRUE(s.apply_move({}, std::vector<int>{wrong_a, wrong_b}));
    const double before = s.energy();
    s.run_phase2();
    EXPECT_LT(s.energy(), before);
    std::vector<int> expected{right_a, right_b};
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(s.selected(), expected);
    EXPECT_NEAR(s.energy(), evaluate_selection(d, c, expected).energy, 1e-9);
}

/// Random valid moves on a region; after each, the incrementally kept energy must equal the energy from scratch.
void check_random_moves(const RegionDomain& d, const CandidateSet& c, int steps, unsigned seed)
{
    CurveSelector s(d, c);
    std::mt19937 rng(seed);
    std::vector<int> usable;
    for (int i = 0; i < static_cast<int>(c.curves.size()); ++i)
        if (s.usable(i))
            usable.push_back(i);
    ASSERT_FALSE(usable.empty());
    auto pick = [&](const std::vector<int>& v) { return v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng)]; };
    int applied = 0;
    for (int step = 0; step < steps; ++step) {
        const std::vector<int> sel = s.selected();
        std::vector<int> removed, added;
        const int kind = std::uniform_int_distribution<int>(0, 3)(rng);
        if (kind == 0 || sel.empty())
            added = {pick(usable)};
        else if (kind == 1)
            removed = {pick(sel)};
        else if (kind == 2) {
            removed = {pick(sel)};
            added = {pick(usable)};
        } else {
            removed = {pick(sel), pick(sel)};
            added = {pick(usable), pick(usable)};
            if (removed[0] == removed[1])
                removed.pop_back();
            if (added[0] == added[1])
                added.pop_back();
        }
        const double predicted = s.move_delta(removed, added);
        if (!std::isfinite(predicted))
            continue;
        const double e0 = evaluate_selection(d, c, sel).energy;
        ASSERT_TRUE(s.apply_move(removed, added));
        ++applied;
        const double e1 = evaluate_selection(d, c, s.selected()).energy;
        ASSERT_NEAR(predicted, e1 - e0, 1e-9 * std::max(1.0, std::abs(e1))) << "step " << step;
        ASSERT_NEAR(s.energy(), e1, 1e-9 * std::max(1.0, std::abs(e1))) << "step " << step;
    }
    EXPECT_GT(applied, steps / 10);
}

TEST(Selection, IncrementalEnergyEqualsFromScratchOnASquare)
{
    const RegionDomain d = square_domain(4, 1.0, 0.2, 3);
    check_random_moves(d, tangent_cubics(d), 300, 11);
}

TEST(Selection, IncrementalEnergyEqualsFromScratchWithAHole)
{
    DomainLoop outer = polygon_loop({{0, 0}, {3, 0}, {3, 3}, {0, 3}}, {5, 5, 5, 5}, 0.2, 5);
    DomainLoop hole = polygon_loop({{1, 1}, {1, 2}, {2, 2}, {2, 1}}, {1, 1, 1, 1}, 0.2, 7); // clockwise
    const RegionDomain d = make_domain({outer, hole});
    check_random_moves(d, tangent_cubics(d), 300, 13);
}

TEST(Selection, IncrementalEnergyEqualsFromScratchWithThreeHoles)
{
    // Curves between holes make components of holes and curves that touch the outer loop or not.
    DomainLoop outer = polygon_loop({{0, 0}, {7, 0}, {7, 3}, {0, 3}}, {8, 4, 8, 4}, 0.2, 5);
    DomainLoop a = polygon_loop({{1, 1}, {1, 2}, {2, 2}, {2, 1}}, {1, 1, 1, 1}, 0.2, 7); // clockwise
    DomainLoop b = polygon_loop({{3, 1}, {3, 2}, {4, 2}, {4, 1}}, {1, 1, 1, 1}, 0.2, 9);
    DomainLoop c = polygon_loop({{5, 1}, {5, 2}, {6, 2}, {6, 1}}, {1, 1, 1, 1}, 0.2, 11);
    const RegionDomain d = make_domain({outer, a, b, c});
    check_random_moves(d, tangent_cubics(d), 400, 17);
}

TEST(Selection, SelectionWithAHoleConnectsIt)
{
    DomainLoop outer = polygon_loop({{0, 0}, {3, 0}, {3, 3}, {0, 3}}, {5, 5, 5, 5});
    DomainLoop hole = polygon_loop({{1, 1}, {1, 2}, {2, 2}, {2, 1}}, {1, 1, 1, 1});
    const RegionDomain d = make_domain({outer, hole});
    const CandidateSet c = tangent_cubics(d);
    const SelectionResult r = select_curves(d, c);
    EXPECT_LT(r.energy, SelectionOptions{}.topology_penalty);
    EXPECT_NEAR(mesh_area(r.mesh), 8.0, 1e-9);
    for (const auto& f : r.mesh.faces) {
        const auto poly = face_polygon(r.mesh, f);
        EXPECT_FALSE(element_energy(std::span<const Vec2>(poly)).flipped);
    }
}

RegionDomain disk_domain(int n, double radius)
{
    RegionDomain d;
    DomainLoop loop;
    for (int i = 0; i < n; ++i) {
        BoundaryPoint p;
        const double a = 2 * std::numbers::pi * i / n;
        p.uv = Vec2(radius * std::cos(a), radius * std::sin(a));
        loop.points.push_back(p);
    }
    d.loops.push_back(loop);
    assign_tangents(d);
    return d;
}

TEST(Selection, IncrementalEnergyEqualsFromScratchOnADiskWithComputedCandidates)
{
    const RegionDomain d = disk_domain(30, 0.01);
    check_random_moves(d, compute_candidates(d), 400, 17);
}

TEST(Selection, DiskWithComputedCandidatesIsQuadDominant)
{
    // Points on a circle; tangents along the inward normals (towards the centre); real candidates.
    const int n = 24;
    const RegionDomain d = disk_domain(n, 3.0);
    for (const auto& p : d.loops[0].points) {
        ASSERT_EQ(p.tangents.size(), 1u);
        EXPECT_NEAR(p.tangents[0].dot(-p.uv.normalized()), 1.0, 1e-9);
    }
    const CandidateSet c = compute_candidates(d);
    const SelectionResult r = select_curves(d, c);
    ASSERT_TRUE(std::isfinite(r.energy));
    EXPECT_NEAR(mesh_area(r.mesh), signed_area(face_polygon(r.mesh, [&] {
                    std::vector<int> all(n);
                    for (int i = 0; i < n; ++i)
                        all[i] = i;
                    return all;
                }())),
                1e-9);
    int quads = 0;
    for (const auto& f : r.mesh.faces) {
        const auto poly = face_polygon(r.mesh, f);
        const ElementEnergy e = element_energy(std::span<const Vec2>(poly));
        EXPECT_FALSE(e.flipped);
        quads += e.effective_valence == 4;
    }
    EXPECT_GT(2 * quads, static_cast<int>(r.mesh.faces.size()));
    EXPECT_NEAR(mesh_energy(r.mesh), r.energy, 1e-9 * std::max(1.0, r.energy));
}

TEST(Selection, AnnealingKeepsTheBestAndItsEnergyIsExact)
{
    // The search after phase III ends at or below where it started, its energy is that of its mesh (from
    // scratch), and it is deterministic for a seed.
    const RegionDomain d = disk_domain(28, 3.0);
    const CandidateSet c = compute_candidates(d);
    SelectionOptions o;
    const SelectionResult plain = select_curves(d, c, o);
    o.anneal_rounds = 6;
    const SelectionResult annealed = select_curves(d, c, o);
    EXPECT_NEAR(annealed.stats.energy_phase3, plain.energy, 1e-9 * std::max(1.0, plain.energy));
    EXPECT_LE(annealed.energy, plain.energy + 1e-9 * std::max(1.0, plain.energy));
    EXPECT_EQ(annealed.energy < plain.energy - 1e-9 * std::max(1.0, plain.energy), annealed.stats.anneal_improvements > 0);
    const SelectionResult scratch = evaluate_selection(d, c, annealed.selected, o);
    EXPECT_NEAR(scratch.energy, annealed.energy, 1e-9 * std::max(1.0, annealed.energy));
    EXPECT_NEAR(mesh_energy(annealed.mesh), annealed.energy, 1e-9 * std::max(1.0, annealed.energy));
    EXPECT_EQ(select_curves(d, c, o).selected, annealed.selected);
}

TEST(Selection, MovesEvaluatedOnSeveralWorkersGiveTheSameSelection)
{
    // The moves of phases II and III evaluated by the free workers, each with caches of its own, must give the
    // selection, energy and mesh of the evaluation one move after another.
    const RegionDomain d = disk_domain(40, 3.0);
    const CandidateSet c = compute_candidates(d);
    SelectionOptions o;
    const SelectionResult serial = select_curves(d, c, o);
    o.parallel_moves = true;
    const SelectionResult parallel = select_curves(d, c, o);
    ASSERT_GT(serial.stats.moves_evaluated, 1000); // enough moves for batches worth sharing
    EXPECT_EQ(parallel.selected, serial.selected);
    EXPECT_EQ(parallel.energy, serial.energy);
    EXPECT_EQ(parallel.mesh.faces, serial.mesh.faces);
    EXPECT_EQ(parallel.stats.moves_evaluated, serial.stats.moves_evaluated);
    EXPECT_EQ(parallel.stats.moves_accepted, serial.stats.moves_accepted);
    EXPECT_NEAR(mesh_energy(parallel.mesh), parallel.energy, 1e-9 * std::max(1.0, parallel.energy));
}

} // namespace
} // namespace remesh
