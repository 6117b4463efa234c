// Tests of validate() and repair() on synthetic meshes whose counts follow from their construction.
#include "remesh/core/errors.h"
#include "remesh/io/io.h"
#include "remesh/io/validate.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace remesh;

namespace {

/// A torus of nu x nv quads split into triangles (genus 1, closed, outward oriented).
PolygonMesh make_torus(int nu, int nv, double big = 2.0, double small = 0.5)
{
    PolygonMesh m;
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const double u = 2 * std::numbers::pi * i / nu, v = 2 * std::numbers::pi * j / nv;
            m.points.emplace_back((big + small * std::cos(v)) * std::cos(u), (big + small * std::cos(v)) * std::sin(u),
                                  small * std::sin(v));
        }
    auto id = [&](int i, int j) { return (j % nv) * nu + (i % nu); };
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            m.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return m;
}

PolygonMesh two_triangles_sharing_a_vertex()
{
    PolygonMesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
    m.faces = {{0, 1, 2}, {0, 3, 4}};
    return m;
}

PolygonMesh three_triangles_on_an_edge()
{
    PolygonMesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}};
    m.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
    return m;
}

} // namespace

TEST(Validate, ClosedSurfacesHaveTheirEulerCharacteristicAndGenus)
{
    for (const auto& [mesh, genus] : {std::pair{test::make_cube(3), 0}, std::pair{test::make_sphere(8), 0},
                                      std::pair{make_torus(12, 8), 1}}) {
        const io::MeshDiagnosis d = io::validate(mesh);
        EXPECT_TRUE(d.is_clean_manifold());
        EXPECT_EQ(d.boundary_edges, 0);
        EXPECT_EQ(d.boundary_loops, 0);
        EXPECT_EQ(d.components, 1);
        EXPECT_EQ(d.euler_characteristic, 2 - 2 * genus);
        EXPECT_EQ(d.genus, genus);
        EXPECT_TRUE(d.orientable);
        EXPECT_TRUE(d.messages.empty());
    }
}

TEST(Validate, OpenSurfacesCountTheirBoundary)
{
    const io::MeshDiagnosis grid = io::validate(test::make_grid(4, 3));
    EXPECT_EQ(grid.boundary_edges, 2 * (4 + 3));
    EXPECT_EQ(grid.boundary_loops, 1);
    EXPECT_EQ(grid.euler_characteristic, 1);
    EXPECT_EQ(grid.genus, 0);
    EXPECT_TRUE(grid.is_clean_manifold());
    const io::MeshDiagnosis tube = io::validate(test::make_cylinder(10, 3));
    EXPECT_EQ(tube.boundary_edges, 20);
    EXPECT_EQ(tube.boundary_loops, 2);
    EXPECT_EQ(tube.genus, 0);
}

TEST(Validate, SeveralComponentsHaveNoGenus)
{
    PolygonMesh m = test::make_cube(2);
    const PolygonMesh other = test::make_sphere(5);
    const int base = static_cast<int>(m.points.size());
    for (const Vec3& p : other.points)
        m.points.push_back(p + Vec3(5, 0, 0));
    for (auto f : other.faces) {
        for (int& v : f)
            v += base;
        m.faces.push_back(f);
    }
    const io::MeshDiagnosis d = io::validate(m);
    EXPECT_EQ(d.components, 2);
    EXPECT_EQ(d.euler_characteristic, 4);
    EXPECT_EQ(d.genus, -1);
    EXPECT_TRUE(d.is_clean_manifold());
}

TEST(Validate, PinchedVertexAndNonManifoldEdge)
{
    const io::MeshDiagnosis pinch = io::validate(two_triangles_sharing_a_vertex());
    EXPECT_EQ(pinch.non_manifold_vertices, 1);
    EXPECT_EQ(pinch.non_manifold_edges, 0);
    EXPECT_EQ(pinch.components, 1);
    EXPECT_EQ(pinch.genus, -1);
    EXPECT_FALSE(pinch.is_clean_manifold());
    const io::MeshDiagnosis fin = io::validate(three_triangles_on_an_edge());
    EXPECT_EQ(fin.non_manifold_edges, 1);
    EXPECT_EQ(fin.non_manifold_vertices, 0); // the ends of the edge are reported through the edge
    EXPECT_EQ(fin.boundary_edges, 6);
    EXPECT_FALSE(fin.is_clean_manifold());
    EXPECT_FALSE(fin.messages.empty());
}

