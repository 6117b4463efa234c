// Laplacian relaxation of a region's planar mesh in its parameter domain, never flipping a face (paper Section 7).
#include "remesh/core/errors.h"
#include "remesh/meshing/relax.h"
#include "remesh/core/math.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace remesh {
namespace {


/// Whether the closed segments [a, b] and [c, d] share a point.
bool segments_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d)
{
    const double o1 = cross2(b - a, c - a), o2 = cross2(b - a, d - a);
    const double o3 = cross2(d - c, a - c), o4 = cross2(d - c, b - c);
    if (((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0)) && o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0)
        return true;
    const auto on = [](const Vec2& p, const Vec2& q, const Vec2& r, double o) {
        return o == 0 && std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
               std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
    };
    return on(a, b, c, o1) || on(a, b, d, o2) || on(c, d, a, o3) || on(c, d, b, o4);
}

class Relaxer {
public:
    explicit Relaxer(RegionMesh2D& mesh) : mesh_(mesh)
    {
        const int n = int(mesh.points.size());
        neighbours_.resize(n);
        incident_.resize(n);
        double total = 0.0;
        int edges = 0;
        for (int f = 0; f < int(mesh.faces.size()); ++f) {
            const auto& face = mesh.faces[f];
            for (std::size_t k = 0; k < face.size(); ++k) {
                const int a = face[k], b = face[(k + 1) % face.size()];
                if (a < 0 || a >= n || b < 0 || b >= n)
                    throw InvalidInput("relax: face " + std::to_string(f) + " has a vertex index out of range");
                incident_[a].push_back(f);
                if (add_neighbour(a, b) && add_neighbour(b, a)) {
                    total += (mesh.points[a].uv - mesh.points[b].uv).norm();
                    ++edges;
                }
            }
        }
        for (auto& faces : incident_) {
            std::sort(faces.begin(), faces.end());
            faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
        }
        mean_edge_ = edges > 0 ? total / edges : 0.0;
    }

    RelaxResult run(const RelaxOptions& options)
    {
        RelaxResult result;
        if (mean_edge_ <= 0)
            return result;
        for (int it = 0; it < options.max_iterations; ++it) {
            ++result.iterations;
            double largest = 0.0;
            for (int v = 0; v < int(mesh_.points.size()); ++v)
                if (mesh_.points[v].loop == -1 && !neighbours_[v].empty())
                    largest = std::max(largest, move_vertex(v, options.step, result));
            if (largest < options.tolerance * mean_edge_)
                break;
        }
        return result;
    }

private:
    bool add_neighbour(int a, int b)
    {
        auto& list = neighbours_[a];
        if (std::find(list.begin(), list.end(), b) != list.end())
            return false;
        list.push_back(b);
        return true;
    }

    /// Moves v part of the way to its neighbours' centroid, halving the move until no incident face
    /// degrades; returns the distance moved.
    double move_vertex(int v, double step, RelaxResult& result)
    {
        Vec2 centroid = Vec2::Zero();
        for (int w : neighbours_[v])
            centroid += mesh_.points[w].uv;
        centroid /= double(neighbours_[v].size());
        const Vec2 old = mesh_.points[v].uv;
        const Vec2 delta = step * (centroid - old);
        if (delta.norm() == 0)
            return 0.0;
        std::vector<char> valid_before;
        for (int f : incident_[v])
            valid_before.push_back(face_valid(f));
        for (int attempt = 0; attempt < 5; ++attempt) {
            mesh_.points[v].uv = old + std::ldexp(1.0, -attempt) * delta;
            if (incident_faces_ok(v, valid_before))
                return (mesh_.points[v].uv - old).norm();
        }
        mesh_.points[v].uv = old;
        ++result.moves_rejected;
        return 0.0;
    }

    bool incident_faces_ok(int v, const std::vector<char>& valid_before) const
    {
        for (std::size_t k = 0; k < incident_[v].size(); ++k)
            if (valid_before[k] && !face_valid(incident_[v][k]))
                return false;
        return true;
    }

    /// Positive signed area, no two non-adjacent edges meeting, and a quad convex.
    bool face_valid(int f) const
    {
        const auto& face = mesh_.faces[f];
        const int n = int(face.size());
        const auto p = [&](int k) -> const Vec2& { return mesh_.points[face[(k % n + n) % n]].uv; };
        double area = 0.0;
        for (int k = 0; k < n; ++k)
            area += cross2(p(k), p(k + 1));
        if (!(area > 0))
            return false;
        if (n == 4) // a quad must stay convex: a reflex corner is an inverted element for FEM (scaled Jacobian <= 0)
            for (int k = 0; k < 4; ++k)
                if (!(cross2(p(k + 1) - p(k), p(k + 2) - p(k + 1)) > 0))
                    return false;
        for (int i = 0; i < n; ++i)
            for (int j = i + 2; j < n; ++j)
                if (!(i == 0 && j == n - 1) && segments_meet(p(i), p(i + 1), p(j), p(j + 1)))
                    return false;
        return true;
    }

    RegionMesh2D& mesh_;
    std::vector<std::vector<int>> neighbours_;
    std::vector<std::vector<int>> incident_;
    double mean_edge_ = 0.0;
};

} // namespace

RelaxResult relax(RegionMesh2D& mesh, const RelaxOptions& options)
{
    if (!(options.step > 0 && options.step <= 1) || options.max_iterations < 0 || !(options.tolerance >= 0))
        throw InvalidInput("relax: need 0 < step <= 1, max_iterations >= 0, tolerance >= 0");
    for (const MeshPoint2D& p : mesh.points)
        if (!p.uv.allFinite())
            throw InvalidInput("relax: non-finite parameter position");
    Relaxer relaxer(mesh);
    return relaxer.run(options);
}

} // namespace remesh
