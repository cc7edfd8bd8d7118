// The CUDA backend against the CPU reference on the same cases. Skipped where no GPU is present (CI).
#include <gtest/gtest.h>

#include <cuda_runtime_api.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <cstdlib>

#include "analysis/flow_metrics.h"
#include "box_case.h"
#include "coast/particle_files.h"
#include "float_info.h"
#include "solver/gpu_backend_factory.h"
#include "solver/simulation.h"
#include "test_support.h"

using namespace coast;
using namespace coast::sph;

namespace {

bool haveGpu() {
    if (!gpuBackendBuilt()) return false;
    int n = 0;
    return cudaGetDeviceCount(&n) == cudaSuccess && n > 0;
}

#define REQUIRE_GPU()                                                    \
    do {                                                                 \
        if (!haveGpu()) GTEST_SKIP() << "no CUDA device (or no CUDA build)"; \
    } while (0)

// cellReach 0: the backend's default (cells of 2h on the CPU, h on the GPU); cellSplitX 0: cells as cubes.
RunSummary run(const std::string& base, const std::string& out, bool gpu, int cellReach = 0, int cellSplitX = 0) {
    RunOptions o;
    o.casePath = base;
    o.outDir = out;
    o.gpu = gpu;
    o.cellReach = cellReach;
    o.cellSplitX = cellSplitX;
    return Simulation(o).run();
}

void parameters(test::BoxCase& c, const char* tmax, const char* tout) {
    for (auto [k, v] : {std::pair{"StepAlgorithm", "1"}, {"VerletSteps", "40"}, {"Kernel", "1"}, {"ViscoTreatment", "1"},
                        {"Visco", "0.1"}, {"DensityDT", "2"}, {"DensityDTvalue", "0.1"}})
        c.parameter(k, v);
    c.parameter("TimeMax", tmax);
    c.parameter("TimeOut", tout);
}

void compareDamBreak(test::BoxCase& c, const std::string& name, double mass, int gpuCellReach = 0,
                     int gpuCellSplitX = 0) {
    std::string dir = test::scratchDir("gpu_" + name).string();
    std::string base = c.write(dir, name);
    RunSummary a = run(base, dir + "/cpu", false);
    RunSummary b = run(base, dir + "/gpu", true, gpuCellReach, gpuCellSplitX);
    ASSERT_FALSE(a.unstable) << a.stopReason;
    ASSERT_FALSE(b.unstable) << b.stopReason;
    FlowMetrics ma = flowMetrics(dir + "/cpu/data/" + partFileName(a.parts - 1), mass);
    FlowMetrics mb = flowMetrics(dir + "/gpu/data/" + partFileName(b.parts - 1), mass);
    EXPECT_EQ(ma.fluid, mb.fluid);
    double x0 = 0;  // fronts measured from the tank wall
    double df = std::fabs(mb.frontX999 - ma.frontX999) / (ma.frontX999 - x0);
    double dk = std::fabs(mb.kinetic - ma.kinetic) / ma.kinetic;
    std::printf("%s at t=%.4f/%.4f: front %.5f vs %.5f (%.3f%%), kinetic %.5f vs %.5f (%.3f%%), steps %llu vs %llu\n",
                name.c_str(), ma.time, mb.time, ma.frontX999, mb.frontX999, 100 * df, ma.kinetic, mb.kinetic, 100 * dk,
                (unsigned long long)a.steps, (unsigned long long)b.steps);
    EXPECT_LT(df, 0.005);
    EXPECT_LT(dk, 0.005);
}

}  // namespace

TEST(GpuAgreement, DamBreak2DHalfSecond) {
    REQUIRE_GPU();
    const double dp = 0.01;
    test::BoxCase c(dp, true);
    c.tankWalls({0, 0, 0}, {1.6, 0, 0.6}, 2);
    c.fluidBlock({dp, 0, dp}, {0.4, 0, 0.3});
    parameters(c, "0.5", "0.5");
    compareDamBreak(c, "DamBreak2D", 1000 * dp * dp);
}

