#include "abinitio/HugePages.h"

#include <cstdlib>
#include <fstream>
#include <iterator>

#if defined(__linux__) && defined(__GLIBC__)
#include <gnu/libc-version.h>
#include <unistd.h>
#endif

namespace abinitio {

namespace {

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define ABINITIO_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define ABINITIO_SANITIZED 1
#endif

// GLIBC_TUNABLES as this process was started with ("" when unset).
std::string Tunables() {
    const char *t = std::getenv("GLIBC_TUNABLES");
    return t ? t : "";
}

// Why the restart would not help here, or "" if it would.
std::string WhyNot() {
#if !defined(__linux__) || !defined(__GLIBC__)
    return "not Linux with glibc";
#elif defined(ABINITIO_SANITIZED)
    return "a sanitizer's malloc";
#else
    // valgrind does not follow the new process by default, so the restart would leave it watching nothing
    const char *preload = std::getenv("LD_PRELOAD");
    if (preload && std::string(preload).find("vgpreload") != std::string::npos)
        return "running under valgrind";
    int major = 0, minor = 0;
    if (std::sscanf(gnu_get_libc_version(), "%d.%d", &major, &minor) != 2 || major < 2 ||
        (major == 2 && minor < 35))
        return std::string("glibc ") + gnu_get_libc_version() + " has no glibc.malloc.hugetlb";
    std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string mode((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // in "always" mode big allocations get huge pages already; in "never" none can
    if (mode.find("[madvise]") == std::string::npos) return "transparent huge pages are not in madvise mode";
    return "";
#endif
}

}  // namespace

void RestartWithHugePageMalloc(char **argv) {
#if defined(__linux__) && defined(__GLIBC__)
    std::string tunables = Tunables();
    if (tunables.find("glibc.malloc.hugetlb") != std::string::npos || !WhyNot().empty()) return;
    tunables += (tunables.empty() ? "" : ":") + std::string("glibc.malloc.hugetlb=1");
    if (setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return;
    execv("/proc/self/exe", argv);
    // exec failed (no /proc?): go on in this process, with malloc as it is
#else
    (void)argv;
#endif
}

std::string HugePageMallocStatus() {
    std::string tunables = Tunables();
    if (tunables.find("glibc.malloc.hugetlb=1") != std::string::npos ||
        tunables.find("glibc.malloc.hugetlb=2") != std::string::npos)
        return "on (GLIBC_TUNABLES=" + tunables + ")";
    if (tunables.find("glibc.malloc.hugetlb") != std::string::npos)
        return "off (GLIBC_TUNABLES=" + tunables + ")";
    std::string why = WhyNot();
    return "off (" + (why.empty() ? std::string("this program did not restart with it") : why) + ")";
}

}  // namespace abinitio
