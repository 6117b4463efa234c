// Feature preservation: sharp edges of the reference (dihedral angle test) and their coverage by the result's edges.
#include "remesh/evaluation/features.h"

#include "remesh/core/errors.h"
#include "remesh/evaluation/topology.h"
#include "remesh/evaluation/projector.h"
#include "remesh/core/math.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>
#include <unordered_set>

namespace remesh::eval {

namespace {

/// At most this many points are tested along one edge (endpoints included).
constexpr int kMaxEdgeSamples = 200;

/// Unit Newell normal of a polygon, zero when degenerate.
Vec3 face_normal(const PolygonMesh& mesh, const std::vector<int>& f) { return unit_newell_normal(mesh.points, f); }

/// The unique edges of a mesh as segments.
std::vector<std::array<Vec3, 2>> edge_segments(const PolygonMesh& mesh)
{
    std::unordered_set<std::uint64_t> seen;
    std::vector<std::array<Vec3, 2>> segments;
    for (const auto& f : mesh.faces)
        for (std::size_t i = 0; i < f.size(); ++i) {
            const int a = f[i], b = f[(i + 1) % f.size()];
            if (a != b && seen.insert(undirected_edge_key(a, b)).second)
                segments.push_back({mesh.points[a], mesh.points[b]});
        }
    return segments;
}

bool edge_covered(const SegmentSet& result_edges, const Vec3& a, const Vec3& b, double tolerance)
{
    const double length = (b - a).norm();
    const int steps = std::clamp(static_cast<int>(std::ceil(length / tolerance)), 2, kMaxEdgeSamples - 1);
    for (int i = 0; i <= steps; ++i)
        if (!result_edges.within(a + (b - a) * (static_cast<double>(i) / steps), tolerance))
            return false;
    return true;
}

} // namespace

std::vector<std::array<int, 2>> sharp_edges(const PolygonMesh& mesh, double angle_deg)
{
    check_polygon_mesh(mesh, "features:");
    struct EdgeFaces {
        int first = -1, second = -1, count = 0;
    };
    std::unordered_map<std::uint64_t, EdgeFaces> edge_faces;
    edge_faces.reserve(2 * mesh.faces.size());
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        const auto& face = mesh.faces[f];
        for (std::size_t i = 0; i < face.size(); ++i) {
            const int a = face[i], b = face[(i + 1) % face.size()];
            if (a == b)
                continue;
            EdgeFaces& e = edge_faces[undirected_edge_key(a, b)];
            (e.count == 0 ? e.first : e.second) = static_cast<int>(f);
            e.count++;
        }
    }
    std::vector<Vec3> normals(mesh.faces.size());
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
        normals[f] = face_normal(mesh, mesh.faces[f]);
    const double cos_limit = std::cos(angle_deg * std::numbers::pi / 180.0);
    std::vector<std::array<int, 2>> sharp;
    for (const auto& [key, e] : edge_faces) {
        if (e.count != 2)
            continue;
        const Vec3 &n0 = normals[e.first], &n1 = normals[e.second];
        if (n0.squaredNorm() > 0.0 && n1.squaredNorm() > 0.0 && n0.dot(n1) < cos_limit)
            sharp.push_back({static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffu)});
    }
    std::sort(sharp.begin(), sharp.end());
    return sharp;
}

FeatureStats measure_features(const PolygonMesh& result, const PolygonMesh& reference, const FeatureOptions& options)
{
    check_polygon_mesh(result, "features: result");
    if (!(options.angle_deg >= 0.0 && options.angle_deg < 180.0))
        throw InvalidInput("features: the angle must be in [0, 180) degrees");
    if (!(options.tolerance > 0.0))
        throw InvalidInput("features: the tolerance must be positive");
    FeatureStats s;
    s.tolerance = options.tolerance * referenced_diagonal(reference);
    const std::vector<std::array<int, 2>> sharp = sharp_edges(reference, options.angle_deg);
    if (sharp.empty())
        return s;
    if (!(s.tolerance > 0.0))
        throw InvalidInput("features: the reference has a zero bounding-box diagonal");
    const SegmentSet result_edges(edge_segments(result));
    for (const auto& [a, b] : sharp) {
        const Vec3 &pa = reference.points[a], &pb = reference.points[b];
        const double length = (pb - pa).norm();
        s.sharp_edges++;
        s.sharp_length += length;
        if (edge_covered(result_edges, pa, pb, s.tolerance)) {
            s.covered_edges++;
            s.covered_length += length;
        }
    }
    return s;
}

} // namespace remesh::eval
