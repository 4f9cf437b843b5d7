// One scratch folder per test program under the system's temporary folder, for the files a
// test writes (recordings, CSVs, studies). It is removed with everything in it when the
// program's tests end, passed or failed, so runs leave nothing behind in /tmp.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <system_error>

#include <unistd.h>

namespace verstak::test {

/// Where this program's scratch folder is (it may not exist yet).
inline std::filesystem::path scratchFolderPath()
{
    return std::filesystem::temp_directory_path() / ("verstak-test-" + std::to_string(::getpid()));
}

/// The scratch folder, created if it is not there (a test may have removed part of it).
inline std::filesystem::path scratchFolder()
{
    const std::filesystem::path folder = scratchFolderPath();
    std::filesystem::create_directories(folder);
    return folder;
}

/// scratchFolder() / name; `name` may contain subfolders, which are created.
inline std::filesystem::path scratchPath(const std::string& name)
{
    const std::filesystem::path path = scratchFolder() / name;
    std::filesystem::create_directories(path.parent_path());
    return path;
}

class RemoveScratchFolder : public ::testing::Environment
{
    void TearDown() override
    {
        std::error_code ignored;
        std::filesystem::remove_all(scratchFolderPath(), ignored);
    }
};

// Registered before main() runs the tests (an inline variable: once per program).
inline const ::testing::Environment* const kRemoveScratchFolder =
    ::testing::AddGlobalTestEnvironment(new RemoveScratchFolder);

} // namespace verstak::test
