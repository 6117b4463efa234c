// Helpers of the reader tests: binary values appended in a chosen byte order, and the message of a reader's IoError.
#pragma once

#include "remesh/core/errors.h"
#include "remesh/io/io.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <string>
#include <string_view>

namespace remesh::test {

/// Appends the bytes of a value in the given byte order.
template <class T>
void put(std::string& out, T value, bool big_endian = false)
{
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if (big_endian != (std::endian::native == std::endian::big))
        std::reverse(raw, raw + sizeof(T));
    out.append(raw, sizeof(T));
}

/// The message of the IoError that reading the bytes throws ("" if none is thrown).
inline std::string io_error(std::string_view bytes, std::string_view extension, const std::string& name = "test")
{
    try {
        io::read_mesh_from_bytes(bytes, extension, name);
    } catch (const IoError& e) {
        return e.what();
    }
    return "";
}

} // namespace remesh::test
