// Internal to the HTML report: where its pictures look from, and the lines and angles they show.
#pragma once

#include "remesh/core/mesh.h"

#include <array>
#include <vector>

namespace remesh::eval::detail {

/// The surface area of the mesh seen from a view direction: a small face-index picture, each visible pixel
/// counting for the area it covers on its face (1 / (scale^2 |cos|), grazing faces capped).
double visible_area(const PolygonMesh& mesh, const std::vector<Vec3>& points, const Vec3& direction);

/// The eye directions of the three pictures (y up): among 26 directions around the mesh (axes, edge and corner
/// diagonals of a cube, slightly turned so no face is seen edge-on), the one that shows the most surface, then
/// the ones that show the most while at least 70 degrees from those already taken.
std::vector<Vec3> eye_directions(const PolygonMesh& mesh, const std::vector<Vec3>& points);

/// Edges where the label changes, plus boundary edges (vertex pairs, each once).
std::vector<std::array<int, 2>> label_boundaries(const PolygonMesh& mesh, const std::vector<int>& labels);

/// Corner angles (degrees) of every face, grouped by face size: triangles, quads, pentagons, others.
std::array<std::vector<double>, 4> corner_angles(const PolygonMesh& mesh);

/// The points that a face uses.
std::vector<Vec3> referenced_points(const PolygonMesh& mesh);

} // namespace remesh::eval::detail