TEST(Validate, AFlippedTriangleMakesItsThreeEdgesInconsistent)
{
    PolygonMesh m = test::make_sphere(6);
    std::swap(m.faces[20][0], m.faces[20][1]);
    const io::MeshDiagnosis d = io::validate(m);
    EXPECT_EQ(d.inconsistent_orientation_edges, 3);
    EXPECT_TRUE(d.orientable);
    EXPECT_FALSE(d.is_clean_manifold());
}

TEST(Validate, MoebiusStripIsNotOrientable)
{
    const io::MeshDiagnosis d = io::validate(test::make_moebius(12));
    EXPECT_FALSE(d.orientable);
    EXPECT_EQ(d.boundary_loops, 1);
    EXPECT_EQ(d.boundary_edges, 24);
    EXPECT_EQ(d.inconsistent_orientation_edges, 1);
    EXPECT_EQ(d.euler_characteristic, 0);
    EXPECT_EQ(d.genus, -1);
}

TEST(Validate, VertexAndFaceProblems)
{
    PolygonMesh m = test::make_grid(2, 2);
    const int n = static_cast<int>(m.points.size());
    m.points.push_back(m.points[0]);                       // duplicate, unreferenced
    m.points.emplace_back(std::nan(""), 0, 0);             // non-finite, unreferenced
    m.points.emplace_back(0.25, 0, 0);                     // on the line of vertices 0 and 1
    m.faces.push_back({0, 1, n + 2});                      // zero area
    m.faces.push_back({0, 0, 1});                          // repeated vertex
    m.faces.push_back({3, 4});                             // too few vertices
    m.faces.push_back({0, 99, -1});                        // two indices out of range
    const io::MeshDiagnosis d = io::validate(m);
    EXPECT_EQ(d.vertices, n + 3);
    EXPECT_EQ(d.faces, 8 + 4);
    EXPECT_EQ(d.duplicate_vertices, 1);
    EXPECT_EQ(d.non_finite_coordinates, 1);
    EXPECT_EQ(d.unreferenced_vertices, 2);
    EXPECT_EQ(d.degenerate_faces, 3);
    EXPECT_EQ(d.out_of_range_indices, 2);
    EXPECT_FALSE(d.is_clean_manifold());
    EXPECT_GE(d.messages.size(), 5u);
}

// Points of a grid, each repeated in a scrambled order, some with -0 for +0, and a NaN point: the duplicates
// counted and merged must be those that an all-pairs comparison finds.
TEST(Validate, EqualPointsAreFoundWhateverTheSignOfZeroOrTheirOrder)
{
    PolygonMesh m = test::make_grid(4, 3);
    const int n = static_cast<int>(m.points.size());
    for (int k = 0; k < 2 * n; ++k) {
        Vec3 p = m.points[(7 * k + 3) % n];
        for (int c = 0; c < 3; ++c)
            if (p[c] == 0.0 && k % 2 == 0)
                p[c] = -0.0;
        m.points.push_back(p);
    }
    m.points.emplace_back(std::nan(""), 0.0, 0.0);
    m.points.emplace_back(std::nan(""), 0.0, 0.0);
    const int total = static_cast<int>(m.points.size());
    for (int k = 0; k + 2 < total - 2; k += 3) // faces over the copies (their positions are the grid's)
        m.faces.push_back({n + (k % (2 * n)), n + ((k + 1) % (2 * n)), n + ((k + 2) % (2 * n))});
    int duplicates = 0;
    for (int v = 0; v < total; ++v)
        for (int u = 0; u < v; ++u)
            if (m.points[u].allFinite() && m.points[u] == m.points[v]) { // == : -0 equals +0
                ++duplicates;
                break;
            }
    EXPECT_EQ(duplicates, 2 * n); // every copy, none of the NaN points
    EXPECT_EQ(io::validate(m).duplicate_vertices, duplicates);

    const PolygonMesh before = m;
    const io::RepairReport report = io::clean(m);
    EXPECT_EQ(report.duplicate_vertices_merged, duplicates);
    for (std::size_t v = 0; v < m.points.size(); ++v)
        for (std::size_t u = 0; u < v; ++u)
            EXPECT_FALSE(m.points[u] == m.points[v]) << "points " << u << " and " << v << " are still equal";
    ASSERT_EQ(m.faces.size(), before.faces.size() - report.degenerate_faces_removed);
    // The kept faces, in their order, are faces of before at the same corner positions.
    const auto same_corners = [&](const std::vector<int>& a, const std::vector<int>& b) {
        return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [&](int u, int v) {
                   return before.points[u] == m.points[v];
               });
    };
    std::size_t f = 0;
    for (const auto& face : m.faces) {
        while (f < before.faces.size() && !same_corners(before.faces[f], face))
            ++f;
        ASSERT_LT(f, before.faces.size()) << "a kept face is at positions of no face of the input";
        ++f;
    }
}

