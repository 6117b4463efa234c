// Crease detection: sharp lines of the input by dihedral angle with hysteresis, and the cage edges that follow them.
#include "remesh/subdiv/creases.h"

#include "remesh/core/errors.h"
#include "remesh/core/math.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <queue>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace remesh {

namespace {

constexpr int kSamplesPerEdge = 8;

std::array<int, 2> key_edge(std::uint64_t key)
{
    const auto [a, b] = edge_key_vertices(key);
    return {a, b};
}

double cos_deg(double deg) { return std::cos(deg * std::numbers::pi / 180.0); }

void check_options(const FeatureEdgeOptions& o)
{
    auto bad = [](const std::string& what) { throw InvalidInput("feature edge detection: " + what); };
    if (!(o.angle_deg > 0.0 && o.angle_deg < 180.0))
        bad("angle_deg must be in (0, 180)");
    if (!(o.continue_angle_deg > 0.0 && o.continue_angle_deg <= o.angle_deg))
        bad("continue_angle_deg must be in (0, angle_deg]");
    if (!(o.continue_turn_deg >= 0.0 && o.continue_turn_deg <= 90.0))
        bad("continue_turn_deg must be in [0, 90]");
    if (!(o.tolerance > 0.0) || !std::isfinite(o.tolerance))
        bad("tolerance must be positive");
    if (!(o.parallel_deg >= 0.0 && o.parallel_deg <= 90.0))
        bad("parallel_deg must be in [0, 90]");
    if (!(o.min_share > 0.0 && o.min_share <= 1.0))
        bad("min_share must be in (0, 1]");
}

void check_indices(const PolygonMesh& m, const char* name)
{
    const int n = static_cast<int>(m.points.size());
    for (std::size_t f = 0; f < m.faces.size(); ++f)
        for (int v : m.faces[f])
            if (v < 0 || v >= n)
                throw InvalidInput(std::string("feature edge detection: ") + name + " face " + std::to_string(f) +
                                   " uses vertex index " + std::to_string(v) + ", out of range [0, " +
                                   std::to_string(n) + ")");
}

/// Unit Newell normal of a polygon, zero when degenerate.
Vec3 face_normal(const PolygonMesh& mesh, const std::vector<int>& f) { return unit_newell_normal(mesh.points, f); }

/// The cosine of the angle between the normals of the two faces of every edge with exactly two faces.
std::unordered_map<std::uint64_t, double> edge_normal_cosines(const PolygonMesh& m)
{
    struct Faces {
        int first = -1, second = -1, count = 0;
    };
    std::unordered_map<std::uint64_t, Faces> faces;
    faces.reserve(2 * m.faces.size());
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        const auto& face = m.faces[f];
        for (std::size_t i = 0; i < face.size(); ++i) {
            const int a = face[i], b = face[(i + 1) % face.size()];
            if (a == b)
                continue;
            Faces& e = faces[undirected_edge_key(a, b)];
            (e.count == 0 ? e.first : e.second) = static_cast<int>(f);
            ++e.count;
        }
    }
    std::vector<Vec3> normals(m.faces.size());
    for (std::size_t f = 0; f < m.faces.size(); ++f)
        normals[f] = face_normal(m, m.faces[f]);
    std::unordered_map<std::uint64_t, double> cosines;
    cosines.reserve(faces.size());
    for (const auto& [key, e] : faces) {
        if (e.count != 2)
            continue;
        const Vec3 &n0 = normals[e.first], &n1 = normals[e.second];
        if (n0.squaredNorm() > 0.0 && n1.squaredNorm() > 0.0)
            cosines.emplace(key, n0.dot(n1));
    }
    return cosines;
}

/// Segments in a uniform hash grid, for "is a point near a segment of about this direction" queries.
class SegmentGrid {
public:
    SegmentGrid(std::vector<std::array<Vec3, 2>> segments, double cell) : segments_(std::move(segments)), cell_(cell)
    {
        for (std::size_t s = 0; s < segments_.size(); ++s) {
            const auto& [a, b] = segments_[s];
            const auto lo = cell_of(a.cwiseMin(b)), hi = cell_of(a.cwiseMax(b));
            for (long x = lo[0]; x <= hi[0]; ++x)
                for (long y = lo[1]; y <= hi[1]; ++y)
                    for (long z = lo[2]; z <= hi[2]; ++z)
                        cells_[hash({x, y, z})].push_back(static_cast<int>(s));
        }
    }

    /// Whether a segment of unit direction d' with |d . d'| >= min_cos lies within r of p.
    bool near(const Vec3& p, const Vec3& d, double r, double min_cos) const
    {
        const auto lo = cell_of(p - Vec3::Constant(r)), hi = cell_of(p + Vec3::Constant(r));
        for (long x = lo[0]; x <= hi[0]; ++x)
            for (long y = lo[1]; y <= hi[1]; ++y)
                for (long z = lo[2]; z <= hi[2]; ++z) {
                    const auto it = cells_.find(hash({x, y, z}));
                    if (it == cells_.end())
                        continue;
                    for (int s : it->second) {
                        const auto& [a, b] = segments_[s];
                        const Vec3 ab = b - a;
                        const double l2 = ab.squaredNorm();
                        if (!(l2 > 0.0) || std::abs(ab.dot(d)) < min_cos * std::sqrt(l2))
                            continue;
                        const double t = std::clamp((p - a).dot(ab) / l2, 0.0, 1.0);
                        if ((a + t * ab - p).squaredNorm() <= r * r)
                            return true;
                    }
                }
        return false;
    }

private:
    std::array<long, 3> cell_of(const Vec3& p) const
    {
        return {static_cast<long>(std::floor(p.x() / cell_)), static_cast<long>(std::floor(p.y() / cell_)),
                static_cast<long>(std::floor(p.z() / cell_))};
    }
    static std::uint64_t hash(const std::array<long, 3>& c)
    {
        return static_cast<std::uint64_t>(c[0]) * 73856093u ^ static_cast<std::uint64_t>(c[1]) * 19349663u ^
               static_cast<std::uint64_t>(c[2]) * 83492791u;
    }

