// Adversarial geometry through the whole pipeline (paper Sections 3-7 with default options): each input remeshes with the output invariants or is refused with a typed error naming the problem.
#include "adversarial_meshes.h"

#include "remesh/io/io.h"

#include <cmath>
#include <filesystem>

using namespace remesh;
using namespace remesh::test;

namespace {

/// The reference shape of the scale tests: a closed UV sphere.
const PolygonMesh& unit_sphere()
{
    static const PolygonMesh s = make_sphere(12);
    return s;
}

/// Remeshing s * input must give s * (remeshing input): the same faces and every point scaled. s is a power of two, so
/// the scaled input is exact and every computation on it is the unit one scaled, unless some step assumes a unit
/// (an absolute epsilon, a fixed minimum length). Other factors round the input, which may change ties on this
/// symmetric sphere and so the result; those get the invariants only (HugeCoordinates..., TinyCoordinates...).
void expect_scales_with_input(double s)
{
    const Outcome unit = remesh_input(unit_sphere());
    const Outcome scaled = remesh_input(transformed(unit_sphere(), s));
    expect_valid_remesh(unit);
    expect_valid_remesh(scaled);
    ASSERT_TRUE(unit.result && scaled.result);
    const PolygonMesh& a = unit.result->mesh;
    const PolygonMesh& b = scaled.result->mesh;
    ASSERT_EQ(a.faces.size(), b.faces.size());
    ASSERT_EQ(a.points.size(), b.points.size());
    EXPECT_EQ(a.faces, b.faces);
    double worst = 0.0;
    for (std::size_t v = 0; v < a.points.size(); ++v)
        worst = std::max(worst, (b.points[v] / s - a.points[v]).norm());
    EXPECT_LE(worst, 1e-12 * bounding_box_diagonal(a.points));
}

} // namespace

TEST(Adversarial, HugeCoordinatesScaleTheResult) { expect_scales_with_input(std::ldexp(1.0, 27)); } // 1.3e8

TEST(Adversarial, TinyCoordinatesScaleTheResult) { expect_scales_with_input(std::ldexp(1.0, -27)); } // 7.5e-9

TEST(Adversarial, HugeCoordinates) { expect_valid_remesh(remesh_input(transformed(unit_sphere(), 1e8))); }

TEST(Adversarial, TinyCoordinates) { expect_valid_remesh(remesh_input(transformed(unit_sphere(), 1e-8))); }

TEST(Adversarial, SizesWhoseAreasOverflowAreRefused)
{
    // Fuzzing found a cube with one coordinate of 1e308: every face area was infinite and VSA left faces without a
    // region. Sizes outside [1e-50, 1e50] are refused naming the diagonal; 1e45 and 1e-45 remesh.
    for (double s : {1e300, 1e-300, 1e55, 1e-55}) {
        EXPECT_THROW(
            {
                try {
                    remesh::remesh(build_trimesh(transformed(unit_sphere(), s)), RemeshOptions{});
                } catch (const InvalidInput& e) {
                    EXPECT_NE(std::string(e.what()).find("diagonal"), std::string::npos) << e.what();
                    throw;
                }
            },
            InvalidInput)
            << s;
    }
    PolygonMesh spike = make_cube(1);
    spike.points[1].z() = 1e308; // the fuzzed input: one far vertex
    EXPECT_THROW(remesh::remesh(build_trimesh(spike), RemeshOptions{}), InvalidInput);
    for (double s : {1e45, 1e-45}) {
        const Outcome scaled = remesh_input(transformed(unit_sphere(), s));
        expect_valid_remesh(scaled);
        // Not the unit sphere's faces (rounding changes the ties of the symmetric sphere), but as many within 10%:
        // no step gives up at this size (a floor of 1e-12 on the candidates' chord had made 1e-12 give 97 of 510).
        const Outcome unit = remesh_input(unit_sphere());
        ASSERT_TRUE(scaled.result && unit.result);
        EXPECT_NEAR(static_cast<double>(scaled.result->mesh.faces.size()), static_cast<double>(unit.result->mesh.faces.size()),
                    0.1 * unit.result->mesh.faces.size())
            << s;
    }
}

