#include "abinitio/Assets.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

namespace abinitio {

namespace {

// True if path names a readable regular file.
bool IsReadableFile(const std::filesystem::path &path) {
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec) && access(path.c_str(), R_OK) == 0;
}

// The folder holding the running executable, or "" if /proc/self/exe cannot be read.
std::filesystem::path ExecutableDir() {
    std::error_code ec;
    std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::filesystem::path() : exe.parent_path();
}

}  // namespace

std::string FindAsset(const std::string &relativePath) {
    std::vector<std::filesystem::path> roots;
    if (const char *env = std::getenv("ABINITIO_ASSET_DIR"); env && *env) roots.emplace_back(env);
    // Installed or built layouts: bin/../assets, build/../assets, build/tests/../../assets.
    std::filesystem::path dir = ExecutableDir();
    for (int up = 0; up <= 3 && !dir.empty(); up++, dir = dir.parent_path()) {
        roots.push_back(dir / "assets");
        if (dir == dir.parent_path()) break;
    }
#ifdef ABINITIO_ASSET_DIR
    roots.emplace_back(ABINITIO_ASSET_DIR);
#endif
    for (const std::filesystem::path &root : roots)
        if (IsReadableFile(root / relativePath)) return (root / relativePath).string();
    return "";
}

}  // namespace abinitio
