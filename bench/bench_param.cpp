// Benchmark of the constraints and per-region parametrization (paper Section 4): time per stage and distortion per region on the meshes of data/.
#include "remesh/boundary/constraints.h"
#include "remesh/boundary/graph.h"
#include "remesh/core/mesh.h"
#include "remesh/io/io.h"
#include "remesh/param/domain.h"
#include "remesh/segment/vsa.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

struct Case {
    std::string file;
    int regions;  ///< S
    double delta; ///< sample spacing, fraction of the bounding-box diagonal
};

// Wall-clock and process CPU time (all threads) since the last lap: on a loaded machine the CPU time is the
// steadier of the two.
struct Lap {
    double wall = 0.0;
    double cpu = 0.0;
};

class Stopwatch {
public:
    Lap lap()
    {
        const auto now = std::chrono::steady_clock::now();
        const std::clock_t cpu = std::clock();
        const Lap l{std::chrono::duration<double>(now - wall_).count(), double(cpu - cpu_) / CLOCKS_PER_SEC};
        wall_ = now;
        cpu_ = cpu;
        return l;
    }

private:
    std::chrono::steady_clock::time_point wall_ = std::chrono::steady_clock::now();
    std::clock_t cpu_ = std::clock();
};

double polygon_area(const remesh::DomainLoop& loop)
{
    double area = 0.0;
    for (std::size_t i = 0; i < loop.points.size(); ++i) {
        const auto& a = loop.points[i].uv;
        const auto& b = loop.points[(i + 1) % loop.points.size()].uv;
        area += 0.5 * (a.x() * b.y() - a.y() * b.x());
    }
    return area;
}

void print_regions(const remesh::ParamResult& result)
{
    std::printf("  region  faces  loops  points  angle_dist  area_dist  flipped  map\n");
    for (std::size_t r = 0; r < result.params.size(); ++r) {
        const auto& p = result.params[r];
        std::size_t points = 0;
        for (const auto& loop : result.domains[r].loops)
            points += loop.points.size();
        const char* map = p.fallback ? "mean-value" : p.repaired ? "lscm+repair" : "lscm";
        std::printf("  %6zu %6zu %6zu %7zu  %10.3g %10.3g %8d  %s%s\n", r, p.faces.size(), result.domains[r].loops.size(),
                    points, p.angle_distortion, p.area_distortion, p.flipped, map, p.embedding ? "" : " (overlaps)");
    }
}

void run(const Case& c, bool per_region)
{
    Stopwatch watch;
    const remesh::TriMesh mesh =
        remesh::build_trimesh(remesh::io::read_mesh(std::string(REMESH_DATA_DIR) + "/" + c.file));
    const Lap t_read = watch.lap();
    remesh::VsaOptions vsa;
    vsa.regions = c.regions;
    const remesh::Segmentation seg = remesh::segment_vsa(mesh, vsa);
    const Lap t_segment = watch.lap();
    const remesh::SegmentationGraph graph = remesh::build_segmentation_graph(mesh, seg.face_region, seg.num_regions);
    const Lap t_graph = watch.lap();
    remesh::ConstraintOptions constraint_options;
    constraint_options.delta = c.delta;
    const remesh::Constraints constraints = remesh::compute_constraints(mesh, graph, constraint_options);
    const Lap t_constraints = watch.lap();
    const remesh::ParamResult result = remesh::parametrize_regions(mesh, seg.face_region, graph, constraints);
    const Lap t_param = watch.lap();
    remesh::ParamOptions serial;
    serial.threads = 1;
    const remesh::ParamResult serial_result = remesh::parametrize_regions(mesh, seg.face_region, graph, constraints, serial);
    const Lap t_param_serial = watch.lap();

    int flipped = 0, fallbacks = 0, repaired = 0, overlapping = 0, folded_polygons = 0;
    double worst_angle = 0.0, mean_angle = 0.0, worst_area = 0.0;
    bool identical = true;
    for (std::size_t r = 0; r < result.params.size(); ++r) {
        const auto& p = result.params[r];
        flipped += p.flipped;
        fallbacks += p.fallback;
        repaired += p.repaired;
        overlapping += !p.embedding;
        for (std::size_t l = 0; l < result.domains[r].loops.size(); ++l)
            folded_polygons += (l == 0) != (polygon_area(result.domains[r].loops[l]) > 0.0);
        worst_angle = std::max(worst_angle, p.angle_distortion);
        worst_area = std::max(worst_area, p.area_distortion);
        mean_angle += p.angle_distortion / result.params.size();
        identical = identical && p.uv == serial_result.params[r].uv;
    }
    std::printf("%-28s F=%6zu S=%3d regions=%3d arcs=%4zu points=%5zu delta=%.3g%%\n", c.file.c_str(), mesh.n_faces(),
                c.regions, seg.num_regions, graph.arcs.size(), constraints.points.size(), 100 * c.delta);
    std::printf("  wall [s]: read %.3f  segment %.3f  graph %.4f  constraints %.4f  param %.4f (1 thread %.4f)  "
                "constraints+param %.4f\n",
                t_read.wall, t_segment.wall, t_graph.wall, t_constraints.wall, t_param.wall, t_param_serial.wall,
                t_constraints.wall + t_param.wall);
    std::printf("  cpu  [s]: read %.3f  segment %.3f  graph %.4f  constraints %.4f  param %.4f (1 thread %.4f)  "
                "constraints+param %.4f\n",
                t_read.cpu, t_segment.cpu, t_graph.cpu, t_constraints.cpu, t_param.cpu, t_param_serial.cpu,
                t_constraints.cpu + t_param.cpu);
    std::printf("  overlapping maps %d  constraint polygons of the wrong orientation %d\n", overlapping, folded_polygons);
    std::printf("  flipped triangles %d  locally repaired %d  mean-value fallbacks %d  angle distortion mean %.3g max %.3g  area "
                "distortion max %.3g  thread-independent %s\n",
                flipped, repaired, fallbacks, mean_angle, worst_angle, worst_area, identical ? "yes" : "NO");
    if (per_region)
        print_regions(result);
}

} // namespace

int main(int argc, char** argv)
{
    // bench_param [--summary] [FILE S DELTA]...: without cases, the CAD meshes of data/ and feline.
    bool per_region = true;
    std::vector<Case> cases;
    for (int a = 1; a < argc; ++a) {
        if (std::strcmp(argv[a], "--summary") == 0)
            per_region = false;
        else if (a + 2 < argc) {
            cases.push_back({argv[a], std::atoi(argv[a + 1]), std::atof(argv[a + 2])});
            a += 2;
        }
    }
    if (cases.empty())
        cases = {{"fandisk.ply", 30, 0.05},    {"rockerarm_40k.ply", 41, 0.03},   {"casting.ply", 40, 0.03},
                 {"block.ply", 30, 0.04},      {"trim-star.ply", 30, 0.04},       {"cad.ply", 40, 0.03},
                 {"partLp.ply", 30, 0.04},     {"modular_universal_joint.ply", 40, 0.03},
                 {"chassis_upright.ply", 25, 0.04}, {"feline.ply", 92, 0.03}};
    for (const auto& c : cases) {
        try {
            run(c, per_region);
        } catch (const std::exception& e) {
            std::printf("%-28s FAILED: %s\n", c.file.c_str(), e.what());
        }
    }
    return 0;
}
