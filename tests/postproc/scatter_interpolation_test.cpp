// The scatter interpolation (each particle adds its terms to the points near it) against a brute-force
// evaluation over all pairs, and against the gather interpolation, on random particles: so that the fast
// path measuretool takes can never drift from the sums it stands for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "case_blocks.h"
#include "measure_points.h"
#include "particle_filter.h"
#include "point_bins.h"
#include "point_interpolator.h"
#include "scatter_interpolator.h"
#include "synthetic_data.h"

using namespace coast;
using namespace coast::post;

namespace {

// n random particles in [0, 1]³ (a plane y = 0.5 in 2-D): the first nbound fixed boundary (their own mass),
// the rest fluid; random velocities and densities.
PartSnapshot randomParticles(std::mt19937& g, uint32_t n, uint32_t nbound, double dp, bool twoD) {
    std::uniform_real_distribution<double> u(0, 1);
    std::uniform_real_distribution<float> v(-2, 2), rho(985, 1020);
    PartSnapshot s;
    s.info = test::syntheticRoot(dp, twoD, nbound, n - nbound);
    s.info.massBound = 0.7 * s.info.massFluid;  // a wrong mass per type shows in every sum
    for (uint32_t i = 0; i < n; ++i) {
        s.idp.push_back(i);
        s.pos.insert(s.pos.end(), {u(g), twoD ? 0.5 : u(g), u(g)});
        s.vel.insert(s.vel.end(), {v(g), v(g), v(g)});
        s.rhop.push_back(rho(g));
    }
    return s;
}

// Points inside, near the faces (low kernel sums) and outside the particles, and one NaN.
std::vector<Point3> randomPoints(std::mt19937& g, int n, bool twoD) {
    std::uniform_real_distribution<double> u(-0.1, 1.1);
    std::vector<Point3> p;
    for (int i = 0; i < n; ++i) p.push_back({u(g), twoD ? 0.5 : u(g), u(g)});
    p.push_back({0.5, 0.5, 0.5});
    p.push_back({0.5, 0.5, 1.0});
    p.push_back({3, 3, 3});
    p.push_back({std::numeric_limits<double>::quiet_NaN(), 0.5, 0.5});
    return p;
}

// Every particle the filter keeps against every point: the sums by their definition, in particle order.
std::vector<KernelSums> bruteForce(const PartSnapshot& s, const std::vector<Point3>& points, const SphKernel& k,
                                   const ParticleFilter& filter, const CaseBlocks& blocks, bool pressure,
                                   bool speed = true) {
    const EquationOfState eos = EquationOfState::of(s.info);
    BlockLookup lookup(blocks);
    std::vector<KernelSums> out(points.size());
    for (size_t q = 0; q < points.size(); ++q)
        for (size_t j = 0; j < s.size(); ++j) {
            const double* x = &s.pos[3 * j];
            if (!filter.keeps(lookup, s.idp[j], x)) continue;
            const double dx = x[0] - points[q][0], dy = x[1] - points[q][1], dz = x[2] - points[q][2];
            const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
            if (!(r < k.support())) continue;
            const double m = static_cast<float>(isBoundary(blocks.typeOf(s.idp[j])) ? s.info.massBound : s.info.massFluid);
            const double w = k.w(r), rho = s.rhop[j], vw = m / rho * w;
            const float* v = &s.vel[3 * j];
            KernelSums& a = out[q];
            a.kernelSum += vw;
            for (int c = 0; c < 3; ++c) a.vel[c] += vw * v[c];
            if (speed) a.velMag += vw * std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
            a.rhop += vw * rho;
            if (pressure) a.press += vw * eos.pressure(s.rhop[j]);
            ++a.neighbours;
        }
    return out;
}

// Sums of the same terms in another order: equal to a few units in the last place of their magnitude.
void expectSameSums(const KernelSums& a, const KernelSums& b, const std::string& where) {
    auto near = [&](double x, double y, const char* what) {
        EXPECT_NEAR(x, y, 1e-12 * (1 + std::abs(y))) << where << " " << what;
    };
    near(a.kernelSum, b.kernelSum, "kernel sum");
    for (int c = 0; c < 3; ++c) near(a.vel[c], b.vel[c], "vel");
    near(a.velMag, b.velMag, "vel.m");
    near(a.rhop / 1000, b.rhop / 1000, "rhop");
    near(a.press / 1e5, b.press / 1e5, "press");
    EXPECT_EQ(a.neighbours, b.neighbours) << where;
}

bool sameBits(const KernelSums& a, const KernelSums& b) {
    return a.kernelSum == b.kernelSum && a.vel == b.vel && a.velMag == b.velMag &&
           a.rhop == b.rhop && a.press == b.press && a.neighbours == b.neighbours;
}

void expectSameValues(const PointValues& a, const PointValues& b, const std::string& where) {
    ASSERT_EQ(a.valid, b.valid) << where;
    auto near = [&](double x, double y) { EXPECT_NEAR(x, y, 1e-5 * std::max(1.0, std::abs(y))) << where; };
    near(a.kernelSum, b.kernelSum);
    for (int c = 0; c < 3; ++c) near(a.vel[c], b.vel[c]);
    near(a.velMag, b.velMag);
    near(a.rhop, b.rhop);
    near(a.press, b.press);
}

struct Case {
    const char* name;
    bool twoD = false;
    KernelKind kernel = KernelKind::Wendland;
    const char* onlyType = "-all,+fluid";
    bool pressure = true;
    bool useDummy = true;
    double kcLimit = 0.5;
    bool box = false;  // particles inside [0.2, 0.8]³ only (the filter then decides per particle)
    bool speed = true;
};

}  // namespace

