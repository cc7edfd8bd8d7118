// Imposed motion of boundary blocks: rectilinear motion with begin/next sequencing, and the solitary piston.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>

#include "box_case.h"
#include "coast/particle_files.h"
#include "physics/kernel_wendland.h"
#include "physics/irregular_paddle.h"
#include "physics/piston_regular.h"
#include "physics/piston_solitary.h"
#include "physics/surface_column.h"
#include "solver/simulation.h"
#include "test_support.h"

using namespace coast;
using namespace coast::sph;

namespace {

// Mean x of the moving block (mkbound 1, mk 12) in a Part file, and its mean x velocity.
std::pair<double, double> movingBlockX(const std::string& file, uint32_t idBegin, uint32_t idEnd) {
    PartDataFile f = PartDataFile::open(file);
    std::vector<uint32_t> idp(f.count());
    std::vector<double> pos(3 * f.count());
    std::vector<float> vel(3 * f.count());
    f.readIdp(idp);
    f.readPos(std::span<double>(pos));
    f.readVel(vel);
    double sx = 0, sv = 0;
    int n = 0;
    for (size_t i = 0; i < idp.size(); ++i)
        if (idp[i] >= idBegin && idp[i] < idEnd) { sx += pos[3 * i]; sv += vel[3 * i]; ++n; }
    return {sx / n, sv / n};
}

test::BoxCase smallTank(double dp) {
    test::BoxCase c(dp, true);
    c.tankWalls({0, 0, 0}, {2.0, 0, 0.6}, 2);
    c.fluidBlock({1.2, 0, dp}, {1.9, 0, 0.2});
    for (auto [k, v] : {std::pair{"Kernel", "2"}, {"ViscoTreatment", "1"}, {"Visco", "0.1"}, {"SavePosDouble", "1"}})
        c.parameter(k, v);
    return c;
}

// Positions by id of a Part file.
std::map<uint32_t, Vec3d> positionsById(const std::string& file) {
    PartDataFile f = PartDataFile::open(file);
    std::vector<uint32_t> idp(f.count());
    std::vector<double> pos(3 * f.count());
    f.readIdp(idp);
    f.readPos(std::span<double>(pos));
    std::map<uint32_t, Vec3d> m;
    for (size_t i = 0; i < idp.size(); ++i) m[idp[i]] = {pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]};
    return m;
}

struct MotionRun {
    std::string dir;
    uint32_t b0, b1;
};

MotionRun runMotion(const std::string& name, const std::string& motionXml, const char* tmax,
                    const std::string& fileName = {}, const std::string& fileText = {}) {
    const double dp = 0.02;
    test::BoxCase c = smallTank(dp);
    c.movingBlock({0.2, 0, 0.2}, {0.26, 0, 0.3});
    c.executionXml(motionXml);
    c.parameter("TimeMax", tmax);
    c.parameter("TimeOut", "0.1");
    std::string dir = test::scratchDir("motion_" + name).string();
    if (!fileName.empty()) std::ofstream(dir + "/" + fileName) << fileText;
    std::string base = c.write(dir, name);
    RunOptions o;
    o.casePath = base;
    o.outDir = dir + "/out";
    RunSummary s = Simulation(o).run();
    EXPECT_FALSE(s.unstable) << s.stopReason;
    return {dir, uint32_t(c.boundaryCount() - c.movingCount()), uint32_t(c.boundaryCount())};
}

// Largest distance between the moving particles of part k and `expect` applied to their start positions.
template <class F> double worstError(const MotionRun& r, uint32_t k, F expect) {
    auto p0 = positionsById(r.dir + "/out/data/" + partFileName(0));
    PartDataFile f = PartDataFile::open(r.dir + "/out/data/" + partFileName(k));
    auto pk = positionsById(r.dir + "/out/data/" + partFileName(k));
    double worst = 0, t = f.state().timeStep;
    for (uint32_t id = r.b0; id < r.b1; ++id) {
        Vec3d e = expect(p0[id], t), d = pk[id] - e;
        worst = std::max(worst, std::sqrt(norm2(d)));
    }
    return worst;
}

Vec3d rotateY(const Vec3d& p, const Vec3d& c, double a) {  // right-handed about +y through c
    double x = p.x - c.x, z = p.z - c.z;
    return {c.x + std::cos(a) * x + std::sin(a) * z, p.y, c.z - std::sin(a) * x + std::cos(a) * z};
}

}  // namespace

