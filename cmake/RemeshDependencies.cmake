# Finds the Debian-packaged dependencies; see docs/DEPENDENCIES.md for why each is found the way it is.
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(OpenMesh REQUIRED CONFIG)          # always CONFIG, never a version: Debian ships no version file
find_package(TBB REQUIRED CONFIG)
find_package(TinyGLTF 2.7 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)

# Debian's OpenSubdivTargets.cmake names static libraries the package does not ship: build the target by hand
# (the installed package does the same with this file).
include(${CMAKE_CURRENT_LIST_DIR}/RemeshOpenSubdiv.cmake)
if(NOT TARGET OpenSubdiv::osdCPU)
  message(FATAL_ERROR "OpenSubdiv's osdCPU library or headers not found (Debian: libosd-dev; scripts/install-deps)")
endif()
