# libFuzzer targets for the mesh readers, the validation and the whole remesh path (clang only: -DREMESH_BUILD_FUZZ=ON, see scripts/fuzz).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "REMESH_BUILD_FUZZ needs clang with libFuzzer (configure with CC=clang CXX=clang++)")
endif()

set(REMESH_FUZZ_TARGETS obj off ply_ascii ply_binary stl_ascii stl_binary msh vtk inp check)
foreach(name ${REMESH_FUZZ_TARGETS})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  # The writers' private header is needed for the round-trip oracle.
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/libremesh/src)
  target_link_libraries(fuzz_${name} PRIVATE remesh_io)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()

# The check target also runs the CGAL repair stage on what it reads.
target_link_libraries(fuzz_check PRIVATE remesh_repair)

# The whole remesh path on fuzzed OBJ input (slow per input: remesh runs every stage).
add_executable(fuzz_remesh fuzz_remesh.cpp)
target_include_directories(fuzz_remesh PRIVATE ${PROJECT_SOURCE_DIR}/libremesh/src)
target_link_libraries(fuzz_remesh PRIVATE remesh remesh_io)
target_link_options(fuzz_remesh PRIVATE -fsanitize=fuzzer)

# Writes the seed corpora (every format) from the meshes of data/: small ones whole, slices of large ones.
add_executable(fuzz_make_corpus make_corpus.cpp)
target_include_directories(fuzz_make_corpus PRIVATE ${PROJECT_SOURCE_DIR}/libremesh/src)
target_link_libraries(fuzz_make_corpus PRIVATE remesh_io)
add_custom_target(fuzz_all DEPENDS fuzz_make_corpus)
foreach(name ${REMESH_FUZZ_TARGETS} remesh)
  add_dependencies(fuzz_all fuzz_${name})
endforeach()