TEST(Motion, RectFileFollowsTheTable) {
    MotionRun r = runMotion("rectfile", R"(<motion><objreal ref="0"><begin mov="1" start="0"/>
        <mvrectfile id="1" duration="1"><file name="path.csv" fields="3" fieldtime="0" fieldx="1" fieldz="2"/></mvrectfile>
        </objreal></motion>)", "0.6", "path.csv", "# time;x;z\n0.0;5.0;1.0\n0.2;5.1;1.0\n0.4;5.1;1.05\n");
    auto at = [](double t) {  // relative to the first row, linear, held after the last row
        double x = t < 0.2 ? 0.5 * t : 0.1, z = t < 0.2 ? 0 : t < 0.4 ? 0.25 * (t - 0.2) : 0.05;
        return Vec3d{x, 0, z};
    };
    for (uint32_t k = 1; k <= 6; ++k)
        EXPECT_LT(worstError(r, k, [&](Vec3d p, double t) { return p + at(t); }), 1e-9) << k;
}

TEST(Motion, AcceleratedMovementCarriesTheVelocityOn) {
    // mvrectace without velini starts with the final velocity of the movement before it.
    MotionRun r = runMotion("rectace", R"(<motion><objreal ref="0"><begin mov="1" start="0"/>
        <mvrect id="1" duration="0.2" next="2"><vel x="0.2" y="0" z="0"/></mvrect>
        <mvrectace id="2" duration="0.2"><ace x="-1" y="0" z="0"/></mvrectace></objreal></motion>)", "0.5");
    auto x = [](double t) {
        if (t <= 0.2) return 0.2 * t;
        double u = std::fmin(t, 0.4) - 0.2;
        return 0.04 + 0.2 * u - 0.5 * u * u;
    };
    for (uint32_t k = 1; k <= 5; ++k)
        EXPECT_LT(worstError(r, k, [&](Vec3d p, double t) { return p + Vec3d{x(t), 0, 0}; }), 1e-9) << k;
}

TEST(Motion, RotationsAndCircle) {
    // mvrot at 90 deg/s about +y through (0.23, 0, 0.25), then mvcir for the rest.
    MotionRun r = runMotion("rot", R"(<motion><objreal ref="0"><begin mov="1" start="0"/>
        <mvrot id="1" duration="0.3" next="2"><vel ang="90"/><axisp1 x="0.23" y="0" z="0.25"/><axisp2 x="0.23" y="1" z="0.25"/></mvrot>
        <mvcir id="2" duration="1"><vel ang="60"/><ref x="0.23" y="0" z="0.25"/><axisp1 x="0.33" y="0" z="0.25"/><axisp2 x="0.33" y="1" z="0.25"/></mvcir>
        </objreal></motion>)", "0.6");
    const Vec3d c{0.23, 0, 0.25};
    for (uint32_t k = 1; k <= 6; ++k)
        EXPECT_LT(worstError(r, k, [&](Vec3d p, double t) {
            if (t <= 0.3) return rotateY(p, c, M_PI / 2 * t);
            Vec3d q = rotateY(p, c, M_PI / 2 * 0.3);  // after the rotation
            Vec3d ref1 = rotateY(c, {0.33, 0, 0.25}, M_PI / 3 * (t - 0.3));
            return q + (ref1 - c);  // translated with the circling reference point
        }), 1e-9) << k;
}

TEST(Motion, RotSinuAndRotFile) {
    MotionRun r = runMotion("rotsinu", R"(<motion><objreal ref="0"><begin mov="1" start="0"/>
        <mvrotsinu id="1" duration="0.3" next="2"><freq v="1"/><ampl v="20"/><axisp1 x="0.23" y="0" z="0.25"/><axisp2 x="0.23" y="1" z="0.25"/></mvrotsinu>
        <mvrotfile id="2" duration="1"><file name="ang.txt"/><axisp1 x="0.23" y="0" z="0.25"/><axisp2 x="0.23" y="1" z="0.25"/></mvrotfile>
        </objreal></motion>)", "0.6", "ang.txt", "0 10\n0.5 40\n");
    const Vec3d c{0.23, 0, 0.25};
    auto sinu = [](double t) { return 20 * M_PI / 180 * std::sin(2 * M_PI * t); };
    for (uint32_t k = 1; k <= 6; ++k)
        EXPECT_LT(worstError(r, k, [&](Vec3d p, double t) {
            if (t <= 0.3) return rotateY(p, c, sinu(t));
            return rotateY(p, c, sinu(0.3) + (30.0 / 0.5) * (t - 0.3) * M_PI / 180);
        }), 1e-9) << k;
}

