// libFuzzer target: `quadmesh check` and the remesh input path: validate(), repair() and build_trimesh() on any OBJ the reader accepts.
#include "fuzz_common.h"

#include "remesh/io/validate.h"
#include "remesh/repair/repair.h"

namespace {

using remesh::fuzz::require;

/// What the diagnosis promises about itself (see remesh/io/validate.h).
void check_diagnosis(const remesh::PolygonMesh& m, const remesh::io::MeshDiagnosis& d)
{
    require(d.vertices == static_cast<int>(m.points.size()) && d.faces == static_cast<int>(m.faces.size()),
            "diagnosis counts the wrong number of vertices or faces");
    for (int c : {d.non_manifold_edges, d.non_manifold_vertices, d.inconsistent_orientation_edges, d.boundary_edges,
                  d.boundary_loops, d.components, d.duplicate_vertices, d.unreferenced_vertices, d.degenerate_faces,
                  d.non_finite_coordinates, d.out_of_range_indices})
        require(c >= 0, "negative count in the diagnosis");
    require(d.unreferenced_vertices <= d.vertices, "more unreferenced vertices than vertices");
    require(d.components <= d.vertices - d.unreferenced_vertices, "more components than referenced vertices");
    require((d.boundary_edges == 0) == (d.boundary_loops == 0), "boundary edges without loops or loops without edges");
    require(d.genus < 0 || (d.components == 1 && d.non_manifold_edges == 0 && d.non_manifold_vertices == 0),
            "genus given for a mesh where it is undefined");
    require(d.is_clean_manifold() || !d.messages.empty() || d.faces == 0, "problems found but no message names them");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::optional<remesh::PolygonMesh> read = remesh::fuzz::read_fuzzed(remesh::fuzz::as_bytes(data, size), "obj");
    if (!read)
        return 0;
    const remesh::PolygonMesh& m = *read;
    const remesh::io::MeshDiagnosis d = remesh::io::validate(m);
    check_diagnosis(m, d);

    // The remesh input path (tools/input.cpp): repair, then the half-edge mesh. Only typed errors may escape.
    remesh::PolygonMesh repaired = m;
    try {
        const remesh::io::RepairReport report = remesh::io::repair(repaired);
        const remesh::io::MeshDiagnosis after = remesh::io::validate(repaired);
        check_diagnosis(repaired, after);
        require(after.non_manifold_edges == 0 && after.non_manifold_vertices == 0, "repair left a non-manifold mesh");
        require(after.duplicate_vertices == 0 && after.unreferenced_vertices == 0 && after.degenerate_faces == 0 &&
                    after.out_of_range_indices == 0,
                "repair left duplicate, unreferenced or degenerate elements");
        require(after.inconsistent_orientation_edges == 0 && after.orientable, "repair left an inconsistent orientation");
        require(report.changed() == !report.messages.empty(), "repair changed the mesh without saying so (or the reverse)");
        if (d.is_clean_manifold()) // a clean mesh may only be turned outward, never merged or cut
            require(report.duplicate_vertices_merged == 0 && report.degenerate_faces_removed == 0 &&
                        report.unreferenced_vertices_removed == 0,
                    "repair merged or removed elements of a clean mesh");
        if (!repaired.faces.empty())
            (void)remesh::build_trimesh(repaired);
    } catch (const remesh::InvalidInput&) {
    } catch (const remesh::TopologyError&) {
    }

    // The repair stage (remesh/repair/repair.h) that `remesh` runs by default: an oriented manifold or a typed error.
    if (d.faces > 0 && d.non_finite_coordinates == 0 && d.out_of_range_indices == 0) {
        try {
            const remesh::RepairResult r = remesh::repair_mesh(m);
            const remesh::io::MeshDiagnosis after = remesh::io::validate(r.mesh);
            require(after.non_manifold_edges == 0 && after.non_manifold_vertices == 0, "repair_mesh left a non-manifold mesh");
            require(after.inconsistent_orientation_edges == 0 && after.orientable, "repair_mesh left an inconsistent orientation");
        } catch (const remesh::InvalidInput&) {
        } catch (const remesh::TopologyError&) {
        }
    }
    return 0;
}
