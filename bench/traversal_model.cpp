// Prints the model of bench/traversal_model.h for a case's initial particles, so that a change to the GPU
// traversal can be weighed without a GPU.
// Usage: traversal_model CASE [-cellmode:half|full] [-mirror]
//   -mirror: the mirrored pass (fluid particles only; fluid neighbours from the rows after their own).
#include <cstdio>
#include <cstring>
#include <exception>

#include "solver/case_loader.h"
#include "solver/sim_config.h"
#include "traversal_model.h"

using namespace coast::sph;

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: traversal_model CASE [-cellmode:half|full] [-mirror]\n");
        return 2;
    }
    int reach = 2, xSplit = 1;
    bool mirror = false;
    for (int k = 2; k < argc; ++k) {
        if (!std::strcmp(argv[k], "-cellmode:full")) reach = 1;
        else if (!std::strcmp(argv[k], "-cellmode:half")) reach = 2;
        else if (!std::strcmp(argv[k], "-mirror")) mirror = true;
        else if (!std::strncmp(argv[k], "-xsplit:", 8)) xSplit = std::atoi(argv[k] + 8);
        else if (!std::strncmp(argv[k], "-reach:", 7)) reach = std::atoi(argv[k] + 7);
        else {
            std::fprintf(stderr, "traversal_model: unknown option '%s' (expected -cellmode:half|full or -mirror)\n",
                         argv[k]);
            return 2;
        }
    }
    try {
        LoadedCase lc = loadCase(argv[1]);
        lc.config.cellReach = reach;
        lc.config.cellSplitX = xSplit;
        const CellGrid g = makeSimulationGrid(lc.config);
        if (g.periodic()) {
            std::fprintf(stderr, "traversal_model: %s has periodic sides, which the model does not replay\n", argv[1]);
            return 1;
        }
        const model::TraversalCounts c = model::countTraversal(g, lc.state, mirror);
        const size_t n = lc.state.n, nb = lc.state.nBound;
        const double nFluid = double(n - nb);
        std::printf("case %s: %zu particles (%zu boundary), cells of %s, %s pass\n", argv[1], n, nb,
                    reach == 2 ? "h" : "2h", mirror ? "mirrored" : "gather");
        std::printf("per fluid particle: %.1f candidates, %.1f neighbours; fluid-fluid pairs met: %.0f\n",
                    c.candidates / nFluid, c.neighbours / nFluid, c.fluidFluidPairs);
        std::printf("per warp: %.1f filter iterations (%.0f%% of lanes busy), %.1f fluid evaluations (%.0f%% busy)\n",
                    c.filterIters / c.warps, 100 * c.filterLaneWork / (model::kLanes * c.filterIters),
                    c.fluidEvalIters / c.warps,
                    100 * c.fluidEvalLaneWork / (model::kLanes * (c.fluidEvalIters > 0 ? c.fluidEvalIters : 1)));
        std::printf("warp instructions per step (model): %.3g\n", c.warpInstructions(mirror));
        std::printf("distinct neighbours among a warp's hits at an evaluation: %.0f%% (what one reduction per "
                    "neighbour and evaluation would send)\n",
                    100 * c.flushedDistinct / (c.flushedHits > 0 ? c.flushedHits : 1));
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "traversal_model: %s\n", e.what());
        return 1;
    }
}
