#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <random>
#include <string>
#include <utility>

#include "box_case.h"
#include "solver/cell_grid.h"
#include "test_support.h"
#include "traversal_model.h"

using namespace coast;
using namespace coast::sph;

namespace {

// A jittered block of fluid over two layers of wall particles, dp 1, support 2h = 3.4 (CaseDambreak's h/dp).
ParticleState wallAndFluid(size_t& fluidStart) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jitter(-0.2, 0.2);
    ParticleState s;
    std::vector<Vec3d> wall, fluid;
    for (int z = 0; z < 2; ++z)
        for (int y = 0; y < 12; ++y)
            for (int x = 0; x < 16; ++x) wall.push_back({double(x), double(y), double(z)});
    for (int z = 2; z < 12; ++z)
        for (int y = 0; y < 12; ++y)
            for (int x = 0; x < 16; ++x) fluid.push_back({x + jitter(rng), y + jitter(rng), z + jitter(rng)});
    s.resize(wall.size() + fluid.size());
    s.nBound = wall.size();
    fluidStart = wall.size();
    for (size_t i = 0; i < wall.size(); ++i) s.pos[i] = wall[i];
    for (size_t i = 0; i < fluid.size(); ++i) s.pos[wall.size() + i] = fluid[i];
    return s;
}

}  // namespace

TEST(TraversalModel, FindsEveryNeighbourAndTheMirroredPassEachFluidPairOnce) {
    size_t nb = 0;
    const ParticleState s = wallAndFluid(nb);
    const double support = 3.4;
    // Brute force over all pairs: each fluid particle's neighbours, and the fluid-fluid ones.
    double neighbours = 0, fluidFluid = 0, fluidWall = 0;
    for (size_t a = nb; a < s.n; ++a)
        for (size_t b = 0; b < s.n; ++b) {
            const Vec3d d = s.pos[a] - s.pos[b];
            const double r2 = d.x * d.x + d.y * d.y + d.z * d.z;
            if (b == a || r2 >= support * support) continue;
            neighbours++;
            (b >= nb ? fluidFluid : fluidWall)++;
        }
    ASSERT_GT(fluidWall, 0);
    for (auto [reach, xSplit] : {std::pair{1, 1}, std::pair{2, 1}, std::pair{3, 2}}) {
        const CellGrid g = makeCellGrid({-1, -1, -1}, {17, 13, 13}, support, reach, false, {}, xSplit);
        const model::TraversalCounts gather = model::countTraversal(g, s, false);
        const model::TraversalCounts mirror = model::countTraversal(g, s, true);
        EXPECT_EQ(gather.neighbours, neighbours) << "reach " << reach << ", x split " << xSplit;
        EXPECT_EQ(gather.fluidFluidPairs, fluidFluid) << "reach " << reach << ", x split " << xSplit;
        EXPECT_EQ(mirror.fluidFluidPairs * 2, fluidFluid) << "reach " << reach << ", x split " << xSplit;
        EXPECT_EQ(mirror.neighbours, fluidWall + fluidFluid / 2) << "reach " << reach << ", x split " << xSplit;
        EXPECT_GE(gather.candidates, gather.neighbours);
        EXPECT_LT(mirror.warpInstructions(true), gather.warpInstructions(false));
    }
}

TEST(TraversalModel, CountsTheEvaluationsWhereSomeLaneHoldsAWallParticle) {
    // Only warps of the fluid's bottom layers (within 3.4 of the wall) meet wall particles, so some evaluations but
    // not all are mixed; with the wall moved far below the fluid none is.
    size_t nb = 0;
    ParticleState s = wallAndFluid(nb);
    const CellGrid g = makeCellGrid({-1, -1, -30}, {17, 13, 13}, 3.4, 2, false, {});
    const model::TraversalCounts near = model::countTraversal(g, s, true);
    EXPECT_GT(near.mixedEvalIters, 0);
    EXPECT_LT(near.mixedEvalIters, 0.7 * near.fluidEvalIters);
    for (size_t i = 0; i < nb; ++i) s.pos[i].z -= 20;
    const model::TraversalCounts far = model::countTraversal(g, s, true);
    EXPECT_EQ(far.mixedEvalIters, 0);
    EXPECT_GT(far.fluidEvalIters, 0);
}

TEST(TraversalModel, ToolTakesTheCellShapeAndRefusesBadCounts) {
    test::BoxCase c(0.02, false);
    c.tankWalls({0, 0, 0}, {0.3, 0.2, 0.2}, 2);
    c.fluidBlock({0.02, 0.02, 0.02}, {0.14, 0.18, 0.12});
    for (auto [k, v] : {std::pair{"StepAlgorithm", "1"}, {"Kernel", "1"}, {"ViscoTreatment", "1"}, {"Visco", "0.1"},
                        {"DensityDT", "2"}, {"DensityDTvalue", "0.1"}, {"TimeMax", "0.01"}, {"TimeOut", "0.01"}})
        c.parameter(k, v);
    const std::string base = c.write(test::scratchDir("traversal_model").string(), "Tank");
    auto run = [&](const std::string& opts, std::string& text) {
        const std::string cmd = (test::binaryDir() / "bench" / "traversal_model").string() + " " + base + " " + opts +
                                " 2>&1";
        FILE* p = popen(cmd.c_str(), "r");
        char buf[4096];
        for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) text.append(buf, n);
        const int st = pclose(p);
        return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    };
    std::string text;
    ASSERT_EQ(run("-reach:3 -xsplit:2 -mirror", text), 0) << text;
    EXPECT_NE(text.find("cells of 2h/3, 2 times finer along x, mirrored pass"), std::string::npos) << text;
    for (auto [opt, error] : {std::pair{"-xsplit:0", "-xsplit:0: expected a count of 1 to 8"},
                              {"-reach:two", "-reach:two: expected a count of 1 to 8"},
                              {"-reach:9", "-reach:9: expected a count of 1 to 8"},
                              {"-cells", "unknown option '-cells'"}}) {
        std::string out;
        EXPECT_EQ(run(opt, out), 2) << opt;
        EXPECT_NE(out.find(error), std::string::npos) << opt << ": " << out;
    }
}
