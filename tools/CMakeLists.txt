# quadmesh: the command-line tool; thin subcommands over libremesh and the evaluation module.
find_package(CLI11 REQUIRED CONFIG)
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(quadmesh ${TOOL_SOURCES})
target_link_libraries(quadmesh PRIVATE remesh remesh_evaluation CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(quadmesh PRIVATE -Wall -Wextra -Wno-maybe-uninitialized)
target_compile_definitions(quadmesh PRIVATE REMESH_VERSION="${PROJECT_VERSION}")
remesh_use_pch(quadmesh <CLI/CLI.hpp>)
install(TARGETS quadmesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
