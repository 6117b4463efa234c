# The README's library example, built and run by the test suite so that it keeps compiling and working; and
# examples/consumer, a separate project built against the installed package (not part of this build).
add_executable(example_minimal minimal.cpp)
target_link_libraries(example_minimal PRIVATE remesh remesh_evaluation)
if(REMESH_BUILD_TESTS)
  add_test(NAME Example.MinimalRemeshesTheSample
    COMMAND example_minimal ${PROJECT_SOURCE_DIR}/samples/fandisk.obj ${CMAKE_CURRENT_BINARY_DIR}/fandisk_quads.obj)
  # It prints the face count, the share of quads and the distance; most faces of the fandisk at 5% are quads.
  set_tests_properties(Example.MinimalRemeshesTheSample PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "^[0-9]+ faces, (9[0-9]|8[0-9]|100)(\\.[0-9]+)?% quads, Hausdorff distance [0-9.e-]+% of the diagonal")
  add_test(NAME Example.ReadmeShowsMinimalCpp COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
    -DEXAMPLE=${CMAKE_CURRENT_SOURCE_DIR}/minimal.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/readme-example.cmake)
  # cmake --install into a folder, move the folder, build examples/consumer against it and run it.
  set(consumer_link_flags "")
  if(REMESH_SANITIZE)
    set(consumer_link_flags "-fsanitize=address,undefined") # the installed static libraries are instrumented
  endif()
  add_test(NAME Install.ConsumerBuildsAgainstTheMovedPackage
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test -DSAMPLE=${PROJECT_SOURCE_DIR}/samples/fandisk.obj
      -DGENERATOR=${CMAKE_GENERATOR} -DLINKER_FLAGS=${consumer_link_flags}
      -P ${PROJECT_SOURCE_DIR}/examples/consumer/test-install.cmake)
  set_tests_properties(Install.ConsumerBuildsAgainstTheMovedPackage PROPERTIES TIMEOUT 900)
endif()
