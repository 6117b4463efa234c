// Loading a remeshing input from a file: read, diagnose, repair what can be repaired, refuse the rest.
#include "input.h"

#include "remesh/core/errors.h"
#include "remesh/io/io.h"
#include "remesh/io/validate.h"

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

LoadedInput load_input(const std::string& path)
{
    LoadedInput in;
    in.polygons = remesh::io::read_mesh(path);
    const remesh::io::MeshDiagnosis diag = remesh::io::validate(in.polygons);
    if (diag.faces == 0)
        throw remesh::InvalidInput(path + ": the mesh has no faces");
    if (diag.non_finite_coordinates > 0)
        throw remesh::InvalidInput(path + ": " + std::to_string(diag.non_finite_coordinates) +
                                   " vertices have NaN or infinite coordinates");
    if (diag.out_of_range_indices > 0)
        throw remesh::InvalidInput(path + ": " + std::to_string(diag.out_of_range_indices) + " face indices are out of range");
    const remesh::io::RepairReport rep = remesh::io::repair(in.polygons);
    in.repairs = rep.messages;
    in.mesh = remesh::build_trimesh(in.polygons);
    return in;
}

} // namespace quadmesh
