// End-to-end tests of remeshing results as Catmull-Clark control cages: no cracks at T-joints, feature edges through files, creases, fitting, the tool.
#include "remesh/compose/pipeline.h"
#include "remesh/evaluation/distance.h"
#include "remesh/evaluation/features.h"
#include "remesh/evaluation/projector.h"
#include "remesh/evaluation/quad_quality.h"
#include "remesh/io/io.h"
#include "remesh/subdiv/creases.h"
#include "remesh/subdiv/fit.h"
#include "remesh/subdiv/subdiv.h"

#include "test_meshes.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>

using namespace remesh;

namespace {

struct Remeshed {
    PolygonMesh input;
    PolygonMesh cage;
};

/// The fandisk sample remeshed at the paper's Table 1 settings (30 regions, delta 5%).
const Remeshed& fandisk()
{
    static const Remeshed r = [] {
        Remeshed out;
        out.input = io::read_mesh(test::sample_path("fandisk.obj"));
        RemeshOptions o;
        o.regions = 30;
        o.delta = 0.05;
        out.cage = remesh::remesh(build_trimesh(out.input), o).mesh;
        return out;
    }();
    return r;
}

std::filesystem::path temp_path(const std::string& name)
{
    return std::filesystem::temp_directory_path() / ("quadmesh_cage_" + std::to_string(::getpid()) + "_" + name);
}

using Edge = std::array<int, 2>;

std::map<Edge, int> directed_edges(const PolygonMesh& m)
{
    std::map<Edge, int> d;
    for (const auto& f : m.faces)
        for (std::size_t i = 0; i < f.size(); ++i)
            ++d[{f[i], f[(i + 1) % f.size()]}];
    return d;
}

/// Every edge is used exactly once in each direction: closed, manifold along edges, consistently oriented.
bool closed_and_oriented(const PolygonMesh& m)
{
    const auto d = directed_edges(m);
    for (const auto& [e, n] : d) {
        const auto back = d.find({e[1], e[0]});
        if (n != 1 || back == d.end() || back->second != 1)
            return false;
    }
    return true;
}

/// Face corners whose angle is above 160 degrees: vertices on a straight side of the face (T-joints).
int straight_corners(const PolygonMesh& m)
{
    int count = 0;
    for (const auto& f : m.faces)
        for (std::size_t i = 0; i < f.size(); ++i) {
            const Vec3& v = m.points[f[i]];
            const Vec3 a = (m.points[f[(i + f.size() - 1) % f.size()]] - v).normalized();
            const Vec3 b = (m.points[f[(i + 1) % f.size()]] - v).normalized();
            count += a.dot(b) < std::cos(160.0 * std::numbers::pi / 180.0);
        }
    return count;
}

std::set<Edge> undirected(const std::vector<Edge>& edges)
{
    std::set<Edge> s;
    for (const auto& [a, b] : edges)
        s.insert({std::min(a, b), std::max(a, b)});
    return s;
}

SubdivResult limit_surface(const PolygonMesh& cage, bool creases, int levels = 3)
{
    SubdivOptions o;
    o.levels = levels;
    o.limit = true;
    o.sharp.creases = creases;
    return subdivide(cage, o);
}

} // namespace

TEST(RemeshedCage, TJointsOfTheRemesherLeaveNoCrack)
{
    const PolygonMesh& cage = fandisk().cage;
    ASSERT_GT(straight_corners(cage), 0) << "the remesher's result has no T-joint to test";
    ASSERT_TRUE(closed_and_oriented(cage));
    EXPECT_NO_THROW(validate_cage(cage));
    for (const bool creases : {false, true}) {
        const SubdivResult r = limit_surface(cage, creases);
        EXPECT_TRUE(closed_and_oriented(r.mesh)) << "creases " << creases;
        EXPECT_TRUE(r.warnings.empty());
        for (const auto& f : r.mesh.faces)
            ASSERT_EQ(f.size(), 4u);
        // An n-gon of the cage becomes n quads at level 1, each then split into 4 per level.
        std::size_t corners = 0;
        for (const auto& f : cage.faces)
            corners += f.size();
        EXPECT_EQ(r.mesh.num_faces(), corners * 16);
    }
}

TEST(RemeshedCage, FeatureEdgesSurviveObjAndPlyFiles)
{
    const PolygonMesh& cage = fandisk().cage;
    ASSERT_FALSE(cage.feature_edges.empty());
    const auto expected = undirected(cage.feature_edges);
    for (const std::string ext : {".obj", ".ply"}) {
        const auto path = temp_path("features" + ext);
        io::write_mesh(cage, path.string());
        const PolygonMesh back = io::read_mesh(path.string());
        std::filesystem::remove(path);
        EXPECT_EQ(undirected(back.feature_edges), expected) << ext;
        EXPECT_EQ(limit_surface(back, true, 1).crease_edges, static_cast<int>(expected.size())) << ext;
    }
}

