// libFuzzer target: the binary STL reader: the input as is, and with its facet count fixed to its length so the binary decoder always runs.
#include "fuzz_common.h"

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    remesh::fuzz::check_reader(bytes, "stl");
    if (size < 84)
        return 0;
    // A binary STL is 84 header bytes then 50 per facet: cut to whole facets and write their count.
    const std::size_t facets = (size - 84) / 50;
    std::string fixed(bytes.substr(0, 84 + 50 * facets));
    const auto n = static_cast<std::uint32_t>(facets);
    const unsigned char le[4] = {static_cast<unsigned char>(n), static_cast<unsigned char>(n >> 8),
                                 static_cast<unsigned char>(n >> 16), static_cast<unsigned char>(n >> 24)};
    std::memcpy(fixed.data() + 80, le, 4);
    remesh::fuzz::check_reader(fixed, "stl");
    return 0;
}
