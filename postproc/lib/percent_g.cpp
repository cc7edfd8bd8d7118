#include "percent_g.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>

namespace coast::post {

namespace {

using u128 = unsigned __int128;

constexpr uint64_t kPow10[] = {1,           10,           100,           1000,           10000,
                               100000,      1000000,      10000000,      100000000,      1000000000,
                               10000000000, 100000000000, 1000000000000};

char* writeSlow(char* out, double v) {
    return std::to_chars(out, out + kPercentGMax, v, std::chars_format::general, 6).ptr;
}

// The six digits D (100000..999999) and exponent X of a positive float m·2^e, rounded half to even as
// printf does: D·10^(X−5) is the value rounded to six significant digits. Exact for every float between
// 1e-5 and 1e9: the value times 10^(5−X) is then num / den with den a power of two (a shift of a 128-bit
// integer) or, for X ≥ 6, a 64-bit division.
void sixDigits(uint32_t m, int e, uint32_t& digits, int& exp10) {
    int x = static_cast<int>(std::floor((e + 23) * 0.30102999566398120));  // within one of log10: corrected below
    for (;;) {
        const int k = 5 - x;  // the value times 10^k should lie in [1e5, 1e6)
        u128 q, r, half;       // quotient, remainder, den / 2 (den even) — or, for den odd, the test below
        bool tie = false, above = false;
        if (k >= 0) {
            const u128 num = u128(m) * kPow10[k];
            if (e >= 0) {
                q = num << e;
                r = 0;
            } else {
                q = num >> -e;
                r = num & ((u128(1) << -e) - 1);
                half = u128(1) << (-e - 1);
                tie = r == half;
                above = r > half;
            }
        } else {
            const uint64_t num = e >= 0 ? uint64_t(m) << e : m, den = kPow10[-k] << (e >= 0 ? 0 : -e);
            q = num / den;
            r = num % den;
            tie = 2 * r == den;
            above = 2 * r > den;
        }
        if (q < 100000) {
            --x;
            continue;
        }
        if (q >= 1000000) {
            ++x;
            continue;
        }
        uint32_t d = static_cast<uint32_t>(q);
        if (above || (tie && (d & 1))) ++d;
        if (d == 1000000) {
            d = 100000;
            ++x;
        }
        digits = d;
        exp10 = x;
        return;
    }
}

}  // namespace

void appendPercentG(std::string& out, double v) {
    char b[kPercentGMax];
    out.append(b, writePercentG(b, v));
}

char* writePercentG(char* out, double v) {
    const float f = static_cast<float>(v);
    const double a = std::fabs(v);
    if (!(double(f) == v && a >= 1e-5 && a < 1e9)) return writeSlow(out, v);
    const uint32_t bits = std::bit_cast<uint32_t>(f);
    const uint32_t m = (bits & 0x7fffffu) | 0x800000u;  // normal floats only in this range
    const int e = static_cast<int>((bits >> 23) & 0xffu) - 127 - 23;
    uint32_t d;
    int x;
    sixDigits(m, e, d, x);
    char digit[6];
    for (int i = 5; i >= 0; --i, d /= 10) digit[i] = static_cast<char>('0' + d % 10);
    int last = 5;  // the last digit kept: trailing zeros go
    while (last > 0 && digit[last] == '0') --last;
    char* p = out;
    if (bits >> 31) *p++ = '-';
    if (x >= -4 && x < 6) {  // fixed: six significant digits, point after digit x
        if (x < 0) {
            *p++ = '0';
            *p++ = '.';
            for (int i = 0; i < -x - 1; ++i) *p++ = '0';
            for (int i = 0; i <= last; ++i) *p++ = digit[i];
        } else {
            for (int i = 0; i <= x; ++i) *p++ = digit[i];
            if (last > x) {
                *p++ = '.';
                for (int i = x + 1; i <= last; ++i) *p++ = digit[i];
            }
        }
    } else {  // d.ddddde±XX
        *p++ = digit[0];
        if (last > 0) {
            *p++ = '.';
            for (int i = 1; i <= last; ++i) *p++ = digit[i];
        }
        *p++ = 'e';
        *p++ = x < 0 ? '-' : '+';
        const int ax = x < 0 ? -x : x;
        if (ax >= 100) *p++ = static_cast<char>('0' + ax / 100);
        *p++ = static_cast<char>('0' + ax / 10 % 10);
        *p++ = static_cast<char>('0' + ax % 10);
    }
    return p;
}

}  // namespace coast::post
