// libFuzzer target: the whole remesh path (quadmesh remesh, delta 20%) on any OBJ the reader accepts: only typed errors may escape, and a result is a manifold mesh.
#include "fuzz_common.h"

#include "remesh/compose/pipeline.h"
#include "remesh/compose/stitch.h"
#include "remesh/io/validate.h"

#include <set>

namespace {

using remesh::fuzz::require;

/// What remesh promises of a mesh it returns (remesh/compose/pipeline.h, stitch.h).
void check_result(const remesh::TriMesh& input, const remesh::RemeshResult& r)
{
    const remesh::PolygonMesh& m = r.mesh;
    require(!m.faces.empty(), "remesh returned an empty mesh instead of an error");
    remesh::fuzz::check_consistent(m);
    require(m.face_region.size() == m.faces.size(), "remesh output without one region label per face");
    for (const auto& f : m.faces) {
        require(f.size() >= 3, "remesh output face with fewer than three vertices");
        require(std::set<int>(f.begin(), f.end()).size() == f.size(), "remesh output face with a repeated vertex");
    }
    require(remesh::count_non_manifold_edges(m) == 0, "remesh output is not an oriented manifold");
    bool closed = true;
    for (auto h : input.halfedges())
        closed = closed && !input.is_boundary(h);
    require(!closed || remesh::count_boundary_edges(m) == 0, "a closed input gave an output with boundary edges");
    for (const auto& p : m.points)
        require(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()), "remesh output with a non-finite point");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    std::optional<remesh::PolygonMesh> read = remesh::fuzz::read_fuzzed(remesh::fuzz::as_bytes(data, size), "obj");
    if (!read)
        return 0;
    remesh::PolygonMesh& m = *read;
    // The checks of the tool's input path (tools/input.cpp), then repair, the half-edge mesh and remesh with the
    // defaults but a coarse spacing (20%: a few dozen faces, so the instrumented build takes well under a second
    // per input), on one thread. Only remesh::Error may escape.
    const remesh::io::MeshDiagnosis d = remesh::io::validate(m);
    if (d.faces == 0 || d.non_finite_coordinates > 0 || d.out_of_range_indices > 0 || d.faces > 2000)
        return 0;
    try {
        remesh::io::repair(m);
        const remesh::TriMesh mesh = remesh::build_trimesh(m);
        remesh::RemeshOptions o;
        o.threads = 1;
        o.delta = 0.2;
        o.selection_time_budget_s = 0.5;
        check_result(mesh, remesh::remesh(mesh, o));
    } catch (const remesh::Error&) {
    }
    return 0;
}