TEST(Motion, TwoSolitaryWaves) {
    MotionRun r = runMotion("twowaves", R"(<motion><objreal ref="0"><begin mov="1" start="0"/><mvnull id="1"/></objreal></motion>
        <special><wavepaddles><piston_solitary><mkbound value="1"/><start value="0"/><depth value="0.2"/>
        <waveheight value="0.02"/><waves value="2"/><startcoef2 value="0.5"/><waveheight2 value="0.03"/></piston_solitary></wavepaddles></special>)",
                               "1.2");
    PistonSolitary w1(SolitaryTheory::Boussinesq, 0.2, 0.02, 0, 1.1);
    PistonSolitary w2(SolitaryTheory::Boussinesq, 0.2, 0.03, 0.5 * w1.duration(), 1.1);
    for (uint32_t k = 1; k <= 12; ++k)
        EXPECT_LT(worstError(r, k, [&](Vec3d p, double t) {
            return p + Vec3d{w1.displacement(t) + w2.displacement(t), 0, 0};
        }), 1e-9) << k;
}

TEST(Motion, RectilinearThenWaitThenBack) {
    const double dp = 0.02;
    test::BoxCase c = smallTank(dp);
    c.movingBlock({0.2, 0, dp}, {0.26, 0, 0.3});
    // 0.2 m/s for 0.25 s, wait 0.25 s, then back at 0.1 m/s for 0.25 s.
    c.executionXml(R"(<motion><objreal ref="0"><begin mov="1" start="0.1"/>
        <mvrect id="1" duration="0.25" next="2"><vel x="0.2" y="0" z="0"/></mvrect>
        <wait id="2" duration="0.25" next="3"/>
        <mvrect id="3" duration="0.25"><vel x="-0.1" y="0" z="0"/></mvrect></objreal></motion>)");
    c.parameter("TimeMax", "1.0");
    c.parameter("TimeOut", "0.1");
    std::string dir = test::scratchDir("motion_rect").string();
    std::string base = c.write(dir, "Rect");
    RunOptions o;
    o.casePath = base;
    o.outDir = dir + "/out";
    RunSummary s = Simulation(o).run();
    ASSERT_FALSE(s.unstable) << s.stopReason;
    uint32_t b0 = uint32_t(c.boundaryCount() - c.movingCount()), b1 = uint32_t(c.boundaryCount());
    double x0 = movingBlockX(dir + "/out/data/" + partFileName(0), b0, b1).first;
    for (uint32_t k = 1; k <= 10; ++k) {
        PartDataFile f = PartDataFile::open(dir + "/out/data/" + partFileName(k));
        double t = f.state().timeStep;
        auto clampd = [](double v, double lo, double hi) { return std::fmin(std::fmax(v, lo), hi); };
        double expect = 0.2 * clampd(t - 0.1, 0, 0.25) - 0.1 * clampd(t - 0.6, 0, 0.25);
        auto [x, v] = movingBlockX(dir + "/out/data/" + partFileName(k), b0, b1);
        EXPECT_NEAR(x - x0, expect, 1e-9) << "t=" << t;
        double vexp = (t > 0.1 && t < 0.35) ? 0.2 : (t > 0.6 && t < 0.85) ? -0.1 : 0.0;
        EXPECT_NEAR(v, vexp, 1e-6) << "t=" << t;
    }
}

TEST(Motion, SolitaryPistonFollowsGoringPath) {
    const double dp = 0.02, depth = 0.2, height = 0.04;
    test::BoxCase c = smallTank(dp);
    c.movingBlock({0.1, 0, dp}, {0.12, 0, 0.4});
    c.executionXml(R"(<motion><objreal ref="0"><begin mov="1" start="0"/><mvnull id="1"/></objreal></motion>)");
    c.executionXml(R"(<special><wavepaddles><piston_solitary><mkbound value="1"/><start value="0.1"/>
        <depth value="0.2"/><waveheight value="0.04"/></piston_solitary></wavepaddles></special>)");
    c.parameter("TimeMax", "1.5");
    c.parameter("TimeOut", "0.1");
    std::string dir = test::scratchDir("motion_piston").string();
    std::string base = c.write(dir, "Piston");
    RunOptions o;
    o.casePath = base;
    o.outDir = dir + "/out";
    RunSummary s = Simulation(o).run();
    ASSERT_FALSE(s.unstable) << s.stopReason;
    PistonSolitary ref(SolitaryTheory::Boussinesq, depth, height, 0.1, 1.1);
    uint32_t b0 = uint32_t(c.boundaryCount() - c.movingCount()), b1 = uint32_t(c.boundaryCount());
    double x0 = movingBlockX(dir + "/out/data/" + partFileName(0), b0, b1).first;
    for (uint32_t k = 1; k <= 15; ++k) {
        PartDataFile f = PartDataFile::open(dir + "/out/data/" + partFileName(k));
        double t = f.state().timeStep;
        auto [x, v] = movingBlockX(dir + "/out/data/" + partFileName(k), b0, b1);
        EXPECT_NEAR(x - x0, ref.displacement(t), 1e-9) << "t=" << t;
        EXPECT_NEAR(v, ref.velocity(t), 1e-5) << "t=" << t;
    }
}

