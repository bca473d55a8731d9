// compat.h: what the library uses of C++20 and glibc that emscripten 3.1.6's libc++ 14 and musl
// lack, for the browser build only (force-included by web/CMakeLists.txt): std::bit_cast, the
// floating-point std::from_chars / std::to_chars, and rawmemchr.
#pragma once
#ifdef __cplusplus
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <type_traits>

#if !defined(__cpp_lib_bit_cast)
namespace std {
// std::bit_cast: the bits of from as a To of the same size.
template <class To, class From>
inline To bit_cast(const From &from) noexcept {
    static_assert(sizeof(To) == sizeof(From), "bit_cast needs equal sizes");
    To to;
    std::memcpy(&to, &from, sizeof to);
    return to;
}
}  // namespace std
#endif

namespace std {
// std::from_chars for float and double: strtof / strtod on a terminated copy (the C locale is the
// only one here), out of range as the standard's.
template <class T>
inline from_chars_result FromCharsReal(const char *first, const char *last, T &value) {
    std::string text(first, last);
    char *end = nullptr;
    errno = 0;
    T v = std::is_same_v<T, float> ? T(std::strtof(text.c_str(), &end)) : T(std::strtod(text.c_str(), &end));
    if (end == text.c_str()) return {first, errc::invalid_argument};
    const char *ptr = first + (end - text.c_str());
    if (errno == ERANGE) return {ptr, errc::result_out_of_range};
    value = v;
    return {ptr, errc()};
}
inline from_chars_result from_chars(const char *first, const char *last, float &value) {
    return FromCharsReal(first, last, value);
}
inline from_chars_result from_chars(const char *first, const char *last, double &value) {
    return FromCharsReal(first, last, value);
}
// std::to_chars for float: the shortest %g text that reads back as exactly value.
inline to_chars_result to_chars(char *first, char *last, float value) {
    char buffer[32];
    int n = 0;
    for (int precision = 1; precision <= 9; precision++) {
        n = std::snprintf(buffer, sizeof buffer, "%.*g", precision, double(value));
        if (std::strtof(buffer, nullptr) == value) break;
    }
    if (n < 0 || n > last - first) return {last, errc::value_too_large};
    std::memcpy(first, buffer, size_t(n));
    return {first + n, errc()};
}
}  // namespace std

// glibc's rawmemchr: the first c at or after s, which the caller knows is there.
inline const void *rawmemchr(const void *s, int c) { return std::memchr(s, c, SIZE_MAX - uintptr_t(s)); }
inline void *rawmemchr(void *s, int c) { return std::memchr(s, c, SIZE_MAX - uintptr_t(s)); }
#endif
