// evaluate(): the report of a remeshing result against its input (Table 1 columns, element quality, distances, features).
#include "remesh/evaluation/report.h"

#include "remesh/core/errors.h"
#include "remesh/evaluation/projector.h"
#include "remesh/evaluation/quad_quality.h"
#include "remesh/core/math.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace remesh::eval {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The q-quantile of sorted values, interpolating linearly between the closest ranks.
double quantile(const std::vector<double>& sorted, double q)
{
    const double pos = q * static_cast<double>(sorted.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

std::vector<Vec3> face_points(const PolygonMesh& mesh, const std::vector<int>& f)
{
    std::vector<Vec3> p;
    p.reserve(f.size());
    for (int v : f)
        p.push_back(mesh.points[v]);
    return p;
}

/// Sum of |g_i - beta| in degrees over the angles of a polygon in the plane of its Newell normal.
double angle_deviation_deg(const std::vector<Vec3>& polygon)
{
    const std::vector<Vec2> flat = project_to_plane(polygon);
    const std::vector<double> angles = interior_angles(flat);
    const double beta = std::numbers::pi * (static_cast<double>(polygon.size()) - 2.0) / static_cast<double>(polygon.size());
    return angle_deviation(angles, beta) * kDegPerRad;
}

void resize_face_metrics(FaceMetrics& m, std::size_t n)
{
    m.valence.assign(n, 0);
    m.t_joints.assign(n, 0);
    for (auto* v : {&m.energy, &m.angle_deviation_deg, &m.scaled_jacobian, &m.aspect_ratio, &m.skew, &m.taper,
                    &m.warpage, &m.min_angle_deg, &m.max_angle_deg})
        v->assign(n, kNaN);
}

FaceMetrics face_metrics(const PolygonMesh& mesh, const ElementEnergyOptions& energy)
{
    FaceMetrics m;
    resize_face_metrics(m, mesh.faces.size());
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        const std::vector<Vec3> p = face_points(mesh, mesh.faces[f]);
        const ElementEnergy e = element_energy(std::span<const Vec3>(p), energy);
        m.valence[f] = static_cast<int>(p.size());
        m.t_joints[f] = e.t_joints;
        m.energy[f] = e.energy;
        if (p.size() == 3 || p.size() == 5)
            m.angle_deviation_deg[f] = e.flipped ? kNaN : angle_deviation_deg(p);
        if (p.size() == 4) {
            const QuadQuality q = quad_quality({p[0], p[1], p[2], p[3]});
            m.scaled_jacobian[f] = q.scaled_jacobian;
            m.aspect_ratio[f] = q.aspect_ratio;
            m.skew[f] = q.skew;
            m.taper[f] = q.taper;
            m.warpage[f] = q.warpage;
            m.min_angle_deg[f] = q.min_angle_deg;
            m.max_angle_deg[f] = q.max_angle_deg;
        }
    }
    return m;
}

/// The values of a per-face array over the faces of valence n (0 = all faces).
std::vector<double> select(const FaceMetrics& m, const std::vector<double>& values, int n)
{
    std::vector<double> out;
    for (std::size_t f = 0; f < values.size(); ++f)
        if (n == 0 || m.valence[f] == n)
            out.push_back(values[f]);
    return out;
}

QualityStats quality_stats(const FaceMetrics& m)
{
    QualityStats q;
    for (std::size_t f = 0; f < m.energy.size(); ++f) {
        q.flipped_faces += !std::isfinite(m.energy[f]);
        q.t_joint_faces += m.t_joints[f] > 0;
        q.t_joints += static_cast<std::size_t>(m.t_joints[f]);
        q.quads += m.valence[f] == 4;
        q.inverted_quads += m.valence[f] == 4 && !(m.scaled_jacobian[f] > 0.0);
    }
    q.quad_energy = summarize(select(m, m.energy, 4));
    q.triangle_deviation_deg = summarize(select(m, m.angle_deviation_deg, 3));
    q.pentagon_deviation_deg = summarize(select(m, m.angle_deviation_deg, 5));
    q.face_energy = summarize(m.energy);
    q.scaled_jacobian = summarize(m.scaled_jacobian);
    q.aspect_ratio = summarize(m.aspect_ratio);
    q.skew = summarize(m.skew);
    q.taper = summarize(m.taper);
    q.warpage = summarize(m.warpage);
    q.min_angle_deg = summarize(m.min_angle_deg);
    q.max_angle_deg = summarize(m.max_angle_deg);
    return q;
}

} // namespace