TEST(ScatterInterpolator, MatchesAllPairsOnRandomParticles) {
    const Case cases[] = {
        {"fluid, wendland, press", false, KernelKind::Wendland, "-all,+fluid", true, true},
        {"all types, cubic", false, KernelKind::CubicSpline, "+all", false, true},
        {"boundary only (a third of the particles), raw sums below a lower limit", false, KernelKind::Wendland, "-all,+bound",
         true, false, 0.12},
        {"2-D", true, KernelKind::Wendland, "-all,+fluid", true, true},
        {"all types in a box", false, KernelKind::Wendland, "+all", false, true, 0.5, true},
        {"fluid, no speed (vel.m not asked for)", false, KernelKind::Wendland, "-all,+fluid", false, true, 0.5, false, false},
    };
    for (const Case& c : cases) {
        std::mt19937 g(42);
        const uint32_t n = c.twoD ? 3000 : 12000, nbound = n / 3;
        const double dp = c.twoD ? 1.0 / std::sqrt(double(n)) : 1.0 / std::cbrt(double(n));
        PartSnapshot s = randomParticles(g, n, nbound, dp, c.twoD);
        const std::vector<Point3> points = randomPoints(g, 300, c.twoD);
        const CaseBlocks blocks = CaseBlocks::load("", "", s.info);
        ParticleFilter filter;
        filter.setTypes(c.onlyType);
        if (c.box) filter.setBox({0.2, 0.2, 0.2}, {0.8, 0.8, 0.8});
        InterpolationSettings set;
        set.twoD = c.twoD;
        set.pressure = c.pressure;
        set.speed = c.speed;
        set.useDummy = c.useDummy;
        set.kcLimit = c.kcLimit;
        set.dummy = -7;
        const SphKernel kernel(c.kernel, s.info.h, c.twoD);
        ScatterInterpolator scatter(kernel, set);
        scatter.setPoints(points);
        std::vector<PointValues> values;
        scatter.measure(s, filter, blocks, values);
        ASSERT_EQ(values.size(), points.size());
        const std::vector<KernelSums> truth = bruteForce(s, points, kernel, filter, blocks, c.pressure, c.speed);
        int valid = 0, invalid = 0;
        for (size_t q = 0; q < points.size(); ++q) {
            const std::string where = std::string(c.name) + ", point " + std::to_string(q);
            expectSameSums(scatter.sums()[q], truth[q], where);
            expectSameValues(values[q], shepardValues(truth[q], set), where);
            if (values[q].valid) {
                ++valid;
                EXPECT_GE(values[q].kernelSum, set.kcLimit) << where;
            } else {
                ++invalid;
                if (c.useDummy) EXPECT_EQ(values[q].vel[0], -7) << where;
                else EXPECT_DOUBLE_EQ(values[q].vel[0], truth[q].vel[0]) << where;
            }
        }
        // The case exercises both sides of the limit, and the far and NaN points see nothing.
        EXPECT_GT(valid, 20) << c.name;
        EXPECT_GT(invalid, 10) << c.name;
        EXPECT_EQ(scatter.sums()[points.size() - 2].neighbours, 0u) << c.name;
        EXPECT_EQ(scatter.sums()[points.size() - 1].neighbours, 0u) << c.name;
    }
}

