// SPH interpolation at points against analytic truths: kernels, cells, linear fields, elevation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "cell_grid.h"
#include "point_interpolator.h"
#include "synthetic_data.h"
#include "water_elevation.h"

using namespace coast;
using namespace coast::post;

namespace {

// A fluid-only snapshot built from synthetic particles.
PartSnapshot snapshotOf(const test::SyntheticParticles& p, double dp, bool twoD) {
    PartSnapshot s;
    s.info = test::syntheticRoot(dp, twoD, 0, p.size());
    s.pos = p.pos;
    s.vel = p.vel;
    s.rhop = p.rhop;
    s.idp.resize(p.size());
    for (size_t i = 0; i < p.size(); ++i) s.idp[i] = static_cast<uint32_t>(i);
    return s;
}

std::vector<uint32_t> everyIndex(size_t n) {
    std::vector<uint32_t> v(n);
    for (size_t i = 0; i < n; ++i) v[i] = static_cast<uint32_t>(i);
    return v;
}

}  // namespace

TEST(SphKernel, IntegratesToOne) {
    for (auto kind : {KernelKind::Wendland, KernelKind::CubicSpline}) {
        SphKernel k3(kind, 0.05, false), k2(kind, 0.05, true);
        double s3 = 0, s2 = 0;
        const int n = 20000;
        const double dr = k3.support() / n;
        for (int i = 0; i < n; ++i) {
            double r = (i + 0.5) * dr;
            s3 += 4 * std::numbers::pi * r * r * k3.w(r) * dr;
            s2 += 2 * std::numbers::pi * r * k2.w(r) * dr;
        }
        EXPECT_NEAR(s3, 1, 1e-6);
        EXPECT_NEAR(s2, 1, 1e-6);
        EXPECT_EQ(k3.w(k3.support()), 0);
    }
}

// n random positions in a flat slab (x, y in [-1, 2], z in [-0.3, 0.6]) and every `step`-th of them as members.
struct RandomSlab {
    std::vector<double> pos;
    std::vector<uint32_t> members;
};
RandomSlab randomSlab(std::mt19937& g, int n, uint32_t step) {
    std::uniform_real_distribution<double> u(-1, 2);
    RandomSlab s;
    for (int i = 0; i < n; ++i) s.pos.insert(s.pos.end(), {u(g), u(g), u(g) * 0.3});
    for (uint32_t i = 0; i < uint32_t(n); i += step) s.members.push_back(i);
    return s;
}

TEST(CellGrid, FindsExactlyThePairsWithinTheRadius) {
    std::mt19937 g(7);
    std::uniform_real_distribution<double> u(-1, 2);
    const auto [pos, members] = randomSlab(g, 3000, 2);  // only half are binned
    CellGrid grid;
    const double r = 0.17;
    grid.build(pos, members, r);
    for (int t = 0; t < 200; ++t) {
        std::array<double, 3> p{u(g), u(g), u(g) * 0.3};
        std::vector<uint32_t> found, truth;
        grid.forEachNear(p, r, [&](uint32_t i, double) { found.push_back(i); });
        for (uint32_t i : members) {
            double dx = pos[3 * i] - p[0], dy = pos[3 * i + 1] - p[1], dz = pos[3 * i + 2] - p[2];
            if (dx * dx + dy * dy + dz * dz < r * r) truth.push_back(i);
        }
        std::sort(found.begin(), found.end());
        ASSERT_EQ(found, truth);
    }
}

TEST(CellGrid, AReachBinsFewerParticlesAndFindsTheSameInTheSameOrder) {
    std::mt19937 g(11);
    std::uniform_real_distribution<double> u(-1, 2);
    const auto [pos, members] = randomSlab(g, 6000, 3);
    const double r = 0.13;
    std::vector<std::array<double, 3>> queries;
    for (int t = 0; t < 40; ++t) queries.push_back({u(g), u(g), u(g) * 0.3});
    std::vector<QueryBox> reach;
    for (const auto& q : queries) reach.push_back({q, q});
    reach.push_back({{0.2, 0.4, -0.1}, {0.2, 0.4, 0.5}});  // a column, as the elevation's bisection queries
    for (int t = 0; t <= 20; ++t) queries.push_back({0.2, 0.4, -0.1 + 0.03 * t});
    CellGrid all, near;
    all.build(pos, members, r);
    near.build(pos, members, r, &reach);
    EXPECT_LT(near.binned(), all.binned());
    for (const auto& q : queries) {
        std::vector<std::pair<uint32_t, double>> a, b;  // same particles, same order, same distances
        all.forEachNear(q, r, [&](uint32_t i, double d) { a.emplace_back(i, d); });
        near.forEachNear(q, r, [&](uint32_t i, double d) { b.emplace_back(i, d); });
        ASSERT_EQ(a, b);
    }
    bool threw = false;  // a query the reach did not announce is refused, never silently short of particles
    for (int t = 0; t < 200 && !threw; ++t) {
        try {
            near.forEachNear({u(g), u(g), u(g) * 0.3}, r, [](uint32_t, double) {});
        } catch (const std::logic_error&) {
            threw = true;
        }
    }
    EXPECT_TRUE(threw);
}

