// The defect reducer of the stitched mesh, internal to meshing/: its moves, their acceptance tests, an undoable edit log and the search over them (beyond the paper; its Table 1 counts the defects, Section 7).
//
// The search (defect_search.cpp) runs greedy rounds of improving moves and a lookahead of trials; the moves
// (defect_moves.cpp) are rated exactly and locally; the checks (defect_checks.cpp) keep every face simple, convex up
// to T-joints, unfolded and near the surface; the edits (defect_edits.cpp) apply moves, keep the connectivity index
// and log what a trial changed so that it can be taken back. defects.cpp has reduce_defects() around them.
#pragma once

#include "remesh/meshing/defects.h"
#include "remesh/meshing/near_surface.h"

#include "remesh/core/math.h"

#include <array>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace remesh::defect_detail {

inline int irregular(int valence) { return valence != 4 ? 1 : 0; }

struct Move {
    int excess = 0;         ///< change of the excess valence (edges beyond max_valence, vertices beyond max_face_size)
    int delta = 0;          ///< change of the defect count
    double deviation = 0.0; ///< largest deviation of a new face's corner from its regular polygon's angle
    int f = -1, g = -1;     ///< the faces replaced (g = -1 for a split)
    std::array<int, 4> vertices{-1, -1, -1, -1}; ///< the ends of the removed edge and of the added diagonal (-1: none)
    std::vector<std::vector<int>> faces; ///< what replaces f and g: one face (merge) or two (split, rotation)
    int h = -1;             ///< a shift: the face across the T-joint, replaced by faces[1] (f and g by faces[0])
    bool joined_features = false; ///< a shift or dissolve: the vertex's two kept edges are feature edges, joined into one
    bool dissolve = false;  ///< the vertex vertices[0] of two edges is removed from its faces f and g
    int face_delta = 0;     ///< the part of `delta` that is faces
};

/// The two parts of a polygon cut by its diagonal from corner i to corner j > i + 1, both in the polygon's order.
inline std::array<std::vector<int>, 2> cut(const std::vector<int>& polygon, int i, int j)
{
    std::vector<int> first(polygon.begin() + i, polygon.begin() + j + 1);
    std::vector<int> second(polygon.begin() + j, polygon.end());
    second.insert(second.end(), polygon.begin(), polygon.begin() + i + 1);
    return {std::move(first), std::move(second)};
}

class DefectReducer {
public:
    /// What a reducer and its trials share besides the mesh: the feature edges (with those joined across dissolved
    /// vertices), the dissolved vertices and the joined feature edges.
    struct State {
        std::unordered_set<std::uint64_t> features;
        std::vector<char> removed;                ///< vertices dissolved by shifts and dissolves
        std::vector<std::array<int, 2>> joined;   ///< feature edges u - x that replace u - v - x at a dissolved v
    };

    /// The faces of an edge: the first two, and how many (more than two: not manifold, never a move's).
    struct EdgeFaces {
        std::array<int, 2> face{-1, -1};
        int count = 0;
        void add(int f)
        {
            if (count < 2)
                face[count] = f;
            ++count;
        }
    };

    DefectReducer(PolygonMesh& mesh, const DefectOptions& options, State& state)
        : mesh_(mesh), options_(options), features_(state.features), removed_(state.removed), joined_(state.joined), state_(state)
    {
        if (removed_.size() != mesh.points.size()) { // the first reducer of this state: a trial shares it as it is
            removed_.assign(mesh.points.size(), 0);
            for (const auto& [a, b] : mesh.feature_edges)
                features_.insert(undirected_edge_key(a, b));
        }
    }

    /// Keeps the current faces as the surface that moves stay close to (stays_close) when DefectOptions::surface is
    /// not given, and starts the cache of stays_close's verdicts in either case.
    void keep_reference();

    /// One round: every improving move of the current mesh, best first, each on faces and vertices that no
    /// earlier move of the round touched. Returns whether any was applied.
    bool round(DefectResult& result);

    /// Rounds until one makes no move (or max_rounds of them).
    void rounds(DefectResult& result);

