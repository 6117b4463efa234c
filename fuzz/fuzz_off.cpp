// libFuzzer target: the OFF reader on arbitrary bytes (only IoError may escape; results checked by fuzz_common.h).
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    remesh::fuzz::check_reader(std::string_view(reinterpret_cast<const char*>(data), size), "off");
    return 0;
}