// The 3-D dam break of dp 0.02 m, 0.5 s; gpuCellReach 1 runs the GPU with -cellmode:full, 3 with -cellmode:third.
static void damBreak3D(const std::string& name, int gpuCellReach, int gpuCellSplitX = 0) {
    const double dp = 0.02;
    test::BoxCase c(dp, false);
    c.tankWalls({0, 0, 0}, {1.6, 0.66, 0.4}, 1);
    c.fluidBlock({dp, dp, dp}, {0.4, 0.66 - dp, 0.3});
    parameters(c, "0.5", "0.5");
    compareDamBreak(c, name, 1000 * dp * dp * dp, gpuCellReach, gpuCellSplitX);
}

// mDBC (Boundary=2): the ghost-node densities of the walls on the GPU against the CPU's, in 2-D and 3-D, the
// walls three rows thick with their normals to the surface half a spacing in front of the first row. The 2-D run
// stops at 0.3 s: the fit's switch between first order and Shepard (and the rho0 floor) turns on round-off, and
// in 2-D the runs part faster than with DBC (H100, kinetic energy: equal to 6 digits at 0.1 s, 0.014 % apart at
// 0.25 s, 0.69 % at 0.5 s, where DBC's are 0.02 % apart); the 3-D run agrees to 0.002 % at 0.5 s.
TEST(GpuAgreement, DamBreak2DMdbcPointThreeSeconds) {
    REQUIRE_GPU();
    const double dp = 0.01;
    test::BoxCase c(dp, true);
    c.tankWalls({0, 0, 0}, {1.6, 0, 0.6}, 3);
    c.wallNormalsTo({dp / 2, 0, dp / 2}, {1.6 - dp / 2, 0, 1e9}, 2 * c.h());
    c.fluidBlock({dp, 0, dp}, {0.4, 0, 0.3});
    parameters(c, "0.3", "0.3");
    c.parameter("Boundary", "2");
    compareDamBreak(c, "DamBreak2DMdbc", 1000 * dp * dp);
}

TEST(GpuAgreement, DamBreak3DMdbcHalfSecond) {
    REQUIRE_GPU();
    const double dp = 0.02;
    test::BoxCase c(dp, false);
    c.tankWalls({0, 0, 0}, {1.6, 0.66, 0.4}, 3);
    c.wallNormalsTo({dp / 2, dp / 2, dp / 2}, {1.6 - dp / 2, 0.66 - dp / 2, 1e9}, 2 * c.h());
    c.fluidBlock({dp, dp, dp}, {0.4, 0.66 - dp, 0.3});
    parameters(c, "0.5", "0.5");
    c.parameter("Boundary", "2");
    compareDamBreak(c, "DamBreak3DMdbc", 1000 * dp * dp * dp);
}

TEST(GpuAgreement, DamBreak3DHalfSecond) {
    REQUIRE_GPU();
    damBreak3D("DamBreak3D", 0);
}

TEST(GpuAgreement, DamBreak3DCellsOf2h) {
    REQUIRE_GPU();
    damBreak3D("DamBreak3DFull", 1);
}

// Cells of 2h/3, split in 2 along x: reach 3 across, 6 along x, with the mirrored pass's half rows.
TEST(GpuAgreement, DamBreak3DCellsOfTwoThirdsSplitAlongX) {
    REQUIRE_GPU();
    damBreak3D("DamBreak3DThirdSplitX", 3, 2);
}

// Without periodic sides or SPS the GPU evaluates each pair once for both particles; COAST_GPU_PASS=gather runs
// the pass that gathers each particle's own sums instead, which must agree as well.
TEST(GpuAgreement, DamBreak3DGatherPass) {
    REQUIRE_GPU();
    setenv("COAST_GPU_PASS", "gather", 1);
    damBreak3D("DamBreak3DGather", 0);
    unsetenv("COAST_GPU_PASS");
}

