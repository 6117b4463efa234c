// OFF reader (OFF, COFF, NOFF, CNOFF, STOFF variants, ascii): vertex normals kept, vertex and face colors ignored.
#include "io/readers.h"
#include "io/text_scanner.h"

namespace remesh::io::detail {
namespace {

class OffReader {
public:
    OffReader(std::string_view bytes, const std::string& path) : scan_(bytes, path) {}

    PolygonMesh run()
    {
        std::string_view rest = next_content_line("the OFF header");
        read_header(rest);
        std::string_view probe = rest;
        if (next_token(probe).empty()) // the counts may share the header's line
            rest = next_content_line("the vertex and face counts");
        read_counts(rest);
        for (std::int64_t v = 0; v < num_vertices_; ++v)
            read_vertex(next_content_line(counted("vertex", v, num_vertices_)));
        for (std::int64_t f = 0; f < num_faces_; ++f)
            read_face(next_content_line(counted("face", f, num_faces_)));
        return std::move(mesh_);
    }

private:
    static std::string counted(const char* what, std::int64_t i, std::int64_t n)
    {
        return std::string(what) + " " + std::to_string(i + 1) + " of " + std::to_string(n);
    }

    /// The next line that is not empty once its '#' comment is cut off.
    std::string_view next_content_line(const std::string& expected)
    {
        while (scan_.next_line()) {
            std::string_view line = scan_.line();
            line = line.substr(0, line.find('#'));
            std::string_view probe = line;
            if (!next_token(probe).empty())
                return line;
        }
        scan_.fail("truncated file: expected " + expected);
    }

    /// "[ST][C][N][4]OFF" possibly followed by the counts on the same line; leaves rest after the keyword.
    void read_header(std::string_view& rest)
    {
        std::string_view keyword = next_token(rest);
        if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF")
            scan_.fail("not an OFF file (header " + quoted(keyword) + ")");
        std::string_view prefix = keyword.substr(0, keyword.size() - 3);
        auto take = [&](std::string_view p) {
            const bool found = prefix.substr(0, p.size()) == p;
            if (found)
                prefix.remove_prefix(p.size());
            return found;
        };
        take("ST");
        take("C");
        has_normals_ = take("N");
        take("4");
        if (!prefix.empty())
            scan_.fail("unsupported OFF variant " + quoted(keyword));
        std::string_view probe = rest;
        if (next_token(probe) == "BINARY")
            scan_.fail("binary OFF is not supported");
    }

    void read_counts(std::string_view rest)
    {
        std::int64_t counts[2] = {0, 0};
        for (std::int64_t& c : counts) {
            const std::string_view token = next_token(rest);
            if (!parse_integer(token, c) || c < 0)
                scan_.fail("malformed count " + quoted(token));
        }
        // Every vertex and face takes at least two bytes: bound the counts before reserving memory.
        const auto budget = static_cast<std::int64_t>(scan_.remaining_bytes()) / 2 + 1;
        if (counts[0] > budget || counts[1] > budget || counts[0] > 0x7ffffffe)
            scan_.fail("vertex or face count larger than the file can hold");
        num_vertices_ = counts[0];
        num_faces_ = counts[1];
        mesh_.points.reserve(static_cast<std::size_t>(num_vertices_));
        mesh_.faces.reserve(static_cast<std::size_t>(num_faces_));
    }

    Vec3 read_triple(std::string_view& rest, const char* what)
    {
        Vec3 p;
        for (int k = 0; k < 3; ++k) {
            const std::string_view token = next_token(rest);
            if (token.empty())
                scan_.fail(std::string(what) + " with fewer than three coordinates");
            if (!parse_double(token, p[k]))
                scan_.fail("malformed number " + quoted(token));
        }
        return p;
    }

    void read_vertex(std::string_view rest)
    {
        mesh_.points.push_back(read_triple(rest, "vertex"));
        if (has_normals_)
            mesh_.normals.push_back(read_triple(rest, "vertex normal"));
    }

    void read_face(std::string_view rest)
    {
        const std::string_view count_token = next_token(rest);
        std::int64_t n = 0;
        if (!parse_integer(count_token, n) || n < 0 || n > static_cast<std::int64_t>(rest.size()))
            scan_.fail("malformed face size " + quoted(count_token));
        std::vector<int> face;
        face.reserve(static_cast<std::size_t>(n));
        for (std::int64_t k = 0; k < n; ++k) {
            const std::string_view token = next_token(rest);
            std::int64_t v = 0;
            if (token.empty())
                scan_.fail("face with fewer indices than its size " + std::to_string(n));
            if (!parse_integer(token, v))
                scan_.fail("malformed vertex index " + quoted(token));
            if (v < 0 || v >= num_vertices_)
                scan_.fail("vertex index " + std::to_string(v) + " is out of range (" +
                           std::to_string(num_vertices_) + " vertices)");
            face.push_back(static_cast<int>(v));
        }
        mesh_.faces.push_back(std::move(face)); // anything after the indices is a face color: ignored
    }

    LineScanner scan_;
    PolygonMesh mesh_;
    bool has_normals_ = false;
    std::int64_t num_vertices_ = 0, num_faces_ = 0;
};

} // namespace

PolygonMesh read_off(std::string_view bytes, const std::string& path) { return OffReader(bytes, path).run(); }

} // namespace remesh::io::detail
