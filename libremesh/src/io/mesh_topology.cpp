// Edge and vertex-fan structure of a raw indexed face list (no half-edge mesh needed), for validation and repair.
#include "io/mesh_topology.h"

#include <algorithm>

namespace remesh::io::detail {

std::vector<int> first_of_equal_points(const std::vector<Vec3>& points)
{
    // Sorted by their coordinates (then index), equal points are runs, each headed by its lowest index.
    std::vector<int> order;
    order.reserve(points.size());
    for (std::size_t v = 0; v < points.size(); ++v)
        if (points[v].allFinite())
            order.push_back(static_cast<int>(v));
    std::sort(order.begin(), order.end(), [&](int a, int b) {
        const Vec3 &p = points[a], &q = points[b];
        if (p.x() != q.x())
            return p.x() < q.x();
        if (p.y() != q.y())
            return p.y() < q.y();
        if (p.z() != q.z())
            return p.z() < q.z();
        return a < b;
    });
    std::vector<int> first(points.size());
    std::iota(first.begin(), first.end(), 0);
    for (std::size_t i = 1; i < order.size(); ++i)
        if (points[order[i]] == points[order[i - 1]])
            first[order[i]] = first[order[i - 1]];
    return first;
}

bool is_usable_face(const std::vector<int>& face, int num_vertices)
{
    if (face.size() < 3)
        return false;
    for (int v : face)
        if (v < 0 || v >= num_vertices)
            return false;
    if (face.size() <= 8) {
        for (std::size_t i = 0; i < face.size(); ++i)
            for (std::size_t j = i + 1; j < face.size(); ++j)
                if (face[i] == face[j])
                    return false;
        return true;
    }
    std::vector<int> sorted = face;
    std::sort(sorted.begin(), sorted.end());
    return std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
}

namespace {

/// Sorts the uses by (lo, hi, corner): a counting sort by the lower vertex, then a small sort per bucket.
void bucket_by_edge(std::vector<EdgeUse>& uses, int num_vertices)
{
    std::vector<int> start(static_cast<std::size_t>(num_vertices) + 1, 0);
    for (const EdgeUse& u : uses)
        ++start[u.lo() + 1];
    for (int v = 0; v < num_vertices; ++v)
        start[v + 1] += start[v];
    std::vector<EdgeUse> sorted(uses.size());
    std::vector<int> next(start.begin(), start.end() - 1);
    for (const EdgeUse& u : uses) // uses arrive in corner order, so each bucket is already sorted by corner
        sorted[next[u.lo()]++] = u;
    const auto by_hi = [](const EdgeUse& x, const EdgeUse& y) { return x.hi() < y.hi(); };
    constexpr int kSmallBucket = 32; // a vertex's few uses: insertion sort, stable and without stable_sort's buffer
    for (int v = 0; v < num_vertices; ++v) {
        const auto first = sorted.begin() + start[v], last = sorted.begin() + start[v + 1];
        if (last - first > kSmallBucket) {
            std::stable_sort(first, last, by_hi);
            continue;
        }
        for (auto i = first + (first != last); i < last; ++i) {
            const EdgeUse u = *i;
            auto j = i;
            for (; j != first && by_hi(u, *(j - 1)); --j)
                *j = *(j - 1);
            *j = u;
        }
    }
    uses = std::move(sorted);
}

} // namespace

MeshTopology build_topology(const PolygonMesh& mesh)
{
    MeshTopology t;
    const int nv = static_cast<int>(mesh.points.size());
    const std::size_t nf = mesh.faces.size();
    t.usable_face.resize(nf);
    t.corner_offset.resize(nf + 1, 0);
    t.vertex_use_count.assign(nv, 0);
    std::size_t corners = 0;
    for (const auto& face : mesh.faces)
        corners += face.size();
    t.uses.reserve(corners);
    for (std::size_t f = 0; f < nf; ++f) {
        const auto& face = mesh.faces[f];
        t.usable_face[f] = is_usable_face(face, nv);
        t.corner_offset[f + 1] = t.corner_offset[f] + static_cast<int>(face.size());
        if (!t.usable_face[f])
            continue;
        const int n = static_cast<int>(face.size());
        for (int k = 0; k < n; ++k) {
            t.uses.push_back({face[k], face[(k + 1) % n], static_cast<int>(f), t.corner_offset[f] + k});
            ++t.vertex_use_count[face[k]];
        }
    }
    bucket_by_edge(t.uses, nv);
    for (std::size_t i = 0; i < t.uses.size(); ++i)
        if (i == 0 || t.uses[i].key() != t.uses[i - 1].key())
            t.edge_begin.push_back(static_cast<int>(i));
    t.edge_begin.push_back(static_cast<int>(t.uses.size()));
    return t;
}

UnionFind build_fans(const PolygonMesh& mesh, const MeshTopology& t)
{
    UnionFind fans(static_cast<std::size_t>(t.corner_offset.back()));
    // The corner at vertex v of the face of use u, where v is one end of u's edge: u's own corner or the next
    // one of its face (constant time, so a face with many vertices costs no more than its edges).
    auto corner_at = [&](const EdgeUse& u, int v) {
        if (u.from == v)
            return u.corner;
        const int begin = t.corner_offset[u.face];
        const int n = static_cast<int>(mesh.faces[u.face].size());
        return begin + (u.corner - begin + 1) % n;
    };
    for (int e = 0; e < t.num_edges(); ++e) {
        const EdgeUse& a = t.use(e, 0);
        for (int k = 1; k < t.edge_size(e); ++k) {
            const EdgeUse& b = t.use(e, k);
            fans.unite(corner_at(a, a.from), corner_at(b, a.from));
            fans.unite(corner_at(a, a.to), corner_at(b, a.to));
        }
    }
    return fans;
}

} // namespace remesh::io::detail
