// Mesh file dispatch by extension (read_mesh, write_mesh) and the region color palette.
#include "remesh/io/io.h"

#include "io/file_bytes.h"
#include "io/readers.h"
#include "io/writers.h"
#include "remesh/core/errors.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

namespace remesh::io {
namespace {

std::string lower_extension(std::string_view extension)
{
    std::string e(extension);
    if (!e.empty() && e.front() == '.')
        e.erase(0, 1);
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e;
}

std::string extension_of(const std::string& path)
{
    return lower_extension(std::filesystem::path(path).extension().string());
}

Vec3 hsv_to_rgb(double h, double s, double v)
{
    const double c = v * s;
    const double hp = h * 6.0;
    const double x = c * (1.0 - std::abs(std::fmod(hp, 2.0) - 1.0));
    const int sector = static_cast<int>(hp) % 6;
    const Vec3 table[6] = {{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}};
    return table[sector] + Vec3::Constant(v - c);
}

using Reader = PolygonMesh (*)(std::string_view, const std::string&);

/// The reader of a lower-case extension; throws IoError naming the readable ones if there is none.
Reader reader_of(const std::string& e, const std::string& name)
{
    static const std::pair<const char*, Reader> kReaders[] = {
        {"obj", detail::read_obj}, {"off", detail::read_off}, {"ply", detail::read_ply}, {"stl", detail::read_stl},
        {"msh", detail::read_msh}, {"vtk", detail::read_vtk}, {"inp", detail::read_inp},
    };
    for (const auto& [extension, reader] : kReaders)
        if (e == extension)
            return reader;
    throw IoError(name + ": unknown mesh format '" + e + "' (readable: .obj .off .ply .stl .msh .vtk .inp)");
}

} // namespace

PolygonMesh read_mesh_from_bytes(std::string_view bytes, std::string_view extension, const std::string& name)
{
    if (bytes.empty())
        throw IoError(name + ": empty file");
    return reader_of(lower_extension(extension), name)(bytes, name);
}

PolygonMesh read_mesh(const std::string& path)
{
    const std::string e = extension_of(path);
    reader_of(e, path);
    const std::string bytes = detail::read_file_bytes(path);
    return read_mesh_from_bytes(bytes, e, path);
}

void write_mesh(const PolygonMesh& mesh, const std::string& path, const WriteOptions& options)
{
    detail::check_writable(mesh, options);
    const std::string e = extension_of(path);
    std::string bytes;
    if (e == "obj")
        bytes = detail::format_obj(mesh, options);
    else if (e == "off")
        bytes = detail::format_off(mesh, options);
    else if (e == "ply")
        bytes = detail::format_ply(mesh, options);
    else if (e == "glb" || e == "gltf")
        bytes = detail::format_gltf(mesh, options, e == "glb");
    else if (e == "msh")
        bytes = detail::format_msh(mesh, options);
    else if (e == "vtk")
        bytes = detail::format_vtk(mesh, options);
    else if (e == "inp")
        bytes = detail::format_inp(mesh, options);
    else
        throw IoError(path + ": unknown output format '" + e + "' (writable: .obj .off .ply .glb .gltf .msh .vtk .inp)");
    detail::write_file_atomically(path, bytes);
}

Vec3 region_color(int region)
{
    if (region < 0)
        return Vec3::Constant(0.6);
    // Golden-ratio steps around the hue circle; saturation and value cycle so neighbors in index differ twice.
    constexpr double kGolden = 0.618033988749894848;
    const double hue = std::fmod(0.11 + region * kGolden, 1.0);
    const double saturation = 0.85 - 0.25 * (region % 3) / 2.0;
    const double value = 0.95 - 0.2 * ((region / 3) % 2);
    return hsv_to_rgb(hue, saturation, value);
}

namespace detail {

void check_writable(const PolygonMesh& mesh, const WriteOptions& options)
{
    const auto n = static_cast<long long>(mesh.points.size());
    for (std::size_t f = 0; f < mesh.faces.size(); ++f)
        for (int v : mesh.faces[f])
            if (v < 0 || v >= n)
                throw InvalidInput("cannot write: face " + std::to_string(f) + " refers to vertex " +
                                   std::to_string(v) + " (" + std::to_string(n) + " vertices)");
    for (std::size_t e = 0; e < mesh.feature_edges.size(); ++e)
        for (int v : mesh.feature_edges[e])
            if (v < 0 || v >= n)
                throw InvalidInput("cannot write: feature edge " + std::to_string(e) + " refers to vertex " +
                                   std::to_string(v) + " (" + std::to_string(n) + " vertices)");
    if (!mesh.face_region.empty() && mesh.face_region.size() != mesh.faces.size())
        throw InvalidInput("cannot write: face_region has " + std::to_string(mesh.face_region.size()) +
                           " entries for " + std::to_string(mesh.faces.size()) + " faces");
    if (!mesh.normals.empty() && mesh.normals.size() != mesh.points.size())
        throw InvalidInput("cannot write: normals has " + std::to_string(mesh.normals.size()) + " entries for " +
                           std::to_string(mesh.points.size()) + " vertices");
    for (const CellField& field : options.cell_fields)
        if (field.values.size() != mesh.faces.size())
            throw InvalidInput("cannot write: cell field '" + field.name + "' has " +
                               std::to_string(field.values.size()) + " values for " +
                               std::to_string(mesh.faces.size()) + " faces");
}

} // namespace detail
} // namespace remesh::io