    /// Lookahead: a move that removes no defect is tried with the improving moves it makes possible around it
    /// (and, lookahead_depth 2, with a second such move and its own improving moves), applied in place and undone
    /// unless together they remove defects; every such trial on faces and vertices that no earlier kept trial of
    /// the pass touched is kept. Returns whether one was.
    bool lookahead(DefectResult& result);

    /// Removes the faces that merges and shifts left empty (renumbering the faces).
    void finish() { drop_empty_faces(); }

private:
    /// Starts a trial on the faces `local` (index() reads only those); every change is logged until undo() or
    /// end().
    void begin(std::vector<int> local);

    /// Takes back every change since begin().
    void undo();

    /// Where a trial's log stands, to go back to (undo_to).
    struct Savepoint {
        std::size_t faces = 0, removed = 0, features = 0, touched = 0, local = 0, face_count = 0, joined = 0;
    };
    Savepoint savepoint() const
    {
        return {undo_faces_.size(), undo_removed_.size(), undo_features_.size(), touched_.size(), local_faces_.size(),
                mesh_.faces.size(), joined_.size()};
    }
    /// Takes back the changes logged since `mark` (all of them for a default Savepoint; undo() then also drops the
    /// faces the trial added).
    void undo_to(const Savepoint& mark);

    /// The faces within three rings of a lookahead's first move (from this pass's index, valid where nothing
    /// changed yet): the trial's moves lie on the faces it changes and (a second move) the faces around them, and
    /// their vertices need their whole star for their valence. `in_rings` is all 0 before and after.
    std::vector<int> trial_faces(const Move& first, std::vector<char>& in_rings) const;
    /// Keeps the trial's changes: what it touched, before and after, is dirty for the rest of the pass.
    void keep_trial(std::vector<char>& dirty_face, std::vector<char>& dirty_vertex);

    /// The second step of a trial whose first move and its improving moves removed no defect in total (`gained`):
    /// each move around that removes none either (up to lookahead_seconds of them), with its own improving moves;
    /// the first whose total gain is one is kept (true, gained updated), the others are taken back.
    bool second_step(DefectResult& gained);

    /// Keeps every change since begin().
    void end() { logging_ = false; }

public:

private:
    /// Every acceptable move of the current mesh (index() first), best first.
    std::vector<Move> collect() const;

    /// Makes the move (its faces are moved out of it); a removed face is left empty (drop_empty_faces).
    void apply(Move& m, DefectResult& result);

    void dissolve(const Move& m);

    bool in_focus(int v) const { return focus_.empty() || focus_[v]; }
    bool any_in_focus(const std::vector<int>& face) const
    {
        return focus_.empty() || std::any_of(face.begin(), face.end(), [&](int v) { return focus_[v] != 0; });
    }
    /// Whether a move at v (a shift or dissolve, which reads v's faces and their vertices) is to be rated.
    bool near_focus(int v) const
    {
        return focus_.empty() || std::any_of(vertex_faces_[v].begin(), vertex_faces_[v].end(), [&](int f) { return any_in_focus(mesh_.faces[f]); });
    }

    /// Face f changes now (its epoch is the count of changes so far); nothing for a trial's face.
    void changed(int f);

    /// On the whole mesh (index() first), rates moves only at the vertices of the faces changed since `mark` and of
    /// the faces within `rings` rings of them, or everywhere; the mark moves to now. The mesh was left with no
    /// improving move (or no failed trial) elsewhere, and a move elsewhere keeps its rating.
    void focus_on_changes(std::size_t& mark, int rings, bool everywhere);
    /// Adds to `faces` (each marked in `seen`) the faces within `rings` rings of them, by shared vertices (index()).
    void grow_rings(std::vector<int>& faces, std::vector<char>& seen, int rings) const;

    std::uint64_t face_epoch(int f) const { return f < static_cast<int>(face_epoch_.size()) ? face_epoch_[f] : 0; }

    template <class It> static std::uint64_t hash_ints(It begin, It end, std::uint64_t h = kFnv1aBasis)
    {
        for (; begin != end; ++begin)
            h = fnv1a_mix(h, static_cast<std::uint32_t>(*begin));
        return h;
    }
    /// A move by its faces and vertices and the faces it makes.
    static std::uint64_t hash_move(const Move& m);

