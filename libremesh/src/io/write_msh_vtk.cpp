// Gmsh MSH 4.1 ascii writer (triangles, quads, polygons fan-triangulated or split into FEM elements, $ElementData) and legacy VTK POLYDATA writer (binary or ascii, cell data as one FIELD).
#include "io/fem_elements.h"
#include "io/text_writer.h"
#include "io/writers.h"
#include "remesh/core/errors.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>

namespace remesh::io::detail {
namespace {

/// The cell fields to write: the caller's, plus the region label when the mesh has one.
std::vector<CellField> fields_to_write(const PolygonMesh& mesh, const WriteOptions& options)
{
    std::vector<CellField> fields = options.cell_fields;
    if (options.face_colors && !mesh.face_region.empty())
        fields.push_back({"region", {mesh.face_region.begin(), mesh.face_region.end()}});
    return fields;
}

/// A name without whitespace or quotes (both formats delimit names with them).
std::string clean_name(const std::string& name)
{
    std::string s = name.empty() ? std::string("field") : name;
    std::replace_if(s.begin(), s.end(), [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '"'; }, '_');
    return s;
}

void append_msh_header(std::string& out, const PolygonMesh& mesh, const Elements& e, bool fem)
{
    out += "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
    if (e.split_polygons > 0)
        out += "$Comments\n" + std::to_string(e.split_polygons) + " polygons with more than four vertices were " +
               (fem ? "split into triangles and quads; their cell data is repeated on each element"
                    : "fan-triangulated from their first vertex; their cell data is repeated on each triangle") +
               "\n$EndComments\n";
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    if (!mesh.points.empty()) {
        lo = hi = mesh.points.front();
        for (const Vec3& p : mesh.points)
            lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    }
    out += "$Entities\n0 0 1 0\n1 ";
    append_point(out, lo);
    out += ' ';
    append_point(out, hi);
    out += " 0 0\n$EndEntities\n";
}

void append_msh_nodes(std::string& out, const PolygonMesh& mesh)
{
    const std::size_t n = mesh.points.size();
    out += "$Nodes\n";
    out += n == 0 ? "0 0 0 0\n" : "1 " + std::to_string(n) + " 1 " + std::to_string(n) + "\n";
    if (n > 0) {
        out += "2 1 0 " + std::to_string(n) + "\n";
        for (std::size_t v = 1; v <= n; ++v) {
            append_number(out, v);
            out += '\n';
        }
        for (const Vec3& p : mesh.points) {
            append_point(out, p);
            out += '\n';
        }
    }
    out += "$EndNodes\n";
}

void append_msh_block(std::string& out, int type, const std::vector<std::vector<int>>& cells, std::size_t& tag)
{
    out += "2 1 " + std::to_string(type) + " " + std::to_string(cells.size()) + "\n";
    for (const auto& cell : cells)
        append_element_line(out, ++tag, cell, " ");
}

void append_msh_elements(std::string& out, const Elements& e)
{
    const std::size_t total = e.triangles.size() + e.quads.size();
    const int blocks = !e.triangles.empty() + !e.quads.empty();
    out += "$Elements\n" + std::to_string(blocks) + " " + std::to_string(total) + " " +
           (total ? "1 " : "0 ") + std::to_string(total) + "\n";
    std::size_t tag = 0;
    if (!e.triangles.empty())
        append_msh_block(out, 2, e.triangles, tag);
    if (!e.quads.empty())
        append_msh_block(out, 3, e.quads, tag);
    out += "$EndElements\n";
}

void append_msh_field(std::string& out, const CellField& field, const Elements& e)
{
    const std::size_t total = e.triangles.size() + e.quads.size();
    out += "$ElementData\n1\n\"" + clean_name(field.name) + "\"\n1\n0\n3\n0\n1\n" + std::to_string(total) + "\n";
    std::size_t tag = 0;
    for (const auto* faces : {&e.triangle_face, &e.quad_face})
        for (int f : *faces) {
            append_number(out, ++tag);
            out += ' ';
            append_number(out, field.values[f]);
            out += '\n';
        }
    out += "$EndElementData\n";
}

/// The cells of a VTK file: the faces, or with fem the elements of split_faces; face[k] is cell k's face.
struct VtkCells {
    std::vector<std::vector<int>> cells;
    std::vector<int> face;
};

VtkCells vtk_cells(const PolygonMesh& mesh, bool fem)
{
    VtkCells c;
    if (!fem) {
        c.cells = mesh.faces;
        for (std::size_t f = 0; f < mesh.faces.size(); ++f)
            c.face.push_back(static_cast<int>(f));
        return c;
    }
    Elements e = split_faces(mesh, true);
    c.cells = std::move(e.triangles);
    c.cells.insert(c.cells.end(), e.quads.begin(), e.quads.end());
    c.face = std::move(e.triangle_face);
    c.face.insert(c.face.end(), e.quad_face.begin(), e.quad_face.end());
    return c;
}

/// Appends the values of a legacy VTK file: ascii text (one item per line), or the big-endian binary that the
/// format prescribes, in which NaN and infinities load as they are.
struct VtkSink {
    explicit VtkSink(bool binary_) : binary(binary_) {}

