// Appending numbers to text with exact round-trip formatting, shared by the text-format writers.
#pragma once

#include "remesh/core/mesh.h"

#include <charconv>
#include <string>
#include <vector>

namespace remesh::io::detail {

/// Appends the shortest decimal text that reads back as exactly the same double.
inline void append_number(std::string& out, double value)
{
    char buffer[32];
    const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, ec == std::errc() ? ptr : buffer);
}

/// Appends value in at most `width` characters (a reader with fixed field widths, such as CalculiX's 20): the
/// shortest exact text when it fits, else the most significant digits that fit.
inline void append_number_within(std::string& out, double value, int width)
{
    char buffer[32];
    std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, value);
    for (int digits = 17; r.ec == std::errc() && r.ptr - buffer > width && digits > 1; --digits)
        r = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, digits);
    out.append(buffer, r.ec == std::errc() ? r.ptr : buffer);
}

inline void append_number(std::string& out, long long value)
{
    char buffer[24];
    const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, ec == std::errc() ? ptr : buffer);
}

inline void append_number(std::string& out, int value) { append_number(out, static_cast<long long>(value)); }
inline void append_number(std::string& out, std::size_t value) { append_number(out, static_cast<long long>(value)); }

/// Appends an element line of the FEM formats: its id, then its vertices numbered from 1, each after separator.
inline void append_element_line(std::string& out, std::size_t id, const std::vector<int>& vertices,
                                const char* separator)
{
    append_number(out, static_cast<long long>(id));
    for (int v : vertices) {
        out += separator;
        append_number(out, v + 1);
    }
    out += '\n';
}

/// Appends the three coordinates of p separated by spaces.
inline void append_point(std::string& out, const Vec3& p)
{
    append_number(out, p.x());
    out += ' ';
    append_number(out, p.y());
    out += ' ';
    append_number(out, p.z());
}

} // namespace remesh::io::detail
