// DualSPHysics's own example cases (../shared/reference/gencase_examples) against the real GenCase 5.4's outputs:
// each case gives the same particles (blocks, Idp, Pos, Vel, Rhop, every Case.bi4 value) and the same <particles>,
// <constants>, <motion>, <floatings> and <uservars> as GenCase, or it is refused with the file and line of what
// gencase does not support. A case built with different particles is never accepted.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <map>
#include <regex>
#include <set>

#include "corpus_compare.h"
#include "gencase_test_support.h"
#include "test_support.h"

namespace {

using namespace coast::gencase::test;
namespace fs = std::filesystem;

// The cases gencase reproduces today (gencase/README.md's table): these may not fall back to a refusal.
const std::set<std::string>& casesKnownSame() {
    static const std::set<std::string> names = {
#include "corpus_same_cases.inc"
    };
    return names;
}

// Cases gencase builds that still differ from GenCase, each with what differs (gencase/README.md says more). They
// must still build, within 1 % of GenCase's particle count; a case that comes to match must move to the list above.
const std::map<std::string, std::string>& casesKnownToDiffer() {
    static const std::map<std::string, std::string> m = {
        {"chrono_03_CaseFlexibleGate", "b in its last bit (GenCase's automatic depth is one ulp above steps x dp)"},
        {"main_16_CaseTripleSolitaryWave", "b in its last bit (GenCase's automatic depth is one ulp above steps x dp)"},
        {"mdbc_03_CaseSloshingHR", "b in its last bit (GenCase's automatic depth is one ulp above steps x dp)"},
        {"mdbc_04_CaseDamBreak3D", "3,188 of 1,090,791 BoundNor components by at most 2.2e-16 (edge points, exact zeros)"},
        {"chrono_04_CasePelamis", "12 of 3,962 boundary particles of its STL bodies"},
        {"chrono_09_CaseTurbine", "about 200 of 15,564 boundary particles of its scaled and turned STL rotor"},
        {"chrono_06_CaseZipLine", "33 of 32,142 boundary particles of its STL ragdoll parts"},
        {"main_13_CasePump", "3,953 of 251,427 boundary particles of its VTK pump surfaces (1.6 %)"},
        {"inletoutlet_07_CaseCurrentHull", "147 of 52,393 boundary particles of its VTK hull"},
        {"chrono_08_CaseWaterMill", "densities of rhopgradient 3 with floating bodies"},
        {"moordyn_01_Case1Mooring1Box", "157 densities of rhopgradient 3 by one float ulp"},
        {"moordyn_01_Case2Moorings2Boxes", "157 densities of rhopgradient 3 by one float ulp"},
        {"mdbc_05_CaseFlowFrCylinder_Re200", "its 1,299 free particles are GenCase's to the bit, ordered by x; GenCase's "
                                             "order swaps those under 0.04 dp apart in x (GenCaseFreeParticles)"},
        {"mdbc_06_CaseWaveTank", "its 1,659 free particles (3 layers of a line) and their normals are GenCase's to the bit, "
                                 "ordered by x; GenCase's order differs from x by up to 0.2 dp (GenCaseFreeParticles)"},
        {"flexstruc_02_CaseTurekHronFSI2_DBC", "its 1,131 free particles are GenCase's to the bit, ordered by x; GenCase's "
                                               "order swaps those under 0.04 dp apart in x (GenCaseFreeParticles); BoundNor "
                                               "of 349 of 12,830 particles by up to 8e-8 (near its cylinder and beam)"},
    };
    return m;
}

// "Total particles: 209,063 (…" of GenCase's log, for the cases index.csv gives no count; 0 when absent.
long long loggedParticles(const CorpusCase& c) {
    std::ifstream f(c.dir / "gencase_stdout.log");
    std::string line;
    std::smatch m;
    while (std::getline(f, line))
        if (std::regex_search(line, m, std::regex(R"(^Total particles: ([0-9,]+))"))) {
            std::string d = m[1];
            d.erase(std::remove(d.begin(), d.end(), ','), d.end());
            return std::stoll(d);
        }
    return 0;
}

class GenCaseCorpus : public ::testing::TestWithParam<CorpusCase> {};

TEST_P(GenCaseCorpus, SameAsGenCaseOrRefusedWithItsLine) {
    const CorpusCase& c = GetParam();
    CorpusResult r = runCorpusCase(c, coast::test::scratchDir("gencase_corpus_test_" + c.name));
    if (!r.generated) {
        EXPECT_EQ(casesKnownSame().count(c.name), 0u) << c.name << " matched GenCase before and is now refused: " << r.error;
        // A refusal names the definition (or a file it reads) and the line.
        EXPECT_TRUE(std::regex_search(r.error, std::regex(R"(\.(xml|stl|vtk|ply|csv):[0-9]+: )"))) << r.error;
        return;
    }
    if (auto known = casesKnownToDiffer().find(c.name); known != casesKnownToDiffer().end()) {
        EXPECT_FALSE(r.particlesSame && r.xmlSame) << c.name << " now matches GenCase: list it as the same";
        const double theirs = c.genCaseParticles > 0 ? double(c.genCaseParticles) : double(loggedParticles(c));
        ASSERT_GT(theirs, 0) << c.name << ": no particle count in index.csv or GenCase's log";
        EXPECT_NEAR(double(r.particles), theirs, 0.01 * theirs) << c.name;
        std::cout << "[ KNOWN    ] " << c.name << " differs: " << known->second << " (" << r.difference << ")\n";
        return;
    }
    EXPECT_TRUE(r.particlesSame) << c.name << ": " << r.difference;
    EXPECT_TRUE(r.xmlSame) << c.name << ": " << r.difference;
    if (c.genCaseParticles > 0) EXPECT_EQ(r.particles, c.genCaseParticles) << c.name;  // index.csv's count
}

INSTANTIATE_TEST_SUITE_P(Examples, GenCaseCorpus, ::testing::ValuesIn(corpusCases()),
                         [](const ::testing::TestParamInfo<CorpusCase>& info) { return info.param.name; });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(GenCaseCorpus);  // the corpus is absent: nothing to run

// <setfrdrawmode auto="true"> (2-D discs and layered lines): every particle of GenCase's (position, velocity, density
// and, but for flexstruc_02, normal, bit for bit) in the same block, with ids that follow x where GenCase's order
// is within 0.04 dp of x (discs) or 0.2 dp (mdbc_06's layers): its order is not pinned. flexstruc_02's normals come
// from its geometry's polygons and differ apart from the free particles.
TEST(GenCaseFreeParticles, SameParticlesAsGenCaseInNearlyItsOrder) {
    COAST_REQUIRE_REFERENCE();
    struct Expect { double dp; bool normals; double maxShiftDp; };
    const std::map<std::string, Expect> dpOf = {{"mdbc_05_CaseFlowFrCylinder_Re200", {0.005, true, 0.04}},
                                                {"flexstruc_02_CaseTurekHronFSI2_DBC", {0.0025, false, 0.04}},
                                                {"mdbc_06_CaseWaveTank", {0.03, true, 0.2}}};
    int seen = 0;
    for (const CorpusCase& c : corpusCases()) {
        auto dp = dpOf.find(c.name);
        if (dp == dpOf.end()) continue;
        ++seen;
        const fs::path scratch = coast::test::scratchDir("gencase_free_" + c.name);
        CorpusResult r = runCorpusCase(c, scratch);
        ASSERT_TRUE(r.generated) << c.name << ": " << r.error;
        EXPECT_TRUE(r.xmlSame) << c.name << ": " << r.difference;
        EXPECT_FALSE(r.particlesSame) << c.name << " now matches GenCase in order too: list it as the same";
        const OrderOnlyResult o = compareIgnoringOrder(c, scratch, dp->second.normals);
        EXPECT_TRUE(o.sameSet) << c.name << ": " << o.difference;
        EXPECT_GT(o.moved, 0u) << c.name;
        EXPECT_LT(o.maxShift[0], dp->second.maxShiftDp * dp->second.dp) << c.name;
        EXPECT_EQ(o.maxShift[1], 0.0) << c.name;
        // flexstruc_02's tank (ids 0–10,249, in GenCase's order): its normals GenCase's, the 12 on its end faces'
        // edge lines (an exact 0 along the face) among them.
        if (c.name == "flexstruc_02_CaseTurekHronFSI2_DBC") EXPECT_EQ(boundNorDifferencesInRange(c, scratch, 0, 10250), 0u);
        std::cout << "[ FREE     ] " << c.name << ": " << o.moved << " particles in another place, x at most "
                  << o.maxShift[0] / dp->second.dp << " dp from GenCase's\n";
    }
    EXPECT_EQ(seen, 3) << "the corpus lacks a free-particle case";
}

// GenCase's log names the polygon count of the _MkCells.vtk it writes with -save:all ("shapes:1,817"): ours
// must have as many, but for these cases (all but main_11 with particles that already differ, above).
const std::map<std::string, std::string>& mkCellsKnownToDiffer() {
    static const std::map<std::string, std::string> m = {
        {"chrono_04_CasePelamis", "its STL bodies' particles differ"},
        {"chrono_06_CaseZipLine", "its STL ragdoll's particles differ"},
        {"chrono_09_CaseTurbine", "its STL rotor's particles differ"},
        {"inletoutlet_07_CaseCurrentHull", "its VTK hull's particles differ"},
        {"main_13_CasePump", "its VTK pump surfaces' particles differ"},
        {"main_11_CaseFloating", "GenCase 40 quads, ours 39,745: its particles lie off one lattice (x at 0, 1/4, 1/2 dp)"},
        {"flexstruc_02_CaseTurekHronFSI2_DBC", "GenCase 80 quads, ours 278: free particles (setfrdrawmode) have no lattice "
                                               "cell; ours outline the disc they clear, GenCase's rule for them is not known"},
        {"mdbc_06_CaseWaveTank", "GenCase 59 quads, ours 72: free particles (setfrdrawmode), as flexstruc_02"},
    };
    return m;
}

class GenCaseCorpusMkCells : public ::testing::TestWithParam<CorpusCase> {};

TEST_P(GenCaseCorpusMkCells, PolygonCountAsGenCasesLog) {
    const CorpusCase& c = GetParam();
    std::ifstream logFile(c.dir / "gencase_stdout.log");
    std::stringstream log;
    log << logFile.rdbuf();
    std::smatch m;
    const std::string text = log.str();
    ASSERT_TRUE(std::regex_search(text, m, std::regex(R"(_MkCells\.vtk  \(time:[0-9.]+s, shapes:([0-9,]+))"))) << c.name;
    std::string digits = m[1];
    digits.erase(std::remove(digits.begin(), digits.end(), ','), digits.end());
    const long long theirs = std::stoll(digits);
    const fs::path out = coast::test::scratchDir("gencase_corpus_mkcells_" + c.name) / c.name;
    const fs::path cwd = fs::current_path();
    fs::current_path(c.dir);  // GenCase ran in the case's folder
    RunResult run = runGenCase({c.def.filename().string(), out.string(), "-save:all"});
    fs::current_path(cwd);
    if (run.rc != 0) GTEST_SKIP() << "refused (the corpus test says why): " << run.err.substr(0, 200);
    std::ifstream vtk(out.string() + "_MkCells.vtk");
    std::string line;
    long long ours = -1;
    while (std::getline(vtk, line))
        if (line.rfind("POLYGONS ", 0) == 0) { ours = std::stoll(line.substr(9)); break; }
    if (auto known = mkCellsKnownToDiffer().find(c.name); known != mkCellsKnownToDiffer().end()) {
        EXPECT_NE(ours, theirs) << c.name << " now matches GenCase's MkCells: take it off the list";
        std::cout << "[ KNOWN    ] " << c.name << " MkCells " << ours << " quads, GenCase " << theirs << ": " << known->second << "\n";
        return;
    }
    EXPECT_EQ(ours, theirs) << c.name;
}

// -save:all writes the three particle VTK files as well: the cases up to 2 million particles keep this quick.
std::vector<CorpusCase> smallCorpusCases() {
    std::vector<CorpusCase> out;
    for (const auto& c : corpusCases())
        if (c.genCaseParticles > 0 && c.genCaseParticles <= 2000000) out.push_back(c);
    return out;
}

INSTANTIATE_TEST_SUITE_P(Examples, GenCaseCorpusMkCells, ::testing::ValuesIn(smallCorpusCases()),
                         [](const ::testing::TestParamInfo<CorpusCase>& info) { return info.param.name; });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(GenCaseCorpusMkCells);

// Without the corpus the suite above has no case; say so instead of passing silently.
TEST(GenCaseCorpusPresence, CorpusIsReadWhenPresent) {
    COAST_REQUIRE_REFERENCE();
    auto cases = corpusCases();
    EXPECT_GE(cases.size(), 60u);
    EXPECT_GE(casesKnownSame().size(), 42u);
    for (const auto& name : casesKnownSame()) {
        bool found = false;
        for (const auto& c : cases) found = found || c.name == name;
        EXPECT_TRUE(found) << name << " is listed as the same but is not in the corpus";
    }
}

}  // namespace
