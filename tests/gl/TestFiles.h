// TestFiles.h: files and environment for one test — a fresh folder removed afterwards, a file written
// with a later modification time, an environment variable set for a scope, and GLXtras's shader
// error messages silenced for a test that breaks shaders on purpose.
#pragma once
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "abinitio/GLXtras.h"

namespace abinitio::test {

// Writes text to path and moves its modification time forward by seconds, so a change is seen
// even where the file system's clock is coarse.
inline void WriteFile(const std::string &path, const std::string &text, int seconds) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
    std::filesystem::last_write_time(
        path, std::filesystem::file_time_type::clock::now() + std::chrono::seconds(seconds));
}

// A fresh folder for one test's files, removed when the test ends.
struct TempFolder {
    std::string path;
    explicit TempFolder(const char *name) {
        auto dir =
            std::filesystem::temp_directory_path() / (std::string(name) + "-" + std::to_string(getpid()));
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
        path = dir.string();
    }
    ~TempFolder() { std::filesystem::remove_all(path); }
};

// Sets an environment variable for one scope.
struct ScopedEnv {
    std::string name;
    ScopedEnv(const char *n, const std::string &value) : name(n) { setenv(n, value.c_str(), 1); }
    ~ScopedEnv() { unsetenv(name.c_str()); }
};

// Silences GLXtras's shader error messages for one scope: these tests break shaders on purpose.
struct QuietShaderErrors {
    QuietShaderErrors() {
        SetShaderErrorHandler([](const std::string &) {});
    }
    ~QuietShaderErrors() { SetShaderErrorHandler(nullptr); }
};

}  // namespace abinitio::test
