// Determinism of the whole pipeline (paper Sections 3-7): the same input, options and seed give the same output bytes at 1, 2 and 4 threads and on repeated runs.
#include "adversarial_meshes.h"

#include "remesh/io/io.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace remesh;

namespace {

/// The OBJ bytes of a mesh, as `quadmesh remesh` writes them.
std::string obj_bytes(const PolygonMesh& mesh, const std::string& name)
{
    const auto path = std::filesystem::temp_directory_path() /
                      ("quadmesh_determinism_" + std::to_string(::getpid()) + "_" + name + ".obj");
    io::write_mesh(mesh, path.string());
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    std::filesystem::remove(path);
    return ss.str();
}

/// Remeshes at 1, 2 and 4 threads, the last twice, and compares the files byte for byte.
void expect_same_bytes(const PolygonMesh& input, RemeshOptions options, const std::string& name)
{
    PolygonMesh repaired = input;
    io::repair(repaired);
    const TriMesh mesh = build_trimesh(repaired);
    std::vector<std::string> files;
    for (int threads : {1, 2, 4, 4}) {
        options.threads = threads;
        files.push_back(obj_bytes(remesh::remesh(mesh, options).mesh, name + "_" + std::to_string(files.size())));
    }
    ASSERT_GT(files[0].size(), 100u);
    EXPECT_EQ(files[0], files[1]) << "1 and 2 threads differ";
    EXPECT_EQ(files[0], files[2]) << "1 and 4 threads differ";
    EXPECT_EQ(files[2], files[3]) << "two runs at 4 threads differ";
}

} // namespace

TEST(Determinism, SameBytesAtAnyThreadCountClosedSurface)
{
    RemeshOptions o;
    o.seed = 7;
    expect_same_bytes(test::make_torus(48, 16), o, "torus");
}

TEST(Determinism, SameBytesAtAnyThreadCountWithBoundaryAndSeveralComponents)
{
    RemeshOptions o;
    o.seed = 3;
    const PolygonMesh m = test::make_union(test::make_square_with_holes(16), test::make_sphere(10, 0.4), Vec3(0.5, 0.5, 1.0));
    expect_same_bytes(m, o, "union");
}
