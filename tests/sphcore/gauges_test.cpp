// In-solver gauges (<special><gauges>): a 2-D dam break's velocity and water-level gauges against our measuretool
// (which equals DualSPHysics's MeasureTool) on the Part files written at the same steps, and what is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "box_case.h"
#include "coast/case_xml.h"
#include "coast/error.h"
#include "coast/particle_files.h"
#include "solver/gauges.h"
#include "solver/simulation.h"
#include "test_support.h"

using namespace coast;
using namespace coast::sph;

namespace {

std::vector<std::vector<double>> csvRows(const std::string& path, size_t skip) {
    std::ifstream f(path);
    std::vector<std::vector<double>> rows;
    std::string line;
    for (size_t i = 0; std::getline(f, line); ++i) {
        if (i < skip || line.empty()) continue;
        std::vector<double> v;
        std::stringstream in(line);
        for (std::string c; std::getline(in, c, ';');) v.push_back(c.empty() ? 0.0 : std::stod(c));
        rows.push_back(v);
    }
    return rows;
}

std::string firstLine(const std::string& path) {
    std::ifstream f(path);
    std::string l;
    std::getline(f, l);
    return l;
}

test::BoxCase damBreak(double dp) {
    test::BoxCase c(dp, true);
    c.tankWalls({0, 0, 0}, {1.6, 0, 0.6}, 2);
    c.fluidBlock({dp, 0, dp}, {0.4, 0, 0.3});
    for (auto [k, v] : {std::pair{"StepAlgorithm", "2"}, {"Kernel", "2"}, {"ViscoTreatment", "1"}, {"Visco", "0.1"},
                        {"DensityDT", "2"}, {"DensityDTvalue", "0.1"}, {"TimeMax", "0.4"}, {"TimeOut", "0.1"}})
        c.parameter(k, v);
    return c;
}

int tool(const std::string& args) {
    return std::system(((test::binaryDir() / "postproc" / "measuretool").string() + " " + args + " > /dev/null 2>&1").c_str());
}

}  // namespace

TEST(Gauges, DamBreakVelocityAndLevelAgreeWithMeasuretool) {
    const double dp = 0.02;
    test::BoxCase c = damBreak(dp);
    c.executionXml(R"(<special><gauges><default><computedt value="0.05"/><output value="true"/></default>
        <velocity name="U"><point x="0.3" y="0" z="0.05"/></velocity>
        <swl name="L"><point0 x="0.2" y="0" z="0.01"/><point2 x="0.2" y="0" z="0.5"/><pointdp coefdp="0.25"/></swl>
        <velocity name="Quiet"><point x="1" y="0" z="0.3"/><output value="false"/></velocity>
        </gauges></special>)");
    const std::string dir = test::scratchDir("gauges_dambreak").string();
    RunOptions o;
    o.casePath = c.write(dir, "Dam");
    o.outDir = dir + "/out";
    RunSummary s = Simulation(o).run();
    ASSERT_FALSE(s.unstable) << s.stopReason;
    const std::string velCsv = dir + "/out/GaugesVel_U.csv", swlCsv = dir + "/out/GaugesSWL_L.csv";
    EXPECT_EQ(firstLine(velCsv), "time [s];velx [m/s];vely [m/s];velz [m/s];posx [m];posy [m];posz [m]");
    EXPECT_EQ(firstLine(swlCsv),
              "time [s];swlx [m];swly [m];swlz [m];pos0x [m];pos0y [m];pos0z [m];pos2x [m];pos2y [m];pos2z [m]");
    EXPECT_FALSE(std::filesystem::exists(dir + "/out/GaugesVel_Quiet.csv"));  // output false: no file
    const auto vel = csvRows(velCsv, 1), swl = csvRows(swlCsv, 1);
    ASSERT_EQ(vel.size(), 5u);  // t = 0, 0.1, 0.2, 0.3, 0.4: output every TimeOut, at the steps the Parts are written
    ASSERT_EQ(swl.size(), 5u);
    // measuretool at the same point (its velocity is divided by the kernel sum; the gauge's is not) and column.
    ASSERT_EQ(tool("-dirdata " + dir + "/out/data -pointsdef:pt=0.3:0:0.05 -vars:-all,+vel,+kcorr -savecsv " + dir + "/mt"), 0);
    ASSERT_EQ(tool("-dirdata " + dir + "/out/data \"-pointsdef:ptls[x=0.2:0:1,y=0:0:1,z=0.01:0.005:99]\" -vars:-all "
                   "-elevation -savecsv " + dir + "/me"), 0);
    const auto mv = csvRows(dir + "/mt_Vel.csv", 4), mk = csvRows(dir + "/mt_Kcorr.csv", 4),
               me = csvRows(dir + "/me_Elevation.csv", 3);
    ASSERT_EQ(mv.size(), 5u);
    ASSERT_EQ(me.size(), 5u);
    double worstV = 0, worstZ = 0, peak = 0;
    for (size_t k = 0; k < 5; ++k) {
        EXPECT_NEAR(vel[k][0], mv[k][1], 1e-6) << k;  // the same instants
        const double ux = mv[k][2] * mk[k][2], uz = mv[k][4] * mk[k][2];
        worstV = std::max({worstV, std::fabs(vel[k][1] - ux), std::fabs(vel[k][3] - uz)});
        peak = std::max(peak, std::fabs(ux));
        worstZ = std::max(worstZ, std::fabs(swl[k][3] - me[k][2]));
        EXPECT_DOUBLE_EQ(swl[k][1], 0.2);
        EXPECT_DOUBLE_EQ(swl[k][9], 0.5);
    }
    std::printf("gauges against measuretool: velocity %.2e m/s (peak %.3f), level %.2e m\n", worstV, peak, worstZ);
    EXPECT_GT(peak, 0.5);               // the front passes the velocity gauge
    EXPECT_LT(worstV, 1e-4 * peak + 1e-6);
    EXPECT_LT(worstZ, 0.25 * dp);       // linear interpolation between points dp/4 apart against bisection
    EXPECT_LT(swl[4][3], swl[0][3]);    // the column of water at x = 0.2 falls as the dam breaks
}

