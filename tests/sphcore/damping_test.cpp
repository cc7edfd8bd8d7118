// Passive absorption zones: the reduction against its formula, and <special><damping> read from the real GenCase's
// Case.xml of DualSPHysics's own examples.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "coast/case_xml.h"
#include "coast/error.h"
#include "physics/damping_zone.h"
#include "solver/damping_zones.h"
#include "test_support.h"

using namespace coast;
using namespace coast::sph;

namespace {

DampingZone zoneX(double x0, double x1, double over, double beta) {
    DampingZone z;
    z.origin = {x0, 0, 0};
    z.direction = {1, 0, 0};
    z.length = x1 - x0;
    z.overLimit = over;
    z.reduMax = beta;
    return z;
}

std::string readError(const std::string& text) {
    try {
        readDampingZones(CaseXml::parse(text, "Case.xml"));
    } catch (const FormatError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

// A zone from x = 1 to 2 m held at full reduction 0.5 m further: f² is 0 before it, (x - 1)² inside, 1 in the
// overlimit, 0 past it; one step of 0.01 s with β = 10 keeps 1 - 0.1 f² of each component.
TEST(DampingZone, QuadraticRampThenFullThenNothing) {
    const DampingZone z = zoneX(1, 2, 0.5, 10);
    EXPECT_DOUBLE_EQ(dampingRamp(z, {0.5, 0, 0.3}), 0);
    EXPECT_DOUBLE_EQ(dampingRamp(z, {1.0, 0, 0.3}), 0);
    EXPECT_NEAR(dampingRamp(z, {1.5, 0, 0.3}), 0.25, 1e-15);
    EXPECT_NEAR(dampingRamp(z, {1.9, 0, 0.3}), 0.81, 1e-15);
    EXPECT_DOUBLE_EQ(dampingRamp(z, {2.2, 7, -3}), 1);  // a slab: y and z do not matter
    EXPECT_DOUBLE_EQ(dampingRamp(z, {2.5, 0, 0.3}), 1);
    EXPECT_DOUBLE_EQ(dampingRamp(z, {2.51, 0, 0.3}), 0);
    Vec3f v{1, -2, 0.5f};
    dampVelocity(z, {1.5, 0, 0}, v, 0.01);
    EXPECT_NEAR(v.x, 0.975, 1e-6);
    EXPECT_NEAR(v.y, -1.95, 1e-6);
    EXPECT_NEAR(v.z, 0.4875, 1e-6);
    Vec3f w{1, 1, 1};
    dampVelocity(z, {3.0, 0, 0}, w, 0.01);
    EXPECT_EQ(w.x, 1.f);
}

// Per-component factors, an oblique zone, and a step so long that the factor would turn negative.
TEST(DampingZone, FactorsObliqueZonesAndLongSteps) {
    DampingZone z = zoneX(0, 1, 0, 10);
    z.factor = {1, 0, 0.5};
    Vec3f v{1, 1, 1};
    dampVelocity(z, {1, 0, 0}, v, 0.01);  // f = 1 at limitmax itself
    EXPECT_NEAR(v.x, 0.9, 1e-6);
    EXPECT_EQ(v.y, 1.f);
    EXPECT_NEAR(v.z, 0.95, 1e-6);
    Vec3f u{2, 0, 0};
    dampVelocity(zoneX(0, 1, 0, 10), {1, 0, 0}, u, 0.5);  // 1 - 5: held at zero, not reversed
    EXPECT_EQ(u.x, 0.f);
    // From (0,0,0) towards (3,0,4): 5 m long; the point (3,0,4)/2 + a sideways offset is half way.
    DampingZone o;
    o.direction = {0.6, 0, 0.8};
    o.length = 5;
    EXPECT_NEAR(dampingRamp(o, {1.5 - 0.8, 0, 2 + 0.6}), 0.25, 1e-12);
}

// main_09_CasePistonDamping_IRREG: one zone from x = 11 to 15.5 m, 1 m of full reduction, redumax 10.
TEST(DampingZones, ReadFromTheRealGenCasesCaseXml) {
    COAST_REQUIRE_REFERENCE();
    const auto zones = readDampingZones(CaseXml::parse(test::referenceCaseXml("main_09_CasePistonDamping_IRREG")));
    ASSERT_EQ(zones.size(), 1u);
    EXPECT_DOUBLE_EQ(zones[0].origin.x, 11);
    EXPECT_DOUBLE_EQ(zones[0].direction.x, 1);
    EXPECT_DOUBLE_EQ(zones[0].length, 4.5);
    EXPECT_DOUBLE_EQ(zones[0].overLimit, 1);
    EXPECT_DOUBLE_EQ(zones[0].reduMax, 10);
    EXPECT_DOUBLE_EQ(zones[0].factor.z, 1);
    // wavecoupling_03: two zones, one before its relaxation zone and one at the end of the flume.
    const auto two = readDampingZones(CaseXml::parse(test::referenceCaseXml("wavecoupling_03_CaseRZ_IrregularWaves")));
    ASSERT_EQ(two.size(), 2u);
    EXPECT_DOUBLE_EQ(two[0].direction.x, 1);
    EXPECT_DOUBLE_EQ(two[0].origin.x, -5.327560);
    EXPECT_NEAR(two[0].length, 5.327560 - 3.551707, 1e-12);
    EXPECT_NEAR(two[1].length, 10.655120 - 7.103413, 1e-12);
    EXPECT_EQ(describeDampingZones(two).size(), 2u);
}

TEST(DampingZones, WhatItDoesNotModelIsAnErrorWithItsLine) {
    COAST_REQUIRE_REFERENCE();
    const std::string t = test::referenceCaseXml("main_09_CasePistonDamping_IRREG");
    EXPECT_EQ(readError(t), "");
    std::string e = readError(test::replacedOnce(test::replacedOnce(t, "<dampingzone>", "<dampingbox>"), "</dampingzone>", "</dampingbox>"));
    EXPECT_NE(e.find("Case.xml:67: <dampingbox>: is not supported by sphcore yet"), std::string::npos) << e;
    e = readError(test::replacedOnce(t, "<redumax value=\"10\"", "<redumax value=\"-1\""));
    EXPECT_NE(e.find("redumax must not be negative"), std::string::npos) << e;
    e = readError(test::replacedOnce(t, "<limitmax x=\"15.5\"", "<limitmax x=\"11\""));
    EXPECT_NE(e.find("the zone has no direction"), std::string::npos) << e;
    e = readError(test::replacedOnce(t, "<overlimit value=\"1\" />", "<overlimit value=\"1\" /><domain zmin=\"0\"/>"));
    EXPECT_NE(e.find("<domain>"), std::string::npos) << e;
    e = readError(test::replacedOnce(t, "<limitmin x=\"11\" y=\"0\" z=\"0\" />", ""));
    EXPECT_NE(e.find("missing <limitmin>"), std::string::npos) << e;
    // Commented out with a leading underscore, a zone is left out.
    EXPECT_EQ(readError(test::replacedOnce(test::replacedOnce(t, "<dampingzone>", "<_dampingzone>"), "</dampingzone>", "</_dampingzone>")), "");
}