    template <class T>
    void put(T value)
    {
        if (!binary) {
            if (!line_start)
                out += ' ';
            if constexpr (std::is_floating_point_v<T>)
                append_number(out, static_cast<double>(value));
            else
                append_number(out, static_cast<long long>(value));
            line_start = false;
            return;
        }
        unsigned char raw[sizeof(T)];
        std::memcpy(raw, &value, sizeof(T));
        if constexpr (std::endian::native == std::endian::little)
            std::reverse(raw, raw + sizeof(T));
        out.append(reinterpret_cast<const char*>(raw), sizeof(T));
    }
    void put_line(std::initializer_list<double> values)
    {
        for (double v : values)
            put(v);
        end_line();
    }
    void end_line()
    {
        if (!binary)
            out += '\n';
        line_start = true;
    }
    /// A binary block ends with a newline before the next keyword.
    void end_block()
    {
        if (binary)
            out += '\n';
    }

    bool binary;
    bool line_start = true;
    std::string out;
};

} // namespace

std::string format_msh(const PolygonMesh& mesh, const WriteOptions& options)
{
    const Elements elements = split_faces(mesh, options.fem_elements);
    std::string out;
    append_msh_header(out, mesh, elements, options.fem_elements);
    append_msh_nodes(out, mesh);
    append_msh_elements(out, elements);
    for (const CellField& field : fields_to_write(mesh, options))
        append_msh_field(out, field, elements);
    return out;
}

std::string format_vtk(const PolygonMesh& mesh, const WriteOptions& options)
{
    const std::vector<CellField> fields = fields_to_write(mesh, options);
    if (!options.binary)
        for (const CellField& field : fields)
            for (std::size_t f = 0; f < field.values.size(); ++f)
                if (!std::isfinite(field.values[f]))
                    throw InvalidInput("cannot write ascii VTK: cell field '" + field.name + "' is " +
                                       (std::isnan(field.values[f]) ? "NaN" : "infinite") + " at face " +
                                       std::to_string(f) + " (VTK's ascii reader stops there; write binary VTK)");
    const VtkCells cells = vtk_cells(mesh, options.fem_elements);
    VtkSink sink(options.binary);
    std::string& out = sink.out;
    out = "# vtk DataFile Version 3.0\nquadmesh polygon mesh\n";
    out += options.binary ? "BINARY\n" : "ASCII\n";
    out += "DATASET POLYDATA\nPOINTS " + std::to_string(mesh.points.size()) + " double\n";
    for (const Vec3& p : mesh.points)
        sink.put_line({p.x(), p.y(), p.z()});
    sink.end_block();
    std::size_t size = 0;
    for (const auto& face : cells.cells)
        size += face.size() + 1;
    out += "POLYGONS " + std::to_string(cells.cells.size()) + " " + std::to_string(size) + "\n";
    for (const auto& face : cells.cells) {
        sink.put(static_cast<std::int32_t>(face.size()));
        for (int v : face)
            sink.put(static_cast<std::int32_t>(v));
        sink.end_line();
    }
    sink.end_block();
    // One FIELD with every array: VTK's legacy reader loads each array of a field, while of several SCALARS it
    // keeps only the first unless told to read all.
    if (!fields.empty())
        out += "CELL_DATA " + std::to_string(cells.cells.size()) + "\nFIELD FieldData " + std::to_string(fields.size()) +
               "\n";
    for (const CellField& field : fields) {
        out += clean_name(field.name) + " 1 " + std::to_string(cells.cells.size()) + " double\n";
        for (int f : cells.face) {
            sink.put(field.values[f]);
            sink.end_line();
        }
        sink.end_block();
    }
    if (options.vertex_normals && !mesh.normals.empty()) {
        out += "POINT_DATA " + std::to_string(mesh.points.size()) + "\nNORMALS normals double\n";
        for (const Vec3& n : mesh.normals)
            sink.put_line({n.x(), n.y(), n.z()});
        sink.end_block();
    }
    return std::move(out);
}

} // namespace remesh::io::detail