// DualSPHysics's main_10 piston flume (second-order regular waves, 15,044 particles of GenCase's) run for 0.5 s
// against the real solver's run of the same Case.xml and Case.bi4: the piston particles and every fluid particle
// by id at its Part 10 (t = 0.5 s: the paddle has moved 22 mm forward and stands still). Later the two runs part
// by the phase of the water's vertical settling oscillation, which is common to the whole tank (at 1 s: fluid rms
// 1.05 mm, kinetic energy 0.8 % apart), so the comparison is made before that.
TEST(Motion, PistonFlumeFollowsTheRealSolver) {
    COAST_REQUIRE_REFERENCE();
    const std::string name = "main_10_CasePistonWallAWAS_REG";
    const auto src = test::referenceDir() / "gencase_examples" / name;
    const auto ref = test::referenceDir() / "solver_examples" / name / "data" / "Part_0010.bi4";
    const std::string dir = test::scratchDir("motion_main10").string();
    std::filesystem::copy_file(src / (name + ".xml"), dir + "/" + name + ".xml");
    ASSERT_EQ(std::system(("xz -dc '" + (src / (name + ".bi4.xz")).string() + "' > '" + dir + "/" + name + ".bi4'").c_str()), 0);
    RunOptions o;
    o.casePath = dir + "/" + name;
    o.outDir = dir + "/out";
    o.tmax = 0.5;
    o.tout = 0.5;  // Part 1 at t = 0.5 s
    RunSummary s = Simulation(o).run();
    ASSERT_FALSE(s.unstable) << s.stopReason;
    auto ours = positionsById(dir + "/out/data/" + partFileName(1));
    auto theirs = positionsById(ref.string());
    ASSERT_EQ(ours.size(), theirs.size());
    double pistonWorst = 0, fluidWorst = 0, fluidSq = 0;
    size_t nf = 0;
    for (const auto& [id, p] : theirs) {
        const double d = std::sqrt(norm2(ours.at(id) - p));
        if (id >= 526 && id < 676) pistonWorst = std::max(pistonWorst, d);  // mkbound 10
        if (id >= 676) fluidWorst = std::max(fluidWorst, d), fluidSq += d * d, ++nf;
    }
    const double fluidRms = std::sqrt(fluidSq / double(nf));
    std::printf("main_10 at t=0.5 s against DualSPHysics: piston %.3g m, fluid rms %.3g m, largest %.3g m (dp 0.02)\n",
                pistonWorst, fluidRms, fluidWorst);
    EXPECT_EQ(nf, 14368u);
    EXPECT_LT(pistonWorst, 3e-5);
    EXPECT_LT(fluidRms, 1e-4);    // measured 1.9e-5 m
    EXPECT_LT(fluidWorst, 1e-3);  // measured 2.5e-4 m
}

namespace {

// Water level at (x, 0) of a 2-D Part file: the fluid's kernel sum on a column (the solver's own gauge rule).
double levelAt(const std::string& part, double x, double h, double massFluid, uint32_t nbound) {
    PartDataFile f = PartDataFile::open(part);
    std::vector<uint32_t> idp(f.count());
    std::vector<double> pos(3 * f.count());
    std::vector<float> rho(f.count());
    f.readIdp(idp);
    f.readPos(std::span<double>(pos));
    f.readRhop(rho);
    SurfaceColumn col;
    col.x = x, col.y = 0, col.zmin = 0.05, col.dz = 0.002, col.n = 151;
    std::vector<double> sums(size_t(col.n), 0.0);
    const auto k = WendlandKernelT<double>::make(h, true);
    for (size_t i = 0; i < idp.size(); ++i)
        if (idp[i] >= nbound)
            addToColumn(k, 4 * h * h, col, pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], massFluid / rho[i],
                        [&](int j, double v) { sums[size_t(j)] += v; });
    return levelFromColumn(sums.data(), col, 0.4, col.zmin);
}

