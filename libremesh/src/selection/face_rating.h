// Rating of one face of the selection's arrangement: concave faces split by diagonals, then E(f) of each part (paper Section 6).
#pragma once

#include "remesh/selection/selection.h"

#include <span>
#include <vector>

namespace remesh::selection_detail {

/// E(f) of a face given by its vertex ids and positions (counter-clockwise). A face whose cycle repeats a
/// vertex (a curve bridging to a hole) costs options.topology_penalty; a face with a reflex corner (angle
/// above pi + the T-joint tolerance) is split by a diagonal from that corner, choosing the diagonal of least
/// energy (the most balanced one for large faces), recursively. When `parts` is given, the polygons
/// actually rated (as lists of vertex ids) are appended to it.
double rate_face(std::span<const int> ids, std::span<const Vec2> points, const SelectionOptions& options,
                 std::vector<std::vector<int>>* parts = nullptr);

} // namespace remesh::selection_detail
