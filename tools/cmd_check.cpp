// quadmesh check: placeholder registration until the subcommand is implemented.
#include "commands.h"

#include <iostream>

namespace quadmesh {

Command register_check(CLI::App& parent)
{
    Command cmd;
    cmd.app = parent.add_subcommand("check", "(not implemented yet)");
    cmd.run = [] {
        std::cerr << "quadmesh check: not implemented yet\n";
        return 3;
    };
    return cmd;
}

} // namespace quadmesh
