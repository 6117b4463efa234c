// The evaluation report of a remeshing result: Table 1 columns, element quality (Section 6 energies and VERDICT), distances and features.
#pragma once

#include "remesh/core/math.h"
#include "remesh/core/element_energy.h"
#include "remesh/core/mesh.h"
#include "remesh/core/progress.h"
#include "remesh/evaluation/distance.h"
#include "remesh/evaluation/features.h"
#include "remesh/evaluation/topology.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace remesh::eval {

struct ReportOptions {
    ElementEnergyOptions energy;   ///< w_Delta, w_PT, w_T... of E(f), the same rating the curve selection minimizes
    std::size_t samples = 100000;  ///< area-uniform samples per side for the distances
    std::uint64_t seed = 1;        ///< seed of the sampling
    int threads = 0;               ///< worker threads for the distance queries; 0 = all cores
    double feature_angle_deg = kFeatureAngleDeg; ///< dihedral angle above which a reference edge is sharp
    double feature_tolerance = 0.005; ///< fraction of the reference's diagonal within which a sharp edge counts as kept
    ProgressCallback progress;     ///< called between the parts of the report
};

/// Order statistics of a set of values (percentiles interpolate linearly between closest ranks).
struct Distribution {
    std::size_t count = 0;
    double min = 0.0, p1 = 0.0, p10 = 0.0, median = 0.0, p90 = 0.0, p99 = 0.0, max = 0.0, mean = 0.0;
};

/// The summary of finite values (non-finite values are skipped; all zeros for no values).
Distribution summarize(std::vector<double> values);

/// Per-face metrics, one entry per face of the result (NaN where a metric does not apply).
struct FaceMetrics {
    std::vector<int> valence;              ///< vertices of the face
    std::vector<int> t_joints;             ///< corners rated as T-joints by E(f)
    std::vector<double> energy;            ///< E(f) of Section 6 (+infinity for flipped or degenerate faces)
    std::vector<double> angle_deviation_deg; ///< triangles and pentagons: sum |g_i - beta| in degrees
    std::vector<double> scaled_jacobian;   ///< quads only (VERDICT)
    std::vector<double> aspect_ratio;
    std::vector<double> skew;
    std::vector<double> taper;
    std::vector<double> warpage;
    std::vector<double> min_angle_deg;
    std::vector<double> max_angle_deg;
};

/// A named per-face array (for cell data of the MSH and VTK writers).
struct NamedField {
    std::string name;
    std::vector<double> values;
};
std::vector<NamedField> face_fields(const FaceMetrics& metrics);

/// Per-vertex metrics, one entry per point of the result.
struct VertexMetrics {
    std::vector<int> valence;           ///< incident edges (0 for unreferenced points)
    std::vector<double> distance;       ///< distance to the reference (NaN without one)
};

/// Summaries of the element shapes of the result.
struct QualityStats {
    Distribution quad_energy;           ///< E_q (equation 2) of the faces with 4 vertices (finite values)
    Distribution triangle_deviation_deg; ///< sum |g_i - 60 deg| of the triangles
    Distribution pentagon_deviation_deg; ///< sum |g_i - 108 deg| of the pentagons
    Distribution face_energy;           ///< E(f) of all faces (finite values)
    std::size_t flipped_faces = 0;      ///< faces with infinite E(f)
    std::size_t t_joint_faces = 0;      ///< faces with at least one T-joint
    std::size_t t_joints = 0;
    std::size_t quads = 0;
    Distribution scaled_jacobian, aspect_ratio, skew, taper, warpage, min_angle_deg, max_angle_deg;
    std::size_t inverted_quads = 0;     ///< quads with scaled Jacobian <= 0 (inverted or non-convex)
};

struct Report {
    TopologyStats topology;             ///< of the result
    QualityStats quality;
    FaceMetrics faces;
    VertexMetrics vertices;
    bool has_reference = false;
    std::size_t reference_faces = 0;    ///< Table 1 "input F"
    std::size_t reference_vertices = 0; ///< Table 1 "input V" (referenced vertices)
    std::optional<DistanceStats> distances;
    std::optional<FeatureStats> features;
    /// Result faces turned against the reference: their normal disagrees with the reference's normal both at
    /// the closest point to their centroid and summed over the closest points to their corners.
    std::optional<std::size_t> faces_against_reference;
    double feature_angle_deg = 0.0;     ///< options echoed for the output
    ElementEnergyOptions energy_options;
};

/// The paper's Table 1 row of a result: its input's and its own counts, regularity and maximal valences.
struct Table1Row {
    std::optional<std::size_t> input_faces;    ///< Table 1 "input F" (unknown without the input)
    std::optional<std::size_t> input_vertices; ///< Table 1 "input V": referenced vertices
    std::size_t output_faces = 0, output_vertices = 0;
    double regular_faces_percent = 0.0, regular_vertices_percent = 0.0;
    int max_face_valence = 0, max_vertex_valence = 0;
};

/// The row of a result's statistics; with `input`, the input columns too.
Table1Row table1_row(const TopologyStats& result, const TopologyStats* input = nullptr);
Table1Row table1_row(const Report& report);

/// A column's value: none (an unknown input count), a count or a percentage.
using Table1Value = std::variant<std::monostate, long long, double>;
/// The columns of a row in Table 1's order, named as in the JSON of the report ("table1"), the `--stats` of
/// `quadmesh remesh`, the summary of `quadmesh batch` and the Python module.
std::vector<std::pair<std::string, Table1Value>> table1_columns(const Table1Row& row);

/// The row as a JSON object (an unknown input count is null).
std::string to_json(const Table1Row& row);

/// Measures result, against reference when it is not null (distances and feature preservation), otherwise
/// topology and element quality only. Throws InvalidInput for an empty or invalid mesh.
Report evaluate(const PolygonMesh& result, const PolygonMesh* reference, const ReportOptions& options = {});

/// All numbers of a report as a JSON document (non-finite values become null).
std::string to_json(const Report& report, bool per_element = false);

/// A human-readable table of the report.
std::string format_table(const Report& report);

} // namespace remesh::eval
