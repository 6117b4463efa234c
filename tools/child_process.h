// Child processes of quadmesh batch: each input is remeshed by a process of its own, so that a crash or a hang fails that input alone.
#pragma once

#include <chrono>
#include <cstddef>
#include <map>
#include <string>
#include <sys/types.h>
#include <utility>
#include <vector>

namespace quadmesh {

/// How a child process ended.
struct ChildExit {
    int exit_code = -1;    ///< its exit code, -1 when a signal ended it
    int signal = 0;        ///< the signal that ended it (0: it exited)
    bool timed_out = false; ///< killed because it ran longer than the pool's timeout
    double wall_s = 0.0;   ///< wall time from start to end
};

/// Runs up to `slots` child processes at once (posix_spawn), each with stdout to /dev/null and stderr to a file.
class ChildPool {
public:
    /// `timeout_s` > 0: a child running longer is killed (SIGKILL) and reported as timed out.
    ChildPool(int slots, double timeout_s);
    ~ChildPool(); ///< kills and reaps the children still running

    bool full() const { return running_.size() >= static_cast<std::size_t>(slots_); }
    bool empty() const { return running_.empty(); }

    /// Starts argv[0] (a path) with these arguments under the caller's `id`. Throws IoError if it cannot be started.
    void start(std::size_t id, const std::vector<std::string>& argv, const std::string& stderr_path);

    /// Waits until a child ends (killing those past the timeout); returns its id and how it ended.
    std::pair<std::size_t, ChildExit> wait_one();

private:
    struct Running {
        std::size_t id;
        std::chrono::steady_clock::time_point start;
        bool killed = false;
    };
    void kill_overdue();
    int slots_;
    double timeout_s_;
    std::map<pid_t, Running> running_;
};

/// "signal 11 (Segmentation fault)".
std::string describe_signal(int signal);

} // namespace quadmesh
