#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "case_blocks.h"
#include "part_snapshot.h"
#include "particle_filter.h"
#include "point_bins.h"
#include "point_interpolator.h"
#include "sph_kernel.h"

namespace coast::post {

// Particles first … first + count − 1 of a part, where they lie: a snapshot's arrays, or a slice read into buffers.
struct ParticleSlice {
    size_t first = 0, count = 0;
    const uint32_t* idp = nullptr;
    const double* pos = nullptr;  // 3 per particle
    const float* vel = nullptr;   // 3 per particle
    const float* rhop = nullptr;
};

// Where a range's slices come from: `positions` gives the slice [c0, c1) with at least its positions; `rest`, where
// given, then reads the other arrays of its particles [j0, j1) (in the slice): only those of blocks a point may see.
struct SliceSource {
    std::function<ParticleSlice(size_t c0, size_t c1)> positions;
    std::function<void(size_t j0, size_t j1)> rest;
};

// SPH sums at fixed points in one pass over a part's particles: each particle finds the points within a
// kernel support through PointBins and adds its terms to theirs, so no part needs a cell grid or a sort
// of its particles. The terms are PointInterpolator's (same pairs, same values, mass from the type);
// only the order of the sums differs, hence the last bits. Shepard correction only (the linear fit and
// the elevation's bisection query at will: they need PointInterpolator).
class ScatterInterpolator {
public:
    ScatterInterpolator(SphKernel kernel, InterpolationSettings s);
    ~ScatterInterpolator();

    // The points measured; binned again only when they differ from the last ones (moving points).
    void setPoints(const std::vector<std::array<double, 3>>& points);

    // Threads of a measure (default: parallelThreads()); the results are the same bits for any count.
    void setThreads(int threads) { threads_ = threads; }
    // The loop for x86-64-v3 (AVX2) where the CPU has it (default), or the one for any x86-64: the same bits.
    void setWideVectors(bool allowed) { wide_ = allowed; }
    // Whether this CPU runs the x86-64-v3 loop when allowed.
    static bool hasWideVectors();

    // Sums over the particles `filter` keeps, then the values at every point (out is resized). `alongside`,
    // when given, runs as one more task of the same threads, first (the read of the next part: the threads
    // share the cores with it instead of competing with it); its exception is rethrown.
    void measure(const PartSnapshot& snap, const ParticleFilter& filter, const CaseBlocks& blocks,
                 std::vector<PointValues>& out, const std::function<void()>& alongside = {});
    // The same sums, bit for bit, over a Part file read slice by slice (kSliceParticles) by the thread that sums
    // them into buffers small enough to stay in its cache: the part is never whole in memory, so its bytes cross
    // memory once (from the page cache) instead of three times (copied out, written, read again), and no
    // part-sized buffer is ever faulted in. Read errors are thrown from here.
    void measure(const OpenPartFile& part, const ParticleFilter& filter, const CaseBlocks& blocks,
                 std::vector<PointValues>& out, const std::function<void()>& alongside = {});
    static constexpr size_t kSliceParticles = 16384;  // 704 KB of buffers with Posd

    const std::vector<KernelSums>& sums() const { return sums_; }  // of the last measure
    size_t particlesUsed() const { return used_; }                 // particles in some point's sum
    const PointBins& bins() const { return bins_; }

    // The particles are split in this many ranges summed apart and then added in range order: a fixed
    // function of the count, so the sums' bits never depend on the number of threads or their timing.
    static int rangesFor(size_t particles);

private:
    struct SliceBuffers;
    struct SlicePool;
    void sumRanges(const PartRootInfo& info, size_t n, SlicePool* pool,
                   const std::function<SliceSource(SliceBuffers*)>& source,
                   const ParticleFilter& filter, const CaseBlocks& blocks, std::vector<PointValues>& out,
                   const std::function<void()>& alongside);
    SphKernel kernel_;
    InterpolationSettings set_;
    PointBins bins_;
    bool binned_ = false;
    int threads_ = 0;  // 0: parallelThreads()
    bool wide_ = true;
    std::vector<KernelSums> partial_;  // ranges × points
    std::vector<KernelSums> sums_;
    std::vector<size_t> usedOfRange_;
    size_t used_ = 0;
    std::unique_ptr<SlicePool> pool_;
};

}  // namespace coast::post
