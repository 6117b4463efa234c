// Defect reduction of the stitched mesh: merges, rotations, diagonal splits and T-joint shifts that lower the count of irregular faces and vertices (beyond the paper; its Table 1 counts them, Section 7).
//
// No move changes a vertex's position. A merge removes an edge between two faces, a rotation replaces it by another
// diagonal of their union, a split adds a diagonal to a face of five or more vertices, a shift removes the edge that
// leaves a T-joint into the faces beside it and dissolves the T-joint. The count that matters is Table 1's: faces
// with other than 4 vertices plus vertices with other than 4 edges. Each move changes it by the sizes of the faces it
// replaces and makes and by the valences of at most four vertices, so it is rated exactly and locally; a move is made
// only when it lowers that count (or the excess valence, see DefectOptions), and every face it makes is a simple,
// convex (up to T-joints) polygon that is not folded in 3D, turns no further from the faces it replaces than they
// do from each other, and stays near the surface (the input, or the mesh before the reduction). A lookahead tries
// moves that remove nothing by themselves, in place, and undoes them unless the moves they enable pay.
#include "remesh/meshing/meshing.h"
#include "remesh/meshing/near_surface.h"

#include "remesh/core/errors.h"
#include "remesh/core/math.h"

#include <algorithm>
#include <array>
#include <initializer_list>
#include <memory>
#include <cmath>
#include <numbers>
#include <unordered_map>
#include <unordered_set>

namespace remesh {

namespace {

int irregular(int valence) { return valence != 4 ? 1 : 0; }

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
std::array<std::vector<int>, 2> cut(const std::vector<int>& polygon, int i, int j)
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
    void keep_reference()
    {
        auto reference = std::make_shared<Reference>();
        reference->faces = mesh_.faces;
        reference->vertex_faces.assign(mesh_.points.size(), {});
        reference->centroids.reserve(mesh_.faces.size());
        for (std::size_t f = 0; f < mesh_.faces.size(); ++f) {
            Vec3 c = Vec3::Zero();
            for (int v : mesh_.faces[f]) {
                reference->vertex_faces[v].push_back(static_cast<int>(f));
                c += mesh_.points[v];
            }
            reference->centroids.push_back(c / static_cast<double>(std::max<std::size_t>(mesh_.faces[f].size(), 1)));
        }
        reference_ = std::move(reference);
    }

    /// One round: every improving move of the current mesh, best first, each on faces and vertices that no
    /// earlier move of the round touched. Returns whether any was applied.
    bool round(DefectResult& result)
    {
        index();
        if (local_faces_.empty()) { // the whole mesh: moves only where faces changed since the last round
            focus_on_changes(round_mark_, 0, everywhere_next_round_);
            everywhere_next_round_ = false;
        }
        std::vector<Move> moves = collect();
        std::vector<char> face_used(mesh_.faces.size(), 0), vertex_used(mesh_.points.size(), 0);
        bool applied = false;
        for (Move& m : moves) {
            if (face_used[m.f] || (m.g >= 0 && face_used[m.g]) || (m.h >= 0 && face_used[m.h]) ||
                std::any_of(m.vertices.begin(), m.vertices.end(), [&](int v) { return v >= 0 && vertex_used[v]; }))
                continue;
            for (int f : {m.f, m.g, m.h})
                if (f >= 0)
                    face_used[f] = 1;
            for (int v : m.vertices)
                if (v >= 0)
                    vertex_used[v] = 1;
            apply(m, result);
            applied = true;
        }
        return applied; // faces left empty stay until finish(), so face indices are stable meanwhile
    }

    /// Rounds until one makes no move (or max_rounds of them).
    void rounds(DefectResult& result)
    {
        for (int r = 0; r < options_.max_rounds; ++r)
            if (!round(result))
                return;
        everywhere_next_round_ = true; // not run to the end: moves may be left anywhere
    }

