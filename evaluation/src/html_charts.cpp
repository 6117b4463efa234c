// Inline SVG charts and HTML text helpers of the HTML report (histograms of element quality, valence bars).
#include "html_charts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace remesh::eval::detail {

namespace {

constexpr double kWidth = 380, kHeight = 220;
constexpr double kLeft = 46, kRight = 12, kTop = 38, kBottom = 40;

std::string fixed(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

std::string svg_open(const std::string& title)
{
    return "<svg class=\"chart\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fixed(kWidth) + "\" height=\"" +
           fixed(kHeight) + "\" viewBox=\"0 0 " + fixed(kWidth) + " " + fixed(kHeight) + "\" role=\"img\">" +
           "<title>" + html_escape(title) + "</title><text x=\"" + fixed(kLeft) +
           "\" y=\"16\" class=\"chart-title\">" + html_escape(title) + "</text>";
}

/// Axes, the y scale (0 and the largest count) and the x label.
std::string svg_frame(std::size_t max_count, const std::string& x_label)
{
    const double x0 = kLeft, x1 = kWidth - kRight, y0 = kHeight - kBottom, y1 = kTop;
    std::string s = "<path class=\"axis\" d=\"M" + fixed(x0) + " " + fixed(y1) + "V" + fixed(y0) + "H" + fixed(x1) +
                    "\"/>";
    s += "<text class=\"tick\" x=\"" + fixed(x0 - 4) + "\" y=\"" + fixed(y0) + "\" text-anchor=\"end\">0</text>";
    s += "<text class=\"tick\" x=\"" + fixed(x0 - 4) + "\" y=\"" + fixed(y1 + 8) + "\" text-anchor=\"end\">" +
         std::to_string(max_count) + "</text>";
    s += "<text class=\"tick\" x=\"" + fixed(0.5 * (x0 + x1)) + "\" y=\"" + fixed(kHeight - 6) +
         "\" text-anchor=\"middle\">" + html_escape(x_label) + "</text>";
    return s;
}

} // namespace

std::string html_escape(std::string_view text)
{
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&#39;"; break;
        default: out += c;
        }
    }
    return out;
}

std::string css_color(const Vec3& rgb)
{
    char buf[8];
    auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(rgb.x()), byte(rgb.y()), byte(rgb.z()));
    return buf;
}

