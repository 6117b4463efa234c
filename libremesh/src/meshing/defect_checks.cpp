// The acceptance tests of the defect reducer: corner angles, folds, bends, distance to the surface and valences of the faces a move makes (beyond the paper, Section 7).
#include "meshing/defect_reducer.h"

#include "remesh/core/element_energy.h"
#include "remesh/core/errors.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

namespace remesh::defect_detail {

double DefectReducer::deviation(const std::vector<int>& face) const
{
    std::vector<Vec3> corners;
    corners.reserve(face.size());
    for (int v : face)
        corners.push_back(mesh_.points[v]);
    const std::vector<Vec2> flat = project_to_plane(std::span<const Vec3>(corners));
    if (!(signed_area(std::span<const Vec2>(flat)) > 0.0))
        return kInf;
    const std::vector<double> angles = interior_angles(std::span<const Vec2>(flat));
    const double n = static_cast<double>(face.size());
    const double regular = std::numbers::pi * (n - 2.0) / n;
    const double largest = (face.size() > 4 ? options_.max_t_joint_angle_deg : options_.max_angle_deg) * kRadPerDeg;
    double turning = 0.0, worst = 0.0;
    for (double g : angles) {
        if (!(g >= options_.min_angle_deg * kRadPerDeg && g <= largest))
            return kInf;
        turning += std::numbers::pi - g;
        worst = std::max(worst, std::abs(g - regular));
    }
    if (std::abs(turning - 2.0 * std::numbers::pi) > 1e-6) // winds more than once: not simple
        return kInf;
    // In 3D every corner turns the same way about the face's normal (the bimedians' cross product for a quad, as
    // split_folded_quads measures it): a face flat in its plane can still be folded across a diagonal.
    const std::size_t m = corners.size();
    const Vec3 axis = m == 4 ? ((corners[1] - corners[0]) + (corners[2] - corners[3]))
                                     .cross((corners[2] - corners[1]) + (corners[3] - corners[0]))
                               : normal(face);
    if (!(axis.norm() > 0.0))
        return kInf;
    const double least_sine =
        m > 4 ? std::sin((180.0 - options_.max_t_joint_angle_deg) * kRadPerDeg) : std::sin(options_.min_angle_deg * kRadPerDeg);
    for (std::size_t k = 0; k < m; ++k) {
        const Vec3 in = corners[(k + m - 1) % m] - corners[k], out = corners[(k + 1) % m] - corners[k];
        const double l = in.norm() * out.norm() * axis.norm();
        if (!(l > 0.0) || out.cross(in).dot(axis) / l < least_sine)
            return kInf;
    }
    return worst;
}

bool DefectReducer::stays_close(const std::vector<std::vector<int>>& made) const
{
    if (!options_.surface && !(options_.max_surface_distance < kInf))
        return true;
    for (const auto& face : made) {
        // No point moves and the old mesh stays: the verdict on a polygon holds for the whole reduction.
        std::vector<int> key(face);
        std::rotate(key.begin(), std::min_element(key.begin(), key.end()), key.end());
        const auto [it, inserted] = reference_->verdicts.try_emplace(std::move(key), false);
        if (inserted)
            it->second = face_stays_close(face);
        if (!it->second)
            return false;
    }
    return true;
}

bool DefectReducer::face_near_surface(const std::vector<int>& face) const
{
    Vec3 c = Vec3::Zero();
    for (int v : face)
        c += mesh_.points[v];
    c /= static_cast<double>(face.size());
    const NearSurface& surface = *options_.surface;
    const std::optional<Vec3> under = surface.normal_within(c);
    if (!under || !(normal(face).dot(*under) > 0.0))
        return false;
    for (std::size_t i = 0; i < face.size(); ++i) {
        const Vec3& p = mesh_.points[face[i]];
        if (!surface.within(0.5 * (c + p)))
            return false;
        for (std::size_t j = i + 1; j < face.size(); ++j) // its edges and diagonals: any triangulation
            if (!surface.within(0.5 * (p + mesh_.points[face[j]])))
                return false;
    }
    return true;
}

bool DefectReducer::face_stays_close(const std::vector<int>& face) const
{
    if (options_.surface)
        return face_near_surface(face);
    const double tolerance = options_.max_surface_distance;
    const Reference& reference = *reference_;
    std::vector<int> near_faces;
    for (int v : face)
        for (int f : reference.vertex_faces[v])
            for (int u : reference.faces[f])
                near_faces.insert(near_faces.end(), reference.vertex_faces[u].begin(), reference.vertex_faces[u].end());
    std::sort(near_faces.begin(), near_faces.end());
    near_faces.erase(std::unique(near_faces.begin(), near_faces.end()), near_faces.end());
    Vec3 c = Vec3::Zero();
    for (int v : face)
        c += mesh_.points[v];
    c /= static_cast<double>(face.size());
    const auto near = [&](const Vec3& p) {
        for (int f : near_faces) {
            const auto& old = reference.faces[f];
            for (std::size_t i = 0; i < old.size(); ++i)
                if (point_triangle_distance(p, reference.centroids[f], mesh_.points[old[i]], mesh_.points[old[(i + 1) % old.size()]]) <= tolerance)
                    return true;
        }
        return false;
    };
    // The centroid near the old surface, on an old face that the new one does not turn against.
    double closest = kInf;
    int under = -1;
    for (int f : near_faces) {
        const auto& old = reference.faces[f];
        for (std::size_t i = 0; i < old.size(); ++i) {
            const double d = point_triangle_distance(c, reference.centroids[f], mesh_.points[old[i]], mesh_.points[old[(i + 1) % old.size()]]);
            if (d < closest) {
                closest = d;
                under = f;
            }
        }
    }
    if (!(closest <= tolerance) || !(normal(face).dot(normal(reference.faces[under])) > 0.0))
        return false;
    for (std::size_t i = 0; i < face.size(); ++i) {
        const Vec3& p = mesh_.points[face[i]];
        if (!near(0.5 * (c + p)))
            return false;
        for (std::size_t j = i + 1; j < face.size(); ++j) // its edges and diagonals: any triangulation
            if (!near(0.5 * (p + mesh_.points[face[j]])))
                return false;
    }
    return true;
}

bool DefectReducer::valence_change(std::initializer_list<std::pair<int, int>> changes, int& excess, int& delta) const
{
    std::array<std::pair<int, int>, 4> net{};
    int n = 0;
    for (const auto& [v, d] : changes) {
        int k = 0;
        while (k < n && net[k].first != v)
            ++k;
        if (k == n)
            net[n++] = {v, 0};
        net[k].second += d;
    }
    for (int k = 0; k < n; ++k) {
        const auto [v, d] = net[k];
        const int before = valence_[v], after = before + d;
        if (d == 0)
            continue;
        if (on_boundary_[v])
            return false; // its regular valence is not 4: left as it is
        if (after < 3 || (d > 0 && after > options_.max_valence))
            return false;
        excess += vertex_excess(after) - vertex_excess(before);
        delta += irregular(after) - irregular(before);
    }
    return true;
}

} // namespace remesh::defect_detail
