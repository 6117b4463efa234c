// quadmesh subdiv: placeholder registration until the subcommand is implemented.
#include "commands.h"

#include <iostream>

namespace quadmesh {

Command register_subdiv(CLI::App& parent)
{
    Command cmd;
    cmd.app = parent.add_subcommand("subdiv", "(not implemented yet)");
    cmd.run = [] {
        std::cerr << "quadmesh subdiv: not implemented yet\n";
        return 3;
    };
    return cmd;
}

} // namespace quadmesh
