// Combinatorial curve selection minimizing the element energy E(L): arrangement, phases I-III (paper Section 6).
#pragma once

#include "remesh/candidates/candidates.h"
#include "remesh/core/element_energy.h"
#include "remesh/core/progress.h"

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace remesh {

/// A vertex of a region's planar mesh: a boundary constraint point or an intersection of selected curves.
struct MeshPoint2D {
    Vec2 uv = Vec2::Zero();
    int loop = -1;  ///< boundary point: its loop in the RegionDomain; -1 for an interior (intersection) vertex
    int index = -1; ///< boundary point: its index in that loop
};

/// The quad-dominant mesh of one region in its parameter domain.
struct RegionMesh2D {
    std::vector<MeshPoint2D> points;
    std::vector<std::vector<int>> faces; ///< counter-clockwise polygons; T-joint vertices are part of the polygon
};

struct SelectionOptions {
    ElementEnergyOptions energy;      ///< w_tri, w_pent, w_t and the T-joint tolerance
    double small_angle = std::numbers::pi / 4; ///< phase III removes curves with an intersection angle below this
    bool phase3 = true;               ///< run the escape phase III
    int phase3_patience = 3;          ///< phase III stops after this many additions in a row without a new best (0 = until saturated, as in the paper)
    std::uint64_t seed = 1;           ///< seed for any randomized tie-breaking or search
    double time_budget_s = 60.0;      ///< wall-time budget for one region; the best configuration so far is returned when it runs out
    int max_moves = 1000000;          ///< cap on accepted moves
    int flatten_segments = 16;        ///< each candidate is flattened once into this many polyline segments to intersect it
    double topology_penalty = 1e5;    ///< E of a face that is not a simple polygon: a hole not yet connected, or connected by a single curve
    bool swap_neighbors_only = true;  ///< phase II swaps only pairs of curves that bound a common face (Figures 6 and 7 moves are local)
    int swap_port_window = 3;         ///< ... and only when two of their end points are at most this many boundary points apart on one loop (0 = any)
    bool add_remove_moves = true;     ///< phase II also tries adding a curve between two free ports and removing a curve (beyond the paper)
    int anneal_rounds = 0;            ///< beyond the paper (its Section 9): after phase III, this many rounds of an annealing
                                      ///< search over local minima (0 = off): kick the selection by random moves, descend
                                      ///< with phase II, accept a worse minimum with probability exp(-dE / T); the best is kept
    int anneal_kick_moves = 3;        ///< random moves per kick
    double anneal_temperature = 0.05; ///< starting temperature T as a fraction of E(L) per selected curve; falls linearly to 0
    bool parallel_moves = false;      ///< evaluate the moves of phases II and III on the free workers too (the same result); pays
                                      ///< off for a region that takes most of the selection's time, costs a little for others
    ProgressCallback progress;        ///< called with stage "selection"
};

struct SelectionStats {
    int candidates = 0;
    int usable_candidates = 0;        ///< candidates whose flattened polyline is simple and stays inside the domain
    long long moves_evaluated = 0;    ///< moves whose energy change was computed (cache hits excluded)
    long long moves_cached = 0;       ///< moves whose energy change was reused from the move cache
    int moves_accepted = 0;
    int moves_refuted = 0;            ///< phase II moves undone: the rebuilt arrangement did not confirm their predicted decrease
    double phase1_s = 0, phase2_s = 0, phase3_s = 0, anneal_s = 0;
    double energy_phase1 = 0, energy_phase2 = 0, energy_phase3 = 0, energy_final = 0; ///< energy_phase3: after phase III (before the annealing search)
    int anneal_improvements = 0;      ///< annealing rounds that found a new best selection
    bool budget_exhausted = false;
};

struct SelectionResult {
    std::vector<int> selected; ///< indices into CandidateSet::curves
    RegionMesh2D mesh;         ///< the arrangement of the selected curves and the boundary, concave faces split
    double energy = 0.0;       ///< E(L) = sum over faces of E(f)
    SelectionStats stats;
};

/// The planar mesh of a set of selected curves together with the domain's boundary loops, and its energy.
/// The from-scratch reference evaluation (used by tests to check incremental updates).
SelectionResult evaluate_selection(const RegionDomain& domain, const CandidateSet& candidates, const std::vector<int>& selected,
                                   const SelectionOptions& options = {});

/// Phases I, II and III of Section 6.1 on one region.
SelectionResult select_curves(const RegionDomain& domain, const CandidateSet& candidates, const SelectionOptions& options = {});

/// The curve selection of one region as a steppable object: the current set of curves, its energy kept up
/// to date incrementally (only the faces a move touches are rebuilt), single moves and the three phases.
/// The domain and candidates must outlive it.
class CurveSelector {
public:
    CurveSelector(const RegionDomain& domain, const CandidateSet& candidates, const SelectionOptions& options = {});
    ~CurveSelector();
    CurveSelector(const CurveSelector&) = delete;
    CurveSelector& operator=(const CurveSelector&) = delete;

    double energy() const;                  ///< E(L) of the current selection (summed over the faces after every move)
    std::vector<int> selected() const;      ///< current curves, ascending
    bool usable(int curve) const;           ///< whether the curve may be selected at all
    int curve_at_port(int port) const;      ///< the selected curve using a port, or -1
    /// Energy change of replacing the selected curves `removed` by `added`; +infinity when the result is
    /// invalid (two curves on one port, an unusable curve, a flipped face).
    double move_delta(std::span<const int> removed, std::span<const int> added);
    /// Applies the move when its energy change is finite; returns whether it did.
    bool apply_move(std::span<const int> removed, std::span<const int> added);

    void run_phase1();   ///< greedy selection by the end-point angle heuristic (Figure 5)
    void run_phase2();   ///< steepest descent over swap, reconnect (and add/remove) moves (Figures 6, 7)
    void run_phase3();   ///< remove curves crossing at small angles, re-saturate, keep the best
    void run_anneal();   ///< SelectionOptions::anneal_rounds of the annealing search, keeping the best
    SelectionResult result() const; ///< the current selection, its mesh, energy and statistics

private:
    class Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace remesh
