// A set of selected curves with its arrangement, per-face energies and incremental move evaluation (paper Section 6.1).
#pragma once

#include "arrangement.h"
#include "core/key_map.h"
#include "remesh/selection/selection.h"

#include <cstdint>
#include <span>
#include <vector>

namespace remesh::selection_detail {

/// The energy change of a move and the faces of the current arrangement it depends on: the change stays
/// valid as long as all of these faces still exist.
struct MoveEvaluation {
    double delta = 0.0;
    std::vector<std::uint64_t> faces;
};

/// What one worker needs to evaluate moves while others do (Configuration::evaluate with a scratch): the
/// crossings and face energies it computed, which Configuration::absorb makes shared, marks over faces and the
/// arrays of the arrangements it builds.
struct EvaluationScratch {
    HitScratch hits;
    KeyMap<double> energies;  ///< E(f) by face hash
    std::vector<int> stamp;   ///< marks per face of the arrangement
    int stamp_value = 0;
    Arrangement local;        ///< the arrangement of a move's touched faces, rebuilt by every evaluation
    ArrangementBuffers buffers;
    std::vector<int> touched, curves, bedges; ///< an evaluation's touched faces and the curves and edges bounding them
};

/// The current selection L: its full arrangement (rebuilt when a move is applied), the energy E(L) kept as
/// a running sum of move deltas, and the local evaluation of a move that rebuilds only the faces it touches.
class Configuration {
public:
    Configuration(CurveGeometry& geometry, const SelectionOptions& options);

    /// Replaces the selection and recomputes everything from scratch.
    void reset(std::vector<int> selected);
    /// E(L) of the current arrangement (summed over its faces after every change).
    double energy() const { return energy_; }
    /// E(L) summed over the faces of the current full arrangement.
    double full_energy() const;
    /// full_energy(), or infinity while an unusable curve is selected.
    double current_energy() const;
    const std::vector<int>& selected() const { return selected_; }
    bool is_selected(int curve) const { return curve >= 0 && curve < static_cast<int>(slot_.size()) && slot_[curve] >= 0; }
    int port_owner(int port) const { return port_owner_[port]; }
    const Arrangement& arrangement() const { return arrangement_; }
    bool face_alive(std::uint64_t hash) const { return face_index_.find(hash) != nullptr; }
    /// Selected curves that bound a common face with `curve` (which must be selected).
    const std::vector<int>& neighbours(int curve) const { return neighbours_[slot_of(curve)]; }

    /// The energy change of removing `removed` (selected) and adding `added`, from the faces it touches only.
    /// With a `worker` scratch the shared caches are only read, so calls with distinct scratches may run
    /// concurrently (with no call without one); the result is the same with or without one.
    MoveEvaluation evaluate(std::span<const int> removed, std::span<const int> added, EvaluationScratch* worker = nullptr);
    /// Makes what `worker` computed shared (not concurrently with evaluate()).
    void absorb(EvaluationScratch& worker);
    /// Applies a move: rebuilds the arrangement and returns the change of E(L) it made, which the delta of
    /// evaluate() predicts.
    double apply(std::span<const int> removed, std::span<const int> added);

    /// The mesh of the current arrangement (concave faces split) and its energy from the face energies.
    RegionMesh2D mesh(double* energy) const;

private:
    /// Vertex cycles of the regular faces; an outline (a hole not yet connected to the outer loop) is spliced
    /// into the face containing it through a doubled edge between their closest vertices.
    std::vector<std::vector<int>> face_cycles() const;
    /// The cycle with a side nearest to p.
    int nearest_cycle(const std::vector<std::vector<int>>& cycles, const Vec2& p) const;

    /// The position of a selected curve in selected_.
    int slot_of(int curve) const;
    bool valid_move(std::span<const int> removed, std::span<const int> added) const;
    double face_energy(const Arrangement& arrangement, int face, EvaluationScratch* worker = nullptr);
    int old_face_of_piece(int curve, double s0, double s1, bool backwards) const;
    /// The faces a move touches, into the `touched` list of scratch_for(worker).
    void collect_touched(std::span<const int> removed, std::span<const int> added, EvaluationScratch* worker);
    EvaluationScratch& scratch_for(EvaluationScratch* worker) { return worker ? *worker : serial_; }
    void rebuild();

    CurveGeometry& geometry_;
    const SelectionOptions& options_;
    std::vector<int> selected_;                    ///< ascending
    std::vector<int> slot_;                        ///< per curve: its position in selected_, or -1
    std::vector<int> port_owner_;
    Arrangement arrangement_;
    std::vector<std::pair<int, int>> curve_edges_; ///< per slot: its edges [first, last) in arrangement_
    std::vector<double> face_energies_;            ///< per face of arrangement_ (0 for exterior faces)
    std::vector<std::uint64_t> face_hashes_;
    KeyMap<int> face_index_;                       ///< the hashes of the regular and outline faces
    std::vector<std::vector<int>> vertex_faces_;   ///< per boundary point: the faces around it
    std::vector<std::vector<int>> neighbours_;     ///< per slot
    KeyMap<double> energy_cache_;                  ///< E(f) by face hash
    EvaluationScratch serial_;                     ///< the scratch of rebuilds and of evaluations without a worker one
    double energy_ = 0.0;
};

} // namespace remesh::selection_detail
