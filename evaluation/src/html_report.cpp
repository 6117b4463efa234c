// The visual HTML report: the report's numbers, SVG histograms, software-rendered pictures (segmentation, result, face types, worst elements) and an optional three.js view.
#include "remesh/evaluation/html_report.h"

#include "html_assets.h"
#include "html_charts.h"
#include "html_views.h"
#include "remesh/core/errors.h"
#include "remesh/evaluation/projector.h"
#include "remesh/evaluation/raster.h"
#include "remesh/core/math.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <numeric>
#include <tuple>

namespace remesh::eval {

namespace {

using detail::css_color;
using detail::kErrorHook;
using detail::kStyle;
using detail::kViewerScript;
using detail::format_number;
using detail::html_escape;
using detail::visible_area;
using detail::eye_directions;
using detail::label_boundaries;
using detail::corner_angles;
using detail::referenced_points;


/// A well separated hue per label (golden-angle steps), for pages without a caller palette.
Vec3 default_region_color(int region)
{
    if (region < 0)
        return {0.8, 0.8, 0.8};
    const double h = std::fmod(region * 0.618033988749895, 1.0) * 6.0;
    const double s = 0.55, v = 0.95;
    const int i = static_cast<int>(h) % 6;
    const double f = h - std::floor(h);
    const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    switch (i) {
    case 0: return {v, t, p};
    case 1: return {q, v, p};
    case 2: return {p, v, t};
    case 3: return {p, q, v};
    case 4: return {t, p, v};
    default: return {v, p, q};
    }
}

const Vec3 kQuadColor{0.86, 0.86, 0.86}, kTriangleColor{0.36, 0.62, 0.95}, kPentagonColor{0.97, 0.66, 0.26},
    kOtherColor{0.72, 0.38, 0.86}, kWorstColor{0.88, 0.1, 0.1}, kInvertedColor{0.95, 0.2, 0.85};

Vec3 face_type_color(std::size_t size)
{
    switch (size) {
    case 4: return kQuadColor;
    case 3: return kTriangleColor;
    case 5: return kPentagonColor;
    default: return kOtherColor;
    }
}

struct PictureRow {
    std::string id, title, caption, legend;
    std::vector<std::string> png; ///< base64
};

PictureRow render_row(const PolygonMesh& mesh, const MeshStyle& style, const std::vector<View>& views)
{
    PictureRow row;
    for (const View& view : views)
        row.png.push_back(base64(encode_png(render_mesh(mesh, view, style))));
    return row;
}

std::string legend_item(const Vec3& color, const std::string& text)
{
    return "<span class=\"swatch\" style=\"background:" + css_color(color) + "\"></span>" + html_escape(text) + " ";
}

std::string fact_row(const std::string& name, const std::string& value)
{
    return "<tr><th>" + html_escape(name) + "</th><td>" + html_escape(value) + "</td></tr>\n";
}

std::string percent(double v) { return format_number(v, 4) + " %"; }

/// The headline numbers (Table 1 columns first).
std::string summary_table(const Report& r)
{
    const TopologyStats& t = r.topology;
    const QualityStats& q = r.quality;
    std::string s = "<table class=\"numbers\">\n";
    if (r.has_reference)
        s += fact_row("input faces / vertices",
                      std::to_string(r.reference_faces) + " / " + std::to_string(r.reference_vertices));
    s += fact_row("output faces / vertices", std::to_string(t.faces) + " / " + std::to_string(t.vertices));
    s += fact_row("regularity F% / V%", format_number(t.regular_faces_percent, 4) + " / " +
                                            format_number(t.regular_vertices_percent, 4));
    s += fact_row("max valence F / V",
                  std::to_string(t.max_face_valence) + " / " + std::to_string(t.max_vertex_valence));
    s += fact_row("boundary / non-manifold edges, components",
                  std::to_string(t.boundary_edges) + " / " + std::to_string(t.non_manifold_edges) + ", " +
                      std::to_string(t.components));
    s += fact_row("median E_q (quads)", format_number(q.quad_energy.median));
    s += fact_row("scaled Jacobian min / median", format_number(q.scaled_jacobian.min) + " / " +
                                                      format_number(q.scaled_jacobian.median));
    s += fact_row("inverted or non-convex quads", std::to_string(q.inverted_quads) + " of " + std::to_string(q.quads));
    s += fact_row("faces with T-joints, flipped faces",
                  std::to_string(q.t_joint_faces) + ", " + std::to_string(q.flipped_faces));
    if (r.distances) {
        const DistanceStats& d = *r.distances;
        s += fact_row("Hausdorff distance", percent(d.percent(d.hausdorff)) + " of the input's diagonal");
        s += fact_row("mean distance result -> input", percent(d.percent(d.result_to_reference.mean)));
    }
    if (r.features)
        s += fact_row("sharp features followed",
                      percent(r.features->share_percent()) + " of " + std::to_string(r.features->sharp_edges) +
                          " edges (angle > " + format_number(r.feature_angle_deg) + " deg)");
    return s + "</table>\n";
}

std::string worst_table(const Report& r, const std::vector<int>& worst)
{
    std::string s = "<table class=\"worst\"><tr><th>face</th><th>vertices</th><th>E(f)</th><th>T-joints</th>"
                    "<th>scaled Jacobian</th><th>min angle</th><th>max angle</th></tr>\n";
    const std::size_t shown = std::min<std::size_t>(worst.size(), 25);
    for (std::size_t i = 0; i < shown; ++i) {
        const int f = worst[i];
        const double e = r.faces.energy[f];
        s += "<tr><td>" + std::to_string(f) + "</td><td>" + std::to_string(r.faces.valence[f]) + "</td><td>" +
             (std::isinf(e) ? std::string("flipped") : format_number(e)) + "</td><td>" +
             std::to_string(r.faces.t_joints[f]) + "</td><td>" + format_number(r.faces.scaled_jacobian[f]) +
             "</td><td>" + format_number(r.faces.min_angle_deg[f]) + "</td><td>" +
             format_number(r.faces.max_angle_deg[f]) + "</td></tr>\n";
    }
    s += "</table>\n";
    if (shown < worst.size())
        s += "<p class=\"note\">" + std::to_string(worst.size() - shown) + " more highlighted faces not listed.</p>\n";
    return s;
}

/// The result's edges as float32 x, y, z pairs (for the line overlay of the interactive view).
std::string edge_positions(const PolygonMesh& mesh)
{
    const std::vector<std::array<int, 2>> edges = mesh_edges(mesh);
    std::string bytes;
    bytes.reserve(edges.size() * 24);
    for (const auto& [a, b] : edges)
        for (int v : {a, b})
            for (int k = 0; k < 3; ++k) {
                const float x = static_cast<float>(mesh.points[v][k]);
                char buf[4];
                std::memcpy(buf, &x, 4); // little endian on every supported target, as Float32Array reads it
                bytes.append(buf, 4);
            }
    return bytes;
}

/// Inlined scripts must not close their <script> element early.
std::string script_safe(const std::string& js)
{
    std::string out;
    out.reserve(js.size());
    for (std::size_t i = 0; i < js.size(); ++i) {
        if (js[i] == '<' && i + 1 < js.size() && js[i + 1] == '/')
            out += "<\\";
        else
            out += js[i];
    }
    return out;
}

} // namespace

std::vector<int> input_segmentation(const PolygonMesh& input, const PolygonMesh& result, SegmentationSource* source)
{
    check_polygon_mesh(input, "input");
    auto set = [source](SegmentationSource s) {
        if (source)
            *source = s;
    };
    if (input.face_region.size() == input.faces.size()) {
        set(SegmentationSource::input_labels);
        return input.face_region;
    }
    check_polygon_mesh(result, "result");
    if (result.face_region.size() != result.faces.size()) {
        set(SegmentationSource::none);
        return {};
    }
    const SurfaceProjector projector(result);
    std::vector<int> labels(input.faces.size());
    for (std::size_t f = 0; f < input.faces.size(); ++f) {
        Vec3 c = Vec3::Zero();
        for (int v : input.faces[f])
            c += input.points[v];
        c /= static_cast<double>(input.faces[f].size());
        labels[f] = result.face_region[projector.project(c).face];
    }
    set(SegmentationSource::transferred_from_result);
    return labels;
}

std::vector<int> worst_faces(const Report& report, std::size_t count)
{
    const std::vector<double>& e = report.faces.energy;
    std::vector<int> order;
    for (std::size_t f = 0; f < e.size(); ++f)
        if (!std::isnan(e[f]))
            order.push_back(static_cast<int>(f));
    count = std::min(count, order.size());
    std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count), order.end(),
                      [&e](int a, int b) { return e[a] > e[b] || (e[a] == e[b] && a < b); });
    order.resize(count);
    return order;
}

