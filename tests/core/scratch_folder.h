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

inline std::filesystem::path scratchFolder()
{
    static const std::filesystem::path folder =
        std::filesystem::temp_directory_path() / ("verstak-test-" + std::to_string(::getpid()));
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
        std::filesystem::remove_all(std::filesystem::temp_directory_path() /
                                        ("verstak-test-" + std::to_string(::getpid())),
                                    ignored);
    }
};

// Registered before main() runs the tests (an inline variable: once per program).
inline const ::testing::Environment* const kRemoveScratchFolder =
    ::testing::AddGlobalTestEnvironment(new RemoveScratchFolder);

} // namespace verstak::test
