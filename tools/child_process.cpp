// Child processes of quadmesh batch: each input is remeshed by a process of its own, so that a crash or a hang fails that input alone.
#include "child_process.h"

#include "remesh/core/errors.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <thread>

extern char** environ;

namespace quadmesh {

namespace {

/// posix_spawn's file actions, released on every path.
class FileActions {
public:
    FileActions() { posix_spawn_file_actions_init(&actions_); }
    ~FileActions() { posix_spawn_file_actions_destroy(&actions_); }
    FileActions(const FileActions&) = delete;
    FileActions& operator=(const FileActions&) = delete;
    posix_spawn_file_actions_t* get() { return &actions_; }

private:
    posix_spawn_file_actions_t actions_;
};

double seconds_since(std::chrono::steady_clock::time_point t)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

} // namespace

ChildPool::ChildPool(int slots, double timeout_s) : slots_(slots < 1 ? 1 : slots), timeout_s_(timeout_s) {}

ChildPool::~ChildPool()
{
    for (const auto& [pid, child] : running_) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, nullptr, 0);
    }
}

void ChildPool::start(std::size_t id, const std::vector<std::string>& argv, const std::string& stderr_path)
{
    FileActions actions;
    posix_spawn_file_actions_addopen(actions.get(), 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(actions.get(), 2, stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<char*> args;
    for (const std::string& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = 0;
    const int err = posix_spawn(&pid, args[0], actions.get(), nullptr, args.data(), environ);
    if (err != 0)
        throw remesh::IoError("cannot start " + argv[0] + ": " + std::strerror(err));
    running_[pid] = Running{id, std::chrono::steady_clock::now()};
}

void ChildPool::kill_overdue()
{
    if (timeout_s_ <= 0.0)
        return;
    for (auto& [pid, child] : running_)
        if (!child.killed && seconds_since(child.start) > timeout_s_) {
            ::kill(pid, SIGKILL);
            child.killed = true;
        }
}

std::pair<std::size_t, ChildExit> ChildPool::wait_one()
{
    if (running_.empty())
        throw remesh::Error("ChildPool::wait_one: no child is running");
    for (;;) {
        int status = 0;
        const pid_t pid = ::waitpid(-1, &status, WNOHANG);
        if (pid < 0 && errno != EINTR)
            throw remesh::Error(std::string("waitpid: ") + std::strerror(errno));
        const auto it = pid > 0 ? running_.find(pid) : running_.end();
        if (it == running_.end()) { // nothing ended yet (or a child that is not ours)
            kill_overdue();
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
            continue;
        }
        ChildExit exit;
        exit.wall_s = seconds_since(it->second.start);
        exit.timed_out = it->second.killed;
        if (WIFEXITED(status))
            exit.exit_code = WEXITSTATUS(status);
        else if (WIFSIGNALED(status))
            exit.signal = WTERMSIG(status);
        const std::size_t id = it->second.id;
        running_.erase(it);
        return {id, exit};
    }
}

std::string describe_signal(int signal)
{
    const char* name = strsignal(signal);
    return "signal " + std::to_string(signal) + (name ? std::string(" (") + name + ")" : std::string());
}

} // namespace quadmesh
