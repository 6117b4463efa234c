// End to end with real FEM programs: CalculiX solves a pressurized spherical shell meshed by `quadmesh remesh` as .inp (membrane theory), and `quadmesh report` reads Gmsh's recombined quad mesh of a box (MSH 2.2 and 4.1, ascii and binary) and our own .inp.
#include "remesh/io/io.h"
#include "test_meshes.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace remesh;
namespace fs = std::filesystem;

namespace {

const std::string kQuadmesh = REMESH_QUADMESH_EXE;

/// A fresh temporary folder for one test.
fs::path work_dir(const std::string& name)
{
    const fs::path dir = fs::temp_directory_path() / ("quadmesh_fem_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string read_text(const fs::path& path)
{
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

int run(const std::string& command) { return std::system(command.c_str()); }

/// The nodes and the element count of an .inp, parsed here independently of the library's reader.
struct InpData {
    std::map<int, Vec3> nodes;
    int elements = 0;
};

InpData parse_inp(const fs::path& path)
{
    InpData d;
    std::ifstream in(path);
    std::string line, block;
    while (std::getline(in, line)) {
        if (line.rfind("**", 0) == 0)
            continue;
        if (!line.empty() && line[0] == '*') {
            block = line.substr(0, line.find(','));
            continue;
        }
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream ls(line);
        int id = 0;
        if (block == "*NODE") {
            Vec3 p;
            ls >> id >> p.x() >> p.y() >> p.z();
            d.nodes[id] = p;
        } else if (block == "*ELEMENT" && ls >> id) {
            ++d.elements;
        }
    }
    return d;
}

/// The node of the largest coordinate k.
int extreme_node(const InpData& d, int k)
{
    int best = d.nodes.begin()->first;
    for (const auto& [id, p] : d.nodes)
        if (p[k] > d.nodes.at(best)[k])
            best = id;
    return best;
}

/// S11 + S22 + S33 at every integration point of the "stresses" blocks of a CalculiX .dat file, by element.
std::map<int, std::vector<double>> stress_traces(const fs::path& dat)
{
    std::map<int, std::vector<double>> traces;
    std::ifstream in(dat);
    std::string line;
    bool in_stresses = false;
    while (std::getline(in, line)) {
        if (line.find("stresses") != std::string::npos) {
            in_stresses = true;
            continue;
        }
        std::istringstream ls(line);
        int element = 0, point = 0;
        double s[6];
        if (in_stresses && ls >> element >> point >> s[0] >> s[1] >> s[2] >> s[3] >> s[4] >> s[5])
            traces[element].push_back(s[0] + s[1] + s[2]);
    }
    return traces;
}

nlohmann::json report_json(const fs::path& mesh, const fs::path& json)
{
    EXPECT_EQ(run(kQuadmesh + " report " + mesh.string() + " --json " + json.string() + " --quiet"), 0) << mesh;
    return nlohmann::json::parse(read_text(json));
}

/// A closed, connected, manifold surface of genus 0 as `quadmesh report` measures it.
void expect_closed_sphere_topology(const nlohmann::json& report)
{
    const auto& t = report.at("topology");
    EXPECT_GT(t.at("faces").get<int>(), 0);
    EXPECT_EQ(t.at("boundary_edges").get<int>(), 0);
    EXPECT_EQ(t.at("non_manifold_edges").get<int>(), 0);
    EXPECT_EQ(t.at("components").get<int>(), 1);
    EXPECT_EQ(t.at("euler_characteristic").get<int>(), 2);
}

class CalculixShell : public ::testing::Test {
protected:
    void SetUp() override
    {
        if (std::string(REMESH_CCX_EXE).empty())
            GTEST_SKIP() << "CalculiX (ccx) not found at configure time (scripts/install-deps installs calculix-ccx)";
        dir_ = work_dir("calculix");
        // A unit sphere of 19,880 triangles (UV sphere, 71 rings), outward oriented.
        io::write_mesh(test::make_sphere(71), (dir_ / "sphere.obj").string());
        ASSERT_EQ(run(kQuadmesh + " remesh " + (dir_ / "sphere.obj").string() + " -o " + (dir_ / "shell.inp").string() +
                      " --faces 1500 --quiet"),
                  0);
    }
    void TearDown() override
    {
        if (!HasFailure() && !dir_.empty())
            fs::remove_all(dir_);
    }

    /// The deck: steel shell of thickness t on EALL, unit pressure, 3-2-1 supports at the nodes of largest x
    /// (x, y, z fixed), largest y (x and z fixed: only the rotation about the line joining the two is left)
    /// and largest z (x fixed: that rotation too), which remove the rigid motions without reactions to the
    /// self-equilibrated pressure.
    void write_deck(const InpData& d) const
    {
        const int a = extreme_node(d, 0), b = extreme_node(d, 1), c = extreme_node(d, 2);
        std::ofstream deck(dir_ / "deck.inp");
        deck << "*INCLUDE, INPUT=shell.inp\n*MATERIAL, NAME=STEEL\n*ELASTIC\n210e9, 0.3\n"
             << "*SHELL SECTION, ELSET=EALL, MATERIAL=STEEL\n" << kThickness << "\n"
             << "*BOUNDARY\n" << a << ", 1, 3\n" << b << ", 1, 1\n" << b << ", 3, 3\n" << c << ", 1, 1\n"
             << "*STEP\n*STATIC\n*DLOAD\nEALL, P, 1.\n*EL PRINT, ELSET=EALL\nS\n*END STEP\n";
    }

    static constexpr double kThickness = 0.01;
    fs::path dir_;
};

} // namespace

// Membrane theory of a thin sphere (radius R = 1, thickness t, pressure p): sigma = p R / (2 t) in both tangent
// directions, and the radial stress runs from -p to 0 across the wall (|sigma_r| <= p, 1% of p R / t here), so the
// trace S11 + S22 + S33 of the 3D stress, which does not depend on the axes CalculiX prints in, is p R / t within
// 1%. Its sign: CalculiX applies a shell's pressure along the shell normal (the right-hand rule of the element's
// nodes), and our elements are counter-clockwise seen from outside, so P = 1 pushes outward, like an inside
// pressure: tension, a positive trace. An element inverted by a bad split would be pushed inward and show
// compression, so every element's mean trace must be positive too.
TEST_F(CalculixShell, PressurizedSphereMatchesMembraneTheory)
{
    const InpData inp = parse_inp(dir_ / "shell.inp");
    ASSERT_GT(inp.elements, 1000);
    write_deck(inp);
    ASSERT_EQ(run("cd " + dir_.string() + " && " + REMESH_CCX_EXE + " -i deck > ccx.log 2>&1"), 0)
        << read_text(dir_ / "ccx.log");
    const std::string log = read_text(dir_ / "ccx.log");
    EXPECT_EQ(log.find("*ERROR"), std::string::npos) << log;

    const auto traces = stress_traces(dir_ / "deck.dat");
    ASSERT_EQ(static_cast<int>(traces.size()), inp.elements) << "every element has stresses";
    double sum = 0;
    std::size_t points = 0;
    int compressed = 0;
    for (const auto& [element, values] : traces) {
        double element_sum = 0;
        for (double s : values)
            element_sum += s;
        sum += element_sum;
        points += values.size();
        compressed += element_sum <= 0;
    }
    const double expected = 1.0 * 1.0 / kThickness; // p R / t
    const double mean = sum / static_cast<double>(points);
    std::printf("mean stress trace %.4g over %zu integration points of %d elements; p R / t = %.4g\n", mean, points,
                inp.elements, expected);
    EXPECT_NEAR(mean, expected, 0.03 * expected);
    EXPECT_EQ(compressed, 0) << "elements whose mean stress trace has the wrong sign";
}

// Our own .inp reads back through the library and the CLI: the closed sphere, every element a face.
TEST_F(CalculixShell, ReportReadsTheInpBack)
{
    const InpData inp = parse_inp(dir_ / "shell.inp");
    const nlohmann::json report = report_json(dir_ / "shell.inp", dir_ / "shell.json");
    expect_closed_sphere_topology(report);
    EXPECT_EQ(report.at("topology").at("faces").get<int>(), inp.elements);
    EXPECT_EQ(report.at("topology").at("vertices").get<int>(), static_cast<int>(inp.nodes.size()));
    const PolygonMesh back = io::read_mesh((dir_ / "shell.inp").string());
    for (const auto& face : back.faces)
        EXPECT_TRUE(face.size() == 3 || face.size() == 4);
}

// Gmsh's recombined quad mesh of a box, in each MSH version and encoding, is a closed all-quad surface of genus 0.
TEST(GmshBox, ReportReadsEveryMshVariantAsAClosedSurface)
{
    if (std::string(REMESH_GMSH_EXE).empty())
        GTEST_SKIP() << "gmsh not found at configure time (scripts/install-deps installs gmsh)";
    const fs::path dir = work_dir("gmsh");
    std::ofstream(dir / "box.geo") << "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 1, 0.6, 0.4};\n"
                                   << "Mesh.RecombineAll = 1;\nMesh.MeshSizeMax = 0.1;\n";
    for (const std::string variant : {"msh41", "msh41 -bin", "msh22", "msh22 -bin"}) {
        SCOPED_TRACE(variant);
        const fs::path msh = dir / "box.msh";
        ASSERT_EQ(run(std::string(REMESH_GMSH_EXE) + " -2 " + (dir / "box.geo").string() + " -format " + variant +
                      " -o " + msh.string() + " > " + (dir / "gmsh.log").string() + " 2>&1"),
                  0);
        const nlohmann::json report = report_json(msh, dir / "box.json");
        expect_closed_sphere_topology(report);
        const auto& sizes = report.at("topology").at("face_sizes");
        EXPECT_EQ(sizes.size(), 1u) << sizes.dump();
        EXPECT_TRUE(sizes.contains("4")) << "recombined: quads only";
        EXPECT_EQ(run(kQuadmesh + " check " + msh.string() + " > /dev/null"), 0);
    }
    fs::remove_all(dir);
}
