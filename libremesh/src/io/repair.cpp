// Mesh repair: merges duplicate vertices, drops degenerate faces and unused vertices, orients faces consistently.
#include "remesh/io/validate.h"

#include "io/mesh_topology.h"
#include "remesh/core/errors.h"

#include <algorithm>
#include <unordered_map>

namespace remesh::io {
namespace {

using detail::EdgeUse;


/// Works on the mesh it is given, in place.
class Repairer {
public:
    explicit Repairer(PolygonMesh& mesh) : mesh_(mesh) {}

    /// The steps that leave the surface as it is (welding, degenerate faces, unused vertices); `orient_and_check`
    /// adds consistent orientation and the manifold check.
    RepairReport run(bool orient_and_check)
    {
        merge_duplicates();
        drop_degenerate_faces();
        drop_unreferenced_vertices();
        require_finite();
        if (orient_and_check) {
            orient();
            require_manifold();
        }
        return std::move(report_);
    }

private:
    void remap_vertices(const std::vector<int>& to)
    {
        for (auto& face : mesh_.faces)
            for (int& v : face)
                if (v >= 0 && v < static_cast<int>(to.size()))
                    v = to[v];
        std::vector<std::array<int, 2>> edges;
        for (auto e : mesh_.feature_edges) {
            const int n = static_cast<int>(to.size());
            if (e[0] < 0 || e[0] >= n || e[1] < 0 || e[1] >= n || to[e[0]] < 0 || to[e[1]] < 0 ||
                to[e[0]] == to[e[1]])
                continue;
            edges.push_back({to[e[0]], to[e[1]]});
        }
        mesh_.feature_edges = std::move(edges);
    }

    /// Every point at exactly the position of an earlier one is replaced by the first of them.
    void merge_duplicates()
    {
        const std::vector<int> to = detail::first_of_equal_points(mesh_.points);
        for (std::size_t v = 0; v < to.size(); ++v)
            report_.duplicate_vertices_merged += to[v] != static_cast<int>(v);
        if (report_.duplicate_vertices_merged == 0)
            return;
        remap_vertices(to);
        report_.messages.push_back("merged " + std::to_string(report_.duplicate_vertices_merged) +
                                   " duplicate vertices");
    }

    /// Drops a repeated vertex that follows itself (a zero-length side): that keeps the surface unchanged.
    static void drop_repeated_neighbors(std::vector<int>& face)
    {
        face.erase(std::unique(face.begin(), face.end()), face.end());
        while (face.size() > 1 && face.front() == face.back())
            face.pop_back();
    }

    void drop_degenerate_faces()
    {
        const int nv = static_cast<int>(mesh_.points.size());
        const bool has_regions = mesh_.face_region.size() == mesh_.faces.size();
        std::vector<std::vector<int>> slivers; // zero-area triangles of three distinct vertices
        std::size_t kept = 0;                  // the faces kept so far are moved to the front, in order
        for (std::size_t f = 0; f < mesh_.faces.size(); ++f) {
            std::vector<int>& face = mesh_.faces[f];
            drop_repeated_neighbors(face);
            if (!detail::is_usable_face(face, nv) || detail::has_zero_area(mesh_.points, face)) {
                ++report_.degenerate_faces_removed;
                if (face.size() == 3 && detail::is_usable_face(face, nv))
                    slivers.push_back(std::move(face));
                continue;
            }
            if (kept != f) {
                mesh_.faces[kept] = std::move(face);
                if (has_regions)
                    mesh_.face_region[kept] = mesh_.face_region[f];
            }
            ++kept;
        }
        mesh_.faces.resize(kept);
        if (has_regions)
            mesh_.face_region.resize(kept);
        if (report_.degenerate_faces_removed > 0)
            report_.messages.push_back("removed " + std::to_string(report_.degenerate_faces_removed) +
                                       " degenerate faces (zero area, repeated or missing vertices)");
        zip_slits(slivers);
    }

