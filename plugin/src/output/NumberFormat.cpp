#include "hsm/output/NumberFormat.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <charconv>
#include <cstdio>
#include <system_error>

namespace hsm {

namespace {

std::size_t printfStyle(char (&buf)[kMaxNumberChars], double x, int significant)
{
    // to_chars is used because snprintf("%.*g") parses its format and takes the
    // locale on every call: it was 16 % of a CSV-writing run (docs/performance.md).
    const auto r = std::to_chars(buf, buf + kMaxNumberChars, x, std::chars_format::general, significant);
    if (r.ec == std::errc()) return static_cast<std::size_t>(r.ptr - buf);
    // Unreachable for significant <= 17 (at most 24 characters); kept so that a
    // caller asking for more digits still gets the printf text, not garbage.
    const int n = std::snprintf(buf, kMaxNumberChars, "%.*g", significant, x);
    return n < 0 ? 0 : std::min<std::size_t>(static_cast<std::size_t>(n), kMaxNumberChars - 1);
}

// 10^0 .. 10^27, each exact in an x87 long double (5^27 < 2^64).
constexpr long double kPow10[] = {1e0L, 1e1L, 1e2L, 1e3L, 1e4L, 1e5L, 1e6L, 1e7L, 1e8L, 1e9L, 1e10L, 1e11L, 1e12L, 1e13L,
                                  1e14L, 1e15L, 1e16L, 1e17L, 1e18L, 1e19L, 1e20L, 1e21L, 1e22L, 1e23L, 1e24L, 1e25L,
                                  1e26L, 1e27L};

// 10^0 .. 10^16 as integers.
constexpr std::uint64_t kPow10Int[] = {1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull, 1000000ull, 10000000ull,
                                       100000000ull, 1000000000ull, 10000000000ull, 100000000000ull,
                                       1000000000000ull, 10000000000000ull, 100000000000000ull,
                                       1000000000000000ull, 10000000000000000ull};

/// |x| * 10^k, k in [-27, 27], with one rounding to a 64-bit mantissa.
inline long double scaled(double ax, int k)
{
    return k >= 0 ? static_cast<long double>(ax) * kPow10[k] : static_cast<long double>(ax) / kPow10[-k];
}

}  // namespace

std::size_t formatNumberTo(char (&buf)[kMaxNumberChars], double x, int significant)
{
    // The fast path (header, Theory): M = |x| 10^(P-1-X) in 64-bit long double arithmetic,
    // rounded to an integer of P digits, unless M lies so near a half-integer that the
    // rounding error of M could decide it, or x is outside the range the exact powers of
    // ten cover; then to_chars decides.
    // x87's 80-bit format, whose low 8 bytes (little-endian) are the significand: read below.
#if defined(__x86_64__) || defined(__i386__)
    constexpr bool kWideLongDouble = std::numeric_limits<long double>::digits == 64;
#else
    constexpr bool kWideLongDouble = false;
#endif
    const int P = significant == 0 ? 1 : significant;
    const double ax = std::fabs(x);
    if (!kWideLongDouble || P > 15 || !(ax >= 1e-12 && ax < 1e26)) return printfStyle(buf, x, significant);
    std::uint64_t bits;
    std::memcpy(&bits, &ax, sizeof bits);
    const int e2 = static_cast<int>(bits >> 52) - 1022;  // 2^(e2-1) <= ax < 2^e2 (ax is normal here)
    // floor((e2 - 1) log10 2): the decimal exponent X of ax, or one below (78913 / 2^18 ~ log10 2,
    // exact for |e2| < 1000; >> of a negative int rounds down with GCC and Clang).
    int X = ((e2 - 1) * 78913) >> 18;
    long double M = scaled(ax, P - 1 - X);
    if (M >= kPow10[P]) M = scaled(ax, P - 1 - ++X);
    // M has relative error <= 2^-64 (the power is exact, one rounding); the margin is 16x that.
    // floor(M), 0 < M < 10^16 < 2^63, without converting a long double to an integer: that
    // conversion truncates, so x87 code switches the rounding mode (fldcw) around a fistp
    // whose result is reloaded from memory, a stall that made this function twice as slow as
    // its instruction count (perf, the NBDL run). Adding 2^63 rounds M to the nearest integer
    // R in the default rounding mode (the spacing of long doubles in [2^63, 2^64) is 1), and
    // the sum's 64-bit significand, the low 8 bytes of the x87 format, is 2^63 + R.
    const long double big = M + 0x1p63L;
    std::uint64_t whole;
    std::memcpy(&whole, &big, sizeof whole);
    whole -= std::uint64_t{1} << 63;
    long double R = big - 0x1p63L;  // R, exactly
    if (R > M) {                    // R = floor(M) + 1
        R -= 1;
        --whole;
    }
    const long double frac = M - R;
    const long double fromHalf = frac - 0.5L;
    const long double margin = kPow10[P] * 8.7e-19L;
    if (fromHalf <= margin && fromHalf >= -margin) return printfStyle(buf, x, significant);
    std::uint64_t m = whole + (fromHalf > 0 ? 1 : 0);
    const std::uint64_t top = kPow10Int[P];
    if (m >= top) {  // 9.99..95 rounded into the next decade
        m /= 10;
        ++X;
    }
    if (m < top / 10) return printfStyle(buf, x, significant);  // X was two below: not expected, but be exact
    char digits[16];
    for (int k = P - 1; k >= 0; --k) {
        digits[k] = static_cast<char>('0' + m % 10);
        m /= 10;
    }
    int d = P;
    while (d > 1 && digits[d - 1] == '0') --d;  // %g drops trailing zeros
    char* p = buf;
    if (x < 0) *p++ = '-';
    if (X >= -4 && X < P) {
        if (X < 0) {
            *p++ = '0';
            *p++ = '.';
            for (int k = 0; k < -X - 1; ++k) *p++ = '0';
            for (int k = 0; k < d; ++k) *p++ = digits[k];
        } else {
            for (int k = 0; k <= X; ++k) *p++ = k < d ? digits[k] : '0';
            if (d > X + 1) {
                *p++ = '.';
                for (int k = X + 1; k < d; ++k) *p++ = digits[k];
            }
        }
    } else {
        *p++ = digits[0];
        if (d > 1) {
            *p++ = '.';
            for (int k = 1; k < d; ++k) *p++ = digits[k];
        }
        *p++ = 'e';
        *p++ = X < 0 ? '-' : '+';
        const int e = X < 0 ? -X : X;  // |X| < 100 in this range
        *p++ = static_cast<char>('0' + e / 10);
        *p++ = static_cast<char>('0' + e % 10);
    }
    return static_cast<std::size_t>(p - buf);
}

std::string formatNumber(double x, int significant)
{
    char buf[kMaxNumberChars];
    return std::string(buf, formatNumberTo(buf, x, significant));
}

std::string formatSeconds(double t) { return formatNumber(t, 9) + " s"; }

}  // namespace hsm
