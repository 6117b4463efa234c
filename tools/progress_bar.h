// A one-line progress bar on stderr for the quadmesh subcommands (drawn only when stderr is a terminal).
#pragma once

#include "remesh/core/progress.h"

#include <chrono>
#include <string>

namespace quadmesh {

class ProgressBar {
public:
    /// Draws only if `enabled` and stderr is a terminal.
    explicit ProgressBar(bool enabled);
    ~ProgressBar();
    /// The callback to hand to the library.
    remesh::ProgressCallback callback();
    /// Clears the line.
    void finish();

private:
    void draw(std::string_view stage, double fraction);
    bool active_ = false;
    std::string last_stage_;
    int last_permille_ = -1;
    std::chrono::steady_clock::time_point start_;
};

} // namespace quadmesh
