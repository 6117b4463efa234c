// The moves of the defect reducer: merges and rotations at an edge, T-joint shifts, dissolves and diagonal splits, each rated exactly and locally (beyond the paper, Section 7).
#include "meshing/defect_reducer.h"

#include "remesh/core/errors.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace remesh::defect_detail {

void DefectReducer::consider_edge(std::uint64_t key, int f, int g, std::vector<Move>& moves) const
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

void DefectReducer::consider_shift(int v, std::vector<Move>& moves) const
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

void DefectReducer::consider_dissolve(int v, std::vector<Move>& moves) const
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

std::vector<std::pair<std::uint64_t, DefectReducer::EdgeFaces>> DefectReducer::vertex_edges(int v) const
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

void DefectReducer::consider_splits(int f, std::vector<Move>& moves) const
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

} // namespace remesh::defect_detail
