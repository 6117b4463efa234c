# Finding a Python for the module and the Python tests: remesh_python_importing() picks the first interpreter that
# imports some modules; remesh_find_pybind11() finds pybind11 (pybind11-dev) and sets REMESH_PYTHON_FOUND.

# remesh_python_importing(VAR IMPORTS DOC): unless VAR is set, caches as VAR the first of /usr/bin/python3 (Debian's,
# with the python3-* packages) and python3 on PATH that runs "import IMPORTS".
function(remesh_python_importing var imports doc)
  if(${var})
    return()
  endif()
  find_program(REMESH_PATH_PYTHON3 NAMES python3)
  foreach(candidate /usr/bin/python3 ${REMESH_PATH_PYTHON3})
    if(NOT ${var} AND EXISTS ${candidate})
      execute_process(COMMAND ${candidate} -c "import ${imports}" RESULT_VARIABLE import_rc OUTPUT_QUIET ERROR_QUIET)
      if(import_rc EQUAL 0)
        set(${var} ${candidate} CACHE FILEPATH "${doc}")
      endif()
    endif()
  endforeach()
endfunction()

# A Python 3 with its headers (preferring one that imports numpy) and pybind11: sets REMESH_PYTHON_FOUND.
macro(remesh_find_pybind11)
  set(REMESH_PYTHON_FOUND OFF)
  remesh_python_importing(Python_EXECUTABLE numpy "The Python of the quadmesh module and its tests")
  find_package(Python 3.7 COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.6 CONFIG QUIET)
    if(pybind11_FOUND)
      set(REMESH_PYTHON_FOUND ON)
    endif()
  endif()
endmacro()
