// Temporary stand-ins for the readers and writers not written yet (they throw IoError; removed as each lands).
#include "io/readers.h"
#include "io/writers.h"
#include "remesh/core/errors.h"
#include "remesh/io/validate.h"

namespace remesh::io {
namespace detail {

PolygonMesh read_off(std::string_view, const std::string& path) { throw IoError(path + ": OFF reader not implemented yet"); }
PolygonMesh read_ply(std::string_view, const std::string& path) { throw IoError(path + ": PLY reader not implemented yet"); }
PolygonMesh read_stl(std::string_view, const std::string& path) { throw IoError(path + ": STL reader not implemented yet"); }
std::string format_ply(const PolygonMesh&, const WriteOptions&) { throw IoError("PLY writer not implemented yet"); }
std::string format_gltf(const PolygonMesh&, const WriteOptions&, bool) { throw IoError("glTF writer not implemented yet"); }
std::string format_msh(const PolygonMesh&, const WriteOptions&) { throw IoError("MSH writer not implemented yet"); }
std::string format_vtk(const PolygonMesh&, const WriteOptions&) { throw IoError("VTK writer not implemented yet"); }

} // namespace detail

bool RepairReport::changed() const
{
    return duplicate_vertices_merged + unreferenced_vertices_removed + degenerate_faces_removed + orientation_flips > 0;
}
RepairReport repair(PolygonMesh&) { throw TopologyError("repair not implemented yet"); }

} // namespace remesh::io