namespace {

/// Throws InvalidInput when the report's per-face arrays do not match the result, or a mesh has a bad index.
void check_report_inputs(const Report& report, const PolygonMesh& result, const PolygonMesh* input)
{
    check_polygon_mesh(result, "result");
    const std::size_t nf = result.faces.size();
    const FaceMetrics& fm = report.faces;
    if (fm.energy.size() != nf || fm.valence.size() != nf || fm.scaled_jacobian.size() != nf ||
        fm.t_joints.size() != nf || fm.min_angle_deg.size() != nf || fm.max_angle_deg.size() != nf)
        throw InvalidInput("html_report: the report's per-face arrays do not match the result");
    if (input)
        check_polygon_mesh(*input, "input");
}

/// What every picture row shares: the views (fitted to both meshes, so the pictures line up), the base style and
/// the region palette.
struct PictureSetup {
    std::vector<Vec3> eyes;
    std::vector<View> views;
    MeshStyle base;
    std::function<Vec3(int)> color_of;
};

PictureSetup picture_setup(const PolygonMesh& result, const PolygonMesh* input, const HtmlReportOptions& options)
{
    PictureSetup setup;
    setup.color_of = [&options](int region) {
        return options.region_color ? options.region_color(region) : default_region_color(region);
    };
    std::vector<Vec3> points = referenced_points(result);
    if (input) {
        const std::vector<Vec3> more = referenced_points(*input);
        points.insert(points.end(), more.begin(), more.end());
    }
    setup.eyes = eye_directions(result, points);
    for (const Vec3& eye : setup.eyes)
        setup.views.push_back(fit_view(points, -eye, Vec3::UnitY(), options.image_width, options.image_height));
    setup.base.supersample = options.supersample;
    return setup;
}

/// The input colored by its segmentation (its own labels, or those of the closest result face).
PictureRow segmentation_row(const PolygonMesh& result, const PolygonMesh& input, const PictureSetup& setup)
{
    SegmentationSource source = SegmentationSource::none;
    const std::vector<int> labels = input_segmentation(input, result, &source);
    MeshStyle style = setup.base;
    if (!labels.empty())
        for (int l : labels)
            style.face_colors.push_back(setup.color_of(l));
    style.lines = label_boundaries(input, labels);
    PictureRow row = render_row(input, style, setup.views);
    row.id = "segmentation";
    row.title = "Input and its segmentation";
    row.caption = source == SegmentationSource::input_labels
                      ? "Input faces colored by their own region labels; dark lines are region boundaries."
                  : source == SegmentationSource::transferred_from_result
                      ? "Input faces colored by the region of the closest result face (the result carries the "
                        "segmentation's labels); dark lines are region boundaries."
                      : "Neither mesh carries region labels: the input is shaded.";
    return row;
}

/// The result colored by region, with its edges.
PictureRow result_row(const PolygonMesh& result, const PictureSetup& setup)
{
    const std::size_t nf = result.faces.size();
    const bool result_regions = result.face_region.size() == nf;
    MeshStyle style = setup.base;
    style.polygon_edges = true;
    for (std::size_t f = 0; f < nf; ++f)
        style.face_colors.push_back(result_regions ? (0.75 * setup.color_of(result.face_region[f]) +
                                                      0.25 * Vec3::Ones()).eval()
                                                   : kQuadColor);
    PictureRow row = render_row(result, style, setup.views);
    row.id = "result";
    row.title = "Result";
    row.caption = result_regions ? "Result faces colored by region, with their edges."
                                 : "Result faces with their edges (the result carries no region labels).";
    return row;
}

/// The result colored by face size.
PictureRow face_types_row(const PolygonMesh& result, const PictureSetup& setup)
{
    MeshStyle style = setup.base;
    style.polygon_edges = true;
    for (const std::vector<int>& face : result.faces)
        style.face_colors.push_back(face_type_color(face.size()));
    PictureRow row = render_row(result, style, setup.views);
    row.id = "face-types";
    row.title = "Face types";
    row.caption = "Quads are gray; the others are the irregular faces that regularity F% counts.";
    row.legend = legend_item(kQuadColor, "quad") + legend_item(kTriangleColor, "triangle") +
                 legend_item(kPentagonColor, "pentagon") + legend_item(kOtherColor, "6 or more vertices");
    return row;
}

/// The faces of largest E(f) and the quads with scaled Jacobian <= 0.
PictureRow worst_row(const Report& report, const PolygonMesh& result, const std::vector<int>& worst, const PictureSetup& setup)
{
    const std::size_t nf = result.faces.size();
    const FaceMetrics& fm = report.faces;
    MeshStyle style = setup.base;
    style.polygon_edges = true;
    style.face_colors.assign(nf, kQuadColor);
    std::size_t inverted = 0;
    for (std::size_t f = 0; f < nf; ++f)
        if (fm.valence[f] == 4 && !(fm.scaled_jacobian[f] > 0.0)) {
            style.face_colors[f] = kInvertedColor;
            ++inverted;
        }
    for (int f : worst)
        style.face_colors[f] = kWorstColor;
    PictureRow row = render_row(result, style, setup.views);
    row.id = "worst";
    row.title = "Worst elements";
    row.caption = "The " + std::to_string(worst.size()) + " faces of largest E(f) (Section 6 rating) in red; " +
                  std::to_string(inverted) + " quads with scaled Jacobian <= 0 (inverted or non-convex) in magenta.";
    row.legend = legend_item(kWorstColor, "largest E(f)") + legend_item(kInvertedColor, "scaled Jacobian <= 0");
    return row;
}

/// The SVG histograms: E_q and scaled Jacobian of the quads, corner angles, vertex valences and face sizes.
std::string histograms(const Report& report, const PolygonMesh& result, const HtmlReportOptions& options)
{
    const std::size_t nf = result.faces.size();
    const FaceMetrics& fm = report.faces;
    std::vector<double> eq, sj;
    for (std::size_t f = 0; f < nf; ++f)
        if (fm.valence[f] == 4) {
            eq.push_back(fm.energy[f]);
            sj.push_back(fm.scaled_jacobian[f]);
        }
    const Distribution& eqd = report.quality.quad_energy;
    detail::HistogramSpec eq_spec;
    eq_spec.title = "E_q of the quads (equation 2)";
    eq_spec.x_label = "E_q (0 = square)";
    eq_spec.lo = std::min(0.0, eqd.min);
    eq_spec.hi = eqd.p99 > eq_spec.lo ? eqd.p99 : (eqd.max > eq_spec.lo ? eqd.max : eq_spec.lo + 1.0);
    eq_spec.bins = options.histogram_bins;
    eq_spec.markers = {{eqd.median, "median"}};
    detail::HistogramSpec sj_spec;
    sj_spec.title = "Scaled Jacobian of the quads (VERDICT)";
    sj_spec.x_label = "scaled Jacobian (1 = rectangle, <= 0 inverted or non-convex)";
    sj_spec.lo = -1.0;
    sj_spec.hi = 1.0;
    sj_spec.bins = options.histogram_bins;
    sj_spec.markers = {{0.0, "0"}};
    const std::array<std::vector<double>, 4> angles = corner_angles(result);
    detail::HistogramSpec angle_spec;
    angle_spec.title = "Corner angles";
    angle_spec.x_label = "degrees";
    angle_spec.lo = 0.0;
    angle_spec.hi = 180.0;
    angle_spec.bins = options.histogram_bins;
    angle_spec.markers = {{60.0, "60"}, {90.0, "90"}, {108.0, "108"}};
    std::string charts;
    charts += detail::svg_histogram(eq_spec, {{"quads", "#4a78b5", eq}});
    charts += detail::svg_histogram(sj_spec, {{"quads", "#4a78b5", sj}});
    charts += detail::svg_histogram(angle_spec, {{"quads", css_color(0.7 * kQuadColor), angles[1]},
                                                 {"triangles", css_color(kTriangleColor), angles[0]},
                                                 {"pentagons", css_color(kPentagonColor), angles[2]},
                                                 {"others", css_color(kOtherColor), angles[3]}});
    charts += detail::svg_bars("Vertex valences", "incident edges (4 is regular)", report.topology.vertex_valences, 4);
    charts += detail::svg_bars("Face sizes", "vertices per face (4 is a quad)", report.topology.face_sizes, 4);
    return charts;
}

/// The picture rows of the page.
std::string pictures_html(const std::vector<PictureRow>& rows, const HtmlReportOptions& options)
{
    std::string html;
    for (const PictureRow& row : rows) {
        html += "<h3>" + html_escape(row.title) + "</h3>\n<div class=\"row\" id=\"pictures-" + row.id + "\">";
        for (std::size_t k = 0; k < row.png.size(); ++k)
            html += "<img class=\"render\" width=\"" + std::to_string(options.image_width) + "\" height=\"" +
                    std::to_string(options.image_height) + "\" alt=\"" + html_escape(row.title) + ", view " +
                    std::to_string(k + 1) + "\" src=\"data:image/png;base64," + row.png[k] + "\">";
        html += "</div>\n<p class=\"note\">" + html_escape(row.caption) + (row.legend.empty() ? "" : "<br>") +
                row.legend + "</p>\n";
    }
    return html;
}

/// The interactive three.js view of the result's .glb, or a note where the page has none.
std::string viewer_html(const PolygonMesh& result, const Vec3& eye, const HtmlReportOptions& options)
{
    std::string html;
    const bool viewer = !options.result_glb.empty() && !options.viewer_scripts.empty();
    if (viewer) {
        html += "<p class=\"note\">The result's .glb (three.js; drag to rotate, scroll to zoom, right-drag to pan). "
                "<label><input type=\"checkbox\" id=\"viewer-edges\" checked> edges</label></p>\n"
                "<div id=\"viewer\" data-state=\"loading\"></div>\n";
        for (const std::string& js : options.viewer_scripts)
            html += "<script>\n" + script_safe(js) + "\n</script>\n";
        html += "<script>\nvar QUADMESH_GLB = \"" + base64(options.result_glb) + "\";\nvar QUADMESH_EDGES = \"" +
                base64(edge_positions(result)) + "\";\nvar QUADMESH_EYE = [" + format_number(eye.x(), 6) + ", " +
                format_number(eye.y(), 6) + ", " + format_number(eye.z(), 6) + "];\n" + kViewerScript + "</script>\n";
    } else {
        html += "<p class=\"note\" id=\"viewer\" data-state=\"absent\">" +
                html_escape(options.viewer_note.empty() ? "Not included." : options.viewer_note) + "</p>\n";
    }
    return html;
}

} // namespace