    /// Lookahead: a move that removes no defect is tried with the improving moves it makes possible around it
    /// (and, lookahead_depth 2, with a second such move and its own improving moves), applied in place and undone
    /// unless together they remove defects; every such trial on faces and vertices that no earlier kept trial of
    /// the pass touched is kept. Returns whether one was.
    bool lookahead(DefectResult& result)
    {
        index();
        // The first moves whose trials could end otherwise than last time: near faces changed since (a trial reads
        // its three rings), and any the last pass did not reach.
        focus_on_changes(lookahead_mark_, 4, everywhere_next_lookahead_);
        plateau_ = true;
        const std::vector<Move> moves = collect();
        plateau_ = false;
        if (!trial_) {
            trial_ = std::make_unique<DefectReducer>(mesh_, options_, state_);
            trial_->reference_ = reference_;
        }
        DefectReducer& trial = *trial_;
        std::vector<char> dirty_face(mesh_.faces.size(), 0), dirty_vertex(mesh_.points.size(), 0);
        std::vector<char> in_rings(mesh_.faces.size(), 0);
        int tried = 0;
        bool kept = false;
        everywhere_next_lookahead_ = false;
        for (const Move& first : moves) {
            if (tried >= options_.lookahead_trials) {
                everywhere_next_lookahead_ = true;
                break;
            }
            // The faces within three rings of the move (from this pass's index, valid where nothing changed yet):
            // the trial's moves lie on the faces it changes and (a second move) the faces around them, and their
            // vertices need their whole star for their valence.
            std::vector<int> rings{first.f};
            for (int f : {first.g, first.h})
                if (f >= 0)
                    rings.push_back(f);
            for (int f : rings)
                in_rings[f] = 1;
            grow_rings(rings, in_rings, 3);
            for (int f : rings)
                in_rings[f] = 0;
            if (std::any_of(rings.begin(), rings.end(), [&](int f) {
                    return dirty_face[f] || std::any_of(mesh_.faces[f].begin(), mesh_.faces[f].end(), [&](int v) { return dirty_vertex[v] != 0; });
                }))
                continue;
            ++tried;
            // A trial reads only its faces: one that failed on them as they are still fails.
            const std::uint64_t move_key = hash_move(first), rings_key = hash_ints(rings.begin(), rings.end());
            std::uint64_t last_change = 0;
            for (int f : rings)
                last_change = std::max(last_change, face_epoch(f));
            if (const auto it = failed_.find(move_key);
                it != failed_.end() && it->second.rings == rings_key && last_change <= it->second.epoch)
                continue;
            trial.begin(std::move(rings));
            DefectResult gained;
            Move m = first;
            trial.apply(m, gained);
            for (int r = 0; r < 2 && trial.round(gained); ++r) {
            }
            if (!gains(gained) && !(options_.lookahead_depth >= 2 && gained.defects_removed >= 0 && trial.second_step(gained))) {
                trial.undo();
                failed_[move_key] = {epoch_, rings_key};
                continue;
            }
            // Keep it; what it touched, before and after, is dirty for the rest of the pass.
            for (const auto& [f, old] : trial.undo_faces_)
                for (int v : old)
                    dirty_vertex[v] = 1;
            dirty_face.resize(mesh_.faces.size(), 0);
            in_rings.resize(mesh_.faces.size(), 0);
            for (int f : trial.touched_) {
                for (int v : mesh_.faces[f])
                    dirty_vertex[v] = 1;
                dirty_face[f] = 1;
                changed(f);
            }
            trial.end();
            result.merges += gained.merges;
            result.rotations += gained.rotations;
            result.splits += gained.splits;
            result.shifts += gained.shifts;
            result.dissolved += gained.dissolved;
            result.defects_removed += gained.defects_removed;
            result.face_defects_removed += gained.face_defects_removed;
            result.excess_removed += gained.excess_removed;
            ++result.lookahead_pairs;
            kept = true;
        }
        return kept;
    }

    /// Removes the faces that merges and shifts left empty (renumbering the faces).
    void finish() { drop_empty_faces(); }

private:
    /// Starts a trial on the faces `local` (index() reads only those); every change is logged until undo() or
    /// end().
    void begin(std::vector<int> local)
    {
        local_faces_ = std::move(local);
        touched_.clear();
        undo_faces_.clear();
        undo_removed_.clear();
        undo_features_.clear();
        undo_face_count_ = mesh_.faces.size();
        undo_joined_count_ = joined_.size();
        logging_ = true;
    }

    /// Takes back every change since begin().
    void undo()
    {
        undo_to({});
        mesh_.faces.resize(undo_face_count_);
        if (mesh_.face_region.size() > undo_face_count_)
            mesh_.face_region.resize(undo_face_count_);
        joined_.resize(undo_joined_count_);
        logging_ = false;
    }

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
    void undo_to(const Savepoint& mark)
    {
        for (std::size_t k = undo_faces_.size(); k-- > mark.faces;)
            mesh_.faces[undo_faces_[k].first] = std::move(undo_faces_[k].second);
        undo_faces_.resize(mark.faces);
        for (std::size_t k = mark.removed; k < undo_removed_.size(); ++k)
            removed_[undo_removed_[k]] = 0;
        undo_removed_.resize(mark.removed);
        for (std::size_t k = mark.features; k < undo_features_.size(); ++k)
            features_.erase(undo_features_[k]);
        undo_features_.resize(mark.features);
        if (mark.face_count > 0) { // a savepoint inside the trial: faces added since are dropped, and their logs
            mesh_.faces.resize(mark.face_count);
            if (mesh_.face_region.size() > mark.face_count)
                mesh_.face_region.resize(mark.face_count);
            touched_.resize(mark.touched);
            local_faces_.resize(mark.local);
            joined_.resize(mark.joined);
        }
    }

    /// The second step of a trial whose first move and its improving moves removed no defect in total (`gained`):
    /// each move around that removes none either (up to lookahead_seconds of them), with its own improving moves;
    /// the first whose total gain is one is kept (true, gained updated), the others are taken back.
    bool second_step(DefectResult& gained)
    {
        index();
        // Second moves at the vertices of the changed faces and of the faces around them.
        const std::vector<int> at_changed_faces = focus_list_;
        for (int v : at_changed_faces)
            for (int f : vertex_faces_[v])
                for (int u : mesh_.faces[f])
                    if (!focus_[u]) {
                        focus_[u] = 1;
                        focus_list_.push_back(u);
                    }
        std::sort(focus_list_.begin(), focus_list_.end());
        plateau_ = true;
        const std::vector<Move> seconds = collect();
        plateau_ = false;
        const Savepoint mark = savepoint();
        int tried = 0;
        for (const Move& second : seconds) {
            if (tried++ >= options_.lookahead_seconds)
                break;
            DefectResult total = gained;
            Move m = second;
            apply(m, total);
            for (int r = 0; r < 2 && round(total); ++r) {
            }
            if (gains(total)) {
                gained = total;
                return true;
            }
            undo_to(mark);
        }
        return false;
    }

