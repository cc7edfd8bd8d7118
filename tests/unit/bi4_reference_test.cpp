// Every binary file the real DualSPHysics tools wrote in ../shared/reference: read, checked against
// Case.xml and Run.out, and written back byte for byte.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "coast/bi4_file.h"
#include "coast/case_xml.h"
#include "coast/particle_files.h"
#include "test_support.h"

using namespace coast;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> coarseBinaryFiles() {
    std::vector<fs::path> v;
    auto d = coast::test::coarseDir();
    v.push_back(d / "CaseDambreakCoarse.bi4");
    for (auto& e : fs::directory_iterator(d / "data")) v.push_back(e.path());
    std::sort(v.begin(), v.end());
    return v;
}

// Run.out of the reference run: PART 1..3 times and step counts.
struct RefPart { double time; uint32_t step; };
const RefPart kRunOutParts[] = {{0.0, 0}, {0.100071, 487}, {0.200190, 994}, {0.300122, 1503}};

}  // namespace

TEST(Bi4Reference, EveryFileRewritesByteIdentical) {
    COAST_REQUIRE_REFERENCE();
    auto files = coarseBinaryFiles();
    ASSERT_EQ(files.size(), 8u);  // Case.bi4, 4 Part files, PartInfo, PartOut, Part_Head
    for (const auto& p : files) {
        SCOPED_TRACE(p.string());
        std::vector<uint8_t> original = coast::test::readBytes(p);
        bi4::File f = bi4::readFile(p.string());
        EXPECT_EQ(bi4::serialize(f), original);
        auto out = coast::test::scratchDir("rewrite") / p.filename();
        bi4::writeFile(f, out.string());
        EXPECT_EQ(coast::test::readBytes(out), original);
        bi4::writeFile(f, out.string(), bi4::SizeMode::Auto, PageCache::Bypass);  // O_DIRECT, the last block padded
        EXPECT_EQ(coast::test::readBytes(out), original);
    }
}

TEST(Bi4Reference, CaseBi4MatchesCaseXml) {
    COAST_REQUIRE_REFERENCE();
    auto d = coast::test::coarseDir();
    CaseXml xml = CaseXml::load((d / "CaseDambreakCoarse.xml").string());
    PartDataFile f = PartDataFile::open((d / "CaseDambreakCoarse.bi4").string());
    const PartRootInfo& in = f.info();
    EXPECT_EQ(in.caseNp, 17446u);
    EXPECT_EQ(in.caseNp, xml.particles().np());
    EXPECT_EQ(in.caseNfixed, xml.particles().nfixed());
    EXPECT_EQ(in.caseNfixed, 7846u);
    EXPECT_EQ(in.caseNfluid, 9600u);
    EXPECT_EQ(in.data2d, xml.constants().data2d);
    EXPECT_NEAR(in.h, xml.constants().h, 1e-11);
    EXPECT_NEAR(in.b, xml.constants().b, 1e-6);
    EXPECT_EQ(in.dp, xml.constants().dp);
    EXPECT_EQ(in.appName.rfind("GenCase", 0), 0u);
    EXPECT_EQ(in.periMode, 96);
    EXPECT_EQ(f.state().cpart, 0u);
    EXPECT_EQ(f.count(), 17446u);
    EXPECT_TRUE(f.positionsDouble());

    std::vector<uint32_t> idp(f.count());
    f.readIdp(idp);
    for (uint32_t i = 0; i < idp.size(); ++i) ASSERT_EQ(idp[i], i);  // GenCase: Idp = record index
    std::vector<double> pos(3 * f.count());
    f.readPos(pos);
    // Inside the _summary limits of Case.xml: (0.01,0.01,0.01)-(1.61,0.67,0.45).
    for (size_t i = 0; i < f.count(); ++i)
        for (int c = 0; c < 3; ++c) {
            ASSERT_GE(pos[3 * i + c], in.casePosMin[c] - 1e-12);
            ASSERT_LE(pos[3 * i + c], in.casePosMax[c] + 1e-12);
        }
    EXPECT_NEAR(in.casePosMax[0], 1.61, 1e-12);
    std::vector<float> rhop(f.count());
    f.readRhop(rhop);
    // Boundary at rho0, fluid hydrostatic above rho0 (rhopgradient 2).
    for (uint32_t i = 0; i < in.nbound(); ++i) ASSERT_EQ(rhop[i], 1000.f);
    for (uint32_t i = in.nbound(); i < f.count(); ++i) ASSERT_GE(rhop[i], 1000.f);
}

TEST(Bi4Reference, PartFilesMatchRunOut) {
    COAST_REQUIRE_REFERENCE();
    auto d = coast::test::coarseDir() / "data";
    for (uint32_t k = 0; k < 4; ++k) {
        SCOPED_TRACE(k);
        PartDataFile f = PartDataFile::open((d / partFileName(k)).string());
        EXPECT_EQ(f.state().cpart, k);
        EXPECT_NEAR(f.state().timeStep, kRunOutParts[k].time, 5e-7);
        EXPECT_EQ(f.state().step, kRunOutParts[k].step);
        EXPECT_EQ(f.count(), 17446u);  // Run.out: no particle excluded
        EXPECT_FALSE(f.positionsDouble());  // SavePosDouble=0
        std::vector<uint32_t> idp(f.count());
        f.readIdp(idp);
        std::vector<uint8_t> seen(f.count(), 0);
        for (uint32_t id : idp) {
            ASSERT_LT(id, f.count());
            seen[id]++;
        }
        EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](uint8_t s) { return s == 1; }));
        // The solver stores boundary particles first.
        for (uint32_t i = 0; i < f.info().nbound(); ++i) ASSERT_LT(idp[i], f.info().nbound());
        std::vector<double> pos(3 * f.count());
        f.readPos(pos);
        for (size_t i = 0; i < f.count(); ++i)
            for (int c = 0; c < 3; ++c) {
                ASSERT_GE(pos[3 * i + c], f.info().mapPosMin[c]);
                ASSERT_LE(pos[3 * i + c], f.info().mapPosMax[c]);
            }
        std::vector<float> rhop(f.count());
        f.readRhop(rhop);
        auto [mn, mx] = std::minmax_element(rhop.begin(), rhop.end());
        EXPECT_GE(*mn, 700.f);  // RhopOutMin/Max of the case
        EXPECT_LE(*mx, 1300.f);
    }
}

