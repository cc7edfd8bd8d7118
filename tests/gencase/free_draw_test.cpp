// <setfrdrawmode auto="true">: a 2-D cylinder drawn as rings of free particles, with the clearances measured on
// GenCase (mdbc_05 and flexstruc_02 of the corpus check the bits; these check the rules on cases of our own).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <set>

#include "gencase_test_support.h"
#include "test_support.h"

namespace fs = std::filesystem;
using namespace coast::gencase::test;
using coast::ParticleType;

namespace {

const char* kMin = R"(x="-1" y="0" z="-1")";
const char* kMax = R"(x="1" y="0" z="1")";
constexpr double kDp = 0.1, kR = 0.35;

// Water over the whole 2-D domain, then the free disc of radius 0.35 about the origin (mkbound 0), then `after`.
std::string commands(const std::string& after = "", const std::string& drawMode = "full") {
    return R"(<setdrawmode mode="full" /><setmkfluid mk="0" />
        <drawbox><boxfill>solid</boxfill><point x="-1" y="-1" z="-1" /><size x="2" y="2" z="2" /></drawbox>
        <setdrawmode mode=")" + drawMode + R"(" /><setmkbound mk="0" /><setfrdrawmode auto="#1==1" />
        <drawcylinder radius="0.35"><point x="0" y="-1" z="0" /><point x="0" y="1" z="0" /></drawcylinder>
        <setfrdrawmode auto="false" />)" + after;
}

// The rings written out from their definition: nr = ceil(R/dp) rings of radius k·R/nr, ring k with
// ceil(2πr/dp) particles from straight above the centre, turning towards −x.
std::vector<std::array<double, 2>> expectedDisc() {
    std::vector<std::array<double, 2>> out{{0, 0}};
    const int rings = static_cast<int>(std::ceil(kR / kDp));
    for (int k = 1; k <= rings; ++k) {
        const double r = kR / rings * k;
        const int n = static_cast<int>(std::ceil(2 * std::numbers::pi * r / kDp));
        for (int j = 0; j < n; ++j) {
            const double a = std::numbers::pi / 2 + 2 * std::numbers::pi * j / n;
            out.push_back({r * std::cos(a), r * std::sin(a)});
        }
    }
    return out;
}

std::vector<std::array<double, 2>> boundPoints(const Output& o) {
    std::vector<std::array<double, 2>> out;
    const auto& b = o.xml.particles().blocks;
    for (size_t i = 0; i < o.size(); ++i)
        if (b.findById(uint32_t(i))->type != ParticleType::Fluid) out.push_back({o.pos[3 * i], o.pos[3 * i + 2]});
    return out;
}

bool near(const std::array<double, 2>& a, const std::array<double, 2>& b) {
    return std::hypot(a[0] - b[0], a[1] - b[1]) < 1e-12;
}

TEST(FreeDraw, DiscIsRingsAndClearsTheLatticeOutToAQuarterDpOfItsEdge) {
    Output o = generate("free_disc", commands(), "", "0.1", kMin, kMax);
    const auto disc = expectedDisc();
    ASSERT_EQ(disc.size(), 1u + 6 + 11 + 17 + 22);  // ceil of 2π·0.0875k/0.1 for k = 1..4
    const auto got = boundPoints(o);
    ASSERT_EQ(got.size(), disc.size());
    for (const auto& e : disc)
        EXPECT_EQ(std::count_if(got.begin(), got.end(), [&](const auto& g) { return near(g, e); }), 1)
            << "(" << e[0] << ", " << e[1] << ")";
    for (size_t i = 1; i < got.size(); ++i) EXPECT_LE(got[i - 1][0], got[i][0]) << "ids follow x, at " << i;
    // Water: every lattice point of the water alone at least R + 0.75 dp from the centre, and none nearer.
    Output water = generate("free_disc_water", commands().substr(0, commands().find("<setdrawmode mode=\"full\" /><setmkbound")),
                            "", "0.1", kMin, kMax);
    size_t expectedFluid = 0;
    for (size_t i = 0; i < water.size(); ++i)
        expectedFluid += std::hypot(water.pos[3 * i], water.pos[3 * i + 2]) >= kR + 0.75 * kDp;
    ASSERT_LT(expectedFluid, water.size());
    EXPECT_EQ(o.size() - got.size(), expectedFluid);
    for (size_t i = 0; i < o.size(); ++i)
        if (o.xml.particles().blocks.findById(uint32_t(i))->type == ParticleType::Fluid)
            EXPECT_GE(std::hypot(o.pos[3 * i], o.pos[3 * i + 2]), kR + 0.75 * kDp - 1e-12) << i;
}

