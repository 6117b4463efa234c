# The README's library example, built and run by the test suite so that it keeps compiling and working.
add_executable(example_minimal minimal.cpp)
target_link_libraries(example_minimal PRIVATE remesh remesh_evaluation)
if(REMESH_BUILD_TESTS)
  add_test(NAME Example.MinimalRemeshesTheSample
    COMMAND example_minimal ${PROJECT_SOURCE_DIR}/samples/fandisk.obj ${CMAKE_CURRENT_BINARY_DIR}/fandisk_quads.obj)
  # It prints the face count, the share of quads and the distance; most faces of the fandisk at 5% are quads.
  set_tests_properties(Example.MinimalRemeshesTheSample PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "^[0-9]+ faces, (9[0-9]|8[0-9]|100)(\\.[0-9]+)?% quads, Hausdorff distance [0-9.e-]+% of the diagonal")
endif()
