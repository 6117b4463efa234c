// Abaqus / CalculiX mesh data writer (.inp, for *INCLUDE in an analysis deck): nodes, S4 and S3 shell elements, an element set per region and a node set of the feature edges.
#include "io/fem_elements.h"
#include "io/text_writer.h"
#include "io/writers.h"

#include <algorithm>
#include <map>

namespace remesh::io::detail {
namespace {

/// Abaqus reads at most 16 entries on a data line, CalculiX at most 20 characters in a field.
constexpr int kPerLine = 16;
constexpr int kFieldWidth = 20;

void append_id_list(std::string& out, const std::vector<int>& ids)
{
    for (std::size_t k = 0; k < ids.size(); ++k) {
        append_number(out, ids[k]);
        out += (k + 1) % kPerLine == 0 || k + 1 == ids.size() ? "\n" : ", ";
    }
}

void append_nodes(std::string& out, const PolygonMesh& mesh)
{
    out += "*NODE, NSET=NALL\n";
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
        append_number(out, v + 1);
        for (int k = 0; k < 3; ++k) {
            out += ", ";
            append_number_within(out, mesh.points[v][k], kFieldWidth);
        }
        out += '\n';
    }
}

/// One *ELEMENT block; ids continue from `id`.
void append_elements(std::string& out, const char* type, const std::vector<std::vector<int>>& elements, int& id)
{
    if (elements.empty())
        return;
    out += std::string("*ELEMENT, TYPE=") + type + ", ELSET=EALL\n";
    for (const auto& element : elements)
        append_element_line(out, static_cast<std::size_t>(++id), element, ", ");
}

/// *ELSET REGION_k of the elements of each face of region k >= 0 (quads first, as numbered).
void append_region_sets(std::string& out, const PolygonMesh& mesh, const Elements& e)
{
    std::map<int, std::vector<int>> sets;
    int id = 0;
    for (const auto* faces : {&e.quad_face, &e.triangle_face})
        for (int f : *faces) {
            ++id;
            if (const int region = face_label(mesh, f); region >= 0)
                sets[region].push_back(id);
        }
    for (const auto& [region, ids] : sets) {
        out += "*ELSET, ELSET=REGION_" + std::to_string(region) + "\n";
        append_id_list(out, ids);
    }
}

void append_feature_nodes(std::string& out, const PolygonMesh& mesh)
{
    std::vector<int> ids;
    for (const auto& edge : mesh.feature_edges)
        ids.insert(ids.end(), {edge[0] + 1, edge[1] + 1});
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    if (ids.empty())
        return;
    out += "*NSET, NSET=FEATURE_EDGES\n";
    append_id_list(out, ids);
}

} // namespace

std::string format_inp(const PolygonMesh& mesh, const WriteOptions& options)
{
    const Elements e = split_faces(mesh, true);
    std::string out = "** quadmesh: mesh data for an Abaqus / CalculiX deck (*INCLUDE, INPUT=this file): ";
    out += std::to_string(e.quads.size()) + " S4 and " + std::to_string(e.triangles.size()) + " S3 elements in EALL";
    if (e.split_polygons > 0)
        out += ", " + std::to_string(e.split_polygons) + " polygons split into them";
    out += "\n";
    append_nodes(out, mesh);
    int id = 0;
    append_elements(out, "S4", e.quads, id);
    append_elements(out, "S3", e.triangles, id);
    if (options.face_colors)
        append_region_sets(out, mesh, e);
    if (options.feature_edges)
        append_feature_nodes(out, mesh);
    return out;
}

} // namespace remesh::io::detail
