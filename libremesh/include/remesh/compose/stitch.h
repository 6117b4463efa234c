// Stitching of the per-region planar meshes into one conforming 3D polygon mesh (paper Section 7).
#pragma once

#include "remesh/boundary/constraints.h"
#include "remesh/core/mesh.h"
#include "remesh/param/domain.h"
#include "remesh/selection/selection.h"

#include <functional>
#include <string>
#include <vector>

namespace remesh {

/// One region's planar mesh with the 3D position of every one of its points (boundary points keep the
/// position of their constraint sample; interior points were lifted).
struct LiftedRegion {
    const RegionDomain* domain = nullptr;
    const RegionMesh2D* mesh = nullptr;
    std::vector<Vec3> positions; ///< one per RegionMesh2D point
};

struct StitchOptions {
    std::vector<bool> feature_arc; ///< per arc of the graph: its samples' boundary edges are feature edges
    /// Edges shorter than this (absolute length) are collapsed where that keeps the mesh manifold: anchors a
    /// mesh edge apart, or a crossing next to a boundary point, would otherwise leave faces with a corner
    /// that is no corner. 0 keeps every edge.
    double collapse_length = 0.0;
};

/// Assembles all regions into one polygon mesh in which every constraint point (anchors and shared arc
/// samples) is one vertex. T-joints are conforming by construction: a boundary point that no curve leaves
/// is a vertex of the face beside it, in both adjacent regions. Faces that collapse (fewer than three
/// distinct vertices) are dropped, and so are pairs of faces with the same vertices in opposite order (two
/// regions that cut off the same shared sample by a chord), and edges shorter than collapse_length are
/// collapsed. Throws TopologyError if the result is not an oriented 2-manifold.
PolygonMesh stitch_regions(const Constraints& constraints, const SegmentationGraph& graph,
                           const std::vector<LiftedRegion>& regions, const StitchOptions& options = {});

/// Pairs of boundary samples that faces of several regions join by an edge inside each (two regions that meet along
/// two arcs at a narrow place, each with a chord between the same two samples): stitched, that edge would have four
/// faces. The chord of every such region gets a midpoint vertex (lifted by lift(region, uv)), except where the pair is
/// also a boundary edge of a region, and except the first region's otherwise. `meshes[r]` is the mesh that
/// `regions[r].mesh` points to. Returns the number of midpoints added.
int separate_shared_chords(const std::vector<RegionMesh2D*>& meshes, std::vector<LiftedRegion>& regions,
                           const std::function<Vec3(int, const Vec2&)>& lift);

/// Per arc: whether it runs along a sharp feature of the input (mean dihedral angle of its mesh edges
/// above `feature_angle_deg`). Arcs along the mesh boundary are not features.
std::vector<bool> feature_arcs(const TriMesh& mesh, const SegmentationGraph& graph, double feature_angle_deg);

/// Splits every quad that is folded in 3D (a corner whose sine, signed by the quad's center normal, is at
/// most `min_sine`: non-convex or inverted, scaled Jacobian <= 0 for FEM) into two triangles, along the
/// diagonal whose triangles agree best in orientation and that is not already an edge. Returns the number
/// of quads split. Lifting a region that is far from flat can fold a quad that is convex in the plane.
int split_folded_quads(PolygonMesh& mesh, double min_sine = 0.0);

/// Directed-edge check of an indexed polygon mesh: every directed edge at most once, every undirected
/// edge in at most two faces. Returns the number of offending edges.
int count_non_manifold_edges(const PolygonMesh& mesh);

/// Number of edges used by exactly one face.
int count_boundary_edges(const PolygonMesh& mesh);

/// The regions (mesh.face_region labels, sorted, each once) of the faces at an edge that count_non_manifold_edges
/// counts, and with `boundary` also at an edge of one face.
std::vector<int> regions_at_bad_edges(const PolygonMesh& mesh, bool boundary = false);

/// The vertices whose faces form more than one fan (faces joined through the edges at the vertex): a surface pinched
/// there, which no manifold has. Sorted.
std::vector<int> pinched_vertices(const PolygonMesh& mesh);

/// The regions (mesh.face_region labels, sorted, each once) of the faces at any of `vertices`.
std::vector<int> regions_around(const PolygonMesh& mesh, const std::vector<int>& vertices);

/// Throws RegionTopologyError, naming `what` (the mesh as the message calls it) and the regions at the defects, if
/// `mesh` has an edge that count_non_manifold_edges counts or a pinched vertex.
void refuse_non_manifold(const PolygonMesh& mesh, const std::string& what);

} // namespace remesh
