// Sweeps of the whole pipeline over the real meshes of the data: every clean mesh at four spacings, every broken mesh through repair and remeshing (paper Sections 3-7; repair before Section 3).
#include "remesh/compose/pipeline.h"
#include "remesh/core/errors.h"
#include "remesh/evaluation/distance.h"
#include "remesh/evaluation/quad_quality.h"
#include "remesh/io/io.h"
#include "remesh/io/validate.h"

#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <string>
#include <vector>

using namespace remesh;

namespace {

/// The MANIFEST rows of one category (cad, organic, bad-input, scale): file names.
std::vector<std::string> manifest_files(const std::set<std::string>& categories)
{
    std::ifstream manifest(test::data_path("MANIFEST.tsv"));
    std::vector<std::string> files;
    std::string line;
    std::getline(manifest, line); // header: filename, model, category, ...
    while (std::getline(manifest, line)) {
        std::vector<std::string> cells;
        std::size_t start = 0;
        for (std::size_t tab; (tab = line.find('\t', start)) != std::string::npos; start = tab + 1)
            cells.push_back(line.substr(start, tab - start));
        cells.push_back(line.substr(start));
        if (cells.size() > 2 && categories.count(cells[2]))
            files.push_back(cells[0]);
    }
    return files;
}

/// Quads whose VERDICT scaled Jacobian is not positive.
int inverted_quads(const PolygonMesh& m)
{
    int inverted = 0;
    for (const auto& f : m.faces)
        if (f.size() == 4 &&
            eval::quad_quality({m.points[f[0]], m.points[f[1]], m.points[f[2]], m.points[f[3]]}).scaled_jacobian <= 0.0)
            ++inverted;
    return inverted;
}

/// An oriented manifold on its own indices (sheets that share a position are separate vertices).
void expect_oriented_manifold(const PolygonMesh& m, bool closed)
{
    const io::MeshDiagnosis d = io::validate(m);
    EXPECT_GT(d.faces, 0);
    EXPECT_EQ(d.non_manifold_edges, 0);
    EXPECT_EQ(d.non_manifold_vertices, 0);
    EXPECT_EQ(d.inconsistent_orientation_edges, 0);
    EXPECT_TRUE(d.orientable);
    if (closed)
        EXPECT_EQ(d.boundary_edges, 0);
    EXPECT_EQ(inverted_quads(m), 0);
}

TEST(Sweep, EveryCleanMeshAtFourSpacingsGivesAClosedManifoldWithoutInvertedQuads)
{
    const std::vector<std::string> files = manifest_files({"cad", "organic"});
    ASSERT_GE(files.size(), 10u);
    for (const std::string& file : files) {
        const PolygonMesh input = io::read_mesh(test::data_path(file));
        ASSERT_EQ(io::validate(input).boundary_edges, 0) << file << ": the sweep's meshes are closed";
        const TriMesh mesh = build_trimesh(input);
        for (int percent : {3, 4, 7, 9}) {
            SCOPED_TRACE(file + " at delta " + std::to_string(percent) + "%");
            RemeshOptions options;
            options.delta = percent / 100.0;
            const RemeshResult r = remesh::remesh(mesh, options);
            expect_oriented_manifold(r.mesh, true);
            EXPECT_NO_THROW(check_feature_edges(r.mesh, "sweep"));
        }
    }
}

TEST(Sweep, EveryBrokenMeshIsRepairedAndRemeshedCloseToItsInput)
{
    // The 202K-face dragon is measured by scripts/repair-table.
    std::vector<std::string> files = manifest_files({"bad-input"});
    ASSERT_GE(files.size(), 8u);
    for (const std::string& file : files) {
        SCOPED_TRACE(file);
        const PolygonMesh input = io::read_mesh(test::data_path(file));
        const RemeshResult r = remesh::remesh(input, RemeshOptions{});
        expect_oriented_manifold(r.mesh, false);
        const io::MeshDiagnosis before = io::validate(input);
        if (!before.is_clean_manifold())
            EXPECT_FALSE(r.repair.messages.empty()) << "repairs not listed";
        eval::DistanceOptions d;
        d.samples = 20000;
        const eval::DistanceStats distance = eval::measure_distances(r.mesh, input, d);
        EXPECT_LT(distance.percent(distance.hausdorff), 2.5);
    }
}

TEST(Sweep, EveryBrokenMeshGivesAnAllQuadOrientedManifold)
{
    // The split into quads first dissolved points of two edges: on meshes of many sheets that gave an edge a third
    // face (bad_broken_multicomp, bad_chair_soup, bad_thingi37989_nonmanifold). Known open: on these inputs some
    // quads come out inverted (scaled Jacobian <= 0; 2 to 59 a mesh), which the README lists; this test checks the
    // topology only.
    const std::vector<std::string> files = manifest_files({"bad-input"});
    ASSERT_GE(files.size(), 8u);
    for (const std::string& file : files) {
        SCOPED_TRACE(file);
        RemeshOptions options;
        options.quads_only = true;
        const RemeshResult r = remesh::remesh(io::read_mesh(test::data_path(file)), options);
        const io::MeshDiagnosis d = io::validate(r.mesh);
        EXPECT_GT(d.faces, 0);
        EXPECT_EQ(d.non_manifold_edges, 0);
        EXPECT_EQ(d.non_manifold_vertices, 0);
        EXPECT_EQ(d.inconsistent_orientation_edges, 0);
        EXPECT_TRUE(std::all_of(r.mesh.faces.begin(), r.mesh.faces.end(), [](const auto& f) { return f.size() == 4; }));
    }
}

TEST(Sweep, TheRepairedThingiAtFourSpacingsGivesAClosedManifoldWithoutInvertedQuads)
{
    // The broken mesh of most sheets (100 after the repair, thin walls, spikes, regions pinched at a vertex): at
    // these spacings its regions' meshes did not stitch (two short arcs between the same anchors, selections that
    // left holes) or a bisection left a region empty, until the refinement rounds and the sampling rule for such arcs.
    const PolygonMesh input = io::read_mesh(test::data_path("bad_thingi37989_nonmanifold.ply"));
    for (int percent : {3, 4, 7, 9}) {
        SCOPED_TRACE("delta " + std::to_string(percent) + "%");
        RemeshOptions options;
        options.delta = percent / 100.0;
        const RemeshResult r = remesh::remesh(input, options);
        expect_oriented_manifold(r.mesh, true);
    }
}

} // namespace
