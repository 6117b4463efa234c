# The imported target OpenSubdiv::osdCPU, made by hand: Debian's OpenSubdivTargets.cmake names static libraries the package does not ship.
# Used by the build (RemeshDependencies.cmake) and by the installed package (remeshConfig.cmake), where a
# missing library makes find_package(remesh) fail with a message instead of an error.
if(NOT TARGET OpenSubdiv::osdCPU)
  find_path(OPENSUBDIV_INCLUDE_DIR opensubdiv/far/topologyRefiner.h)
  find_library(OPENSUBDIV_CPU_LIBRARY NAMES osdCPU)
  if(OPENSUBDIV_INCLUDE_DIR AND OPENSUBDIV_CPU_LIBRARY)
    add_library(OpenSubdiv::osdCPU UNKNOWN IMPORTED)
    set_target_properties(OpenSubdiv::osdCPU PROPERTIES
      IMPORTED_LOCATION ${OPENSUBDIV_CPU_LIBRARY}
      INTERFACE_INCLUDE_DIRECTORIES ${OPENSUBDIV_INCLUDE_DIR})
  endif()
endif()
