// Mesh readers and writers: OBJ, OFF, PLY, STL, Gmsh MSH 2.2/4.1, legacy VTK and Abaqus/CalculiX .inp in; OBJ, OFF, PLY, glTF 2.0, Gmsh MSH 4.1, legacy VTK and .inp out.
#pragma once

#include "remesh/core/mesh.h"

#include <string>
#include <string_view>
#include <vector>

namespace remesh::io {

/// Reads a mesh, the format chosen by the file extension (.obj .off .ply .stl .msh .vtk .inp, any case); polygons
/// are kept. Gmsh MSH 2.2 and 4.1 (ascii, binary), legacy VTK POLYDATA and UNSTRUCTURED_GRID (ascii, binary) and
/// Abaqus/CalculiX .inp give their triangles and quads (the corners of second-order elements) as faces, skip points
/// and lines, and refuse volume elements; .inp element sets named REGION_k become face_region.
/// Throws IoError for a file that cannot be opened, is empty, truncated or malformed (naming the line or byte).
/// Does not validate topology: run validate() on the result.
PolygonMesh read_mesh(const std::string& path);

/// Parses a mesh from bytes in memory, the format named by an extension ("obj", ".ply", ...); name is used
/// in error messages. Same behavior as read_mesh (for tests and fuzzing without files).
PolygonMesh read_mesh_from_bytes(std::string_view bytes, std::string_view extension,
                                 const std::string& name = "<memory>");

/// Per-element scalar fields written as cell data by the MSH and VTK writers (e.g. quality metrics).
struct CellField {
    std::string name;
    std::vector<double> values; ///< one per face
};

struct WriteOptions {
    bool face_colors = true;       ///< write per-face colors from PolygonMesh::face_region where the format allows
    bool vertex_normals = false;   ///< write PolygonMesh::normals where present and the format allows
    bool feature_edges = true;     ///< write PolygonMesh::feature_edges (OBJ 'l' lines, PLY edge elements, glTF LINES)
    bool binary = true;            ///< PLY: binary little endian; VTK: binary big endian (false: ascii for both)
    std::vector<CellField> cell_fields; ///< cell data for .msh and .vtk
    /// .msh and .vtk: write finite elements (triangles and quads; a polygon of five or more vertices split into
    /// them so that its worst element is best, a T-joint never the corner of a sliver) instead of the faces
    /// (VTK: the polygons as they are; MSH: polygons fan-triangulated). .inp always writes such elements.
    bool fem_elements = false;
};

/// Writes a mesh, the format chosen by the extension (.obj .off .ply .glb .gltf .msh .vtk .inp). .inp is mesh
/// data for an Abaqus/CalculiX deck: *NODE NSET=NALL, *ELEMENT TYPE=S4 and S3 in ELSET=EALL (see fem_elements),
/// an *ELSET REGION_k per region and an *NSET FEATURE_EDGES of the feature-edge nodes. The file is
/// written to a temporary name beside the target and renamed, so a failure never leaves a partial file.
void write_mesh(const PolygonMesh& mesh, const std::string& path, const WriteOptions& options = {});

/// The color of a region label (deterministic, well separated hues), RGB in [0, 1].
Vec3 region_color(int region);

} // namespace remesh::io
