// Core mesh types shared by all stages: a double-precision OpenMesh triangle mesh and an indexed polygon mesh.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <array>
#include <vector>

namespace remesh {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

struct MeshTraits : public OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;
    using Normal = OpenMesh::Vec3d;
    VertexAttributes(OpenMesh::Attributes::Status);
    FaceAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
    EdgeAttributes(OpenMesh::Attributes::Status);
    HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge);
};

/// The input surface: a manifold, consistently oriented triangle mesh (possibly with boundary and
/// several components). Vertex and face indices are the OpenMesh handle indices.
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

inline Vec3 to_eigen(const OpenMesh::Vec3d& p) { return {p[0], p[1], p[2]}; }
inline OpenMesh::Vec3d to_openmesh(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

/// An indexed polygon mesh: what readers return and what the remesher produces.
/// Faces are lists of vertex indices, counter-clockwise seen from outside.
struct PolygonMesh {
    std::vector<Vec3> points;
    std::vector<std::vector<int>> faces;

    /// Optional per-face label (segmentation region); empty or one entry per face.
    std::vector<int> face_region;
    /// Optional per-vertex unit normals; empty or one entry per point.
    std::vector<Vec3> normals;
    /// Optional feature edges (vertex index pairs) that lie on sharp features of the input;
    /// subdivision tags them as creases.
    std::vector<std::array<int, 2>> feature_edges;

    std::size_t num_vertices() const { return points.size(); }
    std::size_t num_faces() const { return faces.size(); }
    bool empty() const { return points.empty() || faces.empty(); }
};

/// Axis-aligned bounding box diagonal of a point set (0 for fewer than two distinct points).
double bounding_box_diagonal(const std::vector<Vec3>& points);
double bounding_box_diagonal(const TriMesh& mesh);

/// Builds the half-edge triangle mesh of a polygon mesh; polygons with more than three vertices are
/// fan-triangulated from their first vertex. Throws TopologyError naming the first face that cannot be
/// added (non-manifold edge or vertex, inconsistent orientation) and InvalidInput for indices out of
/// range or fewer than three vertices. Run io::validate first for a complete diagnosis.
TriMesh build_trimesh(const PolygonMesh& mesh);

/// The indexed form of a triangle mesh (vertex and face order preserved).
PolygonMesh to_polygon_mesh(const TriMesh& mesh);

/// Checks that every feature edge joins two distinct vertices in range and is a side of a face; throws Error
/// naming `stage` and the first offending edge otherwise. Stages that remove or renumber vertices call it under
/// REMESH_CHECK_INVARIANTS.
void check_feature_edges(const PolygonMesh& mesh, const char* stage);

} // namespace remesh
