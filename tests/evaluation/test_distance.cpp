// Tests of the approximation error: zero against itself, the translation length against translated copies, parallel planes.
#include "remesh/evaluation/distance.h"
#include "remesh/evaluation/projector.h"

#include "remesh/core/errors.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace remesh;
using namespace remesh::eval;

namespace {

PolygonMesh translated(PolygonMesh m, const Vec3& t)
{
    for (Vec3& p : m.points)
        p += t;
    return m;
}

DistanceOptions few_samples(std::size_t n = 4000)
{
    DistanceOptions o;
    o.samples = n;
    return o;
}

} // namespace

TEST(Distance, MeshAgainstItselfIsZero)
{
    const PolygonMesh m = test::make_sphere(12, 3.0);
    const DistanceStats d = measure_distances(m, m, few_samples());
    EXPECT_NEAR(d.hausdorff, 0.0, 1e-9);
    EXPECT_NEAR(d.result_to_reference.mean, 0.0, 1e-9);
    EXPECT_NEAR(d.reference_to_result.rms, 0.0, 1e-9);
    EXPECT_NEAR(d.diagonal, std::sqrt(3.0) * 6.0, 1e-9);
}

TEST(Distance, ParallelPlanesAtDistanceOne)
{
    // Two grids of different resolution, one above the other at height 1: every point is at distance 1
    // from the other plane (its foot point lies inside the other grid).
    const PolygonMesh low = test::make_grid(7, 5, 4.0, 3.0, true);
    const PolygonMesh high = translated(test::make_grid(3, 11, 4.0, 3.0), Vec3(0, 0, 1));
    const DistanceStats d = measure_distances(high, low, few_samples());
    for (const OneSidedDistance* s : {&d.result_to_reference, &d.reference_to_result}) {
        EXPECT_NEAR(s->max, 1.0, 1e-12);
        EXPECT_NEAR(s->mean, 1.0, 1e-12);
        EXPECT_NEAR(s->rms, 1.0, 1e-12);
    }
    EXPECT_NEAR(d.percent(d.hausdorff), 100.0 / 5.0, 1e-9); // diagonal of the 4 x 3 rectangle is 5
}

TEST(Distance, TranslatedSphereHausdorffIsTranslation)
{
    // Every point of the copy is within |t| of the original (p - t lies on it), and the pole of the copy
    // moved along t is at exactly |t|: the Hausdorff distance is |t|; the means are below it.
    const PolygonMesh m = test::make_sphere(16, 2.0);
    const Vec3 t(0, 0, 0.3);
    const DistanceStats d = measure_distances(translated(m, t), m, few_samples());
    EXPECT_NEAR(d.hausdorff, t.norm(), 1e-9);
    EXPECT_LT(d.result_to_reference.mean, t.norm());
    EXPECT_LT(d.reference_to_result.mean, t.norm());
    EXPECT_GT(d.result_to_reference.mean, 0.0);
}

TEST(Distance, IndependentOfThreadCountAndSeeded)
{
    const PolygonMesh a = test::make_sphere(10, 1.0);
    const PolygonMesh b = translated(test::make_cube(4, 1.5), Vec3(-0.75, -0.75, -0.75));
    DistanceOptions one = few_samples(3000), two = few_samples(3000);
    one.threads = 1;
    two.threads = 2;
    const DistanceStats d1 = measure_distances(a, b, one), d2 = measure_distances(a, b, two);
    EXPECT_EQ(d1.result_to_reference.mean, d2.result_to_reference.mean);
    EXPECT_EQ(d1.reference_to_result.rms, d2.reference_to_result.rms);
    EXPECT_EQ(d1.hausdorff, d2.hausdorff);
    DistanceOptions other = one;
    other.seed = 7;
    EXPECT_NE(measure_distances(a, b, other).result_to_reference.mean, d1.result_to_reference.mean);
}

TEST(Distance, SamplesAreAreaUniform)
{
    // A 3 x 1 strip of unit quads where the first quad is split into triangles: the fraction of samples
    // with x < 1 estimates 1/3 whatever the face layout.
    PolygonMesh m = test::make_grid(3, 1, 3.0, 1.0, true);
    const std::vector<Vec3> s = sample_surface(m, 30000, 3);
    ASSERT_EQ(s.size(), 30000u);
    std::size_t left = 0;
    for (const Vec3& p : s) {
        EXPECT_NEAR(p.z(), 0.0, 1e-15);
        left += p.x() < 1.0;
    }
    EXPECT_NEAR(static_cast<double>(left) / s.size(), 1.0 / 3.0, 0.015); // > 5 standard deviations
}

TEST(Projector, ClosestPointAndFace)
{
    const PolygonMesh grid = test::make_grid(4, 4, 4.0, 4.0, true); // face f covers [i, i+1] x [j, j+1], f = 4j + i
    const SurfaceProjector proj(grid);
    const SurfaceProjector::Projection p = proj.project(Vec3(2.5, 1.25, -2.0));
    EXPECT_NEAR((p.point - Vec3(2.5, 1.25, 0.0)).norm(), 0.0, 1e-12);
    EXPECT_EQ(p.face, 4 * 1 + 2);
    EXPECT_NEAR(p.distance, 2.0, 1e-12);
    // Outside the grid the closest point is on its border.
    EXPECT_NEAR((proj.closest_point(Vec3(6.0, 2.0, 0.0)) - Vec3(4.0, 2.0, 0.0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(proj.distance(Vec3(7.0, 8.0, 0.0)), 5.0, 1e-12);
}

TEST(Projector, RejectsSurfaceWithoutArea)
{
    PolygonMesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    m.faces = {{0, 1, 2}};
    EXPECT_THROW(SurfaceProjector{m}, InvalidInput);
    EXPECT_THROW(measure_distances(test::make_grid(1, 1), m), InvalidInput);
}
