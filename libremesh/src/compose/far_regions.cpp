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

/// Whether the triangle a b c lies within the radius of `surface`, to within a quarter of it. The distance to a
/// surface changes no faster than the point moves, so a triangle whose centroid lies within the radius less the
/// distance to its farthest corner is near as a whole; one that is not is split into four at its edge midpoints,
/// down to triangles whose corners lie within a quarter of the radius of their centroid, which are near if their
/// centroid and corners are.
bool triangle_near(const Vec3& a, const Vec3& b, const Vec3& c, const NearSurface& surface)
{
    const double radius = surface.radius();
    const Vec3 centre = (a + b + c) / 3.0;
    const double reach = std::sqrt(std::max({(a - centre).squaredNorm(), (b - centre).squaredNorm(), (c - centre).squaredNorm()}));
    if (reach < radius && surface.within(centre, radius - reach))
        return true;
    if (reach <= 0.25 * radius)
        return surface.within(centre) && surface.within(a) && surface.within(b) && surface.within(c);
    const Vec3 ab = 0.5 * (a + b), bc = 0.5 * (b + c), ca = 0.5 * (c + a);
    return triangle_near(a, ab, ca, surface) && triangle_near(ab, b, bc, surface) && triangle_near(ca, bc, c, surface) &&
           triangle_near(ab, bc, ca, surface);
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

FarFromInput far_from_input(const TriMesh& input, const std::vector<int>& input_region, const PolygonMesh& mesh,
                            double tolerance)
{
    if (!(tolerance > 0.0) || !std::isfinite(tolerance))
        throw InvalidInput("far_from_input: the tolerance must be positive and finite");
    if (input_region.size() != input.n_faces())
        throw InvalidInput("far_from_input: one region label per input face is needed");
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
