// Regions of a remeshed surface farther than a tolerance from the input or the input from them (beyond the paper: the distance bound that refines the segmentation of Section 3).
#include "remesh/compose/far_regions.h"

#include "remesh/core/errors.h"
#include "remesh/core/math.h"
#include "remesh/meshing/near_surface.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace remesh {

namespace {

Vec3 centroid(const PolygonMesh& mesh, const std::vector<int>& face)
{
    Vec3 c = Vec3::Zero();
    for (int v : face)
        c += mesh.points[v];
    return c / static_cast<double>(face.size());
}

/// The fan of every face from its first corner (how the evaluation and most viewers triangulate a polygon).
std::vector<std::array<Vec3, 3>> corner_fans(const PolygonMesh& mesh)
{
    std::vector<std::array<Vec3, 3>> triangles;
    for (const auto& face : mesh.faces)
        for (std::size_t i = 1; i + 1 < face.size(); ++i)
            triangles.push_back({mesh.points[face[0]], mesh.points[face[i]], mesh.points[face[i + 1]]});
    return triangles;
}

/// Whether a grid of points on the triangle a b c lies near `surface`: n + 1 points along each edge, n chosen so that
/// every point of the triangle lies within a quarter of the radius of one of them (the distance to the surface then
/// exceeds the radius by at most that between them), at most 16.
bool triangle_near(const Vec3& a, const Vec3& b, const Vec3& c, const NearSurface& surface)
{
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::clamp(static_cast<int>(std::ceil(4.0 * longest / surface.radius())), 1, 16);
    for (int u = 0; u <= n; ++u)
        for (int w = 0; u + w <= n; ++w)
            if (!surface.within((u * a + w * b + (n - u - w) * c) / static_cast<double>(n)))
                return false;
    return true;
}

/// Whether every triangulation of `face` that a reader may choose lies near `surface`: the fan from its centroid
/// (a bilinear quad's centre), the fan from its first corner and, for a quad, the split along its other diagonal.
bool face_near(const PolygonMesh& mesh, const std::vector<int>& face, const NearSurface& surface)
{
    const std::size_t n = face.size();
    if (n < 3)
        return true;
    const auto p = [&](std::size_t i) -> const Vec3& { return mesh.points[face[i % n]]; };
    const Vec3 c = centroid(mesh, face);
    for (std::size_t i = 0; i < n; ++i)
        if (!triangle_near(c, p(i), p(i + 1), surface))
            return false;
    for (std::size_t i = 1; i + 1 < n; ++i)
        if (!triangle_near(p(0), p(i), p(i + 1), surface))
            return false;
    return n != 4 || (triangle_near(p(1), p(2), p(3), surface) && triangle_near(p(1), p(3), p(0), surface));
}

} // namespace

std::vector<int> regions_far_from_input(const TriMesh& input, const std::vector<int>& input_region, const PolygonMesh& mesh,
                                        double tolerance)
{
    return far_from_input(input, input_region, mesh, tolerance).regions;
}

FarFromInput far_from_input(const TriMesh& input, const std::vector<int>& input_region, const PolygonMesh& mesh,
                            double tolerance)
{
    if (!(tolerance > 0.0) || !std::isfinite(tolerance))
        throw InvalidInput("regions_far_from_input: the tolerance must be positive and finite");
    if (input_region.size() != input.n_faces())
        throw InvalidInput("regions_far_from_input: one region label per input face is needed");
    std::vector<char> far_face(mesh.faces.size(), 0), far_input(input.n_faces(), 0);
    {
        const NearSurface near_input(input, tolerance);
        tbb::parallel_for(std::size_t{0}, mesh.faces.size(), [&](std::size_t f) {
            far_face[f] = !face_near(mesh, mesh.faces[f], near_input);
        });
    }
    {
        const NearSurface near_output(corner_fans(mesh), tolerance);
        std::vector<char> far_vertex(input.n_vertices(), 0);
        tbb::parallel_for(std::size_t{0}, static_cast<std::size_t>(input.n_vertices()), [&](std::size_t v) {
            far_vertex[v] = !near_output.within(to_eigen(input.point(TriMesh::VertexHandle(static_cast<int>(v)))));
        });
        for (auto f : input.faces())
            for (auto v : input.fv_range(f))
                if (far_vertex[v.idx()])
                    far_input[f.idx()] = 1;
    }
    FarFromInput far;
    for (std::size_t f = 0; f < far_face.size(); ++f)
        if (far_face[f]) {
            ++far.faces;
            if (f < mesh.face_region.size())
                far.regions.push_back(mesh.face_region[f]);
        }
    for (std::size_t f = 0; f < far_input.size(); ++f)
        if (far_input[f]) {
            ++far.input_faces;
            far.regions.push_back(input_region[f]);
        }
    std::sort(far.regions.begin(), far.regions.end());
    far.regions.erase(std::unique(far.regions.begin(), far.regions.end()), far.regions.end());
    return far;
}

} // namespace remesh
