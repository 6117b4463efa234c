// Loading a remeshing input from a file: read, diagnose, repair what can be repaired, refuse the rest.
#pragma once

#include "remesh/core/mesh.h"

#include <string>
#include <vector>

namespace quadmesh {

struct LoadedInput {
    remesh::PolygonMesh polygons;      ///< the mesh as read (after repair)
    remesh::TriMesh mesh;              ///< its half-edge form (polygons fan-triangulated)
    std::vector<std::string> repairs;  ///< one line per repair that was made
};

/// "0.05" or "5%" -> 0.05; throws InvalidInput naming `option` for anything else.
double parse_fraction(const std::string& text, const std::string& option);

/// Reads and checks a surface. Throws IoError for an unreadable file, InvalidInput for non-finite
/// coordinates or an empty mesh, TopologyError (with counts and the first offending element) for a
/// non-manifold or non-orientable surface.
LoadedInput load_input(const std::string& path);

} // namespace quadmesh
