// ParseNumber.h: the mesh readers' fast number parsing. The common decimal forms are read in a few
// instructions and still exactly rounded; what the fast path cannot read exactly (more than 19 digits,
// exponents beyond 10^+-22, "nan", malformed text) it declines, and the caller falls back to
// std::from_chars, which also words the error.
#pragma once
#include <bit>
#include <cstdint>
#include <cstring>

namespace abinitio {

namespace detail {

// 10^0 .. 10^22: every one exact in a double.
inline constexpr double kPow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                      1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
// 10^-0 .. 10^-22, each the double nearest it (within half an ulp).
inline constexpr double kPow10Negative[23] = {1e-0,  1e-1,  1e-2,  1e-3,  1e-4,  1e-5,  1e-6,  1e-7,
                                              1e-8,  1e-9,  1e-10, 1e-11, 1e-12, 1e-13, 1e-14, 1e-15,
                                              1e-16, 1e-17, 1e-18, 1e-19, 1e-20, 1e-21, 1e-22};

// True for '0'..'9'.
inline bool IsDigit(char c) { return unsigned(c - '0') < 10; }

// Reads the run of decimal digits at p, eight bytes at a time (a SWAR parse: the text must be readable
// 16 bytes past its end), adding them to value; returns how many there were. Past 19 digits the value
// is meaningless and the caller declines.
[[gnu::always_inline]] inline int ReadDigits(const char *&p, uint64_t &value) {
    int count = 0;
    for (;;) {
        uint64_t chunk;
        std::memcpy(&chunk, p, 8);
        uint64_t x = chunk ^ 0x3030303030303030ull;  // a digit's byte becomes its value 0..9
        // a byte is no digit if its high nibble is not 3, or its low nibble is above 9 (x + 6 > 15);
        // a carry out of a non-digit byte only touches bytes after it, which are not looked at
        uint64_t nondigit = ((chunk & 0xF0F0F0F0F0F0F0F0ull) ^ 0x3030303030303030ull) |
                            ((x + 0x0606060606060606ull) & 0xF0F0F0F0F0F0F0F0ull);
        int n = nondigit ? std::countr_zero(nondigit) / 8 : 8;
        if (n == 0) return count;
        x <<= 8 * (8 - n);  // the n digits as the last of eight, after leading zeros
        x = x * 10 + (x >> 8);
        x = (((x & 0x000000FF000000FFull) * (100 + (1000000ull << 32))) +
             (((x >> 16) & 0x000000FF000000FFull) * (1 + (10000ull << 32)))) >>
            32;
        static constexpr uint64_t kScale[9] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};
        value = value * kScale[n] + x;
        p += n, count += n;
        if (n < 8 || count > 19) return count;
    }
}

}  // namespace detail

// Parses [+-]digits[.digits][(e|E)[+-]digits] at p (readable 16 bytes past the text) into out and returns the
// end of the number, or nullptr when this fast path declines (see above). The result is the float nearest the
// decimal value, as strtof gives: a mantissa of at most 2^53 is an exact double, and so is 10^k for k <= 22,
// while 10^-k is within half an ulp; so one multiply gives a double within 2 ulps of the decimal value, and
// rounding that double to float gives the float nearest the value unless the double lies within a few
// ulps of a midpoint between two floats, which is declined (about one number in 60 million).
[[gnu::always_inline]] inline const char *ParseFloatFast(const char *p, float &out) {
    bool negative = *p == '-';
    p += (*p == '-' || *p == '+');
    uint64_t mantissa = 0;
    int count = 0, exponent = 0;
    if (detail::IsDigit(p[0]) && p[1] == '.')  // one digit before the point: the commonest case
        mantissa = unsigned(*p++ - '0'), count = 1;
    else
        count = detail::ReadDigits(p, mantissa);
    if (*p == '.') {
        int fraction = detail::ReadDigits(++p, mantissa);
        count += fraction, exponent = -fraction;
    }
    // no digits, or more than 64 bits hold (leading zeros count too: such numbers are rare)
    if (count - 1u > 18u) return nullptr;
    if ((*p | 0x20) == 'e') {
        p++;
        bool down = *p == '-';
        p += (*p == '-' || *p == '+');
        uint64_t e = 0;
        if (detail::ReadDigits(p, e) - 1u > 4u) return nullptr;  // no digits, or beyond any float
        exponent += down ? -int(e) : int(e);
    }
    if (mantissa == 0) {
        out = negative ? -0.0f : 0.0f;
        return p;
    }
    if (mantissa > (uint64_t(1) << 53) || exponent < -22 || exponent > 22) return nullptr;
    double d =
        double(mantissa) * (exponent < 0 ? detail::kPow10Negative[-exponent] : detail::kPow10[exponent]);
    // a double with its low 29 bits 1000...0 is halfway between two floats (1e-22 <= d < 1e38: normal);
    // declined within 4 ulps of that, twice the product's error
    if (((std::bit_cast<uint64_t>(d) & 0x1FFFFFFF) - (0x10000000 - 4)) < 9) return nullptr;
    out = float(negative ? -d : d);
    return p;
}

// Parses [+-]digits at p (readable 16 bytes past the text; at most 9 digits, so no overflow) into out and
// returns the end, or nullptr when it declines (no digits, or more than 9: the caller's exact parser
// decides). A digit at a time: indices are short, and this takes about half the instructions of the
// eight-byte parse ReadDigits does (whose multiplies are one long dependency chain).
[[gnu::always_inline]] inline const char *ParseIntFast(const char *p, int &out) {
    bool negative = *p == '-';
    p += (*p == '-' || *p == '+');
    unsigned d = unsigned(*p - '0');
    if (d > 9) return nullptr;
    uint32_t value = d;
    int n = 1;
    while ((d = unsigned(p[n] - '0')) <= 9) {
        value = value * 10 + d;
        if (++n > 9) return nullptr;
    }
    out = negative ? -int(value) : int(value);
    return p + n;
}

}  // namespace abinitio
