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
        const char *dir = std::getenv("TMPDIR");
        return std::string(dir && *dir ? dir : "/tmp") + "/abinitio_fuzz_" + std::to_string(getpid()) + ext;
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
