// HugePages: the abinitio tool's malloc asks for transparent huge pages.
// Mesa's software rasterizer allocates its vertex and binning memory with malloc and touches it once:
// viewing a million triangles takes ~45,000 page faults of 4 KB (a third of the command's time) where
// 2 MB pages take ~6,500. glibc reads its malloc settings only when a process starts, so the tool
// starts itself again, once, with GLIBC_TUNABLES=glibc.malloc.hugetlb=1 added.
#pragma once

#include <string>

namespace abinitio {

// Replaces this process by the same program with the same arguments and glibc.malloc.hugetlb=1 added
// to GLIBC_TUNABLES, unless HugePageMallocWhyNot() gives a reason not to. Returns only if it did not
// (and then with the environment as it was).
void RestartWithHugePageMalloc(char **argv);

// Why this process does not restart with huge pages for malloc, or "" if it would (or just did).
// Reasons: not Linux with glibc 2.35 or later; transparent huge pages not in madvise mode (the only
// mode in which glibc acts on the tunable); a sanitizer build or valgrind (their own malloc; valgrind
// would not follow the new process); started through the dynamic loader or with raised privileges
// (where glibc drops the tunable, so the restart would repeat); GLIBC_TUNABLES already naming
// glibc.malloc.hugetlb (so GLIBC_TUNABLES=glibc.malloc.hugetlb=0 opts out).
std::string HugePageMallocWhyNot();

// "on", or "off" and why, for `abinitio info`.
std::string HugePageMallocStatus();

}  // namespace abinitio
