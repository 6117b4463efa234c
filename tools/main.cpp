// quadmesh: command-line entry point that dispatches to the subcommands (check, repair, report, segment, remesh, subdiv, batch).
#include "commands.h"

#include "remesh/core/errors.h"

#include <iostream>
#include <string>
#include <vector>

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace quadmesh {
namespace {
bool show_experimental = false;
}
const char* experimental_group() { return show_experimental ? "Experimental options (--help-all)" : ""; }
void show_experimental_options(bool show) { show_experimental = show; }

/// A large input's stages allocate and free arrays of tens to hundreds of MB many times over (face arrays, grids,
/// factorizations). glibc serves each from a fresh mapping and hands it back on free, so that every one is faulted in
/// page by page again: a third of the system time of the 1.6M-face feline. Served from the heap and kept there, they
/// are reused instead.
void keep_large_allocations()
{
#ifdef __GLIBC__
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}
} // namespace quadmesh

int main(int argc, char** argv)
{
    quadmesh::keep_large_allocations();
    // --help-all is --help with the experiment switches listed too.
    std::vector<char*> args(argv, argv + argc);
    std::string help = "--help";
    for (char*& a : args)
        if (std::string(a) == "--help-all") {
            quadmesh::show_experimental_options(true);
            a = help.data();
        }
    argc = static_cast<int>(args.size());
    argv = args.data();
    CLI::App app{"quadmesh: quad-dominant remeshing after Marinov & Kobbelt, and its evaluation"};
    app.set_version_flag("--version", std::string("quadmesh ") + REMESH_VERSION);
    app.require_subcommand(1);
    std::vector<quadmesh::Command> commands = {
        quadmesh::register_check(app),   quadmesh::register_repair(app), quadmesh::register_report(app), quadmesh::register_segment(app),
        quadmesh::register_remesh(app),  quadmesh::register_subdiv(app), quadmesh::register_batch(app),
    };
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) { // --version ends here too, with exit code 0
        app.exit(e);
        return e.get_exit_code() == 0 ? 0 : 2;
    }
    for (const auto& cmd : commands) {
        if (cmd.app->parsed()) {
            try {
                return cmd.run();
            } catch (const remesh::IoError& e) {
                std::cerr << "quadmesh " << cmd.app->get_name() << ": " << e.what() << "\n";
                return 2;
            } catch (const remesh::Error& e) {
                std::cerr << "quadmesh " << cmd.app->get_name() << ": " << e.what() << "\n";
                return 1;
            } catch (const std::exception& e) {
                std::cerr << "quadmesh " << cmd.app->get_name() << ": internal error: " << e.what() << "\n";
                return 3;
            }
        }
    }
    return 2;
}