TEST(Validate, EmptyMeshIsNotClean)
{
    EXPECT_FALSE(io::validate(PolygonMesh{}).is_clean_manifold());
}

TEST(Repair, TriangleSoupIsWeldedBackIntoTheSurface)
{
    const PolygonMesh cube = test::make_cube(3);
    PolygonMesh soup;
    for (const auto& f : cube.faces) {
        std::vector<int> face;
        for (int v : f) {
            face.push_back(static_cast<int>(soup.points.size()));
            soup.points.push_back(cube.points[v]);
        }
        soup.faces.push_back(face);
    }
    const io::RepairReport report = io::repair(soup);
    EXPECT_EQ(report.duplicate_vertices_merged, static_cast<int>(3 * cube.faces.size() - cube.points.size()));
    EXPECT_EQ(report.unreferenced_vertices_removed, report.duplicate_vertices_merged);
    EXPECT_TRUE(report.changed());
    EXPECT_EQ(soup.points.size(), cube.points.size());
    const io::MeshDiagnosis d = io::validate(soup);
    EXPECT_TRUE(d.is_clean_manifold());
    EXPECT_EQ(d.genus, 0);
}

TEST(Repair, OrientationIsMadeConsistentAndOutward)
{
    PolygonMesh m = test::make_sphere(8);
    const double volume = test::six_volume(m);
    ASSERT_GT(volume, 0);
    for (std::size_t f = 0; f < m.faces.size(); f += 3)
        std::reverse(m.faces[f].begin(), m.faces[f].end());
    io::RepairReport report = io::repair(m);
    EXPECT_EQ(report.orientation_flips, static_cast<int>((m.faces.size() + 2) / 3));
    EXPECT_EQ(io::validate(m).inconsistent_orientation_edges, 0);
    EXPECT_NEAR(test::six_volume(m), volume, 1e-9 * volume);
    // Turned entirely inside out, a closed surface is turned back outward.
    for (auto& f : m.faces)
        std::reverse(f.begin(), f.end());
    report = io::repair(m);
    EXPECT_EQ(report.orientation_flips, static_cast<int>(m.faces.size()));
    EXPECT_NEAR(test::six_volume(m), volume, 1e-9 * volume);
}

TEST(Repair, OpenSurfaceKeepsTheOrientationOfMostFaces)
{
    PolygonMesh m = test::make_grid(5, 5);
    std::reverse(m.faces[7].begin(), m.faces[7].end());
    std::reverse(m.faces[30].begin(), m.faces[30].end());
    const io::RepairReport report = io::repair(m);
    EXPECT_EQ(report.orientation_flips, 2);
    EXPECT_EQ(m.faces, test::make_grid(5, 5).faces);
}

