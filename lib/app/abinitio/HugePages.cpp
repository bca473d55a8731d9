#include "abinitio/HugePages.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#if defined(__linux__) && defined(__GLIBC__)
#include <gnu/libc-version.h>
#include <sys/auxv.h>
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

// Set in the restarted process: it says the restart happened, and that it must not happen again.
constexpr const char *kRestarted = "ABINITIO_HUGEPAGE_RESTART";

// An environment variable's value, "" when unset.
std::string Env(const char *name) {
    const char *v = std::getenv(name);
    return v ? v : "";
}

// Why the machine or the way this process was started rules the restart out, or "".
std::string WhyNotHere() {
#if !defined(__linux__) || !defined(__GLIBC__)
    return "not Linux with glibc";
#elif defined(ABINITIO_SANITIZED)
    return "a sanitizer's malloc";
#else
    if (Env("LD_PRELOAD").find("vgpreload") != std::string::npos) return "running under valgrind";
    // run as `ld.so PROGRAM`, /proc/self/exe is the loader, which would need the program's name again
    if (getauxval(AT_BASE) == 0) return "started through the dynamic loader";
    if (getauxval(AT_SECURE)) return "raised privileges (glibc ignores the tunable there)";
    int major = 0, minor = 0;
    if (std::sscanf(gnu_get_libc_version(), "%d.%d", &major, &minor) != 2 || major < 2 ||
        (major == 2 && minor < 35))
        return std::string("glibc ") + gnu_get_libc_version() + " has no glibc.malloc.hugetlb";
    std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string mode((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (mode.find("[madvise]") == std::string::npos)
        return "transparent huge pages are not in madvise mode, the only one glibc's tunable acts in";
    return "";
#endif
}

}  // namespace

std::string HugePageMallocWhyNot() {
    if (!Env(kRestarted).empty()) return "";  // restarted: the tunable is ours
    if (Env("GLIBC_TUNABLES").find("glibc.malloc.hugetlb") != std::string::npos)
        return "GLIBC_TUNABLES=" + Env("GLIBC_TUNABLES") + " chose already";
    return WhyNotHere();
}

void RestartWithHugePageMalloc(char **argv) {
#if defined(__linux__) && defined(__GLIBC__)
    if (!Env(kRestarted).empty() || !HugePageMallocWhyNot().empty()) return;
    const char *old = std::getenv("GLIBC_TUNABLES");
    std::string before = old ? old : "", tunables = before;
    tunables += (tunables.empty() ? "" : ":") + std::string("glibc.malloc.hugetlb=1");
    if (setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0 || setenv(kRestarted, "1", 1) != 0) return;
    execv("/proc/self/exe", argv);
    // exec failed (no /proc?): go on in this process, its malloc and environment as they were
    if (old)
        setenv("GLIBC_TUNABLES", before.c_str(), 1);
    else
        unsetenv("GLIBC_TUNABLES");
    unsetenv(kRestarted);
#else
    (void)argv;
#endif
}

std::string HugePageMallocStatus() {
    std::string tunables = Env("GLIBC_TUNABLES");
    bool asked = tunables.find("glibc.malloc.hugetlb=1") != std::string::npos ||
                 tunables.find("glibc.malloc.hugetlb=2") != std::string::npos;
    std::string why = asked ? WhyNotHere() : HugePageMallocWhyNot();
    if (asked && why.empty()) return "on (GLIBC_TUNABLES=" + tunables + ")";
    return "off (" + (why.empty() ? std::string("this program did not restart with it") : why) + ")";
}

}  // namespace abinitio