// A pass the backend does not know is refused by name before anything runs.
TEST(GpuAgreement, UnknownPassIsRefused) {
    REQUIRE_GPU();
    const double dp = 0.02;
    test::BoxCase c(dp, true);
    c.tankWalls({0, 0, 0}, {0.4, 0, 0.3}, 2);
    c.fluidBlock({dp, 0, dp}, {0.2, 0, 0.1});
    parameters(c, "0.01", "0.01");
    const std::string dir = test::scratchDir("gpu_unknown_pass").string();
    const std::string base = c.write(dir, "UnknownPass");
    setenv("COAST_GPU_PASS", "both", 1);
    try {
        run(base, dir + "/gpu", true);
        ADD_FAILURE() << "COAST_GPU_PASS=both was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("COAST_GPU_PASS: expected gather or mirror, not 'both'"),
                  std::string::npos)
            << e.what();
    }
    unsetenv("COAST_GPU_PASS");
}

// The 2-D dam break with laminar+SPS, Symplectic, Wendland, Molteni diffusion and Shepard every 30 steps, to
// 0.4 s: the front strikes the far wall at 0.5 s, and there a change of rounding alone (the same physics
// reassociated, CPU against CPU) moved the kinetic energy by 0.40%, against 0.03% at 0.4 s.
static void damBreak2DSps(const std::string& name) {
    const double dp = 0.01;
    test::BoxCase c(dp, true);
    c.tankWalls({0, 0, 0}, {1.6, 0, 0.6}, 2);
    c.fluidBlock({dp, 0, dp}, {0.4, 0, 0.3});
    for (auto [k, v] : {std::pair{"StepAlgorithm", "2"}, {"Kernel", "2"}, {"ViscoTreatment", "2"}, {"Visco", "1e-6"},
                        {"DensityDT", "1"}, {"ShepardSteps", "30"}, {"TimeMax", "0.4"}, {"TimeOut", "0.4"}})
        c.parameter(k, v);
    compareDamBreak(c, name, 1000 * dp * dp);
}

TEST(GpuAgreement, DamBreak2DLaminarSpsSymplecticWendland) {
    REQUIRE_GPU();
    damBreak2DSps("DamBreak2DSps");
}

// With SPS the gather pass is the default; the mirrored pass (stress divergence and strain rate mirrored too)
// must agree as well.
TEST(GpuAgreement, DamBreak2DLaminarSpsMirroredPass) {
    REQUIRE_GPU();
    setenv("COAST_GPU_PASS", "mirror", 1);
    damBreak2DSps("DamBreak2DSpsMirror");
    unsetenv("COAST_GPU_PASS");
}

// Positions of a Part file's particles, indexed by particle id.
static std::vector<double> positionsById(const std::string& path) {
    PartDataFile f = PartDataFile::open(path);
    std::vector<uint32_t> idp(f.count());
    std::vector<double> pos(3 * f.count()), byId(3 * f.count());
    f.readIdp(idp);
    f.readPos(std::span<double>(pos));
    for (size_t i = 0; i < idp.size(); ++i)
        for (int k = 0; k < 3; ++k) byId[3 * idp[i] + k] = pos[3 * i + k];
    return byId;
}

