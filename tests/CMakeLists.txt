# Test suite: one GoogleTest executable per stage folder (tests/<stage>/*.cpp -> test_<stage>), registered with CTest.
find_package(GTest REQUIRED CONFIG)
include(GoogleTest)
set(REMESH_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Folder with the shared test meshes")
file(GLOB STAGE_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${STAGE_DIRS})
  if(IS_DIRECTORY ${dir} AND NOT dir MATCHES "/support$")
    get_filename_component(stage ${dir} NAME)
    file(GLOB STAGE_TESTS CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(STAGE_TESTS)
      add_executable(test_${stage} ${STAGE_TESTS})
      target_include_directories(test_${stage} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
      target_link_libraries(test_${stage} PRIVATE remesh remesh_evaluation GTest::gtest_main GTest::gmock)
      target_compile_definitions(test_${stage} PRIVATE
        REMESH_DATA_DIR="${REMESH_DATA_DIR}"
        REMESH_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples"
        REMESH_QUADMESH_EXE="$<TARGET_FILE:quadmesh>")
      if(TARGET quadmesh)
        add_dependencies(test_${stage} quadmesh)
      endif()
      gtest_discover_tests(test_${stage} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
    endif()
  endif()
endforeach()
