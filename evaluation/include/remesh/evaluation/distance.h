// Approximation error between two surfaces: one-sided and Hausdorff distances over seeded area-uniform samples (CGAL AABB trees).
#pragma once

#include "remesh/core/mesh.h"
#include "remesh/core/progress.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace remesh::eval {

struct DistanceOptions {
    std::size_t samples = 100000; ///< area-uniform samples on each side (plus all vertices of that side)
    std::uint64_t seed = 1;       ///< seed of the sampling (results do not depend on the thread count)
    int threads = 0;              ///< worker threads for the closest-point queries; 0 = all cores
};

/// Distances from the points of one surface to another, in the units of the meshes. The mean and the RMS
/// estimate the surface integrals and so use the area-uniform samples only; the maximum also covers all
/// vertices (where the error of a remesh is often largest).
struct OneSidedDistance {
    double max = 0.0;
    double mean = 0.0;
    double rms = 0.0;
    std::size_t samples = 0;  ///< area-uniform samples used
    std::size_t vertices = 0; ///< vertices queried in addition
};

struct DistanceStats {
    double diagonal = 0.0;               ///< bounding-box diagonal of the reference (the unit of the percentages)
    OneSidedDistance result_to_reference;
    OneSidedDistance reference_to_result;
    double hausdorff = 0.0;              ///< max of the two one-sided maxima
    double percent(double d) const { return diagonal > 0 ? 100.0 * d / diagonal : 0.0; }
};

/// Area-uniform random points on a polygon mesh (polygons fan-triangulated from their first vertex), in a
/// deterministic order for a given seed.
std::vector<Vec3> sample_surface(const PolygonMesh& mesh, std::size_t count, std::uint64_t seed);

/// Measures result against reference. Throws InvalidInput for an invalid or zero-area mesh. If
/// result_vertex_distance is given it receives the distance of every result point to the reference.
DistanceStats measure_distances(const PolygonMesh& result, const PolygonMesh& reference,
                                const DistanceOptions& options = {},
                                std::vector<double>* result_vertex_distance = nullptr);

} // namespace remesh::eval
