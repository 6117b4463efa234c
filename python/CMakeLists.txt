# The Python module quadmesh (pybind11, numpy): built into BUILD/python, installed into the prefix's site-packages.
pybind11_add_module(quadmesh_python module.cpp convert.cpp)
set_target_properties(quadmesh_python PROPERTIES
  OUTPUT_NAME quadmesh
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
  UNITY_BUILD OFF)
target_link_libraries(quadmesh_python PRIVATE remesh)
target_compile_definitions(quadmesh_python PRIVATE REMESH_VERSION="${PROJECT_VERSION}")
target_compile_options(quadmesh_python PRIVATE -Wall -Wextra -Wno-maybe-uninitialized)

# Installed into the prefix's site-packages of this Python (lib/python3.X/site-packages, as a venv or
# `pip install --prefix` has it), or REMESH_PYTHON_INSTALL_DIR (relative to the prefix) when set.
set(REMESH_PYTHON_INSTALL_DIR "" CACHE STRING "Where `cmake --install` puts the Python module, relative to the prefix (empty: site-packages)")
set(python_destination ${REMESH_PYTHON_INSTALL_DIR})
if(NOT python_destination)
  execute_process(
    COMMAND ${Python_EXECUTABLE} -c
      "import os, sysconfig; print(os.path.relpath(sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '/p', 'base': '/p'}), '/p'))"
    OUTPUT_VARIABLE python_destination OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
install(TARGETS quadmesh_python LIBRARY DESTINATION ${python_destination})

# The pytest suite (python/tests, Debian's python3-pytest) against the module as built, and the module as installed.
if(REMESH_BUILD_TESTS)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE pytest_import
    OUTPUT_QUIET ERROR_QUIET)
  if(NOT pytest_import EQUAL 0)
    message(WARNING "${Python_EXECUTABLE} imports no pytest or numpy: the test Python.Module will fail "
      "(scripts/install-deps installs python3-pytest and python3-numpy)")
  endif()
  add_test(NAME Python.Module
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(Python.Module PROPERTIES TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;REMESH_DATA_DIR=${REMESH_DATA_DIR};REMESH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  add_test(NAME Python.InstalledModuleImports
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test
      -DPYTHON=${Python_EXECUTABLE} -DSITE=${python_destination} -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/test-install.cmake)
  set_tests_properties(Python.InstalledModuleImports PROPERTIES TIMEOUT 300)
endif()
