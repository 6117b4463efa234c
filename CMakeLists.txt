# Top-level build of the quad-dominant remeshing toolkit (Marinov & Kobbelt, "A Robust Two-Step Procedure for Quad-Dominant Remeshing").
cmake_minimum_required(VERSION 3.20)
project(remesh VERSION 0.1.0 LANGUAGES CXX)

set(REMESH_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(REMESH_TOP_LEVEL ON)
endif()

option(REMESH_BUILD_TOOLS "Build the quadmesh command-line tool" ${REMESH_TOP_LEVEL})
option(REMESH_BUILD_TESTS "Build the GoogleTest suite" ${REMESH_TOP_LEVEL})
option(REMESH_BUILD_BENCH "Build the Google Benchmark programs" ${REMESH_TOP_LEVEL})
option(REMESH_BUILD_EXAMPLES "Build the library example of the README (examples/minimal.cpp)" ${REMESH_TOP_LEVEL})
option(REMESH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(REMESH_BUILD_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; instruments every library)" OFF)
option(REMESH_CHECK_INVARIANTS "Every stage checks its output invariants (on by default in Debug builds)" OFF)

# The meshes of the tests, benchmarks and fuzz seeds (data/MANIFEST.tsv lists them); the scripts read the same folder
# from the environment variable REMESH_DATA_DIR.
set(REMESH_DATA_DIR "${PROJECT_SOURCE_DIR}/data" CACHE PATH "Folder with the test meshes and data/MANIFEST.tsv")
if(NOT EXISTS "${REMESH_DATA_DIR}/MANIFEST.tsv" OR NOT EXISTS "${REMESH_DATA_DIR}/fandisk.ply")
  # A build directory configured before the meshes moved into the repository (as PLY files) keeps the old folder.
  message(STATUS "REMESH_DATA_DIR: ${REMESH_DATA_DIR} has no MANIFEST.tsv and fandisk.ply; using ${PROJECT_SOURCE_DIR}/data")
  set(REMESH_DATA_DIR "${PROJECT_SOURCE_DIR}/data" CACHE PATH "Folder with the test meshes and data/MANIFEST.tsv" FORCE)
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # A unity translation unit includes the .cpp files, so GCC takes their anonymous namespaces for a header's.
  add_compile_options(-Wno-subobject-linkage)
endif()

if(REMESH_SANITIZE)
  # UBSan without its null and alignment checks, which make up a third of the sanitized build's compile time: a
  # null dereference still stops the run with ASan's stack trace, and Eigen asserts (on in this build) that its
  # fixed-size vectorizable objects are aligned.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=null,alignment -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(REMESH_BUILD_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
    -Wno-unknown-warning-option)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(RemeshDependencies)
include(RemeshPch)
include(RemeshPython)

add_subdirectory(libremesh)
add_subdirectory(evaluation)
if(REMESH_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(REMESH_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(REMESH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(REMESH_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# The Python module (python/), on by default when pybind11 and a Python with its headers are found. Never in the
# sanitized builds: an extension under ASan needs the ASan runtime preloaded into the interpreter (LD_PRELOAD)
# and reports the interpreter's own leaks, so the module and its tests are left out there.
set(remesh_python_default OFF)
if(REMESH_TOP_LEVEL AND NOT REMESH_SANITIZE AND NOT REMESH_BUILD_FUZZ)
  remesh_find_pybind11()
  set(remesh_python_default ${REMESH_PYTHON_FOUND})
endif()
option(REMESH_BUILD_PYTHON "Build the Python module quadmesh (pybind11, numpy)" ${remesh_python_default})
if(REMESH_BUILD_PYTHON AND (REMESH_SANITIZE OR REMESH_BUILD_FUZZ))
  message(STATUS "REMESH_BUILD_PYTHON: left out of the sanitized build")
elseif(REMESH_BUILD_PYTHON)
  if(NOT REMESH_PYTHON_FOUND)
    remesh_find_pybind11()
  endif()
  if(NOT REMESH_PYTHON_FOUND)
    message(FATAL_ERROR "REMESH_BUILD_PYTHON needs pybind11 and the Python headers (scripts/install-deps installs them)")
  endif()
  add_subdirectory(python)
endif()
if(REMESH_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# The install: libraries, headers, the quadmesh tool and a relocatable CMake package (every path relative to the
# prefix), so that another project can find_package(remesh) and link remesh::remesh; examples/consumer is one,
# built against the installed tree by the test Install.ConsumerBuildsAgainstTheMovedPackage.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
# The installed targets keep the names of the in-tree aliases: remesh::remesh, remesh::<stage>, remesh::evaluation.
foreach(target ${REMESH_STAGE_TARGETS})
  string(REGEX REPLACE "^remesh_" "" stage ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${stage})
endforeach()
set_target_properties(remesh_evaluation PROPERTIES EXPORT_NAME evaluation)
if(TARGET quadmesh)
  install(TARGETS quadmesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(TARGETS remesh ${REMESH_STAGE_TARGETS} remesh_evaluation EXPORT remeshTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY libremesh/include/remesh evaluation/include/remesh DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT remeshTargets NAMESPACE remesh:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/remesh)
configure_package_config_file(cmake/remeshConfig.cmake.in ${PROJECT_BINARY_DIR}/remeshConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/remesh)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/remeshConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/remeshConfig.cmake ${PROJECT_BINARY_DIR}/remeshConfigVersion.cmake
  cmake/RemeshOpenSubdiv.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/remesh)
