// Finite elements of a polygon mesh: triangles and quads kept, larger polygons split for the best smallest element quality.
#pragma once

#include "remesh/core/mesh.h"

#include <vector>

namespace remesh::io::detail {

/// The triangles and quads that stand for a mesh's faces, each in its face's orientation;
/// triangle_face[k] / quad_face[k] is the face that element k came from.
struct Elements {
    std::vector<std::vector<int>> triangles, quads;
    std::vector<int> triangle_face, quad_face;
    int split_polygons = 0; ///< faces of more than four vertices that became several elements
};

/// Triangles and quads of the mesh: a polygon of five or more vertices becomes a fan of triangles from its first
/// vertex (fem = false, what a viewer needs), or (fem = true) the split into triangles and quads by diagonals that
/// maximizes the smallest element_quality, so a T-joint (a corner of about 180 degrees) is split and never
/// becomes the corner of a sliver (polygons of more than 64 vertices are fanned: the search costs n^4). With fem,
/// a quad that is no valid element (a corner within 5 degrees of 180 or beyond: a triangle with a T-joint on a
/// side, which leaves a solver no normal at that corner) is split the same way, and stays if no split is better.
Elements split_faces(const PolygonMesh& mesh, bool fem);

/// The shape quality of a triangle or quad of the polygon's points, seen along normal: how far its worst corner
/// is from degenerate, min over corners of min(angle, 180 degrees - angle) / 90 degrees. So 1 for a rectangle,
/// 2/3 for an equilateral triangle, 1/2 for a right isosceles triangle and for a quad with a 45 degree corner,
/// 0 for a corner of 0 or 180 degrees (a sliver, a T-joint kept as a corner); -1 if a corner turns against
/// normal (inverted or reflex). On a tie the split of fewer elements wins, so quads are kept where they are as good.
double element_quality(const std::vector<Vec3>& points, const std::vector<int>& element, const Vec3& normal);

} // namespace remesh::io::detail
