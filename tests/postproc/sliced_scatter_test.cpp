// measuretool's scatter reads each Part file in slices as it sums them: the slices must hold what a whole read
// holds (Posd and float Pos, widened), the sums must be the in-memory snapshot's bit for bit, and a file cut
// short under the tool must stop it with a read error.
#include <gtest/gtest.h>

#include <cfloat>
#include <filesystem>
#include <random>

#include "case_blocks.h"
#include "coast/error.h"
#include "measure_points.h"
#include "part_snapshot.h"
#include "particle_filter.h"
#include "scatter_interpolator.h"
#include "synthetic_data.h"
#include "test_support.h"

using namespace coast;
using namespace coast::post;
namespace fs = std::filesystem;

namespace {

// n random particles in [0, 1]³ (the first tenth fixed boundary), written as one Part file with Posd or float Pos.
std::string writeRandomPart(const fs::path& dir, uint32_t n, bool posDouble, uint32_t seed, bool twoD = false) {
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::uniform_real_distribution<float> v(-2, 2), rho(985, 1020);
    std::vector<uint32_t> idp(n);
    std::vector<double> posd;
    std::vector<float> pos, vel, rhop;
    for (uint32_t i = 0; i < n; ++i) {
        idp[i] = i;
        const double x = u(g), y = twoD ? 0.375 : u(g), z = u(g);
        if (posDouble) posd.insert(posd.end(), {x, y, z});
        else pos.insert(pos.end(), {float(x), float(y), float(z)});
        vel.insert(vel.end(), {v(g), v(g), v(g)});
        rhop.push_back(rho(g));
    }
    PartRootInfo root = test::syntheticRoot(0.02, twoD, n / 10, n - n / 10);
    root.massBound = 0.7 * root.massFluid;  // a wrong mass per type shows in every sum
    if (twoD) root.data2dPosY = DBL_MAX;    // "the y of the first particle"
    PartState st;
    st.cpart = 7;
    st.timeStep = 1.25;
    st.npok = n;
    PartArraysView a;
    a.idp = idp;
    if (posDouble) a.posd = posd;
    else a.pos = pos;
    a.vel = vel;
    a.rhop = rhop;
    fs::create_directories(dir);
    const std::string path = (dir / partFileName(7)).string();
    writePartDataFile(path, root, st, a);
    return path;
}

// n random points in and around [0, 1]³.
std::vector<Point3> randomPoints(int n, uint32_t seed) {
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> u(-0.05, 1.05);
    std::vector<Point3> points;
    for (int i = 0; i < n; ++i) points.push_back({u(g), u(g), u(g)});
    return points;
}

void expectSameSums(const ScatterInterpolator& a, const ScatterInterpolator& b) {
    ASSERT_EQ(a.sums().size(), b.sums().size());
    size_t pairs = 0;
    for (size_t q = 0; q < a.sums().size(); ++q) {
        const KernelSums &x = a.sums()[q], &y = b.sums()[q];
        ASSERT_EQ(x.kernelSum, y.kernelSum) << q;
        ASSERT_EQ(x.vel, y.vel) << q;
        ASSERT_EQ(x.velMag, y.velMag) << q;
        ASSERT_EQ(x.rhop, y.rhop) << q;
        ASSERT_EQ(x.press, y.press) << q;
        ASSERT_EQ(x.neighbours, y.neighbours) << q;
        pairs += x.neighbours;
    }
    EXPECT_GT(pairs, 100000u);  // the sums were not all empty
    EXPECT_EQ(a.particlesUsed(), b.particlesUsed());
}

}  // namespace

TEST(SlicedPartRead, SlicesHoldWhatTheWholeReadHolds) {
    for (const bool posDouble : {true, false}) {
        const std::string path = writeRandomPart(test::scratchDir(posDouble ? "slices_posd" : "slices_pos"), 30011, posDouble, 1);
        PartSnapshot whole;
        readSnapshot(path, whole);
        const OpenPartFile p = openPartFile(path);
        ASSERT_EQ(p.size(), whole.size());
        EXPECT_EQ(p.cpart, 7u);
        EXPECT_EQ(p.time, 1.25);
        // Uneven slices, one across the float widening's own pieces (4,096 particles), and the last, short one.
        for (const auto& [first, n] : std::vector<std::pair<size_t, size_t>>{{0, 1}, {3, 5000}, {4090, 9000}, {30000, 11}}) {
            std::vector<uint32_t> idp(n);
            std::vector<double> pos(3 * n);
            std::vector<float> vel(3 * n), rhop(n);
            p.file.readIdp(idp, first);
            p.file.readPos(std::span<double>(pos), first);
            p.file.readVel(vel, first);
            p.file.readRhop(rhop, first);
            for (size_t k = 0; k < n; ++k) {
                ASSERT_EQ(idp[k], whole.idp[first + k]);
                ASSERT_EQ(rhop[k], whole.rhop[first + k]);
                for (int c = 0; c < 3; ++c) {
                    ASSERT_EQ(pos[3 * k + c], whole.pos[3 * (first + k) + c]) << posDouble << " " << first + k;
                    ASSERT_EQ(vel[3 * k + c], whole.vel[3 * (first + k) + c]);
                }
            }
        }
        std::vector<float> beyond(12);
        EXPECT_THROW(p.file.readRhop(beyond, 30000), UsageError);  // 11 left, 12 asked
    }
}

