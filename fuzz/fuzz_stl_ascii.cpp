// libFuzzer target: the STL reader on arbitrary bytes, seeded with ascii files (only IoError may escape).
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    remesh::fuzz::check_reader(std::string_view(reinterpret_cast<const char*>(data), size), "stl");
    return 0;
}
