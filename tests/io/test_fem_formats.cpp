// The readers of what FEM users have (Gmsh MSH 2.2/4.1, legacy VTK, Abaqus/CalculiX .inp) on hand-written files of each variant, round trips through the writers, and malformed files whose error names the line.
#include "remesh/core/errors.h"
#include "remesh/io/io.h"
#include "reader_bytes.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>

#include <unistd.h>

using namespace remesh;
using test::put;
namespace fs = std::filesystem;

namespace {

/// The unit cube's corners (index = x + 2y + 4z order of the tables below) and its six faces, counter-clockwise
/// seen from outside.
const std::vector<Vec3> kCorners = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                    {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const std::vector<std::vector<int>> kFaces = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                              {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}};

void expect_cube(const PolygonMesh& m)
{
    ASSERT_EQ(m.points.size(), kCorners.size());
    for (std::size_t v = 0; v < kCorners.size(); ++v)
        EXPECT_EQ(m.points[v], kCorners[v]) << "vertex " << v;
    EXPECT_EQ(m.faces, kFaces);
}

/// The (integer) coordinates of a corner as text, separated by separator.
std::string coordinates(const Vec3& p, const char* separator = " ")
{
    return std::to_string(int(p.x())) + separator + std::to_string(int(p.y())) + separator + std::to_string(int(p.z()));
}

/// The cube's node lines "tag x y z" with tags first + step * index.
std::string node_lines(int first, int step, const char* separator = " ")
{
    std::string s;
    for (std::size_t v = 0; v < kCorners.size(); ++v)
        s += std::to_string(first + step * static_cast<int>(v)) + separator + coordinates(kCorners[v], separator) + "\n";
    return s;
}

/// The cube's faces as MSH element lines: ids from first_id, then `fields`, then node tags node_first + node_step * v.
std::string element_lines(int first_id, const std::string& fields, int node_first, int node_step)
{
    std::string s;
    int id = first_id;
    for (const auto& f : kFaces) {
        s += std::to_string(id++);
        s += fields;
        for (int v : f)
            s += ' ' + std::to_string(node_first + node_step * v);
        s += "\n";
    }
    return s;
}

/// Appends the cube's corners as binary values of type T.
template <class T>
void put_corners(std::string& s, bool big_endian)
{
    for (const Vec3& p : kCorners)
        for (int k = 0; k < 3; ++k)
            put<T>(s, static_cast<T>(p[k]), big_endian);
}

/// The cube's corners as ascii VTK points, one per line.
std::string vtk_points()
{
    std::string s;
    for (const Vec3& p : kCorners)
        s += coordinates(p) + "\n";
    return s;
}

/// The cube's faces as ascii VTK cells "4 a b c d" of the layout before 5.0.
std::string vtk_quads()
{
    std::string s;
    for (const auto& f : kFaces)
        s += "4 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + " " +
             std::to_string(f[3]) + "\n";
    return s;
}

PolygonMesh read(const std::string& bytes, const char* extension)
{
    return io::read_mesh_from_bytes(bytes, extension, std::string("test.") + extension);
}

/// The message of the IoError that reading throws, the file named "test.EXTENSION".
std::string error_of(const std::string& bytes, const char* extension)
{
    return test::io_error(bytes, extension, std::string("test.") + extension);
}

} // namespace

TEST(MshReader, Ascii22WithPointsLinesAndSparseTags)
{
    std::string s = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n2 1 \"the box\"\n$EndPhysicalNames\n"
                    "$Nodes\n8\n" + node_lines(5, 3) + "$EndNodes\n$Elements\n8\n1 15 2 0 1 5\n2 1 2 0 1 5 8\n";
    s += element_lines(3, " 3 2 1 7", 5, 3) + "$EndElements\n";
    expect_cube(read(s, "msh"));
}

TEST(MshReader, Ascii41WithEntitiesAndBlocks)
{
    std::string s = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 0 1 0\n1 0 0 0 1 1 1 0 0\n$EndEntities\n"
                    "$Nodes\n2 8 10 24\n2 1 0 5\n10\n12\n14\n16\n18\n";
    for (int v = 0; v < 5; ++v)
        s += coordinates(kCorners[v]) + "\n";
    s += "2 1 1 3\n20\n22\n24\n";
    for (int v = 5; v < 8; ++v) // parametric: u v after x y z
        s += coordinates(kCorners[v]) + " 0.5 0.25\n";
    s += "$EndNodes\n$Elements\n2 7 1 7\n1 3 1 1\n1 10 12\n2 1 3 6\n";
    s += element_lines(2, "", 10, 2) + "$EndElements\n";
    expect_cube(read(s, "msh"));
}

