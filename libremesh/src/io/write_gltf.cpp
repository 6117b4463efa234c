// glTF 2.0 writer (.glb and .gltf through tinygltf): triangles, per-face COLOR_0, optional NORMAL, feature edges as LINES.
#include "io/writers.h"

#include "remesh/core/errors.h"

#include <tiny_gltf.h>

#include <cstring>
#include <limits>
#include <sstream>

namespace remesh::io::detail {
namespace {

constexpr int kArrayBuffer = 34962;        // GL_ARRAY_BUFFER
constexpr int kElementArrayBuffer = 34963; // GL_ELEMENT_ARRAY_BUFFER

/// The vertex streams of the triangle primitive: shared vertices, or one vertex per corner when faces are colored.
struct TriangleStreams {
    std::vector<float> positions, normals, colors;
    std::vector<std::uint32_t> indices;
};

void push_vec3(std::vector<float>& out, const Vec3& v)
{
    for (int k = 0; k < 3; ++k)
        out.push_back(static_cast<float>(v[k]));
}

TriangleStreams triangle_streams(const PolygonMesh& mesh, bool normals, bool colors)
{
    TriangleStreams s;
    if (!colors) {
        for (std::size_t v = 0; v < mesh.points.size(); ++v) {
            push_vec3(s.positions, mesh.points[v]);
            if (normals)
                push_vec3(s.normals, mesh.normals[v]);
        }
    }
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        const auto& face = mesh.faces[f];
        for (std::size_t k = 1; k + 1 < face.size(); ++k)
            for (int v : {face[0], face[k], face[k + 1]}) {
                if (!colors) {
                    s.indices.push_back(static_cast<std::uint32_t>(v));
                    continue;
                }
                s.indices.push_back(static_cast<std::uint32_t>(s.positions.size() / 3));
                push_vec3(s.positions, mesh.points[v]);
                push_vec3(s.colors, region_color(face_label(mesh, f)));
                if (normals)
                    push_vec3(s.normals, mesh.normals[v]);
            }
    }
    return s;
}

/// Builds the buffer, views and accessors of a model one array at a time.
class ModelBuilder {
public:
    ModelBuilder() { model_.buffers.emplace_back(); }

    /// Appends a float VEC3 array (with min and max when asked) and returns its accessor.
    int vec3_accessor(const std::vector<float>& values, bool with_bounds)
    {
        tinygltf::Accessor a;
        a.bufferView = view(values.data(), values.size() * sizeof(float), kArrayBuffer);
        a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        a.type = TINYGLTF_TYPE_VEC3;
        a.count = values.size() / 3;
        if (with_bounds) {
            a.minValues.assign(3, std::numeric_limits<double>::infinity());
            a.maxValues.assign(3, -std::numeric_limits<double>::infinity());
            for (std::size_t i = 0; i < values.size(); ++i) {
                a.minValues[i % 3] = std::min(a.minValues[i % 3], double(values[i]));
                a.maxValues[i % 3] = std::max(a.maxValues[i % 3], double(values[i]));
            }
        }
        return add(std::move(a));
    }

    int index_accessor(const std::vector<std::uint32_t>& indices)
    {
        tinygltf::Accessor a;
        a.bufferView = view(indices.data(), indices.size() * sizeof(std::uint32_t), kElementArrayBuffer);
        a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        a.type = TINYGLTF_TYPE_SCALAR;
        a.count = indices.size();
        return add(std::move(a));
    }

    tinygltf::Model& model() { return model_; }

private:
    int view(const void* data, std::size_t bytes, int target)
    {
        auto& buffer = model_.buffers[0].data;
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = buffer.size();
        v.byteLength = bytes;
        v.target = target;
        buffer.resize(buffer.size() + bytes); // every array is 4-byte aligned: all components are 4 bytes
        std::memcpy(buffer.data() + v.byteOffset, data, bytes);
        model_.bufferViews.push_back(std::move(v));
        return static_cast<int>(model_.bufferViews.size()) - 1;
    }
    int add(tinygltf::Accessor a)
    {
        model_.accessors.push_back(std::move(a));
        return static_cast<int>(model_.accessors.size()) - 1;
    }

    tinygltf::Model model_;
};

void add_triangles(ModelBuilder& b, tinygltf::Mesh& gmesh, const TriangleStreams& s)
{
    tinygltf::Primitive p;
    p.mode = TINYGLTF_MODE_TRIANGLES;
    p.attributes["POSITION"] = b.vec3_accessor(s.positions, true);
    if (!s.normals.empty())
        p.attributes["NORMAL"] = b.vec3_accessor(s.normals, false);
    if (!s.colors.empty())
        p.attributes["COLOR_0"] = b.vec3_accessor(s.colors, false);
    p.indices = b.index_accessor(s.indices);
    gmesh.primitives.push_back(std::move(p));
}

void add_feature_lines(ModelBuilder& b, tinygltf::Mesh& gmesh, const PolygonMesh& mesh)
{
    std::vector<float> positions;
    for (const Vec3& p : mesh.points)
        push_vec3(positions, p);
    std::vector<std::uint32_t> indices;
    for (const auto& [a, c] : mesh.feature_edges)
        indices.insert(indices.end(), {static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(c)});
    tinygltf::Primitive p;
    p.mode = TINYGLTF_MODE_LINE;
    p.attributes["POSITION"] = b.vec3_accessor(positions, true);
    p.indices = b.index_accessor(indices);
    gmesh.primitives.push_back(std::move(p));
}

void require_finite(const PolygonMesh& mesh)
{
    for (std::size_t v = 0; v < mesh.points.size(); ++v)
        if (!mesh.points[v].allFinite())
            throw InvalidInput("cannot write glTF: vertex " + std::to_string(v) + " has a non-finite coordinate");
}

} // namespace

std::string format_gltf(const PolygonMesh& mesh, const WriteOptions& options, bool binary)
{
    require_finite(mesh);
    const bool normals = options.vertex_normals && !mesh.normals.empty();
    const bool colors = options.face_colors && !mesh.face_region.empty();
    ModelBuilder builder;
    tinygltf::Mesh gmesh;
    gmesh.name = "quadmesh";
    const TriangleStreams streams = triangle_streams(mesh, normals, colors);
    if (!streams.indices.empty())
        add_triangles(builder, gmesh, streams);
    if (options.feature_edges && !mesh.feature_edges.empty())
        add_feature_lines(builder, gmesh, mesh);

    tinygltf::Model& model = builder.model();
    model.asset.version = "2.0";
    model.asset.generator = "quadmesh";
    tinygltf::Node node;
    if (!gmesh.primitives.empty()) {
        model.meshes.push_back(std::move(gmesh));
        node.mesh = 0;
    }
    if (model.buffers[0].data.empty())
        model.buffers.clear();
    model.nodes.push_back(std::move(node));
    tinygltf::Scene scene;
    scene.nodes.push_back(0);
    model.scenes.push_back(std::move(scene));
    model.defaultScene = 0;

    std::ostringstream out;
    tinygltf::TinyGLTF gltf;
    if (!gltf.WriteGltfSceneToStream(&model, out, !binary, binary))
        throw IoError("glTF serialization failed");
    return out.str();
}

} // namespace remesh::io::detail
