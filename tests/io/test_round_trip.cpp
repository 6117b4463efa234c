// Round trips of every writer through its reader (or tinygltf for glTF), atomic writing, and the region palette.
#include "remesh/core/errors.h"
#include "remesh/io/io.h"
#include "test_meshes.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

using namespace remesh;
namespace fs = std::filesystem;

namespace {

/// A quad cube plus a separate hexagon, with regions, feature edges along one cube edge, and unit normals.
PolygonMesh mixed_mesh()
{
    PolygonMesh m = test::make_cube(2, 1.5, true);
    const int base = static_cast<int>(m.points.size());
    std::vector<int> hexagon;
    for (int k = 0; k < 6; ++k) {
        m.points.emplace_back(3 + std::cos(k * std::numbers::pi / 3), 0.1 * k, std::sin(k * std::numbers::pi / 3));
        hexagon.push_back(base + k);
    }
    m.faces.push_back(hexagon);
    for (std::size_t f = 0; f < m.faces.size(); ++f)
        m.face_region.push_back(static_cast<int>(f % 5));
    m.feature_edges = {{0, 1}, {1, 2}, {base, base + 1}};
    for (const Vec3& p : m.points)
        m.normals.push_back((p - Vec3(0.75, 0.75, 0.75)).normalized());
    return m;
}

class RoundTrip : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir_ = fs::temp_directory_path() /
               ("remesh_io_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }
    fs::path dir_;
};

std::string file_text(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

int triangles_of(const PolygonMesh& m)
{
    int n = 0;
    for (const auto& f : m.faces)
        n += static_cast<int>(f.size()) - 2;
    return n;
}

} // namespace

TEST_F(RoundTrip, ObjKeepsEverythingExactly)
{
    const PolygonMesh m = mixed_mesh();
    io::WriteOptions options;
    options.vertex_normals = true;
    io::write_mesh(m, path("m.obj"), options);
    const PolygonMesh r = io::read_mesh(path("m.obj"));
    EXPECT_EQ(r.normals, m.normals);
    EXPECT_EQ(r.points, m.points);
    EXPECT_EQ(r.faces, m.faces);
    EXPECT_EQ(r.face_region, m.face_region);
    EXPECT_EQ(r.feature_edges, m.feature_edges);
}

TEST_F(RoundTrip, OffKeepsPointsAndFaces)
{
    const PolygonMesh m = mixed_mesh();
    io::write_mesh(m, path("m.off"));
    const PolygonMesh r = io::read_mesh(path("m.off"));
    EXPECT_EQ(r.points, m.points);
    EXPECT_EQ(r.faces, m.faces);
}

TEST_F(RoundTrip, PlyAsciiAndBinaryKeepPointsFacesNormalsAndEdges)
{
    const PolygonMesh m = mixed_mesh();
    for (bool binary : {false, true}) {
        io::WriteOptions options;
        options.binary = binary;
        options.vertex_normals = true;
        io::write_mesh(m, path("m.ply"), options);
        const PolygonMesh r = io::read_mesh(path("m.ply"));
        EXPECT_EQ(r.points, m.points) << (binary ? "binary" : "ascii");
        EXPECT_EQ(r.faces, m.faces);
        EXPECT_EQ(r.normals, m.normals);
        EXPECT_EQ(r.feature_edges, m.feature_edges);
        EXPECT_EQ(file_text(path("m.ply")).find("binary_little_endian") != std::string::npos, binary);
    }
}

TEST_F(RoundTrip, PlyWithHugeFaceUsesAWideListCount)
{
    PolygonMesh m;
    std::vector<int> face;
    for (int k = 0; k < 300; ++k) {
        m.points.emplace_back(std::cos(k * 0.02), std::sin(k * 0.02), 0);
        face.push_back(k);
    }
    m.faces.push_back(face);
    io::write_mesh(m, path("big.ply"));
    EXPECT_EQ(io::read_mesh(path("big.ply")).faces, m.faces);
}

TEST_F(RoundTrip, GlbReadBackWithTinygltfHasTheCountsAndBounds)
{
    const PolygonMesh m = mixed_mesh();
    io::WriteOptions options;
    options.vertex_normals = true;
    io::write_mesh(m, path("m.glb"), options);
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, path("m.glb"))) << err;
    ASSERT_EQ(model.meshes.size(), 1u);
    const auto& prims = model.meshes[0].primitives;
    ASSERT_EQ(prims.size(), 2u);
    const auto& tris = prims[0];
    EXPECT_EQ(tris.mode, TINYGLTF_MODE_TRIANGLES);
    EXPECT_EQ(model.accessors[tris.indices].count, 3u * triangles_of(m));
    ASSERT_TRUE(tris.attributes.count("COLOR_0"));
    ASSERT_TRUE(tris.attributes.count("NORMAL"));
    const auto& pos = model.accessors[tris.attributes.at("POSITION")];
    EXPECT_EQ(pos.count, 3u * triangles_of(m)); // colored faces: one vertex per corner
    ASSERT_EQ(pos.minValues.size(), 3u);
    ASSERT_EQ(pos.maxValues.size(), 3u);
    for (int k = 0; k < 3; ++k) {
        double lo = 1e300, hi = -1e300;
        for (const Vec3& p : m.points) {
            lo = std::min(lo, double(float(p[k])));
            hi = std::max(hi, double(float(p[k])));
        }
        EXPECT_EQ(pos.minValues[k], lo);
        EXPECT_EQ(pos.maxValues[k], hi);
    }
    EXPECT_EQ(prims[1].mode, TINYGLTF_MODE_LINE);
    EXPECT_EQ(model.accessors[prims[1].indices].count, 2u * m.feature_edges.size());
}

