// quadmesh: command-line entry point that dispatches to the subcommands (check, repair, report, segment, remesh, subdiv).
#include "commands.h"

#include "remesh/core/errors.h"

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
    CLI::App app{"quadmesh: quad-dominant remeshing after Marinov & Kobbelt, and its evaluation"};
    app.set_version_flag("--version", std::string("quadmesh ") + REMESH_VERSION);
    app.require_subcommand(1);
    std::vector<quadmesh::Command> commands = {
        quadmesh::register_check(app),   quadmesh::register_repair(app), quadmesh::register_report(app), quadmesh::register_segment(app),
        quadmesh::register_remesh(app),  quadmesh::register_subdiv(app),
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
