// `quadmesh remesh --fem-elements`: .msh and .vtk get triangles and quads only, the faces that .obj gets cut along added diagonals.
#include "remesh/io/io.h"
#include "test_meshes.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <set>

using namespace remesh;
namespace fs = std::filesystem;

namespace {

/// The directed edges (a, b) of the faces.
std::set<std::pair<int, int>> directed_edges(const PolygonMesh& m)
{
    std::set<std::pair<int, int>> edges;
    for (const auto& f : m.faces)
        for (std::size_t k = 0; k < f.size(); ++k)
            edges.insert({f[k], f[(k + 1) % f.size()]});
    return edges;
}

} // namespace

TEST(FemElementsFlag, MshAndVtkGetTrianglesAndQuadsOfTheSameSurface)
{
    const fs::path dir = fs::temp_directory_path() / ("quadmesh_fem_flag_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string remesh = std::string(REMESH_QUADMESH_EXE) + " remesh " + test::sample_path("chassis_upright.obj") +
                               " --delta 4% --quiet -o ";
    ASSERT_EQ(std::system((remesh + (dir / "plain.obj").string()).c_str()), 0);
    const PolygonMesh plain = io::read_mesh((dir / "plain.obj").string());
    int polygons = 0;
    for (const auto& f : plain.faces)
        polygons += f.size() > 4;
    for (const char* file : {"fem.msh", "fem.vtk"}) {
        SCOPED_TRACE(file);
        ASSERT_EQ(std::system((remesh + (dir / file).string() + " --fem-elements").c_str()), 0);
        const PolygonMesh fem = io::read_mesh((dir / file).string());
        EXPECT_EQ(fem.points, plain.points) << "the same vertices (the result does not depend on the format)";
        EXPECT_GE(fem.faces.size(), plain.faces.size() + polygons) << "each polygon became two elements or more";
        for (const auto& f : fem.faces)
            EXPECT_TRUE(f.size() == 3 || f.size() == 4);
        // Cutting faces along diagonals keeps every side, turning the same way, and adds one edge (both its
        // directions) per added element, so the Euler characteristic stays.
        const auto before = directed_edges(plain), after = directed_edges(fem);
        EXPECT_TRUE(std::includes(after.begin(), after.end(), before.begin(), before.end()));
        EXPECT_EQ(after.size() - before.size(), 2 * (fem.faces.size() - plain.faces.size()));
    }
    fs::remove_all(dir);
}
