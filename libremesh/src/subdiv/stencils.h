// Private to remesh_subdiv: limit stencils, the limit points of refined vertices as linear combinations of the control points.
#pragma once

#include "remesh/core/mesh.h"
#include "remesh/subdiv/subdiv.h"

#include <Eigen/SparseCore>

#include <array>
#include <vector>

namespace remesh::subdiv_detail {

/// The matrix A (rows: the vertices of refinement level `levels`, columns: the cage vertices) such that
/// A * P are the limit points of those vertices for control points P. Rows sum to 1. `levels` >= 1;
/// the cage must be valid (validate_cage). When `faces` is given it receives the quads of that level
/// (indices of rows of A), oriented as the cage.
Eigen::SparseMatrix<double> limit_stencil_matrix(const PolygonMesh& cage, const CreaseOptions& sharp, int levels,
                                                 std::vector<std::array<int, 4>>* faces = nullptr);

} // namespace remesh::subdiv_detail