    /// Keeps every change since begin().
    void end() { logging_ = false; }

public:

private:
    /// Every acceptable move of the current mesh (index() first), best first.
    std::vector<Move> collect() const
    {
        std::vector<Move> moves;
        for (const auto& [key, faces] : edge_faces_)
            if (faces.count == 2)
                consider_edge(key, faces.face[0], faces.face[1], moves);
        if (local_faces_.empty()) {
            for (int f = 0; f < static_cast<int>(mesh_.faces.size()); ++f)
                consider_splits(f, moves);
            for (int v = 0; v < static_cast<int>(mesh_.points.size()); ++v)
                consider_shift(v, moves);
        } else { // a trial: its faces, and the vertices of the faces at the vertices in focus
            for (int f : local_faces_)
                consider_splits(f, moves);
            std::vector<int> around;
            for (int v : focus_list_)
                for (int f : vertex_faces_[v])
                    around.insert(around.end(), mesh_.faces[f].begin(), mesh_.faces[f].end());
            std::sort(around.begin(), around.end());
            around.erase(std::unique(around.begin(), around.end()), around.end());
            for (int v : around)
                consider_shift(v, moves);
        }
        std::sort(moves.begin(), moves.end(), [this](const Move& x, const Move& y) {
            const int x_faces = face_rank(x), y_faces = face_rank(y);
            return std::tie(x.excess, x.delta, x_faces, x.deviation, x.f, x.g, x.vertices) <
                   std::tie(y.excess, y.delta, y_faces, y.deviation, y.f, y.g, y.vertices);
        });
        return moves;
    }

    /// Makes the move (its faces are moved out of it); a removed face is left empty (drop_empty_faces).
    void apply(Move& m, DefectResult& result)
    {
        for (int f : {m.f, m.g, m.h})
            if (f >= 0) {
                changed(f);
                touched_.push_back(f);
                if (logging_) // also a face the trial made: a savepoint inside it may come before the change
                    undo_faces_.emplace_back(f, mesh_.faces[f]);
            }
        if (m.g < 0 && m.h < 0 && !m.dissolve) {
            changed(static_cast<int>(mesh_.faces.size()));
            touched_.push_back(static_cast<int>(mesh_.faces.size())); // the split's second face
            if (!local_faces_.empty())
                local_faces_.push_back(static_cast<int>(mesh_.faces.size()));
        }
        mesh_.faces[m.f] = std::move(m.faces[0]);
        if (m.dissolve) {
            mesh_.faces[m.g] = std::move(m.faces[1]);
            dissolve(m);
            ++result.dissolved;
        } else if (m.h >= 0) { // a shift: f and g merged, h and the merged face without the T-joint m.vertices[0]
            mesh_.faces[m.g].clear();
            mesh_.faces[m.h] = std::move(m.faces[1]);
            dissolve(m);
            ++result.shifts;
        } else if (m.g < 0) {
            mesh_.faces.push_back(std::move(m.faces[1]));
            if (!mesh_.face_region.empty())
                mesh_.face_region.push_back(mesh_.face_region[m.f]);
            ++result.splits;
        } else if (m.faces.size() == 2) {
            mesh_.faces[m.g] = std::move(m.faces[1]);
            ++result.rotations;
        } else {
            mesh_.faces[m.g].clear();
            ++result.merges;
        }
        result.defects_removed -= m.delta;
        result.face_defects_removed -= m.face_delta;
        result.excess_removed -= m.excess;
    }

    void dissolve(const Move& m)
    {
        removed_[m.vertices[0]] = 1;
        if (logging_)
            undo_removed_.push_back(m.vertices[0]);
        if (m.joined_features) { // the joined edge is a feature from now on: no later move removes it
            joined_.push_back({m.vertices[2], m.vertices[3]});
            if (features_.insert(undirected_edge_key(m.vertices[2], m.vertices[3])).second && logging_)
                undo_features_.push_back(undirected_edge_key(m.vertices[2], m.vertices[3]));
        }
    }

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
    void changed(int f)
    {
        if (logging_)
            return; // a trial's changes: the reducer it runs for records those it keeps
        if (f >= static_cast<int>(face_epoch_.size()))
            face_epoch_.resize(f + 1, 0);
        face_epoch_[f] = ++epoch_;
        changes_.push_back(f);
    }

    /// On the whole mesh (index() first), rates moves only at the vertices of the faces changed since `mark` and of
    /// the faces within `rings` rings of them, or everywhere; the mark moves to now. The mesh was left with no
    /// improving move (or no failed trial) elsewhere, and a move elsewhere keeps its rating.
    void focus_on_changes(std::size_t& mark, int rings, bool everywhere)
    {
        for (int v : focus_list_)
            focus_[v] = 0;
        focus_list_.clear();
        if (everywhere) {
            focus_.clear(); // empty: every vertex
            mark = changes_.size();
            return;
        }
        focus_.resize(mesh_.points.size(), 0);
        std::vector<int> faces;
        std::vector<char> seen(mesh_.faces.size(), 0);
        for (std::size_t k = mark; k < changes_.size(); ++k)
            if (changes_[k] < static_cast<int>(mesh_.faces.size()) && !seen[changes_[k]]) {
                seen[changes_[k]] = 1;
                faces.push_back(changes_[k]);
            }
        grow_rings(faces, seen, rings);
        for (int f : faces)
            for (int v : mesh_.faces[f])
                if (!focus_[v]) {
                    focus_[v] = 1;
                    focus_list_.push_back(v);
                }
        mark = changes_.size();
    }
    /// Adds to `faces` (each marked in `seen`) the faces within `rings` rings of them, by shared vertices (index()).
    void grow_rings(std::vector<int>& faces, std::vector<char>& seen, int rings) const
    {
        std::size_t begin = 0;
        for (int ring = 0; ring < rings; ++ring) {
            const std::size_t end = faces.size();
            for (std::size_t k = begin; k < end; ++k)
                for (int v : mesh_.faces[faces[k]])
                    for (int f : vertex_faces_[v])
                        if (!seen[f]) {
                            seen[f] = 1;
                            faces.push_back(f);
                        }
            begin = end;
        }
    }

    std::uint64_t face_epoch(int f) const { return f < static_cast<int>(face_epoch_.size()) ? face_epoch_[f] : 0; }

