// Combinatorial statistics of a polygon mesh: Table 1 regularity and valences, boundary, non-manifold edges, components.
#include "remesh/evaluation/topology.h"

#include "remesh/core/errors.h"
#include "remesh/core/math.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <string>
#include <unordered_map>

namespace remesh::eval {

namespace {

/// A boundary vertex of valence 2 is a corner when its incident face angles sum to at most this.
constexpr double kCornerAngle = 0.75 * std::numbers::pi;


/// Union-find over vertex indices.
class DisjointSets {
public:
    explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
    int find(int x)
    {
        while (parent_[x] != x)
            x = parent_[x] = parent_[parent_[x]];
        return x;
    }
    void unite(int a, int b) { parent_[find(a)] = find(b); }

private:
    std::vector<int> parent_;
};

/// The angle of face f at its corner i.
double corner_angle(const PolygonMesh& mesh, const std::vector<int>& f, std::size_t i)
{
    const std::size_t n = f.size();
    const Vec3& p = mesh.points[f[i]];
    const Vec3 a = mesh.points[f[(i + n - 1) % n]] - p, b = mesh.points[f[(i + 1) % n]] - p;
    const double la = a.norm(), lb = b.norm();
    if (la == 0.0 || lb == 0.0)
        return 0.0;
    return std::acos(std::clamp(a.dot(b) / (la * lb), -1.0, 1.0));
}

double percent(std::size_t part, std::size_t whole) { return whole ? 100.0 * part / whole : 0.0; }

/// The valence histogram sums to the vertex count and the valences to twice the edge count.
[[maybe_unused]] void check_invariants(const TopologyStats& s)
{
    std::size_t count = 0, degrees = 0;
    for (const auto& [valence, n] : s.vertex_valences) {
        count += n;
        degrees += static_cast<std::size_t>(valence) * n;
    }
    if (count != s.vertices || degrees != 2 * s.edges)
        throw Error("topology_stats: valence histogram inconsistent with the vertex and edge counts");
}

} // namespace

void check_polygon_mesh(const PolygonMesh& mesh, const char* what)
{
    if (mesh.empty())
        throw InvalidInput(std::string(what) + " mesh is empty");
    for (std::size_t i = 0; i < mesh.points.size(); ++i)
        if (!mesh.points[i].allFinite())
            throw InvalidInput(std::string(what) + " mesh: point " + std::to_string(i) + " is not finite");
    const int n = static_cast<int>(mesh.points.size());
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        if (mesh.faces[f].size() < 3)
            throw InvalidInput(std::string(what) + " mesh: face " + std::to_string(f) + " has fewer than 3 vertices");
        for (int v : mesh.faces[f])
            if (v < 0 || v >= n)
                throw InvalidInput(std::string(what) + " mesh: face " + std::to_string(f) + " has index " +
                                   std::to_string(v) + " out of range");
    }
}

double referenced_diagonal(const PolygonMesh& mesh)
{
    std::vector<bool> referenced(mesh.points.size(), false);
    for (const auto& f : mesh.faces)
        for (int v : f)
            referenced[v] = true;
    std::vector<Vec3> used;
    used.reserve(mesh.points.size());
    for (std::size_t v = 0; v < mesh.points.size(); ++v)
        if (referenced[v])
            used.push_back(mesh.points[v]);
    return bounding_box_diagonal(used);
}

TopologyStats topology_stats(const PolygonMesh& mesh)
{
    check_polygon_mesh(mesh, "topology:");
    const std::size_t nv = mesh.points.size();
    TopologyStats s;
    s.faces = mesh.faces.size();

    std::unordered_map<std::uint64_t, int> edge_faces;
    edge_faces.reserve(2 * mesh.faces.size() + 16);
    std::vector<bool> referenced(nv, false);
    for (const auto& f : mesh.faces) {
        s.face_sizes[static_cast<int>(f.size())]++;
        s.max_face_valence = std::max(s.max_face_valence, static_cast<int>(f.size()));
        for (std::size_t i = 0; i < f.size(); ++i) {
            referenced[f[i]] = true;
            const int a = f[i], b = f[(i + 1) % f.size()];
            if (a != b)
                edge_faces[undirected_edge_key(a, b)]++;
        }
    }

    s.vertex_valence.assign(nv, 0);
    s.vertex_on_boundary.assign(nv, false);
    DisjointSets sets(nv);
    for (const auto& [key, count] : edge_faces) {
        const auto [a, b] = edge_key_vertices(key);
        s.vertex_valence[a]++;
        s.vertex_valence[b]++;
        sets.unite(a, b);
        if (count == 1)
            s.boundary_edges++, s.vertex_on_boundary[a] = s.vertex_on_boundary[b] = true;
        else if (count > 2)
            s.non_manifold_edges++;
    }
    s.edges = edge_faces.size();

    // Angle sums at boundary vertices, to tell corners from straight boundary vertices.
    std::vector<double> angle_sum(nv, 0.0);
    for (const auto& f : mesh.faces)
        for (std::size_t i = 0; i < f.size(); ++i)
            if (s.vertex_on_boundary[f[i]])
                angle_sum[f[i]] += corner_angle(mesh, f, i);

    s.vertex_regular.assign(nv, false);
    std::size_t regular = 0, boundary_regular = 0;
    for (std::size_t v = 0; v < nv; ++v) {
        if (!referenced[v]) {
            s.unreferenced_vertices++;
            continue;
        }
        s.vertices++;
        const int val = s.vertex_valence[v];
        s.vertex_valences[val]++;
        s.max_vertex_valence = std::max(s.max_vertex_valence, val);
        if (sets.find(static_cast<int>(v)) == static_cast<int>(v))
            s.components++;
        regular += val == 4;
        const bool ok = s.vertex_on_boundary[v] ? (val == 3 || (val == 2 && angle_sum[v] <= kCornerAngle)) : val == 4;
        s.vertex_regular[v] = ok;
        boundary_regular += ok;
    }
    s.regular_faces_percent = percent(s.face_sizes.count(4) ? s.face_sizes.at(4) : 0, s.faces);
    s.regular_vertices_percent = percent(regular, s.vertices);
    s.boundary_regular_vertices_percent = percent(boundary_regular, s.vertices);
    s.euler_characteristic = static_cast<long>(s.vertices) - static_cast<long>(s.edges) + static_cast<long>(s.faces);
#ifdef REMESH_CHECK_INVARIANTS
    check_invariants(s);
#endif
    return s;
}

} // namespace remesh::eval