TEST(RemeshedCage, CreasesKeepTheSharpEdgesOfTheInput)
{
    const Remeshed& r = fandisk();
    const auto smooth = eval::measure_features(limit_surface(r.cage, false).mesh, r.input);
    const auto creased = eval::measure_features(limit_surface(r.cage, true).mesh, r.input);
    ASSERT_GT(creased.sharp_edges, 0u);
    EXPECT_GT(creased.share_percent(), smooth.share_percent());
    EXPECT_GE(creased.share_percent(), 90.0); // the target for the fandisk
}

TEST(RemeshedCage, DetectedCreasesIncludeTheRecordedOnesMostly)
{
    // The remesher records the arcs on sharp features; detection from the input finds (nearly) all of
    // their edges again, plus the fading parts the arcs' mean angle missed.
    const Remeshed& r = fandisk();
    const auto recorded = undirected(r.cage.feature_edges);
    const auto detected = undirected(detect_feature_edges(r.cage, r.input));
    std::size_t found = 0;
    for (const auto& e : recorded)
        found += detected.count(e);
    EXPECT_GE(found * 10, recorded.size() * 9) << found << " of " << recorded.size();
}

TEST(RemeshedCage, FittingBringsTheLimitSurfaceCloser)
{
    const Remeshed& r = fandisk();
    PolygonMesh cage = r.cage;
    add_detected_feature_edges(cage, r.input);
    const eval::SurfaceProjector projector(r.input);
    FitOptions o;
    o.sample_levels = 2; // a third of the default's work; the property does not depend on the sample level
    const FitResult fit =
        fit_cage(cage, [&](const Vec3& p) { return projector.closest_point(p); }, surface_points(r.input), o);
    EXPECT_LT(fit.after.mean, fit.before.mean);
    eval::DistanceOptions d;
    d.samples = 20000;
    const double before = eval::measure_distances(limit_surface(cage, true).mesh, r.input, d).hausdorff;
    const double after = eval::measure_distances(limit_surface(fit.cage, true).mesh, r.input, d).hausdorff;
    EXPECT_LT(after, before);
    EXPECT_EQ(fit.cage.faces, cage.faces);
    EXPECT_EQ(fit.cage.feature_edges, cage.feature_edges);
    // The fitted cage has no folded quad (VERDICT's scaled Jacobian, as the evaluation computes it), and its
    // creased limit surface still follows the fandisk's sharp edges.
    for (std::size_t f = 0; f < fit.cage.num_faces(); ++f) {
        const auto& q = fit.cage.faces[f];
        if (q.size() == 4)
            EXPECT_GT(eval::quad_quality({fit.cage.points[q[0]], fit.cage.points[q[1]], fit.cage.points[q[2]],
                                          fit.cage.points[q[3]]})
                          .scaled_jacobian,
                      0.0)
                << "quad " << f;
    }
    EXPECT_EQ(fit.shape_after.folded_quads, 0);
    EXPECT_GE(eval::measure_features(limit_surface(fit.cage, true).mesh, r.input).share_percent(), 90.0);
}

TEST(RemeshedCage, ToolWritesTheLimitSurfaceAndTheCage)
{
    const auto limit = temp_path("limit.obj"), cage = temp_path("cage.ply");
    const std::string exe = REMESH_QUADMESH_EXE;
    const std::string cmd = exe + " remesh " + test::sample_path("fandisk.obj") + " -o " + limit.string() +
                            " --regions 30 --delta 5% --subdiv 2 --cage " + cage.string() + " --fit --quiet";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const PolygonMesh l = io::read_mesh(limit.string()), c = io::read_mesh(cage.string());
    EXPECT_TRUE(closed_and_oriented(l));
    EXPECT_FALSE(c.feature_edges.empty());
    std::size_t corners = 0;
    for (const auto& f : c.faces)
        corners += f.size();
    EXPECT_EQ(l.num_faces(), corners * 4);
    // The cage file refines to the same limit surface with `quadmesh subdiv`.
    const auto again = temp_path("again.obj");
    const std::string sub = exe + " subdiv " + cage.string() + " -o " + again.string() + " --levels 2 --limit --creases --quiet";
    ASSERT_EQ(std::system(sub.c_str()), 0) << sub;
    const PolygonMesh a = io::read_mesh(again.string());
    ASSERT_EQ(a.num_vertices(), l.num_vertices());
    for (std::size_t v = 0; v < a.num_vertices(); ++v)
        EXPECT_NEAR((a.points[v] - l.points[v]).norm(), 0.0, 1e-9 * bounding_box_diagonal(l.points));
    for (const auto& p : {limit, cage, again})
        std::filesystem::remove(p);

    const std::string bad = exe + " remesh " + test::sample_path("fandisk.obj") + " -o " + limit.string() +
                            " --cage " + cage.string() + " --quiet 2>/dev/null";
    EXPECT_NE(std::system(bad.c_str()), 0);
    EXPECT_FALSE(std::filesystem::exists(limit));
}
