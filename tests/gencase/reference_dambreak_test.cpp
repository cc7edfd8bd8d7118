// The real GenCase v5.4's outputs in ../shared/reference are reproduced: counts per mk and type,
// positions, densities, ids, Case.xml constants, and (coarse) the particle VTK files byte for byte.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <bit>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <tinyxml2.h>

#include "coast/bi4_file.h"
#include "coast/case_xml.h"
#include "coast/particle_files.h"
#include "gencase_test_support.h"
#include "test_support.h"

using namespace coast;
namespace fs = std::filesystem;
using coast::gencase::test::runGenCase;

namespace {

struct RefCase {
    std::string dir, def, name;  // reference folder, definition file, case name
    bool compressedBi4;
};

void PrintTo(const RefCase& c, std::ostream* os) { *os << c.name; }

fs::path referenceBi4(const RefCase& c, const fs::path& scratch) {
    fs::path d = coast::test::referenceDir() / c.dir;
    if (!c.compressedBi4) return d / (c.name + ".bi4");
    fs::path out = scratch / "reference.bi4";
    std::string cmd = "xz -dc '" + (d / (c.name + ".bi4.xz")).string() + "' > '" + out.string() + "'";
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("xz failed: " + cmd);
    return out;
}

struct Arrays {
    std::vector<uint32_t> idp;
    std::vector<double> pos;
    std::vector<float> vel, rhop;
};

Arrays readArrays(const PartDataFile& f) {
    Arrays a;
    a.idp.resize(f.count());
    a.pos.resize(3 * size_t(f.count()));
    a.vel.resize(3 * size_t(f.count()));
    a.rhop.resize(f.count());
    f.readIdp(a.idp);
    f.readPos(std::span<double>(a.pos));
    f.readVel(a.vel);
    f.readRhop(a.rhop);
    return a;
}

std::string constantsText(const CaseXml& x) {
    tinyxml2::XMLPrinter p;
    x.execution()->FirstChildElement("constants")->Accept(&p);
    return p.CStr();
}

class ReferenceDambreak : public ::testing::TestWithParam<RefCase> {};

TEST_P(ReferenceDambreak, SameParticlesAndConstantsAsGenCase) {
    COAST_REQUIRE_REFERENCE();
    const RefCase& c = GetParam();
    fs::path scratch = coast::test::scratchDir("gencase_ref_" + c.name);
    fs::path ref = coast::test::referenceDir() / c.dir;
    auto r = runGenCase({(ref / c.def).string(), (scratch / "out" / c.name).string(), "-save:all"});
    ASSERT_EQ(r.rc, 0) << r.err;

    // The summary repeats GenCase's own log lines (particles per type, ids, mks, depth, speeds, coefh).
    {
        std::ifstream log(ref / (c.name + ".out"));
        std::string line;
        int checked = 0;
        while (std::getline(log, line)) {
            if (!line.empty() && line.back() == '\r') line.pop_back();
            for (const char* start : {"  Fixed....", "  Moving...", "  Floating.", "  Fluid....", "Total particles:",
                                      "Total MK blocks:", "Maximum depth:", "Speed of system:", "Coefh:"})
                if (line.rfind(start, 0) == 0) {
                    ++checked;
                    EXPECT_NE(r.out.find(line + "\n"), std::string::npos) << "GenCase printed: " << line;
                }
            if (line.rfind("Speed of sound: ", 0) == 0 && line.find("(automatic)") != std::string::npos) {
                ++checked;
                EXPECT_NE(r.out.find(line), std::string::npos) << "GenCase printed: " << line;
            }
        }
        EXPECT_EQ(checked, 10);
    }

    CaseXml ours = CaseXml::load((scratch / "out" / (c.name + ".xml")).string());
    CaseXml theirs = CaseXml::load((ref / (c.name + ".xml")).string());
    // Same blocks: type, mk, mkbound/mkfluid, begin and count.
    const auto& ob = ours.particles().blocks.blocks();
    const auto& tb = theirs.particles().blocks.blocks();
    ASSERT_EQ(ob.size(), tb.size());
    for (size_t i = 0; i < ob.size(); ++i) {
        EXPECT_EQ(ob[i].type, tb[i].type) << "block " << i;
        EXPECT_EQ(ob[i].mk, tb[i].mk) << "block " << i;
        EXPECT_EQ(ob[i].mkType, tb[i].mkType) << "block " << i;
        EXPECT_EQ(ob[i].begin, tb[i].begin) << "block " << i;
        EXPECT_EQ(ob[i].count, tb[i].count) << "block " << i;
    }
    EXPECT_EQ(ours.particles().mkBoundFirst, theirs.particles().mkBoundFirst);
    EXPECT_EQ(ours.particles().mkFluidFirst, theirs.particles().mkFluidFirst);
    // Constants as printed.
    EXPECT_EQ(constantsText(ours), constantsText(theirs));

    PartDataFile of = PartDataFile::open((scratch / "out" / (c.name + ".bi4")).string());
    PartDataFile tf = PartDataFile::open(referenceBi4(c, scratch).string());
    ASSERT_TRUE(of.positionsDouble());
    const PartRootInfo& oi = of.info();
    const PartRootInfo& ti = tf.info();
    EXPECT_EQ(oi.caseNp, ti.caseNp);
    EXPECT_EQ(oi.caseNfixed, ti.caseNfixed);
    EXPECT_EQ(oi.caseNmoving, ti.caseNmoving);
    EXPECT_EQ(oi.caseNfloat, ti.caseNfloat);
    EXPECT_EQ(oi.caseNfluid, ti.caseNfluid);
    EXPECT_EQ(oi.data2d, ti.data2d);
    EXPECT_EQ(oi.data2dPosY, ti.data2dPosY);
    EXPECT_EQ(oi.piece, ti.piece);
    EXPECT_EQ(oi.npiece, ti.npiece);
    EXPECT_EQ(oi.periXinc, ti.periXinc);
    EXPECT_EQ(oi.periYinc, ti.periYinc);
    EXPECT_EQ(oi.periZinc, ti.periZinc);
    EXPECT_EQ(oi.npDynamic, ti.npDynamic);
    EXPECT_EQ(oi.reuseIds, ti.reuseIds);
    EXPECT_EQ(of.state().cpart, tf.state().cpart);
    EXPECT_EQ(of.state().npok, tf.state().npok);
    EXPECT_EQ(of.state().timeStep, tf.state().timeStep);
    EXPECT_EQ(of.state().domainMin, tf.state().domainMin);
    EXPECT_EQ(of.state().domainMax, tf.state().domainMax);
    EXPECT_EQ(oi.casePosMin, ti.casePosMin);
    EXPECT_EQ(oi.casePosMax, ti.casePosMax);
    // Bit-exact doubles: h, b, masses and the other constants.
    EXPECT_EQ(oi.dp, ti.dp);
    EXPECT_EQ(oi.h, ti.h);
    EXPECT_EQ(oi.b, ti.b);
    EXPECT_EQ(oi.rhop0, ti.rhop0);
    EXPECT_EQ(oi.gamma, ti.gamma);
    EXPECT_EQ(oi.massBound, ti.massBound);
    EXPECT_EQ(oi.massFluid, ti.massFluid);
    EXPECT_EQ(oi.periMode, ti.periMode);
    EXPECT_EQ(oi.axisDiv, ti.axisDiv);
    EXPECT_EQ(oi.mapPosMin, ti.mapPosMin);
    EXPECT_EQ(oi.mapPosMax, ti.mapPosMax);
    EXPECT_EQ(oi.date, ti.date);
    EXPECT_EQ(oi.runCode, ti.runCode);
    EXPECT_EQ(oi.caseName, ti.caseName);
    EXPECT_EQ(oi.symmetry.has_value(), ti.symmetry.has_value());
    EXPECT_EQ(oi.splitting.has_value(), ti.splitting.has_value());

    // Every root and PART value: same name, type and bytes, in the same order; only AppName differs.
    {
        auto ours = bi4::Reader::open((scratch / "out" / (c.name + ".bi4")).string());
        auto theirs = bi4::Reader::open(referenceBi4(c, scratch).string());
        const bi4::Item* oItems[2] = {&ours.file().root(), &ours.file().root().children.at(0)};
        const bi4::Item* tItems[2] = {&theirs.file().root(), &theirs.file().root().children.at(0)};
        for (int level = 0; level < 2; ++level) {
            const auto& ov = oItems[level]->values;
            const auto& tv = tItems[level]->values;
            ASSERT_EQ(ov.size(), tv.size()) << tItems[level]->name;
            for (size_t i = 0; i < ov.size(); ++i) {
                EXPECT_EQ(ov[i].name, tv[i].name);
                EXPECT_EQ(ov[i].type, tv[i].type) << tv[i].name;
                if (tv[i].name == "AppName") continue;
                EXPECT_EQ(ov[i].toString(), tv[i].toString()) << tv[i].name;
                EXPECT_EQ(ov[i].raw, tv[i].raw) << tv[i].name;
            }
            ASSERT_EQ(oItems[level]->arrays.size(), tItems[level]->arrays.size());
            for (size_t i = 0; i < tItems[level]->arrays.size(); ++i) {
                EXPECT_EQ(oItems[level]->arrays[i].name, tItems[level]->arrays[i].name);
                EXPECT_EQ(oItems[level]->arrays[i].type, tItems[level]->arrays[i].type);
                EXPECT_EQ(oItems[level]->arrays[i].count, tItems[level]->arrays[i].count);
            }
        }
        EXPECT_EQ(oItems[0]->children.size(), 1u);
    }

    ASSERT_EQ(of.count(), tf.count());
    Arrays oa = readArrays(of), ta = readArrays(tf);
    size_t posDiff = 0, rhopDiff = 0, otherDiff = 0;
    for (size_t i = 0; i < oa.pos.size(); ++i) posDiff += oa.pos[i] != ta.pos[i];  // bit-exact
    for (size_t i = 0; i < oa.rhop.size(); ++i) rhopDiff += oa.rhop[i] != ta.rhop[i];
    for (size_t i = 0; i < oa.idp.size(); ++i) otherDiff += oa.idp[i] != ta.idp[i];
    for (size_t i = 0; i < oa.vel.size(); ++i) otherDiff += oa.vel[i] != ta.vel[i];
    EXPECT_EQ(posDiff, 0u) << "of " << oa.pos.size() << " coordinates";
    EXPECT_EQ(rhopDiff, 0u) << "of " << oa.rhop.size() << " densities";
    EXPECT_EQ(otherDiff, 0u);

    // The rest of Case.xml matches line for line, except the app and date of <case>.
    std::ifstream a(scratch / "out" / (c.name + ".xml")), b(ref / (c.name + ".xml"));
    std::string la, lb;
    int line = 0;
    while (std::getline(b, lb)) {
        ++line;
        ASSERT_TRUE(std::getline(a, la)) << "our Case.xml ends at line " << line;
        if (line == 2) continue;
        EXPECT_EQ(la, lb) << "Case.xml line " << line;
    }
    EXPECT_FALSE(std::getline(a, la)) << "our Case.xml is longer";
}

INSTANTIATE_TEST_SUITE_P(GenCase, ReferenceDambreak,
                         ::testing::Values(RefCase{"dambreak_coarse", "CaseDambreakCoarse_Def.xml", "CaseDambreakCoarse", false},
                                           RefCase{"dambreak_full", "CaseDambreak_Def.xml", "CaseDambreak", true}),
                         [](const auto& info) { return info.param.name; });

TEST(ReferenceDambreakVtk, CoarseParticleVtkFilesAreByteIdentical) {
    COAST_REQUIRE_REFERENCE();
    fs::path scratch = coast::test::scratchDir("gencase_ref_vtk");
    fs::path ref = coast::test::coarseDir();
    // The definition given without .xml, as GenCase accepts it.
    auto r = runGenCase({(ref / "CaseDambreakCoarse_Def").string(), (scratch / "CaseDambreakCoarse").string(),
                         "-save:+vtkall,+vtkbound,+vtkfluid"});
    ASSERT_EQ(r.rc, 0) << r.err;
    for (const char* suffix : {"_All.vtk", "_Bound.vtk", "_Fluid.vtk"}) {
        SCOPED_TRACE(suffix);
        auto ours = coast::test::readBytes(scratch / (std::string("CaseDambreakCoarse") + suffix));
        auto theirs = coast::test::readBytes(ref / (std::string("CaseDambreakCoarse") + suffix));
        EXPECT_EQ(ours.size(), theirs.size());
        EXPECT_TRUE(ours == theirs);
    }
    // The <shapeout> files too: same vertices, quads, Mk and ObjId, byte for byte.
    for (const char* shape : {"_Box_Dp.vtk", "_Building_Dp.vtk"}) {
        SCOPED_TRACE(shape);
        auto ours = coast::test::readBytes(scratch / (std::string("CaseDambreakCoarse") + shape));
        auto theirs = coast::test::readBytes(ref / (std::string("CaseDambreakCoarse") + shape));
        EXPECT_TRUE(ours == theirs);
    }
}

}  // namespace