TEST(ScatterInterpolator, MatchesTheGatherPathAndGivesTheSameBitsOnAnyThreads) {
    // Enough particles for several ranges, so the threads really split the work.
    std::mt19937 g(5);
    const uint32_t n = 3 * 262144 + 1234;
    PartSnapshot s = randomParticles(g, n, 0, 1.0 / std::cbrt(double(n)), false);
    ASSERT_GT(ScatterInterpolator::rangesFor(n), 1);
    const std::vector<Point3> points = randomPoints(g, 500, false);
    const CaseBlocks blocks = CaseBlocks::load("", "", s.info);
    ParticleFilter filter;
    filter.setTypes("-all,+fluid");
    InterpolationSettings set;
    const SphKernel kernel(KernelKind::Wendland, s.info.h, false);
    ScatterInterpolator one(kernel, set), two(kernel, set);
    one.setThreads(1);
    two.setThreads(2);
    one.setPoints(points);
    two.setPoints(points);
    std::vector<PointValues> a, b;
    one.measure(s, filter, blocks, a);
    two.measure(s, filter, blocks, b);
    std::vector<uint32_t> members;
    filter.select(s, blocks, members);
    std::vector<float> mass(s.size(), static_cast<float>(s.info.massFluid));
    PointInterpolator gather(kernel, set);
    gather.setParticles(s, members, mass);
    for (size_t q = 0; q < points.size(); ++q) {
        EXPECT_TRUE(sameBits(one.sums()[q], two.sums()[q])) << "point " << q;
        if (std::isfinite(points[q][0])) expectSameSums(one.sums()[q], gather.sums(points[q]), "point " + std::to_string(q));
    }
    EXPECT_GT(one.particlesUsed(), 0u);
    EXPECT_EQ(one.particlesUsed(), two.particlesUsed());
}

// A Wendland scatter over every particle type, with `points` binned, and what its sums are compared with.
struct AllTypesScatter {
    AllTypesScatter(const PartSnapshot& s, const std::vector<Point3>& points)
        : blocks(CaseBlocks::load("", "", s.info)), kernel(KernelKind::Wendland, s.info.h, false), scatter(kernel, set) {
        filter.setTypes("+all");
        scatter.setPoints(points);
    }
    CaseBlocks blocks;
    ParticleFilter filter;
    InterpolationSettings set;
    SphKernel kernel;
    ScatterInterpolator scatter;
};

