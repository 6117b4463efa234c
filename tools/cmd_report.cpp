// quadmesh report: placeholder registration until the subcommand is implemented.
#include "commands.h"

#include <iostream>

namespace quadmesh {

Command register_report(CLI::App& parent)
{
    Command cmd;
    cmd.app = parent.add_subcommand("report", "(not implemented yet)");
    cmd.run = [] {
        std::cerr << "quadmesh report: not implemented yet\n";
        return 3;
    };
    return cmd;
}

} // namespace quadmesh