// Incident and reflected first-harmonic complex amplitudes of period T (wave number k) from the water levels at
// xa and xb over the Part files [p0, p1) of a 2-D flume run in `dir`, still water `depth` (Goda & Suzuki 1976).
std::pair<std::complex<double>, std::complex<double>> twoGaugeSeparation(const std::string& dir, uint32_t p0,
                                                                         uint32_t p1, double xa, double xb, double T,
                                                                         double k, double depth, const test::BoxCase& c,
                                                                         double dp) {
    const double w = 2 * M_PI / T;
    std::complex<double> a1{0, 0}, a2{0, 0};
    for (uint32_t p = p0; p < p1; ++p) {
        const std::string f = dir + "/out/data/" + partFileName(p);
        const auto e = std::exp(std::complex<double>(0, w * PartDataFile::open(f).state().timeStep));
        a1 += (levelAt(f, xa, c.h(), 1000 * dp * dp, uint32_t(c.boundaryCount())) - depth) * e;
        a2 += (levelAt(f, xb, c.h(), 1000 * dp * dp, uint32_t(c.boundaryCount())) - depth) * e;
    }
    a1 *= 2.0 / double(p1 - p0), a2 *= 2.0 / double(p1 - p0);
    const std::complex<double> i(0, 1);
    const auto e11 = std::exp(i * k * xa), e12 = std::exp(-i * k * xa), e21 = std::exp(i * k * xb),
               e22 = std::exp(-i * k * xb);
    const auto det = e11 * e22 - e12 * e21;
    return {(a1 * e22 - a2 * e12) / det, (e11 * a2 - e21 * a1) / det};
}

}  // namespace

namespace {

// The 3 m flume of the paddle tests: walls 0.4 m high, a paddle block at x = 0.04-0.08 m (mkbound 1, its motion
// an mvnull), water `depth` deep from x = 0.1 m; Symplectic, Wendland, artificial viscosity 0.01 (none at the
// walls), Fourtakas diffusion 0.1; Parts every 0.05 s to tmax.
test::BoxCase paddleFlume(double dp, double depth, const std::string& tmax) {
    test::BoxCase c(dp, true);
    c.tankWalls({0, 0, 0}, {3.0, 0, 0.4}, 2);
    c.movingBlock({0.04, 0, dp}, {0.08, 0, 0.36});
    c.fluidBlock({0.1, 0, dp}, {3.0 - dp, 0, depth});
    for (auto [k, v] : {std::pair{"StepAlgorithm", "2"}, {"Kernel", "2"}, {"ViscoTreatment", "1"}, {"Visco", "0.01"},
                        {"ViscoBoundFactor", "0"}, {"DensityDT", "2"}, {"DensityDTvalue", "0.1"}})
        c.parameter(k, v);
    c.parameter("TimeMax", tmax);
    c.parameter("TimeOut", "0.05");
    c.executionXml(R"(<motion><objreal ref="0"><begin mov="1" start="0"/><mvnull id="1"/></objreal></motion>)");
    return c;
}

}  // namespace

// AWAS against theory: a 3 m flume closed by a wall, regular waves H 0.04 m, T 1 s on 0.2 m of water (dp 0.02). The wall
// sends the waves back; a paddle without absorption sends them back again, so the incident wave grows, while an
// absorbing paddle keeps making the wave it was asked for. The incident amplitude is separated from the
// reflected one with two gauges (Goda & Suzuki 1976) over the last two periods, after the wall's reflection has
// come back to the paddle and gone out again.
TEST(Motion, AwasAbsorbsWhatTheWallSendsBack) {
    const double dp = 0.02, depth = 0.2, H = 0.04, T = 1.0;
    auto flume = [&](const std::string& name, bool awas) {
        test::BoxCase c = paddleFlume(dp, depth, "9");
        c.executionXml(std::string(R"(<special><wavepaddles><piston><mkbound value="1"/><waveorder value="2"/>
            <depth value="0.2"/><waveheight value="0.04"/><waveperiod value="1"/><ramp value="1"/>)") +
                       (awas ? R"(<awas_zsurf><startawas value="1"/><swl value="0.2"/><gaugex valueh="4"/>
                <gaugezmin value="0.1"/><gaugezmax value="0.3"/><gaugedp value="0.25"/></awas_zsurf>)"
                             : "") +
                       "</piston></wavepaddles></special>");
        const std::string dir = test::scratchDir("motion_" + name).string();
        RunOptions o;
        o.casePath = c.write(dir, name);
        o.outDir = dir + "/out";
        RunSummary s = Simulation(o).run();
        EXPECT_FALSE(s.unstable) << s.stopReason;
        // First-harmonic complex amplitudes at x = 1.0 and 1.3 m over parts [p0, p1), then incident and reflected.
        const double kw = PistonRegular(RegularWaveSpec{2, depth, H, T, 0, 0, 0, 1, 1, 9.81}).waveNumber();
        auto separate = [&](uint32_t p0, uint32_t p1) { return twoGaugeSeparation(dir, p0, p1, 1.0, 1.3, T, kw, depth, c, dp); };
        // 2-3 s: the paddle's wave alone (the wall's reflection reaches the gauges at about 3.5 s); 7-9 s: after it
        // has come back to the paddle and out again.
        return std::pair{separate(40, 60), separate(140, 180)};
    };
    const auto [earlyA, lateA] = flume("Awas", true);
    const auto [earlyN, lateN] = flume("NoAwas", false);
    // The incident wave at 7-9 s against the one before any reflection: as complex amplitudes, so that a
    // re-reflection shows whatever phase it comes back with.
    const double changeAwas = std::abs(lateA.first - earlyA.first), changeNone = std::abs(lateN.first - earlyN.first);
    std::printf("incident amplitude 2-3 s %.4f m; at 7-9 s AWAS %.4f (changed by %.4f), none %.4f (by %.4f); "
                "reflected at 7-9 s %.4f / %.4f m\n",
                std::abs(earlyA.first), std::abs(lateA.first), changeAwas, std::abs(lateN.first), changeNone,
                std::abs(lateA.second), std::abs(lateN.second));
    EXPECT_NEAR(std::abs(earlyA.first), std::abs(earlyN.first), 1e-3);  // the same wave until AWAS starts to matter
    EXPECT_GT(std::abs(lateA.second), 0.4 * std::abs(earlyA.first));  // the wall does reflect
    EXPECT_LT(changeAwas, 0.35 * std::abs(lateA.second));            // the absorbing paddle leaves its wave alone
    // Measured (2-core CPU): 0.0019 against 0.0116 reflected with AWAS, 0.0071 against 0.0106 without.
    EXPECT_GT(changeNone, 0.5 * std::abs(lateN.second));             // the other one adds the reflection to it
}