TEST(SlicedPartRead, TwoDimensionalPlaneFromTheFirstParticle) {
    const std::string path = writeRandomPart(test::scratchDir("slices_2d"), 100, true, 2, true);
    EXPECT_EQ(openPartFile(path).info.data2dPosY, 0.375);
    PartSnapshot s;
    readSnapshot(path, s);
    EXPECT_EQ(s.info.data2dPosY, 0.375);
}

TEST(SlicedScatter, TheSnapshotsSumsBitForBit) {
    for (const bool posDouble : {true, false}) {
        const fs::path dir = test::scratchDir(posDouble ? "sliced_posd" : "sliced_pos");
        // 3 ranges of ~133,000 particles, each of 9 slices, the last of them short.
        const std::string path = writeRandomPart(dir, 400000, posDouble, 3);
        PartSnapshot s;
        readSnapshot(path, s);
        const OpenPartFile part = openPartFile(path);
        const CaseBlocks blocks = CaseBlocks::load(dir.string(), "", s.info);
        ParticleFilter filter;
        filter.setTypes("-all,+fluid,+fixed");
        filter.setBox({0.1, 0, 0}, {1, 0.9, 1});  // decided per particle: the slices' positions
        InterpolationSettings set;
        set.pressure = true;
        const SphKernel kernel(KernelKind::Wendland, s.info.h, false);
        const std::vector<Point3> points = randomPoints(3000, 4);
        ScatterInterpolator a(kernel, set), b(kernel, set);
        a.setPoints(points);
        b.setPoints(points);
        std::vector<PointValues> va, vb;
        a.measure(s, filter, blocks, va);
        bool ran = false;
        b.measure(part, filter, blocks, vb, [&] { ran = true; });
        EXPECT_TRUE(ran);
        expectSameSums(a, b);
        b.measure(part, filter, blocks, vb);  // again, through the buffers the first measure left
        expectSameSums(a, b);
    }
}

TEST(SlicedScatter, AFileCutShortUnderTheToolIsAReadError) {
    const fs::path dir = test::scratchDir("sliced_cut");
    const std::string path = writeRandomPart(dir, 100000, true, 5);
    const OpenPartFile part = openPartFile(path);  // the header read while the file was whole
    fs::resize_file(path, fs::file_size(path) / 2);
    const SphKernel kernel(KernelKind::Wendland, part.info.h, false);
    ScatterInterpolator sc(kernel, InterpolationSettings{});
    sc.setPoints({{0.5, 0.5, 0.5}, {0.25, 0.5, 0.75}});
    ParticleFilter filter;
    std::vector<PointValues> out;
    const CaseBlocks blocks = CaseBlocks::load(dir.string(), "", part.info);
    EXPECT_THROW(sc.measure(part, filter, blocks, out), FormatError);
}

TEST(SlicedScatter, TheX86_64V3LoopGivesTheBaselinesBits) {
    if (!ScatterInterpolator::hasWideVectors()) GTEST_SKIP() << "this CPU has no x86-64-v3: only the baseline loop runs";
    const fs::path dir = test::scratchDir("sliced_wide");
    const std::string path = writeRandomPart(dir, 200000, false, 6);
    const OpenPartFile part = openPartFile(path);
    const CaseBlocks blocks = CaseBlocks::load(dir.string(), "", part.info);
    ParticleFilter filter;
    filter.setTypes("+all");
    InterpolationSettings set;  // pressure and speed: every term
    for (const KernelKind kind : {KernelKind::Wendland, KernelKind::CubicSpline}) {
        const SphKernel kernel(kind, part.info.h, false);
        const std::vector<Point3> points = randomPoints(2000, 7);
        ScatterInterpolator wide(kernel, set), base(kernel, set);
        base.setWideVectors(false);
        wide.setPoints(points);
        base.setPoints(points);
        std::vector<PointValues> vw, vb;
        wide.measure(part, filter, blocks, vw);
        base.measure(part, filter, blocks, vb);
        expectSameSums(wide, base);
    }
}
