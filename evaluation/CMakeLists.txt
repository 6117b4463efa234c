# remesh_evaluation: metrics of a remeshing result (Table 1 columns, element quality, CGAL AABB distances); the only target that links CGAL.
find_package(CGAL 5.5 REQUIRED)
find_package(ZLIB REQUIRED) # PNG pictures of the HTML report
file(GLOB_RECURSE EVAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(remesh_evaluation ${EVAL_SOURCES})
add_library(remesh::evaluation ALIAS remesh_evaluation)
target_include_directories(remesh_evaluation PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(remesh_evaluation PUBLIC remesh_core PRIVATE CGAL::CGAL TBB::tbb nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_compile_options(remesh_evaluation PRIVATE -Wall -Wextra -Wno-maybe-uninitialized)
remesh_use_pch(remesh_evaluation)