namespace {

// The quads of a _MkCells.vtk: corners (sorted: the winding is not compared), Mk and Type, in file order.
struct MkCellsFile {
    std::vector<std::vector<std::array<float, 3>>> corners;
    std::vector<uint16_t> mk;
    std::vector<uint8_t> type;
    size_t bytes = 0;
};

MkCellsFile readMkCells(const fs::path& p) {
    const std::vector<uint8_t> b = coast::test::readBytes(p);
    const std::string s(b.begin(), b.end());
    MkCellsFile f;
    f.bytes = b.size();
    auto after = [&](const std::string& tag) {
        const size_t at = s.find(tag);
        EXPECT_NE(at, std::string::npos) << tag << " in " << p;
        return at == std::string::npos ? s.size() : s.find('\n', at) + 1;
    };
    auto big = [&](size_t at, size_t n) {
        uint32_t v = 0;
        for (size_t k = 0; k < n; ++k) v = (v << 8) | uint8_t(s[at + k]);
        return v;
    };
    const size_t np = std::stoul(s.substr(s.find("POINTS ") + 7));
    size_t at = after("POINTS ");
    for (size_t q = 0; q < np / 4; ++q) {
        std::vector<std::array<float, 3>> c;
        for (int k = 0; k < 4; ++k) {
            std::array<float, 3> v;
            for (int d = 0; d < 3; ++d) v[d] = std::bit_cast<float>(big(at, 4)), at += 4;
            c.push_back(v);
        }
        // Sorted on a 1e-5 m grid, far coarser than float's rounding here and far finer than the dp/1000 inset.
        auto grid = [](const std::array<float, 3>& v) {
            return std::array<long, 3>{std::lround(v[0] * 1e5), std::lround(v[1] * 1e5), std::lround(v[2] * 1e5)};
        };
        std::sort(c.begin(), c.end(), [&](const auto& a, const auto& b) { return grid(a) < grid(b); });
        f.corners.push_back(c);
    }
    at = after("LOOKUP_TABLE default");
    for (size_t q = 0; q < np / 4; ++q) f.mk.push_back(uint16_t(big(at + 2 * q, 2)));
    at = after(" unsigned_char");
    for (size_t q = 0; q < np / 4; ++q) f.type.push_back(uint8_t(s[at + q]));
    return f;
}

}  // namespace

