// End-to-end tests of the pipeline and the quadmesh tool on small real meshes: invariants of the output (paper Section 7).
#include "remesh/compose/pipeline.h"
#include "remesh/compose/stitch.h"
#include "remesh/evaluation/projector.h"
#include "remesh/io/io.h"
#include "remesh/io/validate.h"
#include "remesh/meshing/meshing.h"

#include "test_meshes.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

using namespace remesh;

namespace {

std::string read_file(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

struct Sample {
    PolygonMesh input;
    TriMesh mesh;
    explicit Sample(const std::string& path) : input(io::read_mesh(path)), mesh(build_trimesh(input)) {}
};

/// The paper's Fan model at its Table 1 settings (30 regions, delta 5%).
const Sample& fandisk()
{
    static const Sample s(test::sample_path("fandisk.obj"));
    return s;
}

/// The paper's rocker arm (40k vertices), from data/.
const Sample& rocker_arm()
{
    static const Sample s(test::data_path("rockerarm_40k.ply"));
    return s;
}

RemeshOptions small_options()
{
    RemeshOptions o;
    o.regions = 30;
    o.delta = 0.05;
    return o;
}

std::filesystem::path temp_path(const std::string& name)
{
    return std::filesystem::temp_directory_path() / ("quadmesh_e2e_" + std::to_string(::getpid()) + "_" + name);
}

} // namespace

TEST(EndToEnd, ClosedInputGivesClosedManifoldMesh)
{
    const RemeshResult res = remesh::remesh(fandisk().mesh, small_options());
    const PolygonMesh& out = res.mesh;
    ASSERT_FALSE(out.empty());
    EXPECT_EQ(count_non_manifold_edges(out), 0);
    EXPECT_EQ(count_boundary_edges(out), 0);
    for (const auto& f : out.faces) {
        ASSERT_GE(f.size(), 3u);
        std::set<int> distinct(f.begin(), f.end());
        EXPECT_EQ(distinct.size(), f.size());
    }
    ASSERT_EQ(out.face_region.size(), out.faces.size());
}

TEST(EndToEnd, OutputIsCloseToInputAndNotFlipped)
{
    const Sample& s = fandisk();
    const RemeshResult res = remesh::remesh(s.mesh, small_options());
    const eval::SurfaceProjector projector(s.input);
    const double diag = bounding_box_diagonal(s.input.points);
    for (const Vec3& p : res.mesh.points)
        EXPECT_LT(projector.distance(p), 0.02 * diag);
    // Orientation: the Newell normal of each output face points the way of the input's normals.
    const TriMesh& m = s.mesh;
    int disagreeing = 0;
    for (const auto& f : res.mesh.faces) {
        Vec3 n = Vec3::Zero(), c = Vec3::Zero();
        for (std::size_t i = 0; i < f.size(); ++i) {
            const Vec3& a = res.mesh.points[f[i]];
            const Vec3& b = res.mesh.points[f[(i + 1) % f.size()]];
            n += a.cross(b);
            c += a;
        }
        c /= static_cast<double>(f.size());
        // The corners lie on (or very near) the input: average the input's normals where they land.
        Vec3 ref = Vec3::Zero();
        for (int v : f)
            ref += to_eigen(m.calc_face_normal(m.face_handle(projector.project(res.mesh.points[v]).face)));
        // Corners on a sharp edge may land on the far side of it, so a face counts as flipped only if it also
        // disagrees with the input's normal at the closest point to its centroid.
        const auto hit = projector.project(c);
        const Vec3 at_centroid = to_eigen(m.calc_face_normal(m.face_handle(hit.face)));
        if (n.dot(ref) < 0.0 && n.dot(at_centroid) < 0.0) {
            ++disagreeing;
            ADD_FAILURE() << "face at " << c.transpose() << " normal " << n.normalized().transpose() << " input normal "
                          << ref.transpose() << " at distance " << hit.distance / diag << " diag";
        }
    }
    EXPECT_EQ(disagreeing, 0);
}

TEST(EndToEnd, RegionsTooFarFromFlatAreSplitOnce)
{
    // With a tiny distortion limit every curved region of the fandisk is "too far from flat": one round splits
    // exactly those regions of the unsplit run, and the result is still closed and manifold.
    RemeshOptions o = small_options();
    o.experimental.max_angle_distortion = 1e-8; // the developable fandisk maps with distortions of 1e-17 to 3e-7
    o.experimental.max_flatness_splits = 0;
    const RemeshResult unsplit = remesh::remesh(fandisk().mesh, o);
    EXPECT_EQ(unsplit.regions_split_for_flatness, 0);
    int bent = 0;
    for (const RegionParam& p : unsplit.param.params)
        bent += p.angle_distortion > o.experimental.max_angle_distortion;
    ASSERT_GT(bent, 0);
    o.experimental.max_flatness_splits = 1;
    const RemeshResult split = remesh::remesh(fandisk().mesh, o);
    EXPECT_EQ(split.regions_split_for_flatness, bent);
    EXPECT_GE(split.segmentation.num_regions, unsplit.segmentation.num_regions + bent);
    EXPECT_EQ(split.param.params.size(), static_cast<std::size_t>(split.segmentation.num_regions));
    EXPECT_EQ(count_non_manifold_edges(split.mesh), 0);
    EXPECT_EQ(count_boundary_edges(split.mesh), 0);
}

TEST(EndToEnd, PairingJoinsOddFacesOfTheSameSelection)
{
    // Pairing runs after the selection: it leaves every region's curves alone, removes two odd faces
    // (triangles, pentagons) per pair it reports and one face of 6 or 8 vertices per split; the mesh stays closed
    // and manifold.
    RemeshOptions o = small_options();
    o.experimental.pair_irregular_faces = false;
    const RemeshResult off = remesh::remesh(fandisk().mesh, o);
    const RemeshResult on = remesh::remesh(fandisk().mesh, small_options());
    EXPECT_EQ(off.faces_paired, 0);
    EXPECT_EQ(off.faces_split, 0);
    ASSERT_GT(on.faces_paired, 0);
    ASSERT_EQ(on.selections.size(), off.selections.size());
    const auto odd = [](const RegionMesh2D& m) {
        return std::count_if(m.faces.begin(), m.faces.end(), [](const auto& f) { return f.size() == 3 || f.size() == 5; });
    };
    const auto even = [](const RegionMesh2D& m) {
        return std::count_if(m.faces.begin(), m.faces.end(), [](const auto& f) { return f.size() == 6 || f.size() == 8; });
    };
    long removed = 0, removed_even = 0;
    for (std::size_t r = 0; r < on.selections.size(); ++r) {
        EXPECT_EQ(on.selections[r].selected, off.selections[r].selected) << r;
        EXPECT_EQ(on.selections[r].mesh.points.size(), off.selections[r].mesh.points.size()) << r;
        removed += odd(off.selections[r].mesh) - odd(on.selections[r].mesh);
        removed_even += even(off.selections[r].mesh) - even(on.selections[r].mesh);
    }
    EXPECT_EQ(removed, 2L * on.faces_paired);
    EXPECT_EQ(removed_even, on.faces_split);
    EXPECT_EQ(count_non_manifold_edges(on.mesh), 0);
    EXPECT_EQ(count_boundary_edges(on.mesh), 0);
}

namespace {

/// The rocker arm at the paper's coarse delta (6%) and region count, one thread.
RemeshOptions rocker_arm_options()
{
    RemeshOptions o;
    o.regions = 41;
    o.delta = 0.06;
    o.threads = 1;
    return o;
}

/// Every feature edge of the mesh (there is at least one) is an edge of its faces.
void expect_feature_edges_are_edges(const PolygonMesh& mesh)
{
    std::set<std::pair<int, int>> edges;
    for (const auto& f : mesh.faces)
        for (std::size_t k = 0; k < f.size(); ++k)
            edges.insert(std::minmax(f[k], f[(k + 1) % f.size()]));
    ASSERT_FALSE(mesh.feature_edges.empty());
    for (const auto& [a, b] : mesh.feature_edges)
        EXPECT_TRUE(edges.count(std::minmax(a, b))) << a << " " << b;
}

} // namespace

TEST(EndToEnd, PairingAcrossRegionsRemovesTwoOddFacesPerPairAndKeepsFeatures)
{
    // The rocker arm at 6% has odd faces on both sides of smooth arcs. With pairing across regions, the output has
    // two odd faces fewer per reported pair and the same vertices; every feature edge is still an edge; the mesh
    // stays closed and manifold.
    RemeshOptions o = rocker_arm_options();
    o.experimental.pair_across_regions = false;
    o.experimental.reduce_defects = false; // it would merge and split faces after the pairing (tested below)
    const TriMesh& input = rocker_arm().mesh;
    const RemeshResult off = remesh::remesh(input, o);
    o.experimental.pair_across_regions = true;
    const RemeshResult on = remesh::remesh(input, o);
    EXPECT_EQ(off.faces_paired_across, 0);
    ASSERT_GT(on.faces_paired_across, 0);
    const auto odd = [](const PolygonMesh& m) {
        return std::count_if(m.faces.begin(), m.faces.end(), [](const auto& f) { return f.size() == 3 || f.size() == 5; });
    };
    EXPECT_EQ(odd(off.mesh) - odd(on.mesh), 2L * on.faces_paired_across);
    EXPECT_EQ(on.mesh.points, off.mesh.points);
    expect_feature_edges_are_edges(on.mesh);
    EXPECT_EQ(count_non_manifold_edges(on.mesh), 0);
    EXPECT_EQ(count_boundary_edges(on.mesh), 0);
}

TEST(EndToEnd, DefectReductionLowersTheIrregularCountItReportsAndKeepsTheMeshValid)
{
    // The rocker arm at 6%: the pipeline with the defect reduction equals the pipeline without it followed by
    // reduce_defects. Counted from scratch, the irregular faces plus vertices fall by what it reports; no vertex
    // moves (dissolved T-joints go); the largest valences do not grow beyond 5 (or what they were); feature edges
    // stay edges; the mesh stays closed and manifold; every new face lies within the tolerance of the input.
    RemeshOptions o = rocker_arm_options();
    o.experimental.reduce_defects = false;
    const TriMesh& input = rocker_arm().mesh;
    const RemeshResult off = remesh::remesh(input, o);
    o.experimental.reduce_defects = true;
    const RemeshResult on = remesh::remesh(input, o);
    PolygonMesh m = off.mesh;
    DefectOptions d;
    d.max_dihedral_deg = o.feature_angle_deg;
    d.max_surface_distance = o.experimental.defect_surface_tolerance * o.delta * bounding_box_diagonal(input);
    const NearSurface near_input(input, d.max_surface_distance);
    d.surface = &near_input;
    d.prefer_quads = o.experimental.defect_prefer_quads;
    const DefectResult r = reduce_defects(m, d);
    EXPECT_EQ(m.faces, on.mesh.faces);
    EXPECT_EQ(r.merges, on.defect_merges);
    EXPECT_EQ(r.splits, on.defect_splits);
    EXPECT_EQ(r.rotations, on.defect_rotations);
    EXPECT_EQ(r.shifts, on.defect_shifts);
    EXPECT_EQ(r.dissolved, on.defect_dissolved);
    ASSERT_GT(r.merges + r.splits + r.rotations + r.shifts, 0);
    // The points are the old ones without the dissolved T-joints, in their order.
    ASSERT_EQ(m.points.size() + r.vertices_removed, off.mesh.points.size());
    std::size_t k = 0;
    for (const Vec3& p : off.mesh.points)
        if (k < m.points.size() && m.points[k] == p)
            ++k;
    EXPECT_EQ(k, m.points.size());
    EXPECT_EQ(m.faces.size(), off.mesh.faces.size() + r.splits - r.merges - r.shifts); // a dissolve keeps both faces

    struct Counts { int defects = 0, max_face = 0, max_vertex = 0; };
    const auto count = [](const PolygonMesh& mesh) {
        std::vector<std::set<int>> neighbours(mesh.points.size());
        Counts c;
        for (const auto& f : mesh.faces) {
            c.defects += f.size() != 4;
            c.max_face = std::max(c.max_face, static_cast<int>(f.size()));
            for (std::size_t k = 0; k < f.size(); ++k) {
                neighbours[f[k]].insert(f[(k + 1) % f.size()]);
                neighbours[f[(k + 1) % f.size()]].insert(f[k]);
            }
        }
        for (const auto& n : neighbours) {
            c.defects += n.size() != 4;
            c.max_vertex = std::max(c.max_vertex, static_cast<int>(n.size()));
        }
        return c;
    };
    const Counts before = count(off.mesh), after = count(m);
    EXPECT_EQ(before.defects - after.defects, r.defects_removed);
    EXPECT_LE(after.max_face, std::max(before.max_face, d.max_face_size));
    EXPECT_LE(after.max_vertex, std::max(before.max_vertex, d.max_valence));
    expect_feature_edges_are_edges(m);
    EXPECT_EQ(count_non_manifold_edges(m), 0);
    EXPECT_EQ(count_boundary_edges(m), 0);

    // Every face that is new lies near the input (measured by the evaluation's AABB tree): its centroid and the
    // midpoints of its edges and diagonals.
    const std::set<std::vector<int>> old_faces(off.mesh.faces.begin(), off.mesh.faces.end());
    const eval::SurfaceProjector projector(to_polygon_mesh(input));
    int new_faces = 0;
    for (const auto& f : m.faces) {
        std::vector<int> in_old_numbers; // the faces of m use the points after the dissolved ones were dropped
        for (int v : f)
            in_old_numbers.push_back(static_cast<int>(std::find(off.mesh.points.begin(), off.mesh.points.end(), m.points[v]) - off.mesh.points.begin()));
        if (old_faces.count(in_old_numbers))
            continue;
        ++new_faces;
        Vec3 c = Vec3::Zero();
        for (int v : f)
            c += m.points[v] / static_cast<double>(f.size());
        EXPECT_LE(projector.distance(c), d.max_surface_distance * (1 + 1e-9));
        for (std::size_t i = 0; i < f.size(); ++i)
            for (std::size_t j = i + 1; j < f.size(); ++j)
                EXPECT_LE(projector.distance(0.5 * (m.points[f[i]] + m.points[f[j]])), d.max_surface_distance * (1 + 1e-9));
    }
    EXPECT_GT(new_faces, 0);

    // The lookahead's trials pay on this mesh: without them fewer defects go (recounted), and every kept trial is
    // counted.
    EXPECT_GT(r.lookahead_pairs, 0);
    DefectOptions greedy = d;
    greedy.lookahead_passes = 0;
    PolygonMesh g = off.mesh;
    const DefectResult without = reduce_defects(g, greedy);
    EXPECT_EQ(without.lookahead_pairs, 0);
    EXPECT_EQ(before.defects - count(g).defects, without.defects_removed);
    EXPECT_LT(without.defects_removed, r.defects_removed);
}

TEST(EndToEnd, BoundarySamplesAreSharedByBothRegions)
{
    // Stitching: every inner sample of an arc between two regions is a vertex of faces of both regions. Pairing
    // across regions afterwards replaces faces of two regions by quads of one (see the next test), and the defect
    // reduction merges faces of two regions, so both are off.
    RemeshOptions o = small_options();
    o.experimental.pair_across_regions = false;
    o.experimental.reduce_defects = false;
    const RemeshResult res = remesh::remesh(fandisk().mesh, o);
    std::vector<std::set<int>> regions_at(res.mesh.points.size());
    for (std::size_t f = 0; f < res.mesh.faces.size(); ++f)
        for (int v : res.mesh.faces[f])
            regions_at[v].insert(res.mesh.face_region[f]);
    for (std::size_t a = 0; a < res.graph.arcs.size(); ++a) {
        const Arc& arc = res.graph.arcs[a];
        for (int sample : res.constraints.arcs[a].samples) {
            // Constraint points keep their ids in the output up to the removal of unused points: find by position.
            const Vec3& p = res.constraints.points[sample];
            int found = -1;
            for (std::size_t v = 0; v < res.mesh.points.size() && found < 0; ++v)
                if (res.mesh.points[v] == p)
                    found = static_cast<int>(v);
            ASSERT_GE(found, 0) << "arc " << a << " sample " << sample << " is not an output vertex";
            EXPECT_TRUE(regions_at[found].count(arc.left_region));
            if (arc.right_region >= 0)
                EXPECT_TRUE(regions_at[found].count(arc.right_region));
        }
    }
}

TEST(EndToEnd, DeterministicForSeedAndThreadCount)
{
    RemeshOptions o = small_options();
    o.threads = 1;
    const PolygonMesh a = remesh::remesh(fandisk().mesh, o).mesh;
    o.threads = 2;
    const PolygonMesh b = remesh::remesh(fandisk().mesh, o).mesh;
    const PolygonMesh c = remesh::remesh(fandisk().mesh, o).mesh;
    const auto pa = temp_path("a.obj"), pb = temp_path("b.obj"), pc = temp_path("c.obj");
    io::write_mesh(a, pa);
    io::write_mesh(b, pb);
    io::write_mesh(c, pc);
    EXPECT_EQ(read_file(pa), read_file(pb));
    EXPECT_EQ(read_file(pb), read_file(pc));
    std::filesystem::remove(pa);
    std::filesystem::remove(pb);
    std::filesystem::remove(pc);
}

TEST(Tool, StrictRefusesANonManifoldInputInOneLineAndWritesNothing)
{
    const auto out = temp_path("strict.obj"), err = temp_path("strict.err");
    const std::string cmd = std::string(REMESH_QUADMESH_EXE) + " remesh " + test::data_path("bad_non_manif_hole.ply") +
                            " -o " + out.string() + " --strict --quiet 2>" + err.string();
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 1);
    EXPECT_FALSE(std::filesystem::exists(out));
    const std::string message = read_file(err.string());
    EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
    EXPECT_EQ(message.rfind("quadmesh remesh: ", 0), 0u) << message;
    EXPECT_NE(message.find("vertex"), std::string::npos) << "names the first offending element: " << message;
    std::filesystem::remove(err);
}

