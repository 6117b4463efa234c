# Benchmarks: every bench/<name>.cpp becomes bin/bench_<name> (plain programs that print their timings); cgal_*.cpp also link CGAL.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE remesh remesh_evaluation)
  target_compile_definitions(bench_${name} PRIVATE REMESH_DATA_DIR="${REMESH_DATA_DIR}")
  if(name MATCHES "^cgal_")
    find_package(CGAL 5.5 REQUIRED)
    include(${CGAL_MODULES_DIR}/CGAL_Eigen3_support.cmake) # by path: a second find_package(CGAL) does not extend CMAKE_MODULE_PATH
    target_link_libraries(bench_${name} PRIVATE CGAL::CGAL CGAL::Eigen3_support)
  endif()
endforeach()
