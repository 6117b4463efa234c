// Benchmark of the evaluation report: a ~2,000-quad result against the 100K-triangle feline, timed part by part (target < 3 s).
#include "remesh/evaluation/distance.h"
#include "remesh/evaluation/features.h"
#include "remesh/evaluation/projector.h"
#include "remesh/evaluation/report.h"
#include "remesh/evaluation/topology.h"
#include "remesh/io/io.h"

#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;

/// Wall time and process CPU time (all threads) since construction.
struct Timer {
    Clock::time_point wall = Clock::now();
    std::clock_t cpu = std::clock();
    std::string str() const
    {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%7.3f s (cpu %6.3f s)", std::chrono::duration<double>(Clock::now() - wall).count(),
                      static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC);
        return buf;
    }
    double seconds() const { return std::chrono::duration<double>(Clock::now() - wall).count(); }
};

/// A quad sphere (a cube with n x n quads per side, pushed onto the unit sphere) stretched to the
/// bounding box of `target`, then each vertex moved to its closest point on the target: 6 n^2 quads lying on
/// the target (folded in places), a stand-in for a remeshing result that is close to its input.
remesh::PolygonMesh quad_sphere_in_box(int n, const remesh::PolygonMesh& target)
{
    remesh::Vec3 lo = target.points.front(), hi = lo;
    for (const remesh::Vec3& p : target.points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    remesh::PolygonMesh m;
    const remesh::Vec3 o[6] = {{-1, -1, -1}, {-1, -1, 1}, {-1, -1, -1}, {-1, 1, -1}, {-1, -1, -1}, {1, -1, -1}};
    const remesh::Vec3 u[6] = {{0, 2, 0}, {2, 0, 0}, {2, 0, 0}, {0, 0, 2}, {0, 0, 2}, {0, 2, 0}};
    const remesh::Vec3 v[6] = {{2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {2, 0, 0}, {0, 2, 0}, {0, 0, 2}};
    for (int f = 0; f < 6; ++f) {
        const int base = static_cast<int>(m.points.size());
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) {
                const remesh::Vec3 c = (o[f] + u[f] * (double(i) / n) + v[f] * (double(j) / n)).normalized();
                m.points.push_back(0.5 * (lo + hi) + 0.5 * (hi - lo).cwiseProduct(c));
            }
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const int a = base + j * (n + 1) + i;
                m.faces.push_back({a, a + 1, a + n + 2, a + n + 1}); // seams are left unwelded: fine for timing
            }
    }
    const remesh::eval::SurfaceProjector projector(target);
    for (remesh::Vec3& p : m.points)
        p = projector.closest_point(p);
    return m;
}

} // namespace

int main(int argc, char** argv)
{
    const std::string file = argc > 1 ? argv[1] : std::string(REMESH_DATA_DIR) + "/feline.ply";
    const std::size_t samples = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 100000;

    auto start = Timer();
    const remesh::PolygonMesh input = remesh::io::read_mesh(file);
    std::printf("read %-40s %8zu faces       %s\n", file.c_str(), input.faces.size(), start.str().c_str());
    start = Timer();
    const remesh::PolygonMesh result = quad_sphere_in_box(18, input);
    std::printf("make the stand-in result        %8zu quads       %s\n", result.faces.size(), start.str().c_str());

    start = Timer();
    const remesh::eval::TopologyStats topo = remesh::eval::topology_stats(result);
    std::printf("topology of the result          %8zu faces       %s\n", topo.faces, start.str().c_str());

    start = Timer();
    const remesh::eval::Report quality_only = remesh::eval::evaluate(result, nullptr);
    std::printf("topology + element quality      %8zu quads       %s\n", quality_only.quality.quads,
                start.str().c_str());

    start = Timer();
    remesh::eval::DistanceOptions dopt;
    dopt.samples = samples;
    const remesh::eval::DistanceStats d = remesh::eval::measure_distances(result, input, dopt);
    std::printf("distances (%zu samples per side) Hausdorff %.3f%%   %s\n", samples, d.percent(d.hausdorff),
                start.str().c_str());

    start = Timer();
    const remesh::eval::FeatureStats f = remesh::eval::measure_features(result, input);
    std::printf("features                        %8zu sharp edges %s\n", f.sharp_edges, start.str().c_str());

    start = Timer();
    remesh::eval::ReportOptions options;
    options.samples = samples;
    const remesh::eval::Report report = remesh::eval::evaluate(result, &input, options);
    const double total = start.seconds();
    std::printf("full evaluate()                 %8zu faces       %s  (target < 3 s wall: %s)\n",
                report.topology.faces, start.str().c_str(), total < 3.0 ? "met" : "MISSED");
    return 0;
}
