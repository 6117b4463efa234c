// Edge and vertex-fan structure of a raw indexed face list (no half-edge mesh needed), for validation and repair.
#pragma once

#include "remesh/core/math.h"
#include "remesh/core/mesh.h"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <numeric>
#include <vector>

namespace remesh::io::detail {

/// An exact position key for finding duplicate vertices; build it as {x + 0.0, y + 0.0, z + 0.0} so that
/// -0 and +0 are the same key.
struct PositionKey {
    double x, y, z;
    bool operator==(const PositionKey&) const = default;
};
struct PositionHash {
    std::size_t operator()(const PositionKey& k) const
    {
        const std::hash<double> h;
        return h(k.x) ^ (h(k.y) * 0x9e3779b97f4a7c15ULL) ^ (h(k.z) * 0xc2b2ae3d27d4eb4fULL);
    }
};

/// Disjoint sets over 0..n-1 with path halving and union by size.
class UnionFind {
public:
    explicit UnionFind(std::size_t n) : parent_(n), size_(n, 1) { std::iota(parent_.begin(), parent_.end(), 0); }
    int find(int x)
    {
        while (parent_[x] != x)
            x = parent_[x] = parent_[parent_[x]];
        return x;
    }
    bool unite(int a, int b)
    {
        a = find(a);
        b = find(b);
        if (a == b)
            return false;
        if (size_[a] < size_[b])
            std::swap(a, b);
        parent_[b] = a;
        size_[a] += size_[b];
        return true;
    }

private:
    std::vector<int> parent_;
    std::vector<int> size_;
};

/// Disjoint sets that also keep each element's parity relative to its set's root: unite(a, b, odd) records
/// that a and b differ (odd) or agree; it returns false when that contradicts what is already known.
class ParityUnionFind {
public:
    explicit ParityUnionFind(std::size_t n) : parent_(n), parity_(n, 0) { std::iota(parent_.begin(), parent_.end(), 0); }
    /// The root of x; parity receives x's parity relative to it.
    int find(int x, int& parity)
    {
        int p = 0;
        int r = x;
        while (parent_[r] != r) {
            p ^= parity_[r];
            r = parent_[r];
        }
        // Compress the path: point every element straight at the root with its accumulated parity.
        int q = p;
        while (parent_[x] != x) {
            const int next = parent_[x];
            const int step = parity_[x];
            parent_[x] = r;
            parity_[x] = static_cast<char>(q);
            q ^= step;
            x = next;
        }
        parity = p;
        return r;
    }
    bool unite(int a, int b, bool odd)
    {
        int pa = 0, pb = 0;
        const int ra = find(a, pa), rb = find(b, pb);
        if (ra == rb)
            return (pa ^ pb) == static_cast<int>(odd);
        parent_[rb] = ra;
        parity_[rb] = static_cast<char>(pa ^ pb ^ static_cast<int>(odd));
        return true;
    }

private:
    std::vector<int> parent_;
    std::vector<char> parity_;
};

/// One side of an edge: face `face` traverses it from `from` to `to` (its corner `corner` is at `from`).
struct EdgeUse {
    int from = 0, to = 0;
    int face = 0;
    int corner = 0; ///< global corner index (MeshTopology::corner_offset[face] + position in the face)
    int lo() const { return from < to ? from : to; }
    int hi() const { return from < to ? to : from; }
    std::uint64_t key() const { return std::uint64_t(std::uint32_t(lo())) << 32 | std::uint32_t(hi()); }
};

/// The undirected edges of the usable faces, each with the uses that share it.
struct MeshTopology {
    std::vector<char> usable_face;     ///< in range, at least three vertices, no repeated vertex
    std::vector<int> corner_offset;    ///< per face, first global corner index (size faces + 1)
    std::vector<EdgeUse> uses;         ///< all edge uses, sorted so that uses of one edge are adjacent
    std::vector<int> edge_begin;       ///< edge e has uses [edge_begin[e], edge_begin[e + 1])
    std::vector<int> vertex_use_count; ///< per vertex, number of usable faces using it

    int num_edges() const { return static_cast<int>(edge_begin.size()) - 1; }
    int edge_size(int e) const { return edge_begin[e + 1] - edge_begin[e]; }
    const EdgeUse& use(int e, int k) const { return uses[edge_begin[e] + k]; }
};

/// Exactly zero area (each component of the vector area zero, so tiny faces do not underflow into it).
inline bool has_zero_area(const std::vector<Vec3>& points, const std::vector<int>& face)
{
    return doubled_vector_area(points, face) == Vec3::Zero();
}

/// For every point, the lowest index of a point at exactly its position (+0 and -0 alike): itself when it is the
/// first there, or when a coordinate is not finite (such points equal nothing).
std::vector<int> first_of_equal_points(const std::vector<Vec3>& points);

/// Whether a face can take part in the topology: indices in range, three or more distinct vertices.
bool is_usable_face(const std::vector<int>& face, int num_vertices);

MeshTopology build_topology(const PolygonMesh& mesh);

/// Groups the corners of every vertex into fans: corners of two faces are joined when the faces share an
/// edge at that vertex (whatever the number of faces on the edge). find(corner) gives the fan of a corner;
/// a vertex whose corners fall into more than one fan is pinched (non-manifold).
UnionFind build_fans(const PolygonMesh& mesh, const MeshTopology& topology);

} // namespace remesh::io::detail