// maxz gauges in the same dam break: the highest fluid particle within distlimit of the line above point0, at every
// output, against that maximum taken from the Part files written at the same steps; a column the water has not
// reached gives DualSPHysics's no-data value, -3.40282e+38.
TEST(Gauges, MaxZFollowsTheHighestParticleOfItsColumn) {
    const double dp = 0.02;
    test::BoxCase c = damBreak(dp);
    c.executionXml(R"(<special><gauges><default><output value="true"/></default>
        <maxz name="Column"><point0 x="0.2" y="0" z="0"/><height value="1"/></maxz>
        <maxz name="Far"><point0 x="1.5" y="0" z="0"/><height value="0.5"/><distlimit coefdp="2"/></maxz>
        </gauges></special>)");
    const std::string dir = test::scratchDir("gauges_maxz").string();
    RunOptions o;
    o.casePath = c.write(dir, "Dam");
    o.outDir = dir + "/out";
    o.quiet = true;
    RunSummary s = Simulation(o).run();
    ASSERT_FALSE(s.unstable) << s.stopReason;
    EXPECT_EQ(firstLine(dir + "/out/GaugesMaxZ_Column.csv"), "time [s];zmax [m];posx [m];posy [m];posz [m]");
    const auto col = csvRows(dir + "/out/GaugesMaxZ_Column.csv", 1), far = csvRows(dir + "/out/GaugesMaxZ_Far.csv", 1);
    ASSERT_EQ(col.size(), 5u);
    ASSERT_EQ(far.size(), 5u);
    for (uint32_t k = 0; k < 5; ++k) {
        PartDataFile f = PartDataFile::open(dir + "/out/data/" + partFileName(k));
        std::vector<uint32_t> idp(f.count());
        std::vector<double> pos(3 * f.count());
        f.readIdp(idp);
        f.readPos(std::span<double>(pos));
        double top = -1, farTop = -1;
        for (size_t i = 0; i < idp.size(); ++i) {
            if (idp[i] < c.boundaryCount()) continue;
            const double x = pos[3 * i], z = pos[3 * i + 2];
            if (std::fabs(x - 0.2) <= dp && z <= 1) top = std::max(top, z);
            if (std::fabs(x - 1.5) <= 2 * dp && z <= 0.5) farTop = std::max(farTop, z);
        }
        EXPECT_NEAR(col[k][0], f.state().timeStep, 1e-6);
        EXPECT_NEAR(col[k][1], top, 1e-6) << "part " << k;  // the Part keeps floats unless SavePosDouble
        EXPECT_DOUBLE_EQ(col[k][2], 0.2);
        if (farTop < 0) EXPECT_EQ(far[k][1], -3.40282e+38) << "part " << k;
        else EXPECT_NEAR(far[k][1], farTop, 1e-6) << "part " << k;
    }
    EXPECT_NEAR(col[0][1], 0.3, 0.5 * dp);  // the column's top row at the start
    EXPECT_LT(col[4][1], col[0][1] - 0.05);  // the column falls as the dam breaks
    EXPECT_EQ(far[0][1], -3.40282e+38);      // no water at x = 1.5 m at first
}

TEST(Gauges, WhatIsNotComputedIsRefusedWithItsLine) {
    const double dp = 0.05;
    auto message = [&](const std::string& gauges) {
        test::BoxCase c = damBreak(dp);
        c.executionXml("<special><gauges>" + gauges + "</gauges></special>");
        const std::string dir = test::scratchDir("gauges_refused").string();
        const std::string base = c.write(dir, "Dam");
        try {
            GaugeSet g(CaseXml::load(base + ".xml"), true, dp, 1000 * dp * dp);
        } catch (const FormatError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_NE(message(R"(<force name="F"><target mkbound="0"/></force>)").find("<force> gauges are not computed by sphcore yet"),
              std::string::npos);
    EXPECT_NE(message(R"(<maxz name="M"><point0 x="0" y="0" z="0"/></maxz>)").find("missing <point0 x y z> or <height value>"),
              std::string::npos);
    EXPECT_NE(message(R"(<maxz name="M"><point0 x="0" y="0" z="0"/><height value="1"/><distlimit value="-1"/></maxz>)")
                  .find("height and distlimit must be positive"),
              std::string::npos);
    EXPECT_NE(message(R"(<swl name="S"><point0 x="0" y="0" z="0"/><point2 x="1" y="0" z="1"/></swl>)").find("only vertical lines"),
              std::string::npos);
    EXPECT_NE(message(R"(<velocity name="A"><point x="0" y="0" z="0"/></velocity><velocity name="A"><point x="1" y="0" z="0"/></velocity>)")
                  .find("gauge name 'A' is used twice"),
              std::string::npos);
    EXPECT_NE(message(R"(<velocity name="A"><pointt x="0" y="0" z="0"/></velocity>)").find("unknown element in <velocity>"),
              std::string::npos);
    EXPECT_NE(message(R"(<velocity name="A"><point x="0" y="0" z="0"/><savevtkpart value="true"/></velocity>)")
                  .find("savevtkpart"),
              std::string::npos);
    EXPECT_EQ(message(R"(<velocity name="A" active="false"><point x="0" y="0" z="0"/></velocity>)"), "accepted");
}
