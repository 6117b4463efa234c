// Our VSA (paper Section 3) against CGAL's approximate_triangle_mesh (L2,1 plane proxies): both labelings rated by one l21_energy.
#include "remesh/core/mesh.h"
#include "remesh/io/io.h"
#include "remesh/segment/vsa.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_approximation/approximate_triangle_mesh.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using FaceIndex = SurfaceMesh::Face_index;

struct Case {
    std::string file;
    int regions;
};

double seconds_since(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

SurfaceMesh to_surface_mesh(const remesh::TriMesh& mesh)
{
    SurfaceMesh sm;
    for (auto v : mesh.vertices()) {
        const auto& p = mesh.point(v);
        sm.add_vertex(Kernel::Point_3(p[0], p[1], p[2]));
    }
    for (auto f : mesh.faces()) {
        std::vector<SurfaceMesh::Vertex_index> face;
        for (auto v : mesh.fv_range(f))
            face.emplace_back(static_cast<SurfaceMesh::size_type>(v.idx()));
        sm.add_face(face);
    }
    return sm;
}

// CGAL's labels, renumbered to [0, k) (proxies without faces dropped).
std::vector<int> cgal_labels(SurfaceMesh& sm, int regions, int& count, double& seconds)
{
    auto proxy = sm.add_property_map<FaceIndex, std::size_t>("f:proxy_id", 0).first;
    const auto start = std::chrono::steady_clock::now();
    CGAL::Surface_mesh_approximation::approximate_triangle_mesh(
        sm, CGAL::parameters::max_number_of_proxies(static_cast<std::size_t>(regions)).face_proxy_map(proxy));
    seconds = seconds_since(start);
    std::map<std::size_t, int> renumber;
    std::vector<int> labels;
    for (FaceIndex f : sm.faces()) {
        const auto [it, added] = renumber.emplace(proxy[f], static_cast<int>(renumber.size()));
        labels.push_back(it->second);
    }
    count = static_cast<int>(renumber.size());
    return labels;
}

void compare(const Case& c)
{
    const remesh::TriMesh mesh =
        remesh::build_trimesh(remesh::io::read_mesh(std::string(REMESH_DATA_DIR) + "/" + c.file));
    SurfaceMesh sm = to_surface_mesh(mesh);
    int cgal_count = 0;
    double cgal_seconds = 0.0;
    const auto cgal = cgal_labels(sm, c.regions, cgal_count, cgal_seconds);
    const double cgal_energy = remesh::l21_energy(mesh, cgal, cgal_count);
    std::printf("%-18s S=%3d  CGAL: %3d regions E=%-10.6g %6.2f s\n", c.file.c_str(), c.regions, cgal_count, cgal_energy,
                cgal_seconds);
    // Ours without the splitting of non-disks (same region count as CGAL), then as the pipeline runs it.
    for (int teleports : {0, -1})
        for (bool split : {false, true}) {
            remesh::VsaOptions options;
            options.regions = c.regions;
            options.max_teleports = teleports;
            options.split_non_disks = split;
            const auto start = std::chrono::steady_clock::now();
            const remesh::Segmentation s = remesh::segment_vsa(mesh, options);
            const double seconds = seconds_since(start);
            const double energy = remesh::l21_energy(mesh, s.face_region, s.num_regions);
            std::printf("%-18s        ours: %3d regions E=%-10.6g %6.2f s  (teleports %d kept of %d, split %s)  ours/CGAL %.3f\n",
                        "", s.num_regions, energy, seconds, s.teleports_kept, s.teleports_tried, split ? "on " : "off",
                        cgal_energy > 0 ? energy / cgal_energy : 0.0);
        }
}

} // namespace

int main()
{
    const std::vector<Case> cases = {{"fandisk.ply", 30}, {"rockerarm_40k.ply", 41}, {"casting.ply", 40},
                                     {"block.ply", 30},   {"feline.ply", 92}};
    for (const auto& c : cases)
        compare(c);
    return 0;
}
