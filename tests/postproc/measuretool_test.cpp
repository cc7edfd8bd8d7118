// measuretool against the real MeasureTool's CSVs, its elevation output, VTK output and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "legacy_vtk_parse.h"
#include "measuretool_tool.h"
#include "point_interpolator.h"
#include "synthetic_data.h"
#include "test_support.h"

using namespace coast;
using namespace coast::post;
namespace fs = std::filesystem;

namespace {

// Lines of a CSV (without their line ends) and whether every line ended with CRLF.
std::vector<std::string> csvLines(const fs::path& p, bool* allCrlf = nullptr) {
    auto b = test::readBytes(p);
    std::string text(b.begin(), b.end());
    std::vector<std::string> out;
    bool crlf = true;
    std::istringstream ss(text);
    std::string l;
    while (std::getline(ss, l)) {
        if (!l.empty() && l.back() == '\r') l.pop_back();
        else crlf = false;
        out.push_back(l);
    }
    if (allCrlf) *allCrlf = crlf;
    return out;
}

std::vector<std::string> cells(const std::string& line) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string x;
    while (std::getline(ss, x, ';')) c.push_back(x);
    return c;
}

std::string dataDir() { return (test::coarseDir() / "data").string(); }

size_t fileCount(const fs::path& d) {
    if (!fs::exists(d)) return 0;
    size_t n = 0;
    for (auto& e : fs::recursive_directory_iterator(d)) n += e.is_regular_file();
    return n;
}

}  // namespace

TEST(MeasureTool, VelocityCsvMatchesTheRealMeasureTool) {
    COAST_REQUIRE_REFERENCE();
    fs::path out = test::scratchDir("measure_ref");
    const std::string points = (test::coarseDir() / "CaseDambreak_PointsVelocity.txt").string();
    ASSERT_EQ(runMeasureTool({"-dirdata", dataDir(), "-points", points, "-vars:-all,+vel.x,+vel.m", "-savecsv",
                              (out / "_PointsVelocity").string(), "-quiet"}),
              0);
    for (const char* var : {"Vel.x", "Vel.m"}) {
        SCOPED_TRACE(var);
        const std::string name = std::string("_PointsVelocity_") + var + ".csv";
        bool crlfOurs = false, crlfRef = false;
        auto ours = csvLines(out / name, &crlfOurs), ref = csvLines(test::coarseDir() / "measuretool" / name, &crlfRef);
        EXPECT_TRUE(crlfRef);
        EXPECT_TRUE(crlfOurs);
        ASSERT_EQ(ours.size(), ref.size());
        ASSERT_EQ(ref.size(), 8u);  // 3 position rows, the header, parts 0..3
        for (size_t i = 0; i < ref.size(); ++i) {
            auto a = cells(ours[i]), b = cells(ref[i]);
            ASSERT_EQ(a.size(), b.size()) << "line " << i + 1;
            for (size_t k = 0; k < b.size(); ++k) {
                if (i < 4 && k < 2) {  // labels: " ", "PosX [m]:", "Part", "Time [s]", …
                    EXPECT_EQ(a[k], b[k]);
                    continue;
                }
                if (i == 3) {
                    EXPECT_EQ(a[k], b[k]);  // column headers Vel.x_0 …
                    continue;
                }
                double x = std::stod(a[k]), y = std::stod(b[k]);
                EXPECT_NEAR(x, y, 1e-4 * std::max(1.0, std::abs(y))) << "line " << i + 1 << " column " << k + 1;
            }
        }
    }
    // The one wet point at part 3 (z = 0.06): the real tool printed 1.87385 (Vel.x) and 1.87714 (Vel.m).
    auto vx = cells(csvLines(out / "_PointsVelocity_Vel.x.csv")[7]), vm = cells(csvLines(out / "_PointsVelocity_Vel.m.csv")[7]);
    EXPECT_NEAR(std::stod(vx[4]), 1.87385, 1e-4 * 1.87385);
    EXPECT_NEAR(std::stod(vm[4]), 1.87714, 1e-4 * 1.87714);
    // Points at z = 0.02 and 0.04 have a kernel sum below 0.5 there: the dummy 0.
    EXPECT_EQ(vx[2], "0");
    EXPECT_EQ(vx[3], "0");
}

