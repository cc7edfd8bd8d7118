// The faster paths of partvtk and measuretool give exactly the bytes and values of the plain ones.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <vector>

#include <unistd.h>

#include "case_blocks.h"
#include "coast/legacy_vtk_writer.h"
#include "large_buffer.h"
#include "part_snapshot.h"
#include "particle_fields.h"
#include "particle_filter.h"
#include "test_support.h"

using namespace coast;
using namespace coast::post;
namespace fs = std::filesystem;

namespace {

std::string fileText(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::string s(fs::file_size(p), '\0');
    f.read(s.data(), static_cast<std::streamsize>(s.size()));
    return s;
}

PointCloud randomCloud(size_t n, std::mt19937& rng, bool fields) {
    std::uniform_real_distribution<float> u(-10, 10);
    PointCloud c;
    c.pos.resize(3 * n);
    for (auto& x : c.pos) x = u(rng);
    if (!fields) return c;
    std::vector<uint32_t> idp(n);
    std::vector<float> vel(3 * n), rhop(n);
    std::vector<int32_t> i32(n);
    std::vector<uint16_t> mk(n);
    std::vector<uint8_t> type(n);
    for (size_t i = 0; i < n; ++i) {
        idp[i] = static_cast<uint32_t>(rng());
        rhop[i] = 1000 + u(rng);
        i32[i] = static_cast<int32_t>(rng());
        mk[i] = static_cast<uint16_t>(rng());
        type[i] = static_cast<uint8_t>(rng());
    }
    for (auto& v : vel) v = u(rng);
    c.fields.push_back({"Idp", "", 1, idp});
    c.fields.push_back({"Vel", "m/s", 3, vel});
    c.fields.push_back({"Rhop", "kg/m^3", 1, rhop});
    c.fields.push_back({"Int", "", 1, i32});
    c.fields.push_back({"Mk", "", 1, mk});
    c.fields.push_back({"Type", "", 1, type});
    return c;
}

}  // namespace

TEST(LegacyVtkStreamed, SameBytesAsTheInMemoryWriter) {
    // The build's disk and, where there is one, tmpfs (which takes unaligned direct writes too), each written
    // with O_DIRECT and through the page cache.
    std::vector<fs::path> dirs{test::scratchDir("legacy_stream")};
    if (fs::is_directory("/dev/shm")) {
        dirs.push_back(fs::path("/dev/shm") / ("coast_legacy_stream_" + std::to_string(::getpid())));
        fs::create_directories(dirs.back());
    }
    std::mt19937 rng(7);
    std::vector<char> scratch;
    for (const fs::path& out : dirs) {
        for (PageCache cache : {PageCache::Bypass, PageCache::Keep}) {
            // Empty, one point, files of one 4 KiB block and a bit, and of several 4 MiB staging buffers (the
            // text lines leave the arrays unaligned to the buffers, so elements straddle them).
            for (size_t n : {size_t(0), size_t(1), size_t(5), size_t(100), size_t(349525), size_t(1048577)}) {
                for (int layout = 0; layout < 3; ++layout) {
                    SCOPED_TRACE(out.string() + (cache == PageCache::Bypass ? ", O_DIRECT" : ", page cache") +
                                 ": n = " + std::to_string(n) + ", layout " + std::to_string(layout));
                    PointCloud c = randomCloud(n, rng, layout > 0);
                    if (layout == 2) c.fields.resize(1);  // SCALARS only, no FIELD block
                    const fs::path f = out / "c.vtk";
                    writeLegacyVtk(f.string(), c, cache, &scratch);
                    const std::string want = legacyVtkBytes(c);
                    EXPECT_EQ(fs::file_size(f), want.size());  // the last block's padding truncated away
                    EXPECT_TRUE(fileText(f) == want);
                }
            }
        }
        size_t left = 0;  // no temporary left beside the file
        for (auto& e : fs::directory_iterator(out)) left += e.path().filename() != "c.vtk";
        EXPECT_EQ(left, 0u);
    }
    if (dirs.size() > 1) fs::remove_all(dirs.back());
}

