// MeshFile.cpp: the mesh readers' shared file loading, messages and exact number parsing.
#include "abinitio/MeshFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>

#include "abinitio/FileCheck.h"

namespace abinitio {

// Sets *error to "file:line: message" and returns false.
bool Fail(std::string *error, const std::string &filename, int line, std::string_view message) {
    if (error) {
        *error = filename;
        if (line > 0) *error += ":" + std::to_string(line);
        *error += ": ";
        error->append(message);
    }
    return false;
}

// Opens a regular file without blocking and reports its size.
bool OpenForReading(const std::string &filename, int &fd, size_t &size, std::string *error) {
    // O_NONBLOCK: a FIFO with no writer would otherwise block open() forever; fstat then refuses it.
    fd = open(filename.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return Fail(error, filename, 0, std::string("cannot open: ") + std::strerror(errno));
    struct stat st {};
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        close(fd);
        fd = -1;
        const char *why = NotRegularReason(st.st_mode);
        return Fail(error, filename, 0, why ? why : "cannot read its type");
    }
    size = size_t(st.st_size);
    return true;
}

// Unmaps a mapped file.
FileBytes::~FileBytes() {
    if (map) munmap(map, mapSize);
}

// Maps a large file, reads a small one.
bool ReadWholeFile(const std::string &filename, FileBytes &bytes, std::string *error) {
    int fd = -1;
    if (!OpenForReading(filename, fd, bytes.size, error)) return false;
    if (bytes.size >= (4u << 20)) {  // below a few MB, mapping costs more than it saves
        void *m = mmap(nullptr, bytes.size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
        if (m != MAP_FAILED) {
            close(fd);
            bytes.map = m, bytes.mapSize = bytes.size, bytes.data = static_cast<const char *>(m);
            return true;
        }
    }
    // small files (or no mapping): an ordinary read
    bytes.heap.reset(new char[bytes.size + 1]);
    size_t got = 0;
    while (got < bytes.size) {
        ssize_t r = read(fd, bytes.heap.get() + got, bytes.size - got);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) break;
        got += size_t(r);
    }
    close(fd);
    if (got != bytes.size) return Fail(error, filename, 0, "read error");
    bytes.data = bytes.heap.get();
    return true;
}

// Trims blanks from both ends of [p, end).
std::string_view RestOfLine(const char *p, const char *end) {
    while (p < end && IsBlank(*p)) p++;
    while (end > p && IsBlank(end[-1])) end--;
    return std::string_view(p, size_t(end - p));
}

// Quotes at most 40 characters of a token, unprintable ones as '?'.
std::string Quote(std::string_view token) {
    std::string s(token.substr(0, 40));
    for (char &c : s)
        if ((unsigned char)c < 32 || (unsigned char)c > 126) c = '?';
    return "'" + s + (token.size() > 40 ? "...'" : "'");
}

// Parses a float token with std::from_chars (which takes neither a '+' nor hex without a prefix here).
bool ParseFloat(std::string_view token, float &out, std::string &problem) {
    const char *b = token.data(), *e = b + token.size();
    if (b < e && *b == '+') b++;
    if (b == e || *b == '+') {
        problem = token.empty() ? "missing number" : "malformed number " + Quote(token);
        return false;
    }
    auto [ptr, ec] = std::from_chars(b, e, out);
    if (ec == std::errc::result_out_of_range && ptr == e) {
        // from_chars refuses underflow too; a tiny value is fine as its nearest float (maybe 0)
        double d = 0;
        auto r = std::from_chars(b, e, d);
        if (r.ec == std::errc() && std::fabs(d) < 1) {
            out = float(d);
            return true;
        }
        problem = "number out of range " + Quote(token);
        return false;
    }
    if (ec != std::errc() || ptr != e) {
        problem = "malformed number " + Quote(token);
        return false;
    }
    if (!std::isfinite(out)) {
        problem = "not a finite number " + Quote(token);
        return false;
    }
    return true;
}

// Parses an int token with std::from_chars.
bool ParseInt(std::string_view token, int &out) {
    const char *b = token.data(), *e = b + token.size();
    if (b < e && *b == '+') b++;
    if (b == e || *b == '+' || (*b == '-' && b + 1 < e && b[1] == '+')) return false;
    auto [ptr, ec] = std::from_chars(b, e, out);
    return ec == std::errc() && ptr == e;
}

}  // namespace abinitio