std::string html_report(const Report& report, const PolygonMesh& result, const PolygonMesh* input,
                        const HtmlReportOptions& options)
{
    check_report_inputs(report, result, input);
    const PictureSetup setup = picture_setup(result, input, options);
    std::vector<PictureRow> rows;
    const int steps = input ? 4 : 3;
    int step = 0;
    auto progress = [&] { report_progress(options.progress, "html pictures", static_cast<double>(++step) / steps); };
    report_progress(options.progress, "html pictures", 0.0);
    if (input) {
        rows.push_back(segmentation_row(result, *input, setup));
        progress();
    }
    rows.push_back(result_row(result, setup));
    progress();
    rows.push_back(face_types_row(result, setup));
    progress();
    const std::size_t nf = result.faces.size();
    const std::size_t worst_count = options.worst_faces ? options.worst_faces : std::max<std::size_t>(10, nf / 100);
    const std::vector<int> worst = worst_faces(report, worst_count);
    rows.push_back(worst_row(report, result, worst, setup));
    progress();
    const std::string charts = histograms(report, result, options);

    // The page.
    std::string html = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" +
                       html_escape(options.title) + "</title>\n";
    html += kStyle;
    html += kErrorHook;
    html += "</head><body>\n<h1>" + html_escape(options.title) + "</h1>\n<pre id=\"page-errors\"></pre>\n";
    if (!options.facts.empty()) {
        html += "<table class=\"facts\">\n";
        for (const auto& [name, value] : options.facts)
            html += fact_row(name, value);
        html += "</table>\n";
    }
    html += "<h2>Numbers</h2>\n" + summary_table(report);
    html += "<h2>Pictures</h2>\n<p class=\"note\">Software-rendered orthographic views (y up), chosen to show the "
            "most surface; every row uses the same three views.</p>\n";
    html += pictures_html(rows, options);
    html += "<h2>Histograms</h2>\n<div class=\"row\">" + charts + "</div>\n";
    html += "<h2>Worst elements</h2>\n" + worst_table(report, worst);

    html += "<h2>Interactive view</h2>\n";
    html += viewer_html(result, setup.eyes[0], options);
    html += "<h2>Full report</h2>\n<pre>" + html_escape(format_table(report)) + "</pre>\n";
    html += "<details><summary>JSON</summary><pre>" + html_escape(to_json(report)) + "</pre></details>\n";
    html += "</body></html>\n";
    return html;
}

} // namespace remesh::eval
