// The library in one header: read a mesh, remesh it (repairing it first; paper Sections 3-7), write it, and measure it with the evaluation.
#pragma once

#include "remesh/compose/pipeline.h"
#include "remesh/core/errors.h"
#include "remesh/evaluation/report.h"
#include "remesh/io/io.h"
#include "remesh/io/validate.h"
#include "remesh/repair/repair.h"

#include <string>

namespace remesh {

/// Reads a mesh (.obj .off .ply .stl .msh .vtk .inp) as it is in the file; remesh() repairs and triangulates it.
/// Throws IoError.
inline PolygonMesh read_mesh(const std::string& path) { return io::read_mesh(path); }

/// Writes a mesh (.obj .off .ply .glb .gltf .msh .vtk .inp) through a temporary file, never leaving a partial one.
inline void write_mesh(const PolygonMesh& mesh, const std::string& path, const io::WriteOptions& options = {})
{
    io::write_mesh(mesh, path, options);
}

} // namespace remesh
