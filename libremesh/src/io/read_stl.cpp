// STL reader (ascii and binary): facets welded into shared vertices by exact coordinates.
#include "io/mesh_topology.h"
#include "io/readers.h"
#include "io/text_scanner.h"

#include <bit>
#include <cstring>
#include <unordered_map>

namespace remesh::io::detail {
namespace {

/// Gives each distinct exact position one vertex (+0 and -0 are the same; NaN positions are never shared).
class Welder {
public:
    int vertex(PolygonMesh& mesh, const Vec3& p)
    {
        const detail::PositionKey key{p.x() + 0.0, p.y() + 0.0, p.z() + 0.0};
        const auto [it, inserted] = index_.emplace(key, static_cast<int>(mesh.points.size()));
        if (inserted)
            mesh.points.push_back(p);
        return it->second;
    }

private:
    std::unordered_map<detail::PositionKey, int, detail::PositionHash> index_;
};

constexpr std::size_t kBinaryHeader = 84;
constexpr std::size_t kBinaryFacet = 50;

float little_endian_float(const char* p)
{
    unsigned char raw[4];
    std::memcpy(raw, p, 4);
    if constexpr (std::endian::native == std::endian::big)
        std::swap(raw[0], raw[3]), std::swap(raw[1], raw[2]);
    float v;
    std::memcpy(&v, raw, 4);
    return v;
}

std::uint32_t little_endian_u32(const char* p)
{
    const auto* b = reinterpret_cast<const unsigned char*>(p);
    return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
}

PolygonMesh read_binary(std::string_view bytes, const std::string& path)
{
    if (bytes.size() < kBinaryHeader)
        throw IoError(path + ": truncated binary STL: " + std::to_string(bytes.size()) +
                      " bytes, shorter than the 84-byte header");
    const std::uint64_t n = little_endian_u32(bytes.data() + 80);
    const std::uint64_t needed = kBinaryHeader + kBinaryFacet * n;
    if (needed > bytes.size())
        throw IoError(path + ": truncated binary STL: the header announces " + std::to_string(n) + " facets (" +
                      std::to_string(needed) + " bytes) but the file ends at byte " + std::to_string(bytes.size()));
    PolygonMesh mesh;
    Welder welder;
    mesh.faces.reserve(n);
    for (std::uint64_t f = 0; f < n; ++f) {
        const char* facet = bytes.data() + kBinaryHeader + kBinaryFacet * f;
        std::vector<int> face(3);
        for (int k = 0; k < 3; ++k) {
            const char* c = facet + 12 + 12 * k; // after the facet normal
            const Vec3 p(little_endian_float(c), little_endian_float(c + 4), little_endian_float(c + 8));
            face[k] = welder.vertex(mesh, p);
        }
        mesh.faces.push_back(std::move(face));
    }
    return mesh;
}

PolygonMesh read_ascii(std::string_view bytes, const std::string& path)
{
    LineScanner scan(bytes, path);
    PolygonMesh mesh;
    Welder welder;
    std::vector<int> facet;
    bool in_facet = false;
    while (scan.next_line()) {
        std::string_view rest = scan.line();
        const std::string_view keyword = next_token(rest);
        if (keyword == "facet") {
            if (in_facet)
                scan.fail("'facet' inside a facet");
            in_facet = true;
            facet.clear();
        } else if (keyword == "vertex") {
            if (!in_facet)
                scan.fail("'vertex' outside a facet");
            Vec3 p;
            for (int k = 0; k < 3; ++k) {
                const std::string_view token = next_token(rest);
                if (!parse_double(token, p[k]))
                    scan.fail("malformed number " + quoted(token));
            }
            facet.push_back(welder.vertex(mesh, p));
        } else if (keyword == "endfacet") {
            if (!in_facet)
                scan.fail("'endfacet' without 'facet'");
            mesh.faces.push_back(facet); // fewer than three vertices: kept, validation reports it as degenerate
            in_facet = false;
        } else if (keyword != "solid" && keyword != "outer" && keyword != "endloop" && keyword != "endsolid" &&
                   !keyword.empty()) {
            scan.fail("unexpected " + quoted(keyword) + " in an ascii STL");
        }
    }
    if (in_facet)
        scan.fail("truncated file: the last facet has no 'endfacet'");
    if (mesh.faces.empty())
        throw IoError(path + ": ascii STL without any facet");
    return mesh;
}

/// Binary when the size matches the facet count of the header exactly (binary headers may start with
/// "solid" too); otherwise ascii if it starts with "solid".
bool looks_binary(std::string_view bytes)
{
    if (bytes.size() >= kBinaryHeader &&
        kBinaryHeader + kBinaryFacet * std::uint64_t(little_endian_u32(bytes.data() + 80)) == bytes.size())
        return true;
    std::string_view rest = bytes.substr(0, 512);
    return next_token(rest) != "solid";
}

} // namespace

PolygonMesh read_stl(std::string_view bytes, const std::string& path)
{
    return looks_binary(bytes) ? read_binary(bytes, path) : read_ascii(bytes, path);
}

} // namespace remesh::io::detail