    template <class It> static std::uint64_t hash_ints(It begin, It end, std::uint64_t h = 1469598103934665603ull)
    {
        for (; begin != end; ++begin)
            h = (h ^ static_cast<std::uint32_t>(*begin)) * 1099511628211ull;
        return h;
    }
    /// A move by its faces and vertices and the faces it makes.
    static std::uint64_t hash_move(const Move& m)
    {
        const std::array<int, 3> faces{m.f, m.g, m.h};
        std::uint64_t h = hash_ints(faces.begin(), faces.end());
        h = hash_ints(m.vertices.begin(), m.vertices.end(), h);
        for (const auto& face : m.faces)
            h = hash_ints(face.begin(), face.end(), h ^ 0x9e3779b97f4a7c15ull);
        return h;
    }

    /// A trial rates only moves at the vertices of the faces it changed so far: the mesh it starts from has no
    /// improving move left (the greedy rounds ran to the end, and its neighbourhood is clean), and a move elsewhere
    /// keeps the rating it had there.
    void focus_on_touched()
    {
        focus_.resize(mesh_.points.size(), 0);
        for (int v : focus_list_)
            focus_[v] = 0;
        focus_list_.clear();
        for (int f : touched_)
            for (int v : mesh_.faces[f])
                if (!focus_[v]) {
                    focus_[v] = 1;
                    focus_list_.push_back(v);
                }
        std::sort(focus_list_.begin(), focus_list_.end());
    }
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

    void index()
    {
        edge_faces_.clear();
        if (local_faces_.empty()) {
            valence_.assign(mesh_.points.size(), 0);
            on_boundary_.assign(mesh_.points.size(), 0);
            vertex_faces_.assign(mesh_.points.size(), {});
        } else { // a trial: only the vertices of its faces (and in focus) are read, and only they are reset
            valence_.resize(mesh_.points.size(), 0);
            on_boundary_.resize(mesh_.points.size(), 0);
            vertex_faces_.resize(mesh_.points.size());
            const auto reset = [&](int v) {
                valence_[v] = 0;
                on_boundary_[v] = 0;
                vertex_faces_[v].clear();
            };
            for (int f : local_faces_)
                for (int v : mesh_.faces[f])
                    reset(v);
            for (int v : focus_list_) // a vertex in focus that a move dissolved is in no face any more
                reset(v);
            focus_on_touched();
        }
        const int count = local_faces_.empty() ? static_cast<int>(mesh_.faces.size()) : static_cast<int>(local_faces_.size());
        for (int k = 0; k < count; ++k) {
            const int f = local_faces_.empty() ? k : local_faces_[k];
            const auto& face = mesh_.faces[f];
            for (std::size_t i = 0; i < face.size(); ++i) {
                const int u = face[i], v = face[(i + 1) % face.size()]; // in range: reduce_defects checked them
                EdgeFaces& faces = edge_faces_[undirected_edge_key(u, v)];
                if (faces.count == 0) {
                    ++valence_[u];
                    ++valence_[v];
                }
                faces.add(f);
                vertex_faces_[u].push_back(f);
            }
        }
        for (const auto& [key, faces] : edge_faces_)
            if (faces.count == 1) {
                const auto [u, v] = edge_key_vertices(key);
                on_boundary_[u] = on_boundary_[v] = 1;
            }
    }

    /// The largest deviation of a corner of `face` from the regular polygon's angle, in its best-fit plane; +inf
    /// when the face is not a simple counter-clockwise polygon with every corner in the allowed range.
    double deviation(const std::vector<int>& face) const
    {
        std::vector<Vec3> corners;
        corners.reserve(face.size());
        for (int v : face)
            corners.push_back(mesh_.points[v]);
        const std::vector<Vec2> flat = project_to_plane(std::span<const Vec3>(corners));
        if (!(signed_area(std::span<const Vec2>(flat)) > 0.0))
            return kInf;
        const std::vector<double> angles = interior_angles(std::span<const Vec2>(flat));
        const double n = static_cast<double>(face.size());
        const double regular = std::numbers::pi * (n - 2.0) / n;
        const double largest = (face.size() > 4 ? options_.max_t_joint_angle_deg : options_.max_angle_deg) * kRadPerDeg;
        double turning = 0.0, worst = 0.0;
        for (double g : angles) {
            if (!(g >= options_.min_angle_deg * kRadPerDeg && g <= largest))
                return kInf;
            turning += std::numbers::pi - g;
            worst = std::max(worst, std::abs(g - regular));
        }
        if (std::abs(turning - 2.0 * std::numbers::pi) > 1e-6) // winds more than once: not simple
            return kInf;
        // In 3D every corner turns the same way about the face's normal (the bimedians' cross product for a quad, as
        // split_folded_quads measures it): a face flat in its plane can still be folded across a diagonal.
        const std::size_t m = corners.size();
        const Vec3 axis = m == 4 ? ((corners[1] - corners[0]) + (corners[2] - corners[3]))
                                         .cross((corners[2] - corners[1]) + (corners[3] - corners[0]))
                                   : normal(face);
        if (!(axis.norm() > 0.0))
            return kInf;
        const double least_sine =
            m > 4 ? std::sin((180.0 - options_.max_t_joint_angle_deg) * kRadPerDeg) : std::sin(options_.min_angle_deg * kRadPerDeg);
        for (std::size_t k = 0; k < m; ++k) {
            const Vec3 in = corners[(k + m - 1) % m] - corners[k], out = corners[(k + 1) % m] - corners[k];
            const double l = in.norm() * out.norm() * axis.norm();
            if (!(l > 0.0) || out.cross(in).dot(axis) / l < least_sine)
                return kInf;
        }
        return worst;
    }

    Vec3 normal(const std::vector<int>& face) const { return doubled_vector_area(mesh_.points, face); }