// Runs a case for `steps` steps of DtFixed = dt on the CPU and the GPU; the largest difference of any
// particle's position between the two. On a periodic axis p and p + T are one point (T = the PeriXinc/
// PeriYinc the Part file declares): a particle sitting on a periodic side may be wrapped by one backend and
// not the other after a 1e-15 m difference, so each particle is compared with the nearest image.
static double largestPositionDifference(const std::string& base, const std::string& dir, double dt, uint64_t steps) {
    RunOptions o;
    o.casePath = base;
    o.tmax = double(steps) * dt - 1e-9;
    o.tout = 1;
    for (bool gpu : {false, true}) {
        o.outDir = dir + (gpu ? "/gpu" : "/cpu");
        o.gpu = gpu;
        RunSummary s = Simulation(o).run();
        EXPECT_EQ(s.steps, steps);
        EXPECT_EQ(s.excluded, 0u);
    }
    const std::string cpuPart = dir + "/cpu/data/" + partFileName(1);
    auto a = positionsById(cpuPart);
    auto b = positionsById(dir + "/gpu/data/" + partFileName(1));
    EXPECT_EQ(a.size(), b.size());
    const PartRootInfo st = PartDataFile::open(cpuPart).info();
    std::vector<Double3> images{{0, 0, 0}};
    for (const Double3& t : {st.periXinc, st.periYinc, st.periZinc}) {
        if (t[0] == 0 && t[1] == 0 && t[2] == 0) continue;
        for (size_t k = images.size(); k-- > 0;)
            for (double sign : {-1.0, 1.0})
                images.push_back({images[k][0] + sign * t[0], images[k][1] + sign * t[1], images[k][2] + sign * t[2]});
    }
    double worst = 0;
    for (size_t i = 0; i + 2 < std::min(a.size(), b.size()); i += 3) {
        double best = 1e300;
        for (const Double3& t : images) {
            double d = 0;
            for (int k = 0; k < 3; ++k) d = std::max(d, std::fabs(a[i + k] - b[i + k] - t[k]));
            best = std::min(best, d);
        }
        worst = std::max(worst, best);
    }
    return worst;
}

TEST(GpuAgreement, SkewedPeriodicFlowHundredSteps) {
    // A layer driven along x through a box periodic in x (copies shifted by XPeriodicIncY = 0.05 m, not a whole
    // number of spacings) and y: the GPU's skewed-copy search and wrap against the CPU's, 100 fixed steps. The
    // drive (60 m/s^2 along x) carries the last column 1.2 cm, across the x side, where the wrap shifts it in y.
    REQUIRE_GPU();
    const double dp = 0.02;
    test::BoxCase c(dp, false);
    c.bottomWall({0, 0, dp}, {0.48 - dp, 0.32 - dp, dp}, 2);
    c.fluidBlock({0, 0, 2 * dp}, {0.48 - dp, 0.32 - dp, 0.16});
    c.gravity(60.0, 0, -9.81);
    c.domainTop("default + 50%");
    for (auto [k, v] : {std::pair{"Kernel", "2"}, {"ViscoTreatment", "1"}, {"Visco", "0.05"}, {"DensityDT", "3"},
                        {"XPeriodicIncY", "0.05"}, {"YPeriodicIncX", "0"}, {"DtFixed", "2e-4"}, {"SavePosDouble", "1"},
                        {"TimeMax", "1"}, {"TimeOut", "1"}})
        c.parameter(k, v);
    std::string dir = test::scratchDir("gpu_skewed").string();
    std::string base = c.write(dir, "Skewed");
    const double worst = largestPositionDifference(base, dir, 2e-4, 100);
    std::printf("skewed periodic flow, 100 steps: largest CPU-GPU position difference %.3e m = %.3e dp\n", worst,
                worst / dp);
    // Driven this hard the layer amplifies float-level differences (the GPU forms r_ab in float from positions
    // relative to the domain corner, the CPU in double): 4.0e-4 dp measured on an H200. A wrong neighbour set
    // or wrap gives differences of the order of dp or of the period.
    EXPECT_LT(worst, 2e-3 * dp);
}

TEST(GpuAgreement, StillTankHundredSteps) {
    REQUIRE_GPU();
    const double dp = 0.02;
    test::BoxCase c(dp, false);
    c.tankWalls({0, 0, 0}, {0.5, 0.5, 0.5}, 2);
    c.fluidBlock({dp, dp, dp}, {0.5 - dp, 0.5 - dp, 0.3});
    parameters(c, "1", "1");
    c.parameter("DtFixed", "1e-4");  // exactly 100 steps on both
    c.parameter("SavePosDouble", "1");
    std::string dir = test::scratchDir("gpu_still").string();
    std::string base = c.write(dir, "Still");
    const double worst = largestPositionDifference(base, dir, 1e-4, 100);
    std::printf("still tank, 100 steps: largest CPU-GPU position difference %.3e m = %.3e dp\n", worst, worst / dp);
    EXPECT_LT(worst, 1e-4 * dp);
}