TEST(Adversarial, SavedInputsOfTheRemeshFuzzTargetAreHandled)
{
    // tests/data/fuzz/remesh: what fuzz/fuzz_remesh.cpp found, run as it runs them (delta 20%, one thread).
    const auto dir = std::filesystem::path(__FILE__).parent_path().parent_path() / "data" / "fuzz" / "remesh";
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        SCOPED_TRACE(entry.path().filename().string());
        ++count;
        PolygonMesh m;
        try {
            m = io::read_mesh(entry.path().string());
        } catch (const Error&) {
            continue; // remesh_input below repairs what was read
        }
        RemeshOptions o;
        o.delta = 0.2;
        o.threads = 1;
        o.selection_time_budget_s = 0.5;
        const Outcome out = remesh_input(m, o);
        if (out.result)
            expect_valid_remesh(out, 1.0); // fuzzed shapes: the invariants, not the distance bound
        else
            EXPECT_FALSE(out.error.empty()) << out.error_type; // refused with a typed error that says why
    }
    EXPECT_GT(count, 0);
}

TEST(Adversarial, FarFromTheOrigin)
{
    // A unit sphere around (1e8, 1e8, 1e8): coordinates keep only about eight significant digits of the shape.
    expect_valid_remesh(remesh_input(transformed(unit_sphere(), 1.0, Vec3::Constant(1e8))));
}

TEST(Adversarial, Tetrahedron) { expect_valid_remesh(remesh_input(make_tetrahedron())); }

TEST(Adversarial, SingleTriangle)
{
    PolygonMesh m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {0.3, 0.8, 0}};
    m.faces = {{0, 1, 2}};
    expect_valid_remesh(remesh_input(m));
}

TEST(Adversarial, SquareOfTwoTriangles) { expect_valid_remesh(remesh_input(make_grid(1, 1))); }

TEST(Adversarial, FlatSquare) { expect_valid_remesh(remesh_input(make_grid(16, 16))); }

TEST(Adversarial, FlatSquareWithHoles) { expect_valid_remesh(remesh_input(make_square_with_holes(16))); }

TEST(Adversarial, LongThinCylinder)
{
    // At the default delta (5% of a diagonal of about 200) the spacing is five times the diameter: refused, naming delta.
    expect_valid_or_refused(remesh_input(make_capped_cylinder(16, 200, 100.0)), "delta");
}

TEST(Adversarial, StripThinnerThanTheSpacing)
{
    // A flat 100 x 1 strip: at the default delta the spacing (5) is five times its width, so the strip is remeshed on
    // its own at half its width (two faces across) instead of refused; with a given segmentation it cannot be, and
    // the refusal names delta. At a spacing of 0.8 it remeshes as it is.
    const PolygonMesh strip = test::make_grid(100, 2, 100.0, 1.0);
    const Outcome apart = remesh_input(strip);
    expect_valid_remesh(apart);
    ASSERT_TRUE(apart.result);
    EXPECT_EQ(apart.result->components_remeshed_apart, 1);
    EXPECT_EQ(apart.result->components_kept_as_triangles, 0);
    EXPECT_GT(apart.result->mesh.faces.size(), 2u * 100u / 2u); // about 100 / 0.5 along it, 2 across
    RemeshOptions given;
    given.segmentation = std::vector<int>(strip.faces.size(), 0);
    EXPECT_THROW(
        {
            try {
                remesh::remesh(build_trimesh(strip), given);
            } catch (const InvalidInput& e) {
                EXPECT_NE(std::string(e.what()).find("thinner"), std::string::npos) << e.what();
                EXPECT_NE(std::string(e.what()).find("delta"), std::string::npos) << e.what();
                throw;
            }
        },
        InvalidInput);
    RemeshOptions fine;
    fine.delta = 0.008;
    const Outcome whole = remesh_input(strip, fine);
    expect_valid_remesh(whole);
    ASSERT_TRUE(whole.result);
    EXPECT_EQ(whole.result->components_remeshed_apart, 0);
}

TEST(Adversarial, SliversAndNeedles) { expect_valid_remesh(remesh_input(make_needle_square(200))); }

TEST(Adversarial, ZeroAreaFaces) { expect_valid_remesh(remesh_input(make_cube_with_zero_area_faces(8, 3))); }

TEST(Adversarial, ThousandsOfComponents)
{
    // 2000 spheres of diameter 0.8 on a lattice (diagonal 63): at the default spacing (3.2, four times a
    // sphere) refused, naming delta. At a spacing below a sphere's size every component is remeshed (shown on
    // 200 spheres, to keep the suite short: 2000 take 28 s).
    expect_valid_or_refused(remesh_input(make_many_spheres(2000, 4)), "delta");
    RemeshOptions fine;
    fine.delta = 0.02;
    expect_valid_remesh(remesh_input(make_many_spheres(200, 4), fine));
}

TEST(Adversarial, PerfectQuadGrid) { expect_valid_remesh(remesh_input(make_cube(8))); }

TEST(Adversarial, PerfectFlatQuadGrid) { expect_valid_remesh(remesh_input(make_grid(20, 20))); }
