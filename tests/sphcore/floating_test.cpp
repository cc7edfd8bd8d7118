// Floating bodies in whole runs: DualSPHysics's others_MotionFloating case (two bodies twice as dense as water
// sinking in a tank) against the real solver's run of the same Case.xml and Case.bi4.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "box_case.h"
#include "float_info.h"
#include "coast/particle_files.h"
#include "solver/simulation.h"
#include "test_support.h"

using namespace coast;
using namespace coast::sph;

namespace {

using test::FloatBodyRow;

Vec3d centreOf(const FloatBodyRow& r) { return {r.centre[0], r.centre[1], r.centre[2]}; }
Vec3d velOf(const FloatBodyRow& r) { return {r.vel[0], r.vel[1], r.vel[2]}; }
Vec3d omegaOf(const FloatBodyRow& r) { return {r.omega[0], r.omega[1], r.omega[2]}; }

double dist(Vec3d a, Vec3d b) { return std::sqrt(norm2(a - b)); }

}  // namespace

// 14,302 particles of GenCase's (dp 5 mm): a 0.1 m square (mkbound 20) and a 0.24 x 0.03 m plate (mkbound 21), both
// of relative weight 2, released at rest under water. For 0.2 s (5,600 steps) each body's centre, velocity and
// angular velocity at every Part (0.01 s) against those in the real solver's PartFloatInfo.ibi4. Measured: centres
// 2.9e-5 m apart at most, vertical velocities 0.0029 m/s (the square sinks at 0.39 m/s at 0.2 s), angular velocities
// 0.017 rad/s.
TEST(Floating, TwoSinkingBodiesFollowTheRealSolver) {
    COAST_REQUIRE_REFERENCE();
    const std::string name = "others_MotionFloating_CaseMotionFloating";
    const auto src = test::referenceDir() / "gencase_examples" / name;
    const auto ref = test::referenceDir() / "solver_examples" / name / "data" / "PartFloatInfo.ibi4";
    const std::string dir = test::scratchDir("floating_motion").string();
    std::filesystem::copy_file(src / (name + ".xml"), dir + "/" + name + ".xml");
    ASSERT_EQ(std::system(("xz -dc '" + (src / (name + ".bi4.xz")).string() + "' > '" + dir + "/" + name + ".bi4'").c_str()), 0);
    RunOptions o;
    o.casePath = dir + "/" + name;
    o.outDir = dir + "/out";
    o.tmax = 0.2;
    o.quiet = true;
    RunSummary s = Simulation(o).run();
    ASSERT_FALSE(s.unstable) << s.stopReason;
    EXPECT_EQ(s.excluded, 0u);

    const auto ours = test::readFloatInfo(dir + "/out/data/PartFloatInfo.ibi4");
    const auto theirs = test::readFloatInfo(ref.string());
    ASSERT_EQ(ours.size(), 21u);  // Parts 0 .. 20
    double centre = 0, vel = 0, omega = 0;
    for (size_t k = 1; k < ours.size(); ++k)
        for (size_t b = 0; b < 2; ++b) {
            const FloatBodyRow &a = ours[k][b], &r = theirs[k][b];
            ASSERT_NEAR(a.t, r.t, 1e-4);
            centre = std::max(centre, dist(centreOf(a), centreOf(r)));
            vel = std::max(vel, dist(velOf(a), velOf(r)));
            omega = std::max(omega, dist(omegaOf(a), omegaOf(r)));
        }
    std::printf("others_MotionFloating to 0.2 s against DualSPHysics: centres %.2g m, velocities %.2g m/s, angular "
                "velocities %.2g rad/s apart at most; square at z %.5f (real %.5f), sinking at %.4f m/s (real %.4f)\n",
                centre, vel, omega, ours[20][0].centre[2], theirs[20][0].centre[2], ours[20][0].vel[2],
                theirs[20][0].vel[2]);
    EXPECT_LT(centre, 1e-4);
    EXPECT_LT(vel, 0.01);
    EXPECT_LT(omega, 0.05);
    EXPECT_LT(ours[20][0].vel[2], -0.35);  // they do sink: 0.397 m/s for the square in the real run
    EXPECT_LT(ours[20][1].vel[2], -0.05);

    // The same motion as FloatingMotion.csv: a header and a row per body per Part.
    std::ifstream csv(dir + "/out/FloatingMotion.csv");
    std::string line;
    size_t rows = 0;
    std::getline(csv, line);
    EXPECT_EQ(line.rfind("Time [s];Part;Mkbound;CenterX [m]", 0), 0u) << line;
    while (std::getline(csv, line)) ++rows;
    EXPECT_EQ(rows, 42u);
}

namespace {

// A 2-D tank (0.8 m wide, water 0.4 m deep, dp 10 mm) with a 0.2 x 0.1 m box of relative weight `weight` whose
// centre starts at the water line.
test::BoxCase boxInATank(double weight) {
    const double dp = 0.01;
    test::BoxCase c(dp, true);
    c.tankWalls({0, 0, 0}, {0.8, 0, 0.6}, 2);
    c.floatingBlock({0.3, 0, 0.35}, {0.5, 0, 0.45}, weight);
    c.fluidBlock({dp, 0, dp}, {0.3 - dp, 0, 0.4});
    c.fluidBlock({0.5 + dp, 0, dp}, {0.8 - dp, 0, 0.4});
    c.fluidBlock({0.3, 0, dp}, {0.5, 0, 0.35 - dp}, 0.4);  // under the box, hydrostatic from the surface
    for (auto [k, v] : {std::pair{"StepAlgorithm", "2"}, {"Kernel", "2"}, {"ViscoTreatment", "1"}, {"Visco", "0.05"},
                        {"ViscoBoundFactor", "1"}, {"DensityDT", "2"}, {"DensityDTvalue", "0.1"}})
        c.parameter(k, v);
    c.domainTop("default + 50%");
    return c;
}

}  // namespace

