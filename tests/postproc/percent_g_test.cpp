// The CSV's number format against printf's %g itself, on the floats measuretool writes and beyond.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "percent_g.h"

using coast::post::appendPercentG;

namespace {

std::string printfG(double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}

std::string ours(double v) {
    std::string s;
    appendPercentG(s, v);
    return s;
}

}  // namespace

TEST(PercentG, EqualsPrintfOnRandomFloats) {
    std::mt19937 g(17);
    std::uniform_int_distribution<uint32_t> bits;
    int checked = 0;
    for (int i = 0; i < 1000000; ++i) {  // every magnitude: the fast path's range and the fallback's
        const float f = std::bit_cast<float>(bits(g));
        if (std::isnan(f)) continue;
        ASSERT_EQ(ours(f), printfG(f)) << std::hexfloat << f;
        ++checked;
    }
    std::uniform_real_distribution<double> exp10(-6, 10);
    for (int i = 0; i < 1000000; ++i) {  // magnitudes of results
        const float f = static_cast<float>((i % 2 ? -1 : 1) * std::pow(10.0, exp10(g)));
        ASSERT_EQ(ours(f), printfG(f)) << std::hexfloat << f;
    }
    EXPECT_GT(checked, 900000);
}

TEST(PercentG, EqualsPrintfAtRoundingEdges) {
    // Halfway cases, rounding up to the next power of ten, the fixed/e-notation switches, non-floats.
    const double v[] = {0.0, -0.0, 1, -1, 0.5, 0.1, 1e-4, 9.99995e-5, 0.0001, 1e-5, 123456, 999999, 999999.5, 1e6,
                        999999.4375, 1e9, 2.5, 1.0 / 3, 0.333333343267, 9.9999995, 99999.95, 1e-300, 1e300, -2.5e-7,
                        std::numeric_limits<double>::infinity(), 0.05 * 7, 12345678901.0, 0.1 + 0.2};
    for (double d : v) {
        EXPECT_EQ(ours(d), printfG(d)) << d;
        const float f = static_cast<float>(d);
        EXPECT_EQ(ours(f), printfG(f)) << std::hexfloat << f;
        float down = f, up = f;
        for (int k = 0; k < 3; ++k) {  // the neighbouring floats
            down = std::nextafter(down, -INFINITY);
            up = std::nextafter(up, INFINITY);
            EXPECT_EQ(ours(down), printfG(down)) << std::hexfloat << down;
            EXPECT_EQ(ours(up), printfG(up)) << std::hexfloat << up;
        }
    }
}
