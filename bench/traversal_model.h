// A model of the GPU force pass's warp traversal (sphcore/cuda/neighbour_kernels.cuh): the warps' row, filter and
// evaluation loops replayed lane by lane on particles sorted as the GPU sorts them, counting warp iterations and
// the lanes busy in them. bench/traversal_model.cpp prints it for a case; tests check its counts.
#pragma once
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include "solver/cell_grid.h"
#include "solver/neighbour_visit.h"
#include "solver/particle_state.h"

namespace coast::sph::model {

constexpr int kLanes = 32, kChunk = 32, kHitCapacity = 48;  // as neighbour_kernels.cuh
// Issued instructions per warp iteration, from the SASS of the dam-break kernels (bench/RESULTS.md).
constexpr double kPerCandidate = 16, kPerFluidPair = 111, kPerMirroredPair = 135, kPerBoundaryPair = 40;
constexpr double kPerChunkCheck = 12, kPerRow = 70;

struct TraversalCounts {
    double warps = 0, rows = 0, chunkChecks = 0, filterIters = 0, filterLaneWork = 0;
    double fluidEvalIters = 0, fluidEvalLaneWork = 0, boundaryEvalIters = 0;
    double mixedEvalIters = 0;  // fluid evaluations at which some fluid lane holds a boundary neighbour
    double candidates = 0, neighbours = 0, fluidFluidPairs = 0;  // met by fluid lanes
    double flushedHits = 0, flushedDistinct = 0;  // fluid lanes' hits at the evaluations, and distinct neighbours

    // Warp instructions per step from the per-iteration costs above.
    double warpInstructions(bool mirror) const {
        return filterIters * kPerCandidate + fluidEvalIters * (mirror ? kPerMirroredPair : kPerFluidPair) +
               boundaryEvalIters * kPerBoundaryPair + chunkChecks * kPerChunkCheck + rows * kPerRow;
    }
};

// The gather pass (every particle, every row) or, with `mirror`, the mirrored one (fluid particles only; fluid
// neighbours from the rows after their own). Particles [0, s.nBound) are boundary ones. No periodic sides.
inline TraversalCounts countTraversal(const CellGrid& g, const ParticleState& s, bool mirror) {
    const size_t n = s.n, nb = s.nBound;
    const int nc = g.cellCount();
    const double support2 = g.support * g.support;

    // The GPU's order: boundaries first, each part by cell, stable within a cell.
    std::vector<int> cellOf(n);
    for (size_t i = 0; i < n; ++i) {
        int x, y, z;
        g.cellCoords(s.pos[i], x, y, z);
        cellOf[i] = g.cellIndex(x, y, z) + (i >= nb ? nc : 0);
    }
    std::vector<uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return cellOf[a] < cellOf[b]; });
    std::vector<Vec3d> pos(n);
    std::vector<uint32_t> start(2 * size_t(nc) + 1, uint32_t(n));
    for (size_t i = n; i-- > 0;) {
        pos[i] = s.pos[order[i]];
        start[cellOf[order[i]]] = uint32_t(i);
    }
    for (size_t k = start.size() - 1; k-- > 0;) start[k] = std::min(start[k], start[k + 1]);

    TraversalCounts c;
    const int ownRow = g.twoD ? g.reach : g.reach * (2 * g.reach + 1) + g.reach;
    for (size_t w0 = mirror ? nb : 0; w0 < n; w0 += kLanes) {
        std::vector<int> count(kLanes, 0);
        std::vector<uint32_t> held;  // the fluid lanes' hits since the last evaluation
        std::vector<bool> active(kLanes), fluid(kLanes), boundaryHeld(kLanes, false);
        std::vector<RowSegments> around(kLanes);
        for (int l = 0; l < kLanes; ++l) {
            active[l] = w0 + l < n;
            fluid[l] = active[l] && w0 + l >= nb;
            around[l] = RowSegments::around(g, pos[active[l] ? w0 + l : w0]);
        }
        auto flush = [&] {
            c.flushedHits += double(held.size());
            std::sort(held.begin(), held.end());
            c.flushedDistinct += double(std::unique(held.begin(), held.end()) - held.begin());
            held.clear();
            int fluidMax = 0, boundaryMax = 0;
            bool mixed = false;
            for (int l = 0; l < kLanes; ++l) {
                if (fluid[l]) fluidMax = std::max(fluidMax, count[l]), c.fluidEvalLaneWork += count[l];
                else boundaryMax = std::max(boundaryMax, count[l]);
                mixed = mixed || (fluid[l] && boundaryHeld[l]);
                count[l] = 0;
                boundaryHeld[l] = false;
            }
            c.fluidEvalIters += fluidMax;
            if (mixed) c.mixedEvalIters += fluidMax;
            c.boundaryEvalIters += boundaryMax;
        };
        auto scan = [&](std::vector<uint32_t> b0, const std::vector<uint32_t>& b1) {
            for (;;) {
                bool any = false, full = false;
                for (int l = 0; l < kLanes; ++l) any |= b0[l] < b1[l], full |= count[l] > kHitCapacity - kChunk;
                if (!any) return;
                c.chunkChecks++;
                if (full) flush();
                int longest = 0;
                for (int l = 0; l < kLanes; ++l) {
                    const uint32_t e = std::min<uint32_t>(b0[l] + kChunk, b1[l]);
                    for (uint32_t b = b0[l]; b < e; ++b) {
                        const Vec3d d = pos[w0 + l] - pos[b];
                        const double r2 = d.x * d.x + d.y * d.y + d.z * d.z;
                        const bool hit = r2 > 1e-18 && r2 < support2;
                        count[l] += hit;
                        if (fluid[l]) c.candidates++, c.neighbours += hit, c.fluidFluidPairs += hit && b >= nb;
                        if (fluid[l] && hit) held.push_back(b);
                        if (hit && b < nb) boundaryHeld[l] = true;
                    }
                    const int len = b0[l] < e ? int(e - b0[l]) : 0;
                    longest = std::max(longest, len);
                    c.filterLaneWork += len;
                    b0[l] += kChunk;
                }
                c.filterIters += longest;
            }
        };
        // Rows in forEachRowSegment's order (dz outer, dy inner); the own row is the middle one.
        int row = 0;
        for (int dz = -g.reach; dz <= g.reach; ++dz)
            for (int dy = g.twoD ? 0 : -g.reach; dy <= (g.twoD ? 0 : g.reach); ++dy, ++row) {
                std::vector<uint32_t> bb0(kLanes, 0), bb1(kLanes, 0), fb0(kLanes, 0), fb1(kLanes, 0);
                const bool fluidRow = !mirror || row >= ownRow;
                for (int l = 0; l < kLanes; ++l) {
                    int c0 = 0, c1 = 0, w[3] = {0, 0, 0};
                    if (!active[l] || !around[l].segment(g, false, dz, dy, 0, c0, c1, w)) continue;
                    if (fluid[l]) bb0[l] = start[c0], bb1[l] = start[c1];
                    if (fluidRow) fb0[l] = start[nc + c0], fb1[l] = start[nc + c1];
                    if (mirror && row == ownRow) fb0[l] = std::max(fb0[l], uint32_t(w0 + l + 1));
                }
                c.rows++;
                scan(bb0, bb1);
                if (fluidRow) scan(fb0, fb1);
            }
        flush();
    }
    c.warps = double((n - (mirror ? nb : 0) + kLanes - 1) / kLanes);
    return c;
}

}  // namespace coast::sph::model
