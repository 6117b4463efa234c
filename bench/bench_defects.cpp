// Benchmark of the defect reduction (beyond the paper; Table 1's irregular elements after Section 7's stitching): time and defects of its greedy rounds, its lookahead and the lookahead's second step on the paper's models.
#include "remesh/compose/pipeline.h"
#include "remesh/io/io.h"
#include "remesh/meshing/meshing.h"
#include "remesh/meshing/near_surface.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace remesh;
using Clock = std::chrono::steady_clock;

struct Row {
    const char* file;
    int regions;
    double delta, w_tri, w_pent, w_t;
};

int count_defects(const PolygonMesh& m)
{
    std::vector<std::vector<int>> neighbours(m.points.size());
    int defects = 0;
    for (const auto& f : m.faces) {
        defects += f.size() != 4;
        for (std::size_t k = 0; k < f.size(); ++k) {
            neighbours[f[k]].push_back(f[(k + 1) % f.size()]);
            neighbours[f[(k + 1) % f.size()]].push_back(f[k]);
        }
    }
    for (auto& n : neighbours) {
        std::sort(n.begin(), n.end());
        const auto distinct = std::unique(n.begin(), n.end()) - n.begin();
        defects += distinct > 0 && distinct != 4;
    }
    return defects;
}

} // namespace

int main(int argc, char** argv)
{
    // The paper's Table 1 rows (regions, delta, weights); an argument picks rows whose file name contains it.
    const std::vector<Row> rows = {{"fandisk.ply", 30, 0.10, 500, 500, 500},      {"fandisk.ply", 30, 0.05, 100, 100, 100},
                                   {"rockerarm_40k.ply", 41, 0.06, 20, 70, 70},  {"rockerarm_40k.ply", 41, 0.03, 30, 30, 100},
                                   {"feline.ply", 92, 0.05, 40, 40, 100},        {"feline.ply", 106, 0.02, 20, 20, 100}};
    const std::string only = argc > 1 ? argv[1] : "";
    std::printf("%-18s %6s %7s | %-22s | %-22s | %-22s\n", "model", "delta", "before", "greedy: defects, s",
                "lookahead 1: defects, s", "lookahead 2: defects, s");
    for (const Row& row : rows) {
        if (!only.empty() && std::string(row.file).find(only) == std::string::npos)
            continue;
        const TriMesh input = build_trimesh(io::read_mesh(std::string(REMESH_DATA_DIR) + "/" + row.file));
        RemeshOptions o;
        o.regions = row.regions;
        o.delta = row.delta;
        o.energy.w_tri = row.w_tri;
        o.energy.w_pent = row.w_pent;
        o.energy.w_t = row.w_t;
        o.experimental.reduce_defects = false;
        const PolygonMesh stitched = remesh::remesh(input, o).mesh;
        std::printf("%-18s %5.0f%% %7d", row.file, 100 * row.delta, count_defects(stitched));
        for (int variant = 0; variant < 3; ++variant) { // the pipeline's options, with the lookahead off, pairs, depth 2
            DefectOptions d;
            d.max_dihedral_deg = o.feature_angle_deg;
            d.prefer_quads = o.experimental.defect_prefer_quads;
            d.max_surface_distance = o.experimental.defect_surface_tolerance * o.delta * bounding_box_diagonal(input);
            d.lookahead_passes = variant == 0 ? 0 : d.lookahead_passes;
            d.lookahead_depth = variant == 2 ? 2 : 1;
            double best = 1e300;
            int defects = 0;
            for (int run = 0; run < 3; ++run) { // the fastest of three (the machine's speed drifts)
                PolygonMesh m = stitched;
                const auto t0 = Clock::now();
                const NearSurface near(input, d.max_surface_distance); // as the pipeline builds it
                d.surface = &near;
                reduce_defects(m, d);
                best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
                defects = count_defects(m);
            }
            std::printf(" | %8d %12.3f", defects, best);
        }
        std::printf("\n");
    }
}
