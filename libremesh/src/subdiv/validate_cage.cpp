// Validation of a Catmull-Clark control cage before it goes to OpenSubdiv, which accepts bad topology silently.
#include "remesh/core/errors.h"
#include "remesh/subdiv/subdiv.h"
#include "remesh/core/math.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <unordered_map>
#include <vector>

namespace remesh {

namespace {

std::string edge_name(int a, int b)
{
    std::string name = "(";
    name += std::to_string(a);
    name += ", ";
    name += std::to_string(b);
    name += ")";
    return name;
}

/// The uses of one undirected edge: the faces and the corner (face-vertex slot) of its lower vertex in each.
struct EdgeUse {
    int count = 0;
    int face[2] = {-1, -1};
    bool forward[2] = {false, false};  ///< the face runs from the lower to the higher vertex index
    int corner_lo[2] = {-1, -1};       ///< global corner id of the lower vertex in the face
    int corner_hi[2] = {-1, -1};       ///< global corner id of the higher vertex in the face
};

void check_points(const PolygonMesh& cage)
{
    if (cage.empty())
        throw InvalidInput("the cage is empty (" + std::to_string(cage.num_vertices()) + " vertices, " +
                           std::to_string(cage.num_faces()) + " faces)");
    for (std::size_t v = 0; v < cage.points.size(); ++v)
        if (!cage.points[v].allFinite())
            throw InvalidInput("cage vertex " + std::to_string(v) + " has a non-finite coordinate");
}

void check_face(const PolygonMesh& cage, std::size_t f)
{
    const auto& face = cage.faces[f];
    const std::string name = "cage face " + std::to_string(f);
    if (face.size() < 3)
        throw InvalidInput(name + " has " + std::to_string(face.size()) + " vertices (at least 3 needed)");
    const int n = static_cast<int>(cage.points.size());
    for (int v : face)
        if (v < 0 || v >= n)
            throw InvalidInput(name + " uses vertex index " + std::to_string(v) + ", out of range [0, " +
                               std::to_string(n) + ")");
    for (std::size_t i = 0; i < face.size(); ++i)
        for (std::size_t j = i + 1; j < face.size(); ++j)
            if (face[i] == face[j])
                throw TopologyError(name + " uses vertex " + std::to_string(face[i]) + " twice");
}

/// Collects the uses of every edge; throws for an edge of three or more faces or inconsistent orientation.
std::unordered_map<std::uint64_t, EdgeUse> collect_edges(const PolygonMesh& cage, const std::vector<int>& corner_base)
{
    std::unordered_map<std::uint64_t, EdgeUse> edges;
    edges.reserve(cage.num_faces() * 4);
    for (std::size_t f = 0; f < cage.faces.size(); ++f) {
        const auto& face = cage.faces[f];
        const int k = static_cast<int>(face.size());
        for (int i = 0; i < k; ++i) {
            const int a = face[i], b = face[(i + 1) % k];
            EdgeUse& use = edges[undirected_edge_key(a, b)];
            if (use.count == 2)
                throw TopologyError("non-manifold edge " + edge_name(a, b) + ": used by cage faces " +
                                    std::to_string(use.face[0]) + ", " + std::to_string(use.face[1]) + " and " +
                                    std::to_string(f));
            const int s = use.count++;
            use.face[s] = static_cast<int>(f);
            use.forward[s] = a < b;
            const int ca = corner_base[f] + i, cb = corner_base[f] + (i + 1) % k;
            use.corner_lo[s] = a < b ? ca : cb;
            use.corner_hi[s] = a < b ? cb : ca;
            if (s == 1 && use.forward[0] == use.forward[1])
                throw TopologyError("inconsistent orientation: cage faces " + std::to_string(use.face[0]) + " and " +
                                    std::to_string(f) + " both run along edge " + edge_name(a, b) +
                                    " in the same direction");
        }
    }
    return edges;
}

int find_root(std::vector<int>& parent, int x)
{
    while (parent[x] != x)
        x = parent[x] = parent[parent[x]];
    return x;
}

/// Every vertex must be used, and its corners must form one fan (joined across shared edges).
void check_vertices(const PolygonMesh& cage, const std::unordered_map<std::uint64_t, EdgeUse>& edges,
                    const std::vector<int>& corner_base)
{
    const int corners = corner_base.back();
    std::vector<int> parent(corners);
    std::iota(parent.begin(), parent.end(), 0);
    auto join = [&](int a, int b) { parent[find_root(parent, a)] = find_root(parent, b); };
    for (const auto& [key, use] : edges)
        if (use.count == 2) {
            join(use.corner_lo[0], use.corner_lo[1]);
            join(use.corner_hi[0], use.corner_hi[1]);
        }
    std::vector<int> fan(cage.num_vertices(), -1);
    for (std::size_t f = 0; f < cage.faces.size(); ++f)
        for (std::size_t i = 0; i < cage.faces[f].size(); ++i) {
            const int v = cage.faces[f][i];
            const int root = find_root(parent, corner_base[f] + static_cast<int>(i));
            if (fan[v] == -1)
                fan[v] = root;
            else if (fan[v] != root)
                throw TopologyError("non-manifold vertex " + std::to_string(v) +
                                    ": its faces form more than one fan (first seen at cage face " +
                                    std::to_string(f) + ")");
        }
    for (std::size_t v = 0; v < fan.size(); ++v)
        if (fan[v] == -1)
            throw InvalidInput("cage vertex " + std::to_string(v) + " is used by no face");
}

void check_feature_edges(const PolygonMesh& cage, const std::unordered_map<std::uint64_t, EdgeUse>& edges)
{
    const int n = static_cast<int>(cage.points.size());
    for (std::size_t e = 0; e < cage.feature_edges.size(); ++e) {
        const auto [a, b] = cage.feature_edges[e];
        const std::string name = "feature edge " + std::to_string(e) + " " + edge_name(a, b);
        if (a < 0 || a >= n || b < 0 || b >= n)
            throw InvalidInput(name + " has a vertex index out of range [0, " + std::to_string(n) + ")");
        if (a == b || !edges.contains(undirected_edge_key(a, b)))
            throw InvalidInput(name + " is not an edge of the cage");
    }
}

} // namespace

void validate_cage(const PolygonMesh& cage)
{
    check_points(cage);
    std::vector<int> corner_base(cage.faces.size() + 1, 0);
    for (std::size_t f = 0; f < cage.faces.size(); ++f) {
        check_face(cage, f);
        corner_base[f + 1] = corner_base[f] + static_cast<int>(cage.faces[f].size());
    }
    const auto edges = collect_edges(cage, corner_base);
    check_vertices(cage, edges, corner_base);
    check_feature_edges(cage, edges);
}

} // namespace remesh
