// Tests of the OBJ, OFF, PLY and STL readers on small hand-written files, and of their errors on malformed input.
#include "remesh/core/errors.h"
#include "remesh/io/io.h"
#include "reader_bytes.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>

using namespace remesh;

namespace {

PolygonMesh parse(std::string_view text, std::string_view ext) { return io::read_mesh_from_bytes(text, ext, "test"); }

/// Fails unless every index of a parsed mesh is in range and every per-element array has its element count:
/// what a reader returns, validate() and the method may index without checks.
void expect_consistent(const PolygonMesh& m, const std::string& what)
{
    const auto n = static_cast<long long>(m.points.size());
    for (const auto& face : m.faces)
        for (int v : face)
            ASSERT_TRUE(v >= 0 && v < n) << what << ": face index " << v << " of " << n << " points";
    for (const auto& [a, b] : m.feature_edges)
        ASSERT_TRUE(a >= 0 && a < n && b >= 0 && b < n) << what << ": feature edge " << a << "-" << b;
    ASSERT_TRUE(m.normals.empty() || m.normals.size() == m.points.size()) << what << ": " << m.normals.size() << " normals";
    ASSERT_TRUE(m.face_region.empty() || m.face_region.size() == m.faces.size()) << what << ": " << m.face_region.size()
                                                                                  << " region labels";
}

/// Parses; a mesh that comes back must be consistent, and the only exception allowed is IoError.
void parse_or_throw_io_error(const std::string& bytes, const char* ext, const std::string& what)
{
    PolygonMesh m;
    try {
        m = parse(bytes, ext);
    } catch (const IoError&) {
        return;
    }
    expect_consistent(m, what + " (" + ext + ")");
}

using test::io_error;
using test::put;

const std::vector<Vec3> kSquare = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};

} // namespace

