// A one-line progress bar on stderr for the quadmesh subcommands (drawn only when stderr is a terminal).
#include "progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace quadmesh {

ProgressBar::ProgressBar(bool enabled) : active_(enabled && isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() { finish(); }

remesh::ProgressCallback ProgressBar::callback()
{
    if (!active_)
        return {};
    return [this](std::string_view stage, double fraction) { draw(stage, fraction); };
}

void ProgressBar::draw(std::string_view stage, double fraction)
{
    const int permille = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 1000);
    if (stage == last_stage_ && permille / 10 == last_permille_ / 10)
        return;
    last_stage_ = std::string(stage);
    last_permille_ = permille;
    constexpr int width = 30;
    const int filled = permille * width / 1000;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "\r%-16s [%-*s] %5.1f%%  %6.1fs", last_stage_.c_str(), width, std::string(filled, '#').c_str(),
                 permille / 10.0, elapsed);
    std::fflush(stderr);
}

void ProgressBar::finish()
{
    if (active_ && last_permille_ >= 0) {
        std::fprintf(stderr, "\r%*s\r", 70, "");
        std::fflush(stderr);
    }
    last_permille_ = -1;
}

} // namespace quadmesh
