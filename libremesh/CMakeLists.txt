# libremesh: the remeshing library, one folder per stage of the paper (core, io, segment, boundary, param, candidates, selection, meshing, compose, subdiv).
file(GLOB_RECURSE REMESH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE REMESH_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/remesh/*.h)
add_library(remesh ${REMESH_SOURCES} ${REMESH_HEADERS})
add_library(remesh::remesh ALIAS remesh)
target_include_directories(remesh PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(remesh PUBLIC Eigen3::Eigen OpenMeshCore TBB::tbb
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json OpenSubdiv::osdCPU)
target_compile_definitions(remesh PUBLIC _USE_MATH_DEFINES)
if(REMESH_CHECK_INVARIANTS)
  target_compile_definitions(remesh PUBLIC REMESH_CHECK_INVARIANTS=1)
else()
  target_compile_definitions(remesh PUBLIC $<$<CONFIG:Debug>:REMESH_CHECK_INVARIANTS=1>)
endif()
target_compile_options(remesh PRIVATE -Wall -Wextra -Wno-maybe-uninitialized)
