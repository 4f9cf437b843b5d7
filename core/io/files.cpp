#include "io/files.h"

#include "common/error.h"
#include "common/text.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace verstak {

namespace {

std::string kindOf(mode_t mode)
{
    if (S_ISDIR(mode))
        return "a directory";
    if (S_ISCHR(mode))
        return "a character device";
    if (S_ISBLK(mode))
        return "a block device";
    if (S_ISFIFO(mode))
        return "a pipe (FIFO)";
    if (S_ISSOCK(mode))
        return "a socket";
    return "not a regular file";
}

/// The file descriptor, closed on every path out.
struct Descriptor
{
    int fd = -1;
    ~Descriptor()
    {
        if (fd >= 0)
            ::close(fd);
    }
};

} // namespace

std::string formatBytes(double bytes)
{
    const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    int unit = 0;
    while (bytes >= 1024.0 && unit < 6)
    {
        bytes /= 1024.0;
        ++unit;
    }
    char buffer[64];
    if (unit == 0)
        std::snprintf(buffer, sizeof buffer, "%.0f bytes", bytes);
    else
        std::snprintf(buffer, sizeof buffer, bytes < 10 ? "%.1f %s" : "%.0f %s", bytes, units[unit]);
    return buffer;
}

std::string readInputFile(const std::string& path, std::uint64_t maxBytes, const std::string& what)
{
    // Only the name is echoed in messages; it is made printable there, not here, since
    // the bytes given must be the bytes opened.
    const std::string name = toValidUtf8(path);
    if (path.empty())
        throw InputError(what, "no file name given");
    if (path.find('\0') != std::string::npos)
        throw InputError(clipForMessage(path), "a file name cannot contain a NUL byte");
    Descriptor file;
    // O_NONBLOCK: opening a FIFO must not wait for a writer; regular files ignore it.
    file.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
    if (file.fd < 0)
    {
        const int error = errno;
        if (error == ENOENT)
            throw InputError(name, "no such file (the " + what + ")");
        throw InputError(name, "cannot open the " + what + ": " + std::strerror(error));
    }
    struct stat info{};
    if (::fstat(file.fd, &info) != 0)
        throw InputError(name, "cannot read the " + what + ": " + std::strerror(errno));
    if (!S_ISREG(info.st_mode))
        throw InputError(name, "the " + what + " is " + kindOf(info.st_mode) + ", expected a regular file");
    if (static_cast<std::uint64_t>(info.st_size) > maxBytes)
        throw InputError(name, "the " + what + " is " + formatBytes(static_cast<double>(info.st_size)) +
                                   ", more than the " + formatBytes(static_cast<double>(maxBytes)) +
                                   " this program reads");
    std::string content;
    content.reserve(static_cast<std::size_t>(info.st_size));
    char buffer[1 << 16];
    for (;;)
    {
        const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
        if (n < 0)
        {
            if (errno == EINTR)
                continue;
            throw InputError(name, "cannot read the " + what + ": " + std::strerror(errno));
        }
        if (n == 0)
            break;
        // The size seen by fstat can be wrong (a growing file, /proc): count what is read.
        if (content.size() + static_cast<std::size_t>(n) > maxBytes)
            throw InputError(name, "the " + what + " is more than the " + formatBytes(static_cast<double>(maxBytes)) +
                                       " this program reads");
        content.append(buffer, static_cast<std::size_t>(n));
    }
    return content;
}

} // namespace verstak