// Passive absorption against a wall: regular waves (H 0.04 m, T 1 s, 0.2 m of water, dp 0.02) run down a 3 m flume
// closed by a wall. With a damping zone one wavelength long in front of the wall (DualSPHysics's recommended
// length, its default redumax 10), the wave that comes back is a small fraction of the one that went in; without
// it, the wall sends back most of it. Incident and reflected first harmonics are separated with two gauges
// (Goda & Suzuki 1976) at x = 0.8 and 1.1 m over 4.5-6.5 s, after the wall's reflection has reached them.
TEST(Motion, DampingZoneAbsorbsWhatTheWallWouldSendBack) {
    const double dp = 0.02, depth = 0.2, H = 0.04, T = 1.0, xa = 0.8, xb = 1.1;
    const double kw = PistonRegular(RegularWaveSpec{2, depth, H, T, 0, 0, 0, 1, 1, 9.81}).waveNumber();
    auto flume = [&](const std::string& name, bool damping) {
        test::BoxCase c = paddleFlume(dp, depth, "6.5");
        // The zone: from x = 1.6 m (f = 0) to 2.8 m (one wavelength, 1.22 m), then full reduction to the wall.
        c.executionXml(std::string(R"(<special><wavepaddles><piston><mkbound value="1"/><waveorder value="2"/>
            <depth value="0.2"/><waveheight value="0.04"/><waveperiod value="1"/><ramp value="1"/></piston>
            </wavepaddles>)") +
                       (damping ? R"(<damping><dampingzone><limitmin x="1.6" y="0" z="0"/><limitmax x="2.8" y="0" z="0"/>
                <overlimit value="0.3"/><redumax value="10"/></dampingzone></damping>)"
                                : "") +
                       "</special>");
        const std::string dir = test::scratchDir("damping_" + name).string();
        RunOptions o;
        o.casePath = c.write(dir, name);
        o.outDir = dir + "/out";
        RunSummary s = Simulation(o).run();
        EXPECT_FALSE(s.unstable) << s.stopReason;
        const auto [inc, ref] = twoGaugeSeparation(dir, 90, 130, xa, xb, T, kw, depth, c, dp);  // 4.5-6.5 s
        return std::pair{std::abs(inc), std::abs(ref)};
    };
    const auto [incD, refD] = flume("Damped", true);
    const auto [incW, refW] = flume("Wall", false);
    std::printf("incident / reflected amplitude at 4.5-6.5 s: damping zone %.4f / %.4f m (Kr %.3f), wall alone %.4f / "
                "%.4f m (Kr %.3f)\n",
                incD, refD, refD / incD, incW, refW, refW / incW);
    EXPECT_NEAR(incD, 0.5 * H, 0.25 * 0.5 * H);  // the paddle's wave, within 25 % of its target amplitude
    // Measured (2-core CPU): Kr 0.079 with the zone, 0.383 with the wall alone (at 10 particles per depth the wave
    // loses a share of its height over the 4 m there and back, so the wall's Kr is well below 1).
    EXPECT_GT(refW / incW, 0.3);                     // the wall alone reflects
    EXPECT_LT(refD / incD, 0.12);                    // the zone takes most of it
    EXPECT_LT(refD / incD, 0.35 * (refW / incW));
}