TEST(FreeDraw, ALaterShapeDropsTheFreeParticlesWithinThreeQuartersDpOfItsPoints) {
    // A plate x in [0, 1], z in [-0.1, 0.1] drawn after the disc (mkbound 1) keeps all its lattice points.
    const std::string plateXml = R"(<setmkbound mk="1" />
        <drawbox><boxfill>solid</boxfill><point x="0" y="-1" z="-0.1" /><size x="1" y="2" z="0.2" /></drawbox>)";
    Output o = generate("free_plate", commands(plateXml), "", "0.1", kMin, kMax);
    const auto plate = boundPoints(generate("free_plate_alone", "<setdrawmode mode=\"full\" />" + plateXml, "", "0.1", kMin, kMax));
    ASSERT_GE(plate.size(), 30u);
    std::vector<std::array<double, 2>> kept;
    for (const auto& e : expectedDisc()) {
        bool close = false;
        for (const auto& p : plate) close = close || std::hypot(e[0] - p[0], e[1] - p[1]) < 0.75 * kDp;
        if (!close) kept.push_back(e);
    }
    ASSERT_LT(kept.size(), expectedDisc().size());
    const auto got = boundPoints(o);
    ASSERT_EQ(got.size(), kept.size() + plate.size());
    for (const auto& p : plate)
        EXPECT_EQ(std::count_if(got.begin(), got.end(), [&](const auto& g) { return near(g, p); }), 1);
    for (const auto& e : kept)
        EXPECT_EQ(std::count_if(got.begin(), got.end(), [&](const auto& g) { return near(g, e); }), 1);
}

// A 2-D valley (-0.8, 0.8) → (0, 0) → (0.8, 0.8) with layers 0, −1, −2 drawn free (outwards), water filled in it.
const char* kValley = R"(<setdrawmode mode="full" /><setmkbound mk="0" /><setfrdrawmode auto="true" />
    <drawextrude closed="false"><extrude x="0" y="2" z="0" />
        <point x="-0.8" y="-1" z="0.8" /><point x="0" y="-1" z="0" /><point x="0.8" y="-1" z="0.8" />
        <layers vdp="0,-1,-2" /></drawextrude>
    <setfrdrawmode auto="false" />)";

double valleyZ(double x) { return std::fabs(x); }
// Distance to the line of the valley's side the point is on (x < 0 the left side; a layer's corner, at x = 0, lies
// k dp from both).
double distanceToValley(double x, double z) {
    return std::fabs((x < 0 ? 1.0 : -1.0) * x + z) / std::sqrt(2.0);
}

TEST(FreeDraw, LayersOfALineAreItsOffsetsWithTheLineStepCount) {
    Output o = generate("free_valley", std::string(kValley) + R"(<setmkfluid mk="0" />
        <fillbox x="0" y="0" z="0.3"><modefill>void</modefill><point x="-1" y="-1" z="-1" /><size x="2" y="2" z="1.5" /></fillbox>)",
                        "", "0.1", kMin, kMax);
    const auto bed = boundPoints(o);
    // Per layer: each side ceil(1.1314/0.1) = 12 steps, the corner once: 25 particles.
    ASSERT_EQ(bed.size(), 3u * 25);
    int perLayer[3] = {0, 0, 0};
    for (const auto& p : bed) {
        const double d = distanceToValley(p[0], p[1]) / kDp;
        const int k = static_cast<int>(std::lround(d));
        ASSERT_LE(k, 2);
        EXPECT_NEAR(d, k, 1e-9) << p[0] << ", " << p[1];
        EXPECT_LE(p[1], valleyZ(p[0]) + 1e-9) << p[0] << ", " << p[1];                // on or below the line
        perLayer[k]++;
    }
    EXPECT_EQ(perLayer[0], 25);
    EXPECT_EQ(perLayer[1], 25);
    EXPECT_EQ(perLayer[2], 25);
    // Water: in the valley only (the fill stopped at the free particles), never within 0.75 dp of one.
    size_t fluid = 0;
    for (size_t i = 0; i < o.size(); ++i) {
        if (o.xml.particles().blocks.findById(uint32_t(i))->type != ParticleType::Fluid) continue;
        ++fluid;
        const double x = o.pos[3 * i], z = o.pos[3 * i + 2];
        EXPECT_GT(z, valleyZ(x)) << x << ", " << z;
        for (const auto& p : bed) EXPECT_GE(std::hypot(x - p[0], z - p[1]), 0.75 * kDp - 1e-12) << x << ", " << z;
    }
    // ... and everywhere in it below z = 0.4 that is clear of the bed (the fill went round no gap).
    size_t clearBelow04 = 0, fluidBelow04 = 0;
    for (int i = 0; i <= 20; ++i)
        for (int k = 0; k <= 14; ++k) {
            const double x = -1 + i * kDp, z = -1 + k * kDp;
            bool clear = z > valleyZ(x) + 1e-9;
            for (const auto& p : bed) clear = clear && std::hypot(x - p[0], z - p[1]) >= 0.75 * kDp;
            clearBelow04 += clear;
        }
    for (size_t i = 0; i < o.size(); ++i)
        fluidBelow04 += o.xml.particles().blocks.findById(uint32_t(i))->type == ParticleType::Fluid && o.pos[3 * i + 2] < 0.4 + 1e-9;
    EXPECT_GT(clearBelow04, 3u);
    EXPECT_EQ(fluidBelow04, clearBelow04);
    EXPECT_GE(fluid, fluidBelow04);
}

