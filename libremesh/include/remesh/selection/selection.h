// Combinatorial curve selection minimizing the element energy E(L): arrangement, phases I-III (paper Section 6).
#pragma once

#include "remesh/candidates/candidates.h"
#include "remesh/core/element_energy.h"
#include "remesh/core/progress.h"

#include <cstdint>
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
    std::uint64_t seed = 1;           ///< seed for any randomized tie-breaking or search
    double time_budget_s = 60.0;      ///< wall-time budget for one region; the best configuration so far is returned when it runs out
    int max_moves = 1000000;          ///< cap on accepted moves
    ProgressCallback progress;        ///< called with stage "selection"
};

struct SelectionStats {
    int candidates = 0;
    long long moves_evaluated = 0;
    int moves_accepted = 0;
    double phase1_s = 0, phase2_s = 0, phase3_s = 0;
    double energy_phase1 = 0, energy_phase2 = 0, energy_final = 0;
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

} // namespace remesh