TEST(Tool, ReportRatesFacesWithTheEnergyRemeshMinimizesAndSaysWhich)
{
    const auto json = temp_path("energy.json");
    const std::string cmd = std::string(REMESH_QUADMESH_EXE) + " report " + test::sample_path("chassis_upright.obj") +
                            " --samples 100 --quiet --json " + json.string();
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const auto report = nlohmann::json::parse(read_file(json.string()));
    const ElementEnergyOptions& e = RemeshOptions{}.energy;
    const auto& echoed = report.at("energy_options");
    EXPECT_EQ(echoed.at("w_tri").get<double>(), e.w_tri);
    EXPECT_EQ(echoed.at("w_pent").get<double>(), e.w_pent);
    EXPECT_EQ(echoed.at("w_t").get<double>(), e.w_t);
    EXPECT_EQ(echoed.at("odd_face_offset").get<double>(), e.odd_face_offset);
    EXPECT_GT(e.odd_face_offset, 0.0); // the selection's offset, not the measure as printed
    std::filesystem::remove(json);
}

TEST(Tool, VersionIsTheProjectsAndExitsZero)
{
    const auto out = temp_path("version.txt");
    const std::string cmd = std::string(REMESH_QUADMESH_EXE) + " --version >" + out.string();
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    EXPECT_EQ(read_file(out.string()), std::string("quadmesh ") + REMESH_VERSION + "\n");
    std::filesystem::remove(out);
}

