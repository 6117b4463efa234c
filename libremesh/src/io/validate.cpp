// Mesh validation: counts every problem of a raw indexed face list (see remesh/io/validate.h for the definitions).
#include "remesh/io/validate.h"

#include "io/mesh_topology.h"

#include <cmath>

namespace remesh::io {
namespace {

using detail::EdgeUse;

std::string vertex_name(int v) { return "vertex " + std::to_string(v); }
std::string edge_name(int a, int b) { return "edge (" + std::to_string(a) + ", " + std::to_string(b) + ")"; }


class Validator {
public:
    explicit Validator(const PolygonMesh& mesh)
        : mesh_(mesh), nv_(static_cast<int>(mesh.points.size())), topology_(detail::build_topology(mesh))
    {
    }

    MeshDiagnosis run()
    {
        d_.vertices = nv_;
        d_.faces = static_cast<int>(mesh_.faces.size());
        check_coordinates();
        check_faces();
        check_edges();
        check_vertices();
        count_components();
        count_boundary_loops();
        check_orientability();
        compute_genus();
        return std::move(d_);
    }

private:
    void note(bool first, const std::string& message)
    {
        if (first)
            d_.messages.push_back(message);
    }

    void check_coordinates()
    {
        const std::vector<int> first = detail::first_of_equal_points(mesh_.points);
        for (int v = 0; v < nv_; ++v) {
            if (!mesh_.points[v].allFinite())
                note(d_.non_finite_coordinates++ == 0, vertex_name(v) + " has a non-finite coordinate");
            else if (first[v] != v)
                note(d_.duplicate_vertices++ == 0,
                     vertex_name(v) + " is at exactly the position of " + vertex_name(first[v]));
        }
    }

    void check_faces()
    {
        for (std::size_t f = 0; f < mesh_.faces.size(); ++f) {
            const auto& face = mesh_.faces[f];
            bool in_range = true;
            for (int v : face)
                if (v < 0 || v >= nv_) {
                    note(d_.out_of_range_indices++ == 0, "face " + std::to_string(f) + " refers to vertex " +
                                                             std::to_string(v) + ", which does not exist");
                    in_range = false;
                }
            if (!in_range)
                continue;
            if (!topology_.usable_face[f] || detail::has_zero_area(mesh_.points, face))
                note(d_.degenerate_faces++ == 0, "face " + std::to_string(f) + " is degenerate");
        }
    }

    void check_edges()
    {
        for (int e = 0; e < topology_.num_edges(); ++e) {
            const EdgeUse& u = topology_.use(e, 0);
            const int n = topology_.edge_size(e);
            if (n == 1)
                ++d_.boundary_edges;
            else if (n > 2)
                note(d_.non_manifold_edges++ == 0, edge_name(u.lo(), u.hi()) + " is shared by " +
                                                       std::to_string(n) + " faces");
            else if (topology_.use(e, 1).from == u.from)
                note(d_.inconsistent_orientation_edges++ == 0,
                     edge_name(u.lo(), u.hi()) + " is traversed in the same direction by faces " +
                         std::to_string(u.face) + " and " + std::to_string(topology_.use(e, 1).face));
        }
    }

    void check_vertices()
    {
        detail::UnionFind fans = detail::build_fans(mesh_, topology_);
        std::vector<int> first_fan(nv_, -1);
        std::vector<char> counted(nv_, 0);
        for (std::size_t f = 0; f < mesh_.faces.size(); ++f) {
            if (!topology_.usable_face[f])
                continue;
            const auto& face = mesh_.faces[f];
            for (std::size_t k = 0; k < face.size(); ++k) {
                const int v = face[k];
                const int fan = fans.find(topology_.corner_offset[f] + static_cast<int>(k));
                if (first_fan[v] < 0)
                    first_fan[v] = fan;
                else if (fan != first_fan[v] && !counted[v]) {
                    counted[v] = 1;
                    note(d_.non_manifold_vertices++ == 0,
                         vertex_name(v) + " joins more than one fan of faces (pinched vertex)");
                }
            }
        }
        for (int v = 0; v < nv_; ++v)
            if (topology_.vertex_use_count[v] == 0)
                note(d_.unreferenced_vertices++ == 0, vertex_name(v) + " is not used by any face");
    }

    void count_components()
    {
        detail::UnionFind sets(nv_);
        for (std::size_t f = 0; f < mesh_.faces.size(); ++f)
            if (topology_.usable_face[f])
                for (int v : mesh_.faces[f])
                    sets.unite(mesh_.faces[f][0], v);
        for (int v = 0; v < nv_; ++v)
            if (topology_.vertex_use_count[v] > 0 && sets.find(v) == v)
                ++d_.components;
    }

    void count_boundary_loops()
    {
        detail::UnionFind sets(nv_);
        std::vector<char> on_boundary(nv_, 0);
        for (int e = 0; e < topology_.num_edges(); ++e)
            if (topology_.edge_size(e) == 1) {
                const EdgeUse& u = topology_.use(e, 0);
                sets.unite(u.from, u.to);
                on_boundary[u.from] = on_boundary[u.to] = 1;
            }
        for (int v = 0; v < nv_; ++v)
            if (on_boundary[v] && sets.find(v) == v)
                ++d_.boundary_loops;
    }

    /// Two faces sharing a two-face edge must traverse it in opposite directions: 2-color the faces.
    void check_orientability()
    {
        detail::ParityUnionFind sides(mesh_.faces.size());
        for (int e = 0; e < topology_.num_edges(); ++e) {
            if (topology_.edge_size(e) != 2)
                continue;
            const EdgeUse& a = topology_.use(e, 0);
            const EdgeUse& b = topology_.use(e, 1);
            if (!sides.unite(a.face, b.face, a.from == b.from) && d_.orientable) {
                d_.orientable = false;
                d_.messages.push_back("the surface is not orientable (orientation conflict at " +
                                      edge_name(a.lo(), a.hi()) + ")");
            }
        }
    }

    void compute_genus()
    {
        const int referenced = nv_ - d_.unreferenced_vertices;
        int usable_faces = 0;
        for (char u : topology_.usable_face)
            usable_faces += u;
        d_.euler_characteristic = referenced - topology_.num_edges() + usable_faces;
        const bool manifold = d_.non_manifold_edges == 0 && d_.non_manifold_vertices == 0;
        const int twice_genus = 2 - d_.euler_characteristic - d_.boundary_loops;
        if (d_.components == 1 && manifold && d_.orientable && d_.out_of_range_indices == 0 && twice_genus >= 0 &&
            twice_genus % 2 == 0)
            d_.genus = twice_genus / 2;
    }

    const PolygonMesh& mesh_;
    int nv_;
    detail::MeshTopology topology_;
    MeshDiagnosis d_;
};

} // namespace

bool MeshDiagnosis::is_clean_manifold() const
{
    return non_manifold_edges == 0 && non_manifold_vertices == 0 && inconsistent_orientation_edges == 0 &&
           duplicate_vertices == 0 && unreferenced_vertices == 0 && degenerate_faces == 0 &&
           non_finite_coordinates == 0 && out_of_range_indices == 0 && orientable && faces > 0;
}

MeshDiagnosis validate(const PolygonMesh& mesh) { return Validator(mesh).run(); }

} // namespace remesh::io
