// What keeps a fitted cage free of folds (beyond the paper): quads' scaled Jacobians, the shape term that holds a quad's shape, the step that stops short of a fold.
#include "subdiv/fold_guard.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace remesh::subdiv_detail {

namespace {

constexpr int kMaxHalvings = 30;

Vec3 point_of(const CagePoints& p, int v) { return p.row(v).transpose(); }

/// The unit normal a face's corners are signed by: for a quad the cross product of its principal axes
/// (p1 - p0) + (p2 - p3) and (p2 - p1) + (p3 - p0), as VERDICT takes it; else Newell's normal. Zero when it vanishes.
Vec3 center_normal(const CagePoints& p, const std::vector<int>& face)
{
    Vec3 n = Vec3::Zero();
    if (face.size() == 4) {
        const Vec3 p0 = point_of(p, face[0]), p1 = point_of(p, face[1]), p2 = point_of(p, face[2]),
                   p3 = point_of(p, face[3]);
        n = ((p1 - p0) + (p2 - p3)).cross((p2 - p1) + (p3 - p0));
    } else {
        for (std::size_t k = 0; k < face.size(); ++k)
            n += point_of(p, face[k]).cross(point_of(p, face[(k + 1) % face.size()]));
    }
    const double l = n.norm();
    return l > 0.0 ? Vec3(n / l) : Vec3::Zero();
}

bool within(const CagePoints& p, const std::vector<int>& face, const FaceLimits& limits, std::size_t f)
{
    if (face_scaled_jacobian(p, face) < limits.floor[f])
        return false;
    return limits.normal[f].squaredNorm() == 0.0 || center_normal(p, face).dot(limits.normal[f]) > 0.0;
}

} // namespace

double face_scaled_jacobian(const CagePoints& p, const std::vector<int>& face)
{
    const std::size_t n = face.size();
    const Vec3 normal = center_normal(p, face);
    double sj = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < n; ++k) {
        const Vec3 before = point_of(p, face[k]) - point_of(p, face[(k + n - 1) % n]);
        const Vec3 after = point_of(p, face[(k + 1) % n]) - point_of(p, face[k]);
        const double lengths = before.norm() * after.norm();
        if (!(lengths > 0.0))
            return 0.0;
        sj = std::min(sj, normal.dot(before.cross(after)) / lengths);
    }
    return sj;
}

FaceLimits face_limits(const CagePoints& p, const std::vector<std::vector<int>>& faces, double min_scaled_jacobian)
{
    FaceLimits limits;
    limits.floor.assign(faces.size(), -std::numeric_limits<double>::infinity());
    limits.normal.assign(faces.size(), Vec3::Zero());
    for (std::size_t f = 0; f < faces.size(); ++f) {
        if (faces[f].size() != 4)
            continue;
        const double s = face_scaled_jacobian(p, faces[f]);
        limits.floor[f] = std::min(min_scaled_jacobian, s - std::abs(s) / 2.0);
        limits.normal[f] = center_normal(p, faces[f]);
    }
    return limits;
}

std::vector<int> faces_beyond(const CagePoints& p, const std::vector<std::vector<int>>& faces, const FaceLimits& limits)
{
    std::vector<int> beyond;
    for (std::size_t f = 0; f < faces.size(); ++f)
        if (!within(p, faces[f], limits, f))
            beyond.push_back(static_cast<int>(f));
    return beyond;
}

Eigen::SparseMatrix<double> shape_matrix(const std::vector<std::vector<int>>& faces, const std::vector<double>& weights,
                                         int num_vertices)
{
    std::vector<Eigen::Triplet<double>> entries;
    for (std::size_t f = 0; f < faces.size(); ++f) {
        if (faces[f].size() != 4)
            continue;
        for (int a : faces[f])
            for (int b : faces[f])
                entries.emplace_back(a, b, weights[f] * ((a == b ? 1.0 : 0.0) - 0.25));
    }
    Eigen::SparseMatrix<double> s(num_vertices, num_vertices);
    s.setFromTriplets(entries.begin(), entries.end());
    return s;
}

CagePoints step_without_folds(const CagePoints& from, const CagePoints& to, const std::vector<std::vector<int>>& faces,
                              const FaceLimits& limits, int& held_back)
{
    CagePoints p = to;
    std::vector<double> share(static_cast<std::size_t>(to.rows()), 1.0); // of the way from `from` to `to`
    std::vector<int> halvings(share.size(), 0);
    std::vector<char> moved(share.size(), 0);
    for (auto beyond = faces_beyond(p, faces, limits); !beyond.empty(); beyond = faces_beyond(p, faces, limits)) {
        std::fill(moved.begin(), moved.end(), 0);
        for (int f : beyond)
            for (int v : faces[f]) {
                if (share[v] == 0.0 || moved[v])
                    continue;
                moved[v] = 1;
                share[v] = ++halvings[v] > kMaxHalvings ? 0.0 : share[v] / 2.0;
                p.row(v) = from.row(v) + share[v] * (to.row(v) - from.row(v));
            }
    }
    held_back = static_cast<int>(std::count_if(share.begin(), share.end(), [](double s) { return s < 1.0; }));
    return p;
}

} // namespace remesh::subdiv_detail
