// Tests of the Table 1 counts against closed forms for grids and cubes, and of the sanity counts on hand-made meshes.
#include "remesh/evaluation/topology.h"

#include "remesh/core/errors.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

using namespace remesh;
using namespace remesh::eval;

TEST(Topology, QuadGridClosedForms)
{
    const int nx = 5, ny = 3;
    const TopologyStats s = topology_stats(test::make_grid(nx, ny, 1.0, 1.0, true));
    const std::size_t v = (nx + 1) * (ny + 1), interior = (nx - 1) * (ny - 1);
    EXPECT_EQ(s.faces, std::size_t(nx * ny));
    EXPECT_EQ(s.vertices, v);
    EXPECT_EQ(s.edges, std::size_t(nx * (ny + 1) + ny * (nx + 1)));
    EXPECT_EQ(s.boundary_edges, std::size_t(2 * (nx + ny)));
    EXPECT_EQ(s.non_manifold_edges, 0u);
    EXPECT_EQ(s.components, 1u);
    EXPECT_EQ(s.euler_characteristic, 1);
    EXPECT_DOUBLE_EQ(s.regular_faces_percent, 100.0);
    EXPECT_DOUBLE_EQ(s.regular_vertices_percent, 100.0 * interior / v);
    EXPECT_DOUBLE_EQ(s.boundary_regular_vertices_percent, 100.0); // interior 4, sides 3, corners 2
    EXPECT_EQ(s.max_face_valence, 4);
    EXPECT_EQ(s.max_vertex_valence, 4);
    EXPECT_EQ(s.vertex_valences.at(2), 4u);
    EXPECT_EQ(s.vertex_valences.at(3), std::size_t(2 * (nx - 1) + 2 * (ny - 1)));
    EXPECT_EQ(s.vertex_valences.at(4), interior);
}

TEST(Topology, QuadCubeClosedForms)
{
    for (int n : {1, 3}) {
        const TopologyStats s = topology_stats(test::make_cube(n, 2.0, true));
        EXPECT_EQ(s.faces, std::size_t(6 * n * n));
        EXPECT_EQ(s.vertices, std::size_t(6 * n * n + 2));
        EXPECT_EQ(s.edges, std::size_t(12 * n * n));
        EXPECT_EQ(s.euler_characteristic, 2);
        EXPECT_EQ(s.boundary_edges, 0u);
        EXPECT_EQ(s.vertex_valences.at(3), 8u); // the cube's corners
        EXPECT_DOUBLE_EQ(s.regular_vertices_percent, 100.0 * (6 * n * n + 2 - 8) / (6 * n * n + 2));
        EXPECT_DOUBLE_EQ(s.boundary_regular_vertices_percent, s.regular_vertices_percent); // no boundary
    }
}

TEST(Topology, ValenceHistogramSumsToVertexCount)
{
    const PolygonMesh m = test::make_sphere(8);
    const TopologyStats s = topology_stats(m);
    std::size_t sum = 0, degree_sum = 0;
    for (const auto& [val, count] : s.vertex_valences) {
        sum += count;
        degree_sum += val * count;
    }
    EXPECT_EQ(sum, s.vertices);
    EXPECT_EQ(degree_sum, 2 * s.edges); // handshake lemma
    EXPECT_EQ(s.regular_faces_percent, 0.0);
    EXPECT_EQ(s.euler_characteristic, 2);
}

TEST(Topology, ComponentsUnreferencedAndNonManifold)
{
    PolygonMesh m = test::make_grid(2, 2, 1.0, 1.0, true);
    const int base = static_cast<int>(m.points.size());
    // A second, disjoint quad, an unreferenced point and a fin: a third face on the interior edge (1, 4).
    for (const Vec3& p : {Vec3(5, 0, 0), Vec3(6, 0, 0), Vec3(6, 1, 0), Vec3(5, 1, 0), Vec3(9, 9, 9), Vec3(1, 0.5, 1)})
        m.points.push_back(p);
    m.faces.push_back({base, base + 1, base + 2, base + 3});
    m.faces.push_back({1, 4, base + 5});
    const TopologyStats s = topology_stats(m);
    EXPECT_EQ(s.components, 2u);
    EXPECT_EQ(s.unreferenced_vertices, 1u);
    EXPECT_EQ(s.vertices, m.points.size() - 1);
    EXPECT_EQ(s.non_manifold_edges, 1u);
    EXPECT_EQ(s.face_sizes.at(3), 1u);
    EXPECT_EQ(s.face_sizes.at(4), 5u);
}

TEST(Topology, TJointFaceCountsAllItsVertices)
{
    // A 2x1 grid of quads whose right face is split into two: the left face gets a T-joint vertex (valence 5).
    PolygonMesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 0.5, 0}, {2, 1, 0}, {1, 1, 0}, {0, 1, 0}, {1, 0.5, 0}};
    m.faces = {{0, 1, 7, 5, 6}, {1, 2, 3, 7}, {7, 3, 4, 5}};
    const TopologyStats s = topology_stats(m);
    EXPECT_EQ(s.max_face_valence, 5);
    EXPECT_EQ(s.vertex_valence[7], 3);
    EXPECT_NEAR(s.regular_faces_percent, 200.0 / 3.0, 1e-12);
}

TEST(Topology, RejectsInvalidMeshes)
{
    PolygonMesh m = test::make_grid(1, 1, 1.0, 1.0, true);
    m.faces.push_back({0, 1, 99});
    EXPECT_THROW(topology_stats(m), InvalidInput);
    EXPECT_THROW(topology_stats(PolygonMesh{}), InvalidInput);
    PolygonMesh two = test::make_grid(1, 1, 1.0, 1.0, true);
    two.faces.push_back({0, 1});
    EXPECT_THROW(topology_stats(two), InvalidInput);
}
