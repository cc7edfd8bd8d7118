// Prints the model of bench/traversal_model.h for a case's initial particles, so that a change to the GPU
// traversal can be weighed without a GPU.
// Usage: traversal_model CASE [-cellmode:half|full] [-reach:N] [-xsplit:N] [-mirror]
//   -reach:N: cells of 2h/N (N 1 to 8; -cellmode:full is 1, half 2); -xsplit:N: cells N times finer along x.
//   -mirror: the mirrored pass (fluid particles only; fluid neighbours from the rows after their own).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

#include "solver/case_loader.h"
#include "solver/sim_config.h"
#include "traversal_model.h"

using namespace coast::sph;

namespace {

constexpr const char* kUsage = "usage: traversal_model CASE [-cellmode:half|full] [-reach:N] [-xsplit:N] [-mirror]\n";

// The whole of s as a count of 1 to 8, else false.
bool parseCount(const char* s, int& out) {
    char* end = nullptr;
    const long v = std::strtol(s, &end, 10);
    if (end == s || *end != '\0' || v < 1 || v > 8) return false;
    out = int(v);
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fputs(kUsage, stderr);
        return 2;
    }
    int reach = 2, xSplit = 1;
    bool mirror = false;
    for (int k = 2; k < argc; ++k) {
        if (!std::strcmp(argv[k], "-cellmode:full")) reach = 1;
        else if (!std::strcmp(argv[k], "-cellmode:half")) reach = 2;
        else if (!std::strcmp(argv[k], "-mirror")) mirror = true;
        else if (!std::strncmp(argv[k], "-xsplit:", 8) || !std::strncmp(argv[k], "-reach:", 7)) {
            const bool split = argv[k][1] == 'x';
            if (!parseCount(argv[k] + (split ? 8 : 7), split ? xSplit : reach)) {
                std::fprintf(stderr, "traversal_model: %s: expected a count of 1 to 8\n", argv[k]);
                return 2;
            }
        } else {
            std::fprintf(stderr, "traversal_model: unknown option '%s'\n%s", argv[k], kUsage);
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
        std::printf("case %s: %zu particles (%zu boundary), cells of 2h/%d, %d times finer along x, %s pass\n", argv[1],
                    n, nb, reach, xSplit, mirror ? "mirrored" : "gather");
        std::printf("per fluid particle: %.1f candidates, %.1f neighbours; fluid-fluid pairs met: %.0f\n",
                    c.candidates / nFluid, c.neighbours / nFluid, c.fluidFluidPairs);
        std::printf("per warp: %.1f filter iterations (%.0f%% of lanes busy), %.1f fluid evaluations (%.0f%% busy)\n",
                    c.filterIters / c.warps, 100 * c.filterLaneWork / (model::kLanes * c.filterIters),
                    c.fluidEvalIters / c.warps,
                    100 * c.fluidEvalLaneWork / (model::kLanes * (c.fluidEvalIters > 0 ? c.fluidEvalIters : 1)));
        std::printf("fluid evaluations with a boundary neighbour in some lane: %.1f%%\n",
                    100 * c.mixedEvalIters / (c.fluidEvalIters > 0 ? c.fluidEvalIters : 1));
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
