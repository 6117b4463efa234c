// Feature preservation: the share of the reference's sharp edges that the result's edges follow.
#pragma once

#include "remesh/core/math.h"
#include "remesh/core/mesh.h"

#include <array>
#include <cstddef>
#include <vector>

namespace remesh::eval {

struct FeatureOptions {
    double angle_deg = kFeatureAngleDeg;  ///< an edge with exactly two faces is sharp when their normals differ by more than this
    double tolerance = 0.005; ///< fraction of the reference's bounding-box diagonal within which an edge counts as followed
};

/// A sharp reference edge (a, b) is covered when its two end points and interior points spaced at most the
/// tolerance apart all lie within the tolerance of the union of the result's edges (segments); then every
/// point of the edge is within 1.5 times the tolerance of a result edge.
struct FeatureStats {
    std::size_t sharp_edges = 0;
    std::size_t covered_edges = 0;
    double sharp_length = 0.0;
    double covered_length = 0.0;
    double tolerance = 0.0;   ///< absolute tolerance used
    double share_percent() const { return sharp_edges ? 100.0 * covered_edges / sharp_edges : 100.0; }
    double length_share_percent() const { return sharp_length > 0 ? 100.0 * covered_length / sharp_length : 100.0; }
};

/// The sharp edges of a mesh as vertex pairs (a < b), in increasing order.
std::vector<std::array<int, 2>> sharp_edges(const PolygonMesh& mesh, double angle_deg);

/// The coverage of reference's sharp edges by result's edges. Throws InvalidInput for invalid meshes.
FeatureStats measure_features(const PolygonMesh& result, const PolygonMesh& reference,
                              const FeatureOptions& options = {});

} // namespace remesh::eval
