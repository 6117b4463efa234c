// The report as JSON (every number) and as a human-readable table (the paper's Table 1 columns first).
#include "remesh/evaluation/report.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>
#include <variant>

namespace remesh::eval {

namespace {

using Json = nlohmann::ordered_json;

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json to_json(const Distribution& d)
{
    return Json{{"count", d.count}, {"min", number(d.min)},       {"p1", number(d.p1)},
                {"p10", number(d.p10)}, {"median", number(d.median)}, {"p90", number(d.p90)},
                {"p99", number(d.p99)}, {"max", number(d.max)},       {"mean", number(d.mean)}};
}

Json histogram(const std::map<int, std::size_t>& h)
{
    Json j = Json::object();
    for (const auto& [k, n] : h)
        j[std::to_string(k)] = n;
    return j;
}

Json topology_json(const TopologyStats& t)
{
    return Json{{"faces", t.faces},
                {"vertices", t.vertices},
                {"unreferenced_vertices", t.unreferenced_vertices},
                {"edges", t.edges},
                {"regular_faces_percent", t.regular_faces_percent},
                {"regular_vertices_percent", t.regular_vertices_percent},
                {"boundary_regular_vertices_percent", t.boundary_regular_vertices_percent},
                {"max_face_valence", t.max_face_valence},
                {"max_vertex_valence", t.max_vertex_valence},
                {"boundary_edges", t.boundary_edges},
                {"non_manifold_edges", t.non_manifold_edges},
                {"components", t.components},
                {"euler_characteristic", t.euler_characteristic},
                {"face_sizes", histogram(t.face_sizes)},
                {"vertex_valences", histogram(t.vertex_valences)}};
}

Json quality_json(const QualityStats& q)
{
    return Json{{"quads", q.quads},
                {"quad_energy", to_json(q.quad_energy)},
                {"triangle_angle_deviation_deg", to_json(q.triangle_deviation_deg)},
                {"pentagon_angle_deviation_deg", to_json(q.pentagon_deviation_deg)},
                {"face_energy", to_json(q.face_energy)},
                {"flipped_faces", q.flipped_faces},
                {"t_joint_faces", q.t_joint_faces},
                {"t_joints", q.t_joints},
                {"verdict",
                 Json{{"scaled_jacobian", to_json(q.scaled_jacobian)},
                      {"aspect_ratio", to_json(q.aspect_ratio)},
                      {"skew", to_json(q.skew)},
                      {"taper", to_json(q.taper)},
                      {"warpage", to_json(q.warpage)},
                      {"min_angle_deg", to_json(q.min_angle_deg)},
                      {"max_angle_deg", to_json(q.max_angle_deg)},
                      {"inverted_or_nonconvex_quads", q.inverted_quads}}}};
}

Json side_json(const OneSidedDistance& s, const DistanceStats& d)
{
    return Json{{"max", s.max},
                {"mean", s.mean},
                {"rms", s.rms},
                {"max_percent", d.percent(s.max)},
                {"mean_percent", d.percent(s.mean)},
                {"rms_percent", d.percent(s.rms)},
                {"samples", s.samples},
                {"vertices", s.vertices}};
}

Json distance_json(const DistanceStats& d)
{
    return Json{{"reference_diagonal", d.diagonal},
                {"result_to_reference", side_json(d.result_to_reference, d)},
                {"reference_to_result", side_json(d.reference_to_result, d)},
                {"hausdorff", d.hausdorff},
                {"hausdorff_percent", d.percent(d.hausdorff)}};
}

Json feature_json(const FeatureStats& f, double angle)
{
    return Json{{"angle_deg", angle},
                {"tolerance", f.tolerance},
                {"sharp_edges", f.sharp_edges},
                {"covered_edges", f.covered_edges},
                {"covered_percent", f.share_percent()},
                {"sharp_length", f.sharp_length},
                {"covered_length", f.covered_length},
                {"covered_length_percent", f.length_share_percent()}};
}

Json per_element_json(const Report& r)
{
    Json faces = Json::object();
    for (const NamedField& f : face_fields(r.faces)) {
        Json a = Json::array();
        for (double v : f.values)
            a.push_back(number(v));
        faces[f.name] = std::move(a);
    }
    Json dist = Json::array();
    for (double v : r.vertices.distance)
        dist.push_back(number(v));
    return Json{{"faces", std::move(faces)}, {"vertices", Json{{"valence", r.vertices.valence}, {"distance", dist}}}};
}

Json table1_json(const Table1Row& row)
{
    Json j = Json::object();
    for (const auto& [name, value] : table1_columns(row))
        std::visit([&j, &name](const auto& v) {
            if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::monostate>)
                j[name] = nullptr;
            else
                j[name] = v;
        }, value);
    return j;
}

/// printf into a std::string.
template <typename... Args>
std::string format(const char* fmt, Args... args)
{
    const int n = std::snprintf(nullptr, 0, fmt, args...);
    std::string s(static_cast<std::size_t>(n), '\0');
    std::snprintf(s.data(), s.size() + 1, fmt, args...);
    return s;
}

std::string row(const char* name, const Distribution& d)
{
    if (d.count == 0)
        return format("  %-24s %8s\n", name, "-");
    return format("  %-24s %8zu %10.4g %10.4g %10.4g %10.4g %10.4g %10.4g\n", name, d.count, d.min, d.median, d.mean,
                  d.p90, d.p99, d.max);
}

std::string histogram_line(const char* name, const std::map<int, std::size_t>& h)
{
    std::string s = format("  %-24s", name);
    for (const auto& [k, n] : h)
        s += format(" %d:%zu", k, n);
    return s + "\n";
}

std::string topology_table(const Report& r)
{
    const TopologyStats& t = r.topology;
    std::string s = "Table 1 columns\n";
    if (r.has_reference)
        s += format("  %-24s %zu / %zu\n", "input F / V", r.reference_faces, r.reference_vertices);
    s += format("  %-24s %zu / %zu\n", "output F / V", t.faces, t.vertices);
    s += format("  %-24s %.1f / %.1f\n", "regularity F% / V%", t.regular_faces_percent, t.regular_vertices_percent);
    s += format("  %-24s %d / %d\n", "max val. F / V", t.max_face_valence, t.max_vertex_valence);
    s += "Topology\n";
    s += format("  %-24s %.1f (interior 4, boundary 3, corner 2)\n", "boundary-aware reg. V%",
                t.boundary_regular_vertices_percent);
    s += format("  %-24s %zu\n", "edges", t.edges);
    s += format("  %-24s %zu\n", "boundary edges", t.boundary_edges);
    s += format("  %-24s %zu\n", "non-manifold edges", t.non_manifold_edges);
    s += format("  %-24s %zu\n", "components", t.components);
    s += format("  %-24s %ld\n", "Euler characteristic", t.euler_characteristic);
    if (t.unreferenced_vertices)
        s += format("  %-24s %zu\n", "unreferenced vertices", t.unreferenced_vertices);
    s += histogram_line("face sizes", t.face_sizes);
    s += histogram_line("vertex valences", t.vertex_valences);
    return s;
}

std::string quality_table(const Report& r)
{
    const QualityStats& q = r.quality;
    std::string s = "Element quality\n";
    s += format("  %-24s %8s %10s %10s %10s %10s %10s %10s\n", "", "count", "min", "median", "mean", "p90", "p99", "max");
    s += row("E_q (quads, eq. 2)", q.quad_energy);
    s += row("triangle dev. (deg)", q.triangle_deviation_deg);
    s += row("pentagon dev. (deg)", q.pentagon_deviation_deg);
    s += row("E(f) (all faces)", q.face_energy);
    s += row("scaled Jacobian", q.scaled_jacobian);
    s += row("aspect ratio", q.aspect_ratio);
    s += row("skew", q.skew);
    s += row("taper", q.taper);
    s += row("warpage", q.warpage);
    s += row("min angle (deg)", q.min_angle_deg);
    s += row("max angle (deg)", q.max_angle_deg);
    s += format("  %-24s %zu of %zu quads\n", "inverted or non-convex", q.inverted_quads, q.quads);
    s += format("  %-24s %zu\n", "flipped faces (E = inf)", q.flipped_faces);
    s += format("  %-24s %zu faces, %zu T-joints\n", "T-joints", q.t_joint_faces, q.t_joints);
    return s;
}

std::string reference_table(const Report& r)
{
    std::string s;
    if (r.distances) {
        const DistanceStats& d = *r.distances;
        s += format("Distance (%% of the input's bounding-box diagonal %.6g)\n", d.diagonal);
        s += format("  %-24s %10s %10s %10s\n", "", "max", "mean", "RMS");
        for (const auto& [name, side] : {std::pair{"result -> input", &d.result_to_reference},
                                         std::pair{"input -> result", &d.reference_to_result}})
            s += format("  %-24s %10.4f %10.4f %10.4f  (%zu samples + %zu vertices)\n", name, d.percent(side->max),
                        d.percent(side->mean), d.percent(side->rms), side->samples, side->vertices);
        s += format("  %-24s %10.4f\n", "Hausdorff", d.percent(d.hausdorff));
    }
    if (r.faces_against_reference)
        s += format("Orientation\n  %-24s %zu of %zu\n", "faces against the input", *r.faces_against_reference,
                    r.topology.faces);
    if (r.features) {
        const FeatureStats& f = *r.features;
        s += format("Features (input edges sharper than %.4g deg, tolerance %.6g)\n", r.feature_angle_deg, f.tolerance);
        s += format("  %-24s %zu of %zu (%.1f%%), by length %.1f%%\n", "sharp edges kept", f.covered_edges,
                    f.sharp_edges, f.share_percent(), f.length_share_percent());
    }
    return s;
}

} // namespace

