// The mDBC ghost-node fit (physics/mdbc.h) on lattices whose density is known: a linear field is extrapolated
// to the wall particle exactly (first-order consistency), a ghost node with too few neighbours falls back to the
// Shepard mean, the floor at rho0 holds, and the limiter keeps thin-water fits within the water's densities.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "physics/kernel_wendland.h"
#include "physics/mdbc.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "coast/error.h"
#include "coast/particle_files.h"
#include "solver/case_loader.h"
#include "test_support.h"

using namespace coast;
using namespace coast::sph;

namespace {

// Fluid on the lattice (i dp, j dp, k dp) with z >= zMin, density rho(x) given; sums around ghost node g.
template <class Rho>
MdbcSums sumsAround(Vec3d g, double dp, bool twoD, double zMin, Rho rho, int* count = nullptr) {
    const double h = (twoD ? std::sqrt(2.0) : std::sqrt(3.0)) * dp;
    const auto k = WendlandKernel::make(h, twoD);
    const float mass = float(1000 * std::pow(dp, twoD ? 2 : 3));
    MdbcSums s;
    int n = 0;
    const int reach = int(std::ceil(2 * h / dp)) + 2;
    for (int i = -reach; i <= reach; ++i)
        for (int j = twoD ? 0 : -reach; j <= (twoD ? 0 : reach); ++j)
            for (int l = -reach; l <= reach; ++l) {
                const Vec3d x{std::round(g.x / dp) * dp + i * dp, twoD ? 0.0 : std::round(g.y / dp) * dp + j * dp,
                              std::round(g.z / dp) * dp + l * dp};
                if (x.z < zMin - 1e-12) continue;
                const Vec3f dx{float(x.x - g.x), float(x.y - g.y), float(x.z - g.z)};
                const float r = std::sqrt(norm2(dx));
                if (r >= 2 * h) continue;
                // Mass m = rho_f V_f with the lattice volume, as a fluid particle at rest carries.
                const float rf = float(rho(x));
                s.add(dx, k.w(r), k.fac(r), rf * mass / 1000.f, rf);
                ++n;
            }
    if (count) *count = n;
    return s;
}

}  // namespace

TEST(Mdbc, LinearDensityIsExtrapolatedToTheWallParticleExactly) {
    // A hydrostatic-like field rho = 1000 + 40 (0.5 - z) / m above a bed whose surface is at z = dp/2: the wall
    // particle at z = -dp (normal +1.5 dp to the surface) has its ghost node at z = 2 dp inside the fluid.
    for (bool twoD : {true, false}) {
        const double dp = 0.01;
        auto rho = [](const Vec3d& x) { return 1000 + 40 * (0.5 - x.z); };
        const Vec3d rb{0.1, twoD ? 0.0 : 0.1, -dp};
        const Vec3f n{0.f, 0.f, float(1.5 * dp)};
        const Vec3d g = mdbcGhostNode(rb, n);
        EXPECT_NEAR(g.z, 2 * dp, 1e-9);
        const MdbcSums s = sumsAround(g, dp, twoD, dp, rho);
        MdbcFit fit;
        const float got = mdbcBoundaryDensity(s, n, twoD, 1e-3f, -1.f, 0.f, -1.f, &fit);
        EXPECT_EQ(fit, MdbcFit::FirstOrder);
        // First order reproduces a linear field to float round-off, though the support is cut by the bed.
        EXPECT_NEAR(got, rho(rb), 2e-3) << (twoD ? "2-D" : "3-D");
        // The Shepard mean alone reads the ghost node's neighbourhood, biased by the cut support: far off.
        EXPECT_GT(std::fabs(s.rhs[0] / s.m[0][0] - rho(rb)), 0.02);
    }
}

