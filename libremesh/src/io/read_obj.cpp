// Wavefront OBJ reader: v, vn, f (v, v/vt, v//vn, v/vt/vn, negative indices, polygons), l as feature edges, g region_N groups.
#include "io/readers.h"
#include "io/text_scanner.h"

#include <optional>

namespace remesh::io::detail {
namespace {

class ObjReader {
public:
    ObjReader(std::string_view bytes, const std::string& path) : scan_(bytes, path) {}

    PolygonMesh run()
    {
        while (scan_.next_line())
            read_line(scan_.line());
        if (mesh_.points.empty())
            throw IoError(scan_.path() + ": no vertices ('v' lines) found: not an OBJ mesh");
        check_indices();
        if (!any_region_)
            mesh_.face_region.clear();
        if (normals_per_vertex_ && !mesh_.faces.empty() && normals_.size() == mesh_.points.size())
            mesh_.normals = std::move(normals_);
        return std::move(mesh_);
    }

private:
    void read_line(std::string_view rest)
    {
        const std::string_view keyword = next_token(rest);
        if (keyword == "v")
            read_vertex(rest);
        else if (keyword == "vn")
            read_normal(rest);
        else if (keyword == "f")
            read_face(rest);
        else if (keyword == "l")
            read_line_element(rest);
        else if (keyword == "g")
            read_group(rest);
        // Everything else (comments, vt, vn, o, s, usemtl, mtllib, curves...) carries nothing we keep.
    }

    void read_vertex(std::string_view rest)
    {
        Vec3 p;
        for (int k = 0; k < 3; ++k) {
            const std::string_view token = next_token(rest);
            if (token.empty())
                scan_.fail("vertex with fewer than three coordinates");
            if (!parse_double(token, p[k]))
                scan_.fail("malformed number " + quoted(token));
        }
        mesh_.points.push_back(p);
    }

    void read_normal(std::string_view rest)
    {
        Vec3 n;
        for (int k = 0; k < 3; ++k)
            if (!parse_double(next_token(rest), n[k]))
                scan_.fail("malformed vertex normal");
        normals_.push_back(n);
    }

    /// A 1-based (or negative, relative to count) OBJ index resolved to 0-based; not range checked.
    std::int64_t resolve_index(std::string_view index, std::string_view token, std::size_t count)
    {
        std::int64_t i = 0;
        if (!parse_integer(index, i))
            scan_.fail("malformed vertex index " + quoted(token));
        if (i == 0)
            scan_.fail("vertex index 0 (OBJ indices start at 1)");
        return i > 0 ? i - 1 : static_cast<std::int64_t>(count) + i;
    }

    /// Normals are per vertex only when every corner names the normal with its vertex's index.
    void note_normal_reference(std::string_view token, std::int64_t vertex)
    {
        const std::size_t first = token.find('/');
        const std::size_t second = first == std::string_view::npos ? first : token.find('/', first + 1);
        if (second == std::string_view::npos) {
            normals_per_vertex_ = false;
            return;
        }
        normals_per_vertex_ =
            normals_per_vertex_ && resolve_index(token.substr(second + 1), token, normals_.size()) == vertex;
    }

    /// The vertex index of a v, v/vt, v//vn or v/vt/vn reference, resolved (0-based) but not range checked.
    std::int64_t vertex_reference(std::string_view token)
    {
        const std::int64_t resolved = resolve_index(token.substr(0, token.find('/')), token, mesh_.points.size());
        if (resolved < 0)
            scan_.fail("relative vertex reference " + quoted(token) + " points before the first vertex");
        if (resolved > kMaxIndex)
            scan_.fail("vertex index " + quoted(token) + " is out of range");
        return resolved;
    }

    void read_face(std::string_view rest)
    {
        std::vector<int> face;
        for (std::string_view token = next_token(rest); !token.empty(); token = next_token(rest)) {
            face.push_back(static_cast<int>(vertex_reference(token)));
            note_normal_reference(token, face.back());
        }
        if (face.empty())
            scan_.fail("face without vertices");
        remember_line(face);
        mesh_.faces.push_back(std::move(face));
        mesh_.face_region.push_back(region_);
    }

    void read_line_element(std::string_view rest)
    {
        std::optional<int> previous;
        for (std::string_view token = next_token(rest); !token.empty(); token = next_token(rest)) {
            const int v = static_cast<int>(vertex_reference(token));
            if (previous) {
                mesh_.feature_edges.push_back({*previous, v});
                remember_line({*previous, v});
            }
            previous = v;
        }
    }

    /// "g region_N" (what write_mesh emits) sets the region of the following faces; other groups clear it.
    void read_group(std::string_view rest)
    {
        const std::string_view name = next_token(rest);
        constexpr std::string_view kPrefix = "region_";
        std::int64_t r = 0;
        region_ = -1;
        if (name.substr(0, kPrefix.size()) == kPrefix && parse_integer(name.substr(kPrefix.size()), r) && r >= 0 &&
            r <= kMaxIndex) {
            region_ = static_cast<int>(r);
            any_region_ = true;
        }
    }

    /// Positive indices may refer to vertices defined later in the file: remember the first line to blame.
    void remember_line(const std::vector<int>& refs)
    {
        for (int v : refs)
            if (v > max_index_) {
                max_index_ = v;
                max_index_line_ = scan_.line_number();
            }
    }

    void check_indices() const
    {
        if (max_index_ >= static_cast<std::int64_t>(mesh_.points.size()))
            throw IoError(scan_.path() + ":" + std::to_string(max_index_line_) + ": vertex index " +
                          std::to_string(max_index_ + 1) + " is out of range (" + std::to_string(mesh_.points.size()) +
                          " vertices)");
    }

    static constexpr std::int64_t kMaxIndex = 0x7ffffffe;

    LineScanner scan_;
    PolygonMesh mesh_;
    std::vector<Vec3> normals_;
    bool normals_per_vertex_ = true;
    int region_ = -1;
    bool any_region_ = false;
    std::int64_t max_index_ = -1;
    int max_index_line_ = 0;
};

} // namespace

PolygonMesh read_obj(std::string_view bytes, const std::string& path) { return ObjReader(bytes, path).run(); }

} // namespace remesh::io::detail
