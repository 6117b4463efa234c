// The quadmesh subcommands: each file registers one on the CLI11 application and returns how to run it.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace quadmesh {

/// The option group of the experiment switches: hidden from --help, listed by --help-all (main sets which).
const char* experimental_group();
void show_experimental_options(bool show);

struct Command {
    CLI::App* app = nullptr;
    std::function<int()> run; ///< returns the process exit code
};

Command register_check(CLI::App& parent);   // cmd_check.cpp
Command register_report(CLI::App& parent);  // cmd_report.cpp
Command register_segment(CLI::App& parent); // cmd_segment.cpp
Command register_remesh(CLI::App& parent);  // cmd_remesh.cpp
Command register_repair(CLI::App& parent);  // cmd_repair.cpp
Command register_subdiv(CLI::App& parent);  // cmd_subdiv.cpp
Command register_batch(CLI::App& parent);   // cmd_batch.cpp

} // namespace quadmesh
