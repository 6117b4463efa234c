// Line and token scanning with line numbers and strict number parsing, and a cursor over text with binary blocks, shared by the text-format readers.
#pragma once

#include "remesh/core/errors.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <cstring>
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

/// Reads a file of whitespace-separated tokens with blocks of raw binary values between them (Gmsh MSH, legacy
/// VTK): errors name the line of the token (lines counted by the newline bytes before it, binary ones included)
/// or the byte of a binary value.
class DataCursor {
public:
    DataCursor(std::string_view bytes, std::string path) : bytes_(bytes), path_(std::move(path)) {}

    /// The next token (empty at the end of the file).
    std::string_view token()
    {
        while (pos_ < bytes_.size() && (is_space(bytes_[pos_]) || bytes_[pos_] == '\n'))
            ++pos_;
        start_ = pos_;
        in_binary_ = false;
        while (pos_ < bytes_.size() && !is_space(bytes_[pos_]) && bytes_[pos_] != '\n')
            ++pos_;
        return bytes_.substr(start_, pos_ - start_);
    }
    /// The next token, which must be there.
    std::string_view required(const std::string& expected)
    {
        const std::string_view t = token();
        if (t.empty())
            fail("truncated file: expected " + expected);
        return t;
    }
    /// The rest of the current line and the newline (for a title, a name).
    std::string_view rest_of_line()
    {
        start_ = pos_;
        in_binary_ = false;
        const std::size_t end = std::min(bytes_.find('\n', pos_), bytes_.size());
        pos_ = std::min(end + 1, bytes_.size());
        return bytes_.substr(start_, end - start_);
    }
    std::int64_t integer(const std::string& expected)
    {
        const std::string_view t = required(expected);
        std::int64_t v = 0;
        if (!parse_integer(t, v))
            fail("malformed " + expected + " " + detail::quoted(t));
        return v;
    }
    double real(const std::string& expected)
    {
        const std::string_view t = required(expected);
        double v = 0;
        if (!parse_double(t, v))
            fail("malformed " + expected + " " + detail::quoted(t));
        return v;
    }
    /// A raw binary value of type T in the given byte order.
    template <class T>
    T binary(bool big_endian, const char* expected)
    {
        if (bytes_.size() - pos_ < sizeof(T))
            throw IoError(path_ + ": byte " + std::to_string(pos_) + ": truncated file: the binary data ends before " +
                          expected);
        unsigned char raw[sizeof(T)];
        std::memcpy(raw, bytes_.data() + pos_, sizeof(T));
        if (big_endian != (std::endian::native == std::endian::big))
            std::reverse(raw, raw + sizeof(T));
        start_ = pos_;
        in_binary_ = true;
        pos_ += sizeof(T);
        T v;
        std::memcpy(&v, raw, sizeof(T));
        return v;
    }
    /// Skips the one newline that ends the line before binary data (and the blanks before it).
    void skip_line_end()
    {
        while (pos_ < bytes_.size() && is_space(bytes_[pos_]))
            ++pos_;
        if (pos_ < bytes_.size() && bytes_[pos_] == '\n')
            ++pos_;
    }
    std::size_t remaining_bytes() const { return bytes_.size() - pos_; }
    const std::string& path() const { return path_; }

    /// Fails naming the line of the last token, or the byte of the last binary value.
    [[noreturn]] void fail(const std::string& message) const
    {
        if (in_binary_)
            throw IoError(path_ + ": byte " + std::to_string(start_) + ": " + message);
        const auto line = std::count(bytes_.begin(), bytes_.begin() + static_cast<std::ptrdiff_t>(start_), '\n') + 1;
        throw IoError(path_ + ":" + std::to_string(line) + ": " + message);
    }

private:
    std::string_view bytes_;
    std::string path_;
    std::size_t pos_ = 0, start_ = 0;
    bool in_binary_ = false;
};

} // namespace remesh::io::detail
