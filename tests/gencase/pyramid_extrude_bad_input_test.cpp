// Bad <drawpyramid> and <drawextrude> definitions: an error naming the file, the line and the element,
// exit code 1 and no outputs.
#include <gtest/gtest.h>

#include <algorithm>

#include "gencase_test_support.h"
#include "test_support.h"

using namespace coast::gencase::test;
namespace fs = std::filesystem;

namespace {

// Runs `shape` (after a fluid mk) and checks the failure: file:line of the shape's element, `what`, no outputs.
void expectRefused(const std::string& name, const std::string& shape, const std::string& what) {
    fs::path dir = coast::test::scratchDir("gencase_bad_shape_" + name);
    const std::string xml = defXml("<setmkfluid mk=\"0\" />\n" + shape);
    auto def = writeDef(dir, name + "_Def.xml", xml);
    auto r = runGenCase({def.string(), (dir / "out" / name).string()});
    EXPECT_EQ(r.rc, 1) << name;
    const std::string element = shape.substr(0, shape.find_first_of(" >"));  // "<drawpyramid"
    const std::string before = xml.substr(0, xml.find(element));
    const int line = 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n'));
    EXPECT_NE(r.err.find(name + "_Def.xml:" + std::to_string(line)), std::string::npos) << name << ": " << r.err;
    EXPECT_NE(r.err.find(element.substr(1)), std::string::npos) << name << ": " << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << name << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << name << ": outputs were written";
}

const char* kP1 = R"(<point x="0.1" y="0.1" z="0.1" />)";
const char* kP2 = R"(<point x="0.7" y="0.1" z="0.1" />)";
const char* kP3 = R"(<point x="0.7" y="0.7" z="0.1" />)";
const char* kP4 = R"(<point x="0.1" y="0.7" z="0.1" />)";
const char* kTop = R"(<point x="0.4" y="0.4" z="0.8" />)";

TEST(PyramidBadInput, TooFewPointsFlatOrFoldedBasesAndMasks) {
    expectRefused("pyr_none", "<drawpyramid></drawpyramid>", "at least four points");
    // Two base points and the apex: fewer than three base points.
    expectRefused("pyr_three", std::string("<drawpyramid>") + kP1 + kP2 + kTop + "</drawpyramid>", "at least four points");
    expectRefused("pyr_flat", std::string("<drawpyramid>") + kP1 + kP2 + kP3 + R"(<point x="0.3" y="0.5" z="0.1" />)" + "</drawpyramid>",
                  "the apex (the last point) lies in the plane of the base");
    expectRefused("pyr_line", std::string("<drawpyramid>") + kP1 + kP2 + R"(<point x="0.4" y="0.1" z="0.1" />)" + kTop + "</drawpyramid>",
                  "collinear");
    expectRefused("pyr_bent", std::string("<drawpyramid>") + kP1 + kP2 + kP3 + R"(<point x="0.1" y="0.7" z="0.3" />)" + kTop + "</drawpyramid>",
                  "not planar (point 4");
    // A bow tie has no area; an arrowhead is not convex (the fan of its base would not be its surface).
    expectRefused("pyr_bowtie", std::string("<drawpyramid>") + kP1 + kP3 + kP2 + kP4 + kTop + "</drawpyramid>", "no area");
    expectRefused("pyr_arrow", std::string("<drawpyramid>") + kP1 + R"(<point x="0.7" y="0.4" z="0.1" />)" + R"(<point x="0.1" y="0.7" z="0.1" />)" +
                                   R"(<point x="0.3" y="0.4" z="0.1" />)" + kTop + "</drawpyramid>",
                  "not a convex polygon (at point 4)");
    expectRefused("pyr_mask", std::string("<drawpyramid mask=\"1\">") + kP1 + kP2 + kP3 + kTop + "</drawpyramid>",
                  "mask is not supported");
}

TEST(ExtrudeBadInput, MissingOrZeroVectorAndTooFewPoints) {
    const char* up = R"(<extrude x="0" y="0" z="0.3" />)";
    expectRefused("ext_zero", std::string(R"(<drawextrude closed="true"><extrude x="0" y="0" z="0" />)") + kP1 + kP2 + kP3 + "</drawextrude>",
                  "the extrude vector x, y, z is zero");
    expectRefused("ext_novector", std::string(R"(<drawextrude closed="true">)") + kP1 + kP2 + kP3 + "</drawextrude>", "Cannot find the element 'case.casedef.geometry.commands.mainlist.drawextrude.extrude'");
    expectRefused("ext_nopoints", std::string(R"(<drawextrude closed="false">)") + up + "</drawextrude>",
                  "at least two points; got 0");
    expectRefused("ext_closed2", std::string(R"(<drawextrude closed="true">)") + up + kP1 + kP2 + "</drawextrude>",
                  "at least three points (closed); got 2");
    expectRefused("ext_along", std::string(R"(<drawextrude closed="false"><extrude x="0.3" y="0" z="0" />)") + kP1 + kP2 + "</drawextrude>",
                  "parallel to the extrude vector");
    expectRefused("ext_twice", std::string(R"(<drawextrude>)") + up + kP1 + kP1 + kP2 + "</drawextrude>",
                  "the side from point 1 to point 2 is empty");
    expectRefused("ext_closed", std::string(R"(<drawextrude closed="maybe">)") + up + kP1 + kP2 + "</drawextrude>", "closed");
}

}  // namespace
