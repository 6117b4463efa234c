// Whole-file reading and atomic (temporary file + rename) writing for the mesh readers and writers.
#include "io/file_bytes.h"

#include "remesh/core/errors.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace remesh::io::detail {
namespace {

std::string system_error_text() { return std::strerror(errno); }

/// A mkstemp template beside the target: "dir/.name.partial-XXXXXX".
std::string temporary_name(const std::string& target)
{
    const std::filesystem::path path(target);
    std::string name = path.parent_path().string();
    if (!name.empty())
        name += '/';
    name += '.';
    name += path.filename().string();
    name += ".partial-XXXXXX";
    return name;
}

/// Closes a file descriptor and removes the temporary file unless released.
class TemporaryFile {
public:
    explicit TemporaryFile(const std::string& target) : name_(temporary_name(target))
    {
        fd_ = ::mkstemp(name_.data());
        if (fd_ < 0)
            throw IoError(target + ": cannot create a temporary file beside it: " + system_error_text());
    }
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    ~TemporaryFile()
    {
        if (fd_ >= 0)
            ::close(fd_);
        if (!released_)
            ::unlink(name_.c_str());
    }

    int fd() const { return fd_; }
    const std::string& name() const { return name_; }
    bool close()
    {
        const int fd = fd_;
        fd_ = -1;
        return ::close(fd) == 0;
    }
    void release() { released_ = true; }

private:
    std::string name_;
    int fd_ = -1;
    bool released_ = false;
};

} // namespace

std::string read_file_bytes(const std::string& path)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw IoError(path + ": is a directory, not a mesh file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw IoError(path + ": cannot open file: " + system_error_text());
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0)
        throw IoError(path + ": cannot determine the file size");
    in.seekg(0, std::ios::beg);
    std::string bytes(static_cast<std::size_t>(size), '\0');
    if (size > 0 && !in.read(bytes.data(), size))
        throw IoError(path + ": read error");
    if (bytes.empty())
        throw IoError(path + ": empty file");
    return bytes;
}

void write_file_atomically(const std::string& path, std::string_view bytes)
{
    TemporaryFile tmp(path);
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(tmp.fd(), bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            throw IoError(path + ": write error: " + system_error_text());
        done += static_cast<std::size_t>(n);
    }
    ::fchmod(tmp.fd(), S_IRUSR | S_IWUSR | S_IRGRP | S_IROTH);
    if (!tmp.close())
        throw IoError(path + ": write error on close: " + system_error_text());
    if (std::rename(tmp.name().c_str(), path.c_str()) != 0)
        throw IoError(path + ": cannot rename the temporary file into place: " + system_error_text());
    tmp.release();
}

} // namespace remesh::io::detail
