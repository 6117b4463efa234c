# Precompiled headers: the heavy third-party headers (Eigen, OpenMesh, GoogleTest, CLI11) are parsed once per
# target instead of once per translation unit; this roughly halves the clean build time on 2 cores.
# REMESH_PCH=OFF builds without them (e.g. to check that every file includes what it uses).
option(REMESH_PCH "Precompile the third-party headers of each target" ON)

set(REMESH_PCH_HEADERS
  <algorithm> <array> <cmath> <numbers> <string> <unordered_map> <vector>
  <Eigen/Core> <Eigen/Geometry> <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>)

# remesh_use_pch(TARGET [extra headers...]): TARGET compiles its own precompiled header.
function(remesh_use_pch target)
  if(REMESH_PCH)
    target_precompile_headers(${target} PRIVATE ${REMESH_PCH_HEADERS} ${ARGN})
  endif()
endfunction()

# remesh_reuse_pch(TARGET FROM): TARGET uses the precompiled header of FROM, which must be compiled with the same
# flags and definitions (the stage libraries share one, the test executables another). Each header costs 10-15 s
# of CPU, as much as a unity translation unit, so sharing them matters more than precompiling them.
function(remesh_reuse_pch target from)
  if(REMESH_PCH)
    target_precompile_headers(${target} REUSE_FROM ${from})
  endif()
endfunction()
