# Test suite: one GoogleTest executable per folder (tests/<stage>/*.cpp -> test_<stage>), linking only that stage's library.
find_package(GTest REQUIRED CONFIG)
include(GoogleTest)

# tests/fem runs CalculiX (ccx) and Gmsh, which scripts/install-deps installs; where one is missing at configure
# time its tests skip (GTEST_SKIP) and CMake says so.
function(remesh_fem_programs target)
  foreach(program ccx gmsh)
    string(TOUPPER ${program} name)
    find_program(REMESH_${name}_PROGRAM ${program})
    if(REMESH_${name}_PROGRAM)
      target_compile_definitions(${target} PRIVATE REMESH_${name}_EXE="${REMESH_${name}_PROGRAM}")
    else()
      message(WARNING "${program} not found: the tests of tests/fem that need it skip (scripts/install-deps installs it)")
      target_compile_definitions(${target} PRIVATE REMESH_${name}_EXE="")
    endif()
  endforeach()
endfunction()

file(GLOB STAGE_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${STAGE_DIRS})
  if(IS_DIRECTORY ${dir} AND NOT dir MATCHES "/support$")
    get_filename_component(stage ${dir} NAME)
    file(GLOB STAGE_TESTS CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(STAGE_TESTS)
      add_executable(test_${stage} ${STAGE_TESTS})
      target_include_directories(test_${stage} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
      if(stage STREQUAL "evaluation")
        target_link_libraries(test_${stage} PRIVATE remesh_evaluation)
      elseif(TARGET remesh_${stage})
        target_link_libraries(test_${stage} PRIVATE remesh_${stage})
      else() # end-to-end folders (e.g. tools): everything
        target_link_libraries(test_${stage} PRIVATE remesh remesh_evaluation)
        if(TARGET quadmesh)
          add_dependencies(test_${stage} quadmesh)
        endif()
      endif()
      target_link_libraries(test_${stage} PRIVATE remesh_io GTest::gtest_main GTest::gmock)
      target_compile_definitions(test_${stage} PRIVATE
        REMESH_DATA_DIR="${REMESH_DATA_DIR}"
        REMESH_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples"
        REMESH_QUADMESH_EXE="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/quadmesh"
        REMESH_VERSION="${PROJECT_VERSION}")
      if(stage STREQUAL "fem")
        remesh_fem_programs(test_${stage})
      endif()
      if(stage STREQUAL "core" OR stage STREQUAL "segment") # test_key_map.cpp, test_vsa_coarse.cpp test internals
        target_include_directories(test_${stage} PRIVATE ${PROJECT_SOURCE_DIR}/libremesh/src)
      endif()
      if(NOT REMESH_TEST_PCH_OWNER)
        set(REMESH_TEST_PCH_OWNER test_${stage})
        remesh_use_pch(test_${stage} <gtest/gtest.h>)
      else()
        remesh_reuse_pch(test_${stage} ${REMESH_TEST_PCH_OWNER})
      endif()
      # The sweeps over every real mesh run in the Release half of scripts/test only (label slow).
      if(stage STREQUAL "sweep")
        gtest_discover_tests(test_${stage} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1800 LABELS slow)
      else()
        gtest_discover_tests(test_${stage} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
      endif()
    endif()
  endif()
endforeach()

# Every file of data/MANIFEST.tsv has the listed size and sha256.
find_program(REMESH_PYTHON3 NAMES python3 REQUIRED)
add_test(NAME Data.ManifestSizesAndChecksumsMatchTheFiles
  COMMAND ${REMESH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/data_manifest.py ${REMESH_DATA_DIR})

# VTK reads `quadmesh report --cells X.vtk`, and its VERDICT arrays equal vtkMeshQuality's on every quad
# (tools/vtk_cells.py, with Debian's python3-vtk9). The Python is the first of these that imports VTK.
if(TARGET quadmesh)
  remesh_python_importing(REMESH_VTK_PYTHON "vtkmodules.vtkIOLegacy, vtkmodules.vtkFiltersVerdict"
    "A Python 3 that imports VTK (python3-vtk9)")
  set(vtk_python ${REMESH_VTK_PYTHON})
  if(NOT vtk_python)
    message(WARNING "No Python imports VTK: the test VtkCells will fail (scripts/install-deps installs python3-vtk9)")
    set(vtk_python python3)
  endif()
  add_test(NAME VtkCells.ReadByVtkAndEqualToVtkMeshQuality
    COMMAND ${vtk_python} ${CMAKE_CURRENT_SOURCE_DIR}/tools/vtk_cells.py $<TARGET_FILE:quadmesh>
      ${REMESH_DATA_DIR}/fandisk.ply ${CMAKE_CURRENT_BINARY_DIR}/vtk_cells)
  set_tests_properties(VtkCells.ReadByVtkAndEqualToVtkMeshQuality PROPERTIES TIMEOUT 600)
endif()

# The README's GNU parallel example as shown, and one task of the Slurm array script (tools/readme_batch.sh).
if(TARGET quadmesh)
  find_program(REMESH_GNU_PARALLEL parallel)
  if(NOT REMESH_GNU_PARALLEL)
    message(WARNING "No GNU parallel: the test Batch.ReadmeGnuParallelExampleRunsAsShown will fail (scripts/install-deps installs parallel)")
  endif()
  foreach(mode parallel slurm)
    if(mode STREQUAL "parallel")
      set(name Batch.ReadmeGnuParallelExampleRunsAsShown)
    else()
      set(name Batch.SlurmArrayTaskRemeshesItsMesh)
    endif()
    add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/readme_batch.sh ${mode}
      ${PROJECT_SOURCE_DIR}/README.md $<TARGET_FILE:quadmesh> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/readme_${mode})
    set_tests_properties(${name} PROPERTIES TIMEOUT 600)
  endforeach()
endif()