    /// Whether every face of `made` lies within max_surface_distance of DefectOptions::surface, or without one of
    /// the mesh as it was before the reduction (its faces within two rings of the new face's vertices, each taken
    /// as the fan of triangles around its centroid: no corner is preferred), and does not turn against it under its
    /// centroid. A new face's samples are its centroid and the midpoints of its fan's spokes, of its edges and of
    /// its diagonals, so that a face warped out of its plane fails whichever way a viewer triangulates it. Measured
    /// against the first surface, not the last mesh, so that a chain of moves cannot drift away step by step.
    bool stays_close(const std::vector<std::vector<int>>& made) const
    {
        if (!options_.surface && !(options_.max_surface_distance < kInf))
            return true;
        for (const auto& face : made) {
            // No point moves and the old mesh stays: the verdict on a polygon holds for the whole reduction.
            std::vector<int> key(face);
            std::rotate(key.begin(), std::min_element(key.begin(), key.end()), key.end());
            const auto [it, inserted] = reference_->verdicts.try_emplace(std::move(key), false);
            if (inserted)
                it->second = face_stays_close(face);
            if (!it->second)
                return false;
        }
        return true;
    }

    /// stays_close for one face against DefectOptions::surface: every sample near it, the centroid where its
    /// normal does not point against the face's.
    bool face_near_surface(const std::vector<int>& face) const
    {
        Vec3 c = Vec3::Zero();
        for (int v : face)
            c += mesh_.points[v];
        c /= static_cast<double>(face.size());
        const NearSurface& surface = *options_.surface;
        const std::optional<Vec3> under = surface.normal_within(c);
        if (!under || !(normal(face).dot(*under) > 0.0))
            return false;
        for (std::size_t i = 0; i < face.size(); ++i) {
            const Vec3& p = mesh_.points[face[i]];
            if (!surface.within(0.5 * (c + p)))
                return false;
            for (std::size_t j = i + 1; j < face.size(); ++j) // its edges and diagonals: any triangulation
                if (!surface.within(0.5 * (p + mesh_.points[face[j]])))
                    return false;
        }
        return true;
    }

    /// stays_close for one face, computed.
    bool face_stays_close(const std::vector<int>& face) const
    {
        if (options_.surface)
            return face_near_surface(face);
        const double tolerance = options_.max_surface_distance;
        const Reference& reference = *reference_;
        std::vector<int> near_faces;
        for (int v : face)
            for (int f : reference.vertex_faces[v])
                for (int u : reference.faces[f])
                    near_faces.insert(near_faces.end(), reference.vertex_faces[u].begin(), reference.vertex_faces[u].end());
        std::sort(near_faces.begin(), near_faces.end());
        near_faces.erase(std::unique(near_faces.begin(), near_faces.end()), near_faces.end());
        Vec3 c = Vec3::Zero();
        for (int v : face)
            c += mesh_.points[v];
        c /= static_cast<double>(face.size());
        const auto near = [&](const Vec3& p) {
            for (int f : near_faces) {
                const auto& old = reference.faces[f];
                for (std::size_t i = 0; i < old.size(); ++i)
                    if (point_triangle_distance(p, reference.centroids[f], mesh_.points[old[i]], mesh_.points[old[(i + 1) % old.size()]]) <= tolerance)
                        return true;
            }
            return false;
        };
        // The centroid near the old surface, on an old face that the new one does not turn against.
        double closest = kInf;
        int under = -1;
        for (int f : near_faces) {
            const auto& old = reference.faces[f];
            for (std::size_t i = 0; i < old.size(); ++i) {
                const double d = point_triangle_distance(c, reference.centroids[f], mesh_.points[old[i]], mesh_.points[old[(i + 1) % old.size()]]);
                if (d < closest) {
                    closest = d;
                    under = f;
                }
            }
        }
        if (!(closest <= tolerance) || !(normal(face).dot(normal(reference.faces[under])) > 0.0))
            return false;
        for (std::size_t i = 0; i < face.size(); ++i) {
            const Vec3& p = mesh_.points[face[i]];
            if (!near(0.5 * (c + p)))
                return false;
            for (std::size_t j = i + 1; j < face.size(); ++j) // its edges and diagonals: any triangulation
                if (!near(0.5 * (p + mesh_.points[face[j]])))
                    return false;
        }
        return true;
    }
    /// Whether two face normals differ by at most the allowed bend (max_dihedral_deg).
    bool within_bend(const Vec3& a, const Vec3& b) const { return angle_between(a, b) <= options_.max_dihedral_deg * kRadPerDeg; }

    int vertex_excess(int valence) const { return std::max(0, valence - options_.max_valence); }
    int face_excess(int size) const { return std::max(0, size - options_.max_face_size); }

    /// The change of (excess, defects) when the vertices of `changes` gain or lose that many edges (a vertex may
    /// be listed twice); false when a vertex would keep fewer than three edges or a gain would pass max_valence.
    bool valence_change(std::initializer_list<std::pair<int, int>> changes, int& excess, int& delta) const
    {
        std::array<std::pair<int, int>, 4> net{};
        int n = 0;
        for (const auto& [v, d] : changes) {
            int k = 0;
            while (k < n && net[k].first != v)
                ++k;
            if (k == n)
                net[n++] = {v, 0};
            net[k].second += d;
        }
        for (int k = 0; k < n; ++k) {
            const auto [v, d] = net[k];
            const int before = valence_[v], after = before + d;
            if (d == 0)
                continue;
            if (on_boundary_[v])
                return false; // its regular valence is not 4: left as it is
            if (after < 3 || (d > 0 && after > options_.max_valence))
                return false;
            excess += vertex_excess(after) - vertex_excess(before);
            delta += irregular(after) - irregular(before);
        }
        return true;
    }

