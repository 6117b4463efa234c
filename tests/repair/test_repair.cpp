// Tests of the repair stage (remesh/repair/repair.h) on hand-built broken meshes, each checked by an independent count of the topology (io::validate on the raw indices, signed volumes, areas).
#include "remesh/core/errors.h"
#include "remesh/io/io.h"
#include "remesh/io/validate.h"
#include "remesh/repair/repair.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

namespace remesh {
namespace {

using test::make_cube;
using test::make_moebius;
using test::six_volume;
using test::make_sphere;
using test::make_union;

double area(const PolygonMesh& m)
{
    double a = 0.0;
    for (const auto& f : m.faces)
        for (std::size_t i = 1; i + 1 < f.size(); ++i)
            a += 0.5 * (m.points[f[i]] - m.points[f[0]]).cross(m.points[f[i + 1]] - m.points[f[0]]).norm();
    return a;
}

/// The promise of repair_mesh, counted on the result's own indices.
void expect_oriented_manifold_triangles(const PolygonMesh& m)
{
    const io::MeshDiagnosis d = io::validate(m);
    EXPECT_EQ(d.non_manifold_edges, 0);
    EXPECT_EQ(d.non_manifold_vertices, 0);
    EXPECT_EQ(d.inconsistent_orientation_edges, 0);
    EXPECT_TRUE(d.orientable);
    EXPECT_EQ(d.degenerate_faces, 0);
    EXPECT_EQ(d.unreferenced_vertices, 0);
    for (const auto& f : m.faces)
        EXPECT_EQ(f.size(), 3u);
}

/// Two tetrahedra whose apexes are one vertex: a pinch (bowtie) vertex of two closed fans.
PolygonMesh two_tetrahedra_at_a_vertex()
{
    PolygonMesh m;
    m.points = {{0, 0, 0}, {1, 0, -1}, {0, 1, -1}, {-1, -1, -1}, {1, 0, 1}, {-1, -1, 1}, {0, 1, 1}};
    // Lower tetrahedron 0,1,2,3 and upper 0,4,5,6, both outward.
    m.faces = {{0, 1, 3}, {0, 2, 1}, {0, 3, 2}, {1, 2, 3}, {0, 5, 4}, {0, 4, 6}, {0, 6, 5}, {4, 5, 6}};
    return m;
}

TEST(Repair, BowtieVertexBecomesTwoSheets)
{
    const PolygonMesh input = two_tetrahedra_at_a_vertex();
    ASSERT_EQ(io::validate(input).non_manifold_vertices, 1);
    const RepairResult r = repair_mesh(input);
    expect_oriented_manifold_triangles(r.mesh);
    const io::MeshDiagnosis d = io::validate(r.mesh);
    EXPECT_EQ(d.components, 2);
    EXPECT_EQ(d.boundary_edges, 0);
    EXPECT_EQ(r.mesh.points.size(), 8u); // the pinch vertex once per sheet
    EXPECT_EQ(r.mesh.faces.size(), 8u);
    EXPECT_EQ(r.points_duplicated, 1);
    EXPECT_EQ(r.components, 2);
    EXPECT_GT(six_volume(r.mesh), 0.0);
    EXPECT_NEAR(area(r.mesh), area(input), 1e-12);
}

TEST(Repair, EdgeOfFourFacesBetweenTwoCubesSeparatesThem)
{
    const PolygonMesh input = make_union(make_cube(2), make_cube(2), Vec3(1, 1, 0)); // they share the edge x = y = 1
    io::MeshDiagnosis before = io::validate(input);
    ASSERT_GT(before.duplicate_vertices, 0);
    const RepairResult r = repair_mesh(input);
    expect_oriented_manifold_triangles(r.mesh);
    const io::MeshDiagnosis d = io::validate(r.mesh);
    EXPECT_EQ(d.components, 2);
    EXPECT_EQ(d.boundary_edges, 0);
    EXPECT_EQ(d.euler_characteristic, 4); // two spheres
    EXPECT_EQ(r.mesh.points.size(), 2 * make_cube(2).points.size());
    EXPECT_EQ(r.mesh.faces.size(), input.faces.size());
    EXPECT_GT(r.duplicate_vertices_merged, 0); // the coincident points were welded first, then cut apart
    EXPECT_GT(r.points_duplicated, 0);
    EXPECT_NEAR(six_volume(r.mesh), 6.0 * 2.0, 1e-9); // both cubes outward: 2 unit volumes
}

TEST(Repair, BookOfFourPagesAroundOneEdge)
{
    PolygonMesh m;
    m.points = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0.5}, {0, 1, 0.5}, {-1, 0, 0.5}, {0, -1, 0.5}};
    m.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {1, 0, 5}};
    ASSERT_EQ(io::validate(m).non_manifold_edges, 1);
    RepairOptions o;
    o.fill_holes = 0.0;
    const RepairResult r = repair_mesh(m, o);
    expect_oriented_manifold_triangles(r.mesh);
    EXPECT_EQ(r.mesh.faces.size(), 4u);
    EXPECT_NEAR(area(r.mesh), area(m), 1e-12);
}

