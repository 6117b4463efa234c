// Line and token scanning with line numbers and strict number parsing, shared by the text-format readers.
#pragma once

#include "remesh/core/errors.h"

#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

namespace remesh::io::detail {

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

/// Splits off the next whitespace-separated token of rest (empty when none is left).
inline std::string_view next_token(std::string_view& rest)
{
    std::size_t b = 0;
    while (b < rest.size() && is_space(rest[b]))
        ++b;
    std::size_t e = b;
    while (e < rest.size() && !is_space(rest[e]))
        ++e;
    const std::string_view token = rest.substr(b, e - b);
    rest.remove_prefix(e);
    return token;
}

/// Walks the lines of a text, counting them from 1, so errors can name the line.
class LineScanner {
public:
    LineScanner(std::string_view text, std::string path) : text_(text), path_(std::move(path)) {}

    /// Moves to the next line; false at the end of the text.
    bool next_line()
    {
        if (pos_ >= text_.size())
            return false;
        const std::size_t end = text_.find('\n', pos_);
        const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
        line_ = text_.substr(pos_, stop - pos_);
        pos_ = stop + 1;
        ++number_;
        return true;
    }
    std::string_view line() const { return line_; }
    int line_number() const { return number_; }
    const std::string& path() const { return path_; }
    /// Bytes not yet scanned (after the current line).
    std::size_t remaining_bytes() const { return pos_ >= text_.size() ? 0 : text_.size() - pos_; }
    std::size_t offset() const { return pos_; }

    [[noreturn]] void fail(const std::string& message) const
    {
        throw IoError(path_ + ":" + std::to_string(number_) + ": " + message);
    }

private:
    std::string_view text_;
    std::string path_;
    std::string_view line_;
    std::size_t pos_ = 0;
    int number_ = 0;
};

/// Parses a whole token as a double (NaN and infinities accepted: validation reports them); false if malformed.
inline bool parse_double(std::string_view token, double& value)
{
    if (!token.empty() && token.front() == '+')
        token.remove_prefix(1);
    if (token.empty())
        return false;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec == std::errc::result_out_of_range && ptr == token.data() + token.size()) {
        value = std::strtod(std::string(token).c_str(), nullptr); // overflow to inf, underflow to 0 or a denormal
        return true;
    }
    return ec == std::errc() && ptr == token.data() + token.size();
}

/// Parses a whole token as a 64-bit integer; false if malformed or out of range.
inline bool parse_integer(std::string_view token, std::int64_t& value)
{
    if (!token.empty() && token.front() == '+')
        token.remove_prefix(1);
    if (token.empty())
        return false;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    return ec == std::errc() && ptr == token.data() + token.size();
}

inline std::string quoted(std::string_view token)
{
    constexpr std::size_t kMax = 40;
    std::string s(token.substr(0, kMax));
    for (char& c : s)
        if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126)
            c = '?';
    return "'" + s + (token.size() > kMax ? "...'" : "'");
}

} // namespace remesh::io::detail