// Archimedes, independently of any SPH code: a box half as dense as water floats with half its height under. Built
// at that draft, it must stay there: its centre (at the water line, z = 0.40 m) over 1 to 1.5 s, after the start's
// pressure waves have gone, within 1 dp. The box's particles fill 21 x 11 lattice points of 10 mm, so its mass
// is 0.5 rho dp^2 per point; the fluid keeps a boundary's gap from it, which floats it slightly high.
TEST(Floating, BoxOfHalfTheWatersDensityFloatsHalfUnder) {
    test::BoxCase c = boxInATank(0.5);
    c.parameter("TimeMax", "1.5");
    c.parameter("TimeOut", "0.05");
    const std::string dir = test::scratchDir("floating_archimedes").string();
    RunOptions o;
    o.casePath = c.write(dir, "BoxInATank");
    o.outDir = dir + "/out";
    RunSummary s = Simulation(o).run();
    ASSERT_FALSE(s.unstable) << s.stopReason;
    EXPECT_EQ(s.excluded, 0u);
    const auto rows = test::readFloatInfo(dir + "/out/data/PartFloatInfo.ibi4");
    ASSERT_EQ(rows.size(), 31u);
    double zSum = 0, zLo = 1e9, zHi = -1e9, xWorst = 0, wWorst = 0;
    int n = 0;
    for (size_t k = 20; k < rows.size(); ++k) {
        const FloatBodyRow& b = rows[k][0];
        zSum += b.centre[2], ++n;
        zLo = std::min(zLo, b.centre[2]), zHi = std::max(zHi, b.centre[2]);
        xWorst = std::max(xWorst, std::fabs(b.centre[0] - 0.4));
        wWorst = std::max(wWorst, std::fabs(b.omega[1]));
    }
    const double z = zSum / n;
    std::printf("box of relative weight 0.5: centre at z %.4f m over 1-1.5 s (%.4f-%.4f; Archimedes 0.4000), x within "
                "%.2g m of the middle, |omega| under %.3g rad/s\n", z, zLo, zHi, xWorst, wWorst);
    EXPECT_NEAR(z, 0.40, 0.01);  // measured 0.4033: 0.33 dp high
    EXPECT_LT(zHi - zLo, 0.01);  // settled, not bobbing
    EXPECT_LT(xWorst, 0.005);    // the tank is symmetric about the box
    EXPECT_LT(wWorst, 0.1);
}

// A floating body in a domain periodic in x: it runs while it keeps 2h clear of the periodic sides; driven along
// x (gravity tilted 5 m/s² along x, water and body with it) it comes to the side, and the run stops there, naming
// the body, the time and the side, with the last state kept. A body placed across a side is refused at the start.
TEST(Floating, PeriodicDomainsKeepTheBodiesClearOfTheSides) {
    const double dp = 0.02;
    auto runWith = [&](double x0, const std::string& name, RunSummary& s) {
        test::BoxCase c(dp, true);
        c.bottomWall({0, 0, 0}, {1.0 - dp, 0, 0}, 2);
        c.floatingBlock({x0, 0, 0.16}, {x0 + 0.1, 0, 0.26}, 0.5);
        c.fluidBlock({0, 0, dp}, {1.0 - dp, 0, 0.2});
        c.gravity(5.0, 0, -9.81);
        c.domainTop("default + 50%");
        for (auto [k, v] : {std::pair{"StepAlgorithm", "2"}, {"Kernel", "2"}, {"ViscoTreatment", "1"}, {"Visco", "0.05"},
                            {"DensityDT", "2"}, {"XPeriodicIncZ", "0"}, {"TimeMax", "1"}, {"TimeOut", "0.05"}})
            c.parameter(k, v);
        const std::string dir = test::scratchDir("floating_periodic_" + name).string();
        RunOptions o;
        o.casePath = c.write(dir, name);
        o.outDir = dir + "/out";
        o.quiet = true;
        try {
            s = Simulation(o).run();
        } catch (const std::runtime_error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    RunSummary s;
    EXPECT_EQ(runWith(0.4, "Drifting", s), "");
    ASSERT_TRUE(s.unstable);
    EXPECT_NE(s.stopReason.find("floating body mkbound"), std::string::npos) << s.stopReason;
    EXPECT_NE(s.stopReason.find("of the periodic sides x ="), std::string::npos) << s.stopReason;
    // It got there: from 0.45 m to within reach + 2h of the side at 1 m (0.07 + 0.057 m), by drift, not at once.
    EXPECT_GT(s.simTime, 0.2);
    const std::string e = runWith(0.95, "Across", s);
    EXPECT_NE(e.find("comes within"), std::string::npos) << e;
    EXPECT_NE(e.find("t=0.000000 s"), std::string::npos) << e;
}
