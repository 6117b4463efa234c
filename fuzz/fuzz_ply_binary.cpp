// libFuzzer target: the PLY reader seeded with binary files, each input read as is and with its byte order swapped.
#include "fuzz_common.h"

// The input is read as is (header mutations included), and once more with its format line forced to the
// other binary byte order, so that both decoders see every body the fuzzer makes.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    remesh::fuzz::check_reader(bytes, "ply");
    constexpr std::string_view little = "binary_little_endian", big = "binary_big_endian";
    std::string other(bytes);
    if (const auto at = other.find(little); at != std::string::npos && at < 256)
        other.replace(at, little.size(), big);
    else if (const auto at2 = other.find(big); at2 != std::string::npos && at2 < 256)
        other.replace(at2, big.size(), little);
    else
        return 0;
    remesh::fuzz::check_reader(other, "ply");
    return 0;
}
