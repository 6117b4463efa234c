// Loading a remeshing input from a file: read, repair (CGAL PMP, or strict: weld and orient only), triangulate.
#include "input.h"

#include "remesh/core/errors.h"
#include "remesh/io/io.h"
#include "remesh/io/validate.h"

#include <algorithm>

namespace quadmesh {

/// "0.05" or "5%" -> 0.05.
double parse_fraction(const std::string& text, const std::string& option)
{
    std::string t = text;
    bool percent = false;
    if (!t.empty() && t.back() == '%') {
        percent = true;
        t.pop_back();
    }
    std::size_t used = 0;
    double v = 0;
    try {
        v = std::stod(t, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != t.size())
        throw remesh::InvalidInput(option + " takes a fraction (0.05) or a percentage (5%), got '" + text + "'");
    return percent ? v / 100.0 : v;
}

std::vector<CLI::Option*> RepairArgs::add_to(CLI::App* app)
{
    return {app->add_flag("--strict", strict,
                  "do not alter the input beyond welding coincident points, dropping degenerate faces and orienting "
                  "consistently: a non-manifold or non-orientable input is refused (exit 1)"),
            app->add_option("--fill-holes", fill_holes,
                            "fill holes whose boundary fits in this fraction (0.05) or percent (5%) of the diagonal; 0 keeps all")};
}

remesh::RepairOptions RepairArgs::options() const
{
    remesh::RepairOptions o;
    o.strict = strict;
    o.fill_holes = parse_fraction(fill_holes, "--fill-holes");
    if (o.fill_holes < 0.0)
        throw remesh::InvalidInput("--fill-holes must not be negative");
    return o;
}

namespace {

/// Throws InvalidInput, naming `path`, for a mesh with no face, a non-finite coordinate or an index out of range.
void require_repairable(int faces, int non_finite_coordinates, int out_of_range_indices, const std::string& path)
{
    if (faces == 0)
        throw remesh::InvalidInput(path + ": the mesh has no faces");
    if (non_finite_coordinates > 0)
        throw remesh::InvalidInput(path + ": " + std::to_string(non_finite_coordinates) +
                                   " vertices have NaN or infinite coordinates");
    if (out_of_range_indices > 0)
        throw remesh::InvalidInput(path + ": " + std::to_string(out_of_range_indices) + " face indices are out of range");
}

} // namespace

void require_repairable(const remesh::io::MeshDiagnosis& diag, const std::string& path)
{
    require_repairable(diag.faces, diag.non_finite_coordinates, diag.out_of_range_indices, path);
}

LoadedInput load_input(const std::string& path, const remesh::RepairOptions& repair)
{
    const remesh::PolygonMesh read = remesh::io::read_mesh(path);
    // What repair cannot mend, and the size as read, in one pass (the repair builds the topology itself).
    int non_finite = 0, out_of_range = 0;
    std::vector<char> used(read.points.size(), 0);
    for (const remesh::Vec3& p : read.points)
        non_finite += p.allFinite() ? 0 : 1;
    for (const auto& face : read.faces)
        for (int v : face) {
            if (v < 0 || v >= static_cast<int>(used.size()))
                ++out_of_range;
            else
                used[v] = 1;
        }
    require_repairable(static_cast<int>(read.faces.size()), non_finite, out_of_range, path);
    remesh::RepairResult repaired;
    try {
        repaired = remesh::repair_mesh(read, repair);
    } catch (const remesh::TopologyError& e) {
        throw remesh::TopologyError(path + ": " + e.what());
    }
    remesh::PolygonMesh polygons = std::move(repaired.mesh);
    repaired.mesh = {};
    std::vector<std::string> repairs = repaired.messages;
    // The half-edge mesh is built into the result (a TriMesh assigned from a temporary is copied whole).
    return LoadedInput{remesh::build_trimesh(polygons), std::move(polygons), std::move(repaired), std::move(repairs),
                       read.faces.size(), static_cast<std::size_t>(std::count(used.begin(), used.end(), 1))};
}

nlohmann::json repair_json(const remesh::RepairResult& r)
{
    return {{"duplicate_vertices_merged", r.duplicate_vertices_merged},
            {"degenerate_faces_removed", r.degenerate_faces_removed},
            {"slits_zipped", r.slits_zipped},
            {"unreferenced_vertices_removed", r.unreferenced_vertices_removed},
            {"duplicate_faces_removed", r.duplicate_faces_removed},
            {"orientation_flips", r.orientation_flips},
            {"points_duplicated", r.points_duplicated},
            {"border_edges_stitched", r.border_edges_stitched},
            {"components_removed", r.components_removed},
            {"removed_area", r.removed_area},
            {"holes_filled", r.holes_filled},
            {"hole_faces_added", r.hole_faces_added},
            {"holes_kept", r.holes_kept},
            {"components", r.components},
            {"messages", r.messages}};
}

} // namespace quadmesh
