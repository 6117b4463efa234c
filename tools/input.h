// Loading a remeshing input from a file: read, repair (CGAL PMP, or strict: weld and orient only), triangulate.
#pragma once

#include "remesh/core/mesh.h"
#include "remesh/io/validate.h"
#include "remesh/repair/repair.h"

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace quadmesh {

struct LoadedInput {
    remesh::TriMesh mesh;              ///< the half-edge form of `polygons` (first: built in place, OpenMesh meshes copy when moved)
    remesh::PolygonMesh polygons;      ///< the repaired surface (triangles; sheets that touched stay apart)
    remesh::RepairResult repair;       ///< what the repair did (its mesh moved to `polygons`)
    std::vector<std::string> repairs;  ///< one line per repair that was made
    std::size_t read_faces = 0;        ///< faces of the mesh as read (Table 1's input F)
    std::size_t read_vertices = 0;     ///< its referenced vertices (Table 1's input V)
};

/// "0.05" or "5%" -> 0.05; throws InvalidInput naming `option` for anything else.
double parse_fraction(const std::string& text, const std::string& option);

/// The repair options of a command line: --strict and --fill-holes SIZE.
struct RepairArgs {
    bool strict = false;
    std::string fill_holes = "5%";
    std::vector<CLI::Option*> add_to(CLI::App* app); ///< returns the two options
    remesh::RepairOptions options() const;
};

/// Throws InvalidInput, naming `path`, for what no repair can mend: no face, a non-finite coordinate, an index out
/// of range.
void require_repairable(const remesh::io::MeshDiagnosis& diagnosis, const std::string& path);

/// Reads a surface and repairs it (remesh::repair_mesh). Throws IoError for an unreadable file, InvalidInput for
/// non-finite coordinates, out-of-range indices or an empty mesh, TopologyError with `strict` for a non-manifold
/// or non-orientable surface (naming the first offending element).
LoadedInput load_input(const std::string& path, const remesh::RepairOptions& repair = {});

/// The counts of a repair as JSON (the --stats and --json outputs).
nlohmann::json repair_json(const remesh::RepairResult& r);

} // namespace quadmesh