// A flap against a piston asked for the same wave (H 0.04 m, T 1 s, 0.2 m of water, dp 0.02): linear wavemaker
// theory gives each its stroke (the flap's, hinged on the bed, 1.85 times the piston's). The incident wave,
// separated from the end wall's reflection with two gauges at x = 0.8 and 1.1 m over 2-3 s (before that reflection
// comes back), must be the target's. The flap's particles turn about the hinge by atan(X/d) of the displacement
// X at the still water level.
TEST(Motion, FlapMakesTheWaveLinearTheoryAsksFor) {
    const double dp = 0.02, depth = 0.2, H = 0.04, T = 1.0, xa = 0.8, xb = 1.1;
    const RegularWaveSpec spec{1, depth, H, T, 0, 0, 0, 1, 1, 9.81};
    const double kw = PistonRegular(spec).waveNumber();
    auto flume = [&](const std::string& name, bool flap) {
        test::BoxCase c = paddleFlume(dp, depth, "3");
        c.parameter("SavePosDouble", "1");
        const std::string common = R"(<mkbound value="1"/><waveorder value="1"/><depth value="0.2"/>
            <waveheight value="0.04"/><waveperiod value="1"/><ramp value="1"/>)";
        c.executionXml("<special><wavepaddles>" +
                       (flap ? "<flap>" + common + R"(<variabledraft value="0"/><flapaxis0 x="0.06" y="-1" z="0"/>
                                <flapaxis1 x="0.06" y="1" z="0"/></flap>)"
                             : "<piston>" + common + "</piston>") +
                       "</wavepaddles></special>");
        const std::string dir = test::scratchDir("flap_" + name).string();
        RunOptions o;
        o.casePath = c.write(dir, name);
        o.outDir = dir + "/out";
        RunSummary s = Simulation(o).run();
        EXPECT_FALSE(s.unstable) << s.stopReason;
        const auto [inc, ref] = twoGaugeSeparation(dir, 40, 60, xa, xb, T, kw, depth, c, dp);  // 2-3 s
        // The paddle's top particle at Part 45 (a crest of its motion) against its rest position: its angle about
        // the hinge (0.06, 0).
        double turned = 0, time = 0;
        if (flap) {
            const auto rest = positionsById(dir + "/out/data/" + partFileName(0));
            const std::string f45 = dir + "/out/data/" + partFileName(45);
            const auto now = positionsById(f45);
            time = PartDataFile::open(f45).state().timeStep;
            uint32_t top = 0;
            for (const auto& [id, p] : rest)
                if (p.x > 0.059 && p.x < 0.061 && p.z > rest.at(top).z) top = id;
            turned = std::atan2(now.at(top).x - 0.06, now.at(top).z) - std::atan2(rest.at(top).x - 0.06, rest.at(top).z);
        }
        return std::tuple{std::abs(inc), std::abs(ref), turned, time};
    };
    const auto [incF, refF, turned, time] = flume("Flap", true);
    const auto [incP, refP, unused1, unused2] = flume("Piston", false);
    const FlapRegular theory(spec, 0);
    std::printf("incident amplitude at 2-3 s: flap %.5f m (reflected %.5f), piston %.5f m (reflected %.5f), target "
                "%.3f; flap stroke %.5f m against the piston's %.5f; angle at t=%.4f %.6f rad (theory %.6f)\n",
                incF, refF, incP, refP, 0.5 * H, theory.stroke(), PistonRegular(spec).stroke(), time, turned,
                theory.angle(time));
    EXPECT_NEAR(theory.stroke() / PistonRegular(spec).stroke(), 1.85, 0.01);
    EXPECT_NEAR(turned, theory.angle(time), 1e-6);
    EXPECT_GT(std::fabs(turned), 0.15);  // at its largest: atan(S/2 / d) = 0.18 rad
    // Measured (2-core CPU): flap 0.0194 m, piston 0.0166 m. At 10 particles per depth the piston loses more: its
    // foot slides along the bed, where the flap's hinge stays put.
    EXPECT_NEAR(incF, 0.5 * H, 0.1 * 0.5 * H);
    EXPECT_NEAR(incP, 0.5 * H, 0.25 * 0.5 * H);
    EXPECT_GT(incF, incP);
}

