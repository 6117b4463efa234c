// Private to remesh_subdiv: what keeps a fitted cage free of folds (beyond the paper): the quads' scaled Jacobians, a shape term that holds a quad's shape, and a step that stops short of a fold.
#pragma once

#include "remesh/core/mesh.h"

#include <Eigen/SparseCore>

#include <vector>

namespace remesh::subdiv_detail {

using CagePoints = Eigen::Matrix<double, Eigen::Dynamic, 3>;

/// The scaled Jacobian of face `face` at the control points `p`: the smallest corner sine, signed by the
/// face's center normal: min_k n . (e_{k-1} x e_k) / (|e_{k-1}| |e_k|) with e_k = p_{k+1} - p_k. For a quad n
/// is the unit cross product of the principal axes (as VERDICT rates quads); for other faces the unit Newell
/// normal. 0 when a side or the normal vanishes; <= 0 for a folded or non-convex face.
double face_scaled_jacobian(const CagePoints& p, const std::vector<int>& face);

/// What a fitted quad may not become, from the unfitted cage: its scaled Jacobian below `floor`, or its center
/// normal turned by more than 90 degrees from `normal`. Faces other than quads (whose T-joints are straight
/// corners) are not guarded: floor -infinity, normal zero.
struct FaceLimits {
    std::vector<double> floor;
    std::vector<Vec3> normal;
};

/// The limits of the faces of a valid cage: floor min(min_scaled_jacobian, s - |s| / 2) for a quad of scaled
/// Jacobian s (a quad valid at `p` is thus within them).
FaceLimits face_limits(const CagePoints& p, const std::vector<std::vector<int>>& faces, double min_scaled_jacobian);

/// The faces that are not within their limits at `p`.
std::vector<int> faces_beyond(const CagePoints& p, const std::vector<std::vector<int>>& faces, const FaceLimits& limits);

/// The shape term sum_f w_f sum_{v in f} |d_v - mean_{u in f} d_u|^2 over the quads f of the displacements
/// d = P - P_cage, as the matrix S of d^T S d (each quad's block w_f (I - 1/4 11^T)). A quad of infinite
/// weight moves as a translation and keeps its shape. Every quad contributes its entries, with weight 0 too,
/// so that the sparsity pattern does not depend on the weights.
Eigen::SparseMatrix<double> shape_matrix(const std::vector<std::vector<int>>& faces, const std::vector<double>& weights,
                                         int num_vertices);

/// The step from the points `from` (within the limits) towards `to` that stops short of a fold: each
/// vertex of a face beyond its limits goes back half its remaining way to `from` (after 30 halvings all the
/// way), until every face is within them. Returns the points and sets `held_back` to the number of vertices
/// that did not reach `to`.
CagePoints step_without_folds(const CagePoints& from, const CagePoints& to, const std::vector<std::vector<int>>& faces,
                              const FaceLimits& limits, int& held_back);

} // namespace remesh::subdiv_detail