TEST_F(RoundTrip, GltfWithoutColorsSharesVertices)
{
    PolygonMesh m = test::make_sphere(6);
    io::write_mesh(m, path("s.gltf"));
    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    std::string err, warn;
    ASSERT_TRUE(loader.LoadASCIIFromFile(&model, &err, &warn, path("s.gltf"))) << err;
    const auto& tris = model.meshes.at(0).primitives.at(0);
    EXPECT_EQ(model.accessors[tris.attributes.at("POSITION")].count, m.points.size());
    EXPECT_EQ(model.accessors[tris.indices].count, 3u * m.faces.size());
    EXPECT_FALSE(tris.attributes.count("COLOR_0"));
}

TEST_F(RoundTrip, MshHasOneElementPerTriangleOrQuadAndTheCellData)
{
    PolygonMesh m = mixed_mesh();
    io::WriteOptions options;
    std::vector<double> values(m.faces.size());
    for (std::size_t f = 0; f < values.size(); ++f)
        values[f] = 0.5 * f;
    options.cell_fields.push_back({"quality", values});
    io::write_mesh(m, path("m.msh"), options);
    const std::string text = file_text(path("m.msh"));
    const int quads = static_cast<int>(m.faces.size()) - 1, hexagon_triangles = 4;
    std::istringstream in(text.substr(text.find("$Elements\n") + 10));
    int blocks = 0, total = 0;
    in >> blocks >> total;
    EXPECT_EQ(blocks, 2);
    EXPECT_EQ(total, quads + hexagon_triangles);
    EXPECT_NE(text.find("2 1 2 4\n"), std::string::npos);                            // the triangle block
    EXPECT_NE(text.find("2 1 3 " + std::to_string(quads) + "\n"), std::string::npos); // the quad block
    EXPECT_NE(text.find("fan-triangulated"), std::string::npos);
    EXPECT_NE(text.find("\"quality\""), std::string::npos);
    EXPECT_NE(text.find("\"region\""), std::string::npos);
    std::istringstream nodes(text.substr(text.find("$Nodes\n") + 7));
    int node_blocks = 0, node_count = 0;
    nodes >> node_blocks >> node_count;
    EXPECT_EQ(node_count, static_cast<int>(m.points.size()));
}

/// Reads the big-endian values that follow `header` in a legacy VTK file (`header` ends with its newline).
template <class T>
std::vector<T> vtk_binary_block(const std::string& text, const std::string& header, std::size_t count)
{
    std::vector<T> values;
    const std::size_t at = text.find(header);
    if (at == std::string::npos || text.size() < at + header.size() + count * sizeof(T))
        return values;
    const char* p = text.data() + at + header.size();
    for (std::size_t i = 0; i < count; ++i, p += sizeof(T)) {
        unsigned char raw[sizeof(T)];
        std::memcpy(raw, p, sizeof(T));
        if constexpr (std::endian::native == std::endian::little)
            std::reverse(raw, raw + sizeof(T));
        T v;
        std::memcpy(&v, raw, sizeof(T));
        values.push_back(v);
    }
    return values;
}