    /// A trial rates only moves at the vertices of the faces it changed so far: the mesh it starts from has no
    /// improving move left (the greedy rounds ran to the end, and its neighbourhood is clean), and a move elsewhere
    /// keeps the rating it had there.
    void focus_on_touched();
    /// The change of the irregular faces as far as it ranks moves (not at all without prefer_quads).
    int face_rank(const Move& m) const { return options_.prefer_quads ? m.face_delta : 0; }
    /// Whether m is a better move than `best` (none yet when best.f < 0): less excess, then fewer defects, then
    /// fewer irregular faces, then corners closer to the regular polygon's.
    bool better(const Move& m, const Move& best) const
    {
        const int m_faces = face_rank(m), best_faces = face_rank(best);
        return best.f < 0 || std::tie(m.excess, m.delta, m_faces, m.deviation) < std::tie(best.excess, best.delta, best_faces, best.deviation);
    }
    /// Whether m, its deviation not yet known (0), could still beat `best`.
    bool may_beat(const Move& m, const Move& best) const
    {
        const int m_faces = face_rank(m), best_faces = face_rank(best);
        return best.f < 0 || std::tie(m.excess, m.delta, m_faces) <= std::tie(best.excess, best.delta, best_faces);
    }
    /// A move is made when it lowers the excess valence at the cost of one defect at most, or removes defects
    /// without raising it, or (prefer_quads) trades irregular faces for as many irregular vertices.
    bool improves(const Move& m) const
    {
        return (m.excess < 0 && m.delta <= 1) || (m.excess == 0 && (m.delta < 0 || (m.delta == 0 && face_rank(m) < 0)));
    }
    /// Whether a pair's total gain is one: fewer defects, or as many with fewer irregular faces (prefer_quads).
    bool gains(const DefectResult& gained) const
    {
        return gained.excess_removed >= 0 &&
               (gained.defects_removed > 0 || (options_.prefer_quads && gained.defects_removed == 0 && gained.face_defects_removed > 0));
    }
    /// An improving move, or in a lookahead's first step (plateau_) one that costs one defect at most without
    /// raising the excess.
    bool acceptable(const Move& m) const
    {
        return plateau_ ? !improves(m) && m.excess == 0 && m.delta >= 0 && m.delta <= 1 : improves(m);
    }

    void index();

    /// The largest deviation of a corner of `face` from the regular polygon's angle, in its best-fit plane; +inf
    /// when the face is not a simple counter-clockwise polygon with every corner in the allowed range.
    double deviation(const std::vector<int>& face) const;

    Vec3 normal(const std::vector<int>& face) const { return doubled_vector_area(mesh_.points, face); }

    /// Whether every face of `made` lies within max_surface_distance of DefectOptions::surface, or without one of
    /// the mesh as it was before the reduction (its faces within two rings of the new face's vertices, each taken
    /// as the fan of triangles around its centroid: no corner is preferred), and does not turn against it under its
    /// centroid. A new face's samples are its centroid and the midpoints of its fan's spokes, of its edges and of
    /// its diagonals, so that a face warped out of its plane fails whichever way a viewer triangulates it. Measured
    /// against the first surface, not the last mesh, so that a chain of moves cannot drift away step by step.
    bool stays_close(const std::vector<std::vector<int>>& made) const;

    /// stays_close for one face against DefectOptions::surface: every sample near it, the centroid where its
    /// normal does not point against the face's.
    bool face_near_surface(const std::vector<int>& face) const;

    /// stays_close for one face, computed.
    bool face_stays_close(const std::vector<int>& face) const;
    /// Whether two face normals differ by at most the allowed bend (max_dihedral_deg).
    bool within_bend(const Vec3& a, const Vec3& b) const { return angle_between(a, b) <= options_.max_dihedral_deg * kRadPerDeg; }

    int vertex_excess(int valence) const { return std::max(0, valence - options_.max_valence); }
    int face_excess(int size) const { return std::max(0, size - options_.max_face_size); }

    /// The change of (excess, defects) when the vertices of `changes` gain or lose that many edges (a vertex may
    /// be listed twice); false when a vertex would keep fewer than three edges or a gain would pass max_valence.
    bool valence_change(std::initializer_list<std::pair<int, int>> changes, int& excess, int& delta) const;

