// ParseNumber.h: the mesh readers' fast number parsing. The common decimal forms are read in a few
// instructions and still exactly rounded; what the fast path cannot read exactly (more than 19 digits,
// exponents beyond 10^+-22, "nan", malformed text) it declines, and the caller falls back to
// std::from_chars, which also words the error.
#pragma once
#include <bit>
#include <cstdint>

namespace abinitio {

namespace detail {

// 10^0 .. 10^22: every one exact in a double.
inline constexpr double kPow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                      1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// True for '0'..'9'.
inline bool IsDigit(char c) { return unsigned(c - '0') < 10; }

}  // namespace detail

// Parses [+-]digits[.digits][(e|E)[+-]digits] at p into out and returns the end of the number, or
// nullptr when this fast path declines (see above). The result is the float nearest the decimal value,
// as strtof gives: a mantissa of at most 2^53 and a power of ten of at most 22 are exact doubles, so
// one multiply or divide rounds once to double; rounding that double to float again is exact unless
// it lies just on the midpoint between two floats, which is declined too.
inline const char *ParseFloatFast(const char *p, float &out) {
    using detail::IsDigit;
    bool negative = *p == '-';
    p += (*p == '-' || *p == '+');
    uint64_t mantissa = 0;
    const char *first = p;
    while (*p == '0') p++;  // leading zeros are no digits of the mantissa
    const char *digits = p;
    while (IsDigit(*p)) mantissa = mantissa * 10 + unsigned(*p++ - '0');
    int count = int(p - digits), exponent = 0;
    bool any = p > first;
    if (*p == '.') {
        const char *fraction = ++p;
        if (count == 0)
            while (*p == '0') p++;
        const char *significant = p;
        while (IsDigit(*p)) mantissa = mantissa * 10 + unsigned(*p++ - '0');
        count += int(p - significant);
        exponent = -int(p - fraction);
        any |= p > fraction;
    }
    if (!any || count > 19) return nullptr;  // no digits, or more than 64 bits hold
    if ((*p | 0x20) == 'e') {
        p++;
        bool down = *p == '-';
        p += (*p == '-' || *p == '+');
        if (!IsDigit(*p)) return nullptr;
        int e = 0;
        while (IsDigit(*p)) e = e < 10000 ? e * 10 + (*p - '0') : e, p++;
        exponent += down ? -e : e;
    }
    if (mantissa == 0) {
        out = negative ? -0.0f : 0.0f;
        return p;
    }
    if (mantissa > (uint64_t(1) << 53) || exponent < -22 || exponent > 22) return nullptr;
    double d = exponent < 0 ? double(mantissa) / detail::kPow10[-exponent]
                            : double(mantissa) * detail::kPow10[exponent];
    // a double with its low 29 bits 1000...0 is halfway between two floats (1e-22 <= d < 1e38: normal)
    if ((std::bit_cast<uint64_t>(d) & 0x1FFFFFFF) == 0x10000000) return nullptr;
    out = float(negative ? -d : d);
    return p;
}

// Parses [+-]digits at p (at most 9 digits, so no overflow) into out and returns the end, or nullptr
// when it declines (no digits, or more than 9: the caller's exact parser decides).
inline const char *ParseIntFast(const char *p, int &out) {
    bool negative = *p == '-';
    p += (*p == '-' || *p == '+');
    const char *digits = p;
    int value = 0;
    while (detail::IsDigit(*p) && p - digits < 9) value = value * 10 + (*p++ - '0');
    if (p == digits || detail::IsDigit(*p)) return nullptr;
    out = negative ? -value : value;
    return p;
}

}  // namespace abinitio
