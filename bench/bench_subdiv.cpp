// Benchmark of the subdiv stage: level-3 refinement with limit evaluation of a ~2,000-face cage, and fitting of a ~500-face cage (the fandisk's with CAGE INPUT).
#include "remesh/evaluation/projector.h"
#include "remesh/io/io.h"
#include "remesh/subdiv/creases.h"
#include "remesh/subdiv/fit.h"
#include "remesh/subdiv/subdiv.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <numbers>
#include <string>
#include <vector>

namespace {

using remesh::PolygonMesh;
using remesh::Vec3;

/// The cube [-1, 1]^3 with n x n quads per face; on the unit sphere when `spherical`. Edge feature
/// lines along the 12 cube edges are recorded as feature edges.
PolygonMesh quad_cube(int n, bool spherical)
{
    PolygonMesh m;
    std::map<std::array<long, 3>, int> index;
    auto vertex = [&](const Vec3& p) {
        const std::array<long, 3> key = {std::lround(p.x() * n), std::lround(p.y() * n), std::lround(p.z() * n)};
        auto [it, inserted] = index.emplace(key, static_cast<int>(m.points.size()));
        if (inserted)
            m.points.push_back(spherical ? Vec3(p.normalized()) : p);
        return it->second;
    };
    for (int axis = 0; axis < 3; ++axis)
        for (int side : {-1, 1}) {
            const Vec3 normal = side * Vec3::Unit(axis);
            const Vec3 u = Vec3::Unit((axis + 1) % 3), v = normal.cross(u);
            auto at = [&](int i, int j) { return vertex(normal + u * (2.0 * i / n - 1) + v * (2.0 * j / n - 1)); };
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i)
                    m.faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    for (const auto& f : m.faces)
        for (std::size_t k = 0; k < 4; ++k) {
            const int a = f[k], b = f[(k + 1) % 4];
            const Vec3 mid = (m.points[a] + m.points[b]) / 2;
            const int on_cube_edge = (std::abs(mid.x()) > 0.999) + (std::abs(mid.y()) > 0.999) + (std::abs(mid.z()) > 0.999);
            if (!spherical && a < b && on_cube_edge >= 2)
                m.feature_edges.push_back({a, b});
        }
    return m;
}

/// A UV sphere of triangles (rings x 2 rings segments), the stand-in for a scanned input surface.
PolygonMesh triangle_sphere(int rings)
{
    PolygonMesh m;
    const int seg = 2 * rings;
    for (int j = 0; j <= rings; ++j)
        for (int i = 0; i < seg; ++i) {
            const double th = std::numbers::pi * j / rings, ph = 2 * std::numbers::pi * i / seg;
            m.points.emplace_back(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
        }
    auto id = [&](int i, int j) { return j * seg + i % seg; };
    for (int j = 0; j < rings; ++j)
        for (int i = 0; i < seg; ++i) {
            if (j > 0)
                m.faces.push_back({id(i, j), id(i, j + 1), id(i + 1, j)});
            if (j < rings - 1)
                m.faces.push_back({id(i + 1, j), id(i, j + 1), id(i + 1, j + 1)});
        }
    // Merge the duplicated pole vertices by reusing the first of each ring.
    for (auto& f : m.faces)
        for (int& v : f) {
            if (v < seg)
                v = 0;
            else if (v >= rings * seg)
                v = rings * seg;
        }
    return m;
}

/// Best wall time of `runs` calls, in seconds.
double best_time(int runs, const std::function<void()>& job)
{
    double best = 1e300;
    for (int r = 0; r < runs; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        job();
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return best;
}

void bench_refinement(const char* name, const PolygonMesh& cage, bool creases)
{
    remesh::SubdivOptions options;
    options.levels = 3;
    options.limit = true;
    options.sharp.creases = creases;
    std::size_t faces = 0;
    const double t = best_time(3, [&] { faces = remesh::subdivide(cage, options).mesh.num_faces(); });
    std::printf("refine %-22s %5zu faces -> level 3 limit %7zu faces: %.3f s (target < 0.5 s)\n", name,
                cage.num_faces(), faces, t);
}

/// Times fit_cage with the default options; two-sided when input points are given (as `quadmesh subdiv --fit` runs it).
void bench_fit(const char* name, const PolygonMesh& cage, const remesh::ClosestPointFunction& closest,
               const std::vector<Vec3>& input_points = {})
{
    remesh::FitResult result;
    const double t = best_time(1, [&] { result = remesh::fit_cage(cage, closest, input_points); });
    std::printf("fit    %-22s %5zu faces, %6d samples, %6zu input points, %2d iterations: limit->input mean %.2e -> "
                "%.2e, max %.2e -> %.2e; input->limit max %.2e -> %.2e: %.3f s (target < 3 s)\n",
                name, cage.num_faces(), result.samples, input_points.size(), result.iterations, result.before.mean,
                result.after.mean, result.before.max, result.after.max, result.before.input_max,
                result.after.input_max, t);
}

} // namespace

int main(int argc, char** argv)
{
    const PolygonMesh sphere_2k = quad_cube(18, true), cube_2k = quad_cube(18, false);
    bench_refinement("quad sphere", sphere_2k, false);
    bench_refinement("creased cube", cube_2k, true);

    const PolygonMesh sphere_500 = quad_cube(9, true);
    bench_fit("sphere (analytic)", sphere_500, [](const Vec3& p) { return Vec3(p.normalized()); });
    const PolygonMesh input = triangle_sphere(57); // about 13k triangles, the size of fandisk
    const remesh::eval::SurfaceProjector projector(input);
    std::printf("input: triangle sphere of %zu faces\n", input.num_faces());
    bench_fit("sphere (AABB projector)", sphere_500, [&](const Vec3& p) { return projector.closest_point(p); });
    bench_fit("sphere (two-sided)", sphere_500, [&](const Vec3& p) { return projector.closest_point(p); },
              remesh::surface_points(input));

    if (argc == 3) { // bench_subdiv CAGE INPUT: a real cage and its input, as `quadmesh subdiv --creases --fit` runs
        PolygonMesh cage = remesh::io::read_mesh(argv[1]);
        const PolygonMesh input = remesh::io::read_mesh(argv[2]);
        const auto t0 = std::chrono::steady_clock::now();
        const int added = remesh::add_detected_feature_edges(cage, input);
        std::printf("detect %-22s %d crease edges added: %.3f s\n", argv[1], added,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        const remesh::eval::SurfaceProjector real(input);
        bench_refinement(argv[1], cage, true);
        bench_fit(argv[1], cage, [&](const Vec3& p) { return real.closest_point(p); }, remesh::surface_points(input));
    }
    return 0;
}
