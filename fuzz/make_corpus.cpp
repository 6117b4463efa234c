// Writes the seed corpora of the fuzz targets: slices of the meshes of data/ (the first faces, and the faces around each problem) in every readable format.
#include "io/writers.h"
#include "remesh/core/errors.h"
#include "remesh/io/io.h"
#include "remesh/io/validate.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using remesh::PolygonMesh;
using remesh::Vec3;

namespace {

/// The faces `chosen` of m with only the vertices they use, renumbered in order of first use.
PolygonMesh sub_mesh(const PolygonMesh& m, const std::vector<int>& chosen)
{
    PolygonMesh out;
    std::map<int, int> to;
    for (int f : chosen) {
        std::vector<int> face;
        for (int v : m.faces[f]) {
            if (v < 0 || v >= static_cast<int>(m.points.size()))
                continue;
            const auto [it, inserted] = to.emplace(v, static_cast<int>(out.points.size()));
            if (inserted)
                out.points.push_back(m.points[v]);
            face.push_back(it->second);
        }
        out.faces.push_back(std::move(face));
    }
    return out;
}

std::vector<int> first_faces(const PolygonMesh& m, std::size_t n)
{
    std::vector<int> f(std::min(n, m.faces.size()));
    for (std::size_t i = 0; i < f.size(); ++i)
        f[i] = static_cast<int>(i);
    return f;
}

/// Faces on a boundary, non-manifold or inconsistently oriented edge, or degenerate, with their neighbors.
std::vector<int> problem_faces(const PolygonMesh& m, std::size_t most)
{
    std::map<std::pair<int, int>, std::vector<std::pair<int, bool>>> edges; // (lo, hi) -> (face, forward)
    std::set<int> seeds;
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        const auto& face = m.faces[f];
        std::set<int> distinct(face.begin(), face.end());
        if (distinct.size() < 3 || distinct.size() != face.size())
            seeds.insert(static_cast<int>(f));
        for (std::size_t k = 0; k < face.size(); ++k) {
            const int a = face[k], b = face[(k + 1) % face.size()];
            edges[{std::min(a, b), std::max(a, b)}].push_back({static_cast<int>(f), a < b});
        }
    }
    std::map<int, std::vector<int>> neighbors;
    for (const auto& [e, uses] : edges) {
        const bool odd = uses.size() != 2 || uses[0].second == uses[1].second;
        for (const auto& [f, forward] : uses) {
            if (odd)
                seeds.insert(f);
            for (const auto& [g, gf] : uses)
                if (g != f)
                    neighbors[f].push_back(g);
        }
    }
    std::vector<int> chosen;
    std::set<int> taken;
    for (int s : seeds) { // each problem with one ring of neighbors, until the budget is used
        if (chosen.size() >= most)
            break;
        for (int f : std::vector<int>{s}) {
            if (taken.insert(f).second)
                chosen.push_back(f);
            for (int g : neighbors[f])
                if (taken.insert(g).second)
                    chosen.push_back(g);
        }
    }
    std::sort(chosen.begin(), chosen.end());
    return chosen;
}

void write_file(const fs::path& path, const std::string& bytes)
{
    std::ofstream(path, std::ios::binary) << bytes;
}

/// Fan triangles of every face with at least three vertices.
std::vector<std::array<Vec3, 3>> triangles(const PolygonMesh& m)
{
    std::vector<std::array<Vec3, 3>> t;
    for (const auto& f : m.faces)
        for (std::size_t k = 1; k + 1 < f.size(); ++k)
            t.push_back({m.points[f[0]], m.points[f[k]], m.points[f[k + 1]]});
    return t;
}

Vec3 normal_of(const std::array<Vec3, 3>& t)
{
    const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
    return n.norm() > 0 ? Vec3(n.normalized()) : Vec3::Zero();
}

std::string stl_ascii(const PolygonMesh& m)
{
    std::string s = "solid seed\n";
    for (const auto& t : triangles(m)) {
        const Vec3 n = normal_of(t);
        s += "  facet normal " + std::to_string(n.x()) + " " + std::to_string(n.y()) + " " + std::to_string(n.z()) +
             "\n    outer loop\n";
        for (const Vec3& p : t) {
            char line[160];
            std::snprintf(line, sizeof line, "      vertex %.9g %.9g %.9g\n", p.x(), p.y(), p.z());
            s += line;
        }
        s += "    endloop\n  endfacet\n";
    }
    return s + "endsolid seed\n";
}

void put_float(std::string& s, double v)
{
    const float f = static_cast<float>(v);
    unsigned char raw[4];
    std::memcpy(raw, &f, 4); // this generator runs on little-endian machines only
    s.append(reinterpret_cast<const char*>(raw), 4);
}

std::string stl_binary(const PolygonMesh& m)
{
    const auto tris = triangles(m);
    std::string s(80, ' ');
    std::memcpy(s.data(), "binary seed", 11);
    const auto n = static_cast<std::uint32_t>(tris.size());
    for (int k = 0; k < 4; ++k)
        s += static_cast<char>((n >> (8 * k)) & 0xff);
    for (const auto& t : tris) {
        const Vec3 nn = normal_of(t);
        for (int k = 0; k < 3; ++k)
            put_float(s, nn[k]);
        for (const Vec3& p : t)
            for (int k = 0; k < 3; ++k)
                put_float(s, p[k]);
        s += std::string(2, '\0');
    }
    return s;
}

