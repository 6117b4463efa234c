// libFuzzer target: the legacy VTK reader (POLYDATA and UNSTRUCTURED_GRID, ascii and binary) on arbitrary bytes (only IoError may escape; results checked by fuzz_common.h, round trips through OBJ or PLY and VTK).
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    remesh::fuzz::check_reader(remesh::fuzz::as_bytes(data, size), "vtk", true);
    return 0;
}
