// The edits of the defect reducer: making a move, the connectivity index, and the log that takes a trial's changes back (beyond the paper, Section 7).
#include "meshing/defect_reducer.h"

#include "remesh/core/errors.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace remesh::defect_detail {

void DefectReducer::begin(std::vector<int> local)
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

void DefectReducer::undo()
{
    undo_to({});
    mesh_.faces.resize(undo_face_count_);
    if (mesh_.face_region.size() > undo_face_count_)
        mesh_.face_region.resize(undo_face_count_);
    joined_.resize(undo_joined_count_);
    logging_ = false;
}

void DefectReducer::undo_to(const Savepoint& mark)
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

void DefectReducer::apply(Move& m, DefectResult& result)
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

void DefectReducer::dissolve(const Move& m)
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

void DefectReducer::index()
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

void DefectReducer::drop_empty_faces()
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

} // namespace remesh::defect_detail
