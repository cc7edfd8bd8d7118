// Our solver on the real GenCase's coarse dam break, compared with the real DualSPHysics run.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/flow_metrics.h"
#include "coast/bi4_file.h"
#include "coast/particle_files.h"
#include "solver/simulation.h"
#include "test_support.h"

using namespace coast;
using namespace coast::sph;

TEST(ReferenceRun, CoarseDamBreakMatchesDualSPHysics) {
    COAST_REQUIRE_REFERENCE();
    auto ref = test::coarseDir();
    std::string out = test::scratchDir("reference_run").string();
    RunOptions o;
    o.casePath = (ref / "CaseDambreakCoarse").string();
    o.outDir = out;
    RunSummary s = Simulation(o).run();
    ASSERT_FALSE(s.unstable) << s.stopReason;
    EXPECT_EQ(s.parts, 4u);
    EXPECT_EQ(s.excluded, 0u);  // DualSPHysics excluded none either
    // Steps: DualSPHysics took 1503 (Run.out); the same dt rules must land within 1% (we take 1500).
    EXPECT_NEAR(double(s.steps), 1503.0, 0.01 * 1503);
    for (uint32_t k = 1; k <= 3; ++k) {
        SCOPED_TRACE(k);
        FlowMetrics a = flowMetrics((ref / "data" / partFileName(k)).string(), 0.008);
        FlowMetrics b = flowMetrics(out + "/data/" + partFileName(k), 0.008);
        EXPECT_NEAR(b.time, a.time, 0.001);
        EXPECT_EQ(b.fluid, a.fluid);
        // Measured: front within 0.1%, kinetic energy within 0.7%, density percentiles within 0.9 kg/m^3. The
        // tolerances catch a change of the diffusion term: without the wall rule of densityRate the front is
        // 2.8% and the energy 7.9% off at 0.3 s, the density spread is half DualSPHysics's.
        EXPECT_NEAR(b.frontX999, a.frontX999, 0.005 * (a.frontX999 - 0.01));
        EXPECT_NEAR(b.kinetic, a.kinetic, 0.02 * a.kinetic);
        EXPECT_NEAR(b.rhoP01, a.rhoP01, 1.5);
        EXPECT_NEAR(b.rhoP99, a.rhoP99, 1.5);
        EXPECT_NEAR(b.zMax, a.zMax, 0.01);
        std::printf("part %u: front %.4f vs %.4f, kinetic %.3f vs %.3f J, density p1-p99 %.1f-%.1f vs %.1f-%.1f\n", k,
                    b.frontX999, a.frontX999, b.kinetic, a.kinetic, b.rhoP01, b.rhoP99, a.rhoP01, a.rhoP99);
    }
    // Our Part files obey the rules DualSPHysics's post-processing relies on (spec §2.5, §3).
    for (uint32_t k = 0; k <= 3; ++k) {
        PartDataFile f = PartDataFile::open(out + "/data/" + partFileName(k));
        EXPECT_EQ(f.info().caseNp, 17446u);
        EXPECT_EQ(f.info().mapPosMin, PartDataFile::open((ref / "data" / partFileName(k)).string()).info().mapPosMin);
        std::vector<uint32_t> idp(f.count());
        f.readIdp(idp);
        for (uint32_t i = 0; i < 7846; ++i) ASSERT_LT(idp[i], 7846u);  // boundary first
    }
    PartHead h = readPartHead(out + "/data/Part_Head.ibi4");
    EXPECT_EQ(h.blocks.blocks().size(), 4u);
    EXPECT_EQ(readPartInfo(out + "/data/PartInfo.ibi4").parts.size(), 4u);
    EXPECT_TRUE(readPartOut(out + "/data/PartOut_000.obi4").records.empty());
    // Same layout as the reference: the same root values and PART values, in the same order and types.
    bi4::File ours = bi4::readFile(out + "/data/Part_0001.bi4");
    bi4::File theirs = bi4::readFile((ref / "data" / "Part_0001.bi4").string());
    const auto& ro = ours.root().values;
    const auto& rt = theirs.root().values;
    ASSERT_EQ(ro.size(), rt.size());
    for (size_t i = 0; i < ro.size(); ++i) {
        EXPECT_EQ(ro[i].name, rt[i].name);
        EXPECT_EQ(ro[i].type, rt[i].type) << ro[i].name;
    }
    for (const auto& a : theirs.root().children[0].arrays) {
        const bi4::Array* b = ours.root().children[0].findArray(a.name);
        ASSERT_NE(b, nullptr) << a.name;
        EXPECT_EQ(b->type, a.type);
        EXPECT_EQ(b->count, a.count);
    }
}
