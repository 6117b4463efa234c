// Topology of the regions of a labeling: components, V - E + F, boundary loops and genus (paper Section 3).
#include "remesh/segment/topology.h"

#include "remesh/core/errors.h"

#include <numeric>
#include <string>
#include <utility>

namespace remesh {
namespace {

class RegionCounter {
public:
    RegionCounter(const TriMesh& mesh, const std::vector<int>& face_region, int num_regions)
        : mesh_(mesh), labels_(face_region), result_(num_regions)
    {
    }

    std::vector<RegionTopology> run()
    {
        for (int r : labels_)
            ++result_[r].faces;
        count_vertices();
        count_edges();
        count_loops();
        count_components();
        for (std::size_t r = 0; r < result_.size(); ++r) {
            auto& t = result_[r];
            t.euler = vertex_count_[r] - edge_count_[r] + t.faces;
            t.genus = (2 * t.components - t.euler - t.boundary_loops) / 2;
        }
        return std::move(result_);
    }

private:
    int region(TriMesh::HalfedgeHandle h) const
    {
        const auto f = mesh_.face_handle(h);
        return f.is_valid() ? labels_[f.idx()] : -1;
    }
    bool separating(TriMesh::HalfedgeHandle h) const { return region(h) != region(mesh_.opposite_halfedge_handle(h)); }

    // A vertex counts once per fan of the region's faces around it (once if the region surrounds it).
    void count_vertices()
    {
        vertex_count_.assign(result_.size(), 0);
        std::vector<std::pair<int, int>> fans; // (region, boundary halfedges leaving the vertex)
        for (auto v : mesh_.vertices()) {
            fans.clear();
            for (auto h : mesh_.voh_range(v)) {
                const int r = region(h);
                if (r < 0)
                    continue;
                auto it = fans.begin();
                while (it != fans.end() && it->first != r)
                    ++it;
                if (it == fans.end())
                    it = fans.insert(fans.end(), {r, 0});
                if (separating(h))
                    ++it->second;
            }
            for (const auto& [r, runs] : fans) {
                vertex_count_[r] += runs > 0 ? runs : 1;
                if (runs > 1)
                    ++result_[r].pinched_vertices;
            }
        }
    }

    void count_edges()
    {
        edge_count_.assign(result_.size(), 0);
        for (auto e : mesh_.edges()) {
            const int r0 = region(mesh_.halfedge_handle(e, 0));
            const int r1 = region(mesh_.halfedge_handle(e, 1));
            if (r0 >= 0)
                ++edge_count_[r0];
            if (r1 >= 0 && r1 != r0)
                ++edge_count_[r1];
        }
    }

    // The next region-boundary halfedge after h (same region on the left), turning around h's end vertex.
    TriMesh::HalfedgeHandle next_boundary(TriMesh::HalfedgeHandle h) const
    {
        auto g = mesh_.next_halfedge_handle(h);
        while (!separating(g))
            g = mesh_.next_halfedge_handle(mesh_.opposite_halfedge_handle(g));
        return g;
    }

    void count_loops()
    {
        std::vector<char> visited(mesh_.n_halfedges(), 0);
        for (auto h : mesh_.halfedges()) {
            const int r = region(h);
            if (r < 0 || visited[h.idx()] || !separating(h))
                continue;
            ++result_[r].boundary_loops;
            for (TriMesh::HalfedgeHandle g = h; !visited[g.idx()]; g = next_boundary(g))
                visited[g.idx()] = 1;
        }
    }

    void count_components()
    {
        std::vector<int> parent(labels_.size());
        std::iota(parent.begin(), parent.end(), 0);
        auto find = [&](int x) {
            while (parent[x] != x)
                x = parent[x] = parent[parent[x]];
            return x;
        };
        for (auto e : mesh_.edges()) {
            const auto f0 = mesh_.face_handle(mesh_.halfedge_handle(e, 0));
            const auto f1 = mesh_.face_handle(mesh_.halfedge_handle(e, 1));
            if (f0.is_valid() && f1.is_valid() && labels_[f0.idx()] == labels_[f1.idx()])
                parent[find(f0.idx())] = find(f1.idx());
        }
        for (int f = 0; f < static_cast<int>(labels_.size()); ++f)
            if (find(f) == f)
                ++result_[labels_[f]].components;
    }

    const TriMesh& mesh_;
    const std::vector<int>& labels_;
    std::vector<RegionTopology> result_;
    std::vector<int> vertex_count_, edge_count_;
};

} // namespace

std::vector<RegionTopology> region_topology(const TriMesh& mesh, const std::vector<int>& face_region, int num_regions)
{
    if (face_region.size() != mesh.n_faces())
        throw InvalidInput("region_topology: " + std::to_string(face_region.size()) + " labels for " +
                           std::to_string(mesh.n_faces()) + " faces");
    for (int r : face_region)
        if (r < 0 || r >= num_regions)
            throw InvalidInput("region_topology: label " + std::to_string(r) + " outside [0, " +
                               std::to_string(num_regions) + ")");
    return RegionCounter(mesh, face_region, num_regions).run();
}

} // namespace remesh
