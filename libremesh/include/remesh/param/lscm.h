// Per-region least-squares conformal map (LSCM, Levy et al. 2002) with distortion measures (paper Section 4).
#pragma once

#include "remesh/core/mesh.h"

#include <array>
#include <vector>

namespace remesh {

struct LscmOptions {
    double flip_tolerance = 0.0; ///< a parameter triangle with signed area <= this (relative to the mean) counts as flipped
    bool force_fallback = false; ///< skip LSCM and use the mean-value embedding directly (for tests and comparisons)
    /// Regions of more vertices solve LSCM's normal equations in complex numbers, a Hermitian matrix of one unknown
    /// per vertex (a quarter of the real form's entries; a third of its time at 70K vertices), smaller ones in real
    /// numbers, u and v side by side. The solutions agree up to rounding, to which the selection downstream is
    /// sensitive: the real form is the one Table 1's rows were measured with.
    int complex_above = 5000;
};

/// A region mapped to the plane.
struct RegionParam {
    int region = -1;
    std::vector<int> faces;                    ///< mesh face indices of the region
    std::vector<int> vertices;                 ///< local vertex index -> mesh vertex index
    std::vector<std::array<int, 3>> triangles; ///< local vertex indices, one per face, counter-clockwise in the plane
    std::vector<Vec2> uv;                      ///< parameter position of every local vertex
    double angle_distortion = 0.0;             ///< area-weighted mean of (sigma1/sigma2 + sigma2/sigma1)/2 - 1 (0 for conformal)
    double area_distortion = 0.0;              ///< area-weighted mean |log(A_2D / A_3D * total_3D / total_2D)|
    int flipped = 0;                           ///< parameter triangles with non-positive signed area (must be 0)
    bool repaired = false;                     ///< true where LSCM flipped triangles (folds of the input) or crossed its own boundary (spikes) and the neighbourhood was re-placed by a local mean-value solve
    bool embedding = true;                     ///< false where no one-to-one map was found: the map kept has the fewest flips but its boundary overlaps itself (seen on pinched regions, which are no disks)
    bool fallback = false;                     ///< true where LSCM folded or overlapped itself and Floater's mean-value embedding (outer loop on a circle) was used
};

/// LSCM of one region (`region` in `face_region`), pinning the two boundary vertices farthest apart; mirrored
/// if it came out clockwise. Where LSCM flips triangles or two boundary edges cross, the vertices around them
/// (in growing rings) are re-placed by a local mean-value solve with the rest fixed (`repaired`); if that
/// fails, or the map overlaps itself globally (more than one counter-clockwise boundary loop), the region gets
/// Floater's mean-value embedding instead (outer loop on a circle, holes closed by virtual fans, `fallback`),
/// which cannot flip. Throws TopologyError for a region
/// without boundary and SolverFailure if no map can be solved.
RegionParam lscm_region(const TriMesh& mesh, const std::vector<int>& face_region, int region, const LscmOptions& options = {});

} // namespace remesh