// Particles in a Part file's order (a lattice, x fastest) and a few gauges in one corner: most blocks of
// particles meet no list and are passed over whole; NaN particles sit among them. Every pair still counts.
TEST(ScatterInterpolator, BlocksFarFromEveryGaugeArePassedOverAndNothingIsLost) {
    std::mt19937 g(11);
    std::uniform_real_distribution<float> v(-2, 2), rho(985, 1020);
    const int side = 40;
    const double dp = 1.0 / side;
    PartSnapshot s;
    s.info = test::syntheticRoot(dp, false, 0, uint32_t(side * side * side));
    for (int k = 0; k < side; ++k)
        for (int j = 0; j < side; ++j)
            for (int i = 0; i < side; ++i) {
                const uint32_t id = uint32_t(s.idp.size());
                s.idp.push_back(id);
                const double nan = std::numeric_limits<double>::quiet_NaN();
                if (id % 997 == 5) s.pos.insert(s.pos.end(), {nan, j * dp, k * dp});  // NaN, alone or in a row
                else if (id % 1499 == 7) s.pos.insert(s.pos.end(), {nan, nan, nan});
                else s.pos.insert(s.pos.end(), {i * dp, j * dp, k * dp});
                s.vel.insert(s.vel.end(), {v(g), v(g), v(g)});
                s.rhop.push_back(rho(g));
            }
    const std::vector<Point3> points{{0.1, 0.1, 0.1}, {0.12, 0.3, 0.05}, {0.9, 0.1, 0.1}, {0.5, 0.5, 0.95}};
    AllTypesScatter all(s, points);
    const CaseBlocks& blocks = all.blocks;
    const ParticleFilter& filter = all.filter;
    const InterpolationSettings& set = all.set;
    const SphKernel& kernel = all.kernel;
    ScatterInterpolator& scatter = all.scatter;
    std::vector<PointValues> values;
    scatter.measure(s, filter, blocks, values);
    const std::vector<KernelSums> truth = bruteForce(s, points, kernel, filter, blocks, true);
    for (size_t q = 0; q < points.size(); ++q) {
        expectSameSums(scatter.sums()[q], truth[q], "point " + std::to_string(q));
        EXPECT_GT(truth[q].neighbours, 20u) << "point " << q;
    }
    // The gauges reach a small part of the particles: blocks were there to pass over.
    size_t reached = 0;
    for (size_t i = 0; i < s.size(); ++i) reached += !scatter.bins().near(&s.pos[3 * i]).empty();
    EXPECT_LT(reached, s.size() / 4);

    // A block's box from every coordinate of every particle: here only every other particle (odd, or even),
    // and the very last one (alone at the end of a block), are near a gauge; the others are in the opposite
    // corner. Both corners, so each coordinate of each is once the box's low end and once its high end.
    const uint32_t n = 2 * 256 * 3 + 1;
    const Point3 corners[2] = {{0.88, 0.12, 0.09}, {0.12, 0.88, 0.91}};
    for (int parity = 0; parity < 2; ++parity)
        for (int c = 0; c < 2; ++c) {
            const Point3 near = corners[c], far = corners[1 - c];
            PartSnapshot t;
            t.info = s.info;
            size_t nearCount = 0;
            for (uint32_t i = 0; i < n; ++i) {
                t.idp.push_back(i);
                const double f = 0.002 * (i % 17);
                const bool isNear = int(i % 2) == parity || i == n - 1;
                const Point3& at = isNear ? near : far;
                t.pos.insert(t.pos.end(), {at[0] + f, at[1] - f, at[2] + f});
                t.vel.insert(t.vel.end(), {v(g), v(g), v(g)});
                t.rhop.push_back(rho(g));
                nearCount += isNear;
            }
            const std::vector<Point3> gauge{{near[0] + 0.02, near[1] - 0.02, near[2] + 0.01}};
            ScatterInterpolator one(kernel, set);
            one.setPoints(gauge);
            one.measure(t, filter, blocks, values);
            const std::string where = "parity " + std::to_string(parity) + ", corner " + std::to_string(c);
            expectSameSums(one.sums()[0], bruteForce(t, gauge, kernel, filter, blocks, true)[0], where);
            EXPECT_EQ(one.particlesUsed(), nearCount) << where;
        }
}

// Gauges far denser than the particles: a cell lists more points than the scatter's buffer holds, so each
// particle's list goes through in pieces; every pair still counts and each particle is counted once.
TEST(ScatterInterpolator, ListsLongerThanTheBufferGoThroughInPieces) {
    std::mt19937 g(23);
    PartSnapshot s = randomParticles(g, 4000, 0, 1.0 / std::cbrt(4000.0), false);
    std::uniform_real_distribution<double> u(-0.01, 0.01);
    std::vector<Point3> points;
    for (int i = 0; i < 2600; ++i) points.push_back({0.5 + u(g), 0.5 + u(g), 0.5 + u(g)});
    AllTypesScatter all(s, points);
    const CaseBlocks& blocks = all.blocks;
    const ParticleFilter& filter = all.filter;
    const SphKernel& kernel = all.kernel;
    ScatterInterpolator& scatter = all.scatter;
    ASSERT_GT(scatter.bins().near(points[0].data()).size(), size_t(2 * 1024)) << "lists too short for the test";
    std::vector<PointValues> values;
    scatter.measure(s, filter, blocks, values);
    const std::vector<KernelSums> truth = bruteForce(s, points, kernel, filter, blocks, true);
    for (size_t q = 0; q < points.size(); q += 37) expectSameSums(scatter.sums()[q], truth[q], "point " + std::to_string(q));
    size_t used = 0;  // particles within the support of some point
    const double r2 = kernel.support() * kernel.support();
    for (size_t i = 0; i < s.size(); ++i)
        for (const Point3& q : points) {
            const double dx = s.pos[3 * i] - q[0], dy = s.pos[3 * i + 1] - q[1], dz = s.pos[3 * i + 2] - q[2];
            if (dx * dx + dy * dy + dz * dz < r2) {
                ++used;
                break;
            }
        }
    EXPECT_GT(used, 10u);
    EXPECT_EQ(scatter.particlesUsed(), used);
}