std::string format_number(double v, int digits)
{
    if (!std::isfinite(v))
        return "-";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

std::string svg_histogram(const HistogramSpec& spec, const std::vector<ChartSeries>& series)
{
    const int bins = std::max(spec.bins, 1);
    const double lo = spec.lo, hi = spec.hi > spec.lo ? spec.hi : spec.lo + 1.0;
    std::vector<std::vector<std::size_t>> counts(series.size(), std::vector<std::size_t>(bins, 0));
    std::size_t below = 0, above = 0, not_finite = 0;
    for (std::size_t s = 0; s < series.size(); ++s) {
        for (double v : series[s].values) {
            if (!std::isfinite(v)) {
                ++not_finite;
                continue;
            }
            below += v < lo;
            above += v > hi;
            const double t = (v - lo) / (hi - lo) * bins;
            const int b = static_cast<int>(std::clamp(std::floor(t), 0.0, static_cast<double>(bins - 1)));
            ++counts[s][b];
        }
    }
    std::size_t max_count = 1;
    for (int b = 0; b < bins; ++b) {
        std::size_t sum = 0;
        for (const auto& c : counts)
            sum += c[b];
        max_count = std::max(max_count, sum);
    }
    const double x0 = kLeft, x1 = kWidth - kRight, y0 = kHeight - kBottom, y1 = kTop;
    const double bw = (x1 - x0) / bins;
    auto x_of = [&](double v) { return x0 + (v - lo) / (hi - lo) * (x1 - x0); };
    std::string s = svg_open(spec.title) + svg_frame(max_count, spec.x_label);
    for (int b = 0; b < bins; ++b) {
        double base = y0;
        for (std::size_t k = 0; k < series.size(); ++k) {
            if (!counts[k][b])
                continue;
            const double h = (y0 - y1) * static_cast<double>(counts[k][b]) / static_cast<double>(max_count);
            s += "<rect x=\"" + fixed(x0 + b * bw + 0.5) + "\" y=\"" + fixed(base - h) + "\" width=\"" +
                 fixed(std::max(bw - 1.0, 0.5)) + "\" height=\"" + fixed(h) + "\" fill=\"" + series[k].color +
                 "\"><title>" + html_escape(series[k].name) + ": " + std::to_string(counts[k][b]) + "</title></rect>";
            base -= h;
        }
    }
    for (double tick : {lo, 0.5 * (lo + hi), hi})
        s += "<text class=\"tick\" x=\"" + fixed(x_of(tick)) + "\" y=\"" + fixed(y0 + 13) +
             "\" text-anchor=\"middle\">" + format_number(tick) + "</text>";
    for (const auto& [v, label] : spec.markers) {
        if (v < lo || v > hi)
            continue;
        s += "<path class=\"marker\" d=\"M" + fixed(x_of(v)) + " " + fixed(y0) + "V" + fixed(y1) + "\"/>";
        s += "<text class=\"tick\" x=\"" + fixed(x_of(v) + 3) + "\" y=\"" + fixed(y1 + 8) + "\">" +
             html_escape(label) + "</text>";
    }
    // Legend (several series) and what the bars leave out.
    double lx = kLeft;
    for (std::size_t k = 0; k < series.size() && series.size() > 1; ++k) {
        s += "<rect x=\"" + fixed(lx) + "\" y=\"20\" width=\"9\" height=\"9\" fill=\"" + series[k].color + "\"/>";
        s += "<text class=\"tick\" x=\"" + fixed(lx + 12) + "\" y=\"28\">" + html_escape(series[k].name) + "</text>";
        lx += 22.0 + 5.8 * static_cast<double>(series[k].name.size());
    }
    std::string note;
    if (below)
        note += std::to_string(below) + " below " + format_number(lo) + " in the first bin; ";
    if (above)
        note += std::to_string(above) + " above " + format_number(hi) + " in the last bin; ";
    if (not_finite)
        note += std::to_string(not_finite) + " not finite (not drawn); ";
    if (!note.empty()) {
        note.resize(note.size() - 2);
        s += "<text class=\"note-text\" x=\"" + fixed(kWidth - kRight) +
             "\" y=\"28\" text-anchor=\"end\">" + html_escape(note) + "</text>";
    }
    return s + "</svg>";
}

std::string svg_bars(const std::string& title, const std::string& x_label, const std::map<int, std::size_t>& counts,
                     int ideal)
{
    std::size_t max_count = 1;
    for (const auto& [k, n] : counts)
        max_count = std::max(max_count, n);
    const double x0 = kLeft, x1 = kWidth - kRight, y0 = kHeight - kBottom, y1 = kTop;
    std::string s = svg_open(title) + svg_frame(max_count, x_label);
    if (counts.empty())
        return s + "</svg>";
    const int first = counts.begin()->first, last = counts.rbegin()->first;
    const int slots = last - first + 1;
    const double bw = (x1 - x0) / slots;
    for (const auto& [k, n] : counts) {
        const double x = x0 + (k - first) * bw;
        const double h = (y0 - y1) * static_cast<double>(n) / static_cast<double>(max_count);
        s += "<rect x=\"" + fixed(x + 0.15 * bw) + "\" y=\"" + fixed(y0 - h) + "\" width=\"" + fixed(0.7 * bw) +
             "\" height=\"" + fixed(h) + "\" fill=\"" + (k == ideal ? "#3a7d44" : "#8c8c8c") + "\"><title>" +
             std::to_string(k) + ": " + std::to_string(n) + "</title></rect>";
        s += "<text class=\"tick\" x=\"" + fixed(x + 0.5 * bw) + "\" y=\"" + fixed(y0 + 13) +
             "\" text-anchor=\"middle\">" + std::to_string(k) + "</text>";
        if (n)
            s += "<text class=\"tick\" x=\"" + fixed(x + 0.5 * bw) + "\" y=\"" + fixed(y0 - h - 3) +
                 "\" text-anchor=\"middle\">" + std::to_string(n) + "</text>";
    }
    return s + "</svg>";
}

} // namespace remesh::eval::detail