/// One seed mesh in every format, named after its origin.
void write_all(const fs::path& out, const std::string& name, const PolygonMesh& m, bool for_check)
{
    remesh::io::WriteOptions opt;
    write_file(out / "obj" / (name + ".obj"), remesh::io::detail::format_obj(m, opt));
    write_file(out / "off" / (name + ".off"), remesh::io::detail::format_off(m, opt));
    opt.binary = false;
    write_file(out / "ply_ascii" / (name + ".ply"), remesh::io::detail::format_ply(m, opt));
    opt.binary = true;
    write_file(out / "ply_binary" / (name + ".ply"), remesh::io::detail::format_ply(m, opt));
    write_file(out / "stl_ascii" / (name + ".stl"), stl_ascii(m));
    write_file(out / "stl_binary" / (name + ".stl"), stl_binary(m));
    write_file(out / "msh" / (name + ".msh"), remesh::io::detail::format_msh(m, opt));
    write_file(out / "vtk" / (name + ".vtk"), remesh::io::detail::format_vtk(m, opt));
    write_file(out / "inp" / (name + ".inp"), remesh::io::detail::format_inp(m, opt));
    opt.binary = false;
    write_file(out / "vtk" / (name + "_ascii.vtk"), remesh::io::detail::format_vtk(m, opt));
    if (for_check)
        write_file(out / "check" / (name + ".obj"), remesh::io::detail::format_obj(m, remesh::io::WriteOptions{}));
}

/// Hand-written seeds for what the meshes of data/ never use (normals, groups, negative indices, variants).
void write_handmade(const fs::path& out)
{
    write_file(out / "obj" / "features.obj",
               "# normals, texture coordinates, groups, lines, negative indices\nmtllib x.mtl\no thing\n"
               "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\n"
               "g region_3\ns 1\nusemtl m\nf 1//1 2//2 3//3\nf -4/1/4 -2/1/2 -1/1/1\ng other\nf 1/1 2/1 4/1\nl 1 2 3\n");
    write_file(out / "obj" / "quads.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nf 1 2 3 4\nf 2 5 6 3\n");
    write_file(out / "off" / "variants.off", "COFF 4 2 0 # counts on the header line\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n"
                                             "1 1 0 0 0 255 255\n0 1 0 9 9 9 9\n3 0 1 2 255 0 0\n3 0 2 3\n");
    write_file(out / "off" / "normals.off", "NOFF\n# comment\n3 1 0\n\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n");
    write_file(out / "ply_ascii" / "properties.ply",
               "ply\nformat ascii 1.0\ncomment hand made\nobj_info x\nelement vertex 4\nproperty float x\nproperty float y\n"
               "property float z\nproperty float nx\nproperty float ny\nproperty float nz\nproperty uchar red\n"
               "element face 2\nproperty list uchar int vertex_indices\nproperty list int float texcoord\n"
               "element edge 1\nproperty int vertex1\nproperty int vertex2\nelement other 1\nproperty short s\nend_header\n"
               "0 0 0 0 0 1 255\n1 0 0 0 0 1 0\n1 1 0 0 0 1 0\n0 1 0 0 0 1 0\n3 0 1 2 2 0.5 0.5\n3 0 2 3 0\n0 1\n-7\n");
    std::string be = "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
                     "property double z\nelement face 1\nproperty list uchar uint vertex_index\nend_header\n";
    const double coords[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    for (double c : coords) {
        unsigned char raw[8];
        std::memcpy(raw, &c, 8);
        std::reverse(raw, raw + 8);
        be.append(reinterpret_cast<const char*>(raw), 8);
    }
    be += '\3';
    for (std::uint32_t v : {0u, 1u, 2u})
        be += std::string{'\0', '\0', '\0', static_cast<char>(v)};
    write_file(out / "ply_binary" / "big_endian.ply", be);
    write_file(out / "check" / "quads.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nf 1 2 3 4\nf 2 5 6 3\n");
    write_file(out / "check" / "pinch.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv -1 0 0\nv 0 -1 0\nf 1 2 3\nf 1 4 5\n");
    write_file(out / "check" / "fin.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n");
    // Closed solids for the remesh target: a tetrahedron and a cube of quads.
    write_file(out / "check" / "tetrahedron.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n");
    write_file(out / "check" / "cube.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                                           "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
    write_file(out / "check" / "flipped.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 1 1 0\nv 9 9 9\nf 1 2 3\nf 2 3 4\nf 3 3 5\n");
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::cerr << "usage: fuzz_make_corpus DATA_DIR OUT_DIR\n";
        return 2;
    }
    const fs::path data = argv[1], out = argv[2];
    for (const char* sub : {"obj", "off", "ply_ascii", "ply_binary", "stl_ascii", "stl_binary", "msh", "vtk", "inp", "check"})
        fs::create_directories(out / sub);
    std::vector<fs::path> inputs;
    for (const auto& entry : fs::directory_iterator(data))
        if (entry.path().extension() == ".ply")
            inputs.push_back(entry.path());
    std::sort(inputs.begin(), inputs.end());
    int written = 0;
    for (const fs::path& path : inputs) {
        PolygonMesh m;
        try {
            m = remesh::io::read_mesh(path.string());
        } catch (const remesh::Error& e) {
            std::cerr << "skipped " << path << ": " << e.what() << "\n";
            continue;
        }
        const std::string stem = path.stem().string();
        // Small seeds fuzz fast: the first faces (a patch, as files list nearby faces together) and the problems.
        write_all(out, stem + "_first16", sub_mesh(m, first_faces(m, 16)), false);
        write_all(out, stem + "_first120", sub_mesh(m, first_faces(m, 120)), true);
        const std::vector<int> problems = problem_faces(m, 120);
        if (!problems.empty())
            write_all(out, stem + "_problems", sub_mesh(m, problems), true);
        written += problems.empty() ? 2 : 3;
    }
    write_handmade(out);
    std::cout << written << " seed meshes from " << inputs.size() << " files, in every format, under " << out << "\n";
    return 0;
}