TEST(Mdbc, TiltedWallAndGradientAlongIt) {
    // A wall normal along x and a density that varies along x and z: the fit takes the whole gradient.
    const double dp = 0.02;
    auto rho = [](const Vec3d& x) { return 1010 + 25 * x.x - 60 * x.z; };
    const Vec3d rb{-dp / 2, 0, 0.2};
    const Vec3f n{float(dp), 0.f, 0.f};  // surface at x = dp/2; fluid from x = dp
    const Vec3d g = mdbcGhostNode(rb, n);
    int count = 0;
    MdbcSums s;
    {
        // Fluid only where x >= dp (a wall at x = dp/2).
        const double h = std::sqrt(2.0) * dp;
        const auto k = WendlandKernel::make(h, true);
        for (int i = 1; i < 12; ++i)
            for (int l = -12; l <= 12; ++l) {
                const Vec3d x{i * dp, 0, 0.2 + l * dp};
                const Vec3f dx{float(x.x - g.x), 0.f, float(x.z - g.z)};
                const float r = std::sqrt(norm2(dx));
                if (r >= 2 * h) continue;
                const float rf = float(rho(x));
                s.add(dx, k.w(r), k.fac(r), float(rf * dp * dp), rf);
                ++count;
            }
    }
    EXPECT_GT(count, 10);
    MdbcFit fit;
    EXPECT_NEAR(mdbcBoundaryDensity(s, n, true, 1e-3f, -1.f, 0.f, -1.f, &fit), rho(rb), 2e-3);
    EXPECT_EQ(fit, MdbcFit::FirstOrder);
}

TEST(Mdbc, FewNeighboursFallBackToShepardAndTheFloorHolds) {
    const double dp = 0.01;
    const Vec3f n{0.f, 0.f, float(dp / 2)};
    // One fluid particle in reach: the first-order system is singular, so the Shepard mean (its density) is used.
    {
        const double h = std::sqrt(2.0) * dp;
        const auto k = WendlandKernel::make(h, true);
        MdbcSums s;
        const Vec3f dx{0.3f * float(dp), 0.f, 0.5f * float(dp)};
        const float r = std::sqrt(norm2(dx));
        s.add(dx, k.w(r), k.fac(r), float(1020 * dp * dp), 1020.f);
        MdbcFit fit;
        EXPECT_NEAR(mdbcBoundaryDensity(s, n, true, 1e-3f, -1.f, 1000.f, -1.f, &fit), 1020.f, 1e-3);
        EXPECT_EQ(fit, MdbcFit::Shepard);
        // Below rho0 the floor holds (a wall never pulls fluid in).
        MdbcSums t;
        t.add(dx, k.w(r), k.fac(r), float(990 * dp * dp), 990.f);
        EXPECT_EQ(mdbcBoundaryDensity(t, n, true, 1e-3f, -1.f, 1000.f, -1.f), 1000.f);
    }
    // No fluid at all: the particle keeps what it had.
    MdbcFit fit;
    EXPECT_EQ(mdbcBoundaryDensity(MdbcSums{}, n, true, 1e-3f, -1.f, 1000.f, 1003.5f, &fit), 1003.5f);
    EXPECT_EQ(fit, MdbcFit::None);
}