TEST(EquationOfState, FastPressureEqualsPowOnEveryFloatDensity) {
    // Every float density of 900..1100 kg/m^3 (3.3 M values), for several B and ρ0, and γ = 7 and others.
    for (EquationOfState eos : {EquationOfState{1e5, 1000, 7}, EquationOfState{159432.5, 1000, 7},
                                EquationOfState{2.5e6, 998.2, 7}, EquationOfState{1e5, 1000, 1},
                                EquationOfState{-3e4, 1000, 3}, EquationOfState{1e5, 1000, 16},
                                EquationOfState{1e5, 1000, 7.5}}) {
        SCOPED_TRACE("b = " + std::to_string(eos.b) + ", gamma = " + std::to_string(eos.gamma));
        std::vector<float> rhop;
        for (float r = 900; r <= 1100; r = std::nextafter(r, 2000.0f)) rhop.push_back(r);
        std::vector<float> batch(rhop.size());
        eos.pressures(rhop.data(), rhop.size(), batch.data());  // the batch form, over blocks and a partial last one
        size_t bad = 0, badBatch = 0;
        for (size_t k = 0; k < rhop.size(); ++k) {
            const float r = rhop[k];
            const float ref = static_cast<float>(eos.b * (std::pow(static_cast<double>(r) / eos.rhop0, eos.gamma) - 1.0));
            const float got = eos.pressure(r);
            if (std::memcmp(&ref, &got, sizeof ref) != 0 && ++bad < 5) ADD_FAILURE() << "rhop " << r << ": " << got << " vs " << ref;
            if (std::memcmp(&ref, &batch[k], sizeof ref) != 0 && ++badBatch < 5)
                ADD_FAILURE() << "batch, rhop " << r << ": " << batch[k] << " vs " << ref;
        }
        EXPECT_EQ(bad, 0u);
        EXPECT_EQ(badBatch, 0u);
    }
    // Far outside: zero, tiny, huge, negative, and not-a-number densities, one at a time and as one batch.
    const EquationOfState eos{1e5, 1000, 7};
    const std::vector<float> far{0.0f, 1e-30f, 1e-20f, 5e18f, 3e38f, -1000.0f, -1e-3f, INFINITY, -INFINITY, NAN, 1000.0f};
    std::vector<float> batch(far.size());
    eos.pressures(far.data(), far.size(), batch.data());
    for (size_t k = 0; k < far.size(); ++k) {
        const float r = far[k];
        if (std::isnan(r)) {
            EXPECT_TRUE(std::isnan(eos.pressure(r)));
            EXPECT_TRUE(std::isnan(batch[k]));
            continue;
        }
        const float ref = static_cast<float>(eos.b * (std::pow(static_cast<double>(r) / eos.rhop0, eos.gamma) - 1.0));
        const float got = eos.pressure(r);
        EXPECT_EQ(std::memcmp(&ref, &got, sizeof ref), 0) << r;
        EXPECT_EQ(std::memcmp(&ref, &batch[k], sizeof ref), 0) << "batch, " << r;
    }
}

TEST(BlockLookup, SameTypesAndMksAsCaseBlocks) {
    CaseBlocks b = CaseBlocks::fromBlocks(MkBlockList({{ParticleType::Fixed, 10, 0, 0, 100},
                                                      {ParticleType::Moving, 11, 1, 100, 50},
                                                      {ParticleType::Fluid, 1, 0, 150, 1000},
                                                      {ParticleType::Fluid, 2, 1, 1150, 10}}),
                                          "test");
    BlockLookup l(b);
    std::mt19937 rng(3);
    for (int k = 0; k < 20000; ++k) {
        // Runs in order, jumps, and ids beyond every block (inlet particles).
        const uint32_t id = k < 1300 ? static_cast<uint32_t>(k) : static_cast<uint32_t>(rng() % 1400);
        ASSERT_EQ(l.typeOf(id), b.typeOf(id)) << id;
        ASSERT_EQ(l.mkOf(id), b.mkOf(id)) << id;
    }
}

TEST(LargeBuffer, ResizeAndReserveKeepTheVectorUsable) {
    std::vector<float> v{1, 2, 3};
    reserveLarge(v, 3 << 20);
    ASSERT_EQ(v.size(), 3u);
    EXPECT_EQ(v[2], 3.0f);
    EXPECT_GE(v.capacity(), size_t(3) << 20);
    resizeLarge(v, 4 << 20);
    EXPECT_EQ(v.size(), size_t(4) << 20);
    const float* p = v.data();
    resizeLarge(v, 4 << 20);  // same size: the same memory
    EXPECT_EQ(v.data(), p);
    resizeLarge(v, 10);
    EXPECT_EQ(v.size(), 10u);
}

TEST(ParticleCloud, TakingTheSnapshotsArraysGivesTheSameCloud) {
    CaseBlocks b = CaseBlocks::fromBlocks(MkBlockList({{ParticleType::Fixed, 10, 0, 0, 40}, {ParticleType::Fluid, 1, 0, 40, 160}}), "test");
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0, 1);
    PartSnapshot s;
    s.info.b = 1e5;
    s.info.rhop0 = 1000;
    s.info.gamma = 7;
    s.info.massBound = 0.5;
    s.info.massFluid = 0.25;
    for (uint32_t i = 0; i < 200; ++i) {
        s.idp.push_back(i);
        for (int k = 0; k < 3; ++k) {
            s.pos.push_back(u(rng));
            s.vel.push_back(u(rng));
        }
        s.rhop.push_back(990 + 20 * u(rng));
    }
    const std::vector<std::string> vars{"idp", "vel", "rhop", "mass", "press", "vol", "type", "mk"};
    for (bool all : {true, false}) {
        SCOPED_TRACE(all ? "every particle kept" : "fluid only");
        ParticleFilter filter;
        if (!all) filter.setTypes("-all,+fluid");
        std::vector<uint32_t> keep;
        filter.select(s, b, keep);
        PointCloud plain, taken;
        buildParticleCloud(s, b, keep, vars, plain);
        PartSnapshot copy = s;
        for (int round = 0; round < 3; ++round) {  // the exchanged buffers come back and are refilled
            buildParticleCloudTaking(copy, b, keep, vars, taken);
            ASSERT_EQ(taken.pos, plain.pos);
            ASSERT_EQ(taken.fields.size(), plain.fields.size());
            for (size_t f = 0; f < plain.fields.size(); ++f) {
                EXPECT_EQ(taken.fields[f].name, plain.fields[f].name);
                EXPECT_EQ(taken.fields[f].components, plain.fields[f].components);
                EXPECT_TRUE(taken.fields[f].data == plain.fields[f].data) << plain.fields[f].name;
            }
            copy = s;  // as the next read would
        }
    }
}
