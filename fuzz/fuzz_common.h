// Shared oracles of the libFuzzer targets: only IoError may leave a reader, a mesh that was read is consistent and survives a write/read round trip (OBJ or PLY; VTK too for the FEM formats).
#pragma once

#include "io/writers.h"
#include "remesh/core/errors.h"
#include "remesh/io/io.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

namespace remesh::fuzz {

/// Reports a broken oracle and aborts, which libFuzzer records as a crash with the input that caused it.
[[noreturn]] inline void fail(const std::string& what)
{
    std::fprintf(stderr, "fuzz oracle failed: %s\n", what.c_str());
    std::abort();
}

inline void require(bool ok, const std::string& what)
{
    if (!ok)
        fail(what);
}

/// Every index in range and every optional per-element array either empty or of the right length.
inline void check_consistent(const PolygonMesh& m)
{
    const auto n = static_cast<long long>(m.points.size());
    for (const auto& f : m.faces)
        for (int v : f)
            require(v >= 0 && v < n, "face index out of range after a successful read");
    for (const auto& e : m.feature_edges)
        require(e[0] >= 0 && e[0] < n && e[1] >= 0 && e[1] < n, "feature edge index out of range");
    require(m.normals.empty() || m.normals.size() == m.points.size(), "normals do not match the vertices");
    require(m.face_region.empty() || m.face_region.size() == m.faces.size(), "face_region does not match the faces");
}

inline bool same_double(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

inline int label(const PolygonMesh& m, std::size_t f) { return f < m.face_region.size() ? m.face_region[f] : -1; }

/// b is a when read back: same points (bit for bit, NaN as NaN), faces, and, where kept, labels and feature edges.
inline void check_same(const PolygonMesh& a, const PolygonMesh& b, const char* format, bool labels)
{
    const std::string where = std::string(" after a round trip through ") + format;
    require(a.points.size() == b.points.size(), "vertex count changed" + where);
    require(a.faces == b.faces, "faces changed" + where);
    for (std::size_t v = 0; v < a.points.size(); ++v)
        for (int k = 0; k < 3; ++k)
            require(same_double(a.points[v][k], b.points[v][k]), "coordinate changed" + where);
    if (labels)
        for (std::size_t f = 0; f < a.faces.size(); ++f)
            require(label(a, f) == label(b, f), "face label changed" + where);
    require(a.feature_edges == b.feature_edges, "feature edges changed" + where);
}

/// Writes m as OBJ, binary PLY or ascii PLY (`which` = 0, 1, 2) and reads it back: the writers never emit what
/// the readers refuse, and nothing changes on the way.
inline void check_round_trip(const PolygonMesh& m, int which)
{
    // OBJ needs a vertex and cannot say "face without vertices"; PLY lists hold at most 255 (uchar) or more.
    bool obj_ok = !m.points.empty();
    for (const auto& f : m.faces)
        obj_ok = obj_ok && !f.empty();
    io::WriteOptions opt;
    try {
        io::detail::check_writable(m, opt);
    } catch (const InvalidInput&) {
        fail("a mesh that was read is not writable");
    }
    if (which == 0 && obj_ok) {
        const std::string text = io::detail::format_obj(m, opt);
        try {
            check_same(m, io::read_mesh_from_bytes(text, "obj", "roundtrip.obj"), "OBJ", true);
        } catch (const IoError& e) {
            fail(std::string("the OBJ writer's output is refused by the reader: ") + e.what());
        }
    }
    if (which != 0) {
        const bool binary = which == 1;
        opt.binary = binary;
        const std::string bytes = io::detail::format_ply(m, opt);
        try {
            check_same(m, io::read_mesh_from_bytes(bytes, "ply", "roundtrip.ply"), binary ? "binary PLY" : "ascii PLY",
                       false);
        } catch (const IoError& e) {
            fail(std::string("the PLY writer's output is refused by the reader: ") + e.what());
        }
    }
}

/// Writes m as binary legacy VTK (polygons as they are, coordinates as doubles) and reads it back: nothing changes.
inline void check_vtk_round_trip(const PolygonMesh& m)
{
    io::WriteOptions opt;
    opt.binary = true;
    const std::string bytes = io::detail::format_vtk(m, opt);
    try {
        check_same(m, io::read_mesh_from_bytes(bytes, "vtk", "roundtrip.vtk"), "binary VTK", false);
    } catch (const IoError& e) {
        fail(std::string("the VTK writer's output is refused by the reader: ") + e.what());
    }
}

/// The mesh of fuzzer bytes in the format of the extension, or nothing when the reader refuses them (IoError).
inline std::optional<PolygonMesh> read_fuzzed(std::string_view bytes, std::string_view extension)
{
    try {
        return io::read_mesh_from_bytes(bytes, extension, "fuzz");
    } catch (const IoError&) {
        return std::nullopt;
    }
}

inline std::string_view as_bytes(const std::uint8_t* data, std::size_t size)
{
    return {reinterpret_cast<const char*>(data), size};
}

/// Parses the bytes in the format of the extension; a success must give a consistent, round-trippable mesh.
/// With vtk_too (the readers of FEM formats), also through the VTK writer.
inline void check_reader(std::string_view bytes, std::string_view extension, bool vtk_too = false)
{
    const std::optional<PolygonMesh> read = read_fuzzed(bytes, extension);
    if (!read)
        return;
    const PolygonMesh& m = *read;
    check_consistent(m);
    check_round_trip(m, static_cast<int>(bytes.size() % 3)); // one format per input keeps the target fast
    if (vtk_too)
        check_vtk_round_trip(m);
}

} // namespace remesh::fuzz
