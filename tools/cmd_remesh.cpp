// quadmesh remesh: placeholder registration until the subcommand is implemented.
#include "commands.h"

#include <iostream>

namespace quadmesh {

Command register_remesh(CLI::App& parent)
{
    Command cmd;
    cmd.app = parent.add_subcommand("remesh", "(not implemented yet)");
    cmd.run = [] {
        std::cerr << "quadmesh remesh: not implemented yet\n";
        return 3;
    };
    return cmd;
}

} // namespace quadmesh