TEST(Repair, DegenerateFacesAndUnusedVerticesGoRegionsFollow)
{
    PolygonMesh m = test::make_grid(2, 1);
    for (std::size_t f = 0; f < m.faces.size(); ++f)
        m.face_region.push_back(10 + static_cast<int>(f));
    m.points.emplace_back(7, 7, 7);
    m.faces.insert(m.faces.begin() + 1, {0, 1, 1});
    m.face_region.insert(m.face_region.begin() + 1, 99);
    m.points.insert(m.points.end(), {{3, 0, 0}, {4, 0, 0}, {3, 1, 0}});
    m.faces.push_back({7, 8, 8, 9}); // a repeated neighbor is dropped, the face kept
    m.face_region.push_back(50);
    const io::RepairReport report = io::repair(m);
    EXPECT_EQ(report.degenerate_faces_removed, 1);
    EXPECT_EQ(report.unreferenced_vertices_removed, 1);
    EXPECT_EQ(m.faces.size(), 5u);
    EXPECT_EQ(m.face_region, (std::vector<int>{10, 11, 12, 13, 50}));
    EXPECT_EQ(m.faces.back(), (std::vector<int>{6, 7, 8})); // renumbered after the unused vertex 6
}

double total_area(const PolygonMesh& m)
{
    double a = 0.0;
    for (const auto& f : m.faces)
        for (std::size_t i = 1; i + 1 < f.size(); ++i)
            a += 0.5 * (m.points[f[i]] - m.points[f[0]]).cross(m.points[f[i + 1]] - m.points[f[0]]).norm();
    return a;
}

TEST(Repair, SlitsLeftByZeroAreaTrianglesAreClosed)
{
    // A closed cube; three of its triangles (a, b, c) are split at the midpoint m of (a, b) into (a, m, c) and
    // (m, b, c), and the zero-area sliver (a, b, m) fills the side (b, a) of the triangle across. Removing the
    // sliver alone would leave three slits (boundary loops a -> b -> m).
    PolygonMesh m = test::make_cube(4);
    const double area = total_area(m);
    const std::size_t faces = m.faces.size();
    int made = 0;
    for (std::size_t f = 0; f < faces && made < 3; f += 11, ++made) {
        const std::vector<int> face = m.faces[f];
        const int mid = static_cast<int>(m.points.size());
        m.points.push_back(0.5 * (m.points[face[0]] + m.points[face[1]]));
        m.faces[f] = {face[0], mid, face[2]};
        m.faces.push_back({mid, face[1], face[2]});
        m.faces.push_back({face[0], face[1], mid});
    }
    const io::RepairReport report = io::repair(m);
    EXPECT_EQ(report.degenerate_faces_removed, 3);
    EXPECT_EQ(report.slits_zipped, 3);
    const io::MeshDiagnosis d = io::validate(m);
    EXPECT_EQ(d.boundary_edges, 0);
    EXPECT_EQ(d.non_manifold_edges, 0);
    EXPECT_EQ(d.degenerate_faces, 0);
    EXPECT_EQ(m.faces.size(), faces + 6); // two halves per split triangle, the face across split too
    EXPECT_NEAR(total_area(m), area, 1e-12 * area);
}

TEST(Repair, NonManifoldInputThrowsAndIsLeftUnchanged)
{
    PolygonMesh fin = three_triangles_on_an_edge();
    fin.points.emplace_back(9, 9, 9); // would be removed by a successful repair
    const PolygonMesh before = fin;
    EXPECT_THROW(io::repair(fin), TopologyError);
    EXPECT_EQ(fin.points, before.points);
    EXPECT_EQ(fin.faces, before.faces);
    PolygonMesh pinch = two_triangles_sharing_a_vertex();
    EXPECT_THROW(io::repair(pinch), TopologyError);
    PolygonMesh moebius = test::make_moebius(10);
    EXPECT_THROW(io::repair(moebius), TopologyError);
}

TEST(Repair, SharedDataWithHolesAndUnusedVerticesBecomesClean)
{
    PolygonMesh bunny = io::read_mesh(test::data_path("bad_bunny_zipper_holes.ply"));
    const io::MeshDiagnosis before = io::validate(bunny);
    const io::RepairReport report = io::repair(bunny);
    EXPECT_EQ(report.unreferenced_vertices_removed, before.unreferenced_vertices);
    const io::MeshDiagnosis after = io::validate(bunny);
    EXPECT_TRUE(after.is_clean_manifold());
    EXPECT_EQ(after.boundary_loops, before.boundary_loops);
    EXPECT_EQ(after.genus, before.genus);
}
