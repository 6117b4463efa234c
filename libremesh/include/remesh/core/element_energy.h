// Element shape energies of Section 6 (equation 2 for quads, angle deviation for triangles and pentagons, T-joints):
// the one definition that the curve selection minimizes and the evaluation reports.
#pragma once

#include "remesh/core/mesh.h"

#include <array>
#include <numbers>
#include <span>
#include <vector>

namespace remesh {

struct ElementEnergyOptions {
    double w_tri = 40.0;   ///< w_Delta: weight of a triangle's angle deviation sum |g_i - pi/3|
    double w_pent = 40.0;  ///< w_PT: weight of a pentagon's angle deviation sum |g_i - 3pi/5|
    double w_t = 100.0;    ///< w_T: added once per T-joint of a face
    /// Radians added to a triangle's or pentagon's angle deviation before its weight applies, so that an isometric one
    /// costs w * offset rather than nothing: Section 6 says high weights make the selection prefer distorted quads even
    /// to isometric triangles, which the measure as printed rates 0 at any weight. 0 is the measure as printed.
    double odd_face_offset = 0.5;
    double t_joint_tolerance = std::numbers::pi / 9; ///< a corner of a face with n > 4 whose angle is within this of pi is a T-joint
    double high_valence_penalty = 1e4; ///< energy per corner beyond 5 (or below 3) of a face that no T-joint rule makes a quad, triangle or pentagon
};

/// The rating of one polygon.
struct ElementEnergy {
    double energy = 0.0;       ///< E(f); +infinity for a flipped (clockwise) or degenerate polygon
    int valence = 0;           ///< number of vertices n (T-joint vertices included)
    int t_joints = 0;          ///< k: corners recognized as T-joints (angle close to pi, only when n > 4)
    int effective_valence = 0; ///< n - k: the valence the face is rated as
    bool flipped = false;      ///< negative signed area (2D) or a zero-length side
};

/// E_q of equation (2): [(1 + E_perp)(1 + E_par) E_rhombus E_rect] - 1 for the internal angles g_i at the
/// corners and the side lengths l_i (side i runs from corner i to corner i+1). A square gives 0, a 2:1
/// rectangle 1.25, a 45-degree rhombus pi.
double quad_energy(const std::array<double, 4>& angles, const std::array<double, 4>& lengths);

/// sum_i |g_i - beta| over the angles.
double angle_deviation(std::span<const double> angles, double beta);

/// Internal angles in [0, 2pi) of a simple polygon given counter-clockwise (convex corners < pi, reflex > pi).
std::vector<double> interior_angles(std::span<const Vec2> polygon);

/// Signed area (positive for counter-clockwise).
double signed_area(std::span<const Vec2> polygon);

/// E(f) of Section 6 for a planar polygon given counter-clockwise.
ElementEnergy element_energy(std::span<const Vec2> polygon, const ElementEnergyOptions& options = {});

/// E(f) for a 3D polygon: projected onto the plane of its Newell normal, then rated as in 2D.
ElementEnergy element_energy(std::span<const Vec3> polygon, const ElementEnergyOptions& options = {});

/// The 2D coordinates of a 3D polygon in the plane of its Newell normal (orientation preserved).
std::vector<Vec2> project_to_plane(std::span<const Vec3> polygon);

} // namespace remesh
