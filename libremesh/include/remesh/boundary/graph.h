// The segmentation graph: anchors, arcs between them, and every region's ordered boundary loops (paper Section 4).
#pragma once

#include "remesh/core/mesh.h"

#include <vector>

namespace remesh {

/// An arc: the edge path between two anchors that separates two regions (or one region and the mesh boundary).
struct Arc {
    std::vector<int> vertices; ///< mesh vertex indices from one anchor to the other (both ends are anchors; at least 2 entries)
    int left_region = -1;      ///< region whose faces lie to the left when walking `vertices` in order (seen from outside)
    int right_region = -1;     ///< region on the right; -1 where the arc runs along the mesh boundary
};

/// One arc as it is used by a region's boundary loop.
struct LoopArc {
    int arc = -1;
    bool reversed = false; ///< true where the loop walks the arc against the order of Arc::vertices
};

/// A closed boundary loop of a region, walked with the region on the left (counter-clockwise around the
/// region's outer boundary, clockwise around its holes, seen from outside the surface).
struct RegionLoop {
    std::vector<LoopArc> arcs; ///< consecutive: the last vertex of one is the first vertex of the next
};

struct RegionBoundary {
    std::vector<RegionLoop> loops; ///< loops[0] is the outer loop (longest in 3D), the others are holes
};

struct GraphOptions {
    double corner_angle_deg = 60.0; ///< an arc is split at a vertex where the path turns by more than this
    double corner_window = 0.0;     ///< length (mesh units) of the chords each side over which the turn is measured;
                                    ///< 0 = three edges. Wiggles of the edge path shorter than the window are no
                                    ///< corners (RemeshOptions::corner_window_fraction sets it from the spacing).
    double min_corner_window = 0.0; ///< with corner_window 0: the three edges each side are widened (alike) until both
                                    ///< chords are at least this long, so a finer tessellation of the same surface
                                    ///< does not turn its wiggles into corners (mesh units; 0 = three edges exactly)
    double fit_tolerance = 0.0;     ///< an arc whose cubic (equation 1) misses its edge path by more than this (mesh
                                    ///< units) is split at its worst vertex; 0 = no such split
    int min_arcs_per_loop = 3;      ///< loops with fewer arcs get extra anchors, so every arc can be fitted by a cubic
};

struct SegmentationGraph {
    std::vector<int> anchors;              ///< mesh vertex indices of all anchors (inserted ones included)
    std::vector<Arc> arcs;
    std::vector<RegionBoundary> regions;   ///< one per region, indexed like the segmentation
};

/// Builds the graph of a labeling whose regions are connected disks (possibly with holes).
SegmentationGraph build_segmentation_graph(const TriMesh& mesh, const std::vector<int>& face_region, int num_regions,
                                           const GraphOptions& options = {});

} // namespace remesh