    /// For the edge a - b between faces f and g: the merge of the two faces, or a rotation (the edge replaced by
    /// another diagonal of their union); the best one that improves, if any.
    void consider_edge(std::uint64_t key, int f, int g, std::vector<Move>& moves) const
    {
        if (features_.count(key))
            return; // a sharp feature stays an edge
        const auto [a, b] = edge_key_vertices(key);
        const std::vector<int>& face = mesh_.faces[f];
        const std::vector<int>& other = mesh_.faces[g];
        if (!any_in_focus(face) && !any_in_focus(other))
            return; // its rating reads the valences of the faces' vertices
        // The edge as f walks it.
        const auto ia = std::find(face.begin(), face.end(), a) - face.begin();
        const bool forward = face[(ia + 1) % face.size()] == b;
        const int from = forward ? a : b, to = forward ? b : a;
        const std::vector<int> joined = join_faces(face, other, from, to); // to ... from, then other's
        if (joined.empty())
            return;
        const Vec3 normal_f = normal(face), normal_g = normal(other);
        if (!within_bend(normal_f, normal_g))
            return;
        const int n = static_cast<int>(joined.size());
        const int faces_before = irregular(static_cast<int>(face.size())) + irregular(static_cast<int>(other.size()));
        const int faces_excess_before = face_excess(static_cast<int>(face.size())) + face_excess(static_cast<int>(other.size()));
        Move best;
        const auto offer = [&](Move&& m) {
            if (!acceptable(m) || !may_beat(m, best))
                return;
            m.deviation = 0.0;
            for (const auto& part : m.faces) {
                // A new face turns no further from either old face than they may from each other.
                const Vec3 normal_part = normal(part);
                if (!within_bend(normal_part, normal_f) || !within_bend(normal_part, normal_g))
                    return;
                m.deviation = std::max(m.deviation, deviation(part));
            }
            if (m.deviation < kInf && better(m, best) && stays_close(m.faces))
                best = std::move(m);
        };
        if (n <= options_.max_face_size) {
            Move m{face_excess(n) - faces_excess_before, irregular(n) - faces_before, 0.0, std::min(f, g), std::max(f, g),
                   {a, b, -1, -1}, {joined}};
            m.face_delta = m.delta;
            if (valence_change({{a, -1}, {b, -1}}, m.excess, m.delta))
                offer(std::move(m));
        }
        const int end = static_cast<int>(face.size()) - 1; // joined[0] and joined[end] are the edge's ends
        for (int i = 0; i < n; ++i)
            for (int j = i + 2; j < n; ++j) {
                if ((i == 0 && j == n - 1) || (i == 0 && j == end))
                    continue; // neighbours, or the edge itself
                const int size1 = j - i + 1, size2 = n - (j - i) + 1;
                if (size1 > options_.max_face_size || size2 > options_.max_face_size ||
                    edge_faces_.count(undirected_edge_key(joined[i], joined[j])))
                    continue;
                Move m{face_excess(size1) + face_excess(size2) - faces_excess_before,
                       irregular(size1) + irregular(size2) - faces_before, 0.0, f, g,
                       {a, b, joined[i], joined[j]}, {}};
                m.face_delta = m.delta;
                if (!valence_change({{a, -1}, {b, -1}, {joined[i], 1}, {joined[j], 1}}, m.excess, m.delta))
                    continue;
                auto [part1, part2] = cut(joined, i, j);
                m.faces = {std::move(part1), std::move(part2)};
                offer(std::move(m));
            }
        if (best.f >= 0)
            moves.push_back(std::move(best));
    }

    /// A shift of the T-joint v (three edges: u - v - x along a face h, v - w into the faces f and g beside it): the
    /// edge v - w goes and v is dissolved from h and from the union of f and g, which take the edge u - x instead.
    void consider_shift(int v, std::vector<Move>& moves) const
    {
        if (!near_focus(v))
            return;
        if (valence_[v] == 2 && !on_boundary_[v])
            return consider_dissolve(v, moves);
        if (valence_[v] != 3 || on_boundary_[v])
            return;
        Move best;
        for (const auto& [key, faces] : vertex_edges(v)) {
            if (faces.count != 2 || features_.count(key))
                continue;
            const auto [p, q] = edge_key_vertices(key);
            const int w = p == v ? q : p;
            const int f = faces.face[0], g = faces.face[1];
            int h = -1; // v's third face
            for (int k : vertex_faces(v))
                if (k != f && k != g)
                    h = k;
            if (h < 0)
                continue;
            const std::vector<int>& across = mesh_.faces[h];
            const auto iv = std::find(across.begin(), across.end(), v) - across.begin();
            const int n_h = static_cast<int>(across.size());
            const int u = across[(iv + n_h - 1) % n_h], x = across[(iv + 1) % n_h];
            const bool feature_u = features_.count(undirected_edge_key(u, v)) > 0, feature_x = features_.count(undirected_edge_key(v, x)) > 0;
            if (feature_u != feature_x || u == w || x == w || edge_faces_.count(undirected_edge_key(u, x)))
                continue; // a feature would end at nothing, or u - x exists already
            const std::vector<int>& face = mesh_.faces[f];
            const std::vector<int>& other = mesh_.faces[g];
            const auto i = std::find(face.begin(), face.end(), v) - face.begin();
            const bool forward = face[(i + 1) % face.size()] == w;
            std::vector<int> merged = join_faces(face, other, forward ? v : w, forward ? w : v);
            if (merged.empty())
                continue;
            merged.erase(std::find(merged.begin(), merged.end(), v));
            std::vector<int> shortened(across);
            shortened.erase(shortened.begin() + iv);
            const int size_m = static_cast<int>(merged.size()), size_h = static_cast<int>(shortened.size());
            if (size_m < 3 || size_m > options_.max_face_size || size_h < 3)
                continue;
            Move m{face_excess(size_m) + face_excess(size_h) - face_excess(static_cast<int>(face.size())) -
                       face_excess(static_cast<int>(other.size())) - face_excess(n_h),
                   irregular(size_m) + irregular(size_h) - irregular(static_cast<int>(face.size())) -
                       irregular(static_cast<int>(other.size())) - irregular(n_h) - irregular(valence_[v]),
                   0.0, std::min(f, g), std::max(f, g), {v, w, u, x}, {}, h, feature_u};
            m.face_delta = m.delta + irregular(valence_[v]);
            if (!valence_change({{w, -1}}, m.excess, m.delta) || !acceptable(m) || !may_beat(m, best))
                continue;
            const Vec3 normal_f = normal(face), normal_g = normal(other), normal_m = normal(merged);
            if (!within_bend(normal_f, normal_g) || !within_bend(normal_m, normal_f) || !within_bend(normal_m, normal_g) ||
                !within_bend(normal(shortened), normal(across)))
                continue;
            m.deviation = std::max(deviation(merged), deviation(shortened));
            if (!(m.deviation < kInf) || !better(m, best))
                continue;
            m.faces = {std::move(merged), std::move(shortened)};
            if (stays_close(m.faces))
                best = std::move(m);
        }
        if (best.f >= 0)
            moves.push_back(std::move(best));
    }

