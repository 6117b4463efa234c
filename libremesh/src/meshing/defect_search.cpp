// The search of the defect reducer: greedy rounds of improving moves, the lookahead of trials and the focus on what changed (beyond the paper, Section 7).
#include "meshing/defect_reducer.h"

#include "remesh/core/errors.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace remesh::defect_detail {

void DefectReducer::keep_reference()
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

bool DefectReducer::round(DefectResult& result)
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

void DefectReducer::rounds(DefectResult& result)
{
    for (int r = 0; r < options_.max_rounds; ++r)
        if (!round(result))
            return;
    everywhere_next_round_ = true; // not run to the end: moves may be left anywhere
}

bool DefectReducer::lookahead(DefectResult& result)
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
        std::vector<int> rings = trial_faces(first, in_rings);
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
        keep_trial(dirty_face, dirty_vertex);
        in_rings.resize(mesh_.faces.size(), 0);
        add_moves(result, gained);
        ++result.lookahead_pairs;
        kept = true;
    }
    return kept;
}

std::vector<int> DefectReducer::trial_faces(const Move& first, std::vector<char>& in_rings) const
{
    std::vector<int> rings{first.f};
    for (int f : {first.g, first.h})
        if (f >= 0)
            rings.push_back(f);
    for (int f : rings)
        in_rings[f] = 1;
    grow_rings(rings, in_rings, 3);
    for (int f : rings)
        in_rings[f] = 0;
    return rings;
}

void DefectReducer::keep_trial(std::vector<char>& dirty_face, std::vector<char>& dirty_vertex)
{
    DefectReducer& trial = *trial_;
    for (const auto& [f, old] : trial.undo_faces_)
        for (int v : old)
            dirty_vertex[v] = 1;
    dirty_face.resize(mesh_.faces.size(), 0);
    for (int f : trial.touched_) {
        for (int v : mesh_.faces[f])
            dirty_vertex[v] = 1;
        dirty_face[f] = 1;
        changed(f);
    }
    trial.end();
}

void add_moves(DefectResult& result, const DefectResult& gained)
{
    result.merges += gained.merges;
    result.rotations += gained.rotations;
    result.splits += gained.splits;
    result.shifts += gained.shifts;
    result.dissolved += gained.dissolved;
    result.defects_removed += gained.defects_removed;
    result.face_defects_removed += gained.face_defects_removed;
    result.excess_removed += gained.excess_removed;
}

bool DefectReducer::second_step(DefectResult& gained)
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

std::vector<Move> DefectReducer::collect() const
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

void DefectReducer::changed(int f)
{
    if (logging_)
        return; // a trial's changes: the reducer it runs for records those it keeps
    if (f >= static_cast<int>(face_epoch_.size()))
        face_epoch_.resize(f + 1, 0);
    face_epoch_[f] = ++epoch_;
    changes_.push_back(f);
}

void DefectReducer::focus_on_changes(std::size_t& mark, int rings, bool everywhere)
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

void DefectReducer::grow_rings(std::vector<int>& faces, std::vector<char>& seen, int rings) const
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

std::uint64_t DefectReducer::hash_move(const Move& m)
{
    const std::array<int, 3> faces{m.f, m.g, m.h};
    std::uint64_t h = hash_ints(faces.begin(), faces.end());
    h = hash_ints(m.vertices.begin(), m.vertices.end(), h);
    for (const auto& face : m.faces)
        h = hash_ints(face.begin(), face.end(), h ^ 0x9e3779b97f4a7c15ull);
    return h;
}

void DefectReducer::focus_on_touched()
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

} // namespace remesh::defect_detail
