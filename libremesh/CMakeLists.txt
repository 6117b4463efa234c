# libremesh: one static library per stage of the paper (data flows one way down this list), and remesh::remesh over all of them.
set(REMESH_STAGE_TARGETS "" CACHE INTERNAL "")

# remesh_stage(NAME [DEPS public...] [PRIVATE_DEPS private...]): the library of libremesh/src/NAME/*.cpp.
function(remesh_stage name)
  cmake_parse_arguments(S "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
  if(NOT srcs)
    set(stub ${CMAKE_CURRENT_BINARY_DIR}/empty_${name}.cpp)
    file(WRITE ${stub} "// Empty translation unit of the stage ${name} (no sources yet).\n")
    set(srcs ${stub})
  endif()
  add_library(remesh_${name} STATIC ${srcs})
  add_library(remesh::${name} ALIAS remesh_${name})
  target_include_directories(remesh_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(remesh_${name} PUBLIC ${S_DEPS} PRIVATE ${S_PRIVATE_DEPS})
  target_compile_options(remesh_${name} PRIVATE -Wall -Wextra -Wno-maybe-uninitialized)
  if(name STREQUAL "core")
    remesh_use_pch(remesh_core)
  else()
    remesh_reuse_pch(remesh_${name} remesh_core)
  endif()
  set(REMESH_STAGE_TARGETS ${REMESH_STAGE_TARGETS} remesh_${name} CACHE INTERNAL "")
endfunction()

remesh_stage(core DEPS Eigen3::Eigen OpenMeshCore)
if(REMESH_CHECK_INVARIANTS)
  target_compile_definitions(remesh_core PUBLIC REMESH_CHECK_INVARIANTS=1)
else()
  target_compile_definitions(remesh_core PUBLIC $<$<CONFIG:Debug>:REMESH_CHECK_INVARIANTS=1>)
endif()
target_compile_definitions(remesh_core PUBLIC _USE_MATH_DEFINES)

remesh_stage(io DEPS remesh_core PRIVATE_DEPS TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
remesh_stage(segment DEPS remesh_core PRIVATE_DEPS TBB::tbb)
remesh_stage(boundary DEPS remesh_segment)
remesh_stage(param DEPS remesh_boundary PRIVATE_DEPS TBB::tbb)
remesh_stage(candidates DEPS remesh_param PRIVATE_DEPS TBB::tbb)
remesh_stage(selection DEPS remesh_candidates PRIVATE_DEPS TBB::tbb)
remesh_stage(meshing DEPS remesh_selection)
remesh_stage(compose DEPS remesh_meshing remesh_repair PRIVATE_DEPS TBB::tbb remesh_evaluation)
remesh_stage(subdiv DEPS remesh_core PRIVATE_DEPS OpenSubdiv::osdCPU)

# The repair of input meshes is the library's one CGAL translation unit (CGAL is header-only, GPL and slow to
# compile); it gets no shared precompiled header, since CGAL adds compile flags of its own.
find_package(CGAL 5.5 REQUIRED)
include(CGAL_Eigen3_support)
add_library(remesh_repair STATIC ${CMAKE_CURRENT_SOURCE_DIR}/src/repair/repair.cpp)
add_library(remesh::repair ALIAS remesh_repair)
target_include_directories(remesh_repair PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(remesh_repair PUBLIC remesh_io PRIVATE CGAL::CGAL CGAL::Eigen3_support)
target_compile_options(remesh_repair PRIVATE -Wall -Wextra -Wno-maybe-uninitialized)
set_target_properties(remesh_repair PROPERTIES UNITY_BUILD OFF)
set(REMESH_STAGE_TARGETS ${REMESH_STAGE_TARGETS} remesh_repair CACHE INTERNAL "")

add_library(remesh INTERFACE)
add_library(remesh::remesh ALIAS remesh)
# remesh::remesh is everything <remesh/remesh.h> offers: the stages, repair, I/O, subdivision and the evaluation.
target_link_libraries(remesh INTERFACE remesh_compose remesh_repair remesh_io remesh_subdiv remesh_evaluation)
