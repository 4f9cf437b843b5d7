// The --out directory, written so that no half-written file is ever in it: the outputs
// go into a hidden staging directory inside it, and each file is renamed into place
// (atomic on one file system) only when all of them are complete. The directory is
// named by the bytes given on the command line; Qt, which needs a UTF-8 name, writes
// through /proc/self/fd when that name is not UTF-8.
#pragma once

#include <QString>

#include <functional>
#include <string>

namespace cli {

class OutputDir
{
public:
    explicit OutputDir(std::string path);
    ~OutputDir();
    OutputDir(const OutputDir&) = delete;
    OutputDir& operator=(const OutputDir&) = delete;

    /// Create the directory (and its parents) and the staging directory in it.
    bool open(QString* error);
    /// Where Qt writes the files.
    const QString& staging() const { return stagingQt_; }
    /// The staging directory's bytes (for the interrupt watchdog).
    const std::string& stagingPath() const { return staging_; }
    /// Move every staged file into the directory; stops before the next file when
    /// cancelled() says so (the files moved so far are complete). Returns false with
    /// `error` set if a rename fails.
    bool commit(const std::function<bool()>& cancelled, QString* error);
    /// Remove the staging directory and whatever is still in it.
    void discard();
    /// The directory for messages: absolute, valid UTF-8.
    QString display() const;
    /// `message` with the staging path replaced by the final directory.
    QString mapMessage(const QString& message) const;

private:
    std::string path_;
    std::string staging_;
    QString stagingQt_;
    int stagingFd_ = -1;
};

} // namespace cli