TEST(GpuAgreement, FluidSpillingOffABedIsExcludedAlike) {
    // A 2-D column collapsing on a bed with no side walls: the fluid runs off both edges and leaves the domain,
    // so particles are excluded nearly every step between 0.1 and 0.4 s. The GPU makes the check of most steps
    // in the next step's cell sort (the check of an output step is made at once); the CPU at the end of each
    // step. Both must exclude at the same instants and keep the same fluid.
    REQUIRE_GPU();
    const double dp = 0.01;
    test::BoxCase c(dp, true);
    c.bottomWall({0, 0, 0}, {0.8, 0, 0}, 2);
    c.fluidBlock({0.25, 0, dp}, {0.55, 0, 0.2});
    parameters(c, "0.4", "0.1");
    std::string dir = test::scratchDir("gpu_spill").string();
    std::string base = c.write(dir, "Spill");
    RunSummary a = run(base, dir + "/cpu", false);
    RunSummary b = run(base, dir + "/gpu", true);
    ASSERT_FALSE(a.unstable) << a.stopReason;
    ASSERT_FALSE(b.unstable) << b.stopReason;
    const double mass = 1000 * dp * dp;
    FlowMetrics ma = flowMetrics(dir + "/cpu/data/" + partFileName(a.parts - 1), mass);
    FlowMetrics mb = flowMetrics(dir + "/gpu/data/" + partFileName(b.parts - 1), mass);
    const double dk = std::fabs(mb.kinetic - ma.kinetic) / ma.kinetic;
    std::printf("spill at t=%.4f/%.4f: excluded %zu vs %zu of %zu fluid, kinetic %.5f vs %.5f (%.3f%%), steps %llu vs %llu\n",
                ma.time, mb.time, a.excluded, b.excluded, c.fluidCount(), ma.kinetic, mb.kinetic, 100 * dk,
                (unsigned long long)a.steps, (unsigned long long)b.steps);
    EXPECT_GT(a.excluded, c.fluidCount() / 10);  // the exclusion path is exercised
    // Exclusion at the edges is where the two runs' last-digit differences show first: a few particles may
    // leave a step apart, so a handful of them is allowed either way.
    EXPECT_LE(std::abs(double(a.excluded) - double(b.excluded)), std::max(3.0, 0.01 * double(a.excluded)));
    EXPECT_EQ(size_t(ma.fluid), c.fluidCount() - a.excluded);
    EXPECT_EQ(size_t(mb.fluid), c.fluidCount() - b.excluded);
    EXPECT_LT(dk, 0.01);
}