TEST(PointInterpolator, LinearFieldIsExactInsideTheFluid) {
    const double dp = 0.02;
    test::SyntheticParticles p;
    // v = (1 + 2x + 3y − z, −0.5 + x, 4z) on a 20×20×20 lattice; ρ uniform.
    test::addLattice(p, dp, 0, 0.38, 0, 0.38, 0, 0.38, [](double x, double y, double z) {
        return std::array<float, 3>{float(1 + 2 * x + 3 * y - z), float(-0.5 + x), float(4 * z)};
    });
    PartSnapshot s = snapshotOf(p, dp, false);
    std::vector<float> mass(s.size(), static_cast<float>(s.info.massFluid));
    std::mt19937 g(3);
    std::uniform_real_distribution<double> u(0.1, 0.28);  // more than one kernel support (0.069) inside
    for (auto kind : {KernelKind::Wendland, KernelKind::CubicSpline}) {
        InterpolationSettings set;
        set.correction = Correction::Linear;
        PointInterpolator lin(SphKernel(kind, s.info.h, false), set);
        lin.setParticles(s, everyIndex(s.size()), mass);
        PointInterpolator shep(SphKernel(kind, s.info.h, false), InterpolationSettings{});
        shep.setParticles(s, everyIndex(s.size()), mass);
        double worstLinear = 0, worstShepard = 0;
        for (int t = 0; t < 500; ++t) {
            const double x = u(g), y = u(g), z = u(g);
            // Field values themselves are floats in the files: truth rounded the same way is 1e-7 relative.
            const double truth[3] = {1 + 2 * x + 3 * y - z, -0.5 + x, 4 * z};
            PointValues a = lin.values({x, y, z}), b = shep.values({x, y, z});
            ASSERT_TRUE(a.valid);
            for (int k = 0; k < 3; ++k) {
                worstLinear = std::max(worstLinear, std::abs(a.vel[k] - truth[k]));
                worstShepard = std::max(worstShepard, std::abs(b.vel[k] - truth[k]));
            }
            EXPECT_NEAR(a.rhop, 1000, 1e-6);
        }
        EXPECT_LT(worstLinear, 1e-6);
        // Shepard only is MeasureTool's default: not exact off the lattice symmetry, but close.
        EXPECT_LT(worstShepard, 5e-4);
        // At a lattice node the neighbourhood is symmetric and Shepard is exact too.
        PointValues node = shep.values({0.2, 0.2, 0.2});
        EXPECT_NEAR(node.vel[0], 1 + 0.4 + 0.6 - 0.2, 1e-6);
    }
}

TEST(PointInterpolator, BelowTheKernelSumLimitGivesTheDummy) {
    const double dp = 0.02;
    test::SyntheticParticles p;
    test::addLattice(p, dp, 0, 0.2, 0, 0.2, 0, 0.2, [](double, double, double) { return std::array<float, 3>{2, 0, 0}; });
    PartSnapshot s = snapshotOf(p, dp, false);
    std::vector<float> mass(s.size(), static_cast<float>(s.info.massFluid));
    InterpolationSettings set;
    set.dummy = -999;
    PointInterpolator in(SphKernel(KernelKind::Wendland, s.info.h, false), set);
    in.setParticles(s, everyIndex(s.size()), mass);
    PointValues inside = in.values({0.1, 0.1, 0.1}), outside = in.values({0.1, 0.1, 0.5});
    EXPECT_NEAR(inside.kernelSum, 1, 0.01);
    EXPECT_NEAR(inside.vel[0], 2, 1e-6);
    EXPECT_NEAR(inside.velMag, 2, 1e-6);
    EXPECT_FALSE(outside.valid);
    EXPECT_EQ(outside.vel[0], -999);
    EXPECT_EQ(outside.rhop, -999);
}

TEST(WaterElevation, FlatStillSurfaceWithinAQuarterDp) {
    // Water of particles from z = 0 to z_top; the surface of the particle volume is z_top + dp/2.
    for (bool twoD : {false, true}) {
        const double dp = 0.02, ztop = 0.3;
        test::SyntheticParticles p;
        test::addLattice(p, dp, 0, 0.6, 0, twoD ? 0 : 0.6, 0, ztop);
        PartSnapshot s = snapshotOf(p, dp, twoD);
        std::vector<float> mass(s.size(), static_cast<float>(s.info.massFluid));
        InterpolationSettings set;
        set.twoD = twoD;
        PointInterpolator in(SphKernel(KernelKind::Wendland, s.info.h, twoD), set);
        in.setParticles(s, everyIndex(s.size()), mass);
        const double truth = ztop + dp / 2, threshold = twoD ? 0.4 : 0.5;
        for (double x : {0.2, 0.3137, 0.41}) {
            ElevationColumn col{x, twoD ? 0 : 0.277, {}};
            for (double z = 0.1; z < 0.5; z += 0.05) col.z.push_back(z);  // coarse points: the bisection refines
            double e = waterElevation(in, col, threshold, -1);
            EXPECT_NEAR(e, truth, dp / 4) << (twoD ? "2-D" : "3-D") << " x=" << x;
        }
        ElevationColumn dry{0.3, 0.3, {0.6, 0.7}};
        EXPECT_EQ(waterElevation(in, dry, threshold, -1), -1);
    }
}