TEST(MshReader, Binary22)
{
    std::string s = "$MeshFormat\n2.2 1 8\n";
    put<std::int32_t>(s, 1);
    s += "\n$EndMeshFormat\n$Nodes\n8\n";
    for (std::size_t v = 0; v < kCorners.size(); ++v) {
        put<std::int32_t>(s, static_cast<int>(v) + 1);
        for (int k = 0; k < 3; ++k)
            put<double>(s, kCorners[v][k]);
    }
    s += "\n$EndNodes\n$Elements\n6\n";
    put<std::int32_t>(s, 3); // quads
    put<std::int32_t>(s, 6);
    put<std::int32_t>(s, 2); // two tags each
    for (std::size_t f = 0; f < kFaces.size(); ++f) {
        put<std::int32_t>(s, static_cast<int>(f) + 1);
        put<std::int32_t>(s, 1);
        put<std::int32_t>(s, 1);
        for (int v : kFaces[f])
            put<std::int32_t>(s, v + 1);
    }
    s += "\n$EndElements\n";
    expect_cube(read(s, "msh"));
}

TEST(MshReader, Binary41)
{
    std::string s = "$MeshFormat\n4.1 1 8\n";
    put<std::int32_t>(s, 1);
    s += "\n$EndMeshFormat\n$Nodes\n";
    for (std::uint64_t v : {1, 8, 1, 8})
        put<std::uint64_t>(s, v);
    for (std::int32_t v : {2, 1, 0})
        put<std::int32_t>(s, v);
    put<std::uint64_t>(s, 8);
    for (std::uint64_t t = 1; t <= 8; ++t)
        put<std::uint64_t>(s, t);
    put_corners<double>(s, false);
    s += "\n$EndNodes\n$Elements\n";
    for (std::uint64_t v : {1, 6, 1, 6})
        put<std::uint64_t>(s, v);
    for (std::int32_t v : {2, 1, 3})
        put<std::int32_t>(s, v);
    put<std::uint64_t>(s, 6);
    for (std::size_t f = 0; f < kFaces.size(); ++f) {
        put<std::uint64_t>(s, f + 1);
        for (int v : kFaces[f])
            put<std::uint64_t>(s, static_cast<std::uint64_t>(v) + 1);
    }
    s += "\n$EndElements\n";
    expect_cube(read(s, "msh"));
}

TEST(VtkReader, AsciiPolydataSkipsLinesAndAttributes)
{
    std::string s = "# vtk DataFile Version 3.0\na cube\nASCII\nDATASET POLYDATA\nPOINTS 8 float\n" + vtk_points();
    s += "LINES 1 3\n2 0 1\nPOLYGONS 6 30\n" + vtk_quads();
    s += "CELL_DATA 7\nSCALARS region int 1\nLOOKUP_TABLE default\n0 1 2 3 4 5 6\n";
    expect_cube(read(s, "vtk"));
}

TEST(VtkReader, AsciiUnstructuredGridWithCellTypes)
{
    std::string s = "# vtk DataFile Version 2.0\ncube\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 double\n" +
                    vtk_points() + "CELLS 8 35\n1 0\n2 0 1\n" + vtk_quads();
    s += "CELL_TYPES 8\n1\n3\n9\n9\n9\n9\n9\n9\n";
    expect_cube(read(s, "vtk"));
}

TEST(VtkReader, BinaryBigEndianPolydata)
{
    std::string s = "# vtk DataFile Version 3.0\ncube\nBINARY\nDATASET POLYDATA\nPOINTS 8 float\n";
    put_corners<float>(s, true);
    s += "\nPOLYGONS 6 30\n";
    for (const auto& f : kFaces) {
        put<std::int32_t>(s, 4, true);
        for (int v : f)
            put<std::int32_t>(s, v, true);
    }
    s += "\n";
    expect_cube(read(s, "vtk"));
}

TEST(VtkReader, BinaryUnstructuredGridVersion51Offsets)
{
    std::string s = "# vtk DataFile Version 5.1\ncube\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 double\n";
    put_corners<double>(s, true);
    s += "\nMETADATA\nINFORMATION 0\n\nCELLS 7 24\nOFFSETS vtktypeint64\n";
    for (std::int64_t o = 0; o <= 24; o += 4)
        put<std::int64_t>(s, o, true);
    s += "\nCONNECTIVITY vtktypeint64\n";
    for (const auto& f : kFaces)
        for (int v : f)
            put<std::int64_t>(s, v, true);
    s += "\nCELL_TYPES 6\n";
    for (int k = 0; k < 6; ++k)
        put<std::int32_t>(s, 9, true);
    s += "\n";
    expect_cube(read(s, "vtk"));
}

