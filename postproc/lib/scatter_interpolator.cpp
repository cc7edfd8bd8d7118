#include "scatter_interpolator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <utility>

#include "coast/x86_64_v3.h"
#include "large_buffer.h"
#include "parallel_tasks.h"

namespace coast::post {

namespace {

// One range of particles scattered into its own sums, slice after slice, in steps through small buffers: the
// pairs (particle, point) within the support, listed without a branch per candidate (a loop over each particle's
// hits mispredicted its count about once a particle); then the kernel of every pair, in a loop the compiler
// vectorises; then the terms, particle by particle. Kernel: one of SphKernel's formulas, chosen once per range.
template <class Kernel> class RangeScatter {
public:
    RangeScatter(const PartRootInfo& info, const PointBins& bins, const Kernel& kernel, double support,
                 const InterpolationSettings& set, KernelSums* acc)
        : bins_(bins.lookup()), pts_(bins.points().data()), kernel_(kernel), eos_(EquationOfState::of(info)),
          r2_(support * support), massBound_(static_cast<float>(info.massBound)),
          massFluid_(static_cast<float>(info.massFluid)), pressure_(set.pressure), speed_(set.speed), acc_(acc) {}

    size_t used() const { return used_; }  // particles that entered some sum

    // The slice's particles, in order; their terms are all added when it returns (the slice may then go).
    void run(const ParticleSlice& s, const std::function<void(size_t, size_t)>& rest, const ParticleFilter& filter,
             const CaseBlocks& blocks) {
        // A block of particles whose box meets no list is passed over whole: in a Part file's order neighbours
        // follow each other, and most of a part lies far from a few gauges. Only the ids, velocities and
        // densities from the first block a point may see to the last are read (three reads: one per run of such
        // blocks took 7.6 reads a slice on the bench, and a system call costs ~1.5 µs on a virtual machine).
        const size_t nb = (s.count + kBlock - 1) / kBlock;
        bool seen[kSliceBlocks];
        for (size_t b = 0; b < nb; ++b) {
            const size_t m = std::min(kBlock, s.count - b * kBlock);
            double lo[3], hi[3];
            boxOf(&s.pos[3 * b * kBlock], m, lo, hi);
            seen[b] = lo[0] <= hi[0] && lo[1] <= hi[1] && lo[2] <= hi[2] && bins_.anyListIn(lo, hi);
        }
        if (rest) {
            size_t first = 0, last = nb;
            while (first < nb && !seen[first]) ++first;
            while (last > first && !seen[last - 1]) --last;
            if (first < last) rest(first * kBlock, std::min(s.count, last * kBlock));
        }
        slice_ = s;
        BlockLookup lookup(blocks);
        const float massBound = massBound_, massFluid = massFluid_;
        const uint32_t* idp = s.idp;
        const double* pos = s.pos;
        const bool byBlock = filter.decidesByBlock();
        uint32_t runFirst = 0, runCount = 0;  // ids sharing the decision below (none yet)
        bool runKeep = false;
        float runMass = 0;
        uint32_t cell[kBlock];
        for (size_t b0 = 0; b0 < s.count; b0 += kBlock) {
            if (!seen[b0 / kBlock]) continue;
            const size_t m = std::min(kBlock, s.count - b0);
            const double* bp = &pos[3 * b0];
            bins_.cells(bp, m, cell);
            for (size_t j = 0; j < m; ++j) {
                const size_t i = b0 + j;  // in the slice
                const double* p = &bp[3 * j];
                const auto near = bins_.listOf(cell[j]);
                if (near.empty()) continue;  // a particle far from every point: one lookup
                // The filter's decision and the mass, asked once per block of ids (a type and mk) where they can be.
                const uint32_t id = idp[i];
                if (!(id - runFirst < runCount)) {
                    runKeep = filter.keeps(lookup, id, p);
                    runMass = isBoundary(lookup.typeOf(id)) ? massBound : massFluid;
                    if (byBlock) lookup.runOf(id, runFirst, runCount);
                }
                if (!runKeep) continue;
                const double px = p[0], py = p[1], pz = p[2];
                const uint32_t* list = near.data();
                for (size_t left = near.size(); left > 0;) {  // in pieces: a list may be long (dense points)
                    const size_t take = std::min(left, kHits);
                    if (hits_ + take > kHits || particles_ == kParticles) flush();
                    const size_t h0 = hits_;
                    size_t h = h0;
                    for (size_t c = 0; c < take; ++c) {
                        const uint32_t q = list[c];
                        const double dx = px - pts_[q][0], dy = py - pts_[q][1], dz = pz - pts_[q][2];
                        const double d2 = dx * dx + dy * dy + dz * dz;
                        point_[h] = q;
                        d2_[h] = d2;
                        h += d2 < r2_;
                    }
                    list += take;
                    left -= take;
                    if (h == h0) continue;
                    particle_[particles_] = static_cast<uint32_t>(i);
                    mass_[particles_] = runMass;
                    end_[particles_++] = static_cast<uint32_t>(h);
                    hits_ = h;
                }
            }
        }
        flush();
    }

private:
    // The box of m positions (3 coordinates each), NaN left out (its list is empty: the comparisons are
    // false). Two positions are three pairs of doubles, (x0 y0) (z0 x1) (y1 z1), taken as vectors of two.
    static void boxOf(const double* p, size_t m, double lo[3], double hi[3]) {
        typedef double Pair __attribute__((vector_size(16)));
        Pair l[3], h[3];
        for (int v = 0; v < 3; ++v) l[v] = Pair{HUGE_VAL, HUGE_VAL}, h[v] = Pair{-HUGE_VAL, -HUGE_VAL};
        size_t j = 0;
        for (; j + 2 <= m; j += 2)
            for (int v = 0; v < 3; ++v) {
                Pair x;
                std::memcpy(&x, p + 3 * j + 2 * v, sizeof x);
                l[v] = x < l[v] ? x : l[v];
                h[v] = x > h[v] ? x : h[v];
            }
        auto lower = [](double a, double b) { return b < a ? b : a; };
        auto upper = [](double a, double b) { return b > a ? b : a; };
        lo[0] = lower(l[0][0], l[1][1]), lo[1] = lower(l[0][1], l[2][0]), lo[2] = lower(l[1][0], l[2][1]);
        hi[0] = upper(h[0][0], h[1][1]), hi[1] = upper(h[0][1], h[2][0]), hi[2] = upper(h[1][0], h[2][1]);
        for (; j < m; ++j)
            for (int k = 0; k < 3; ++k) lo[k] = lower(lo[k], p[3 * j + k]), hi[k] = upper(hi[k], p[3 * j + k]);
    }

    static constexpr size_t kBlock = 256, kHits = 1024, kParticles = 256;
    static constexpr size_t kSliceBlocks = ScatterInterpolator::kSliceParticles / kBlock;
    static_assert(ScatterInterpolator::kSliceParticles % kBlock == 0);

    void flush() {
        const Kernel kernel = kernel_;
        const size_t hits = hits_, particles = particles_;
        const double* __restrict d2 = d2_;
        double* __restrict w = w_;
        for (size_t h = 0; h < hits; ++h) w[h] = kernel.w(std::sqrt(d2[h]));
        // Each particle's values once (a long list's pieces repeat a particle: the same values again).
        const float* rhop = slice_.rhop;
        const float* vel = slice_.vel;
        for (size_t k = 0; k < particles; ++k) {
            const size_t i = particle_[k];
            rho_[k] = rhop[i];
            for (int c = 0; c < 3; ++c) v_[c][k] = vel[3 * i + c];
            used_ += slice_.first + i != last_;
            last_ = slice_.first + i;
        }
        // The square roots and divisions in vectors (with the slice in cache they were the loop's cost).
        {
            const float *__restrict vx = v_[0], *__restrict vy = v_[1], *__restrict vz = v_[2];
            const float *__restrict mass = mass_, *__restrict rho = rho_;
            double *__restrict speed = speedOf_, *__restrict volume = volume_;
            for (size_t k = 0; k < particles; ++k) volume[k] = double(mass[k]) / double(rho[k]);  // m / ρ, for all its hits
            if (speed_)
                for (size_t k = 0; k < particles; ++k)
                    speed[k] = std::sqrt(double(vx[k]) * vx[k] + double(vy[k]) * vy[k] + double(vz[k]) * vz[k]);
        }
        if (pressure_) eos_.pressures(rho_, particles, press_);
        size_t h = 0;
        for (size_t k = 0; k < particles; ++k) {
            // KernelSums::add, as the gather path (mass stored as a float there too).
            const float* v = &vel[3 * size_t(particle_[k])];
            const double volume = volume_[k], speed = speed_ ? speedOf_[k] : 0.0, rho = rho_[k];
            const double press = pressure_ ? double(press_[k]) : 0.0;
            for (const size_t e = end_[k]; h < e; ++h)
                acc_[point_[h]].add(volume, w[h], v, speed, rho, press, speed_, pressure_);
        }
        hits_ = particles_ = 0;
    }

    // Copies, so that the stores into the sums are not taken to alias them.
    const PointBins::Lookup bins_;
    const std::array<double, 3>* pts_;
    const Kernel kernel_;
    const EquationOfState eos_;
    const double r2_;
    const float massBound_, massFluid_;
    const bool pressure_, speed_;
    KernelSums* acc_;
    ParticleSlice slice_;  // of the particles buffered (indices into it)
    size_t hits_ = 0, particles_ = 0, used_ = 0;
    size_t last_ = SIZE_MAX;  // the last particle counted in used_, as an index in the part
    uint32_t point_[kHits];  // per hit
    double d2_[kHits], w_[kHits];
    uint32_t particle_[kParticles], end_[kParticles];  // per particle with hits: index, end of its hits
    float mass_[kParticles], rho_[kParticles], press_[kParticles];
    double speedOf_[kParticles], volume_[kParticles];
    float v_[3][kParticles];  // velocity components
};

template <class Kernel>
size_t scatterSlices(const PartRootInfo& info, const PointBins& bins, const Kernel& kernel, double support,
                     const InterpolationSettings& set, const ParticleFilter& filter, const CaseBlocks& blocks,
                     size_t i0, size_t i1, const SliceSource& slice, KernelSums* acc) {
    RangeScatter scatter(info, bins, kernel, support, set, acc);
    constexpr size_t step = ScatterInterpolator::kSliceParticles;
    for (size_t c0 = i0; c0 < i1; c0 += step)
        scatter.run(slice.positions(c0, std::min(i1, c0 + step)), slice.rest, filter, blocks);
    return scatter.used();
}

template <class... A> size_t scatterRangeOf(const SphKernel& kernel, const PartRootInfo& info, const PointBins& bins,
                                            const InterpolationSettings& set, A&&... rest) {
    if (kernel.kind() == KernelKind::Wendland)
        return scatterSlices(info, bins, kernel.wendland(), kernel.support(), set, std::forward<A>(rest)...);
    return scatterSlices(info, bins, kernel.cubic(), kernel.support(), set, std::forward<A>(rest)...);
}

// One range's scatter, slice after slice, compiled twice (coast/x86_64_v3.h): for x86-64-v3 (AVX2: the cells,
// boxes and kernels in vectors twice as wide; 10% less time on the bench's part) and for any x86-64. Neither
// contracts a multiply and an add into one (-ffp-contract=off for this file): both give the same bits. Returns
// the particles that entered some sum.
#ifdef COAST_X86_64_V3
COAST_X86_64_V3_COPY size_t scatterRangeV3(const SphKernel& kernel, const PartRootInfo& info, const PointBins& bins,
                                           const InterpolationSettings& set, const ParticleFilter& filter,
                                           const CaseBlocks& blocks, size_t i0, size_t i1, const SliceSource& slice,
                                           KernelSums* acc) {
    return scatterRangeOf(kernel, info, bins, set, filter, blocks, i0, i1, slice, acc);
}
#endif

__attribute__((flatten)) size_t scatterRange(bool wide, const SphKernel& kernel, const PartRootInfo& info,
                                             const PointBins& bins, const InterpolationSettings& set,
                                             const ParticleFilter& filter, const CaseBlocks& blocks, size_t i0,
                                             size_t i1, const SliceSource& slice, KernelSums* acc) {
#ifdef COAST_X86_64_V3
    if (wide && hasX86_64V3()) return scatterRangeV3(kernel, info, bins, set, filter, blocks, i0, i1, slice, acc);
#endif
    return scatterRangeOf(kernel, info, bins, set, filter, blocks, i0, i1, slice, acc);
}

}  // namespace

bool ScatterInterpolator::hasWideVectors() { return hasX86_64V3(); }

void ScatterInterpolator::setPoints(const std::vector<std::array<double, 3>>& points) {
    if (binned_ && points == bins_.points()) return;
    bins_.build(points, kernel_.support());
    binned_ = true;
}

int ScatterInterpolator::rangesFor(size_t particles) {
    // Enough ranges that both threads stay busy to the end of a part (each range reads and sums its own
    // particles), few enough that the ranges' sums (ranges × points) stay cheap to clear and add.
    constexpr size_t kParticlesPerRange = 131072;
    return static_cast<int>(std::clamp<size_t>(particles / kParticlesPerRange, 1, 16));
}

// Buffers for one slice of a Part file, reused from part to part: a task takes one, and gives it back.
struct ScatterInterpolator::SliceBuffers {
    size_t first = 0;  // the part's particle at index 0
    std::vector<uint32_t> idp;
    std::vector<double> pos;
    std::vector<float> vel, rhop;
};

struct ScatterInterpolator::SlicePool {
    std::mutex mutex;
    std::vector<std::unique_ptr<SliceBuffers>> spare;
};

ScatterInterpolator::ScatterInterpolator(SphKernel kernel, InterpolationSettings s)
    : kernel_(kernel), set_(s), pool_(std::make_unique<SlicePool>()) {}
ScatterInterpolator::~ScatterInterpolator() = default;

void ScatterInterpolator::measure(const PartSnapshot& snap, const ParticleFilter& filter, const CaseBlocks& blocks,
                                  std::vector<PointValues>& out, const std::function<void()>& alongside) {
    sumRanges(snap.info, snap.size(), nullptr, [&](SliceBuffers*) {
        return SliceSource{[&](size_t c0, size_t c1) {
                               const size_t m = c1 - c0;
                               return ParticleSlice{c0, m, &snap.idp[c0], &snap.pos[3 * c0], &snap.vel[3 * c0],
                                                    &snap.rhop[c0]};
                           },
                           {}};
    }, filter, blocks, out, alongside);
}

void ScatterInterpolator::measure(const OpenPartFile& part, const ParticleFilter& filter, const CaseBlocks& blocks,
                                  std::vector<PointValues>& out, const std::function<void()>& alongside) {
    const PartDataFile& f = part.file;
    sumRanges(part.info, part.size(), pool_.get(), [&](SliceBuffers* b) {
        return SliceSource{[&f, b](size_t c0, size_t c1) {
                               const size_t m = c1 - c0;  // at most kSliceParticles: the buffers never grow past it
                               b->first = c0;
                               b->idp.resize(m), b->pos.resize(3 * m), b->vel.resize(3 * m), b->rhop.resize(m);
                               f.readPos(std::span<double>(b->pos), c0);
                               return ParticleSlice{c0, m, b->idp.data(), b->pos.data(), b->vel.data(), b->rhop.data()};
                           },
                           [&f, b](size_t j0, size_t j1) {
                               const size_t m = j1 - j0;
                               f.readIdp(std::span<uint32_t>(&b->idp[j0], m), b->first + j0);
                               f.readVel(std::span<float>(&b->vel[3 * j0], 3 * m), b->first + j0);
                               f.readRhop(std::span<float>(&b->rhop[j0], m), b->first + j0);
                           }};
    }, filter, blocks, out, alongside);
}

void ScatterInterpolator::sumRanges(const PartRootInfo& info, size_t n, SlicePool* pool,
                                    const std::function<SliceSource(SliceBuffers*)>& source,
                                    const ParticleFilter& filter, const CaseBlocks& blocks, std::vector<PointValues>& out,
                                    const std::function<void()>& alongside) {
    const size_t np = bins_.points().size();
    const int ranges = rangesFor(n);
    resizeLarge(partial_, size_t(ranges) * np);  // each range clears its own
    usedOfRange_.assign(size_t(ranges), 0);
    const int first = alongside ? 1 : 0;  // task 0: alongside, taken first
    const int tasks = (np > 0 ? ranges : 0) + first;
    runTasks(tasks, threads_ > 0 ? threads_ : parallelThreads(), [&](int t) {
        if (t < first) return alongside();
        const int r = t - first;
        KernelSums* acc = &partial_[size_t(r) * np];
        std::fill(acc, acc + np, KernelSums{});  // by the thread that sums into them
        const size_t i0 = n * size_t(r) / size_t(ranges), i1 = n * size_t(r + 1) / size_t(ranges);
        std::unique_ptr<SliceBuffers> buffers;  // the pool's, or new
        if (pool) {
            const std::lock_guard<std::mutex> lock(pool->mutex);
            if (!pool->spare.empty()) buffers = std::move(pool->spare.back()), pool->spare.pop_back();
        }
        if (pool && !buffers) buffers = std::make_unique<SliceBuffers>();
        usedOfRange_[size_t(r)] =
            scatterRange(wide_, kernel_, info, bins_, set_, filter, blocks, i0, i1, source(buffers.get()), acc);
        if (pool) {  // back for the next range or part (after a read error they are freed, and the tool stops)
            const std::lock_guard<std::mutex> lock(pool->mutex);
            pool->spare.push_back(std::move(buffers));
        }
    });
    // The ranges' sums added in range order (the same bits whatever ran where), on all threads by points.
    sums_.assign(np, KernelSums{});
    out.resize(np);
    const int pieces = np > 0 ? 2 * (threads_ > 0 ? threads_ : parallelThreads()) : 0;
    runTasks(pieces, threads_ > 0 ? threads_ : parallelThreads(), [&](int piece) {
        const size_t q0 = np * size_t(piece) / size_t(pieces), q1 = np * size_t(piece + 1) / size_t(pieces);
        for (int r = 0; r < ranges; ++r) {
            const KernelSums* acc = &partial_[size_t(r) * np];
            for (size_t q = q0; q < q1; ++q) {
                KernelSums& s = sums_[q];
                const KernelSums& a = acc[q];
                s.kernelSum += a.kernelSum;
                for (int k = 0; k < 3; ++k) s.vel[k] += a.vel[k];
                s.velMag += a.velMag;
                s.rhop += a.rhop;
                s.press += a.press;
                s.neighbours += a.neighbours;
            }
        }
        for (size_t q = q0; q < q1; ++q) out[q] = shepardValues(sums_[q], set_);
    });
    used_ = 0;
    for (size_t u : usedOfRange_) used_ += u;
}

}  // namespace coast::post
