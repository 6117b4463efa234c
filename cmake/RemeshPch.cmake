# Precompiled headers: the heavy third-party headers (Eigen, OpenMesh, GoogleTest, CLI11) are parsed once per
# target instead of once per translation unit; this roughly halves the clean build time on 2 cores.
# REMESH_PCH=OFF builds without them (e.g. to check that every file includes what it uses).
option(REMESH_PCH "Precompile the third-party headers of each target" ON)

set(REMESH_PCH_HEADERS
  <algorithm> <array> <cmath> <numbers> <string> <unordered_map> <vector>
  <Eigen/Core> <Eigen/Geometry> <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>)

# remesh_use_pch(TARGET [extra headers...])
function(remesh_use_pch target)
  if(REMESH_PCH)
    target_precompile_headers(${target} PRIVATE ${REMESH_PCH_HEADERS} ${ARGN})
  endif()
endfunction()
