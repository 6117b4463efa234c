// Benchmark of the evaluation report: a ~2,000-quad result against the 100K-triangle feline, timed part by part (target < 3 s).
#include "remesh/evaluation/distance.h"
#include "remesh/evaluation/features.h"
#include "remesh/evaluation/report.h"
#include "remesh/evaluation/topology.h"
#include "remesh/io/io.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

/// A quad sphere (a cube with n x n quads per side, pushed onto the unit sphere) stretched to the
/// bounding box of `target`: 6 n^2 quads near the target's size and place, a stand-in for a remeshing result.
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
    return m;
}

} // namespace

int main(int argc, char** argv)
{
    const std::string file = argc > 1 ? argv[1] : std::string(REMESH_DATA_DIR) + "/feline.obj";
    const std::size_t samples = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 100000;

    auto start = Clock::now();
    const remesh::PolygonMesh input = remesh::io::read_mesh(file);
    std::printf("read %-40s %8zu faces       %7.3f s\n", file.c_str(), input.faces.size(), seconds_since(start));
    const remesh::PolygonMesh result = quad_sphere_in_box(18, input);

    start = Clock::now();
    const remesh::eval::TopologyStats topo = remesh::eval::topology_stats(result);
    std::printf("topology of the result          %8zu faces       %7.3f s\n", topo.faces, seconds_since(start));

    start = Clock::now();
    const remesh::eval::Report quality_only = remesh::eval::evaluate(result, nullptr);
    std::printf("topology + element quality      %8zu quads       %7.3f s\n", quality_only.quality.quads,
                seconds_since(start));

    start = Clock::now();
    remesh::eval::DistanceOptions dopt;
    dopt.samples = samples;
    const remesh::eval::DistanceStats d = remesh::eval::measure_distances(result, input, dopt);
    std::printf("distances (%zu samples per side) Hausdorff %.3f%%   %7.3f s\n", samples, d.percent(d.hausdorff),
                seconds_since(start));

    start = Clock::now();
    const remesh::eval::FeatureStats f = remesh::eval::measure_features(result, input);
    std::printf("features                        %8zu sharp edges %7.3f s\n", f.sharp_edges, seconds_since(start));

    start = Clock::now();
    remesh::eval::ReportOptions options;
    options.samples = samples;
    const remesh::eval::Report report = remesh::eval::evaluate(result, &input, options);
    const double total = seconds_since(start);
    std::printf("full evaluate()                 %8zu faces       %7.3f s  (target < 3 s: %s)\n", report.topology.faces,
                total, total < 3.0 ? "met" : "MISSED");
    return 0;
}
