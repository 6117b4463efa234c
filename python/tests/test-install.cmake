# CTest script: `cmake --install` puts the Python module into PREFIX/SITE, and the Python imports it from there (run outside the build tree, whose python/ would be found first).
# cmake -DBUILD_DIR=... -DWORK_DIR=... -DPYTHON=... -DSITE=lib/python3.X/site-packages -P test-install.cmake
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}): ${err}")
endif()
file(GLOB modules ${WORK_DIR}/prefix/${SITE}/quadmesh*.so)
if(NOT modules)
  message(FATAL_ERROR "no quadmesh*.so in ${WORK_DIR}/prefix/${SITE}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${WORK_DIR}/prefix/${SITE} PYTHONDONTWRITEBYTECODE=1
  ${PYTHON} -c "import quadmesh; print(quadmesh.__file__, quadmesh.__version__)"
  WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^${WORK_DIR}/prefix/${SITE}/quadmesh")
  message(FATAL_ERROR "the installed module does not import (${rc}): ${out}${err}")
endif()
message(STATUS "${out}")
file(REMOVE_RECURSE ${WORK_DIR})
