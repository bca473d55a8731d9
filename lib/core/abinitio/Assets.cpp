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

// Folders registered with AddAssetRoot (function-local: registration happens at static-init time).
std::vector<std::filesystem::path> &Registered() {
    static std::vector<std::filesystem::path> roots;
    return roots;
}

}  // namespace

bool AddAssetRoot(const std::string &folder) {
    if (!folder.empty()) Registered().emplace_back(folder);
    return true;
}

std::string FindAsset(const std::string &relativePath) {
    std::vector<std::filesystem::path> roots;
    if (const char *env = std::getenv("ABINITIO_ASSET_DIR"); env && *env) roots.emplace_back(env);
    roots.insert(roots.end(), Registered().begin(), Registered().end());
    // Relative to the executable: PREFIX/bin/../share/abinitio when installed; build/share/abinitio
    // (a link to the source tree's assets) for build/abinitio and build/tests/*.
    std::filesystem::path dir = ExecutableDir();
    for (int up = 0; up <= 3 && !dir.empty(); up++, dir = dir.parent_path()) {
        roots.push_back(dir / "share" / "abinitio");
        roots.push_back(dir / "assets");
        if (dir == dir.parent_path()) break;
    }
#ifdef ABINITIO_INSTALL_ASSET_DIR
    roots.emplace_back(ABINITIO_INSTALL_ASSET_DIR);  // the configured install prefix (e.g. the .deb's /usr)
#endif
    roots.emplace_back("/usr/share/abinitio");  // the .deb's, for programs built without the CMake package
    roots.emplace_back("/usr/local/share/abinitio");
    for (const std::filesystem::path &root : roots)
        if (IsReadableFile(root / relativePath)) return (root / relativePath).string();
    return "";
}

}  // namespace abinitio
