#include "scatter_interpolator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "large_buffer.h"
#include "parallel_tasks.h"

namespace coast::post {

namespace {

// One range of particles scattered into its own sums, in steps through small buffers: the pairs (particle,
// point) within the support, listed without a branch per candidate (a loop over each particle's hits
// mispredicted its count about once a particle); then the kernel of every pair, in a loop the compiler
// vectorises; then the terms, particle by particle. Kernel: one of SphKernel's formulas, chosen once per range.
template <class Kernel> class RangeScatter {
public:
    RangeScatter(const PartSnapshot& snap, const PointBins& bins, const Kernel& kernel, double support, bool pressure,
                 KernelSums* acc)
        : bins_(bins.lookup()), pts_(bins.points().data()), kernel_(kernel), eos_(EquationOfState::of(snap.info)),
          r2_(support * support), vel_(snap.vel.data()), rhop_(snap.rhop.data()), pressure_(pressure),
          acc_(acc) {}

    // Returns the number of particles that entered some sum.
    size_t run(const PartSnapshot& snap, const ParticleFilter& filter, const CaseBlocks& blocks, size_t i0, size_t i1) {
        BlockLookup lookup(blocks);
        const float massBound = static_cast<float>(snap.info.massBound), massFluid = static_cast<float>(snap.info.massFluid);
        const uint32_t* idp = snap.idp.data();
        const double* pos = snap.pos.data();
        const bool byBlock = filter.decidesByBlock();
        uint32_t runFirst = 0, runCount = 0;  // ids sharing the decision below (none yet)
        bool runKeep = false;
        float runMass = 0;
        uint32_t cell[kBlock];
        for (size_t b0 = i0; b0 < i1; b0 += kBlock) {
            // A block of particles whose box meets no list is passed over whole: in a Part file's order
            // neighbours follow each other, and most of a part lies far from a few gauges.
            const size_t m = std::min(kBlock, i1 - b0);
            const double* bp = &pos[3 * b0];
            double lo[3], hi[3];
            boxOf(bp, m, lo, hi);
            if (!(lo[0] <= hi[0] && lo[1] <= hi[1] && lo[2] <= hi[2]) || !bins_.anyListIn(lo, hi)) continue;
            bins_.cells(bp, m, cell);
            for (size_t j = 0; j < m; ++j) {
                const size_t i = b0 + j;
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
        return used_;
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

    void flush() {
        const Kernel kernel = kernel_;
        const size_t hits = hits_, particles = particles_;
        const double* __restrict d2 = d2_;
        double* __restrict w = w_;
        for (size_t h = 0; h < hits; ++h) w[h] = kernel.w(std::sqrt(d2[h]));
        // Each particle's values once (a long list's pieces repeat a particle: the same values again).
        for (size_t k = 0; k < particles; ++k) {
            const size_t i = particle_[k];
            rho_[k] = rhop_[i];
            const float* v = &vel_[3 * i];
            speed_[k] = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
            volume_[k] = double(mass_[k]) / double(rho_[k]);  // m / ρ, the same for all its hits
            used_ += i != last_;
            last_ = i;
        }
        if (pressure_) eos_.pressures(rho_, particles, press_);
        size_t h = 0;
        for (size_t k = 0; k < particles; ++k) {
            // KernelSums::add, as the gather path (mass stored as a float there too).
            const float* v = &vel_[3 * size_t(particle_[k])];
            const double m = mass_[k], volume = volume_[k], speed = speed_[k], rho = rho_[k];
            const double press = pressure_ ? double(press_[k]) : 0.0;
            for (const size_t e = end_[k]; h < e; ++h) acc_[point_[h]].add(m, volume, w[h], v, speed, rho, press, pressure_);
        }
        hits_ = particles_ = 0;
    }

    // Copies, so that the stores into the sums are not taken to alias them.
    const PointBins::Lookup bins_;
    const std::array<double, 3>* pts_;
    const Kernel kernel_;
    const EquationOfState eos_;
    const double r2_;
    const float* vel_;
    const float* rhop_;
    const bool pressure_;
    KernelSums* acc_;
    size_t hits_ = 0, particles_ = 0, used_ = 0, last_ = SIZE_MAX;  // last_: the last particle counted in used_
    uint32_t point_[kHits];  // per hit
    double d2_[kHits], w_[kHits];
    uint32_t particle_[kParticles], end_[kParticles];  // per particle with hits: index, end of its hits
    float mass_[kParticles], rho_[kParticles], press_[kParticles];
    double speed_[kParticles], volume_[kParticles];
};

// One range's scatter, compiled twice: for x86-64-v3 (AVX2: the cells, boxes and kernels in vectors twice as wide;
// 14% less time on the bench's part) and for any x86-64, the loader picking one by the CPU. Everything it calls
// is inlined into each copy (flatten), and no copy contracts a multiply and an add into one (-ffp-contract=off
// for this file): both give the same bits.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("arch=x86-64-v3", "default"), flatten))
#endif
size_t scatterRange(const PartSnapshot& snap, const PointBins& bins, const SphKernel& kernel, bool pressure,
                    const ParticleFilter& filter, const CaseBlocks& blocks, size_t i0, size_t i1, KernelSums* acc) {
    if (kernel.kind() == KernelKind::Wendland) {
        RangeScatter scatter(snap, bins, kernel.wendland(), kernel.support(), pressure, acc);
        return scatter.run(snap, filter, blocks, i0, i1);
    }
    RangeScatter scatter(snap, bins, kernel.cubic(), kernel.support(), pressure, acc);
    return scatter.run(snap, filter, blocks, i0, i1);
}

}  // namespace

void ScatterInterpolator::setPoints(const std::vector<std::array<double, 3>>& points) {
    if (binned_ && points == bins_.points()) return;
    bins_.build(points, kernel_.support());
    binned_ = true;
}

int ScatterInterpolator::rangesFor(size_t particles) {
    // Enough ranges that both threads stay busy around the read of the next part (one task of ~half a
    // part's time), few enough that the ranges' sums (ranges × points) stay cheap to clear and add.
    constexpr size_t kParticlesPerRange = 131072;
    return static_cast<int>(std::clamp<size_t>(particles / kParticlesPerRange, 1, 16));
}

void ScatterInterpolator::measure(const PartSnapshot& snap, const ParticleFilter& filter, const CaseBlocks& blocks,
                                  std::vector<PointValues>& out, const std::function<void()>& alongside) {
    const size_t np = bins_.points().size(), n = snap.size();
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
        usedOfRange_[size_t(r)] = scatterRange(snap, bins_, kernel_, set_.pressure, filter, blocks, i0, i1, acc);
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
                s.massSum += a.massSum;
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
