// MeshFile.h: what the mesh readers (MeshIO.cpp, ObjReader.cpp) share: opening and loading a file
// safely, the "file:line: problem" messages, blank-separated tokens, exact number parsing with worded
// errors, and large arrays reserved on huge pages. Internal to lib/core: no public API here.
#pragma once
#include <sys/mman.h>

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace abinitio {

// Sets *error to "file:line: message" (line 0 leaves the line out) and returns false.
bool Fail(std::string *error, const std::string &filename, int line, std::string_view message);

// Opens filename for reading and gives its size; false with a message for a missing, unreadable or
// non-regular file (opened without blocking, so a FIFO is refused rather than waited on).
bool OpenForReading(const std::string &filename, int &fd, size_t &size, std::string *error);

// A whole file in memory. Large files are mapped rather than read: reading copies the bytes into fresh
// memory, whose first touch costs more than the parse itself. `data` points into the mapping, or into
// `heap` for a small or transcoded file.
struct FileBytes {
    const char *data = "";
    size_t size = 0;
    std::unique_ptr<char[]> heap;
    void *map = nullptr;
    size_t mapSize = 0;
    FileBytes() = default;
    FileBytes(const FileBytes &) = delete;
    FileBytes &operator=(const FileBytes &) = delete;
    ~FileBytes();
};

// Loads the whole of filename; false with a message for a missing, unreadable or non-regular file.
bool ReadWholeFile(const std::string &filename, FileBytes &bytes, std::string *error);

// Space, tab and the rarer blanks; '\r' too, so CRLF files need no special case inside a line.
inline bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The next blank-separated token of [p, end), advancing p past it; empty at the end of the line.
inline std::string_view NextToken(const char *&p, const char *end) {
    while (p < end && IsBlank(*p)) p++;
    const char *b = p;
    while (p < end && !IsBlank(*p)) p++;
    return std::string_view(b, size_t(p - b));
}

// The whole rest of a line without surrounding blanks (a group or material name may hold spaces).
std::string_view RestOfLine(const char *p, const char *end);

// The token quoted for an error message, shortened so a megabyte of garbage stays one line.
std::string Quote(std::string_view token);

// Parses a whole token as a finite float, exactly rounded (std::from_chars); on failure sets problem.
// Accepts a leading '+' and forms like "2." and ".5".
bool ParseFloat(std::string_view token, float &out, std::string &problem);

// Parses a whole token as an int (a leading '+' allowed).
bool ParseInt(std::string_view token, int &out);

// Reserves room for n elements in an empty vector and, for a large one, asks for transparent huge pages:
// fresh memory is paid for at its first touch, page by page, and a 2 MB page costs about what a 4 KB
// one does (on this project's virtual machines 4 KB faults run at ~0.1 GB/s, huge ones at ~0.6 GB/s).
template <class T>
void ReserveLarge(std::vector<T> &v, size_t n) {
    v.reserve(n);
    constexpr uintptr_t kHuge = 2u << 20;
    if (v.capacity() * sizeof(T) < 2 * kHuge) return;
    uintptr_t b = reinterpret_cast<uintptr_t>(v.data()), e = b + v.capacity() * sizeof(T);
    uintptr_t first = (b + kHuge - 1) & ~(kHuge - 1), last = e & ~(kHuge - 1);
    if (last > first) madvise(reinterpret_cast<void *>(first), last - first, MADV_HUGEPAGE);  // a hint
}

// Runs a reader, turning any exception (out of memory, above all) into a false return, and clearing the
// outputs on failure so a caller never sees half a mesh.
template <class Body, class Clear>
bool Guarded(const std::string &filename, std::string *error, Body body, Clear clear) {
    bool ok = false;
    try {
        ok = body();
    } catch (const std::bad_alloc &) {
        ok = Fail(error, filename, 0, "out of memory");
    } catch (const std::exception &e) {
        ok = Fail(error, filename, 0, e.what());
    } catch (...) {
        ok = Fail(error, filename, 0, "unexpected error");
    }
    if (!ok) clear();
    return ok;
}

}  // namespace abinitio