Distribution summarize(std::vector<double> values)
{
    std::erase_if(values, [](double v) { return !std::isfinite(v); });
    Distribution d;
    d.count = values.size();
    if (values.empty())
        return d;
    std::sort(values.begin(), values.end());
    d.min = values.front();
    d.max = values.back();
    d.p1 = quantile(values, 0.01);
    d.p10 = quantile(values, 0.10);
    d.median = quantile(values, 0.5);
    d.p90 = quantile(values, 0.90);
    d.p99 = quantile(values, 0.99);
    double sum = 0.0;
    for (double v : values)
        sum += v;
    d.mean = sum / static_cast<double>(values.size());
    return d;
}

std::vector<NamedField> face_fields(const FaceMetrics& m)
{
    std::vector<double> valence(m.valence.begin(), m.valence.end());
    std::vector<double> t_joints(m.t_joints.begin(), m.t_joints.end());
    return {{"valence", std::move(valence)},
            {"t_joints", std::move(t_joints)},
            {"energy", m.energy},
            {"angle_deviation_deg", m.angle_deviation_deg},
            {"scaled_jacobian", m.scaled_jacobian},
            {"aspect_ratio", m.aspect_ratio},
            {"skew", m.skew},
            {"taper", m.taper},
            {"warpage", m.warpage},
            {"min_angle_deg", m.min_angle_deg},
            {"max_angle_deg", m.max_angle_deg}};
}

namespace {

std::size_t count_faces_against(const PolygonMesh& result, const PolygonMesh& reference)
{
    const SurfaceProjector projector(reference);
    auto normal_at = [&](const Vec3& p) {
        const int f = projector.project(p).face;
        return f >= 0 ? Vec3(doubled_vector_area(reference.points, reference.faces[f]).normalized()) : Vec3(Vec3::Zero());
    };
    std::size_t against = 0;
    for (const auto& face : result.faces) {
        const Vec3 n = doubled_vector_area(result.points, face);
        Vec3 centroid = Vec3::Zero(), corners = Vec3::Zero();
        for (int v : face) {
            centroid += (result.points[v] - result.points[face[0]]) / static_cast<double>(face.size());
            corners += normal_at(result.points[v]);
        }
        centroid += result.points[face[0]];
        if (n.dot(corners) < 0.0 && n.dot(normal_at(centroid)) < 0.0)
            ++against;
    }
    return against;
}

} // namespace

Report evaluate(const PolygonMesh& result, const PolygonMesh* reference, const ReportOptions& options)
{
    check_polygon_mesh(result, "report: result");
    if (reference && options.samples == 0)
        throw InvalidInput("report: samples must be positive");
    if (reference)
        check_polygon_mesh(*reference, "report: reference");
    Report r;
    r.energy_options = options.energy;
    r.feature_angle_deg = options.feature_angle_deg;

    report_progress(options.progress, "report: topology", 0.0);
    r.topology = topology_stats(result);
    r.vertices.valence = r.topology.vertex_valence;
    r.vertices.distance.assign(result.points.size(), kNaN);

    report_progress(options.progress, "report: element quality", 0.1);
    r.faces = face_metrics(result, options.energy);
    r.quality = quality_stats(r.faces);
    if (!reference) {
        report_progress(options.progress, "report", 1.0);
        return r;
    }

    r.has_reference = true;
    const TopologyStats ref = topology_stats(*reference);
    r.reference_faces = ref.faces;
    r.reference_vertices = ref.vertices;

    report_progress(options.progress, "report: distances", 0.2);
    DistanceOptions dopt;
    dopt.samples = options.samples;
    dopt.seed = options.seed;
    dopt.threads = options.threads;
    r.distances = measure_distances(result, *reference, dopt, &r.vertices.distance);
    r.faces_against_reference = count_faces_against(result, *reference);

    report_progress(options.progress, "report: features", 0.9);
    FeatureOptions fopt;
    fopt.angle_deg = options.feature_angle_deg;
    fopt.tolerance = options.feature_tolerance;
    r.features = measure_features(result, *reference, fopt);
    report_progress(options.progress, "report", 1.0);
    return r;
}

} // namespace remesh::eval
