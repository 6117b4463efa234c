// Progress reporting through a callback in the options, so the library never prints (used by every stage).
#pragma once

#include <functional>
#include <string_view>

namespace remesh {

/// Called with the current stage's name and its completed fraction in [0, 1].
/// May be called from worker threads, but never concurrently (stages serialize their calls).
using ProgressCallback = std::function<void(std::string_view stage, double fraction)>;

inline void report_progress(const ProgressCallback& cb, std::string_view stage, double fraction)
{
    if (cb)
        cb(stage, fraction);
}

} // namespace remesh
