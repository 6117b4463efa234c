// Wavefront OBJ writer (g region_N groups, l feature lines, optional vn) and OFF writer (per-face colors).
#include "io/text_writer.h"
#include "io/writers.h"

namespace remesh::io::detail {
namespace {

void append_obj_vertices(std::string& out, const PolygonMesh& mesh, bool normals)
{
    for (const Vec3& p : mesh.points) {
        out += "v ";
        append_point(out, p);
        out += '\n';
    }
    if (normals)
        for (const Vec3& n : mesh.normals) {
            out += "vn ";
            append_point(out, n);
            out += '\n';
        }
}

void append_obj_faces(std::string& out, const PolygonMesh& mesh, bool normals, bool groups)
{
    int current_group = -2;
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        const int label = face_label(mesh, f);
        if (groups && label != current_group) {
            out += label >= 0 ? "g region_" + std::to_string(label) + "\n" : std::string("g unlabeled\n");
            current_group = label;
        }
        out += 'f';
        for (int v : mesh.faces[f]) {
            out += ' ';
            append_number(out, v + 1);
            if (normals) {
                out += "//";
                append_number(out, v + 1);
            }
        }
        out += '\n';
    }
}

} // namespace

std::string format_obj(const PolygonMesh& mesh, const WriteOptions& options)
{
    const bool normals = options.vertex_normals && !mesh.normals.empty();
    const bool groups = options.face_colors && !mesh.face_region.empty();
    std::string out = "# quadmesh OBJ: " + std::to_string(mesh.points.size()) + " vertices, " +
                      std::to_string(mesh.faces.size()) + " faces\n";
    append_obj_vertices(out, mesh, normals);
    append_obj_faces(out, mesh, normals, groups);
    if (options.feature_edges && !mesh.feature_edges.empty()) {
        out += "# feature edges\n";
        for (const auto& [a, b] : mesh.feature_edges) {
            out += "l ";
            append_number(out, a + 1);
            out += ' ';
            append_number(out, b + 1);
            out += '\n';
        }
    }
    return out;
}

std::string format_off(const PolygonMesh& mesh, const WriteOptions& options)
{
    const bool colors = options.face_colors && !mesh.face_region.empty();
    std::string out = "OFF\n";
    append_number(out, mesh.points.size());
    out += ' ';
    append_number(out, mesh.faces.size());
    out += " 0\n";
    for (const Vec3& p : mesh.points) {
        append_point(out, p);
        out += '\n';
    }
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        append_number(out, mesh.faces[f].size());
        for (int v : mesh.faces[f]) {
            out += ' ';
            append_number(out, v);
        }
        if (colors) {
            const Vec3 c = region_color(face_label(mesh, f));
            for (int k = 0; k < 3; ++k) {
                out += ' ';
                append_number(out, static_cast<int>(std::lround(255.0 * c[k])));
            }
        }
        out += '\n';
    }
    return out;
}

} // namespace remesh::io::detail
