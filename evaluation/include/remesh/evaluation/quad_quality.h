// The FEM-standard quadrilateral shape metrics with the definitions of the VERDICT library (as VTK/ParaView and Cubit report them).
#pragma once

#include "remesh/core/mesh.h"

#include <array>

namespace remesh::eval {

/// VERDICT metrics of one quad P0 P1 P2 P3 (see quad_quality.cpp for each formula), equal to what VTK's
/// vtkMeshQuality reports, degenerate quads included: a zero-length side gives scaled Jacobian 0, the unbounded
/// metrics are capped at VERDICT's 1e30, and a quad with P2 == P3 is rated as the triangle P0 P1 P2 in its
/// scaled Jacobian and angles.
struct QuadQuality {
    double scaled_jacobian = 1.0; ///< min corner Jacobian over the two adjacent side lengths, in [-1, 1]; 1 for a rectangle
    double aspect_ratio = 1.0;    ///< max side * perimeter / (4 area), >= 1; 1 for a square
    double skew = 0.0;            ///< |cos| of the angle between the principal axes, in [0, 1]
    double taper = 0.0;           ///< |cross derivative| / shorter principal axis, >= 0; 0 for a parallelogram
    double warpage = 1.0;         ///< (min dot of opposite unit corner normals)^3, in [-1, 1]; 1 for a planar convex quad
    double min_angle_deg = 90.0;  ///< smallest corner angle
    double max_angle_deg = 90.0;  ///< largest corner angle (360 - it when a corner is reflex)
};

QuadQuality quad_quality(const std::array<Vec3, 4>& corners);

} // namespace remesh::eval
