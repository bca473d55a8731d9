// FuzzInput.h: what the harnesses share: the fuzzer's bytes as a file, for readers that take a path.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace abinitio::fuzz {

// Writes the input to this process's own file (one per fuzzing process, reused for every input)
// and returns its path; ext keeps readers that look at the name (STL, images) on their usual path.
inline std::string InputFile(const uint8_t *data, size_t size, const char *ext) {
    static const std::string path = [&] {
        // memory-backed /dev/shm when there is one: a disk-backed /tmp costs milliseconds a file
        const char *dir = std::getenv("TMPDIR");
        std::string folder = dir && *dir ? dir : access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
        return folder + "/abinitio_fuzz_" + std::to_string(getpid()) + ext;
    }();
    FILE *file = std::fopen(path.c_str(), "wb");
    if (!file) std::abort();  // nothing fuzzed is worth a silent pass
    if (size) std::fwrite(data, 1, size, file);
    std::fclose(file);
    return path;
}

// Stops with a message when a reader's promise about its output is broken (the fuzzer keeps the input).
inline void Check(bool ok, const char *what) {
    if (!ok) {
        std::fprintf(stderr, "abinitio fuzz: %s\n", what);
        std::abort();
    }
}

}  // namespace abinitio::fuzz