// The limiter (slack >= 0): still water's hydrostatic field is extrapolated as without it, while in thin water,
// where the fit's gradient comes from the two rows of a sheet, the wall density stays within the sheet's range.
TEST(Mdbc, LimiterLeavesHydrostaticsAloneAndTamesThinWater) {
    const double dp = 0.02, c0 = 48.0, g = 9.81;
    const float slack = float(2 * 1000 * g / (c0 * c0));
    // Hydrostatic density under 0.5 m of water, wall particle 3 dp below its ghost node.
    {
        auto rho = [&](const Vec3d& x) { return 1000 + 1000 * g * (0.5 - x.z) / (c0 * c0); };
        const Vec3d rb{0.1, 0, -dp};
        const Vec3f n{0.f, 0.f, float(1.5 * dp)};
        const MdbcSums s = sumsAround(mdbcGhostNode(rb, n), dp, true, dp, rho);
        const float free = mdbcBoundaryDensity(s, n, true, 1e-3f, -1.f, 0.f, -1.f);
        const float limited = mdbcBoundaryDensity(s, n, true, 1e-3f, slack, 0.f, -1.f);
        EXPECT_NEAR(free, rho(rb), 2e-3);
        EXPECT_EQ(limited, free);
    }
    // A sheet two rows thick (z = dp, 2 dp) with 3 kg/m^3 between its rows, over a wall particle 2.5 dp inside
    // the wall: its ghost node, 5 dp above it, sees only the sheet's upper edge.
    {
        auto rho = [&](const Vec3d& x) { return x.z < 1.5 * dp ? 1003.0 : 1000.0; };
        const Vec3d rb{0.1, 0, -2 * dp};
        const Vec3f n{0.f, 0.f, float(2.5 * dp)};
        MdbcSums s;
        {
            const double h = std::sqrt(2.0) * dp;
            const auto k = WendlandKernel::make(h, true);
            const Vec3d gn = mdbcGhostNode(rb, n);
            for (int i = -8; i <= 8; ++i)
                for (int l = 1; l <= 2; ++l) {
                    const Vec3d x{0.1 + i * dp, 0, l * dp};
                    const Vec3f dx{float(x.x - gn.x), 0.f, float(x.z - gn.z)};
                    const float r = std::sqrt(norm2(dx));
                    if (r >= 2 * h) continue;
                    const float rf = float(rho(x));
                    s.add(dx, k.w(r), k.fac(r), float(rf * dp * dp), rf);
                }
        }
        MdbcFit fit;
        const float free = mdbcBoundaryDensity(s, n, true, 1e-3f, -1.f, 0.f, -1.f, &fit);
        const float limited = mdbcBoundaryDensity(s, n, true, 1e-3f, slack, 0.f, -1.f);
        const float reach = 2 * slack * float(2.5 * dp);
        std::printf("thin sheet: first order %.3f, limited %.3f (sheet 1000-1003, margin %.3f)\n", free, limited, reach);
        EXPECT_EQ(fit, MdbcFit::FirstOrder);
        EXPECT_GT(free, 1003.0f + reach);  // unlimited, the gradient carried 5 dp overshoots the sheet
        EXPECT_LE(limited, 1003.0f + reach + 1e-3f);
        EXPECT_GE(limited, 1000.0f - reach - 1e-3f);
    }
}

namespace {

// DualSPHysics's mdbc_06 wave tank as the real GenCase wrote it, its Case.xml edited (`from` -> `to`); loaded.
LoadedCase loadWaveTank(const std::string& from, const std::string& to) {
    const std::string name = "mdbc_06_CaseWaveTank";
    const auto src = test::referenceDir() / "gencase_examples" / name;
    const std::string dir = test::scratchDir("mdbc_initialize").string();
    std::ifstream f(src / (name + ".xml"));
    std::stringstream ss;
    ss << f.rdbuf();
    std::string text = ss.str();
    for (size_t at = from.empty() ? std::string::npos : text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    std::ofstream(dir + "/Case.xml") << text;
    EXPECT_EQ(std::system(("xz -dc '" + (src / (name + ".bi4.xz")).string() + "' > '" + dir + "/Case.bi4'").c_str()), 0);
    return loadCase(dir + "/Case");
}

}  // namespace

// mdbc_06's piston (mkbound 10, ids 1659-1790) has no normals in Case.bi4: its <initialize><boundnormal_plane>
// (normal +x, point auto, maxdisth 0) gives them, the vector to the plane dp/2 in front of its front row (dp 0.03),
// where GenCase puts a wall's surface (its bed's top row has (0, 0, dp/2)). The fixed walls keep GenCase's normals.
TEST(MdbcInitialize, PlaneNormalsOfThePiston) {
    COAST_REQUIRE_REFERENCE();
    const LoadedCase lc = loadWaveTank("", "");
    const ParticleState& s = lc.state;
    double xmax = -1e9;
    for (size_t i = 0; i < s.nBound; ++i)
        if (s.idp[i] >= 1659) xmax = std::max(xmax, s.pos[i].x);
    int piston = 0;
    for (size_t i = 0; i < s.nBound; ++i) {
        const Vec3f n = s.normalById[s.idp[i]];
        if (s.idp[i] >= 1659) {
            ++piston;
            EXPECT_NEAR(n.x, xmax + 0.015 - s.pos[i].x, 1e-6) << s.idp[i];
            EXPECT_EQ(n.y, 0.f);
            EXPECT_EQ(n.z, 0.f);
            EXPECT_GT(n.x, 0.014f);
        }
    }
    EXPECT_EQ(piston, 132);
    EXPECT_NEAR(s.normalById[20].z, 0.015f, 1e-7);  // a bed particle of the top row, as GenCase wrote it
}

TEST(MdbcInitialize, OtherDefinitionsAreRefusedWithTheirLine) {
    COAST_REQUIRE_REFERENCE();
    try {
        loadWaveTank("boundnormal_plane", "boundnormal_sphere");
        FAIL() << "accepted";
    } catch (const FormatError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("<boundnormal_sphere>"), std::string::npos) << m;
        EXPECT_NE(m.find("not supported by sphcore yet"), std::string::npos) << m;
    }
}

