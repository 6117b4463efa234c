// Tests of constraints and parametrization (paper Section 4) on real CAD meshes segmented by VSA: no flips, oriented loops, shared samples.
#include "remesh/boundary/constraints.h"
#include "remesh/boundary/graph.h"
#include "remesh/io/io.h"
#include "remesh/param/domain.h"
#include "remesh/segment/vsa.h"

#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

namespace remesh {
namespace {

struct RealCase {
    const char* file;
    int regions;
    double delta;
};

class RealMeshParam : public testing::TestWithParam<RealCase> {};

// Signed area of a domain loop's mesh-vertex polygon (the arcs' vertices at their parameter positions).
double vertex_loop_area(const DomainLoop& loop, const SegmentationGraph& graph, const RegionParam& p)
{
    auto uv = [&](int vertex) {
        const auto it = std::lower_bound(p.vertices.begin(), p.vertices.end(), vertex);
        return p.uv[it - p.vertices.begin()];
    };
    double area = 0.0;
    for (const auto& curve : loop.curves) {
        auto v = graph.arcs[curve.arc].vertices;
        if (curve.reversed)
            std::reverse(v.begin(), v.end());
        for (std::size_t i = 0; i + 1 < v.size(); ++i) {
            const Vec2 a = uv(v[i]), b = uv(v[i + 1]);
            area += 0.5 * (a.x() * b.y() - a.y() * b.x());
        }
    }
    return area;
}

TEST_P(RealMeshParam, EveryRegionMapsWithoutFlipsAndSharesItsSamples)
{
    const RealCase c = GetParam();
    const std::string path = test::data_path(c.file);
    ASSERT_TRUE(std::filesystem::exists(path)) << path << " not found (REMESH_DATA_DIR)";
    const TriMesh mesh = build_trimesh(io::read_mesh(path));
    VsaOptions vsa;
    vsa.regions = c.regions;
    const Segmentation seg = segment_vsa(mesh, vsa);
    const SegmentationGraph graph = build_segmentation_graph(mesh, seg.face_region, seg.num_regions);
    ConstraintOptions co;
    co.delta = c.delta;
    const Constraints constraints = compute_constraints(mesh, graph, co);
    const ParamResult result = parametrize_regions(mesh, seg.face_region, graph, constraints);
    ASSERT_EQ(result.params.size(), static_cast<std::size_t>(seg.num_regions));

    // arc -> the sample sequences seen by the regions using it, in the arc's own direction
    std::map<int, std::vector<std::vector<int>>> seen;
    for (int r = 0; r < seg.num_regions; ++r) {
        const RegionParam& p = result.params[r];
        EXPECT_EQ(p.flipped, 0) << "region " << r;
        for (const auto& t : p.triangles) {
            const Vec2 e1 = p.uv[t[1]] - p.uv[t[0]], e2 = p.uv[t[2]] - p.uv[t[0]];
            ASSERT_GT(e1.x() * e2.y() - e1.y() * e2.x(), 0.0) << "region " << r;
        }
        const auto& loops = result.domains[r].loops;
        ASSERT_EQ(loops.size(), graph.regions[r].loops.size());
        for (std::size_t l = 0; l < loops.size(); ++l) {
            // The boundary of the parameter triangles: the outer loop counter-clockwise, holes clockwise.
            const double area = vertex_loop_area(loops[l], graph, p);
            if (l == 0)
                EXPECT_GT(area, 0.0) << "outer loop of region " << r;
            else
                EXPECT_LT(area, 0.0) << "hole " << l << " of region " << r;
            const auto& pts = loops[l].points;
            for (std::size_t k = 0; k < loops[l].curves.size(); ++k) {
                const auto& curve = loops[l].curves[k];
                const int end = k + 1 < loops[l].curves.size() ? loops[l].curves[k + 1].first_point
                                                                : static_cast<int>(pts.size());
                std::vector<int> ids;
                for (int i = curve.first_point; i <= end; ++i)
                    ids.push_back(pts[i % pts.size()].sample);
                if (curve.reversed)
                    std::reverse(ids.begin(), ids.end());
                seen[curve.arc].push_back(ids);
            }
        }
    }
    for (std::size_t a = 0; a < graph.arcs.size(); ++a) {
        const auto& uses = seen[static_cast<int>(a)];
        const std::size_t expected = graph.arcs[a].right_region >= 0 ? 2 : 1;
        ASSERT_EQ(uses.size(), expected) << "arc " << a;
        for (const auto& ids : uses)
            EXPECT_EQ(ids, constraints.arcs[a].samples) << "arc " << a;
    }
}

INSTANTIATE_TEST_SUITE_P(Cad, RealMeshParam,
                         testing::Values(RealCase{"fandisk.ply", 30, 0.05}, RealCase{"chassis_upright.ply", 25, 0.04},
                                         RealCase{"block.ply", 30, 0.04}),
                         [](const testing::TestParamInfo<RealCase>& info) {
                             std::string name = info.param.file;
                             return name.substr(0, name.find('.'));
                         });

} // namespace
} // namespace remesh