TEST(Tool, RepairWritesAnOrientedManifoldAndListsWhatItDid)
{
    const auto out = temp_path("repaired.obj"), json = temp_path("repaired.json");
    const std::string cmd = std::string(REMESH_QUADMESH_EXE) + " repair " + test::data_path("bad_non_manif_hole.ply") +
                            " -o " + out.string() + " --quiet --json " + json.string();
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const io::MeshDiagnosis before = io::validate(io::read_mesh(test::data_path("bad_non_manif_hole.ply")));
    ASSERT_GT(before.non_manifold_vertices, 0);
    const PolygonMesh m = io::read_mesh(out.string());
    const io::MeshDiagnosis d = io::validate(m);
    EXPECT_EQ(d.non_manifold_vertices, 0);
    EXPECT_EQ(d.non_manifold_edges, 0);
    EXPECT_EQ(d.inconsistent_orientation_edges, 0);
    EXPECT_EQ(d.duplicate_vertices, before.non_manifold_vertices); // one copy per pinch, kept apart in the file
    const std::string text = read_file(json.string());
    EXPECT_NE(text.find("\"points_duplicated\": " + std::to_string(before.non_manifold_vertices)), std::string::npos)
        << text.substr(0, 400);
    std::filesystem::remove(out);
    std::filesystem::remove(json);
}