    /// A removed sliver (u, v, w) whose vertex m lies inside the opposite side [p, q] leaves a slit: the
    /// faces on its side use p -> m -> q, the face across uses q -> p alone. Splitting that face's side at m
    /// (a triangle (q, p, x) becomes (q, m, x) and (m, p, x); a polygon gets m inserted) closes the slit
    /// without changing the surface.
    void zip_slits(const std::vector<std::vector<int>>& slivers)
    {
        if (slivers.empty())
            return;
        std::unordered_map<std::uint64_t, int> face_of; // directed edge -> kept face using it
        const auto key = directed_edge_key;
        auto index_face = [&](int f, bool add) {
            const auto& face = mesh_.faces[f];
            for (std::size_t i = 0; i < face.size(); ++i) {
                const std::uint64_t k = key(face[i], face[(i + 1) % face.size()]);
                if (add)
                    face_of[k] = f;
                else if (auto it = face_of.find(k); it != face_of.end() && it->second == f)
                    face_of.erase(it);
            }
        };
        for (int f = 0; f < static_cast<int>(mesh_.faces.size()); ++f)
            index_face(f, true);
        const bool has_regions = mesh_.face_region.size() == mesh_.faces.size();
        for (const auto& s : slivers) {
            for (int k = 0; k < 3; ++k) {
                const int m = s[k], p = s[(k + 1) % 3], q = s[(k + 2) % 3]; // side p -> q opposite m
                const Vec3 d = mesh_.points[q] - mesh_.points[p];
                const double t = (mesh_.points[m] - mesh_.points[p]).dot(d) / d.squaredNorm();
                if (!(t > 0.0 && t < 1.0))
                    continue;
                // The sliver's own side p -> q is matched by q -> p across; the faces beside it use p -> m, m -> q.
                const auto across = face_of.find(key(q, p));
                if (across == face_of.end() || !face_of.count(key(p, m)) || !face_of.count(key(m, q)) ||
                    face_of.count(key(q, m)) || face_of.count(key(m, p)))
                    break;
                const int g = across->second;
                index_face(g, false);
                std::vector<int> face = mesh_.faces[g];
                const auto at = std::find(face.begin(), face.end(), p);
                if (face.size() == 3) {
                    const int x = face[(at - face.begin() + 1) % 3]; // (q, p, x) in some rotation
                    mesh_.faces[g] = {q, m, x};
                    mesh_.faces.push_back({m, p, x});
                    if (has_regions)
                        mesh_.face_region.push_back(mesh_.face_region[g]);
                    index_face(static_cast<int>(mesh_.faces.size()) - 1, true);
                } else {
                    face.insert(at, m); // ... q, m, p ...
                    mesh_.faces[g] = std::move(face);
                }
                index_face(g, true);
                ++report_.slits_zipped;
                break;
            }
        }
        if (report_.slits_zipped > 0)
            report_.messages.push_back("closed " + std::to_string(report_.slits_zipped) +
                                       " slits left by zero-area faces (split the face across at the sliver's middle vertex)");
    }

    void drop_unreferenced_vertices()
    {
        std::vector<int> to(mesh_.points.size(), -1);
        for (const auto& face : mesh_.faces)
            for (int v : face)
                to[v] = 0;
        std::vector<Vec3> points, normals;
        const bool has_normals = mesh_.normals.size() == mesh_.points.size();
        for (std::size_t v = 0; v < to.size(); ++v) {
            if (to[v] < 0) {
                ++report_.unreferenced_vertices_removed;
                continue;
            }
            to[v] = static_cast<int>(points.size());
            points.push_back(mesh_.points[v]);
            if (has_normals)
                normals.push_back(mesh_.normals[v]);
        }
        if (report_.unreferenced_vertices_removed == 0)
            return;
        mesh_.points = std::move(points);
        mesh_.normals = std::move(normals);
        remap_vertices(to);
        report_.messages.push_back("removed " + std::to_string(report_.unreferenced_vertices_removed) +
                                   " unreferenced vertices");
    }

    void require_finite() const
    {
        for (std::size_t v = 0; v < mesh_.points.size(); ++v)
            if (!mesh_.points[v].allFinite())
                throw InvalidInput("cannot repair: vertex " + std::to_string(v) +
                                   " has a non-finite coordinate and is used by a face");
    }

    /// Faces reachable from each other across two-face edges, with whether each must flip relative to the seed.
    struct OrientationPatch {
        std::vector<int> faces;
        std::vector<char> flip;
        bool closed = true; ///< no boundary or non-manifold edge on the patch
    };

    std::vector<OrientationPatch> orientation_patches(const detail::MeshTopology& t) const;
    double signed_volume(const OrientationPatch& patch) const;
    void orient();
    void require_manifold() const;

