// TempDir.h: a fresh temporary folder for one CPU test (named after the test and the process),
// removed when the test ends, and files written into it.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace abinitio::test {

// A fresh temporary folder for one test, removed at the end.
struct TempDir {
    std::filesystem::path path;
    TempDir() {
        const ::testing::TestInfo *test = ::testing::UnitTest::GetInstance()->current_test_info();
        path = std::filesystem::temp_directory_path() / ("abinitio_" + std::string(test->test_suite_name()) +
                                                         "_" + std::to_string(getpid()) + "_" + test->name());
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
    // Writes bytes to name inside the folder and returns its full path.
    std::string Write(const std::string &name, const std::string &bytes) const {
        std::string file = (path / name).string();
        std::ofstream(file, std::ios::binary) << bytes;
        return file;
    }
};

}  // namespace abinitio::test
