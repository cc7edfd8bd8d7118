#include <gtest/gtest.h>

#include <random>
#include <utility>

#include "solver/cell_grid.h"
#include "traversal_model.h"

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