TEST(MeasureTool, KernelSumAndVectorOutputs) {
    COAST_REQUIRE_REFERENCE();
    fs::path out = test::scratchDir("measure_vec");
    ASSERT_EQ(runMeasureTool({"-dirdata", dataDir(), "-first:3", "-pointsdef:pt=0.754:0.31:0.06,pt=0.2:0.3:0.1",
                              "-vars:-all,+vel,+kcorr,+rhop,+press", "-savecsv", (out / "m").string(), "-savevtk",
                              (out / "m").string(), "-quiet"}),
              0);
    auto vel = csvLines(out / "m_Vel.csv");
    EXPECT_EQ(vel[3], "Part;Time [s];Vel.x_0;Vel.y_0;Vel.z_0;Vel.x_1;Vel.y_1;Vel.z_1");
    auto row = cells(vel[4]);
    EXPECT_NEAR(std::stod(row[2]), 1.87385, 2e-4);  // same Vel.x as the reference file
    auto kc = cells(csvLines(out / "m_Kcorr.csv")[4]);
    EXPECT_NEAR(std::stod(kc[2]), 0.984, 0.001);  // kernel sum Σ V_j W_j at that point (Wendland)
    auto rho = cells(csvLines(out / "m_Rhop.csv")[4]);
    EXPECT_GT(std::stod(rho[3]), 990);
    EXPECT_LT(std::stod(rho[3]), 1030);
    test::ParsedVtk v = test::parseLegacyVtk(out / "m_0003.vtk");
    ASSERT_EQ(v.points.size(), 6u);
    ASSERT_EQ(v.fields.size(), 4u);
    EXPECT_EQ(v.fields[0].name, "Vel");
    EXPECT_EQ(v.fields[0].components, 3);
    EXPECT_EQ(v.fields[3].name, "Kcorr");
}

TEST(MeasureTool, MovingPointsFollowTheirPart) {
    COAST_REQUIRE_REFERENCE();
    fs::path out = test::scratchDir("measure_moving");
    {
        std::ofstream f(out / "pos.csv");
        f << "# one point per part\n0.1;0.3;0.1\n0.2;0.3;0.1\n5;5;5\n0.754;0.31;0.06\n";
    }
    ASSERT_EQ(runMeasureTool({"-dirdata", dataDir(), "-first:2", "-pointspos", (out / "pos.csv").string(),
                              "-vars:-all,+vel.x", "-savecsv", (out / "m").string(), "-savevtk", (out / "m").string(),
                              "-quiet"}),
              0);
    auto lines = csvLines(out / "m_Vel.x.csv");
    ASSERT_EQ(lines.size(), 4u + 2);
    EXPECT_EQ(lines[0], " ;PosX [m]:;5");                     // part 2's point: far outside, so 0
    EXPECT_EQ(cells(lines[4])[2], "0");
    EXPECT_NEAR(std::stod(cells(lines[5])[2]), 1.87385, 2e-4);  // part 3's point: the reference's wet gauge
    test::ParsedVtk v = test::parseLegacyVtk(out / "m_0003.vtk");
    EXPECT_FLOAT_EQ(v.points[0], 0.754f);
}

TEST(MeasureTool, ElevationOfStillWater) {
    // A still tank: fluid lattice from z = 0 to 0.2 (dp 0.02): surface at 0.21.
    fs::path out = test::scratchDir("measure_elev");
    const double dp = 0.02;
    test::SyntheticParticles p;
    test::addLattice(p, dp, 0, 0.4, 0, 0.4, 0, 0.2);
    test::writeSyntheticPart(out / "data", 0, 0.0, dp, false, p);
    test::writeSyntheticPart(out / "data", 1, 0.5, dp, false, p);
    ASSERT_EQ(runMeasureTool({"-dirdata", (out / "data").string(),
                              "-pointsdef:ptls[x=0.1:0.1:3,y=0.2:0:1,z=0:0.04:10]", "-vars:-all", "-elevation",
                              "-savecsv", (out / "res" / "g").string(), "-quiet"}),
              0);
    auto lines = csvLines(out / "res" / "g_Elevation.csv");
    ASSERT_EQ(lines.size(), 2u + 1 + 2);  // PosX, PosY, header, two parts
    EXPECT_EQ(lines[2], "Part;Time [s];Elevation_0;Elevation_1;Elevation_2");
    for (size_t r = 3; r < 5; ++r) {
        auto c = cells(lines[r]);
        for (size_t k = 2; k < 5; ++k) EXPECT_NEAR(std::stod(c[k]), 0.21, dp / 4) << lines[r];
    }
    EXPECT_EQ(fileCount(out / "res"), 1u);  // -vars:-all: elevation only
}

