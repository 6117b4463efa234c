// Topology of the regions of a labeling: components, Euler characteristic, boundary loops, genus (paper Section 3).
#pragma once

#include "remesh/core/mesh.h"

#include <vector>

namespace remesh {

/// The topology of one region, seen as the surface made of its faces (vertices where the region
/// touches itself are counted once per fan, so the surface is always a manifold with boundary).
struct RegionTopology {
    int faces = 0;
    int components = 0;     ///< connected components through shared edges
    int euler = 0;          ///< V - E + F of the region's faces
    int boundary_loops = 0; ///< closed loops of region-boundary edges (against other regions or the mesh boundary)
    int genus = 0;          ///< (2 * components - euler - boundary_loops) / 2

    int pinched_vertices = 0; ///< vertices where the region touches itself (more than one fan of its faces around them): two of
                              ///< its loops, or one loop twice, meet there, which no map to the plane keeps apart

    /// One connected set of faces, genus 0, at least one boundary loop: a disk, possibly with holes.
    bool is_disk_with_holes() const { return components == 1 && genus == 0 && boundary_loops >= 1; }
};

/// The topology of every region of `face_region` (labels in [0, num_regions)).
std::vector<RegionTopology> region_topology(const TriMesh& mesh, const std::vector<int>& face_region, int num_regions);

} // namespace remesh