TEST(Repair, MoebiusStripIsCutIntoAnOrientableStrip)
{
    const PolygonMesh input = make_moebius(24);
    ASSERT_FALSE(io::validate(input).orientable);
    const RepairResult r = repair_mesh(input);
    expect_oriented_manifold_triangles(r.mesh);
    const io::MeshDiagnosis d = io::validate(r.mesh);
    EXPECT_EQ(d.components, 1);
    EXPECT_GT(d.boundary_edges, io::validate(input).boundary_edges); // the seam is boundary now
    EXPECT_EQ(r.mesh.faces.size(), 2 * input.faces.size());         // the quads triangulated, none lost
    EXPECT_NEAR(area(r.mesh), area(input), 1e-9 * area(input)); // the same fan of each quad
    EXPECT_GT(r.points_duplicated, 0);
}

TEST(Repair, UnweldedSoupWithFlippedFacesBecomesOneOutwardCube)
{
    const PolygonMesh cube = make_cube(1);
    PolygonMesh soup;
    for (std::size_t f = 0; f < cube.faces.size(); ++f) {
        std::vector<int> face;
        for (int v : cube.faces[f]) {
            face.push_back(static_cast<int>(soup.points.size()));
            soup.points.push_back(cube.points[v]);
        }
        if (f % 3 == 0)
            std::reverse(face.begin(), face.end());
        soup.faces.push_back(face);
    }
    soup.faces.push_back(soup.faces[1]); // and a duplicate face
    const RepairResult r = repair_mesh(soup);
    expect_oriented_manifold_triangles(r.mesh);
    const io::MeshDiagnosis d = io::validate(r.mesh);
    EXPECT_EQ(d.vertices, 8);
    EXPECT_EQ(d.faces, 12);
    EXPECT_EQ(d.boundary_edges, 0);
    EXPECT_EQ(d.genus, 0);
    EXPECT_EQ(r.duplicate_vertices_merged, 36 - 8); // 12 triangles of 3 own points, 8 corners
    EXPECT_EQ(r.duplicate_faces_removed, 1);
    EXPECT_EQ(r.orientation_flips, 4); // faces 0, 3, 6, 9
    EXPECT_NEAR(six_volume(r.mesh), 6.0, 1e-12);
}

TEST(Repair, InsideOutClosedSurfaceIsTurnedOutward)
{
    PolygonMesh sphere = make_sphere(8);
    for (auto& f : sphere.faces)
        std::reverse(f.begin(), f.end());
    ASSERT_LT(six_volume(sphere), 0.0);
    const RepairResult r = repair_mesh(sphere);
    EXPECT_GT(six_volume(r.mesh), 0.0);
    EXPECT_EQ(r.orientation_flips, static_cast<int>(sphere.faces.size()));
}

