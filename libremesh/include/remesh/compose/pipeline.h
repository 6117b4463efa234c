// The whole method, end to end: segmentation, constraints, parametrization, candidates, selection, relaxation, lifting, stitching (paper Sections 3-7).
#pragma once

#include "remesh/core/math.h"
#include "remesh/boundary/constraints.h"
#include "remesh/candidates/candidates.h"
#include "remesh/core/mesh.h"
#include "remesh/core/progress.h"
#include "remesh/meshing/meshing.h"
#include "remesh/param/domain.h"
#include "remesh/repair/repair.h"
#include "remesh/segment/vsa.h"
#include "remesh/selection/selection.h"

#include <optional>
#include <vector>

namespace remesh {

/// The switches of the steps beyond the paper and the knobs that the ablations of docs/experiments.md turn (the tool
/// lists them under --help-all): every default is the tool's, and what each step buys is measured there.
struct ExperimentalOptions {
    int anneal_rounds = 0;            ///< rounds of the selection's annealing search after phase III (SelectionOptions; 0 = off)
    double corner_window_fraction = 0.0; ///< arcs are split where they turn by more than 60 degrees over this times the
                                         ///< sample spacing; 0 = over three mesh edges
    double min_corner_window_fraction = 0.2; ///< with corner_window_fraction 0, the three-edge window is at least
                                             ///< this times the spacing (GraphOptions::min_corner_window)
    double arc_fit_fraction = 0.25;    ///< an arc whose cubic misses its edge path by more than this times the spacing is
                                      ///< split (0 = never)
    bool paper_spacing = false;       ///< true: every arc gets the sample count of spacing closest to delta (none inside an
                                      ///< arc shorter than 1.5 delta); false: one inner sample at least on arcs over delta / 2
    bool pair_irregular_faces = true; ///< beyond the paper: two neighbouring triangles / pentagons of a region whose union
                                      ///< splits into quads of less energy are replaced by them (pair_irregular_faces)
    bool pair_across_regions = true;  ///< with pair_irregular_faces: also such pairs of two regions, across an arc that is
                                      ///< no feature, after stitching (pair_odd_faces_across_regions); the quads' face_region
                                      ///< then no longer follows that arc
    bool reduce_defects = true;       ///< beyond the paper: after pairing, merges and diagonal splits that lower the count
                                      ///< of irregular faces and vertices (reduce_defects); false keeps the faces as selected
    double defect_surface_tolerance = 0.2; ///< every face the reduction makes stays within this times the sample spacing
                                      ///< of the stitched mesh (DefectOptions::max_surface_distance)
    bool defect_prefer_quads = true;  ///< DefectOptions::prefer_quads: at an equal count, fewer irregular faces are better
    double max_angle_distortion = 1.0; ///< a VSA region whose map has a larger angle distortion (RegionParam) is too far
                                       ///< from flat: it is split in two and remapped
    int max_flatness_splits = 3;      ///< rounds of such splits (0 = never split)
    int max_refine_rounds = 3;        ///< rounds in which the regions whose meshes do not stitch into a closed manifold,
                                      ///< or lie farther than max_distance_fraction from the input, are bisected and the
                                      ///< surface is remeshed (0 = never: a surface that does not stitch is refused)
    double max_distance_fraction = 0.5; ///< a region with an output point farther than this times the sample spacing from
                                        ///< the input, or an input point as far from the output, is refined (0 = never)
    int max_face_sides = 6;           ///< a face of more sides after the defect reduction (a region too thin for its curves)
                                      ///< is split by chords until none has more (split_large_faces; 0 = never)
    double collapse_fraction = 0.1;   ///< output edges shorter than this times the sample spacing are collapsed (anchors a mesh edge apart)
};

struct RemeshOptions {
    int regions = 0;                  ///< S: region count; 0 = chosen from the surface's structure
    double delta = 0.05;              ///< delta: boundary sample spacing as a fraction of the bounding-box diagonal
    int target_faces = 0;             ///< > 0: about this many output faces (within 10% where six runs reach it): delta is
                                      ///< chosen for it (RemeshResult::delta) and the first run's regions are kept
    ElementEnergyOptions energy;      ///< E(f) of Section 6 (w_tri, w_pent, w_t, odd_face_offset), which the selection
                                      ///< minimizes, pairing rates faces by, and the evaluation reports
    double psi_deg = 100.0;           ///< psi of Section 5, degrees
    std::uint64_t seed = 1;           ///< seeds every randomized step
    int threads = 0;                  ///< worker threads; 0 = hardware concurrency (the result does not depend on it)
    double selection_time_budget_s = 60.0; ///< wall-time budget of the selection of one region
    double feature_angle_deg = kFeatureAngleDeg;  ///< dihedral angle above which an output boundary edge is recorded as a feature edge
    bool quads_only = false;          ///< beyond the paper: an all-quad mesh. The method runs at twice the spacing (2 delta)
                                      ///< and every face of n sides is split into n quads at its centre and edge midpoints,
                                      ///< the new points on the input surface (feature midpoints on its sharp edges), then
                                      ///< relaxed on it; delta and target_faces stay those of the output
    ExperimentalOptions experimental; ///< the steps beyond the paper and the knobs of the ablations (docs/experiments.md)
    std::optional<std::vector<int>> segmentation; ///< use this face labeling instead of running VSA
    bool refine_segmentation = false; ///< with a given `segmentation`: split and bisect its regions as VSA's own (too far
                                      ///< from flat, not stitching, straying from the input); false: keep them as given
    VsaOptions vsa;                   ///< further segmentation options (regions and seed are taken from above)
    RepairOptions repair;             ///< how remesh(const PolygonMesh&, ...) repairs its input (strict: refuse instead)
    ProgressCallback progress;        ///< stage name and fraction
};

struct StageTimes {
    double segmentation_s = 0, constraints_s = 0, parametrization_s = 0, candidates_s = 0, selection_s = 0, compose_s = 0;
    double total_s = 0;
};

struct RemeshResult {
    PolygonMesh mesh;                 ///< the conforming quad-dominant mesh (face_region and feature_edges filled)
    double delta = 0.0;               ///< the delta used (RemeshOptions::delta, or the one target_faces chose)
    int runs = 1;                     ///< runs of the method: more than one when target_faces corrected delta
    Segmentation segmentation;
    std::vector<int> unrefined_face_region; ///< the labels the method started from (VSA's or the given ones), before
                                            ///< any region was split or bisected
    SegmentationGraph graph;
    Constraints constraints;
    ParamResult param;
    std::vector<CandidateSet> candidates;    ///< per region
    std::vector<SelectionResult> selections; ///< per region
    StageTimes times;
    int folded_quads_split = 0; ///< quads that lifting folded in 3D (scaled Jacobian <= 0), split into two triangles
    int bridged_faces_split = 0; ///< chords added to region faces around a hole that no selected curve reached
                                 ///< (split_bridged_faces)
    int shared_chords_split = 0; ///< chords of two regions between the same two samples, given a midpoint in one
                                 ///< (separate_shared_chords)
    int faces_paired = 0;       ///< pairs of neighbouring triangles / pentagons replaced by quads (pair_irregular_faces)
    int faces_split = 0;        ///< faces of 6 or 8 vertices (T-joints included) split into quads (pair_irregular_faces)
    int faces_paired_across = 0; ///< pairs of odd faces of two regions, across a non-feature arc, replaced by quads
                                 ///< (pair_odd_faces_across_regions)
    int defect_merges = 0;      ///< edges removed by reduce_defects
    int defect_splits = 0;      ///< diagonals added by reduce_defects
    int defect_rotations = 0;   ///< edges replaced by another diagonal of their two faces (reduce_defects)
    int defect_shifts = 0;      ///< T-joints moved on and dissolved by reduce_defects (one output vertex fewer each)
    int defect_dissolved = 0;   ///< vertices of two edges dissolved by reduce_defects
    int regions_split_for_flatness = 0; ///< VSA regions split because they were too far from flat (see max_angle_distortion)
                                        ///< or had no usable map (bisected)
    int regions_bisected_for_stitch = 0; ///< regions bisected because their meshes did not stitch into a closed
                                         ///< manifold (see max_refine_rounds)
    int regions_bisected_for_distance = 0; ///< regions bisected because the output or the input strayed farther than
                                           ///< max_distance_fraction of the spacing from the other there
    int large_faces_split = 0;          ///< chords added to faces of more than experimental.max_face_sides sides
    int faces_against_input = 0; ///< output faces whose normal points against their region's mean input normal
                                 ///< (folded over, or a region whose normals spread beyond 90 degrees)
    int components_remeshed_apart = 0;   ///< input components smaller or thinner than the sample spacing, remeshed on
                                         ///< their own at a spacing that fits them (the fields above describe the rest)
    int components_kept_as_triangles = 0; ///< such components that no spacing could remesh, kept as their triangles
    QuadSplitResult quad_split;  ///< quads_only: the split into quads (odd_centres: its irregular vertices)
    RepairResult repair;         ///< what remesh(const PolygonMesh&, ...) repaired (its mesh left empty)
};

/// Total area of a triangle mesh.
double surface_area(const TriMesh& mesh);

/// The largest region count chosen automatically at spacing `delta` (fraction of the diagonal): the surface
/// area over 8 squares of side delta, so each region carries about 8 output faces or more.
int region_cap(const TriMesh& mesh, double delta);

/// Remeshes a manifold triangle mesh. Throws InvalidInput for bad options, an empty mesh or one whose bounding-box
/// diagonal lies outside [1e-50, 1e50] (its squared lengths and areas would overflow or underflow).
/// A component smaller or thinner than the sample spacing (its area over its bounding-box diagonal below it) is
/// remeshed on its own at a spacing of half its width, or kept as its triangles if that fails; the segmentation,
/// graph, constraints, parametrization, candidates and selections of the result then describe the other
/// components. With a given `segmentation`, such a component is refused instead.
/// Regions whose meshes do not stitch into a closed manifold (a closed one for a closed input, pinched nowhere), or
/// that stray from the input by more than experimental.max_distance_fraction of the spacing, are bisected and the
/// surface remeshed, up to experimental.max_refine_rounds times (those of a given `segmentation` only with
/// refine_segmentation); throws
/// RegionTopologyError if no round stitches.
RemeshResult remesh(const TriMesh& input, const RemeshOptions& options = {});

/// The one call from a mesh as read (io::read_mesh) to the result: repairs it (options.repair; with
/// options.repair.strict a non-manifold or non-orientable input throws TopologyError), triangulates and remeshes.
RemeshResult remesh(const PolygonMesh& input, const RemeshOptions& options = {});

} // namespace remesh