TEST(Bi4Reference, PartHeadBlocksMatchCaseXml) {
    COAST_REQUIRE_REFERENCE();
    auto d = coast::test::coarseDir();
    CaseXml xml = CaseXml::load((d / "CaseDambreakCoarse.xml").string());
    PartHead h = readPartHead((d / "data/Part_Head.ibi4").string());
    EXPECT_EQ(h.caseName, "CaseDambreakCoarse");
    EXPECT_EQ(h.viscoType, 1u);  // artificial
    EXPECT_FLOAT_EQ(h.viscoValue, 0.1f);
    EXPECT_FLOAT_EQ(h.gravity[2], -9.81f);
    const auto& a = h.blocks.blocks();
    const auto& b = xml.particles().blocks.blocks();
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].type, b[i].type);
        EXPECT_EQ(a[i].mk, b[i].mk);
        EXPECT_EQ(a[i].mkType, b[i].mkType);
        EXPECT_EQ(a[i].begin, b[i].begin);
        EXPECT_EQ(a[i].count, b[i].count);
    }
    EXPECT_EQ(h.blocks.findById(7662)->mk, 20u);
    EXPECT_EQ(h.blocks.findById(7846)->type, ParticleType::Fluid);
    EXPECT_EQ(h.blocks.findById(17446), nullptr);
    // Rewriting through the typed model reproduces the file.
    EXPECT_EQ(bi4::serialize(makePartHeadFile(h)), coast::test::readBytes(d / "data/Part_Head.ibi4"));
}

TEST(Bi4Reference, PartInfoAndPartOut) {
    COAST_REQUIRE_REFERENCE();
    auto d = coast::test::coarseDir() / "data";
    PartInfoFile pi = readPartInfo((d / "PartInfo.ibi4").string());
    ASSERT_EQ(pi.parts.size(), 4u);
    EXPECT_EQ(pi.root.caseNp, 17446u);
    for (uint32_t k = 0; k < 4; ++k) {
        EXPECT_EQ(pi.parts[k].cpart, k);
        EXPECT_EQ(pi.parts[k].step, kRunOutParts[k].step);
        EXPECT_EQ(pi.parts[k].npok, 17446u);
    }
    PartOutFile po = readPartOut((d / "PartOut_000.obi4").string());
    EXPECT_TRUE(po.records.empty());  // Run.out: Excluded particles 0
    EXPECT_EQ(po.head.fmtVersion, 180320u);
    EXPECT_FLOAT_EQ(po.head.rhopMin, 700.f);
    EXPECT_FLOAT_EQ(po.head.rhopMax, 1300.f);
    EXPECT_EQ(po.head.caseNfluid, 9600u);
}

TEST(Bi4Reference, PartFileRewrittenThroughTypedModelIsIdentical) {
    COAST_REQUIRE_REFERENCE();
    auto p = coast::test::coarseDir() / "data" / "Part_0003.bi4";
    PartDataFile f = PartDataFile::open(p.string());
    size_t n = f.count();
    std::vector<uint32_t> idp(n);
    std::vector<float> pos(3 * n), vel(3 * n), rhop(n);
    f.readIdp(idp);
    f.readPos(std::span<float>(pos));
    f.readVel(vel);
    f.readRhop(rhop);
    PartArraysView v{idp, {}, pos, vel, rhop};
    EXPECT_EQ(bi4::serialize(makePartDataFile(f.info(), f.state(), v)), coast::test::readBytes(p));
}

TEST(Bi4Reference, FullDambreakCaseBi4) {
    COAST_REQUIRE_REFERENCE();
    auto xz = coast::test::referenceDir() / "dambreak_full" / "CaseDambreak.bi4.xz";
    if (!fs::exists(xz) || std::system("command -v xz >/dev/null 2>&1") != 0) GTEST_SKIP() << "no xz or file";
    auto dir = coast::test::scratchDir("full");
    auto out = dir / "CaseDambreak.bi4";
    ASSERT_EQ(std::system(("xz -dc '" + xz.string() + "' > '" + out.string() + "'").c_str()), 0);
    CaseXml xml = CaseXml::load((coast::test::referenceDir() / "dambreak_full" / "CaseDambreak.xml").string());
    PartDataFile f = PartDataFile::open(out.string());
    EXPECT_EQ(f.info().caseNp, 171496u);
    EXPECT_EQ(f.info().caseNfixed, 43186u);
    EXPECT_EQ(f.info().caseNfluid, 128310u);
    EXPECT_EQ(f.info().caseNp, xml.particles().np());
    const std::vector<uint8_t> original = coast::test::readBytes(out);
    const bi4::File whole = bi4::readFile(out.string());
    EXPECT_EQ(bi4::serialize(whole), original);
    // 7 MB: the staged writer's two 4 MiB buffers each written, with O_DIRECT and through the page cache.
    for (PageCache cache : {PageCache::Bypass, PageCache::Keep}) {
        bi4::writeFile(whole, (dir / "rewritten.bi4").string(), bi4::SizeMode::Auto, cache);
        EXPECT_TRUE(coast::test::readBytes(dir / "rewritten.bi4") == original);
    }
}