/// A sphere with the faces whose centroid lies above z = height removed.
PolygonMesh sphere_with_cap_removed(double height)
{
    PolygonMesh s = make_sphere(16);
    std::vector<std::vector<int>> kept;
    for (const auto& f : s.faces) {
        double z = 0.0;
        for (int v : f)
            z += s.points[v].z() / f.size();
        if (z < height)
            kept.push_back(f);
    }
    s.faces = kept;
    return s;
}

TEST(Repair, SmallHolesAreFilledAndLargeOpeningsKept)
{
    const PolygonMesh small = sphere_with_cap_removed(0.97); // a hole of about 0.3 against a diagonal of 3.5
    ASSERT_GT(io::validate(small).boundary_edges, 0);
    RepairOptions fill;
    fill.fill_holes = 0.2;
    const RepairResult filled = repair_mesh(small, fill);
    expect_oriented_manifold_triangles(filled.mesh);
    EXPECT_EQ(io::validate(filled.mesh).boundary_edges, 0);
    EXPECT_EQ(filled.holes_filled, 1);
    EXPECT_GT(filled.hole_faces_added, 0);
    EXPECT_GT(six_volume(filled.mesh), 0.0);

    const PolygonMesh open = sphere_with_cap_removed(0.0); // a hemisphere: its rim spans the whole diagonal
    const RepairResult kept = repair_mesh(open, fill);
    EXPECT_EQ(io::validate(kept.mesh).boundary_edges, io::validate(open).boundary_edges);
    EXPECT_EQ(kept.holes_filled, 0);
    EXPECT_EQ(kept.holes_kept, 1);

    RepairOptions none;
    none.fill_holes = 0.0;
    EXPECT_EQ(repair_mesh(small, none).holes_filled, 0);
}

// The same input gives the same repaired mesh whatever the allocator did before: the second repair runs with
// the heap scattered by blocks of random sizes still held. (A hole filler searching the 3D Delaunay triangulation
// of the boundary depends on where its cells lie in memory: this mesh's 85 holes got 9,468 to 9,508 triangles.)
TEST(Repair, HoleFillingDoesNotDependOnTheHeap)
{
    const PolygonMesh input = io::read_mesh(test::data_path("bad_broken_multicomp.ply"));
    const RepairResult first = repair_mesh(input);
    ASSERT_GT(first.holes_filled, 10);
    std::mt19937 rng(7);
    std::vector<std::unique_ptr<char[]>> held;
    for (int i = 0; i < 4000; ++i) {
        held.emplace_back(new char[std::uniform_int_distribution<int>(16, 4096)(rng)]);
        if (i % 3 == 0)
            held[std::uniform_int_distribution<std::size_t>(0, held.size() - 1)(rng)].reset();
    }
    const RepairResult second = repair_mesh(input);
    EXPECT_EQ(second.hole_faces_added, first.hole_faces_added);
    EXPECT_EQ(second.orientation_flips, first.orientation_flips);
    EXPECT_EQ(second.mesh.faces, first.mesh.faces);
    EXPECT_EQ(second.mesh.points, first.mesh.points);
}

TEST(Repair, ComponentsOfNegligibleAreaAreDroppedAndReported)
{
    PolygonMesh speck = make_cube(1, 1e-5);
    const PolygonMesh input = make_union(make_cube(3), speck, Vec3(5, 5, 5));
    const RepairResult r = repair_mesh(input);
    EXPECT_EQ(r.components_removed, 1);
    EXPECT_NEAR(r.removed_area, 6e-10, 1e-15);
    EXPECT_EQ(io::validate(r.mesh).components, 1);
    EXPECT_EQ(r.mesh.faces.size(), make_cube(3).faces.size());

    RepairOptions keep;
    keep.min_component_area = 0.0;
    EXPECT_EQ(repair_mesh(input, keep).components_removed, 0);
}

