// The per-format mesh readers behind io::read_mesh (each parses the whole file's bytes).
#pragma once

#include "remesh/core/mesh.h"

#include <string>
#include <string_view>

namespace remesh::io::detail {

PolygonMesh read_obj(std::string_view bytes, const std::string& path);
PolygonMesh read_off(std::string_view bytes, const std::string& path);
PolygonMesh read_ply(std::string_view bytes, const std::string& path);
PolygonMesh read_stl(std::string_view bytes, const std::string& path);
PolygonMesh read_msh(std::string_view bytes, const std::string& path);
PolygonMesh read_vtk(std::string_view bytes, const std::string& path);
PolygonMesh read_inp(std::string_view bytes, const std::string& path);

} // namespace remesh::io::detail
