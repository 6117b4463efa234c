// Synthetic test meshes (cube, planar grid, cylinder, sphere) and paths of the project's data/ meshes (REMESH_DATA_DIR), for all test suites.
#pragma once

#include "remesh/core/mesh.h"

#include <cmath>
#include <numbers>
#include <string>

namespace remesh::test {

inline std::string data_path(const std::string& name) { return std::string(REMESH_DATA_DIR) + "/" + name; }
inline std::string sample_path(const std::string& name) { return std::string(REMESH_SAMPLES_DIR) + "/" + name; }

/// A planar nx x ny grid of squares in z = 0 over [0, w] x [0, h], each square split into two triangles
/// (alternating diagonals), counter-clockwise seen from +z.
inline PolygonMesh make_grid(int nx, int ny, double w = 1.0, double h = 1.0, bool quads = false)
{
    PolygonMesh m;
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i)
            m.points.emplace_back(w * i / nx, h * j / ny, 0.0);
    auto id = [&](int i, int j) { return j * (nx + 1) + i; };
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
            if (quads)
                m.faces.push_back({a, b, c, d});
            else if ((i + j) % 2 == 0) {
                m.faces.push_back({a, b, c});
                m.faces.push_back({a, c, d});
            } else {
                m.faces.push_back({a, b, d});
                m.faces.push_back({b, c, d});
            }
        }
    return m;
}

/// The surface of the cube [0, s]^3 with every face an n x n grid (triangles, or quads), outward oriented.
inline PolygonMesh make_cube(int n, double s = 1.0, bool quads = false)
{
    PolygonMesh m;
    // Each face: origin o and two edge directions u, v with u x v pointing outward.
    const Vec3 o[6] = {{0, 0, 0}, {0, 0, s}, {0, 0, 0}, {0, s, 0}, {0, 0, 0}, {s, 0, 0}};
    const Vec3 u[6] = {{0, s, 0}, {s, 0, 0}, {s, 0, 0}, {0, 0, s}, {0, 0, s}, {0, s, 0}};
    const Vec3 v[6] = {{s, 0, 0}, {0, s, 0}, {0, 0, s}, {s, 0, 0}, {0, s, 0}, {0, 0, s}};
    auto key = [&](const Vec3& p) {
        return std::lround(p.x() / s * n) * 1000000L + std::lround(p.y() / s * n) * 1000L + std::lround(p.z() / s * n);
    };
    std::vector<std::pair<long, int>> index;
    auto vertex = [&](const Vec3& p) {
        const long k = key(p);
        for (const auto& [kk, id] : index)
            if (kk == k)
                return id;
        m.points.push_back(p);
        index.emplace_back(k, static_cast<int>(m.points.size()) - 1);
        return static_cast<int>(m.points.size()) - 1;
    };
    for (int f = 0; f < 6; ++f)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                auto p = [&](int a, int b) { return vertex(o[f] + u[f] * (double(a) / n) + v[f] * (double(b) / n)); };
                const int a = p(i, j), b = p(i + 1, j), c = p(i + 1, j + 1), d = p(i, j + 1);
                if (quads)
                    m.faces.push_back({a, b, c, d});
                else {
                    m.faces.push_back({a, b, c});
                    m.faces.push_back({a, c, d});
                }
            }
    return m;
}

/// An open cylinder (no caps) of radius r and height h around the z axis, nr segments around, nh along.
inline PolygonMesh make_cylinder(int nr, int nh, double r = 1.0, double h = 2.0)
{
    PolygonMesh m;
    for (int j = 0; j <= nh; ++j)
        for (int i = 0; i < nr; ++i) {
            const double a = 2 * std::numbers::pi * i / nr;
            m.points.emplace_back(r * std::cos(a), r * std::sin(a), h * j / nh);
        }
    auto id = [&](int i, int j) { return j * nr + (i % nr); };
    for (int j = 0; j < nh; ++j)
        for (int i = 0; i < nr; ++i) {
            m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            m.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return m;
}

/// A UV sphere of radius r with n rings (closed, outward oriented).
inline PolygonMesh make_sphere(int n, double r = 1.0)
{
    PolygonMesh m;
    const int nr = 2 * n;
    m.points.emplace_back(0, 0, r);
    for (int j = 1; j < n; ++j) {
        const double th = std::numbers::pi * j / n;
        for (int i = 0; i < nr; ++i) {
            const double ph = 2 * std::numbers::pi * i / nr;
            m.points.emplace_back(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th));
        }
    }
    m.points.emplace_back(0, 0, -r);
    const int south = static_cast<int>(m.points.size()) - 1;
    auto id = [&](int i, int j) { return 1 + (j - 1) * nr + (i % nr); };
    for (int i = 0; i < nr; ++i)
        m.faces.push_back({0, id(i, 1), id(i + 1, 1)});
    for (int j = 1; j < n - 1; ++j)
        for (int i = 0; i < nr; ++i) {
            m.faces.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
            m.faces.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
        }
    for (int i = 0; i < nr; ++i)
        m.faces.push_back({south, id(i + 1, n - 1), id(i, n - 1)});
    return m;
}

/// A torus around the z axis (major radius R, minor radius r), nu segments around the axis, nv around the tube; closed, outward oriented.
inline PolygonMesh make_torus(int nu, int nv, double R = 2.0, double r = 0.5)
{
    PolygonMesh m;
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const double u = 2 * std::numbers::pi * i / nu, v = 2 * std::numbers::pi * j / nv;
            m.points.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
        }
    auto id = [&](int i, int j) { return (i % nu) * nv + (j % nv); };
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            m.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return m;
}

/// Two meshes side by side as one mesh of two components (b translated by `offset`).
inline PolygonMesh make_union(const PolygonMesh& a, const PolygonMesh& b, const Vec3& offset)
{
    PolygonMesh m = a;
    const int base = static_cast<int>(a.points.size());
    for (const Vec3& p : b.points)
        m.points.push_back(p + offset);
    for (auto face : b.faces) {
        for (int& v : face)
            v += base;
        m.faces.push_back(face);
    }
    return m;
}

/// A Moebius strip of n quads (non-orientable, one boundary loop).
inline PolygonMesh make_moebius(int n)
{
    PolygonMesh m;
    for (int i = 0; i < n; ++i) {
        const double t = 2 * std::numbers::pi * i / n;
        for (double s : {-0.3, 0.3})
            m.points.emplace_back((1 + s * std::cos(t / 2)) * std::cos(t), (1 + s * std::cos(t / 2)) * std::sin(t),
                                  s * std::sin(t / 2));
    }
    for (int i = 0; i < n; ++i) {
        const int a = 2 * i, b = 2 * i + 1;
        const bool last = i + 1 == n; // the last quad joins the start with the strip's two sides swapped
        const int c = last ? 0 : 2 * i + 3, d = last ? 1 : 2 * i + 2;
        m.faces.push_back({a, d, c, b});
    }
    return m;
}

/// Six times the enclosed volume (divergence theorem over a fan triangulation).
inline double six_volume(const PolygonMesh& m)
{
    double v = 0;
    for (const auto& f : m.faces)
        for (std::size_t k = 1; k + 1 < f.size(); ++k)
            v += m.points[f[0]].dot(m.points[f[k]].cross(m.points[f[k + 1]]));
    return v;
}

} // namespace remesh::test
