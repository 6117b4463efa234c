// Boundary constraints: the least-squares cubic of every arc (equation 1) and its equidistant samples (paper Section 4).
#pragma once

#include "remesh/boundary/graph.h"
#include "remesh/core/bezier.h"
#include "remesh/core/progress.h"

#include <vector>

namespace remesh {

struct ConstraintOptions {
    double delta = 0.05;      ///< delta: target spacing of the samples, as a fraction of the input's bounding-box diagonal
    int min_loop_points = 4;  ///< a region boundary loop gets at least this many points (anchors and samples)
    bool inner_sample_on_short_arcs = true; ///< an arc at least delta / 2 long gets one inner sample at least; false:
                                            ///< the paper's count (spacing closest to delta), none below 1.5 delta
    ProgressCallback progress; ///< called with stage "constraints"
};

/// Equation (1) solved in closed form for a polyline with arc-length parameters s (s[0] = 0): the cubic
/// C(t) = Bezier(t / s.back()) interpolating both ends that minimizes the integral squared distance.
/// Works for any dimension (3D arcs, and their 2D pre-images with the 3D parameters).
template <int Dim>
CubicBezier<Dim> fit_arc_cubic(const std::vector<Eigen::Matrix<double, Dim, 1>>& polyline, const std::vector<double>& s);

/// Arc-length parameters s_i of a 3D polyline.
std::vector<double> arc_length_parameters(const std::vector<Vec3>& polyline);

struct ArcConstraint {
    Bezier3 curve;               ///< C, in the parameter u = t / s.back()
    std::vector<double> s;       ///< s_i of the arc's vertices (s[0] = 0)
    std::vector<double> t;       ///< t_k of the constraint points, both ends included (t[0] = 0, t.back() = s.back())
    std::vector<int> samples;    ///< global constraint point ids of the same points (ends are the anchors' ids)
};

struct Constraints {
    double delta = 0.0;                 ///< absolute target spacing used
    std::vector<Vec3> points;           ///< every constraint point once: anchors and inner samples
    std::vector<int> point_vertex;      ///< the mesh vertex of an anchor point, -1 for an inner sample
    std::vector<ArcConstraint> arcs;    ///< parallel to SegmentationGraph::arcs
};

/// Fits every arc (equation 1) and samples it: r inner points equidistant in the arc length of C, r + 1 the
/// piece count whose spacing is closest to delta * bbox_diagonal, at least one inner point unless the cubic is
/// shorter than half the spacing. Anchors get one point each (shared by every arc at them), then every inner
/// sample one point. Throws InvalidInput for delta <= 0 or arcs with fewer than two (valid) vertices.
Constraints compute_constraints(const TriMesh& mesh, const SegmentationGraph& graph, const ConstraintOptions& options = {});

} // namespace remesh