    PolygonMesh& mesh_;
    RepairReport report_;
};

std::vector<Repairer::OrientationPatch> Repairer::orientation_patches(const detail::MeshTopology& t) const
{
    const int nf = static_cast<int>(mesh_.faces.size());
    detail::ParityUnionFind sides(nf);
    std::vector<char> open(nf, 0);
    for (int e = 0; e < t.num_edges(); ++e) {
        if (t.edge_size(e) != 2) {
            for (int k = 0; k < t.edge_size(e); ++k)
                open[t.use(e, k).face] = 1;
            continue;
        }
        const EdgeUse& a = t.use(e, 0);
        const EdgeUse& b = t.use(e, 1);
        if (!sides.unite(a.face, b.face, a.from == b.from))
            throw TopologyError("cannot orient: the surface is not orientable (orientation conflict at edge (" +
                                std::to_string(a.lo()) + ", " + std::to_string(a.hi()) + "), faces " +
                                std::to_string(a.face) + " and " + std::to_string(b.face) + ")");
    }
    std::vector<int> patch_of(nf, -1);
    std::vector<OrientationPatch> patches;
    for (int f = 0; f < nf; ++f) {
        int parity = 0;
        const int root = sides.find(f, parity);
        if (patch_of[root] < 0) {
            patch_of[root] = static_cast<int>(patches.size());
            patches.emplace_back();
        }
        OrientationPatch& patch = patches[patch_of[root]];
        patch.faces.push_back(f);
        patch.flip.push_back(static_cast<char>(parity));
        patch.closed = patch.closed && !open[f];
    }
    return patches;
}

/// Six times the signed volume enclosed by the patch with the proposed flips applied, measured from a vertex of
/// the patch (the volume of a closed patch does not depend on the apex; one far away would lose it to rounding).
double Repairer::signed_volume(const OrientationPatch& patch) const
{
    const Vec3 apex = mesh_.points[mesh_.faces[patch.faces.front()].front()];
    double volume = 0.0;
    for (std::size_t i = 0; i < patch.faces.size(); ++i) {
        const auto& face = mesh_.faces[patch.faces[i]];
        const double face_volume = (mesh_.points[face[0]] - apex).dot(doubled_vector_area(mesh_.points, face));
        volume += patch.flip[i] ? -face_volume : face_volume;
    }
    return volume;
}

/// Each patch keeps the orientation of most of its faces, except a closed patch, which is turned outward.
void Repairer::orient()
{
    const detail::MeshTopology t = detail::build_topology(mesh_);
    for (const OrientationPatch& patch : orientation_patches(t)) {
        const auto flips = std::count(patch.flip.begin(), patch.flip.end(), 1);
        bool invert = 2 * flips > static_cast<long>(patch.faces.size());
        if (patch.closed)
            invert = signed_volume(patch) < 0.0;
        for (std::size_t i = 0; i < patch.faces.size(); ++i)
            if ((patch.flip[i] != 0) != invert) {
                std::reverse(mesh_.faces[patch.faces[i]].begin(), mesh_.faces[patch.faces[i]].end());
                ++report_.orientation_flips;
            }
    }
    if (report_.orientation_flips > 0)
        report_.messages.push_back("flipped " + std::to_string(report_.orientation_flips) +
                                   " faces to make the orientation consistent");
}

void Repairer::require_manifold() const
{
    const MeshDiagnosis d = validate(mesh_);
    if (d.non_manifold_edges == 0 && d.non_manifold_vertices == 0)
        return;
    std::string first;
    for (const std::string& m : d.messages)
        if (m.find("shared by") != std::string::npos || m.find("pinched") != std::string::npos) {
            first = m;
            break;
        }
    throw TopologyError("the mesh is not manifold after welding and removing degenerate faces: " + std::to_string(d.non_manifold_edges) +
                        " non-manifold edges, " + std::to_string(d.non_manifold_vertices) +
                        " non-manifold vertices; first: " + first);
}

} // namespace

bool RepairReport::changed() const
{
    return duplicate_vertices_merged + unreferenced_vertices_removed + degenerate_faces_removed + orientation_flips +
               slits_zipped > 0;
}

RepairReport repair(PolygonMesh& mesh)
{
    PolygonMesh repaired = mesh; // the mesh is left unchanged on a throw
    RepairReport report = Repairer(repaired).run(true);
    mesh = std::move(repaired);
    return report;
}

RepairReport clean(PolygonMesh& mesh) { return Repairer(mesh).run(false); }

} // namespace remesh::io