RunResult runDef(const std::string& name, const std::string& xml) {
    const fs::path dir = coast::test::scratchDir("gencase_free_bad_" + name);
    return runGenCase({writeDef(dir, name + "_Def.xml", xml).string(), (dir / "out" / name).string()});
}

TEST(FreeDraw, WhatGencaseCannotDrawFreeIsRefusedWithItsLine) {
    // A box drawn free (GenCase's chrono_13 does it in 3-D): refused, not drawn on the lattice.
    auto box = runDef("free_box", defXml(R"(<setmkbound mk="0" /><setfrdrawmode auto="true" />
        <drawbox><boxfill>solid</boxfill><point x="0" y="0" z="0" /><size x="0.5" y="0" z="0.5" /></drawbox>)", "", "0.1",
                                        kMin, kMax));
    EXPECT_NE(box.rc, 0);
    EXPECT_NE(box.err.find("free_box_Def.xml:"), std::string::npos) << box.err;
    EXPECT_NE(box.err.find("<drawbox> under <setfrdrawmode"), std::string::npos) << box.err;
    EXPECT_NE(box.err.find("drawcylinder (a 2-D disc) and drawextrude (a 2-D line) only"), std::string::npos) << box.err;
    // A 3-D cylinder.
    auto threeD = runDef("free_3d", defXml(R"(<setmkbound mk="0" /><setfrdrawmode auto="true" />
        <drawcylinder radius="0.3"><point x="0.5" y="0" z="0.5" /><point x="0.5" y="1" z="0.5" /></drawcylinder>)"));
    EXPECT_NE(threeD.rc, 0);
    EXPECT_NE(threeD.err.find("only in a 2-D case with the axis along y"), std::string::npos) << threeD.err;
    // The face of a disc, and fluid.
    auto face = runDef("free_face", defXml(commands("", "face"), "", "0.1", kMin, kMax));
    EXPECT_NE(face.rc, 0);
    EXPECT_NE(face.err.find("only as a whole disc"), std::string::npos) << face.err;
    auto fluid = runDef("free_fluid", defXml(R"(<setmkfluid mk="0" /><setfrdrawmode auto="1" />
        <drawcylinder radius="0.3"><point x="0" y="-1" z="0" /><point x="0" y="1" z="0" /></drawcylinder>)", "", "0.1", kMin, kMax));
    EXPECT_NE(fluid.rc, 0);
    EXPECT_NE(fluid.err.find("free drawing (setfrdrawmode) of fluid"), std::string::npos) << fluid.err;
    auto word = runDef("free_word", defXml(R"(<setfrdrawmode auto="maybe" />)", "", "0.1", kMin, kMax));
    EXPECT_NE(word.rc, 0);
    EXPECT_NE(word.err.find("expected true or false, got 'maybe'"), std::string::npos) << word.err;
    auto attr = runDef("free_attr", defXml(R"(<setfrdrawmode auto="true" mode="x" />)", "", "0.1", kMin, kMax));
    EXPECT_NE(attr.rc, 0);
    // Layers of a line drawn on the lattice, and a closed line drawn free.
    auto latticeLayers = runDef("free_latlayers", defXml(R"(<setmkbound mk="0" />
        <drawextrude closed="false"><extrude x="0" y="2" z="0" /><point x="-0.5" y="-1" z="0" /><point x="0.5" y="-1" z="0" />
        <layers vdp="0,-1" /></drawextrude>)", "", "0.1", kMin, kMax));
    EXPECT_NE(latticeLayers.rc, 0);
    EXPECT_NE(latticeLayers.err.find("supported by gencase only for shapes"), std::string::npos) << latticeLayers.err;
    auto closed = runDef("free_closed", defXml(R"(<setmkbound mk="0" /><setfrdrawmode auto="true" />
        <drawextrude closed="true"><extrude x="0" y="2" z="0" /><point x="-0.5" y="-1" z="0" /><point x="0.5" y="-1" z="0" />
        <point x="0" y="-1" z="0.5" /></drawextrude>)", "", "0.1", kMin, kMax));
    EXPECT_NE(closed.rc, 0);
    EXPECT_NE(closed.err.find("only open"), std::string::npos) << closed.err;
    // Free particles and lattice points in one mk: GenCase's order of the two is not known.
    auto mixed = runDef("free_mixed", defXml(commands(R"(<setmkbound mk="0" />
        <drawbox><boxfill>solid</boxfill><point x="0.8" y="-1" z="0.8" /><size x="0.1" y="2" z="0.1" /></drawbox>)"), "", "0.1",
                                            kMin, kMax));
    EXPECT_NE(mixed.rc, 0);
    EXPECT_NE(mixed.err.find("has free particles (setfrdrawmode) and lattice points"), std::string::npos) << mixed.err;
    EXPECT_NE(mixed.err.find("free_mixed_Def.xml:"), std::string::npos) << mixed.err;
}

}  // namespace
