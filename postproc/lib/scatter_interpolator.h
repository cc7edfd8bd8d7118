#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "case_blocks.h"
#include "part_snapshot.h"
#include "particle_filter.h"
#include "point_bins.h"
#include "point_interpolator.h"
#include "sph_kernel.h"

namespace coast::post {

// SPH sums at fixed points in one pass over a part's particles: each particle finds the points within a
// kernel support through PointBins and adds its terms to theirs, so no part needs a cell grid or a sort
// of its particles. The terms are PointInterpolator's (same pairs, same values, mass from the type);
// only the order of the sums differs, hence the last bits. Shepard correction only (the linear fit and
// the elevation's bisection query at will: they need PointInterpolator).
class ScatterInterpolator {
public:
    ScatterInterpolator(SphKernel kernel, InterpolationSettings s) : kernel_(kernel), set_(s) {}

    // The points measured; binned again only when they differ from the last ones (moving points).
    void setPoints(const std::vector<std::array<double, 3>>& points);

    // Threads of a measure (default: parallelThreads()); the results are the same bits for any count.
    void setThreads(int threads) { threads_ = threads; }

    // Sums over the particles `filter` keeps, then the values at every point (out is resized). `alongside`,
    // when given, runs as one more task of the same threads, first (the read of the next part: the threads
    // share the cores with it instead of competing with it); its exception is rethrown.
    void measure(const PartSnapshot& snap, const ParticleFilter& filter, const CaseBlocks& blocks,
                 std::vector<PointValues>& out, const std::function<void()>& alongside = {});

    const std::vector<KernelSums>& sums() const { return sums_; }  // of the last measure
    size_t particlesUsed() const { return used_; }                 // particles in some point's sum
    const PointBins& bins() const { return bins_; }

    // The particles are split in this many ranges summed apart and then added in range order: a fixed
    // function of the count, so the sums' bits never depend on the number of threads or their timing.
    static int rangesFor(size_t particles);

private:
    SphKernel kernel_;
    InterpolationSettings set_;
    PointBins bins_;
    bool binned_ = false;
    int threads_ = 0;  // 0: parallelThreads()
    std::vector<KernelSums> partial_;  // ranges × points
    std::vector<KernelSums> sums_;
    std::vector<size_t> usedOfRange_;
    size_t used_ = 0;
};

}  // namespace coast::post