    /// For the edge a - b between faces f and g: the merge of the two faces, or a rotation (the edge replaced by
    /// another diagonal of their union); the best one that improves, if any.
    void consider_edge(std::uint64_t key, int f, int g, std::vector<Move>& moves) const;

    /// A shift of the T-joint v (three edges: u - v - x along a face h, v - w into the faces f and g beside it): the
    /// edge v - w goes and v is dissolved from h and from the union of f and g, which take the edge u - x instead.
    void consider_shift(int v, std::vector<Move>& moves) const;

    /// A vertex of two edges a - v - b (a boundary sample no curve left on either side, say) dissolved from its two
    /// faces, which then share a - b.
    void consider_dissolve(int v, std::vector<Move>& moves) const;

    /// The edges at v with their faces.
    std::vector<std::pair<std::uint64_t, EdgeFaces>> vertex_edges(int v) const;

    const std::vector<int>& vertex_faces(int v) const { return vertex_faces_[v]; }

    /// The diagonal of face f (five or more vertices) that improves most, if any.
    void consider_splits(int f, std::vector<Move>& moves) const;

    void drop_empty_faces();

    /// The faces before the reduction, with the faces at each vertex and their centroids.
    struct Reference {
        std::vector<std::vector<int>> faces;
        std::vector<std::vector<int>> vertex_faces;
        std::vector<Vec3> centroids;
        struct PolygonHash {
            std::size_t operator()(const std::vector<int>& p) const { return static_cast<std::size_t>(hash_ints(p.begin(), p.end())); }
        };
        /// stays_close's verdict on each polygon asked about (starting at its smallest vertex)
        mutable std::unordered_map<std::vector<int>, bool, PolygonHash> verdicts;
    };

    PolygonMesh& mesh_;
    const DefectOptions& options_;
    std::shared_ptr<const Reference> reference_; ///< shared with the trials (its cache of verdicts too: one thread)
    std::unordered_set<std::uint64_t>& features_;
    std::vector<char>& removed_;
    std::vector<std::array<int, 2>>& joined_;
    State& state_;
    std::unordered_map<std::uint64_t, EdgeFaces> edge_faces_;
    std::vector<int> valence_;
    std::vector<char> on_boundary_; ///< vertices of an edge with one face (the mesh boundary)
    std::vector<std::vector<int>> vertex_faces_;
    std::vector<char> focus_;  ///< vertices whose moves are considered (empty: all)
    std::vector<int> focus_list_; ///< the vertices set in focus_
    std::vector<int> touched_; ///< faces that moves replaced or made, in order
    std::vector<int> local_faces_; ///< the faces index() reads (empty: all); a trial's neighbourhood
    bool plateau_ = false;     ///< collect moves that remove no defect (or cost one) instead of improving ones
    std::unique_ptr<DefectReducer> trial_; ///< the lookahead's trials, on this mesh and state
    std::uint64_t epoch_ = 0;              ///< changes made so far (the lookahead's trials that were kept count in)
    std::vector<std::uint64_t> face_epoch_; ///< per face, the epoch of its last change (0: none)
    struct Failure {
        std::uint64_t epoch = 0, rings = 0; ///< when it failed, and on which faces
    };
    std::unordered_map<std::uint64_t, Failure> failed_; ///< lookahead trials that failed, by their first move
    std::vector<int> changes_;             ///< the faces changed, in order (with repeats)
    std::size_t round_mark_ = 0, lookahead_mark_ = 0; ///< where in changes_ the last round's / pass's moves were rated
    bool everywhere_next_round_ = true, everywhere_next_lookahead_ = true; ///< the next rates moves on the whole mesh

    // A trial's log (begin(), undo()): the faces before their first change, in order, and what else changed.
    bool logging_ = false;
    std::vector<std::pair<int, std::vector<int>>> undo_faces_;
    std::size_t undo_face_count_ = 0, undo_joined_count_ = 0;
    std::vector<int> undo_removed_;
    std::vector<std::uint64_t> undo_features_;
};

/// Adds the moves counted in `gained` (and the defects they removed) to `result`.
void add_moves(DefectResult& result, const DefectResult& gained);

} // namespace remesh::defect_detail
