// gencase warns where dp is too coarse for a shape: cylinders under 3 dp across, and walls thinner than the
// kernel support with fluid on both sides (which DBC lets fluid through). A tank's single layer is not warned.
#include <gtest/gtest.h>

#include <regex>

#include "gencase_test_support.h"
#include "test_support.h"

namespace fs = std::filesystem;
using namespace coast::gencase::test;

namespace {

const char* kMin = R"(x="-1" y="0" z="-1")";
const char* kMax = R"(x="1" y="0" z="1")";

// `lists` go before <mainlist> (command lists a runlist calls).
RunResult run2d(const std::string& name, const std::string& commands, const std::string& lists = "") {
    const fs::path dir = coast::test::scratchDir("gencase_resolution_" + name);
    std::string xml = defXml(commands, "", "0.1", kMin, kMax);
    xml.insert(xml.find("<mainlist>"), lists);
    const auto def = writeDef(dir, name + "_Def.xml", xml);
    return runGenCase({def.string(), (dir / "out" / name).string()});
}

// Water over the whole 2-D domain, then a vertical plate at x = 0 of `layers` lattice columns (mkbound 1).
std::string waterWithPlate(int layers) {
    return R"(<setdrawmode mode="full" /><setmkfluid mk="0" />
        <drawbox><boxfill>solid</boxfill><point x="-1" y="-1" z="-1" /><size x="2" y="2" z="2" /></drawbox>
        <setmkbound mk="1" />
        <drawbox><boxfill>solid</boxfill><point x="0" y="-1" z="-0.5" /><size x=")" +
           std::to_string(0.1 * (layers - 1)) + R"(" y="2" z="1" /></drawbox>)";
}

TEST(ResolutionWarnings, AWallTheKernelReachesAcrossIsWarnedWithHowManyFluidParticlesSeeThroughIt) {
    // 2-D, coefh 1: h = √2 dp... 2h = 2.83 dp: a 1-column plate has fluid 2 dp apart across it.
    RunResult thin = run2d("plate1", waterWithPlate(1));
    ASSERT_EQ(thin.rc, 0) << thin.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(thin.err, m, std::regex(R"(([0-9]+) fluid particles see fluid through a boundary only 1 particle\(s\) thick \(mk 11)")))
        << thin.err;
    // The plate spans z = -0.5..0.5 (11 rows): a fluid point on each side of each row.
    EXPECT_EQ(std::stoi(m[1]), 22) << thin.err;
    EXPECT_NE(thin.err.find("2h = 2.83 dp"), std::string::npos) << thin.err;
    // Two columns: fluid 3 dp apart, beyond the support of 2.83 dp.
    RunResult thick = run2d("plate2", waterWithPlate(2));
    ASSERT_EQ(thick.rc, 0) << thick.err;
    EXPECT_EQ(thick.err.find("see fluid through"), std::string::npos) << thick.err;
}

TEST(ResolutionWarnings, ATankOfOneLayerWithVoidBehindIsNotWarned) {
    RunResult tank = run2d("tank1", R"(<setdrawmode mode="full" /><setmkbound mk="0" />
        <drawbox><boxfill>bottom | left | right</boxfill><point x="-0.5" y="-1" z="-0.5" /><size x="1" y="2" z="1" /></drawbox>
        <setmkfluid mk="0" />
        <drawbox><boxfill>solid</boxfill><point x="-0.4" y="-1" z="-0.4" /><size x="0.8" y="2" z="0.5" /></drawbox>)");
    ASSERT_EQ(tank.rc, 0) << tank.err;
    EXPECT_EQ(tank.err.find("see fluid through"), std::string::npos) << tank.err;
}

TEST(ResolutionWarnings, CylindersUnderThreeDpAcrossAreWarnedOncePerCommand) {
    const std::string tree = R"(<drawcylinder radius="0.125"><point x="0.3" y="-1" z="0" /><point x="0.3" y="1" z="0" /></drawcylinder>)";
    RunResult thin = run2d("trees", R"(<setdrawmode mode="full" /><setmkbound mk="0" /><runlist name="T" times="3" />)",
                           R"(<list name="T">)" + tree + "</list>");
    ASSERT_EQ(thin.rc, 0) << thin.err;
    EXPECT_NE(thin.err.find("a cylinder 0.25 m across is under 3 dp (2.5 dp)"), std::string::npos) << thin.err;
    EXPECT_NE(thin.err.find("(3 times)"), std::string::npos) << thin.err;
    RunResult wide = run2d("wide", R"(<setdrawmode mode="full" /><setmkbound mk="0" />
        <drawcylinder radius="0.15"><point x="0.3" y="-1" z="0" /><point x="0.3" y="1" z="0" /></drawcylinder>)");
    ASSERT_EQ(wide.rc, 0) << wide.err;
    EXPECT_EQ(wide.err.find("under 3 dp"), std::string::npos) << wide.err;
}

}  // namespace
