// The one rule by which both backends exclude particles (the host's pass and the GPU's cell sort).
#include <gtest/gtest.h>

#include <limits>

#include "physics/exclusion_rule.h"

using namespace coast::sph;

TEST(ExclusionRule, ReasonsInOrderAndLimitsInclusive) {
    const ExclusionLimits l{{0, 0, 0}, {1, 0.5, 2}, 700.f, 1300.f};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    EXPECT_EQ(exclusionOf(l, {0.5, 0.25, 1}, 1000.f, false), Exclusion::Kept);
    EXPECT_EQ(exclusionOf(l, {1, 0.5, 2}, 1300.f, false), Exclusion::Kept);  // on the limits: kept
    EXPECT_EQ(exclusionOf(l, {0, 0, 0}, 700.f, false), Exclusion::Kept);
    EXPECT_EQ(exclusionOf(l, {1.0000001, 0.25, 1}, 1000.f, false), Exclusion::Position);
    EXPECT_EQ(exclusionOf(l, {0.5, -1e-9, 1}, 1000.f, false), Exclusion::Position);
    EXPECT_EQ(exclusionOf(l, {0.5, 0.25, 2.5}, 1000.f, false), Exclusion::Position);
    EXPECT_EQ(exclusionOf(l, {0.5, 0.25, 1}, 699.f, false), Exclusion::Density);
    EXPECT_EQ(exclusionOf(l, {0.5, 0.25, 1}, 1301.f, false), Exclusion::Density);
    EXPECT_EQ(exclusionOf(l, {3, 0.25, 1}, 1301.f, false), Exclusion::Position);  // position before density
    EXPECT_EQ(exclusionOf(l, {nan, 0.25, 1}, 1000.f, false), Exclusion::NotFinite);
    EXPECT_EQ(exclusionOf(l, {3, 0.25, 1}, inf, false), Exclusion::NotFinite);  // not finite before all
    // Boundary particles: only a broken density counts, wherever they are.
    EXPECT_EQ(exclusionOf(l, {5, 5, 5}, 500.f, true), Exclusion::Kept);
    EXPECT_EQ(exclusionOf(l, {0.5, 0.25, 1}, 1301.f, true), Exclusion::BrokenBoundary);
    EXPECT_EQ(exclusionOf(l, {0.5, 0.25, 1}, std::numeric_limits<float>::quiet_NaN(), true), Exclusion::BrokenBoundary);
}
