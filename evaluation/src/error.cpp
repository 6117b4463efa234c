// Approximation error: seeded area-uniform surface samples and one-sided / Hausdorff distances between two meshes.
#include "remesh/evaluation/distance.h"

#include "remesh/core/errors.h"
#include "remesh/evaluation/projector.h"
#include "remesh/evaluation/topology.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace remesh::eval {

namespace {

/// SplitMix64: a small, fully specified generator, so samples are the same with every standard library.
class Random {
public:
    explicit Random(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next()
    {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; } ///< in [0, 1)

private:
    std::uint64_t state_;
};

struct FanTriangle {
    Vec3 a, b, c;
};

std::vector<FanTriangle> fan_triangles(const PolygonMesh& mesh)
{
    std::vector<FanTriangle> tris;
    tris.reserve(mesh.faces.size() * 2);
    for (const auto& f : mesh.faces)
        for (std::size_t i = 1; i + 1 < f.size(); ++i)
            tris.push_back({mesh.points[f[0]], mesh.points[f[i]], mesh.points[f[i + 1]]});
    return tris;
}

/// The 21 low bits of x spread out to every third bit (for 63-bit Morton codes).
std::uint64_t spread_bits(std::uint64_t x)
{
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffull;
    x = (x | x << 16) & 0x1f0000ff0000ffull;
    x = (x | x << 8) & 0x100f00f00f00f00full;
    x = (x | x << 4) & 0x10c30c30c30c30c3ull;
    x = (x | x << 2) & 0x1249249249249249ull;
    return x;
}

/// The indices of the points along a Morton (Z-order) curve of their bounding box: consecutive queries
/// then visit nearby parts of the AABB tree, which makes them about 2.5 times faster than in random order.
std::vector<std::size_t> morton_order(const std::vector<Vec3>& points)
{
    if (points.empty())
        return {};
    Vec3 lo = points.front(), hi = lo;
    for (const Vec3& p : points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    const Vec3 scale = (hi - lo).cwiseMax(Vec3::Constant(1e-300)).cwiseInverse() * 2097151.0;
    std::vector<std::pair<std::uint64_t, std::size_t>> keys(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Vec3 q = (points[i] - lo).cwiseProduct(scale);
        keys[i] = {spread_bits(static_cast<std::uint64_t>(q.x())) | spread_bits(static_cast<std::uint64_t>(q.y())) << 1 |
                       spread_bits(static_cast<std::uint64_t>(q.z())) << 2,
                   i};
    }
    std::sort(keys.begin(), keys.end());
    std::vector<std::size_t> order(points.size());
    for (std::size_t i = 0; i < keys.size(); ++i)
        order[i] = keys[i].second;
    return order;
}

/// Distances of the points to the surface, computed in parallel over fixed blocks of the Morton order (each
/// block chains its queries); the blocks do not depend on the thread count, nor then does the result.
std::vector<double> distances_to(const SurfaceProjector& surface, const std::vector<Vec3>& points, int threads)
{
    constexpr std::size_t kBlock = 256;
    std::vector<double> d(points.size());
    const std::vector<std::size_t> order = morton_order(points);
    const std::size_t blocks = (order.size() + kBlock - 1) / kBlock;
    auto work = [&] {
        tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
            const std::size_t begin = b * kBlock, end = std::min(order.size(), begin + kBlock);
            std::array<Vec3, kBlock> run;
            std::array<double, kBlock> out;
            for (std::size_t i = begin; i < end; ++i)
                run[i - begin] = points[order[i]];
            surface.distances(std::span<const Vec3>(run.data(), end - begin), std::span<double>(out.data(), end - begin));
            for (std::size_t i = begin; i < end; ++i)
                d[order[i]] = out[i - begin];
        });
    };
    if (threads > 0)
        tbb::task_arena(threads).execute(work);
    else
        work();
    return d;
}

/// The statistics of one side, summed in index order so the result is independent of the thread count.
OneSidedDistance one_sided(const SurfaceProjector& target, const PolygonMesh& source, const DistanceOptions& opt,
                           std::uint64_t seed, std::vector<double>* vertex_distance)
{
    const std::vector<Vec3> samples = sample_surface(source, opt.samples, seed);
    const std::vector<double> ds = distances_to(target, samples, opt.threads);
    const std::vector<double> dv = distances_to(target, source.points, opt.threads);
    OneSidedDistance r;
    r.samples = ds.size();
    double sum = 0.0, sum2 = 0.0;
    for (double d : ds) {
        sum += d;
        sum2 += d * d;
        r.max = std::max(r.max, d);
    }
    if (!ds.empty()) {
        r.mean = sum / ds.size();
        r.rms = std::sqrt(sum2 / ds.size());
    }
    std::vector<bool> referenced(source.points.size(), false);
    for (const auto& f : source.faces)
        for (int v : f)
            referenced[v] = true;
    for (std::size_t v = 0; v < dv.size(); ++v)
        if (referenced[v]) {
            r.vertices++;
            r.max = std::max(r.max, dv[v]);
        }
    if (vertex_distance) {
        *vertex_distance = dv;
        for (std::size_t v = 0; v < dv.size(); ++v)
            if (!referenced[v])
                (*vertex_distance)[v] = std::numeric_limits<double>::quiet_NaN();
    }
    return r;
}

} // namespace

std::vector<Vec3> sample_surface(const PolygonMesh& mesh, std::size_t count, std::uint64_t seed)
{
    const std::vector<FanTriangle> tris = fan_triangles(mesh);
    std::vector<double> cumulative(tris.size());
    double total = 0.0;
    for (std::size_t i = 0; i < tris.size(); ++i) {
        total += 0.5 * (tris[i].b - tris[i].a).cross(tris[i].c - tris[i].a).norm();
        cumulative[i] = total;
    }
    std::vector<Vec3> samples;
    if (!(total > 0.0) || count == 0)
        return samples;
    samples.reserve(count);
    Random rng(seed);
    for (std::size_t k = 0; k < count; ++k) {
        const double u = rng.uniform() * total;
        const std::size_t t = std::min<std::size_t>(
            std::upper_bound(cumulative.begin(), cumulative.end(), u) - cumulative.begin(), tris.size() - 1);
        // Uniform point in a triangle: a + s (b - a) + r (c - a) with the square-root warp.
        const double r1 = std::sqrt(rng.uniform()), r2 = rng.uniform();
        const FanTriangle& tr = tris[t];
        samples.push_back((1.0 - r1) * tr.a + r1 * (1.0 - r2) * tr.b + r1 * r2 * tr.c);
    }
    return samples;
}

DistanceStats measure_distances(const PolygonMesh& result, const PolygonMesh& reference, const DistanceOptions& options,
                                std::vector<double>* result_vertex_distance)
{
    check_polygon_mesh(result, "distance: result");
    check_polygon_mesh(reference, "distance: reference");
    if (options.threads < 0)
        throw InvalidInput("distance: threads must be >= 0");
    DistanceStats s;
    s.diagonal = referenced_diagonal(reference);
    if (!(s.diagonal > 0.0))
        throw InvalidInput("distance: the reference has a zero bounding-box diagonal");
    const SurfaceProjector to_reference(reference);
    const SurfaceProjector to_result(result);
    // Two different streams, so the sides are not sampled with correlated random numbers.
    s.result_to_reference = one_sided(to_reference, result, options, options.seed * 2 + 1, result_vertex_distance);
    s.reference_to_result = one_sided(to_result, reference, options, options.seed * 2 + 2, nullptr);
    s.hausdorff = std::max(s.result_to_reference.max, s.reference_to_result.max);
    return s;
}

} // namespace remesh::eval
