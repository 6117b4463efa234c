// PLY writer, ascii or binary little endian: double vertices, optional normals, uchar face colors, edge element.
#include "io/text_writer.h"
#include "io/writers.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace remesh::io::detail {
namespace {

/// Appends values either as ascii text (space separated, one element per line) or as little-endian binary.
class PlySink {
public:
    PlySink(std::string& out, bool binary) : out_(out), binary_(binary) {}

    template <class T>
    void put(T value)
    {
        if (!binary_) {
            if (!line_start_)
                out_ += ' ';
            if constexpr (std::is_floating_point_v<T>)
                append_number(out_, static_cast<double>(value));
            else
                append_number(out_, static_cast<long long>(value));
            line_start_ = false;
            return;
        }
        unsigned char raw[sizeof(T)];
        std::memcpy(raw, &value, sizeof(T));
        if constexpr (std::endian::native == std::endian::big)
            std::reverse(raw, raw + sizeof(T));
        out_.append(reinterpret_cast<const char*>(raw), sizeof(T));
    }
    void end_item()
    {
        if (!binary_)
            out_ += '\n';
        line_start_ = true;
    }

private:
    std::string& out_;
    bool binary_;
    bool line_start_ = true;
};

struct PlyLayout {
    bool normals, colors, edges, wide_counts;
};

std::string ply_header(const PolygonMesh& mesh, const WriteOptions& options, const PlyLayout& l)
{
    std::string h = "ply\nformat ";
    h += options.binary ? "binary_little_endian 1.0\n" : "ascii 1.0\n";
    h += "comment written by quadmesh\n";
    h += "element vertex " + std::to_string(mesh.points.size()) + "\n";
    h += "property double x\nproperty double y\nproperty double z\n";
    if (l.normals)
        h += "property double nx\nproperty double ny\nproperty double nz\n";
    h += "element face " + std::to_string(mesh.faces.size()) + "\n";
    h += l.wide_counts ? "property list uint int vertex_indices\n" : "property list uchar int vertex_indices\n";
    if (l.colors)
        h += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    if (l.edges)
        h += "element edge " + std::to_string(mesh.feature_edges.size()) +
             "\nproperty int vertex1\nproperty int vertex2\n";
    return h + "end_header\n";
}

} // namespace

std::string format_ply(const PolygonMesh& mesh, const WriteOptions& options)
{
    std::size_t largest = 0;
    for (const auto& face : mesh.faces)
        largest = std::max(largest, face.size());
    const PlyLayout layout{options.vertex_normals && !mesh.normals.empty(),
                           options.face_colors && !mesh.face_region.empty(),
                           options.feature_edges && !mesh.feature_edges.empty(), largest > 255};
    std::string out = ply_header(mesh, options, layout);
    PlySink sink(out, options.binary);
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
        for (int k = 0; k < 3; ++k)
            sink.put(mesh.points[v][k]);
        if (layout.normals)
            for (int k = 0; k < 3; ++k)
                sink.put(mesh.normals[v][k]);
        sink.end_item();
    }
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        if (layout.wide_counts)
            sink.put(static_cast<std::uint32_t>(mesh.faces[f].size()));
        else
            sink.put(static_cast<std::uint8_t>(mesh.faces[f].size()));
        for (int v : mesh.faces[f])
            sink.put(static_cast<std::int32_t>(v));
        if (layout.colors) {
            const Vec3 c = region_color(face_label(mesh, f));
            for (int k = 0; k < 3; ++k)
                sink.put(static_cast<std::uint8_t>(std::lround(255.0 * c[k])));
        }
        sink.end_item();
    }
    if (layout.edges)
        for (const auto& [a, b] : mesh.feature_edges) {
            sink.put(static_cast<std::int32_t>(a));
            sink.put(static_cast<std::int32_t>(b));
            sink.end_item();
        }
    return out;
}

} // namespace remesh::io::detail
