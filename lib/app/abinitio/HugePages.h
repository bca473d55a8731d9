// HugePages: the abinitio tool's malloc asks for transparent huge pages.
// Mesa's software rasterizer allocates its vertex and binning memory with malloc and touches it once:
// viewing a million triangles takes ~45,000 page faults of 4 KB (a third of the command's time) where
// 2 MB pages take ~6,500. glibc reads its malloc settings only when a process starts, so the tool
// starts itself again, once, with GLIBC_TUNABLES=glibc.malloc.hugetlb=1 added.
#pragma once

#include <string>

namespace abinitio {

// Replaces this process by the same program with the same arguments and glibc.malloc.hugetlb=1 in
// GLIBC_TUNABLES, where that helps: Linux with glibc 2.35 or later, transparent huge pages in madvise
// mode, no sanitizer or valgrind, and GLIBC_TUNABLES not already naming glibc.malloc.hugetlb (so the new
// process does not start again, and GLIBC_TUNABLES=glibc.malloc.hugetlb=0 opts out). Returns only if it did
// not.
void RestartWithHugePageMalloc(char **argv);

// "on", or "off" and why, for `abinitio info`.
std::string HugePageMallocStatus();

}  // namespace abinitio
