// Tests of the VSA paths of large inputs: the coarse level of clusters of faces with exact L2,1 energies, and the teleports tried two at a time (beyond the paper, Section 3).
#include "segment/face_data.h"

#include "remesh/io/io.h"
#include "remesh/segment/topology.h"
#include "remesh/segment/vsa.h"
#include "reference_energy.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace remesh {
namespace {

using segment_detail::cluster_faces;
using segment_detail::compute_face_data;

// Faces' areas and unit normals as OpenMesh computes them (independent of the library's face arrays).
struct MeshFaces {
    std::vector<double> area;
    std::vector<Vec3> normal;
};

MeshFaces mesh_faces(const TriMesh& mesh)
{
    MeshFaces out;
    for (auto f : mesh.faces()) {
        out.area.push_back(mesh.calc_face_area(f));
        out.normal.push_back(to_eigen(mesh.calc_face_normal(f)));
    }
    return out;
}

// The faces of `cluster` reachable from its first face through edges inside it.
int reachable_inside(const TriMesh& mesh, const std::vector<int>& cluster_of, int cluster, int first)
{
    std::set<int> seen{first};
    std::vector<int> stack{first};
    while (!stack.empty()) {
        const auto f = mesh.face_handle(stack.back());
        stack.pop_back();
        for (auto g : mesh.ff_range(f))
            if (cluster_of[g.idx()] == cluster && seen.insert(g.idx()).second)
                stack.push_back(g.idx());
    }
    return static_cast<int>(seen.size());
}

TEST(VsaCoarse, ClustersAreConnectedPiecesOfAtMostTheSizeThatPartitionTheFaces)
{
    const TriMesh mesh = build_trimesh(io::read_mesh(test::data_path("fandisk.ply")));
    const int size = 40;
    const auto level = cluster_faces(compute_face_data(mesh), size);
    const int count = level.clusters.size();
    ASSERT_EQ(level.cluster_of.size(), mesh.n_faces());
    std::vector<int> members(count, 0), first(count, -1);
    for (int f = 0; f < static_cast<int>(mesh.n_faces()); ++f) {
        const int c = level.cluster_of[f];
        ASSERT_GE(c, 0);
        ASSERT_LT(c, count);
        if (members[c]++ == 0)
            first[c] = f;
    }
    EXPECT_GE(count, static_cast<int>(mesh.n_faces()) / size);
    for (int c = 0; c < count; ++c) {
        EXPECT_GE(members[c], 1);
        EXPECT_LE(members[c], size);
        EXPECT_EQ(reachable_inside(mesh, level.cluster_of, c, first[c]), members[c]) << "cluster " << c;
    }
}

TEST(VsaCoarse, ClustersDoNotStraddleSharpEdges)
{
    const TriMesh mesh = build_trimesh(test::make_cube(12));
    const auto level = cluster_faces(compute_face_data(mesh), 30);
    std::vector<Vec3> normal(level.clusters.size(), Vec3::Zero());
    for (auto f : mesh.faces()) {
        const Vec3 n = to_eigen(mesh.calc_face_normal(f));
        Vec3& first = normal[level.cluster_of[f.idx()]];
        if (first.isZero())
            first = n;
        EXPECT_GT(first.dot(n), 0.999) << "face " << f.idx() << " shares a cluster with a face of another side";
    }
}

TEST(VsaCoarse, AClusterHasItsFacesEnergyForEveryProxy)
{
    const TriMesh mesh = build_trimesh(test::make_sphere(24));
    const auto level = cluster_faces(compute_face_data(mesh), 25);
    const MeshFaces faces = mesh_faces(mesh);
    const int count = level.clusters.size();
    std::vector<double> area(count, 0.0);
    std::vector<Vec3> moment(count, Vec3::Zero());
    for (std::size_t f = 0; f < faces.area.size(); ++f) {
        area[level.cluster_of[f]] += faces.area[f];
        moment[level.cluster_of[f]] += faces.area[f] * faces.normal[f];
    }
    double floor = 0.0, total = 0.0;
    for (int c = 0; c < count; ++c) {
        floor += 2.0 * (area[c] - moment[c].norm());
        total += area[c];
    }
    EXPECT_NEAR(level.clusters.energy_floor, floor, 1e-9 * total);
    EXPECT_NEAR(level.clusters.total_area, total, 1e-9 * total);
    EXPECT_GT(floor, 0.0); // the sphere's clusters are curved

    // Sum over the faces of a |n - N|^2 against the cluster's |m| |normal - N|^2 plus its part of the floor.
    for (const Vec3 proxy : {Vec3(0, 0, 1), Vec3(0.6, 0.0, 0.8), Vec3(-1, 0, 0)}) {
        std::vector<double> by_faces(count, 0.0);
        for (std::size_t f = 0; f < faces.area.size(); ++f)
            by_faces[level.cluster_of[f]] += faces.area[f] * (faces.normal[f] - proxy).squaredNorm();
        for (int c = 0; c < count; ++c) {
            const double by_cluster = level.clusters.area[c] * (level.clusters.normal[c] - proxy).squaredNorm() +
                                      2.0 * (area[c] - moment[c].norm());
            EXPECT_NEAR(by_cluster, by_faces[c], 1e-9 * area[c]) << "cluster " << c;
        }
    }
}

TEST(VsaCoarse, ClusterNeighboursAreTheClustersAcrossTheirFacesEdges)
{
    const TriMesh mesh = build_trimesh(test::make_torus(40, 20));
    const auto level = cluster_faces(compute_face_data(mesh), 16);
    const int count = level.clusters.size();
    std::vector<std::set<int>> expected(count);
    for (auto f : mesh.faces())
        for (auto g : mesh.ff_range(f))
            if (level.cluster_of[f.idx()] != level.cluster_of[g.idx()])
                expected[level.cluster_of[f.idx()]].insert(level.cluster_of[g.idx()]);
    for (int c = 0; c < count; ++c) {
        const auto listed = level.clusters.neighbours(c);
        const std::set<int> got(listed.begin(), listed.end());
        EXPECT_EQ(got.size(), listed.size()) << "cluster " << c << " lists a neighbour twice";
        EXPECT_EQ(got, expected[c]) << "cluster " << c;
    }
}

TEST(VsaCoarse, TwoLevelSegmentationGivesDisksOfAnEnergyCloseToOneLevel)
{
    const TriMesh mesh = build_trimesh(io::read_mesh(test::data_path("fandisk.ply")));
    VsaOptions options;
    options.regions = 30;
    const Segmentation one = segment_vsa(mesh, options);
    options.coarse_above = 1000;
    options.coarse_clusters = 1500;
    const Segmentation two = segment_vsa(mesh, options);
    ASSERT_EQ(two.face_region.size(), mesh.n_faces());
    EXPECT_GE(two.num_regions, 30);
    EXPECT_NE(two.face_region, one.face_region); // the coarse level ran
    const auto topology = region_topology(mesh, two.face_region, two.num_regions);
    std::vector<int> members(two.num_regions, 0);
    for (int r : two.face_region)
        ++members[r];
    for (int r = 0; r < two.num_regions; ++r) {
        EXPECT_GT(members[r], 0) << "region " << r;
        EXPECT_TRUE(topology[r].is_disk_with_holes()) << "region " << r;
    }
    const double e = test::l21_energy_from_openmesh(mesh, two.face_region, two.num_regions);
    EXPECT_NEAR(two.energy, e, 1e-9 * (1.0 + e));
    // Lloyd's local minima differ; the coarse start must not leave the faces far from the one-level minimum.
    EXPECT_LE(e, 1.5 * test::l21_energy_from_openmesh(mesh, one.face_region, one.num_regions));
}

TEST(VsaCoarse, InputsAtMostTheThresholdOrWithTooFewClustersPerRegionAreSegmentedOnTheFaces)
{
    const TriMesh mesh = build_trimesh(io::read_mesh(test::data_path("fandisk.ply")));
    VsaOptions options;
    options.regions = 30;
    const Segmentation one = segment_vsa(mesh, options);
    options.coarse_above = static_cast<int>(mesh.n_faces()); // not above
    options.coarse_clusters = 1500;
    EXPECT_EQ(segment_vsa(mesh, options).face_region, one.face_region);
    options.coarse_above = 1000;
    options.coarse_clusters = 100; // 30 regions of fewer than 8 clusters each
    EXPECT_EQ(segment_vsa(mesh, options).face_region, one.face_region);
}

TEST(VsaCoarse, MoreClustersThanAnEighthOfTheFacesAreCappedThere)
{
    const TriMesh mesh = build_trimesh(io::read_mesh(test::data_path("fandisk.ply")));
    VsaOptions options;
    options.regions = 30;
    options.coarse_above = 1000;
    options.coarse_clusters = static_cast<int>(mesh.n_faces()); // one face each: capped at faces / 8
    VsaSegmenter vsa(mesh, options);
    EXPECT_TRUE(vsa.seed_from_clusters());
    EXPECT_EQ(vsa.num_regions(), 30);
    const auto& labels = vsa.labels();
    EXPECT_EQ(static_cast<int>(std::set<int>(labels.begin(), labels.end()).size()), 30);
}

// The tries run ahead beside the current one (two threads, 25,000 faces or more) must give what one try after
// the other gives: the same labels, energy and counters.
TEST(VsaTeleports, TriedTwoAtATimeTheyGiveWhatOneAfterTheOtherGives)
{
    const TriMesh mesh = build_trimesh(io::read_mesh(test::data_path("rockerarm_40k.ply")));
    ASSERT_GE(mesh.n_faces(), 25000u);
    VsaOptions options;
    options.regions = 41;
    options.threads = 2;
    VsaSegmenter paired(mesh, options);
    paired.seed();
    paired.try_teleports(20);
    options.threads = 1;
    VsaSegmenter single(mesh, options);
    single.seed();
    for (int k = 0; k < 20; ++k)
        single.try_teleport();
    const Segmentation a = paired.result(), b = single.result();
    EXPECT_EQ(a.face_region, b.face_region);
    EXPECT_EQ(a.energy, b.energy);
    EXPECT_EQ(a.teleports_tried, b.teleports_tried);
    EXPECT_EQ(a.teleports_kept, b.teleports_kept);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_GT(a.teleports_tried, a.teleports_kept); // some tries failed: a try ahead was taken
}

} // namespace
} // namespace remesh