// -save:all also writes GenCase's _MkCells.vtk: the faces where a particle's dp cube meets an empty cube or one of
// another mk, merged into rectangles. Against GenCase's own file for the coarse dam break: the same 50 quads in the
// same order, with the same corners, Mk and Type, and the file the same size (the corners' order around a quad,
// its winding, is GenCase's for 32 of the 50 and not compared).
TEST(ReferenceDambreakVtk, MkCellsAsGenCase) {
    COAST_REQUIRE_REFERENCE();
    fs::path scratch = coast::test::scratchDir("gencase_ref_mkcells");
    fs::path ref = coast::test::coarseDir();
    auto r = runGenCase({(ref / "CaseDambreakCoarse_Def").string(), (scratch / "CaseDambreakCoarse").string(), "-save:all"});
    ASSERT_EQ(r.rc, 0) << r.err;
    const MkCellsFile ours = readMkCells(scratch / "CaseDambreakCoarse_MkCells.vtk");
    const MkCellsFile theirs = readMkCells(ref / "CaseDambreakCoarse_MkCells.vtk");
    EXPECT_EQ(ours.bytes, theirs.bytes);
    ASSERT_EQ(theirs.corners.size(), 50u);
    ASSERT_EQ(ours.corners.size(), theirs.corners.size());
    for (size_t q = 0; q < theirs.corners.size(); ++q) {
        for (int k = 0; k < 4; ++k)
            for (int d = 0; d < 3; ++d)
                EXPECT_NEAR(ours.corners[q][k][d], theirs.corners[q][k][d], 1e-6) << "quad " << q << " corner " << k;
        EXPECT_EQ(ours.mk[q], theirs.mk[q]) << "quad " << q;
        EXPECT_EQ(ours.type[q], theirs.type[q]) << "quad " << q;
    }
}