// Irregular waves from a piston (JONSWAP Hs 0.04 m, Tp 1.5 s, 0.2 m of water, 200 components, a 1.5 s ramp; dp 0.02):
// the water level 0.91 m in front of the paddle against linear theory's elevation of the paddle's own components
// there, over 1.5-3.5 s (before the end wall's reflection comes back). The series is irregular (no period), so
// matching it in time shows every component made with its own amplitude and phase.
namespace {

// The level 1 m from the flume's end wall against linear theory for an irregular paddle (see below); returns the
// correlation, the rms difference, theory's and the measured standard deviations.
std::array<double, 4> irregularAgainstTheory(bool flap) {
    const double dp = 0.02, depth = 0.2, x = 1.0, front = 0.09;  // the paddle's face at rest
    test::BoxCase c = paddleFlume(dp, depth, "3.5");
    const std::string tag = flap ? "flap_spectrum" : "piston_spectrum";
    c.executionXml("<special><wavepaddles><" + tag + R"(><mkbound value="1"/><depth value="0.2"/>
        <spectrum value="jonswap"/><discretization value="random"/><waveheight value="0.04"/><waveperiod value="1.5"/>
        <peakcoef value="3.3"/><waves value="200"/><randomseed value="7"/><ramptime value="1.5"/>)" +
                   (flap ? R"(<flapaxis0 x="0.06" y="-1" z="0"/><flapaxis1 x="0.06" y="1" z="0"/>)" : "") + "</" + tag +
                   "></wavepaddles></special>");
    const std::string dir = test::scratchDir(flap ? "irregular_flap" : "irregular").string();
    RunOptions o;
    o.casePath = c.write(dir, "Irregular");
    o.outDir = dir + "/out";
    o.quiet = true;
    RunSummary s = Simulation(o).run();
    EXPECT_FALSE(s.unstable) << s.stopReason;
    IrregularWaveSpec w;
    w.spectrum = {SpectrumKind::Jonswap, 0.04, 1.5, 3.3};
    w.split = SpectrumSplit::Random;
    w.waves = 200, w.seed = 7, w.depth = depth, w.rampTime = 1.5, w.flap = flap;
    const IrregularPaddle theory(w);
    const std::string p0 = dir + "/out/data/" + partFileName(0);
    const double still = levelAt(p0, x, c.h(), 1000 * dp * dp, uint32_t(c.boundaryCount()));
    double sm = 0, st = 0, smm = 0, stt = 0, smt = 0, se = 0;
    int n = 0;
    for (uint32_t p = 30; p <= 70; ++p) {
        const std::string f = dir + "/out/data/" + partFileName(p);
        const double t = PartDataFile::open(f).state().timeStep;
        const double m = levelAt(f, x, c.h(), 1000 * dp * dp, uint32_t(c.boundaryCount())) - still;
        const double th = theory.elevation(x - front, t);
        sm += m, st += th, smm += m * m, stt += th * th, smt += m * th, se += (m - th) * (m - th), ++n;
    }
    const double cov = smt / n - sm / n * st / n, vm = smm / n - sm / n * sm / n, vt = stt / n - st / n * st / n;
    const double corr = cov / std::sqrt(vm * vt), rms = std::sqrt(se / n), sdT = std::sqrt(vt);
    std::printf("irregular waves from a %s at x = %.2f m, 1.5-3.5 s: correlation with linear theory %.3f, rms "
                "difference %.4f m (theory's standard deviation %.4f m, measured %.4f m)\n",
                flap ? "flap" : "piston", x, corr, rms, sdT, std::sqrt(vm));
    return {corr, rms, sdT, std::sqrt(vm)};
}

}  // namespace

TEST(Motion, IrregularPistonFollowsLinearTheory) {
    const auto [corr, rms, sdT, sdM] = irregularAgainstTheory(false);
    // Measured (2-core CPU): correlation 0.965, rms difference 0.0019 m of a 0.0067 m standard deviation, the
    // measured one 15 % low (the shortest components, 0.54 m long, are 27 spacings: SPH damps them most). With Tp 1 s
    // the band reaches 2.5 Hz (0.25 m, 12 spacings) and the correlation falls to 0.79.
    EXPECT_GT(corr, 0.93);
    EXPECT_LT(rms, 0.4 * sdT);
    EXPECT_NEAR(sdM / sdT, 1.0, 0.25);
}

// The same sea from a flap hinged on the bed at the paddle's foot (x = 0.06 m). Measured (2-core CPU): correlation
// 0.962, rms difference 0.0019 m, standard deviation 0.0068 m against theory's 0.0067 m.
TEST(Motion, IrregularFlapFollowsLinearTheory) {
    const auto [corr, rms, sdT, sdM] = irregularAgainstTheory(true);
    EXPECT_GT(corr, 0.93);
    EXPECT_LT(rms, 0.4 * sdT);
    EXPECT_NEAR(sdM / sdT, 1.0, 0.25);
}
