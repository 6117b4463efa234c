// Benchmark of the VSA segmentation (paper Section 3): time, L2,1 energy and teleports on the shared meshes.
#include "remesh/core/mesh.h"
#include "remesh/io/io.h"
#include "remesh/segment/vsa.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

struct Case {
    std::string file;
    int regions;
};

void run(const Case& c, int teleports)
{
    const remesh::TriMesh mesh = remesh::build_trimesh(remesh::io::read_mesh(std::string(REMESH_DATA_DIR) + "/" + c.file));
    remesh::VsaOptions options;
    options.regions = c.regions;
    options.max_teleports = teleports;
    const auto start = std::chrono::steady_clock::now();
    const remesh::Segmentation s = remesh::segment_vsa(mesh, options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double check = remesh::l21_energy(mesh, s.face_region, s.num_regions);
    std::printf("%-18s F=%6zu S=%3d -> %3d regions  %7.3f s  E=%.6g (recomputed %.6g)  iterations %4d  teleports %d/%d  split %d\n",
                c.file.c_str(), mesh.n_faces(), c.regions, s.num_regions, seconds, s.energy, check, s.iterations,
                s.teleports_kept, s.teleports_tried, s.regions_split);
}

} // namespace

int main(int argc, char** argv)
{
    // argv[1]: teleports per run (default -1 = regions / 2); 0 disables them.
    const int teleports = argc > 1 ? std::atoi(argv[1]) : -1;
    const std::vector<Case> cases = {{"fandisk.obj", 30}, {"rockerarm_40k.obj", 41}, {"feline.obj", 92},
                                     {"casting.obj", 40}, {"block.obj", 30}};
    for (const auto& c : cases)
        run(c, teleports);
    return 0;
}