// A piston wave flume (regular second-order waves, H 0.06 m, T 1.2 s on 0.3 m of water, one period of ramp),
// 2 s: the paddle's motion is computed on the host for both backends, so what is compared is the fluid it drives;
// with AWAS from 1.2 s, the paddle's correction follows the free surface each backend measures in front of it.
static void pistonFlume(const std::string& name, const std::string& awas, const std::string& damping = "",
                        bool flap = false) {
    const double dp = 0.02;
    test::BoxCase c(dp, true);
    c.tankWalls({0, 0, 0}, {6.0, 0, 0.6}, 2);
    c.movingBlock({0.1, 0, dp}, {0.14, 0, 0.5});
    c.fluidBlock({0.16, 0, dp}, {6.0 - dp, 0, 0.3});
    parameters(c, "2", "0.5");
    c.executionXml(R"(<motion><objreal ref="0"><begin mov="1" start="0"/><mvnull id="1"/></objreal></motion>)");
    const std::string paddle = flap ? R"(<flap><mkbound value="1"/><depth value="0.3"/><flapaxis0 x="0.12" y="-1" z="0"/>
        <flapaxis1 x="0.12" y="1" z="0"/><waveheight value="0.06"/><waveperiod value="1.2"/><ramp value="1"/></flap>)"
                                    : R"(<piston><mkbound value="1"/><waveorder value="2"/><depth value="0.3"/>
        <waveheight value="0.06"/><waveperiod value="1.2"/><ramp value="1"/>)" + awas + "</piston>";
    c.executionXml("<special><wavepaddles>" + paddle + "</wavepaddles>" + damping + R"(<gauges><default><computedt value="0.02"/><output value="true"/></default>
        <velocity name="U1"><point x="1.0" y="0" z="0.2"/></velocity>
        <swl name="L1"><point0 x="1.0" y="0" z="0.1"/><point2 x="1.0" y="0" z="0.5"/><pointdp coefdp="0.25"/></swl>
        <maxz name="Z1"><point0 x="1.0" y="0" z="0"/><height value="0.6"/></maxz>
        </gauges></special>)");
    std::string dir = test::scratchDir("gpu_" + name).string();
    std::string base = c.write(dir, "Flume");
    RunSummary a = run(base, dir + "/cpu", false);
    RunSummary b = run(base, dir + "/gpu", true);
    ASSERT_FALSE(a.unstable) << a.stopReason;
    ASSERT_FALSE(b.unstable) << b.stopReason;
    const double mass = 1000 * dp * dp;
    FlowMetrics ma = flowMetrics(dir + "/cpu/data/" + partFileName(a.parts - 1), mass);
    FlowMetrics mb = flowMetrics(dir + "/gpu/data/" + partFileName(b.parts - 1), mass);
    EXPECT_EQ(ma.fluid, mb.fluid);
    const double dk = std::fabs(mb.kinetic - ma.kinetic) / ma.kinetic;
    std::printf("%s at t=%.4f/%.4f: kinetic %.6f vs %.6f (%.3f%%), crest %.5f vs %.5f m, steps %llu vs %llu\n",
                name.c_str(), ma.time, mb.time, ma.kinetic, mb.kinetic, 100 * dk, ma.zMax, mb.zMax, (unsigned long long)a.steps,
                (unsigned long long)b.steps);
    // The tank's vertical settling oscillation carries most of the kinetic energy and parts the backends by up to
    // 1 % in 2 s (H200: 0.99 %, and 0.21 % with AWAS), while the crest stays within 0.1 mm.
    EXPECT_LT(dk, 0.02);
    EXPECT_NEAR(ma.zMax, mb.zMax, 0.05 * dp);
    if (damping.empty()) EXPECT_GT(ma.kinetic, 1.0);  // the paddle made waves: 2.04 J, a crest 27.5 mm up on the CPU
    else EXPECT_LT(ma.kinetic, 1.9);  // the zone took a share of it: 1.79 J on the CPU (H100 machine's), 2.04 J without
    // The in-solver gauges at 1 m, every row of the run: velocity and water level on both backends.
    auto rows = [](const std::string& path) {
        std::ifstream f(path);
        std::vector<std::vector<double>> out;
        std::string line;
        std::getline(f, line);  // header
        while (std::getline(f, line)) {
            std::vector<double> v;
            std::stringstream in(line);
            for (std::string c; std::getline(in, c, ';');) v.push_back(std::stod(c));
            out.push_back(v);
        }
        return out;
    };
    const auto ua = rows(dir + "/cpu/GaugesVel_U1.csv"), ub = rows(dir + "/gpu/GaugesVel_U1.csv");
    const auto la = rows(dir + "/cpu/GaugesSWL_L1.csv"), lb = rows(dir + "/gpu/GaugesSWL_L1.csv");
    ASSERT_EQ(ua.size(), ub.size());
    ASSERT_EQ(la.size(), lb.size());
    ASSERT_GE(ua.size(), 5u);
    double dv = 0, dz = 0, peak = 0;
    for (size_t k = 0; k < ua.size(); ++k) {
        dv = std::max(dv, std::fabs(ua[k][1] - ub[k][1]));
        peak = std::max(peak, std::fabs(ua[k][1]));
        dz = std::max(dz, std::fabs(la[k][3] - lb[k][3]));
    }
    const auto za = rows(dir + "/cpu/GaugesMaxZ_Z1.csv"), zb = rows(dir + "/gpu/GaugesMaxZ_Z1.csv");
    ASSERT_EQ(za.size(), zb.size());
    double dmax = 0;
    for (size_t k = 0; k < za.size(); ++k) dmax = std::max(dmax, std::fabs(za[k][1] - zb[k][1]));
    std::printf("%s gauges at 1 m: velocity %.2e m/s apart (peak %.3f), level %.2e m apart, maxz %.2e m apart\n",
                name.c_str(), dv, peak, dz, dmax);
    EXPECT_LT(dmax, 0.1 * dp);
    // At 1 m the wave has just come (peak 0.04 m/s by 2 s) and the tank's settling oscillation, which parts the
    // backends' kinetic energies, shows in the velocity: H100 0.0100 and 0.0034 m/s apart; the level 0.13 mm.
    EXPECT_LT(dv, 0.015);
    EXPECT_LT(dz, 0.1 * dp);
    if (awas.empty()) return;
    // The last row of each backend's AWASFreeSurf_mkbound_1.csv: where the paddle's gauge was, what it measured.
    auto lastRow = [](const std::string& path) {
        std::ifstream f(path);
        std::string line, last;
        while (std::getline(f, line))
            if (!line.empty()) last = line;
        std::vector<double> v;
        std::stringstream in(last);
        for (std::string c; std::getline(in, c, ';');) v.push_back(std::stod(c));
        return v;
    };
    auto ra = lastRow(dir + "/cpu/AWASFreeSurf_mkbound_1.csv"), rb = lastRow(dir + "/gpu/AWASFreeSurf_mkbound_1.csv");
    ASSERT_EQ(ra.size(), 8u);
    ASSERT_EQ(rb.size(), 8u);
    std::printf("AWAS gauge at t=%.4f: x %.5f vs %.5f m, surface %.5f vs %.5f m\n", ra[0], ra[1], rb[1], ra[2], rb[2]);
    // The paddle (and its gauge) moved alike: its correction integrates the surface each backend measured (the
    // paddles 0.01 mm apart on an H200, 0.15 mm on an H100, of a 0.09 m stroke).
    EXPECT_NEAR(ra[1], rb[1], 5e-4);
    EXPECT_NEAR(ra[2], rb[2], 0.1 * dp);
}