TEST(InpReader, SurfaceElementsSetsAndSkippedKeywords)
{
    std::string s = "*HEADING\nthe cube, in Abaqus\n** a comment\n*node, nset=nall\n" + node_lines(101, 1, ", ") +
                    "*MATERIAL, NAME=STEEL\n*ELASTIC\n210e9, 0.3\n*ELEMENT, TYPE=T3D2, ELSET=EDGES\n1, 101, 102\n";
    const char* types[] = {"S4", "S4R", "M3D4", "CPS4", "S8R", "S4"};
    for (std::size_t f = 0; f < kFaces.size(); ++f) {
        s += std::string("*ELEMENT, TYPE=") + types[f] + ", ELSET=EALL\n" + std::to_string(10 + f);
        for (int v : kFaces[f])
            s += ", " + std::to_string(101 + v);
        if (std::string(types[f]) == "S8R") // mid-side nodes, continued on a second line
            s += ",\n101, 102, 103,\n104";
        s += "\n";
    }
    s += "*ELSET, ELSET=REGION_0, GENERATE\n10, 14, 2\n*ELSET, ELSET=REGION_3\n11, 13\n15\n*ELSET, ELSET=LOADS\n10\n";
    const PolygonMesh m = read(s, "inp");
    expect_cube(m);
    EXPECT_EQ(m.face_region, (std::vector<int>{0, 3, 0, 3, 0, 3}));
}

TEST(InpReader, TrianglesOfEachType)
{
    std::string s = "*NODE\n1, 0, 0, 0\n2, 1, 0\n3, 0, 1, 0\n4, 1, 1, 0.5\n";
    s += "*ELEMENT, TYPE=S3\n1, 1, 2, 3\n*ELEMENT, TYPE=M3D3\n2, 2, 4, 3\n*ELEMENT, TYPE=CPS3\n3, 1, 3, 4\n";
    const PolygonMesh m = read(s, "inp");
    ASSERT_EQ(m.points.size(), 4u);
    EXPECT_EQ(m.points[1], Vec3(1, 0, 0)) << "a missing z is 0";
    EXPECT_EQ(m.faces, (std::vector<std::vector<int>>{{0, 1, 2}, {1, 3, 2}, {0, 2, 3}}));
    EXPECT_TRUE(m.face_region.empty());
}

TEST(FemReaders, VolumeElementsAreRefusedWithAMessage)
{
    const std::string inp = "*NODE\n" + node_lines(1, 1, ", ") + "*ELEMENT, TYPE=C3D8\n1, 1, 2, 3, 4, 5, 6, 7, 8\n";
    EXPECT_NE(error_of(inp, "inp").find("test.inp:10: volume elements are not read (TYPE=C3D8)"), std::string::npos)
        << error_of(inp, "inp");
    const std::string msh = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n8\n" + node_lines(1, 1) +
                            "$EndNodes\n$Elements\n1\n1 5 0 1 2 3 4 5 6 7 8\n$EndElements\n";
    EXPECT_NE(error_of(msh, "msh").find("test.msh:17: volume elements are not read (Gmsh type 5, hexahedron)"),
              std::string::npos)
        << error_of(msh, "msh");
    const std::string vtk = "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 float\n"
                            "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1\n"
                            "CELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n";
    EXPECT_NE(error_of(vtk, "vtk").find("test.vtk:10: volume cells are not read (VTK cell type 12)"), std::string::npos)
        << error_of(vtk, "vtk");
}

TEST(FemReaders, MalformedFilesNameTheLine)
{
    const std::string msh_head = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n";
    struct Case {
        std::string bytes;
        const char* extension;
        std::string expected;
    };
    const Case cases[] = {
        {msh_head + "8\n" + node_lines(1, 1).substr(0, 30), "msh", "test.msh:9: truncated file"},
        {msh_head + "2\n1 0 0 0\n2 0 0 x\n$EndNodes\n", "msh", "test.msh:7: malformed coordinate 'x'"},
        {msh_head + "1\n1 0 0 0\n$EndNodes\n$Elements\n1\n1 2 0 1 1 9\n$EndElements\n", "msh",
         "test.msh:10: an element refers to node 9"},
        {msh_head + "3\n1 0 0 0\n$EndNodes\n", "msh", "test.msh:7: malformed node tag '$EndNodes'"},
        {"# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0\n", "vtk",
         "test.vtk:7: truncated file"},
        {"# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
         "POLYGONS 1 5\n3 0 1 2\n",
         "vtk", "test.vtk:8: the cells use 4 entries, the header says 5"},
        {"# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
         "POLYGONS 1 4\n3 0 1 3\n",
         "vtk", "test.vtk:8: point index 3 is out of range (3 points)"},
        {"*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n*ELEMENT, TYPE=S3\n1, 1, 2\n", "inp", "test.inp:5: truncated element"},
        {"*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 0, 1, 0\n*ELEMENT, TYPE=S3\n1, 1, 2, 3, 4\n", "inp",
         "test.inp:6: an element of 4 nodes where its type has 3"},
        {"*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 0, 1, 0\n*ELEMENT, TYPE=S3\n1, 1, 2, 7\n", "inp",
         "test.inp:6: the element refers to node 7, which is not defined"},
        {"*NODE\n1, 0, zero, 0\n", "inp", "test.inp:2: malformed coordinate 'zero'"},
        {"** deck\n*INCLUDE, INPUT=mesh.inp\n", "inp", "test.inp:2: *INCLUDE reads another file, which is not followed"},
    };
    for (const Case& c : cases) {
        const std::string message = error_of(c.bytes, c.extension);
        EXPECT_NE(message.find(c.expected), std::string::npos) << "expected '" << c.expected << "', got '" << message << "'";
    }
}

