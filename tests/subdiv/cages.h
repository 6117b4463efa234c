// Control cages for the subdivision tests: the unit cube, a cube with a conforming T-joint, a quad sphere, mesh checks.
#pragma once

#include "test_meshes.h"

#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace remesh::test {

/// The cube [0, s]^3 as a 6-quad cage, with all 12 edges as feature edges when `creased`.
inline PolygonMesh cube_cage(double s = 1.0, bool creased = false)
{
    PolygonMesh cage = make_cube(1, s, true);
    if (creased)
        for (const auto& face : cage.faces)
            for (std::size_t i = 0; i < 4; ++i)
                if (face[i] < face[(i + 1) % 4])
                    cage.feature_edges.push_back({face[i], face[(i + 1) % 4]});
    return cage;
}

/// The unit cube with its top face (z = 1) split in two quads along x = 0.5. The split's end points
/// (0.5, 0, 1) and (0.5, 1, 1) are T vertices on the front (y = 0) and back (y = 1) faces; with
/// `conforming` they are inserted into those faces (two pentagons), otherwise those faces stay quads
/// and the cage has a crack along the two edges.
inline PolygonMesh t_joint_cage(bool conforming)
{
    PolygonMesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1},
                {1, 1, 1}, {0, 1, 1}, {0.5, 0, 1}, {0.5, 1, 1}};
    m.faces = {{0, 3, 2, 1}, {4, 8, 9, 7}, {8, 5, 6, 9}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    if (conforming) {
        m.faces.push_back({0, 1, 5, 8, 4});
        m.faces.push_back({2, 3, 7, 9, 6});
    } else {
        m.faces.push_back({0, 1, 5, 4});
        m.faces.push_back({2, 3, 7, 6});
    }
    return m;
}

/// A quad sphere of radius r centered at the origin: the cube's n x n face grids pushed onto the sphere.
inline PolygonMesh quad_sphere_cage(int n, double r = 1.0)
{
    PolygonMesh m = make_cube(n, 2.0, true);
    for (auto& p : m.points)
        p = (p - Vec3(1, 1, 1)).normalized() * r;
    return m;
}

/// How many faces use each directed edge, and each undirected edge.
struct EdgeCounts {
    std::map<std::array<int, 2>, int> directed, undirected;
};

inline EdgeCounts count_edges(const PolygonMesh& m)
{
    EdgeCounts c;
    for (const auto& f : m.faces)
        for (std::size_t i = 0; i < f.size(); ++i) {
            const int a = f[i], b = f[(i + 1) % f.size()];
            ++c.directed[{a, b}];
            ++c.undirected[{std::min(a, b), std::max(a, b)}];
        }
    return c;
}

/// A closed, consistently oriented 2-manifold edge structure: every edge in two faces, once each way.
inline bool is_closed_and_oriented(const PolygonMesh& m)
{
    const EdgeCounts c = count_edges(m);
    for (const auto& [e, n] : c.undirected)
        if (n != 2 || c.directed.count({e[0], e[1]}) != 1 || c.directed.at({e[0], e[1]}) != 1)
            return false;
    return true;
}

inline int euler_characteristic(const PolygonMesh& m)
{
    return static_cast<int>(m.num_vertices()) - static_cast<int>(count_edges(m).undirected.size()) +
           static_cast<int>(m.num_faces());
}

} // namespace remesh::test
