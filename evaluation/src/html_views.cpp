// The HTML report's views: the eye directions that show the most surface, region boundary lines and corner angles.
#include "html_views.h"

#include "remesh/core/math.h"
#include "remesh/evaluation/raster.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace remesh::eval::detail {

/// The surface area of the mesh seen from a view direction: a small face-index picture, each visible pixel
/// counting for the area it covers on its face (1 / (scale^2 |cos|), grazing faces capped).
double visible_area(const PolygonMesh& mesh, const std::vector<Vec3>& points, const Vec3& direction)
{
    const View view = fit_view(points, direction, Vec3::UnitY(), 96, 72);
    Rasterizer raster(view.width, view.height, Vec3::Constant(-1.0));
    std::vector<double> weight(mesh.faces.size(), 0.0);
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        const std::vector<int>& face = mesh.faces[f];
        Vec3 normal = Vec3::Zero();
        for (std::size_t k = 0; k < face.size(); ++k)
            normal += mesh.points[face[k]].cross(mesh.points[face[(k + 1) % face.size()]]);
        const double cos = normal.norm() > 0.0 ? std::abs(normal.normalized().dot(view.forward)) : 0.0;
        weight[f] = 1.0 / (view.scale * view.scale * std::max(cos, 0.2));
        const Vec3 id(static_cast<double>(f), 0.0, 0.0); // the face index as the "color"
        for (std::size_t k = 1; k + 1 < face.size(); ++k)
            raster.fill_triangle(view.project(mesh.points[face[0]]), view.project(mesh.points[face[k]]),
                                 view.project(mesh.points[face[k + 1]]), id);
    }
    double area = 0.0;
    for (int y = 0; y < view.height; ++y)
        for (int x = 0; x < view.width; ++x)
            if (const double id = raster.color(x, y).x(); id >= 0.0)
                area += weight[static_cast<std::size_t>(id)];
    return area;
}

/// The eye directions of the three pictures (y up): among 26 directions around the mesh (axes, edge and corner
/// diagonals of a cube, slightly turned so no face is seen edge-on), the one that shows the most surface, then
/// the ones that show the most while at least 70 degrees from those already taken.
std::vector<Vec3> eye_directions(const PolygonMesh& mesh, const std::vector<Vec3>& points)
{
    std::vector<std::pair<double, Vec3>> candidates;
    const Eigen::Matrix3d turn = (Eigen::AngleAxisd(0.21, Vec3::UnitY()) * Eigen::AngleAxisd(0.13, Vec3::UnitX()))
                                     .toRotationMatrix();
    for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b)
            for (int c = -1; c <= 1; ++c) {
                const Vec3 eye = turn * Vec3(a, b, c);
                if ((a || c) && eye.norm() > 0.0) // not straight down or up: y is the picture's up
                    candidates.emplace_back(visible_area(mesh, points, -eye), eye.normalized());
            }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const auto& x, const auto& y) { return x.first > y.first; });
    std::vector<Vec3> eyes;
    for (const auto& [area, eye] : candidates) {
        bool apart = true;
        for (const Vec3& e : eyes)
            apart = apart && e.dot(eye) < std::cos(70.0 * kPi / 180.0);
        if (apart)
            eyes.push_back(eye);
        if (eyes.size() == 3)
            break;
    }
    return eyes;
}

/// Edges where the label changes, plus boundary edges (vertex pairs, each once).
std::vector<std::array<int, 2>> label_boundaries(const PolygonMesh& mesh, const std::vector<int>& labels)
{
    std::vector<std::tuple<int, int, int>> half; // (min, max, label)
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        const std::vector<int>& face = mesh.faces[f];
        for (std::size_t k = 0; k < face.size(); ++k) {
            const int a = face[k], b = face[(k + 1) % face.size()];
            half.emplace_back(std::min(a, b), std::max(a, b), labels.empty() ? 0 : labels[f]);
        }
    }
    std::sort(half.begin(), half.end());
    std::vector<std::array<int, 2>> out;
    for (std::size_t i = 0; i < half.size();) {
        std::size_t j = i;
        bool differ = false;
        while (j < half.size() && std::get<0>(half[j]) == std::get<0>(half[i]) &&
               std::get<1>(half[j]) == std::get<1>(half[i])) {
            differ = differ || std::get<2>(half[j]) != std::get<2>(half[i]);
            ++j;
        }
        if (differ || j - i == 1)
            out.push_back({std::get<0>(half[i]), std::get<1>(half[i])});
        i = j;
    }
    return out;
}

/// Corner angles (degrees) of every face, grouped by face size: triangles, quads, pentagons, others.
std::array<std::vector<double>, 4> corner_angles(const PolygonMesh& mesh)
{
    std::array<std::vector<double>, 4> out;
    for (const std::vector<int>& face : mesh.faces) {
        const std::size_t n = face.size();
        const std::size_t group = n == 3 ? 0 : n == 4 ? 1 : n == 5 ? 2 : 3;
        for (std::size_t k = 0; k < n; ++k) {
            const Vec3& p = mesh.points[face[k]];
            const Vec3 u = mesh.points[face[(k + n - 1) % n]] - p, w = mesh.points[face[(k + 1) % n]] - p;
            out[group].push_back(std::atan2(u.cross(w).norm(), u.dot(w)) * 180.0 / kPi);
        }
    }
    return out;
}

std::vector<Vec3> referenced_points(const PolygonMesh& mesh)
{
    std::vector<char> used(mesh.points.size(), 0);
    for (const std::vector<int>& face : mesh.faces)
        for (int v : face)
            used[v] = 1;
    std::vector<Vec3> out;
    for (std::size_t i = 0; i < mesh.points.size(); ++i)
        if (used[i])
            out.push_back(mesh.points[i]);
    return out;
}

} // namespace remesh::eval::detail
