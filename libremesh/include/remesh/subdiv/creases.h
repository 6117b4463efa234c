// Crease detection for a control cage from the surface it approximates: cage edges that run along sharp lines of the input (fading features included).
#pragma once

#include "remesh/core/math.h"
#include "remesh/core/mesh.h"

#include <array>
#include <vector>

namespace remesh {

struct FeatureEdgeOptions {
    double angle_deg = kFeatureAngleDeg;          ///< an input edge whose dihedral angle exceeds this starts a sharp line, in (0, 180)
    double continue_angle_deg = 30.0; ///< a sharp line continues along input edges above this angle that carry it on straight (a fading feature), in (0, angle_deg]
    double continue_turn_deg = 45.0;  ///< ... "straight": the line turns by at most this at the shared vertex, in [0, 90]
    double tolerance = 0.15;          ///< a point of a cage edge follows a sharp line within this fraction of the cage edge's length, > 0
    double parallel_deg = 30.0;       ///< ... and the sharp input edge it is near differs in direction by at most this, in [0, 90]
    double min_share = 0.75;          ///< a cage edge is a feature edge when this share of its sample points follow a sharp line, in (0, 1]
};

/// The sharp edges of `input` as vertex pairs (a < b), sorted: the edges of exactly two faces whose
/// normals differ by more than `angle_deg`, grown along chains of edges above `continue_angle_deg`
/// that continue the line (so a feature that fades out is followed as long as it stays above that angle).
/// Throws InvalidInput for an index out of range or bad options.
std::vector<std::array<int, 2>> sharp_input_edges(const PolygonMesh& input, const FeatureEdgeOptions& options = {});

/// The edges of `cage` (vertex pairs a < b, sorted) that run along the sharp lines of `input`: most of
/// their points (options.min_share of 8 samples) are within options.tolerance of their own length of a
/// sharp input edge of about the same direction. Neither mesh's scale matters. The cage's own
/// feature_edges are not looked at (unite the two lists to add them). Throws InvalidInput for an index
/// out of range in either mesh or bad options.
std::vector<std::array<int, 2>> detect_feature_edges(const PolygonMesh& cage, const PolygonMesh& input,
                                                     const FeatureEdgeOptions& options = {});

/// Adds to cage.feature_edges the detected edges it does not hold yet (the list is then sorted, each pair
/// a < b, without repeats); returns how many were added. Throws as detect_feature_edges().
int add_detected_feature_edges(PolygonMesh& cage, const PolygonMesh& input, const FeatureEdgeOptions& options = {});

} // namespace remesh
