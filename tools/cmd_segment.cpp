// quadmesh segment: placeholder registration until the subcommand is implemented.
#include "commands.h"

#include <iostream>

namespace quadmesh {

Command register_segment(CLI::App& parent)
{
    Command cmd;
    cmd.app = parent.add_subcommand("segment", "(not implemented yet)");
    cmd.run = [] {
        std::cerr << "quadmesh segment: not implemented yet\n";
        return 3;
    };
    return cmd;
}

} // namespace quadmesh