TEST(GpuAgreement, PistonWaveFlumeTwoSeconds) {
    REQUIRE_GPU();
    pistonFlume("PistonFlume", "");
}

TEST(GpuAgreement, PistonWaveFlumeAwasTwoSeconds) {
    REQUIRE_GPU();
    pistonFlume("PistonFlumeAwas", R"(<awas_zsurf><startawas value="1.2"/><swl value="0.3"/><gaugex valueh="4"/>
        <gaugezmin value="0.1"/><gaugezmax value="0.5"/><gaugedp value="0.25"/><savedata value="1"/></awas_zsurf>)");
}

// A damping zone over the flume's first metres, where the wave and the tank's settling both run: the velocities
// it reduces each step are the same on both backends.
TEST(GpuAgreement, PistonWaveFlumeDampedTwoSeconds) {
    REQUIRE_GPU();
    pistonFlume("PistonFlumeDamped", "", R"(<damping><dampingzone><limitmin x="0.4" y="0" z="0"/>
        <limitmax x="1.4" y="0" z="0"/><overlimit value="4"/><redumax value="5"/><factorxyz x="1" y="1" z="0.5"/>
        </dampingzone></damping>)");
}

// A flap turning about its foot instead of the piston: the rotation of the paddle's particles on both backends.
TEST(GpuAgreement, FlapWaveFlumeTwoSeconds) {
    REQUIRE_GPU();
    pistonFlume("FlapFlume", "", "", true);
}

