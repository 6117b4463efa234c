// Uniform Catmull-Clark refinement of a control cage with OpenSubdiv's Far API: positions at level K or exact limit points and normals.
#include "remesh/subdiv/subdiv.h"

#include "remesh/core/errors.h"
#include "subdiv/far_topology.h"
#include "subdiv/primvars.h"

#include <opensubdiv/far/primvarRefiner.h>

#include <Eigen/Dense>

namespace remesh {

namespace {

using namespace subdiv_detail;
using PrimvarRefiner = Far::PrimvarRefinerReal<double>;

constexpr int kMaxLevels = 10;
constexpr const char* kSubdivStage = "subdivision";

void check_options(const SubdivOptions& options, const PolygonMesh& cage)
{
    if (options.levels < 0 || options.levels > kMaxLevels)
        throw InvalidInput("subdivision levels must be in [0, " + std::to_string(kMaxLevels) + "], got " +
                           std::to_string(options.levels));
    if (options.limit && options.levels == 0 && !all_quads(cage))
        throw InvalidInput("limit evaluation at level 0 needs an all-quad cage; refine at least one level");
}

/// The positions of the vertices of the last level, interpolated level by level from the cage.
std::vector<Point3> refined_positions(const Far::TopologyRefiner& refiner, const PolygonMesh& cage)
{
    std::vector<Point3> current(cage.num_vertices());
    for (std::size_t v = 0; v < current.size(); ++v)
        current[v].p = cage.points[v];
    const PrimvarRefiner primvars(refiner);
    for (int level = 1; level <= refiner.GetMaxLevel(); ++level) {
        std::vector<Point3> next(refiner.GetLevel(level).GetNumVertices());
        const Point3* src = current.data();
        Point3* dst = next.data();
        primvars.Interpolate(level, src, dst);
        current.swap(next);
    }
    return current;
}

/// A polygon's area vector (Newell), pointing along its normal with length twice its area.
Vec3 area_vector(const PolygonMesh& mesh, const std::vector<int>& face)
{
    Vec3 n = Vec3::Zero();
    for (std::size_t i = 0; i < face.size(); ++i)
        n += mesh.points[face[i]].cross(mesh.points[face[(i + 1) % face.size()]]);
    return n;
}

/// Moves the last level onto the limit surface and fills unit limit normals. Where the limit tangents
/// are degenerate the normal falls back to the area-weighted average of the incident faces.
void evaluate_limit(const Far::TopologyRefiner& refiner, std::vector<Point3>& points, PolygonMesh& mesh)
{
    const std::size_t n = points.size();
    std::vector<Point3> limit(n), du(n), dv(n);
    const Point3* src = points.data();
    Point3 *pos = limit.data(), *tan1 = du.data(), *tan2 = dv.data();
    PrimvarRefiner(refiner).Limit(src, pos, tan1, tan2);
    points.swap(limit);
    for (std::size_t v = 0; v < n; ++v)
        mesh.points[v] = points[v].p;

    std::vector<Vec3> fallback(n, Vec3::Zero());
    for (const auto& face : mesh.faces) {
        const Vec3 a = area_vector(mesh, face);
        for (int v : face)
            fallback[v] += a;
    }
    mesh.normals.resize(n);
    for (std::size_t v = 0; v < n; ++v) {
        const Vec3 c = du[v].p.cross(dv[v].p);
        const bool degenerate = c.norm() <= 1e-12 * du[v].p.norm() * dv[v].p.norm() || !c.allFinite();
        const Vec3 normal = degenerate ? fallback[v] : c;
        mesh.normals[v] = normal.norm() > 0 ? Vec3(normal.normalized()) : Vec3::Zero();
    }
}

/// The faces of the last level, as vertex index lists.
std::vector<std::vector<int>> last_level_faces(const Far::TopologyRefiner& refiner)
{
    const Far::TopologyLevel& level = refiner.GetLevel(refiner.GetMaxLevel());
    std::vector<std::vector<int>> faces(level.GetNumFaces());
    for (int f = 0; f < level.GetNumFaces(); ++f) {
        const Far::ConstIndexArray verts = level.GetFaceVertices(f);
        faces[f].assign(verts.begin(), verts.end());
    }
    return faces;
}

/// For each face of the last level, the cage face it descends from.
std::vector<int> parent_faces(const Far::TopologyRefiner& refiner)
{
    std::vector<int> parent(refiner.GetLevel(0).GetNumFaces());
    for (std::size_t f = 0; f < parent.size(); ++f)
        parent[f] = static_cast<int>(f);
    for (int l = 0; l < refiner.GetMaxLevel(); ++l) {
        const Far::TopologyLevel& level = refiner.GetLevel(l);
        std::vector<int> child_parent(refiner.GetLevel(l + 1).GetNumFaces(), -1);
        for (int f = 0; f < level.GetNumFaces(); ++f)
            for (int c : level.GetFaceChildFaces(f))
                child_parent[c] = parent[f];
        parent.swap(child_parent);
    }
    return parent;
}

/// The edges of the last level that descend from the creased cage edges, as vertex pairs.
std::vector<std::array<int, 2>> refined_creases(const Far::TopologyRefiner& refiner, const SharpTags& tags)
{
    const Far::TopologyLevel& base = refiner.GetLevel(0);
    std::vector<int> edges;
    for (const auto& [a, b] : tags.creases)
        edges.push_back(base.FindEdge(a, b));
    for (int l = 0; l < refiner.GetMaxLevel(); ++l) {
        std::vector<int> children;
        for (int e : edges)
            for (int c : refiner.GetLevel(l).GetEdgeChildEdges(e))
                children.push_back(c);
        edges.swap(children);
    }
    const Far::TopologyLevel& last = refiner.GetLevel(refiner.GetMaxLevel());
    std::vector<std::array<int, 2>> pairs;
    for (int e : edges) {
        const Far::ConstIndexArray v = last.GetEdgeVertices(e);
        pairs.push_back({v[0], v[1]});
    }
    return pairs;
}

} // namespace

SubdivResult subdivide(const PolygonMesh& cage, const SubdivOptions& options)
{
    check_options(options, cage);
    validate_cage(cage);
    report_progress(options.progress, kSubdivStage, 0.0);

    SubdivResult result;
    const SharpTags tags = sharp_tags(cage, options.sharp);
    result.crease_edges = static_cast<int>(tags.creases.size());
    result.corner_vertices = static_cast<int>(tags.corners.size());
    PolygonMesh& mesh = result.mesh;
    {
        FarDiagnostics diagnostics;
        const auto refiner = build_refiner(cage, tags, options.sharp, options.levels, diagnostics);
        std::vector<Point3> points = refined_positions(*refiner, cage);
        mesh.faces = last_level_faces(*refiner);
        mesh.points.resize(points.size());
        for (std::size_t v = 0; v < points.size(); ++v)
            mesh.points[v] = points[v].p;
        if (options.limit)
            evaluate_limit(*refiner, points, mesh);
        result.parent_face = parent_faces(*refiner);
        mesh.feature_edges = refined_creases(*refiner, tags);
        diagnostics.throw_if_error("to refine the cage");
        result.warnings = diagnostics.warnings();
    }
    if (cage.face_region.size() == cage.num_faces()) {
        mesh.face_region.resize(mesh.num_faces());
        for (std::size_t f = 0; f < mesh.num_faces(); ++f)
            mesh.face_region[f] = cage.face_region[result.parent_face[f]];
    }
    report_progress(options.progress, kSubdivStage, 1.0);
    return result;
}

} // namespace remesh