TEST(MeasureTool, GaugesSeeEveryParticleWithinTheirSupport) {
    // measuretool reads only the particles within one support of its points' bounding box. Each gauge must get
    // what an interpolation over every particle gives: inside, at a corner of that box by the fluid's edge, and
    // just above the free surface (kernel sum below 1).
    fs::path out = test::scratchDir("measure_near");
    const double dp = 0.02;
    test::SyntheticParticles p;
    test::addLattice(p, dp, 0, 0.4, 0, 0.4, 0, 0.2, [](double x, double y, double z) {
        return std::array<float, 3>{float(std::sin(7 * x) + y), float(z * z - x), float(5 * x * y)};
    });
    test::writeSyntheticPart(out / "data", 0, 0.0, dp, false, p);
    const std::vector<std::array<double, 3>> pts{{0.13, 0.21, 0.05}, {0.395, 0.01, 0.19}, {0.2, 0.2, 0.215}};
    ASSERT_EQ(runMeasureTool({"-dirdata", (out / "data").string(),
                              "-pointsdef:pt=0.13:0.21:0.05,pt=0.395:0.01:0.19,pt=0.2:0.2:0.215",
                              "-vars:-all,+vel,+kcorr", "-kcusedummy:0", "-savecsv", (out / "res" / "g").string(),
                              "-quiet"}),
              0);
    PartSnapshot snap;
    readSnapshot((out / "data" / "Part_0000.bi4").string(), snap);
    std::vector<uint32_t> all(snap.size());
    for (uint32_t i = 0; i < all.size(); ++i) all[i] = i;
    std::vector<float> mass(snap.size(), static_cast<float>(snap.info.massFluid));
    InterpolationSettings set;
    set.useDummy = false;
    set.pressure = false;
    PointInterpolator every(SphKernel(KernelKind::Wendland, snap.info.h, false), set);
    every.setParticles(snap, all, mass);  // no reach: every particle binned
    auto vel = cells(csvLines(out / "res" / "g_Vel.csv")[4]);
    auto kc = cells(csvLines(out / "res" / "g_Kcorr.csv")[4]);
    ASSERT_EQ(vel.size(), 2u + 9);
    ASSERT_EQ(kc.size(), 2u + 3);
    for (size_t i = 0; i < pts.size(); ++i) {
        const PointValues v = every.values(pts[i]);
        SCOPED_TRACE("point " + std::to_string(i));
        EXPECT_GT(v.kernelSum, 0.1);
        EXPECT_NEAR(std::stod(kc[2 + i]), v.kernelSum, 1e-5 * v.kernelSum);
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(std::stod(vel[2 + 3 * i + k]), v.vel[k], 1e-5 * (std::fabs(v.vel[k]) + 1e-3));
    }
    EXPECT_LT(every.values(pts[2]).kernelSum, 0.9);  // the point above the surface sees a partial kernel
}

TEST(MeasureToolBadInput, ErrorsAreClearAndLeaveNoOutput) {
    fs::path out = test::scratchDir("measure_bad");
    test::SyntheticParticles p;
    test::addLattice(p, 0.1, 0, 0.3, 0, 0.3, 0, 0.3);
    test::writeSyntheticPart(out / "gap", 0, 0.0, 0.1, false, p);
    test::writeSyntheticPart(out / "gap", 2, 0.2, 0.1, false, p);
    fs::create_directories(out / "empty");
    {
        std::ofstream f(out / "bad_points.txt");
        f << "POINTS\n0.1 0.1 0.1\n0.2 0.2 oops\n";
    }
    const std::string res = (out / "res" / "m").string(), gap = (out / "gap").string();
    const std::string good = "-pointsdef:pt=0.1:0.1:0.1";
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const Case cases[] = {
        {{"-dirdata", (out / "empty").string(), good, "-savecsv", res}, "no Part_NNNN.bi4"},
        {{"-dirdata", gap, "-first:0", "-last:2", good, "-savecsv", res}, "Part_0001.bi4"},
        {{"-dirdata", gap, "-last:0", "-points", (out / "bad_points.txt").string(), "-savecsv", res}, "bad_points.txt:3"},
        {{"-dirdata", gap, "-last:0", good, "-vars:+vel,+speed", "-savecsv", res}, "speed"},
        {{"-dirdata", gap, "-last:0", "-savecsv", res}, "-points"},
        {{"-dirdata", gap, "-last:0", good}, "nothing to do"},
        {{"-dirdata", gap, "-last:0", good, "-kclimit:abc", "-savecsv", res}, "-kclimit"},
        {{"-dirdata", gap, "-last:0", good, "-points", (out / "bad_points.txt").string(), "-savecsv", res}, "exactly one"},
    };
    for (const auto& c : cases) {
        testing::internal::CaptureStderr();
        int rc = runMeasureTool(c.args);
        std::string err = testing::internal::GetCapturedStderr();
        EXPECT_NE(rc, 0) << c.message;
        EXPECT_NE(err.find(c.message), std::string::npos) << err;
    }
    EXPECT_EQ(fileCount(out / "res"), 0u);
    EXPECT_EQ(runMeasureTool({"-h"}), 0);
}
