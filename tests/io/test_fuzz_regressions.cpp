// Regression tests for what fuzzing found (fuzz/, scripts/fuzz): every saved input goes through its reader, validation and repair with typed errors only.
#include "remesh/core/errors.h"
#include "remesh/io/io.h"
#include "remesh/io/validate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace remesh;

namespace {

/// tests/data/fuzz, beside this file's folder.
std::filesystem::path fuzz_inputs() { return std::filesystem::path(__FILE__).parent_path().parent_path() / "data" / "fuzz"; }

std::string read_bytes(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// What `quadmesh check` and the remesh input path do with bytes: only the library's typed errors may escape,
/// and a mesh that was read has every index in range.
void expect_handled(const std::string& bytes, const std::string& extension, const std::string& name)
{
    SCOPED_TRACE(name);
    PolygonMesh m;
    try {
        m = io::read_mesh_from_bytes(bytes, extension, name);
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << "the error does not name the file";
        return;
    }
    for (const auto& f : m.faces)
        for (int v : f)
            ASSERT_TRUE(v >= 0 && v < static_cast<int>(m.points.size()));
    const io::MeshDiagnosis d = io::validate(m);
    EXPECT_EQ(d.faces, static_cast<int>(m.faces.size()));
    try {
        io::repair(m);
        const io::MeshDiagnosis after = io::validate(m);
        EXPECT_EQ(after.non_manifold_edges + after.non_manifold_vertices + after.inconsistent_orientation_edges, 0);
        EXPECT_EQ(after.duplicate_vertices + after.unreferenced_vertices + after.degenerate_faces, 0);
        if (!m.faces.empty())
            (void)build_trimesh(m);
    } catch (const InvalidInput&) {
    } catch (const TopologyError&) {
    }
}

} // namespace

TEST(FuzzRegressions, SavedInputsAreHandled)
{
    int count = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(fuzz_inputs())) {
        if (!entry.is_regular_file() || entry.path().extension() == ".md")
            continue;
        // The folder names the reader: tests/data/fuzz/<obj|off|ply|stl|check|remesh>/<input>; check and remesh
        // inputs are OBJ (tests/robustness also runs the remesh ones through the pipeline).
        std::string format = entry.path().parent_path().filename().string();
        if (format == "check" || format == "remesh")
            format = "obj";
        expect_handled(read_bytes(entry.path()), format, entry.path().filename().string());
        ++count;
    }
    EXPECT_GT(count, 0) << "no saved fuzz inputs under " << fuzz_inputs();
}

TEST(FuzzRegressions, PolygonWithManyVerticesIsDiagnosedInLinearTime)
{
    // One face of 300,000 vertices (a convex polygon) with its mirror image: the vertex fans used to cost
    // O(k^2) per face (a search of the face for every edge), which made this input take hours.
    const int k = 300000;
    PolygonMesh m;
    std::vector<int> face(k), back(k);
    for (int i = 0; i < k; ++i) {
        const double a = 6.283185307179586 * i / k;
        m.points.emplace_back(std::cos(a), std::sin(a), 0.0);
        face[i] = i;
        back[k - 1 - i] = i;
    }
    m.faces = {face, back};
    const io::MeshDiagnosis d = io::validate(m);
    EXPECT_EQ(d.non_manifold_vertices, 0);
    EXPECT_EQ(d.boundary_edges, 0);
    EXPECT_EQ(d.components, 1);
}
