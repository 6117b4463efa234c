// Tests of the VSA segmentation with L2,1 and tentative teleporting (paper Section 3).
#include "remesh/core/errors.h"
#include "remesh/io/io.h"
#include "remesh/segment/topology.h"
#include "remesh/segment/vsa.h"
#include "reference_energy.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

namespace remesh {
namespace {

void expect_partition(const TriMesh& mesh, const Segmentation& s)
{
    ASSERT_EQ(s.face_region.size(), mesh.n_faces());
    std::vector<int> count(s.num_regions, 0);
    for (int r : s.face_region) {
        ASSERT_GE(r, 0);
        ASSERT_LT(r, s.num_regions);
        ++count[r];
    }
    for (int r = 0; r < s.num_regions; ++r)
        EXPECT_GT(count[r], 0) << "region " << r << " is empty";
}

void expect_disks(const TriMesh& mesh, const Segmentation& s)
{
    const auto topology = region_topology(mesh, s.face_region, s.num_regions);
    for (int r = 0; r < s.num_regions; ++r)
        EXPECT_TRUE(topology[r].is_disk_with_holes())
            << "region " << r << ": components " << topology[r].components << ", loops " << topology[r].boundary_loops
            << ", genus " << topology[r].genus;
}

TEST(Vsa, CubeGivesItsSixFacesWithZeroEnergy)
{
    const TriMesh mesh = build_trimesh(test::make_cube(4, 3.0));
    VsaOptions options;
    options.regions = 6;
    const Segmentation s = segment_vsa(mesh, options);
    ASSERT_EQ(s.num_regions, 6);
    EXPECT_NEAR(s.energy, 0.0, 1e-12);
    EXPECT_NEAR(l21_energy(mesh, s.face_region, s.num_regions), 0.0, 1e-12);
    // Every region is exactly the faces of one cube side: one normal per region, six different normals.
    std::vector<std::set<std::tuple<long, long, long>>> normals(6);
    for (auto f : mesh.faces()) {
        const auto n = mesh.calc_face_normal(f);
        normals[s.face_region[f.idx()]].insert({std::lround(n[0]), std::lround(n[1]), std::lround(n[2])});
    }
    std::set<std::tuple<long, long, long>> all;
    for (const auto& n : normals) {
        EXPECT_EQ(n.size(), 1u);
        all.insert(n.begin(), n.end());
    }
    EXPECT_EQ(all.size(), 6u);
    expect_disks(mesh, s);
}

TEST(Vsa, PlanarSquareIsOneDisk)
{
    const TriMesh mesh = build_trimesh(test::make_grid(12, 9, 2.0, 1.5));
    VsaOptions options;
    options.regions = 1;
    const Segmentation s = segment_vsa(mesh, options);
    ASSERT_EQ(s.num_regions, 1);
    EXPECT_NEAR(s.energy, 0.0, 1e-12);
    const auto t = region_topology(mesh, s.face_region, 1)[0];
    EXPECT_EQ(t.components, 1);
    EXPECT_EQ(t.boundary_loops, 1);
    EXPECT_EQ(t.genus, 0);
    EXPECT_EQ(t.euler, 1);
}

TEST(Vsa, CylinderWithoutCapsIsCutIntoDisks)
{
    const TriMesh mesh = build_trimesh(test::make_cylinder(48, 10, 1.0, 1.0));
    for (int regions : {1, 2, 3}) {
        VsaOptions options;
        options.regions = regions;
        const Segmentation s = segment_vsa(mesh, options);
        expect_partition(mesh, s);
        const auto topology = region_topology(mesh, s.face_region, s.num_regions);
        for (int r = 0; r < s.num_regions; ++r) {
            EXPECT_TRUE(topology[r].is_disk_with_holes());
            EXPECT_EQ(topology[r].boundary_loops, 1) << "S = " << regions << ": region " << r << " wraps around the axis";
        }
        if (regions == 1)
            EXPECT_GE(s.regions_split, 1);
    }
}

TEST(Vsa, ClosedAndHandleRegionsAreSplit)
{
    for (const auto& input : {test::make_sphere(12), test::make_torus(40, 16)}) {
        const TriMesh mesh = build_trimesh(input);
        VsaOptions options;
        options.regions = 1;
        const Segmentation s = segment_vsa(mesh, options);
        expect_partition(mesh, s);
        expect_disks(mesh, s);
        EXPECT_GE(s.num_regions, 2);
    }
}

// The largest angle (degrees) between a face normal and its region's proxy, over all regions.
double largest_normal_deviation(const TriMesh& mesh, const Segmentation& s)
{
    double worst = 0.0;
    for (auto f : mesh.faces()) {
        const Vec3 n = to_eigen(mesh.calc_face_normal(f)).normalized();
        const Vec3& proxy = s.proxy_normals[s.face_region[f.idx()]];
        worst = std::max(worst, std::acos(std::clamp(n.dot(proxy), -1.0, 1.0)) * 180.0 / std::numbers::pi);
    }
    return worst;
}

TEST(Vsa, RegionsWhoseNormalsSpreadTooFarAreSplit)
{
    // Two regions on a sphere are two caps of about 90 degrees; with a limit of 50 degrees they are split
    // until no face is further than that from its proxy, without the limit they stay two.
    const TriMesh mesh = build_trimesh(test::make_sphere(16));
    VsaOptions options;
    options.regions = 2;
    const Segmentation loose = segment_vsa(mesh, options);
    EXPECT_EQ(loose.num_regions, 2);
    EXPECT_GT(largest_normal_deviation(mesh, loose), 50.0);
    options.max_normal_deviation_deg = 50.0;
    const Segmentation tight = segment_vsa(mesh, options);
    expect_partition(mesh, tight);
    expect_disks(mesh, tight);
    EXPECT_GT(tight.num_regions, 2);
    EXPECT_LE(largest_normal_deviation(mesh, tight), 50.0);
}

TEST(Vsa, SplittingARegionKeepsTheOthers)
{
    // A sphere in four VSA regions; splitting region 1 gives it a new neighbour region and leaves the rest alone.
    const TriMesh mesh = build_trimesh(test::make_sphere(16));
    VsaOptions options;
    options.regions = 4;
    const Segmentation before = segment_vsa(mesh, options);
    ASSERT_EQ(before.num_regions, 4);
    const int split = 1;
    const std::vector<int> regions{split};
    const Segmentation after = split_regions(mesh, before, regions, options);
    expect_partition(mesh, after);
    expect_disks(mesh, after);
    ASSERT_EQ(after.num_regions, 5);
    EXPECT_EQ(after.regions_split, before.regions_split + 1);
    int kept = 0, moved = 0;
    for (std::size_t f = 0; f < before.face_region.size(); ++f) {
        if (before.face_region[f] != split)
            EXPECT_EQ(after.face_region[f], before.face_region[f]) << "face " << f;
        else {
            EXPECT_TRUE(after.face_region[f] == split || after.face_region[f] == 4) << "face " << f;
            kept += after.face_region[f] == split;
            moved += after.face_region[f] == 4;
        }
    }
    EXPECT_GT(kept, 0);
    EXPECT_GT(moved, 0);
    EXPECT_NEAR(after.energy, l21_energy(mesh, after.face_region, after.num_regions), 1e-9 * (1.0 + after.energy));

    const std::vector<int> unknown{7};
    EXPECT_THROW(split_regions(mesh, before, unknown, options), InvalidInput);
    Segmentation short_labels = before;
    short_labels.face_region.pop_back();
    EXPECT_THROW(split_regions(mesh, short_labels, regions, options), InvalidInput);
}

TEST(Vsa, BisectingAFlatRegionHalvesItAcrossItsLongSide)
{
    // A flat 4 x 1 strip as one region: every normal is the same, so only geometry can cut it. The cut runs
    // across the long side through the area centroid: each half lies on one side of x = 2 and has half the area.
    const TriMesh mesh = build_trimesh(test::make_grid(16, 4, 4.0, 1.0));
    Segmentation one;
    one.face_region.assign(mesh.n_faces(), 0);
    one.num_regions = 1;
    const std::vector<int> regions{0};
    const Segmentation halves = bisect_regions(mesh, one, regions);
    ASSERT_EQ(halves.num_regions, 2);
    expect_partition(mesh, halves);
    expect_disks(mesh, halves);
    double area[2] = {0, 0};
    for (auto f : mesh.faces()) {
        const int r = halves.face_region[f.idx()];
        const double x = mesh.calc_face_centroid(f)[0];
        EXPECT_TRUE(r == 0 ? x < 2.0 : x > 2.0) << "face " << f.idx() << " at x = " << x << " in region " << r;
        area[r] += mesh.calc_face_area(f);
    }
    EXPECT_NEAR(area[0], 2.0, 1e-9);
    EXPECT_NEAR(area[1], 2.0, 1e-9);
    EXPECT_THROW(bisect_regions(mesh, one, std::vector<int>{3}), InvalidInput);
}

// Faces with exactly one neighbour in their own region and two in one other region (teeth).
int count_teeth(const TriMesh& mesh, const std::vector<int>& labels)
{
    int teeth = 0;
    for (auto f : mesh.faces()) {
        std::map<int, int> around;
        for (auto g : mesh.ff_range(f))
            ++around[labels[g.idx()]];
        const int own = labels[f.idx()];
        bool tooth = around[own] == 1;
        bool two_other = false;
        for (const auto& [r, n] : around)
            two_other |= r != own && n == 2;
        teeth += tooth && two_other;
    }
    return teeth;
}

int count_region_boundary_edges(const TriMesh& mesh, const std::vector<int>& labels)
{
    int n = 0;
    for (auto e : mesh.edges())
        if (!mesh.is_boundary(e))
            n += labels[mesh.face_handle(mesh.halfedge_handle(e, 0)).idx()] !=
                 labels[mesh.face_handle(mesh.halfedge_handle(e, 1)).idx()];
    return n;
}

TEST(Vsa, SmoothingRemovesTheTeethOfAPlanarBoundary)
{
    // A flat grid cut at x = 0.5, with a triangle along the cut given to the other side in every other row: the
    // smoothed labeling has no teeth, a shorter boundary, and both regions connected.
    const TriMesh mesh = build_trimesh(test::make_grid(12, 12));
    std::vector<int> labels(mesh.n_faces());
    for (auto f : mesh.faces())
        labels[f.idx()] = to_eigen(mesh.calc_face_centroid(f)).x() < 0.5 ? 0 : 1;
    // The triangles right of the cut with an edge on it (centroid at x = 0.5 + h/3) in every other row.
    const double h = 1.0 / 12;
    for (auto f : mesh.faces()) {
        const Vec3 c = to_eigen(mesh.calc_face_centroid(f));
        if (std::abs(c.x() - (0.5 + h / 3)) < 1e-9 && static_cast<int>(c.y() / h) % 2 == 0)
            labels[f.idx()] = 0;
    }
    ASSERT_GT(count_teeth(mesh, labels), 0);
    VsaOptions options;
    options.regions = 2;
    VsaSegmenter vsa(mesh, options);
    vsa.assign(labels, 2);
    EXPECT_GT(vsa.smooth_boundaries(), 0);
    const Segmentation s = vsa.result();
    expect_partition(mesh, s);
    expect_disks(mesh, s);
    EXPECT_EQ(count_teeth(mesh, s.face_region), 0);
    EXPECT_LT(count_region_boundary_edges(mesh, s.face_region), count_region_boundary_edges(mesh, labels));
    EXPECT_NEAR(s.energy, test::l21_energy_from_openmesh(mesh, s.face_region, 2), 1e-9);
}

TEST(Vsa, SmoothingMovesNoFaceToAProxyItFitsWorse)
{
    // On a sphere with the deviation allowance at zero, a face only moves to a region whose proxy is at
    // least as close to its normal as its own region's (proxies of the unsmoothed labeling, recomputed here).
    const TriMesh mesh = build_trimesh(test::make_sphere(16));
    VsaOptions options;
    options.regions = 8;
    options.smooth_boundaries = false;
    const Segmentation rough = segment_vsa(mesh, options);
    std::vector<Vec3> proxy(rough.num_regions, Vec3::Zero());
    for (auto f : mesh.faces())
        proxy[rough.face_region[f.idx()]] += mesh.calc_face_area(f) * to_eigen(mesh.calc_face_normal(f));
    for (Vec3& p : proxy)
        p.normalize();
    options.smooth_max_deviation_deg = 0.0;
    VsaSegmenter vsa(mesh, options);
    vsa.assign(rough.face_region, rough.num_regions);
    const int moved = vsa.smooth_boundaries();
    const std::vector<int>& smooth = vsa.labels();
    int changed = 0;
    for (auto f : mesh.faces()) {
        const int a = rough.face_region[f.idx()], b = smooth[f.idx()];
        if (a == b)
            continue;
        ++changed;
        const Vec3 n = to_eigen(mesh.calc_face_normal(f));
        EXPECT_LE((n - proxy[b]).squaredNorm(), (n - proxy[a]).squaredNorm() + 1e-9) << "face " << f.idx();
    }
    EXPECT_GT(changed, 0);
    EXPECT_LE(changed, moved); // a face may move twice
    EXPECT_EQ(vsa.result().faces_smoothed, moved);
}

TEST(Vsa, RegionTopologyOfKnownSurfaces)
{
    // Whole surfaces as one region: V - E + F and the loops are those of the surface itself.
    const TriMesh cylinder = build_trimesh(test::make_cylinder(16, 4));
    const auto c = region_topology(cylinder, std::vector<int>(cylinder.n_faces(), 0), 1)[0];
    EXPECT_EQ(c.euler, 0);
    EXPECT_EQ(c.boundary_loops, 2);
    EXPECT_EQ(c.genus, 0);
    const TriMesh torus = build_trimesh(test::make_torus(12, 8));
    const auto t = region_topology(torus, std::vector<int>(torus.n_faces(), 0), 1)[0];
    EXPECT_EQ(t.euler, 0);
    EXPECT_EQ(t.boundary_loops, 0);
    EXPECT_EQ(t.genus, 1);
    EXPECT_FALSE(t.is_disk_with_holes());
}

// The largest number of fans (runs of consecutive faces around a vertex) that one region has at a vertex.
int most_fans_of_a_region(const TriMesh& mesh, const std::vector<int>& labels)
{
    int most = 0;
    for (auto v : mesh.vertices()) {
        std::vector<int> ring; // labels around v in order; -1 for the gap of a boundary vertex
        for (auto h : mesh.vih_range(v)) {
            const auto f = mesh.face_handle(h);
            ring.push_back(f.is_valid() ? labels[f.idx()] : -1);
        }
        std::map<int, int> runs;
        const int n = static_cast<int>(ring.size());
        for (int i = 0; i < n; ++i)
            if (ring[i] >= 0 && (n == 1 || ring[i] != ring[(i + n - 1) % n]))
                most = std::max(most, ++runs[ring[i]]);
    }
    return most;
}

// Connected parts of each region through shared edges, by a flood of its own.
std::vector<int> parts_per_region(const TriMesh& mesh, const std::vector<int>& labels, int regions)
{
    std::vector<int> parts(regions, 0), seen(mesh.n_faces(), 0);
    for (auto f0 : mesh.faces()) {
        if (seen[f0.idx()])
            continue;
        ++parts[labels[f0.idx()]];
        std::vector<TriMesh::FaceHandle> stack{f0};
        seen[f0.idx()] = 1;
        while (!stack.empty()) {
            const auto f = stack.back();
            stack.pop_back();
            for (auto g : mesh.ff_range(f))
                if (!seen[g.idx()] && labels[g.idx()] == labels[f.idx()]) {
                    seen[g.idx()] = 1;
                    stack.push_back(g);
                }
        }
    }
    return parts;
}

// A flat 6 x 6 grid whose region 1 is two cells touching diagonally at the centre: region 0 around them is one
// piece but touches itself at the centre (two fans there), and region 1 is two pieces.
std::vector<int> pinched_labels(const TriMesh& mesh)
{
    std::vector<int> labels(mesh.n_faces(), 0);
    for (auto f : mesh.faces()) {
        const Vec3 c = to_eigen(mesh.calc_face_centroid(f));
        const int i = static_cast<int>(c.x() * 6), j = static_cast<int>(c.y() * 6);
        if ((i == 2 && j == 2) || (i == 3 && j == 3))
            labels[f.idx()] = 1;
    }
    return labels;
}

TEST(Vsa, RegionTopologyCountsPinchedVertices)
{
    const TriMesh mesh = build_trimesh(test::make_grid(6, 6));
    const std::vector<int> labels = pinched_labels(mesh);
    ASSERT_EQ(most_fans_of_a_region(mesh, labels), 2);
    const auto t = region_topology(mesh, labels, 2);
    EXPECT_EQ(t[0].components, 1);
    EXPECT_EQ(t[0].pinched_vertices, 1);
    EXPECT_EQ(t[1].components, 2);
    const auto whole = region_topology(mesh, std::vector<int>(mesh.n_faces(), 0), 1)[0];
    EXPECT_EQ(whole.pinched_vertices, 0);
}

TEST(Vsa, SplittingLeavesNoRegionInPieces)
{
    // A region in six pieces: a flood from two seeds reaches two of them, and the others must become regions of
    // their own rather than stay with the label.
    const TriMesh mesh = build_trimesh(test::make_grid(6, 6));
    VsaOptions options;
    options.regions = 2;
    VsaSegmenter vsa(mesh, options);
    std::vector<int> labels(mesh.n_faces(), 0); // region 1: the diagonal cells (i, i), pieces that meet at corners
    for (auto f : mesh.faces()) {
        const Vec3 c = to_eigen(mesh.calc_face_centroid(f));
        if (static_cast<int>(c.x() * 6) == static_cast<int>(c.y() * 6))
            labels[f.idx()] = 1;
    }
    ASSERT_EQ(parts_per_region(mesh, labels, 2)[1], 6);
    vsa.assign(labels, 2);
    vsa.split_non_disks();
    const Segmentation s = vsa.result();
    expect_partition(mesh, s);
    for (int parts : parts_per_region(mesh, s.face_region, s.num_regions))
        EXPECT_EQ(parts, 1);
    EXPECT_NEAR(s.energy, test::l21_energy_from_openmesh(mesh, s.face_region, s.num_regions), 1e-9);
}

TEST(Vsa, RealMeshIsPartitionedIntoDisksWithTheReportedEnergy)
{
    const TriMesh mesh = build_trimesh(io::read_mesh(test::data_path("fandisk.ply")));
    VsaOptions options;
    options.regions = 30;
    options.max_teleports = 4;
    const Segmentation s = segment_vsa(mesh, options);
    expect_partition(mesh, s);
    expect_disks(mesh, s);
    EXPECT_GE(s.num_regions, 30);
    EXPECT_GE(s.teleports_tried, s.teleports_kept);
    const double e = test::l21_energy_from_openmesh(mesh, s.face_region, s.num_regions);
    EXPECT_NEAR(s.energy, e, 1e-9 * (1.0 + e));
    EXPECT_NEAR(l21_energy(mesh, s.face_region, s.num_regions), e, 1e-9 * (1.0 + e));
}

TEST(Vsa, DeterministicForASeed)
{
    const TriMesh mesh = build_trimesh(test::make_sphere(16));
    VsaOptions options;
    options.regions = 9;
    options.max_teleports = 3;
    options.seed = 7;
    const Segmentation a = segment_vsa(mesh, options);
    const Segmentation b = segment_vsa(mesh, options);
    EXPECT_EQ(a.face_region, b.face_region);
    EXPECT_EQ(a.energy, b.energy);
}

TEST(Vsa, TeleportsAndRelaxationNeverRaiseTheEnergy)
{
    const TriMesh mesh = build_trimesh(io::read_mesh(test::data_path("fandisk.ply")));
    VsaOptions options;
    options.regions = 20;
    VsaSegmenter vsa(mesh, options);
    vsa.seed();
    for (int k = 0; k < 4; ++k) {
        const double before = vsa.energy();
        const int regions = vsa.num_regions();
        vsa.try_teleport();
        EXPECT_LE(vsa.energy(), before);
        EXPECT_EQ(vsa.num_regions(), regions);
        EXPECT_NEAR(vsa.energy(), l21_energy(mesh, vsa.labels(), vsa.num_regions()), 1e-9);
    }
    const double before = vsa.energy();
    vsa.relax(50);
    EXPECT_LE(vsa.energy(), before);
}

TEST(Vsa, SeveralComponentsGetTheirOwnRegions)
{
    const TriMesh mesh = build_trimesh(test::make_union(test::make_cube(3), test::make_cube(3), Vec3(2.0, 0.0, 0.0)));
    VsaOptions options;
    options.regions = 12;
    const Segmentation s = segment_vsa(mesh, options);
    ASSERT_EQ(s.num_regions, 12);
    EXPECT_NEAR(s.energy, 0.0, 1e-12);
    options.regions = 1; // fewer regions than components: one per component
    const Segmentation t = segment_vsa(mesh, options);
    EXPECT_GE(t.num_regions, 2);
    expect_disks(mesh, t);
}

TEST(Vsa, ToleranceChoosesTheRegionCount)
{
    const TriMesh mesh = build_trimesh(test::make_sphere(16));
    VsaOptions options;
    options.tolerance = 0.01;
    options.split_non_disks = false;
    const Segmentation s = segment_vsa(mesh, options);
    double area = 0.0;
    for (auto f : mesh.faces())
        area += mesh.calc_face_area(f);
    EXPECT_LE(s.energy, options.tolerance * area);
    EXPECT_GT(s.num_regions, 1);
}

TEST(Vsa, ToleranceStopsAtTheRegionCap)
{
    // A tolerance that no segmentation of a sphere into a few regions reaches: the cap decides, and the
    // energy stays above the tolerance (the cap, not the tolerance, stopped it).
    const TriMesh mesh = build_trimesh(test::make_sphere(16));
    VsaOptions options;
    options.tolerance = 1e-9;
    options.max_regions = 7;
    options.split_non_disks = false;
    const Segmentation s = segment_vsa(mesh, options);
    EXPECT_EQ(s.num_regions, 7);
    double area = 0.0;
    for (auto f : mesh.faces())
        area += mesh.calc_face_area(f);
    EXPECT_GT(s.energy, options.tolerance * area);
}

TEST(Vsa, BadRequestsAreInvalidInput)
{
    const TriMesh mesh = build_trimesh(test::make_grid(2, 2)); // 8 faces
    VsaOptions options;
    options.regions = 9;
    EXPECT_THROW(segment_vsa(mesh, options), InvalidInput);
    options.regions = 0;
    EXPECT_THROW(segment_vsa(mesh, options), InvalidInput);
    options.regions = -3;
    EXPECT_THROW(segment_vsa(mesh, options), InvalidInput);
    options.regions = 8; // exactly one face per region is allowed
    EXPECT_EQ(segment_vsa(mesh, options).num_regions, 8);
    EXPECT_THROW(l21_energy(mesh, std::vector<int>(3, 0), 1), InvalidInput);
    EXPECT_THROW(l21_energy(mesh, std::vector<int>(8, 1), 1), InvalidInput);
}

} // namespace
} // namespace remesh
