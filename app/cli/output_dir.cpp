#include "cli/output_dir.h"

#include "common/text.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

namespace cli {

namespace fs = std::filesystem;

OutputDir::OutputDir(std::string path) : path_(std::move(path)) {}

OutputDir::~OutputDir()
{
    discard();
}

QString OutputDir::display() const
{
    std::error_code ignored;
    const fs::path absolute = fs::absolute(path_, ignored);
    return QString::fromStdString(verstak::toValidUtf8((absolute.empty() ? fs::path(path_) : absolute).string()));
}

bool OutputDir::open(QString* error)
{
    std::error_code code;
    fs::create_directories(path_, code);
    if (code || !fs::is_directory(path_, code))
    {
        *error = QStringLiteral("%1: cannot create the output directory%2")
                     .arg(display(), code ? QStringLiteral(" (%1)").arg(QString::fromStdString(code.message())) : QString());
        return false;
    }
    std::string pattern = (fs::path(path_) / ".verstak-partial-XXXXXX").string();
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    if (!::mkdtemp(buffer.data()))
    {
        *error = QStringLiteral("%1: cannot write into the output directory (%2)")
                     .arg(display(), QString::fromLocal8Bit(std::strerror(errno)));
        return false;
    }
    staging_ = buffer.data();
    if (verstak::isValidUtf8(staging_))
        stagingQt_ = QString::fromStdString(staging_);
    else
    {
        // Qt cannot name this directory; the descriptor's magic link in /proc can.
        stagingFd_ = ::open(staging_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (stagingFd_ < 0)
        {
            *error = QStringLiteral("%1: cannot open the output directory (%2)")
                         .arg(display(), QString::fromLocal8Bit(std::strerror(errno)));
            return false;
        }
        stagingQt_ = QStringLiteral("/proc/self/fd/%1").arg(stagingFd_);
    }
    return true;
}

bool OutputDir::commit(const std::function<bool()>& cancelled, QString* error)
{
    std::vector<fs::path> files;
    std::error_code code;
    for (const auto& entry : fs::directory_iterator(staging_, code))
        files.push_back(entry.path());
    if (code)
    {
        *error = QStringLiteral("%1: cannot list the written files (%2)")
                     .arg(display(), QString::fromStdString(code.message()));
        return false;
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files)
    {
        if (cancelled())
            return true;
        const fs::path target = fs::path(path_) / file.filename();
        fs::rename(file, target, code);
        if (code)
        {
            *error = QStringLiteral("%1: cannot move the file into place (%2)")
                         .arg(QString::fromStdString(verstak::toValidUtf8(target.string())),
                              QString::fromStdString(code.message()));
            return false;
        }
    }
    return true;
}

void OutputDir::discard()
{
    if (stagingFd_ >= 0)
    {
        ::close(stagingFd_);
        stagingFd_ = -1;
    }
    if (!staging_.empty())
    {
        std::error_code ignored;
        fs::remove_all(staging_, ignored);
        staging_.clear();
    }
}

QString OutputDir::mapMessage(const QString& message) const
{
    QString mapped = message;
    if (!stagingQt_.isEmpty())
        mapped.replace(stagingQt_, display());
    return mapped;
}

} // namespace cli