// Floating bodies on both backends: in a 3-D tank (0.4 m cube, water 0.3 m deep, dp 20 mm) a 0.1 m cube twice as
// dense as water, placed off the middle so that the flow around it is lopsided, for 0.3 s (it sinks 0.11 m). Its
// centre, velocity and angular velocity at every Part, CPU against GPU (the GPU's force pass is then the gather
// pass). Measured on an H200: 3.2e-6 m, 1.9e-4 m/s, 3.6e-3 rad/s.
TEST(GpuAgreement, SinkingCubeThreeTenthsOfASecond) {
    REQUIRE_GPU();
    const double dp = 0.02;
    test::BoxCase c(dp, false);
    c.tankWalls({0, 0, 0}, {0.4, 0.4, 0.45}, 2);
    c.floatingBlock({0.12, 0.16, 0.14}, {0.22, 0.26, 0.22}, 2.0);
    // Water around and under the cube (the cube's lattice points are its own).
    c.fluidBlock({dp, dp, dp}, {0.1, 0.4 - dp, 0.3});
    c.fluidBlock({0.24, dp, dp}, {0.4 - dp, 0.4 - dp, 0.3});
    c.fluidBlock({0.12, dp, dp}, {0.22, 0.14, 0.3});
    c.fluidBlock({0.12, 0.28, dp}, {0.22, 0.4 - dp, 0.3});
    c.fluidBlock({0.12, 0.16, dp}, {0.22, 0.26, 0.12}, 0.3);
    c.fluidBlock({0.12, 0.16, 0.24}, {0.22, 0.26, 0.3});
    for (auto [k, v] : {std::pair{"StepAlgorithm", "2"}, {"Kernel", "2"}, {"ViscoTreatment", "1"}, {"Visco", "0.05"},
                        {"DensityDT", "2"}, {"DensityDTvalue", "0.1"}})
        c.parameter(k, v);
    c.parameter("TimeMax", "0.3");
    c.parameter("TimeOut", "0.05");
    const std::string dir = test::scratchDir("gpu_floating").string();
    const std::string base = c.write(dir, "SinkingCube");
    RunSummary a = run(base, dir + "/cpu", false);
    RunSummary b = run(base, dir + "/gpu", true);
    ASSERT_FALSE(a.unstable) << a.stopReason;
    ASSERT_FALSE(b.unstable) << b.stopReason;
    const auto ra = test::readFloatInfo(dir + "/cpu/data/PartFloatInfo.ibi4");
    const auto rb = test::readFloatInfo(dir + "/gpu/data/PartFloatInfo.ibi4");
    ASSERT_EQ(ra.size(), 7u);
    ASSERT_EQ(rb.size(), 7u);
    double dc = 0, dv = 0, dw = 0;
    for (size_t k = 1; k < ra.size(); ++k)
        for (int q = 0; q < 3; ++q) {
            dc = std::max(dc, std::fabs(ra[k][0].centre[q] - rb[k][0].centre[q]));
            dv = std::max(dv, std::fabs(ra[k][0].vel[q] - rb[k][0].vel[q]));
            dw = std::max(dw, std::fabs(ra[k][0].omega[q] - rb[k][0].omega[q]));
        }
    const auto& e = ra.back()[0];
    std::printf("sinking cube at 0.3 s (CPU): centre (%.4f, %.4f, %.4f), velocity (%.4f, %.4f, %.4f), omega (%.3f, %.3f, "
                "%.3f); CPU-GPU at most %.2g m, %.2g m/s, %.2g rad/s; steps %llu vs %llu\n",
                e.centre[0], e.centre[1], e.centre[2], e.vel[0], e.vel[1], e.vel[2], e.omega[0], e.omega[1], e.omega[2],
                dc, dv, dw, (unsigned long long)a.steps, (unsigned long long)b.steps);
    EXPECT_LT(e.vel[2], -0.1);  // it sinks
    EXPECT_LT(dc, 1e-4);
    EXPECT_LT(dv, 1e-3);
    EXPECT_LT(dw, 1e-2);
}