    /// A vertex of two edges a - v - b (a boundary sample no curve left on either side, say) dissolved from its two
    /// faces, which then share a - b.
    void consider_dissolve(int v, std::vector<Move>& moves) const
    {
        const std::vector<int>& around = vertex_faces(v);
        if (around.size() != 2)
            return;
        const int f = std::min(around[0], around[1]), g = std::max(around[0], around[1]);
        const std::vector<int>& face = mesh_.faces[f];
        const auto iv = std::find(face.begin(), face.end(), v) - face.begin();
        const int n = static_cast<int>(face.size());
        const int a = face[(iv + n - 1) % n], b = face[(iv + 1) % n];
        const bool feature_a = features_.count(undirected_edge_key(a, v)) > 0, feature_b = features_.count(undirected_edge_key(v, b)) > 0;
        if (a == b || feature_a != feature_b || edge_faces_.count(undirected_edge_key(a, b)))
            return;
        std::vector<int> first(face), second(mesh_.faces[g]);
        first.erase(first.begin() + iv);
        second.erase(std::find(second.begin(), second.end(), v));
        const int size1 = static_cast<int>(first.size()), size2 = static_cast<int>(second.size());
        const int n_g = static_cast<int>(mesh_.faces[g].size());
        if (size1 < 3 || size2 < 3)
            return;
        Move m{face_excess(size1) + face_excess(size2) - face_excess(n) - face_excess(n_g),
               irregular(size1) + irregular(size2) - irregular(n) - irregular(n_g) - irregular(valence_[v]),
               0.0, f, g, {v, -1, a, b}, {}, -1, feature_a, true};
        m.face_delta = m.delta + irregular(valence_[v]);
        if (!acceptable(m))
            return;
        if (!within_bend(normal(first), normal(face)) || !within_bend(normal(second), normal(mesh_.faces[g])))
            return;
        m.deviation = std::max(deviation(first), deviation(second));
        if (!(m.deviation < kInf))
            return;
        m.faces = {std::move(first), std::move(second)};
        if (stays_close(m.faces))
            moves.push_back(std::move(m));
    }

    /// The edges at v with their faces.
    std::vector<std::pair<std::uint64_t, EdgeFaces>> vertex_edges(int v) const
    {
        std::vector<std::pair<std::uint64_t, EdgeFaces>> out;
        for (int f : vertex_faces(v)) {
            const auto& face = mesh_.faces[f];
            const auto i = std::find(face.begin(), face.end(), v) - face.begin();
            for (int neighbour : {face[(i + 1) % face.size()], face[(i + face.size() - 1) % face.size()]}) {
                const std::uint64_t key = undirected_edge_key(v, neighbour);
                if (std::none_of(out.begin(), out.end(), [&](const auto& e) { return e.first == key; }))
                    out.emplace_back(key, edge_faces_.at(key));
            }
        }
        std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
        return out;
    }

    const std::vector<int>& vertex_faces(int v) const { return vertex_faces_[v]; }

    /// The diagonal of face f (five or more vertices) that improves most, if any.
    void consider_splits(int f, std::vector<Move>& moves) const
    {
        const std::vector<int>& face = mesh_.faces[f];
        const int n = static_cast<int>(face.size());
        if (n < 5 || !any_in_focus(face))
            return;
        Move best;
        for (int i = 0; i < n; ++i)
            for (int j = i + 2; j < n; ++j) {
                if (i == 0 && j == n - 1)
                    continue; // neighbours
                const int a = face[i], b = face[j];
                const int size1 = j - i + 1, size2 = n - (j - i) + 1;
                if (size1 > options_.max_face_size || size2 > options_.max_face_size ||
                    edge_faces_.count(undirected_edge_key(a, b)))
                    continue;
                Move m{face_excess(size1) + face_excess(size2) - face_excess(n), irregular(size1) + irregular(size2) - irregular(n),
                       0.0, f, -1, {a, b, -1, -1}, {}};
                m.face_delta = m.delta;
                if (!valence_change({{a, 1}, {b, 1}}, m.excess, m.delta) || !acceptable(m) || !may_beat(m, best))
                    continue;
                auto [part1, part2] = cut(face, i, j);
                m.deviation = std::max(deviation(part1), deviation(part2));
                if (!(m.deviation < kInf) || !better(m, best))
                    continue;
                m.faces = {std::move(part1), std::move(part2)};
                if (stays_close(m.faces))
                    best = std::move(m);
            }
        if (best.f >= 0)
            moves.push_back(std::move(best));
    }