// DualSPHysics's mdbc_07 (waves past a cylinder; 354,536 particles, dp 0.02): its <initialize><boundnormal_cylinder>
// gives the cylinder (mkbound 5, ids 147122-149907, radius 0.1 m about the vertical line x = 2.21, y = 0; its
// particles inside) the radial vector from each particle to the surface. GenCase's own normals for those particles
// (from the case's geometry file, in Case.bi4) are not radial (their x components are never positive), which is
// why the example sets them in the solver; every other particle keeps GenCase's.
TEST(MdbcInitialize, CylinderNormalsPointRadiallyToTheSurface) {
    COAST_REQUIRE_REFERENCE();
    const std::string name = "mdbc_07_CaseWavesFrCylinder";
    const auto src = test::referenceDir() / "gencase_examples" / name;
    const std::string dir = test::scratchDir("mdbc_cylinder").string();
    std::filesystem::copy_file(src / (name + ".xml"), dir + "/Case.xml");
    ASSERT_EQ(std::system(("xz -dc '" + (src / (name + ".bi4.xz")).string() + "' > '" + dir + "/Case.bi4'").c_str()), 0);
    const LoadedCase lc = loadCase(dir + "/Case");
    PartDataFile f = PartDataFile::open(dir + "/Case.bi4");
    std::vector<float> genCase;
    ASSERT_TRUE(f.readBoundNor(genCase));
    const ParticleState& s = lc.state;
    int n = 0, kept = 0;
    for (size_t i = 0; i < s.nBound; ++i) {
        const uint32_t id = s.idp[i];
        const Vec3f ours = s.normalById[id];
        if (id >= 147122 && id < 149908) {
            const double dx = s.pos[i].x - 2.21, dy = s.pos[i].y, r = std::hypot(dx, dy);
            ASSERT_LT(r, 0.1) << id;  // inside, as the case says
            ++n;
            if (r < 1e-9) {  // on the axis: no direction, no normal
                EXPECT_EQ(norm2(ours), 0.f) << id;
                continue;
            }
            EXPECT_NEAR(ours.x, (0.1 - r) * dx / r, 1e-6) << id;
            EXPECT_NEAR(ours.y, (0.1 - r) * dy / r, 1e-6) << id;
            EXPECT_NEAR(ours.z, 0, 1e-9) << id;
        } else if (id < 147122) {  // the tank (mkbound 0): GenCase's normals stay
            kept += ours.x == genCase[3 * id] && ours.y == genCase[3 * id + 1] && ours.z == genCase[3 * id + 2];
        }
    }
    EXPECT_EQ(n, 2786);
    EXPECT_EQ(kept, 147122);
    // Told the particles lie outside, or given a cylinder of no axis, the case is refused with the line.
    for (const auto& [from, to, what] : {std::tuple{std::string("<inside v=\"true\""), std::string("<inside v=\"false\""),
                                                    std::string("is inside the cylinder (its <inside> says false)")},
                                         std::tuple{std::string("<center2 x=\"2.21\" y=\"0\" z=\"0.70\""),
                                                    std::string("<center2 x=\"2.21\" y=\"0\" z=\"-0.1\""),
                                                    std::string("center1 and center2 must differ")}}) {
        std::ofstream(dir + "/Case.xml") << test::replacedOnce(test::referenceCaseXml(name), from, to);
        try {
            loadCase(dir + "/Case");
            ADD_FAILURE() << "accepted: " << to;
        } catch (const FormatError& e) {
            EXPECT_NE(std::string(e.what()).find("<boundnormal_cylinder>"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        }
    }
}
