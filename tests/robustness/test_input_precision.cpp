// Validation and repair of inputs far from the origin or at extreme scales (found by the adversarial cases): areas and volumes must not depend on where the mesh is.
#include "adversarial_meshes.h"

#include "remesh/io/validate.h"

#include <algorithm>

using namespace remesh;

namespace {

/// Six times the enclosed volume, from the first vertex (exact enough for a closed mesh anywhere).
double volume6(const PolygonMesh& m)
{
    const Vec3 o = m.points[m.faces[0][0]];
    double v = 0.0;
    for (const auto& f : m.faces)
        for (std::size_t k = 1; k + 1 < f.size(); ++k)
            v += (m.points[f[0]] - o).dot((m.points[f[k]] - o).cross(m.points[f[k + 1]] - o));
    return v;
}

} // namespace

TEST(InputPrecision, NoDegenerateFacesFarFromTheOrigin)
{
    for (double offset : {0.0, 1e6, 1e8, 1e12}) {
        SCOPED_TRACE(offset);
        const PolygonMesh m = test::transformed(test::make_sphere(12), 1.0, Vec3(offset, -offset, offset));
        const io::MeshDiagnosis d = io::validate(m);
        EXPECT_EQ(d.degenerate_faces, 0);
        EXPECT_TRUE(d.is_clean_manifold());
    }
}

TEST(InputPrecision, RepairTurnsAFarClosedMeshOutward)
{
    for (double offset : {0.0, 1e8, 1e12}) {
        SCOPED_TRACE(offset);
        PolygonMesh m = test::transformed(test::make_sphere(12), 1.0, Vec3::Constant(offset));
        for (auto& f : m.faces) // inside out
            std::reverse(f.begin(), f.end());
        ASSERT_LT(volume6(m), 0.0);
        const io::RepairReport r = io::repair(m);
        EXPECT_EQ(r.degenerate_faces_removed, 0);
        EXPECT_EQ(r.orientation_flips, static_cast<int>(m.faces.size()));
        EXPECT_GT(volume6(m), 0.0);
    }
}

TEST(InputPrecision, TinyAndHugeFacesAreNotDegenerate)
{
    for (double scale : {1e-150, 1e-8, 1e8, 1e150}) {
        SCOPED_TRACE(scale);
        const io::MeshDiagnosis d = io::validate(test::transformed(test::make_sphere(8), scale));
        EXPECT_EQ(d.degenerate_faces, 0);
    }
}
