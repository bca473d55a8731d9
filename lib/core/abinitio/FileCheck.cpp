#include "abinitio/FileCheck.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace abinitio {

const char *NotRegularReason(unsigned mode) {
    if (S_ISREG(mode)) return nullptr;
    if (S_ISDIR(mode)) return "is a folder, not a regular file";
    if (S_ISFIFO(mode)) return "is a FIFO (named pipe), not a regular file";
    if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device, not a regular file";
    if (S_ISSOCK(mode)) return "is a socket, not a regular file";
    return "is not a regular file";
}

namespace {

// Checks a stat result against the rules of CheckRegularFile.
bool CheckStat(const std::string &path, const struct stat &st, uintmax_t maxBytes, std::string *error) {
    if (const char *why = NotRegularReason(st.st_mode)) {
        if (error) *error = path + ": " + why;
        return false;
    }
    if (maxBytes && uintmax_t(st.st_size) > maxBytes) {
        if (error)
            *error = path + ": is " + SizeInWords(uintmax_t(st.st_size)) + ", more than the " +
                     SizeInWords(maxBytes) + " this reader accepts";
        return false;
    }
    return true;
}

}  // namespace

std::string SizeInWords(uintmax_t bytes) {
    if (bytes < 1024 * 1024) return std::to_string(bytes) + " bytes";
    char text[32];
    std::snprintf(text, sizeof text, "%.1f MB", double(bytes) / (1024 * 1024));
    return text;
}

bool CheckRegularFile(const std::string &path, std::string *error, uintmax_t maxBytes, uintmax_t *size) {
    struct stat st;
    if (stat(path.c_str(), &st) != 0) {
        if (error) *error = path + ": cannot open: " + std::strerror(errno);
        return false;
    }
    if (!CheckStat(path, st, maxBytes, error)) return false;
    if (size) *size = uintmax_t(st.st_size);
    return true;
}

bool ReadTextFile(const std::string &path, std::string &text, std::string *error, uintmax_t maxBytes) {
    // O_NONBLOCK: open() of a FIFO with no writer returns at once instead of waiting for one.
    int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        if (error) *error = path + ": cannot open: " + std::strerror(errno);
        return false;
    }
    struct stat st;
    if (fstat(fd, &st) != 0) {
        if (error) *error = path + ": cannot read: " + std::strerror(errno);
        close(fd);
        return false;
    }
    if (!CheckStat(path, st, maxBytes, error)) {
        close(fd);
        return false;
    }
    text.assign(size_t(st.st_size), '\0');
    size_t got = 0;
    while (got < text.size()) {
        ssize_t r = read(fd, text.data() + got, text.size() - got);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) break;
        got += size_t(r);
    }
    close(fd);
    text.resize(got);  // a file that shrank while read is read as it now is
    return true;
}

}  // namespace abinitio