namespace {

/// A closed mesh of quads and triangles with regions: the quad cube with its top face split into two triangles.
PolygonMesh cube_with_triangles()
{
    PolygonMesh m;
    m.points = kCorners;
    m.faces = kFaces;
    m.faces[1] = {4, 5, 6};
    m.faces.push_back({4, 6, 7});
    m.face_region = {0, 1, 2, 2, 3, 4, 1};
    m.points[6] = Vec3(1 + 1.0 / 3e9, 1.0 / 3.0 + 2.0 / 3.0, 1 - 1e-12); // no short decimals
    return m;
}

/// The faces with their region labels, sorted: writers may group faces by element type.
std::vector<std::pair<std::vector<int>, int>> labeled_faces(const PolygonMesh& m, bool labels)
{
    std::vector<std::pair<std::vector<int>, int>> out;
    for (std::size_t f = 0; f < m.faces.size(); ++f)
        out.emplace_back(m.faces[f], labels ? m.face_region.at(f) : -1);
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

TEST(FemRoundTrip, MshVtkAndInpKeepPositionsAndFaces)
{
    const fs::path dir = fs::temp_directory_path() / ("remesh_fem_round_trip_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const PolygonMesh m = cube_with_triangles();
    struct Variant {
        const char* file;
        bool binary, labels;
    };
    for (const Variant& v : {Variant{"a.msh", false, false}, Variant{"a.vtk", false, false},
                             Variant{"b.vtk", true, false}, Variant{"a.inp", false, true}}) {
        SCOPED_TRACE(v.file);
        io::WriteOptions options;
        options.binary = v.binary;
        const std::string path = (dir / v.file).string();
        io::write_mesh(m, path, options);
        const PolygonMesh back = io::read_mesh(path);
        ASSERT_EQ(back.points.size(), m.points.size());
        for (std::size_t p = 0; p < m.points.size(); ++p)
            EXPECT_EQ(back.points[p], m.points[p]) << "point " << p << " (exact: shortest round-trip text or doubles)";
        EXPECT_EQ(labeled_faces(back, v.labels), labeled_faces(m, v.labels));
    }
    fs::remove_all(dir);
}

// With FEM elements, a pentagon comes back from each format as a triangle and a quad covering the same area
// and turning the same way (the split itself is tested in test_fem_elements.cpp).
TEST(FemRoundTrip, PolygonsComeBackAsElements)
{
    const fs::path dir = fs::temp_directory_path() / ("remesh_fem_elements_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    PolygonMesh m;
    m.points = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {0, 1, 0}}; // (1, 1) is a T-joint
    m.faces = {{0, 1, 2, 3, 4}};
    for (const char* file : {"p.msh", "p.vtk", "p.inp"}) {
        SCOPED_TRACE(file);
        io::WriteOptions options;
        options.fem_elements = true;
        io::write_mesh(m, (dir / file).string(), options);
        const PolygonMesh back = io::read_mesh((dir / file).string());
        ASSERT_EQ(back.faces.size(), 2u);
        double area = 0;
        for (const auto& f : back.faces) {
            EXPECT_TRUE(f.size() == 3 || f.size() == 4);
            for (std::size_t k = 1; k + 1 < f.size(); ++k)
                area += (back.points[f[k]] - back.points[f[0]]).cross(back.points[f[k + 1]] - back.points[f[0]]).z() / 2;
        }
        EXPECT_NEAR(area, 2.0, 1e-12) << "the elements cover the pentagon once, counter-clockwise";
    }
    fs::remove_all(dir);
}
