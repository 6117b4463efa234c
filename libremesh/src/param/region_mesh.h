// Private to the param stage: one region as a local triangle mesh with its boundary loops, and the solvers that map it to the plane (paper Section 4).
#pragma once

#include "remesh/core/mesh.h"
#include "remesh/param/lscm.h"

#include <array>
#include <optional>
#include <vector>

namespace remesh::param_detail {

/// A region's faces with local vertex indices.
struct RegionMesh {
    int region = -1;
    std::vector<int> faces;                    ///< mesh face indices
    std::vector<int> vertices;                 ///< local -> mesh vertex index (sorted ascending)
    std::vector<std::array<int, 3>> triangles; ///< local indices, mesh orientation
    std::vector<Vec3> points;                  ///< 3D position of every local vertex
    std::vector<std::vector<int>> loops;       ///< boundary loops (local indices, region on the left), longest first
};

/// The region's local mesh from its faces (in ascending face order). Throws TopologyError for a region
/// without boundary (a closed surface cannot be mapped to the plane).
RegionMesh build_region_mesh(const TriMesh& mesh, const std::vector<int>& face_region, int region,
                             std::vector<int> faces);

/// LSCM with two pinned vertices (pinned at their 3D distance on the u axis); std::nullopt if the
/// normal equations cannot be factored. A region of more than `complex_above` vertices solves them in complex
/// numbers (LscmOptions::complex_above), a smaller one in real numbers.
std::optional<std::vector<Vec2>> solve_lscm(const RegionMesh& region, int pin_a, int pin_b, int complex_above);

/// Floater's mean-value embedding: the outer loop on a circle of the loop's 3D length, holes closed by a
/// virtual fan around their centroid, every other vertex a convex combination of its neighbours.
/// A valid (flip-free, counter-clockwise) embedding of any disk with holes; std::nullopt if the solve fails.
std::optional<std::vector<Vec2>> solve_mean_value_embedding(const RegionMesh& region);

/// Repairs a map with a few local defects (flipped triangles from folds of the input or slivers, boundary
/// edges crossing at a spike): the vertices around the defects, in growing rings, are re-placed by the
/// mean-value (convex-combination) system with every other vertex fixed. True if that gives a flip-free
/// embedding (then written to uv); uv is left unchanged otherwise.
bool untangle(const RegionMesh& region, std::vector<Vec2>& uv);

/// Signed area of a loop of local vertices (positive for counter-clockwise).
double loop_signed_area(const std::vector<Vec2>& uv, const std::vector<int>& loop);

/// Both end points of every pair of boundary edges that share no vertex and intersect (empty if none).
std::vector<int> boundary_crossings(const RegionMesh& region, const std::vector<Vec2>& uv);

/// Whether a flip-free map is one-to-one as far as its boundary tells: exactly one counter-clockwise loop
/// (the outer one, all others clockwise) and no two boundary edges crossing.
bool is_embedding(const RegionMesh& region, const std::vector<Vec2>& uv);

/// Two boundary vertices far apart (two sweeps of farthest point in 3D over the boundary).
std::array<int, 2> far_apart_boundary_pair(const RegionMesh& region);

/// Signed area of a parameter triangle (positive for counter-clockwise).
double signed_area(const std::vector<Vec2>& uv, const std::array<int, 3>& t);

/// Fills the distortion measures and the flip count of a parametrization.
void measure(const RegionMesh& region, RegionParam& param, const LscmOptions& options);

/// Maps a region: LSCM, mirrored if it came out clockwise; where it flips triangles, first a local repair
/// (untangle); where that fails or the map overlaps itself (is_embedding), the global mean-value
/// embedding as the last resort.
RegionParam parametrize_region_mesh(const RegionMesh& region, const LscmOptions& options);

} // namespace remesh::param_detail
