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
#include "meshing/defect_reducer.h"

#include "remesh/core/errors.h"

#include <algorithm>
#include <array>
#include <unordered_set>

namespace remesh {

using defect_detail::DefectReducer;

namespace {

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
        defects += defect_detail::irregular(static_cast<int>(face.size()));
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
        defects += v > 0 ? defect_detail::irregular(v) : 0;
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