TEST(ObjReader, VertexReferenceFormsAndPolygons)
{
    const auto m = parse("# a comment\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
                         "f 1/1/1 2/1/1 3/1/1\nf 1//1 3//1 4//1\nf 1 2 3 4\nf 1/1 2/1 3/1\n",
                         "obj");
    ASSERT_EQ(m.points.size(), 4u);
    EXPECT_EQ(m.points[2], Vec3(1, 1, 0));
    ASSERT_EQ(m.faces.size(), 4u);
    EXPECT_EQ(m.faces[0], (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(m.faces[1], (std::vector<int>{0, 2, 3}));
    EXPECT_EQ(m.faces[2], (std::vector<int>{0, 1, 2, 3}));
    EXPECT_EQ(m.faces[3], (std::vector<int>{0, 1, 2}));
}

TEST(ObjReader, NegativeIndicesAreRelativeToTheVerticesReadSoFar)
{
    const auto m = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 1 1 0\nf -3 -1 -2\n", "obj");
    ASSERT_EQ(m.faces.size(), 2u);
    EXPECT_EQ(m.faces[0], (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(m.faces[1], (std::vector<int>{1, 3, 2}));
}

TEST(ObjReader, LinesBecomeFeatureEdgesAndRegionGroupsBecomeLabels)
{
    const auto m = parse("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\ng region_3\nf 1 2 3\ng region_0\nf 1 3 4\nl 1 2 3\n",
                         "obj");
    ASSERT_EQ(m.feature_edges.size(), 2u);
    EXPECT_EQ(m.feature_edges[0], (std::array<int, 2>{0, 1}));
    EXPECT_EQ(m.feature_edges[1], (std::array<int, 2>{1, 2}));
    EXPECT_EQ(m.face_region, (std::vector<int>{3, 0}));
}

TEST(ObjReader, WithoutRegionGroupsThereAreNoLabels)
{
    const auto m = parse("v 0 0 0\nv 1 0 0\nv 1 1 0\ng body\nf 1 2 3\n", "obj");
    EXPECT_TRUE(m.face_region.empty());
}

TEST(ObjReader, CrLfLineEndingsAndNonFiniteCoordinatesAreRead)
{
    const auto m = parse("v 0 0 0\r\nv nan 0 0\r\nv 0 inf 0\r\nf 1 2 3\r\n", "obj");
    ASSERT_EQ(m.points.size(), 3u);
    EXPECT_TRUE(std::isnan(m.points[1].x()));
    EXPECT_TRUE(std::isinf(m.points[2].y()));
    EXPECT_EQ(m.faces[0], (std::vector<int>{0, 1, 2}));
}

TEST(ObjReader, ErrorsNameTheLine)
{
    EXPECT_NE(io_error("v 0 0 0\nv 1 0 x\n", "obj").find("test:2:"), std::string::npos);
    EXPECT_NE(io_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "obj").find("test:4:"), std::string::npos);
    EXPECT_NE(io_error("v 0 0 0\nf 0 1 1\n", "obj").find("test:2:"), std::string::npos);
    EXPECT_NE(io_error("v 0 0 0\nf -2 1 1\n", "obj").find("test:2:"), std::string::npos);
    EXPECT_NE(io_error("v 0 0\n", "obj").find("test:1:"), std::string::npos);
    EXPECT_FALSE(io_error("# only a comment\n", "obj").empty());
    EXPECT_FALSE(io_error("", "obj").empty());
}

TEST(OffReader, PlainOffWithCommentsAndCountsOnTheHeaderLine)
{
    const auto m = parse("OFF 4 2 0\n# comment\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n", "off");
    ASSERT_EQ(m.points, kSquare);
    EXPECT_EQ(m.faces[1], (std::vector<int>{0, 2, 3}));
}

TEST(OffReader, ColorAndNormalVariants)
{
    const auto c = parse("COFF\n4 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n1 1 0 0 0 255 255\n0 1 0 9 9 9 255\n"
                         "4 0 1 2 3 255 128 0\n",
                         "off");
    EXPECT_EQ(c.points, kSquare);
    EXPECT_EQ(c.faces[0], (std::vector<int>{0, 1, 2, 3}));
    const auto n = parse("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n", "off");
    ASSERT_EQ(n.normals.size(), 3u);
    EXPECT_EQ(n.normals[1], Vec3(0, 0, 1));
}

TEST(OffReader, Errors)
{
    EXPECT_FALSE(io_error("PLY\n", "off").empty());
    EXPECT_NE(io_error("OFF\n3 1 0\n0 0 0\n1 0 0\n", "off").find("truncated"), std::string::npos);
    EXPECT_NE(io_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "off").find("test:6:"), std::string::npos);
    EXPECT_NE(io_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 q\n3 0 1 2\n", "off").find("test:5:"), std::string::npos);
    EXPECT_FALSE(io_error("OFF\n999999999 1 0\n0 0 0\n", "off").empty()); // counts bounded by the file size
}

TEST(PlyReader, AsciiWithExtraPropertiesAndVertexIndexName)
{
    const auto m = parse("ply\nformat ascii 1.0\ncomment x\nelement vertex 4\nproperty float x\nproperty uchar red\n"
                         "property float y\nproperty float z\nproperty list uchar float tex\n"
                         "element face 1\nproperty uchar flags\nproperty list int uint vertex_index\n"
                         "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n"
                         "0 7 0 0 2 0.5 0.5\n1 7 0 0 0\n1 7 1 0 1 3\n0 7 1 0 0\n9 4 0 1 2 3\n0 2\n",
                         "ply");
    EXPECT_EQ(m.points, kSquare);
    ASSERT_EQ(m.faces.size(), 1u);
    EXPECT_EQ(m.faces[0], (std::vector<int>{0, 1, 2, 3}));
    ASSERT_EQ(m.feature_edges.size(), 1u);
    EXPECT_EQ(m.feature_edges[0], (std::array<int, 2>{0, 2}));
}

namespace {

/// A binary PLY of the unit square with double coordinates, an extra short property, an extra element,
/// and a ushort-counted int index list, in the given byte order.
std::string binary_square_ply(bool big_endian)
{
    std::string s = "ply\nformat ";
    s += big_endian ? "binary_big_endian" : "binary_little_endian";
    s += " 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty short extra\nproperty double z\n"
         "element material 2\nproperty float shininess\n"
         "element face 2\nproperty list ushort int vertex_indices\nproperty list uchar float texcoord\nend_header\n";
    for (const Vec3& p : kSquare) {
        put(s, p.x(), big_endian);
        put(s, p.y(), big_endian);
        put<std::int16_t>(s, -5, big_endian);
        put(s, p.z(), big_endian);
    }
    put(s, 1.5f, big_endian);
    put(s, 2.5f, big_endian);
    for (const std::vector<int>& face : {std::vector<int>{0, 1, 2}, std::vector<int>{0, 2, 3}}) {
        put<std::uint16_t>(s, 3, big_endian);
        for (int v : face)
            put<std::int32_t>(s, v, big_endian);
        put<std::uint8_t>(s, 2, big_endian);
        put(s, 0.25f, big_endian);
        put(s, 0.75f, big_endian);
    }
    return s;
}

} // namespace

TEST(PlyReader, BinaryBothByteOrders)
{
    for (bool big : {false, true}) {
        const auto m = parse(binary_square_ply(big), "ply");
        EXPECT_EQ(m.points, kSquare) << (big ? "big endian" : "little endian");
        ASSERT_EQ(m.faces.size(), 2u);
        EXPECT_EQ(m.faces[1], (std::vector<int>{0, 2, 3}));
    }
}

TEST(PlyReader, TruncatedBinaryIsAnErrorAtEveryLength)
{
    const std::string full = binary_square_ply(false);
    const std::size_t body = full.find("end_header\n") + 11;
    for (std::size_t n = body; n < full.size(); ++n)
        EXPECT_FALSE(io_error(full.substr(0, n), "ply").empty()) << "cut at byte " << n;
}

TEST(PlyReader, Errors)
{
    EXPECT_FALSE(io_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n", "ply").empty());
    EXPECT_FALSE(io_error("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n", "ply").empty());
    const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                               "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    EXPECT_NE(io_error(header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "ply").find("out of range"), std::string::npos);
    EXPECT_NE(io_error(header + "0 0 0\n1 0 0\n0 1 z\n3 0 1 2\n", "ply").find("test:12:"), std::string::npos);
    EXPECT_FALSE(io_error(header + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "ply").empty());
    EXPECT_FALSE(io_error("ply\nformat binary_little_endian 1.0\nelement vertex 100000000000\nproperty float x\n"
                          "end_header\n",
                          "ply")
                     .empty());
}

namespace {

/// A binary STL of the unit square as two facets (the shared vertices appear twice each).
std::string binary_square_stl(std::uint32_t announced = 2)
{
    std::string s(80, ' ');
    put<std::uint32_t>(s, announced);
    for (const std::array<int, 3>& tri : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
        for (int k = 0; k < 3; ++k)
            put(s, k == 2 ? 1.0f : 0.0f);
        for (int v : tri)
            for (int k = 0; k < 3; ++k)
                put(s, static_cast<float>(kSquare[v][k]));
        put<std::uint16_t>(s, 0);
    }
    return s;
}

} // namespace

TEST(StlReader, BinaryIsWeldedByExactCoordinates)
{
    const auto m = parse(binary_square_stl(), "stl");
    EXPECT_EQ(m.points.size(), 4u);
    ASSERT_EQ(m.faces.size(), 2u);
    EXPECT_EQ(m.faces[0][0], m.faces[1][0]);
    EXPECT_EQ(m.faces[0][2], m.faces[1][1]);
}

TEST(StlReader, AsciiIsWeldedAndMinusZeroEqualsZero)
{
    const auto m = parse("solid sq\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\n"
                         "endloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex -0 0 0\nvertex 1 1 0\n"
                         "vertex 0 1 0\nendloop\nendfacet\nendsolid sq\n",
                         "stl");
    EXPECT_EQ(m.points.size(), 4u);
    EXPECT_EQ(m.faces[1], (std::vector<int>{0, 2, 3}));
}

TEST(StlReader, TruncatedAndGarbage)
{
    const std::string full = binary_square_stl();
    EXPECT_NE(io_error(full.substr(0, full.size() - 7), "stl").find("truncated"), std::string::npos);
    EXPECT_NE(io_error(full.substr(0, 50), "stl").find("truncated"), std::string::npos);
    EXPECT_NE(io_error(binary_square_stl(1000000), "stl").find("truncated"), std::string::npos);
    EXPECT_FALSE(io_error("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", "stl").empty());
    EXPECT_FALSE(io_error("solid x\nbanana\n", "stl").empty());
}

TEST(ReadMesh, FileErrors)
{
    const auto dir = std::filesystem::temp_directory_path() / "remesh_io_test_readers";
    std::filesystem::create_directories(dir);
    EXPECT_THROW(io::read_mesh((dir / "does_not_exist.obj").string()), IoError);
    EXPECT_THROW(io::read_mesh((dir / "mesh.xyz").string()), IoError);
    EXPECT_THROW(io::read_mesh(dir.string() + "/.obj"), IoError);
    const auto empty = dir / "empty.obj";
    std::ofstream(empty).close();
    try {
        io::read_mesh(empty.string());
        ADD_FAILURE() << "an empty file was read";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos);
    }
    std::filesystem::remove_all(dir);
}

TEST(ReadMesh, GarbageNeverCrashes)
{
    // Deterministic pseudo-random bytes, alone and after each format's magic: every parse throws or returns.
    std::uint64_t state = 12345;
    auto byte = [&] {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<char>(state >> 56);
    };
    // Every successful parse has its indices in range.
    const std::string prefixes[] = {"", "v 1 2 3\nf ", "OFF\n", "ply\nformat binary_little_endian 1.0\n", "solid ",
                                    "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n",
                                    "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n", "*NODE\n1, 0, 0, 0\n*ELEMENT, TYPE=S3\n"};
    for (const std::string& prefix : prefixes)
        for (int trial = 0; trial < 40; ++trial) {
            std::string s = prefix;
            for (int k = 0; k < 200 + trial * 10; ++k)
                s += byte();
            for (const char* ext : {"obj", "off", "ply", "stl", "msh", "vtk", "inp"})
                parse_or_throw_io_error(s, ext, "garbage trial " + std::to_string(trial));
        }
}

TEST(ObjReader, NormalsAreKeptWhenEveryCornerNamesItsVertexNormal)
{
    const std::string vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 1 0\nvn 1 0 0\n";
    const auto per_vertex = parse(vertices + "f 1//1 2//2 3//3\n", "obj");
    ASSERT_EQ(per_vertex.normals.size(), 3u);
    EXPECT_EQ(per_vertex.normals[1], Vec3(0, 1, 0));
    EXPECT_TRUE(parse(vertices + "f 1//2 2//1 3//3\n", "obj").normals.empty());
    EXPECT_TRUE(parse(vertices + "f 1 2 3\n", "obj").normals.empty());
}

TEST(ReadMesh, TruncatedAndMutatedFilesThrowOnlyIoError)
{
    // Valid small files of every readable format, then every truncation and many single-byte mutations:
    // each parse returns a mesh or throws IoError (any other exception fails the test).
    const std::string ply_ascii = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                                  "property float z\nelement face 2\nproperty list uchar int vertex_indices\n"
                                  "end_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";
    const std::pair<std::string, const char*> files[] = {
        {"v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1/1/1 2/2/2 3/3/3\nf -4 -2 -1\nl 1 2\n", "obj"},
        {"OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n", "off"},
        {ply_ascii, "ply"},
        {binary_square_ply(false), "ply"},
        {binary_square_ply(true), "ply"},
        {binary_square_stl(), "stl"},
        {"solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nendloop\nendfacet\n"
         "endsolid s\n",
         "stl"},
    };
    std::uint64_t state = 99;
    auto next = [&] {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return state >> 33;
    };
    const char interesting[] = {'0', '9', '-', ' ', '\n', '/', '#', '\0', '\xff', 'e', '.', 'n'};
    for (const auto& [text, ext] : files) {
        ASSERT_NO_THROW(parse(text, ext)) << ext;
        std::vector<std::string> variants;
        for (std::size_t n = 0; n < text.size(); ++n)
            variants.push_back(text.substr(0, n));
        for (int k = 0; k < 300; ++k) {
            std::string s = text;
            s[next() % s.size()] = k % 2 ? interesting[next() % sizeof interesting] : static_cast<char>(next());
            variants.push_back(s);
        }
        for (const std::string& s : variants)
            parse_or_throw_io_error(s, ext, "a variant");
    }
}
