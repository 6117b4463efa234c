// Benchmark of candidate curve generation (paper Section 5) on synthetic domains of 40, 80 and 160 points, and on real regions.
#include "../tests/support/test_domains.h"
#include "remesh/boundary/constraints.h"
#include "remesh/boundary/graph.h"
#include "remesh/candidates/candidates.h"
#include "remesh/io/io.h"
#include "remesh/param/domain.h"
#include "remesh/segment/vsa.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;

void run(const std::string& name, const remesh::RegionDomain& domain)
{
    int points = 0;
    for (const auto& loop : domain.loops)
        points += int(loop.points.size());
    const auto start = Clock::now();
    const remesh::CandidateSet set = remesh::compute_candidates(domain);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    std::printf("%-22s points %4d ports %4zu candidates %6zu crossing %6d failed %6d  %9.1f ms\n", name.c_str(), points,
                set.ports.size(), set.curves.size(), set.discarded_crossing, set.discarded_failed, ms);
}

/// All regions of a mesh of data/: segmentation, constraints and parametrization, then candidates per region.
void run_mesh(const std::string& file, int regions, double delta)
{
    const remesh::TriMesh mesh = remesh::build_trimesh(remesh::io::read_mesh(std::string(REMESH_DATA_DIR) + "/" + file));
    remesh::VsaOptions vsa;
    vsa.regions = regions;
    const remesh::Segmentation seg = remesh::segment_vsa(mesh, vsa);
    const remesh::SegmentationGraph graph = remesh::build_segmentation_graph(mesh, seg.face_region, seg.num_regions);
    remesh::ConstraintOptions constraint_options;
    constraint_options.delta = delta;
    const remesh::Constraints constraints = remesh::compute_constraints(mesh, graph, constraint_options);
    const remesh::ParamResult param = remesh::parametrize_regions(mesh, seg.face_region, graph, constraints);
    std::printf("%s: %zu regions, delta %.3g%% of the diagonal\n", file.c_str(), param.domains.size(), 100 * delta);
    double total_ms = 0.0;
    std::size_t total_curves = 0;
    for (const remesh::RegionDomain& domain : param.domains) {
        const auto start = Clock::now();
        const remesh::CandidateSet set = remesh::compute_candidates(domain);
        total_ms += std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        total_curves += set.curves.size();
        run("  region " + std::to_string(domain.region), domain);
    }
    std::printf("  all regions: %zu candidates in %.1f ms\n", total_curves, total_ms);
}

} // namespace

int main(int argc, char** argv)
{
    for (int m : {40, 80, 160}) {
        run("disk " + std::to_string(m), remesh::test::make_disk_domain(m));
        run("square " + std::to_string(m), remesh::test::make_square_domain(m / 4));
        run("holed square " + std::to_string(m), remesh::test::make_holed_square_domain(m / 16));
        run("L shape " + std::to_string(m), remesh::test::make_l_domain(m / 8));
    }
    // bench_candidates [FILE S DELTA]: a real mesh's regions (default: fandisk, 30 regions, delta 3%).
    const std::string file = argc > 1 ? argv[1] : "fandisk.ply";
    const int regions = argc > 2 ? std::atoi(argv[2]) : 30;
    const double delta = argc > 3 ? std::atof(argv[3]) : 0.03;
    run_mesh(file, regions, delta);
    return 0;
}