TEST(Repair, CleanMeshIsLeftAsItIs)
{
    const PolygonMesh cube = make_cube(3);
    const RepairResult r = repair_mesh(cube);
    EXPECT_FALSE(r.changed_surface());
    EXPECT_TRUE(r.messages.empty());
    EXPECT_EQ(r.mesh.points, cube.points);
    EXPECT_EQ(r.mesh.faces, cube.faces);
    EXPECT_EQ(r.components, 1);

    const PolygonMesh two = make_union(make_cube(2), make_cube(3), Vec3(5, 0, 0)); // apart: two closed components
    ASSERT_EQ(io::validate(two).components, 2);
    const RepairResult both = repair_mesh(two);
    EXPECT_FALSE(both.changed_surface());
    EXPECT_EQ(both.components, 2);
    EXPECT_EQ(both.mesh.faces, two.faces);
}

TEST(Repair, TwoFacesOnTheSameVerticesAreNoCleanComponent)
{
    // A cube and, apart from it, a pillow of two triangles on the same three vertices: manifold and consistently
    // oriented, but of zero volume, so the surface repair runs and removes the duplicate.
    PolygonMesh input = make_cube(2);
    const int base = static_cast<int>(input.points.size());
    for (const Vec3& p : {Vec3(5, 0, 0), Vec3(6, 0, 0), Vec3(5, 1, 0)})
        input.points.push_back(p);
    input.faces.push_back({base, base + 1, base + 2});
    input.faces.push_back({base, base + 2, base + 1});
    ASSERT_TRUE(io::validate(input).is_clean_manifold());
    const RepairResult r = repair_mesh(input);
    EXPECT_TRUE(r.changed_surface());
    EXPECT_GE(r.duplicate_faces_removed + r.components_removed, 1);
    expect_oriented_manifold_triangles(r.mesh);
}

TEST(Repair, OneInsideOutComponentAmongCleanOnesIsTurned)
{
    PolygonMesh inverted = make_cube(2);
    for (auto& f : inverted.faces)
        std::reverse(f.begin(), f.end());
    const PolygonMesh input = make_union(make_cube(3), inverted, Vec3(5, 0, 0));
    ASSERT_TRUE(io::validate(input).is_clean_manifold()); // consistent within each component, so only its volume tells
    const RepairResult r = repair_mesh(input);
    EXPECT_EQ(r.orientation_flips, static_cast<int>(inverted.faces.size()));
    EXPECT_EQ(r.components, 2);
    EXPECT_GT(six_volume(r.mesh), six_volume(make_cube(3))); // both now enclose a positive volume
}

TEST(Repair, StrictRefusesWhatItWouldHaveToCut)
{
    RepairOptions strict;
    strict.strict = true;
    EXPECT_THROW(repair_mesh(two_tetrahedra_at_a_vertex(), strict), TopologyError);
    EXPECT_THROW(repair_mesh(make_moebius(24), strict), TopologyError);
    try {
        repair_mesh(make_union(make_cube(2), make_cube(2), Vec3(1, 1, 0)), strict);
        FAIL() << "an edge of four faces was accepted";
    } catch (const TopologyError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.find('\n'), std::string::npos);
        EXPECT_NE(what.find("edge"), std::string::npos) << what;
    }
    // Welding and degenerate faces are what strict allows.
    PolygonMesh welded = make_union(make_cube(1), PolygonMesh{}, Vec3::Zero());
    welded.points.push_back(welded.points[0]);
    welded.faces[0][0] = static_cast<int>(welded.points.size()) - 1;
    welded.faces.push_back({0, 0, 1});
    const RepairResult r = repair_mesh(welded, strict);
    EXPECT_EQ(r.duplicate_vertices_merged, 1);
    EXPECT_EQ(r.degenerate_faces_removed, 1);
    expect_oriented_manifold_triangles(r.mesh);
}

TEST(Repair, BadInputIsRefused)
{
    EXPECT_THROW(repair_mesh(PolygonMesh{}), InvalidInput);
    PolygonMesh bad = make_cube(1);
    bad.faces[0][1] = 99;
    EXPECT_THROW(repair_mesh(bad), InvalidInput);
    RepairOptions o;
    o.fill_holes = -1.0;
    EXPECT_THROW(repair_mesh(make_cube(1), o), InvalidInput);
}

} // namespace
} // namespace remesh
