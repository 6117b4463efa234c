// Inline SVG charts and HTML text helpers of the HTML report (histograms of element quality, valence bars).
#pragma once

#include "remesh/core/mesh.h"

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace remesh::eval::detail {

/// One stacked series of a histogram.
struct ChartSeries {
    std::string name;
    std::string color;          ///< CSS color
    std::vector<double> values; ///< non-finite values are not drawn (but counted in a note)
};

struct HistogramSpec {
    std::string title, x_label;
    double lo = 0.0, hi = 1.0;  ///< values outside go to the first or last bin (counted in a note)
    int bins = 36;
    std::vector<std::pair<double, std::string>> markers; ///< dashed vertical lines (ideal values)
};

/// A stacked histogram of the series as an <svg> element.
std::string svg_histogram(const HistogramSpec& spec, const std::vector<ChartSeries>& series);

/// Bars of an integer histogram (value -> count), the bar at `ideal` drawn in a second color.
std::string svg_bars(const std::string& title, const std::string& x_label, const std::map<int, std::size_t>& counts,
                     int ideal);

/// Text with &, <, >, " and ' escaped for HTML content and attributes.
std::string html_escape(std::string_view text);

/// "#rrggbb" of an RGB color in [0, 1].
std::string css_color(const Vec3& rgb);

/// A number with `digits` significant digits ("-" for non-finite values).
std::string format_number(double v, int digits = 3);

} // namespace remesh::eval::detail