TEST(Tool, RefineSegmentationRefinesTheGivenRegionsAndNeedsThem)
{
    // Two regions of three cube faces each: their meshes fold into the cube, and refining bisects them.
    const auto cube = temp_path("cube.obj"), labels = temp_path("cube-labels.txt"), out = temp_path("cube-out.obj"),
               stats = temp_path("cube.json");
    io::write_mesh(test::make_cube(12), cube.string());
    {
        std::ofstream file(labels);
        for (int face = 0; face < 6; ++face)
            for (int t = 0; t < 2 * 12 * 12; ++t)
                file << face % 2 << "\n";
    }
    const auto regions = [&](const std::string& flags) {
        const std::string cmd = std::string(REMESH_QUADMESH_EXE) + " remesh " + cube.string() + " -o " + out.string() +
                                " --delta 10% --quiet --segmentation " + labels.string() + flags + " --stats " + stats.string();
        EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
        return nlohmann::json::parse(read_file(stats.string()))["regions"].get<int>();
    };
    EXPECT_EQ(regions(""), 2);
    EXPECT_GT(regions(" --refine-segmentation"), 2);
    const std::string alone = std::string(REMESH_QUADMESH_EXE) + " remesh " + cube.string() + " -o " + out.string() +
                              " --refine-segmentation 2>/dev/null";
    const int status = std::system(alone.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << status;
    for (const auto& p : {cube, labels, out, stats})
        std::filesystem::remove(p);
}

TEST(Tool, RemeshWritesStatsJson)
{
    const auto out = temp_path("chassis.obj"), stats = temp_path("chassis.json");
    const std::string cmd = std::string(REMESH_QUADMESH_EXE) + " remesh " + test::sample_path("chassis_upright.obj") + " -o " +
                            out.string() + " --regions 20 --delta 8% --quiet --stats " + stats.string();
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const PolygonMesh m = io::read_mesh(out.string());
    const std::string json = read_file(stats.string());
    EXPECT_NE(json.find("\"output_faces\": " + std::to_string(m.faces.size())), std::string::npos);
    for (const char* key : {"segmentation_s", "constraints_s", "parametrization_s", "candidates_s", "selection_s", "compose_s",
                            "total_s", "peak_memory_mb"})
        EXPECT_NE(json.find(key), std::string::npos) << key;
    std::filesystem::remove(out);
    std::filesystem::remove(stats);
}

TEST(Tool, HelpListsWhatAUserSetsAndHelpAllTheExperimentsToo)
{
    const auto help = temp_path("help.txt"), all = temp_path("help-all.txt");
    ASSERT_EQ(std::system((std::string(REMESH_QUADMESH_EXE) + " remesh --help >" + help.string()).c_str()), 0);
    ASSERT_EQ(std::system((std::string(REMESH_QUADMESH_EXE) + " remesh --help-all >" + all.string()).c_str()), 0);
    const auto option_lines = [](const std::string& text) {
        std::vector<std::string> names;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);)
            if (line.rfind("  -", 0) == 0)
                names.push_back(line.substr(2, line.find(' ', 3) - 2));
        return names;
    };
    const std::vector<std::string> short_list = option_lines(read_file(help.string()));
    const std::vector<std::string> long_list = option_lines(read_file(all.string()));
    EXPECT_LE(short_list.size(), 22u);
    EXPECT_GT(long_list.size(), short_list.size());
    for (const std::string& name : short_list)
        EXPECT_NE(std::find(long_list.begin(), long_list.end(), name), long_list.end()) << name;
    for (const char* experiment : {"--no-pairing", "--no-defect-reduction", "--no-boundary-smoothing", "--odd-offset"}) {
        EXPECT_EQ(std::find(short_list.begin(), short_list.end(), std::string(experiment)), short_list.end()) << experiment;
        EXPECT_NE(std::find(long_list.begin(), long_list.end(), std::string(experiment)), long_list.end()) << experiment;
    }
    // Every switch that turns a step off is spelled --no-...; the earlier spellings are aliases, never listed.
    for (const char* old : {"--unpaired", "--keep-defects", "--rough-boundaries"})
        EXPECT_EQ(std::find(long_list.begin(), long_list.end(), std::string(old)), long_list.end()) << old;
    std::filesystem::remove(help);
    std::filesystem::remove(all);
}

TEST(Tool, EarlierSpellingsOfTheOffSwitchesDoWhatTheNewOnesDo)
{
    const auto a = temp_path("old.obj"), b = temp_path("new.obj");
    const std::string in = test::sample_path("chassis_upright.obj");
    ASSERT_EQ(std::system((std::string(REMESH_QUADMESH_EXE) + " remesh " + in + " -o " + a.string() +
                           " --delta 8% --unpaired --keep-defects --rough-boundaries --quiet").c_str()), 0);
    ASSERT_EQ(std::system((std::string(REMESH_QUADMESH_EXE) + " remesh " + in + " -o " + b.string() +
                           " --delta 8% --no-pairing --no-defect-reduction --no-boundary-smoothing --quiet").c_str()), 0);
    EXPECT_EQ(read_file(a.string()), read_file(b.string()));
    // ... and they do something: without them the mesh differs.
    const auto c = temp_path("default.obj");
    ASSERT_EQ(std::system((std::string(REMESH_QUADMESH_EXE) + " remesh " + in + " -o " + c.string() + " --delta 8% --quiet").c_str()), 0);
    EXPECT_NE(read_file(a.string()), read_file(c.string()));
    for (const auto& p : {a, b, c})
        std::filesystem::remove(p);
}