    void drop_empty_faces()
    {
        std::size_t k = 0;
        const bool regions = mesh_.face_region.size() == mesh_.faces.size();
        for (std::size_t f = 0; f < mesh_.faces.size(); ++f) {
            if (mesh_.faces[f].empty())
                continue;
            if (k != f) { // a vector moved onto itself is left empty
                if (regions)
                    mesh_.face_region[k] = mesh_.face_region[f];
                mesh_.faces[k] = std::move(mesh_.faces[f]);
            }
            ++k;
        }
        mesh_.faces.resize(k);
        if (regions)
            mesh_.face_region.resize(k);
    }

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

DefectResult run_reduction(PolygonMesh& mesh, const DefectOptions& options);

#ifdef REMESH_CHECK_INVARIANTS
/// Faces with other than 4 vertices plus vertices with other than 4 edges, and the faces alone, counted from
/// scratch; throws Error when a directed edge is used twice or a face repeats a vertex.
std::array<int, 2> count_defects_checked(const PolygonMesh& mesh)
{
    std::unordered_set<std::uint64_t> directed, undirected;
    std::vector<int> valence(mesh.points.size(), 0);
    int defects = 0;
    for (const auto& face : mesh.faces) {
        defects += irregular(static_cast<int>(face.size()));
        std::vector<int> sorted(face);
        std::sort(sorted.begin(), sorted.end());
        if (face.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
            throw Error("reduce_defects: a face repeats a vertex or has fewer than three");
        for (std::size_t i = 0; i < face.size(); ++i) {
            const int a = face[i], b = face[(i + 1) % face.size()];
            if (!directed.insert(directed_edge_key(a, b)).second)
                throw Error("reduce_defects: the directed edge " + std::to_string(a) + " -> " + std::to_string(b) + " is used twice");
            if (undirected.insert(undirected_edge_key(a, b)).second) {
                ++valence[a];
                ++valence[b];
            }
        }
    }
    const int faces = defects;
    for (int v : valence)
        defects += v > 0 ? irregular(v) : 0;
    return {defects, faces};
}
#endif

} // namespace

DefectResult reduce_defects(PolygonMesh& mesh, const DefectOptions& options)
{
    if (!(options.min_angle_deg >= 0.0 && options.min_angle_deg < options.max_angle_deg && options.max_angle_deg < 360.0 &&
          options.min_angle_deg < options.max_t_joint_angle_deg && options.max_t_joint_angle_deg < 360.0))
        throw InvalidInput("reduce_defects: the corner ranges must satisfy 0 <= min_angle_deg < max_angle_deg, "
                           "max_t_joint_angle_deg < 360");
    if (options.max_face_size < 3)
        throw InvalidInput("reduce_defects: max_face_size must be at least 3");
    if (!(options.max_surface_distance > 0.0))
        throw InvalidInput("reduce_defects: max_surface_distance must be positive (infinity: no bound)");
    if (options.lookahead_depth < 1 || options.lookahead_depth > 2)
        throw InvalidInput("reduce_defects: lookahead_depth must be 1 or 2");
    const int n = static_cast<int>(mesh.points.size());
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
        for (int v : mesh.faces[f])
            if (v < 0 || v >= n)
                throw InvalidInput("reduce_defects: face " + std::to_string(f) + " has a vertex index out of range");
#ifdef REMESH_CHECK_INVARIANTS
    const std::array<int, 2> before = count_defects_checked(mesh);
#endif
    const DefectResult result = run_reduction(mesh, options);
#ifdef REMESH_CHECK_INVARIANTS
    const std::array<int, 2> after = count_defects_checked(mesh);
    if (before[0] - after[0] != result.defects_removed || before[1] - after[1] != result.face_defects_removed)
        throw Error("reduce_defects: the defect count did not fall by the number reported");
    check_feature_edges(mesh, "reduce_defects");
#endif
    return result;
}

namespace {

DefectResult run_reduction(PolygonMesh& mesh, const DefectOptions& options)
{
    DefectResult result;
    DefectReducer::State state;
    DefectReducer reducer(mesh, options, state);
    reducer.keep_reference(); // also holds the verdicts of stays_close when DefectOptions::surface is given
    reducer.rounds(result);
    for (int pass = 0; pass < options.lookahead_passes && reducer.lookahead(result); ++pass)
        reducer.rounds(result);
    reducer.finish();
    if (result.shifts + result.dissolved == 0)
        return result;
    // Drop the dissolved T-joints: renumber the points, faces and feature edges (u - v - x becomes u - x).
    std::vector<int> remap(mesh.points.size(), -1);
    int next = 0;
    for (std::size_t v = 0; v < mesh.points.size(); ++v)
        if (!state.removed[v]) {
            remap[v] = next;
            mesh.points[next] = mesh.points[v];
            if (mesh.normals.size() == mesh.points.size())
                mesh.normals[next] = mesh.normals[v];
            ++next;
        }
    if (mesh.normals.size() == mesh.points.size())
        mesh.normals.resize(next);
    mesh.points.resize(next);
    for (auto& face : mesh.faces)
        for (int& v : face)
            v = remap[v];
    // A joined edge u - x is itself replaced when a later move dissolves x (u - x - y becomes u - y): of the
    // original and the joined edges, those whose two ends are kept are the feature edges of the result.
    std::vector<std::array<int, 2>> features;
    std::unordered_set<std::uint64_t> seen;
    auto keep = [&](int a, int b) {
        if (remap[a] >= 0 && remap[b] >= 0 && seen.insert(undirected_edge_key(remap[a], remap[b])).second)
            features.push_back({remap[a], remap[b]});
    };
    for (const auto& [a, b] : mesh.feature_edges)
        keep(a, b);
    for (const auto& [a, b] : state.joined)
        keep(a, b);
    mesh.feature_edges = std::move(features);
    result.vertices_removed = result.shifts + result.dissolved;
    return result;
}

} // namespace

} // namespace remesh
