// The per-format mesh writers behind io::write_mesh: each returns the file's bytes (written atomically by the caller).
#pragma once

#include "remesh/io/io.h"

#include <string>

namespace remesh::io::detail {

std::string format_obj(const PolygonMesh& mesh, const WriteOptions& options);
std::string format_off(const PolygonMesh& mesh, const WriteOptions& options);
std::string format_ply(const PolygonMesh& mesh, const WriteOptions& options);
std::string format_gltf(const PolygonMesh& mesh, const WriteOptions& options, bool binary);
std::string format_msh(const PolygonMesh& mesh, const WriteOptions& options);
std::string format_vtk(const PolygonMesh& mesh, const WriteOptions& options);
std::string format_inp(const PolygonMesh& mesh, const WriteOptions& options);

/// Throws InvalidInput if a face or feature edge refers to a vertex that does not exist, or a per-element
/// array has the wrong length, so no writer emits a file that its reader would refuse.
void check_writable(const PolygonMesh& mesh, const WriteOptions& options);

/// The face's region label, or -1 where the mesh has none.
inline int face_label(const PolygonMesh& mesh, std::size_t f)
{
    return f < mesh.face_region.size() ? mesh.face_region[f] : -1;
}

} // namespace remesh::io::detail