    std::vector<std::array<Vec3, 2>> segments_;
    double cell_;
    std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

} // namespace

std::vector<std::array<int, 2>> sharp_input_edges(const PolygonMesh& input, const FeatureEdgeOptions& options)
{
    check_options(options);
    check_indices(input, "input");
    const auto cosines = edge_normal_cosines(input);
    const double strong = cos_deg(options.angle_deg), weak = cos_deg(options.continue_angle_deg);
    const double straight = -cos_deg(options.continue_turn_deg);

    // Weak edges (above the continuation angle) by vertex; strong ones seed the growth.
    std::unordered_map<int, std::vector<std::uint64_t>> weak_at;
    std::unordered_set<std::uint64_t> sharp;
    std::queue<std::uint64_t> front;
    for (const auto& [key, c] : cosines) {
        if (c < strong) {
            sharp.insert(key);
            front.push(key);
        } else if (c < weak) {
            const auto [a, b] = key_edge(key);
            weak_at[a].push_back(key);
            weak_at[b].push_back(key);
        }
    }
    while (!front.empty()) {
        const auto e = key_edge(front.front());
        front.pop();
        for (int end = 0; end < 2; ++end) {
            const int x = e[end], from = e[1 - end];
            const auto it = weak_at.find(x);
            if (it == weak_at.end())
                continue;
            const Vec3 back = (input.points[from] - input.points[x]).normalized();
            for (const std::uint64_t next : it->second) {
                if (sharp.contains(next))
                    continue;
                const auto n = key_edge(next);
                const int to = n[0] == x ? n[1] : n[0];
                const Vec3 ahead = (input.points[to] - input.points[x]).normalized();
                if (back.dot(ahead) <= straight) {
                    sharp.insert(next);
                    front.push(next);
                }
            }
        }
    }
    std::vector<std::array<int, 2>> edges;
    edges.reserve(sharp.size());
    for (const std::uint64_t key : sharp)
        edges.push_back(key_edge(key));
    std::sort(edges.begin(), edges.end());
    return edges;
}

std::vector<std::array<int, 2>> detect_feature_edges(const PolygonMesh& cage, const PolygonMesh& input,
                                                     const FeatureEdgeOptions& options)
{
    check_options(options);
    check_indices(cage, "cage");
    const std::vector<std::array<int, 2>> sharp = sharp_input_edges(input, options);
    if (sharp.empty())
        return {};

    std::unordered_set<std::uint64_t> unique;
    std::vector<double> lengths;
    for (const auto& face : cage.faces)
        for (std::size_t i = 0; i < face.size(); ++i) {
            const int a = face[i], b = face[(i + 1) % face.size()];
            if (a != b && unique.insert(undirected_edge_key(a, b)).second)
                lengths.push_back((cage.points[a] - cage.points[b]).norm());
        }
    if (lengths.empty())
        return {};
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    const double median = lengths[lengths.size() / 2];
    if (!(median > 0.0))
        return {};

    std::vector<std::array<Vec3, 2>> segments;
    segments.reserve(sharp.size());
    for (const auto& [a, b] : sharp)
        segments.push_back({input.points[a], input.points[b]});
    const SegmentGrid grid(std::move(segments), median);
    const double min_cos = cos_deg(options.parallel_deg);
    const int needed = static_cast<int>(std::ceil(options.min_share * kSamplesPerEdge - 1e-9));

    std::vector<std::array<int, 2>> features;
    for (const std::uint64_t key : unique) {
        const auto [a, b] = key_edge(key);
        const Vec3 &pa = cage.points[a], &pb = cage.points[b];
        const double length = (pb - pa).norm();
        if (!(length > 0.0))
            continue;
        const Vec3 d = (pb - pa) / length;
        const double r = options.tolerance * length;
        int following = 0;
        for (int i = 0; i < kSamplesPerEdge && following + (kSamplesPerEdge - i) >= needed; ++i)
            following += grid.near(pa + (pb - pa) * ((i + 0.5) / kSamplesPerEdge), d, r, min_cos);
        if (following >= needed)
            features.push_back({a, b});
    }
    std::sort(features.begin(), features.end());
    return features;
}

int add_detected_feature_edges(PolygonMesh& cage, const PolygonMesh& input, const FeatureEdgeOptions& options)
{
    const std::vector<std::array<int, 2>> detected = detect_feature_edges(cage, input, options);
    std::vector<std::array<int, 2>> edges = cage.feature_edges;
    for (auto& e : edges)
        if (e[0] > e[1])
            std::swap(e[0], e[1]);
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    const std::size_t before = edges.size();
    for (const auto& e : detected)
        if (!std::binary_search(edges.begin(), edges.begin() + static_cast<std::ptrdiff_t>(before), e))
            edges.push_back(e);
    const int added = static_cast<int>(edges.size() - before);
    std::sort(edges.begin(), edges.end());
    cage.feature_edges = std::move(edges);
    return added;
}

} // namespace remesh
