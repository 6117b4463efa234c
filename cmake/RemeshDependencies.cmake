# Finds the Debian-packaged dependencies; see docs/DEPENDENCIES.md for why each is found the way it is.
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(OpenMesh REQUIRED CONFIG)          # always CONFIG, never a version: Debian ships no version file
find_package(TBB REQUIRED CONFIG)
find_package(TinyGLTF 2.7 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)

# Debian's OpenSubdivTargets.cmake names static libraries the package does not ship: build the target by hand.
if(NOT TARGET OpenSubdiv::osdCPU)
  find_path(OPENSUBDIV_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
  find_library(OPENSUBDIV_CPU_LIBRARY NAMES osdCPU REQUIRED)
  add_library(OpenSubdiv::osdCPU UNKNOWN IMPORTED)
  set_target_properties(OpenSubdiv::osdCPU PROPERTIES
    IMPORTED_LOCATION ${OPENSUBDIV_CPU_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${OPENSUBDIV_INCLUDE_DIR})
endif()