TEST_F(RoundTrip, VtkBinaryHasThePointsPolygonsAndEveryCellFieldNonFiniteValuesIncluded)
{
    PolygonMesh m = mixed_mesh();
    const std::size_t n = m.faces.size();
    io::WriteOptions options; // binary by default
    std::vector<double> energy(n, 1.25), angle(n);
    energy[1] = std::numeric_limits<double>::quiet_NaN();
    energy[2] = std::numeric_limits<double>::infinity();
    for (std::size_t f = 0; f < n; ++f)
        angle[f] = 0.1 * static_cast<double>(f) - 1.0 / 3.0;
    options.cell_fields.push_back({"energy", energy});
    options.cell_fields.push_back({"min angle", angle}); // the space becomes '_'
    io::write_mesh(m, path("m.vtk"), options);
    const std::string text = file_text(path("m.vtk"));
    EXPECT_EQ(text.rfind("# vtk DataFile Version 3.0\n", 0), 0u);
    EXPECT_NE(text.find("\nBINARY\nDATASET POLYDATA\n"), std::string::npos);

    const auto points = vtk_binary_block<double>(text, "POINTS " + std::to_string(m.points.size()) + " double\n",
                                                 3 * m.points.size());
    ASSERT_EQ(points.size(), 3 * m.points.size());
    for (std::size_t v = 0; v < m.points.size(); ++v)
        EXPECT_EQ(Vec3(points[3 * v], points[3 * v + 1], points[3 * v + 2]), m.points[v]) << "point " << v;

    std::size_t size = 0;
    for (const auto& f : m.faces)
        size += f.size() + 1;
    const auto polygons =
        vtk_binary_block<std::int32_t>(text, "POLYGONS " + std::to_string(n) + " " + std::to_string(size) + "\n", size);
    ASSERT_EQ(polygons.size(), size);
    std::size_t k = 0;
    for (const auto& face : m.faces) {
        EXPECT_EQ(polygons[k++], static_cast<std::int32_t>(face.size()));
        for (int v : face)
            EXPECT_EQ(polygons[k++], v);
    }

    // Every field, the region label included, is an array of one FIELD (VTK loads each array of a field).
    EXPECT_NE(text.find("CELL_DATA " + std::to_string(n) + "\nFIELD FieldData 3\n"), std::string::npos);
    const auto e = vtk_binary_block<double>(text, "energy 1 " + std::to_string(n) + " double\n", n);
    const auto a = vtk_binary_block<double>(text, "min_angle 1 " + std::to_string(n) + " double\n", n);
    const auto r = vtk_binary_block<double>(text, "region 1 " + std::to_string(n) + " double\n", n);
    ASSERT_EQ(e.size(), n);
    ASSERT_EQ(a.size(), n);
    ASSERT_EQ(r.size(), n);
    for (std::size_t f = 0; f < n; ++f) {
        if (f == 1)
            EXPECT_TRUE(std::isnan(e[f]));
        else
            EXPECT_EQ(e[f], energy[f]) << "face " << f;
        EXPECT_EQ(a[f], angle[f]) << "face " << f;
        EXPECT_EQ(r[f], m.face_region[f]) << "face " << f;
    }
}

TEST_F(RoundTrip, VtkAsciiWritesFiniteFieldsAndRefusesNonFiniteOnes)
{
    PolygonMesh m = mixed_mesh();
    const std::size_t n = m.faces.size();
    io::WriteOptions options;
    options.binary = false;
    options.face_colors = false;
    options.cell_fields.push_back({"energy", std::vector<double>(n, 1.25)});
    io::write_mesh(m, path("m.vtk"), options);
    const std::string text = file_text(path("m.vtk"));
    std::size_t size = 0;
    for (const auto& f : m.faces)
        size += f.size() + 1;
    EXPECT_NE(text.find("\nASCII\n"), std::string::npos);
    EXPECT_NE(text.find("POLYGONS " + std::to_string(n) + " " + std::to_string(size) + "\n"), std::string::npos);
    const std::string header = "CELL_DATA " + std::to_string(n) + "\nFIELD FieldData 1\nenergy 1 " + std::to_string(n) +
                               " double\n";
    const std::size_t at = text.find(header);
    ASSERT_NE(at, std::string::npos);
    std::istringstream values(text.substr(at + header.size()));
    for (std::size_t f = 0; f < n; ++f) {
        double v = 0;
        ASSERT_TRUE(values >> v);
        EXPECT_EQ(v, 1.25);
    }

    // VTK's ascii reader stops at the first "nan" or "inf": the writer refuses them and leaves no file.
    options.cell_fields[0].values[3] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(io::write_mesh(m, path("nan.vtk"), options), InvalidInput);
    EXPECT_FALSE(fs::exists(path("nan.vtk")));
    options.cell_fields[0].values[3] = -std::numeric_limits<double>::infinity();
    EXPECT_THROW(io::write_mesh(m, path("inf.vtk"), options), InvalidInput);
}

TEST_F(RoundTrip, FailedWritesLeaveNoFile)
{
    PolygonMesh bad = test::make_grid(2, 2);
    bad.faces.push_back({0, 1, 99});
    io::write_mesh(test::make_grid(1, 1), path("keep.obj"));
    const std::string before = file_text(path("keep.obj"));
    EXPECT_THROW(io::write_mesh(bad, path("keep.obj")), InvalidInput);
    EXPECT_EQ(file_text(path("keep.obj")), before);
    EXPECT_THROW(io::write_mesh(test::make_grid(1, 1), path("no_such_dir/m.obj")), IoError);
    EXPECT_THROW(io::write_mesh(test::make_grid(1, 1), path("m.unknown")), IoError);
    int files = 0;
    for (const auto& entry : fs::directory_iterator(dir_)) {
        (void)entry;
        ++files;
    }
    EXPECT_EQ(files, 1) << "a temporary or partial file was left behind";
}

TEST(RegionColor, DeterministicInRangeAndWellSeparated)
{
    constexpr int kColors = 10;
    for (int r = -1; r < 100; ++r) {
        const Vec3 c = io::region_color(r);
        EXPECT_EQ(c, io::region_color(r));
        EXPECT_GE(c.minCoeff(), 0.0);
        EXPECT_LE(c.maxCoeff(), 1.0);
    }
    for (int a = 0; a < kColors; ++a)
        for (int b = a + 1; b < kColors; ++b)
            EXPECT_GT((io::region_color(a) - io::region_color(b)).norm(), 0.1) << a << " vs " << b;
}