TEST(ScatterInterpolator, MovingPointsAreBinnedAgain) {
    std::mt19937 g(9);
    PartSnapshot s = randomParticles(g, 8000, 0, 1.0 / std::cbrt(8000.0), false);
    const CaseBlocks blocks = CaseBlocks::load("", "", s.info);
    ParticleFilter filter;
    InterpolationSettings set;
    const SphKernel kernel(KernelKind::Wendland, s.info.h, false);
    ScatterInterpolator scatter(kernel, set);
    std::vector<PointValues> v;
    for (const Point3& p : {Point3{0.3, 0.4, 0.5}, Point3{0.7, 0.2, 0.6}}) {
        scatter.setPoints({p});
        scatter.measure(s, filter, blocks, v);
        expectSameSums(scatter.sums()[0], bruteForce(s, {p}, kernel, filter, blocks, set.pressure)[0], "moved point");
    }
}

TEST(PointBins, ListsEveryPointWithinReachOfACell) {
    std::mt19937 g(3);
    std::uniform_real_distribution<double> u(-1, 2);
    std::vector<Point3> points;
    for (int i = 0; i < 400; ++i) points.push_back({u(g), u(g), 0.3 * u(g)});
    const double reach = 0.21;
    PointBins bins;
    bins.build(points, reach);
    for (int t = 0; t < 20000; ++t) {
        const double p[3] = {u(g) * 1.2, u(g) * 1.2, 0.4 * u(g)};
        const auto near = bins.near(p);
        for (size_t q = 0; q < points.size(); ++q) {
            const double dx = p[0] - points[q][0], dy = p[1] - points[q][1], dz = p[2] - points[q][2];
            if (dx * dx + dy * dy + dz * dz < reach * reach) {
                ASSERT_NE(std::find(near.begin(), near.end(), uint32_t(q)), near.end()) << "point " << q << " missed";
            }
        }
    }
    const double nan[3] = {std::numeric_limits<double>::quiet_NaN(), 0, 0};
    EXPECT_TRUE(bins.near(nan).empty());
    // The batch form finds the same lists: inside, far beyond the grid on every side, and not a number.
    std::vector<double> pos;
    for (int t = 0; t < 3000; ++t)
        for (int k = 0; k < 3; ++k) pos.push_back(t % 7 == 0 ? 1e6 * u(g) - 5e5 : (t % 11 == 0 ? nan[0] : 1.5 * u(g)));
    std::vector<uint32_t> cells(3000);
    bins.lookup().cells(pos.data(), 3000, cells.data());
    for (int t = 0; t < 3000; ++t) {
        const auto a = bins.near(&pos[3 * t]), b = bins.lookup().listOf(cells[t]);
        ASSERT_TRUE(a.data() == b.data() && a.size() == b.size()) << "position " << t;
    }
    // anyListIn against every cell of random boxes (inside, straddling the grid's edge, far outside).
    const PointBins::Lookup lk = bins.lookup();
    for (int t = 0; t < 2000; ++t) {
        double lo[3], hi[3];
        for (int k = 0; k < 3; ++k) {
            const double a = 1.6 * u(g) - 0.8, b = a + 0.3 * (u(g) + 1) * (t % 5 == 0 ? 10 : 0.2);
            lo[k] = a, hi[k] = b;
        }
        int64_t c0[3], c1[3];
        for (int k = 0; k < 3; ++k) {
            auto cellOf = [&](double x) {
                return int64_t(std::min(std::max(0.0, (x - lk.origin[k]) * lk.inverseSize), lk.extent[k] - 1));
            };
            c0[k] = cellOf(lo[k]), c1[k] = cellOf(hi[k]);
        }
        bool any = false;
        for (int64_t z = c0[2]; z <= c1[2] && !any; ++z)
            for (int64_t y = c0[1]; y <= c1[1] && !any; ++y)
                for (int64_t x = c0[0]; x <= c1[0] && !any; ++x) {
                    const size_t c = size_t((z * lk.dims[1] + y) * lk.dims[0] + x);
                    any = lk.begin[c + 1] > lk.begin[c];
                }
        ASSERT_EQ(lk.anyListIn(lo, hi), any) << "box " << t;
    }
    // Gauges kilometres apart: the cells grow instead of the grid, and still find their points.
    PointBins sparse;
    sparse.build({{0, 0, 0}, {5000, 3000, 100}}, reach);
    EXPECT_LE(int64_t(sparse.cells()), PointBins::kMaxCells);
    const double atSecond[3] = {5000.1, 3000, 100};
    const auto near = sparse.near(atSecond);
    EXPECT_NE(std::find(near.begin(), near.end(), 1u), near.end());
}