Table1Row table1_row(const TopologyStats& result, const TopologyStats* input)
{
    Table1Row row;
    if (input) {
        row.input_faces = input->faces;
        row.input_vertices = input->vertices;
    }
    row.output_faces = result.faces;
    row.output_vertices = result.vertices;
    row.regular_faces_percent = result.regular_faces_percent;
    row.regular_vertices_percent = result.regular_vertices_percent;
    row.max_face_valence = result.max_face_valence;
    row.max_vertex_valence = result.max_vertex_valence;
    return row;
}

Table1Row table1_row(const Report& r)
{
    Table1Row row = table1_row(r.topology);
    if (r.has_reference) {
        row.input_faces = r.reference_faces;
        row.input_vertices = r.reference_vertices;
    }
    return row;
}

std::vector<std::pair<std::string, Table1Value>> table1_columns(const Table1Row& row)
{
    const auto count = [](std::optional<std::size_t> n) {
        return n ? Table1Value(static_cast<long long>(*n)) : Table1Value();
    };
    return {{"input_faces", count(row.input_faces)},
            {"input_vertices", count(row.input_vertices)},
            {"output_faces", count(row.output_faces)},
            {"output_vertices", count(row.output_vertices)},
            {"regular_faces_percent", row.regular_faces_percent},
            {"regular_vertices_percent", row.regular_vertices_percent},
            {"max_face_valence", static_cast<long long>(row.max_face_valence)},
            {"max_vertex_valence", static_cast<long long>(row.max_vertex_valence)}};
}

std::string to_json(const Table1Row& row) { return table1_json(row).dump(); }

std::string to_json(const Report& r, bool per_element)
{
    Json j;
    j["table1"] = table1_json(table1_row(r));
    j["topology"] = topology_json(r.topology);
    j["quality"] = quality_json(r.quality);
    j["energy_options"] = Json{{"w_tri", r.energy_options.w_tri},
                               {"w_pent", r.energy_options.w_pent},
                               {"w_t", r.energy_options.w_t},
                               {"odd_face_offset", r.energy_options.odd_face_offset},
                               {"t_joint_tolerance", r.energy_options.t_joint_tolerance}};
    if (r.has_reference)
        j["input"] = Json{{"faces", r.reference_faces}, {"vertices", r.reference_vertices}};
    if (r.distances)
        j["distance"] = distance_json(*r.distances);
    if (r.features)
        j["features"] = feature_json(*r.features, r.feature_angle_deg);
    if (r.faces_against_reference)
        j["orientation"] = Json{{"faces_against_input", *r.faces_against_reference}};
    if (per_element)
        j["per_element"] = per_element_json(r);
    return j.dump(2);
}

std::string format_table(const Report& r) { return topology_table(r) + quality_table(r) + reference_table(r); }

} // namespace remesh::eval
