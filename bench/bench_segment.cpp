// Benchmark of the VSA segmentation (paper Section 3): time, L2,1 energy and teleports on the meshes of data/.
#include "remesh/core/mesh.h"
#include "remesh/io/io.h"
#include "remesh/segment/vsa.h"

#include <chrono>
#include <cmath>
#include <ctime>
#include <numbers>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

struct Case {
    std::string file;
    int regions;
};

// The share of sharp edges (dihedral angle above 40 degrees) whose two faces lie in different regions.
double sharp_edges_on_boundaries(const remesh::TriMesh& mesh, const std::vector<int>& labels)
{
    int sharp = 0, on_boundary = 0;
    for (auto e : mesh.edges()) {
        if (mesh.is_boundary(e))
            continue;
        const auto f0 = mesh.face_handle(mesh.halfedge_handle(e, 0));
        const auto f1 = mesh.face_handle(mesh.halfedge_handle(e, 1));
        const double c = remesh::to_eigen(mesh.calc_face_normal(f0)).dot(remesh::to_eigen(mesh.calc_face_normal(f1)));
        if (c < std::cos(40.0 * std::numbers::pi / 180.0)) {
            ++sharp;
            on_boundary += labels[f0.idx()] != labels[f1.idx()] ? 1 : 0;
        }
    }
    return sharp > 0 ? double(on_boundary) / sharp : 1.0;
}

void run(const Case& c, int teleports)
{
    const remesh::TriMesh mesh = remesh::build_trimesh(remesh::io::read_mesh(std::string(REMESH_DATA_DIR) + "/" + c.file));
    remesh::VsaOptions options;
    options.regions = c.regions;
    options.max_teleports = teleports;
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    const remesh::Segmentation s = remesh::segment_vsa(mesh, options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    const double check = remesh::l21_energy(mesh, s.face_region, s.num_regions);
    std::printf("%-18s F=%6zu S=%3d -> %3d regions  %6.3f s (cpu %6.3f s)  E=%.6g (recomputed %.6g)  iterations %4d  "
                "teleports kept %d of %d  split %d  sharp edges on region boundaries %.1f%%\n",
                c.file.c_str(), mesh.n_faces(), c.regions, s.num_regions, seconds, cpu, s.energy, check, s.iterations,
                s.teleports_kept, s.teleports_tried, s.regions_split, 100.0 * sharp_edges_on_boundaries(mesh, s.face_region));
}

} // namespace

int main(int argc, char** argv)
{
    // argv[1]: teleports per run (default: without, then with regions / 2).
    const std::vector<int> teleports = argc > 1 ? std::vector<int>{std::atoi(argv[1])} : std::vector<int>{0, -1};
    const std::vector<Case> cases = {{"fandisk.ply", 30}, {"rockerarm_40k.ply", 41}, {"feline.ply", 92},
                                     {"casting.ply", 40}, {"block.ply", 30}};
    for (int t : teleports)
        for (const auto& c : cases)
            run(c, t);
    return 0;
}
