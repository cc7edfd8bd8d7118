// CUDA backend: the physics headers of sphcore/physics launched as kernels over device arrays.
// Data stays on the GPU; the host state is refreshed only for output and exclusions.
#include <cub/device/device_radix_sort.cuh>
#include <cuda_runtime.h>

#include <cmath>
#include <optional>
#include <type_traits>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "../physics/rigid_motion.h"
#include "../physics/shepard_filter.h"
#include "../physics/sps_turbulence.h"
#include "../solver/neighbour_visit.h"
#include "../physics/time_integration.h"
#include "../solver/backend.h"
#include "../solver/cell_grid.h"
#include "../solver/gpu_backend_factory.h"
#include "../solver/interaction_dispatch.h"

namespace coast::sph {

namespace {

void check(cudaError_t e, const char* what) {
    if (e != cudaSuccess) throw std::runtime_error(std::string("CUDA error in ") + what + ": " + cudaGetErrorString(e));
}
#define CK(x) check((x), #x)
#define CK_LAUNCH(name) check(cudaGetLastError(), name)

constexpr int kBlock = 128;
inline int blocks(size_t n) { return int((n + kBlock - 1) / kBlock); }

// Non-negative floats order like their bit patterns, so atomicMax on the bits is a float max.
__device__ void atomicMaxPositive(float* addr, float v) {
    if (v > 0.f) atomicMax(reinterpret_cast<int*>(addr), __float_as_int(v));
}

__device__ float blockMax(float v) {
    for (int o = 16; o > 0; o >>= 1) v = fmaxf(v, __shfl_down_sync(0xffffffffu, v, o));
    __shared__ float warpMax[kBlock / 32];
    int lane = threadIdx.x & 31, warp = threadIdx.x >> 5;
    if (lane == 0) warpMax[warp] = v;
    __syncthreads();
    if (warp == 0) {
        v = lane < kBlock / 32 ? warpMax[lane] : 0.f;
        for (int o = 16; o > 0; o >>= 1) v = fmaxf(v, __shfl_down_sync(0xffffffffu, v, o));
    }
    return v;
}

__global__ void cellKeys(CellGrid g, const Vec3d* pos, uint32_t n, uint32_t nb, uint32_t* key, uint32_t* index) {
    uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= n) return;
    int cx, cy, cz;
    g.cellCoords(pos[i], cx, cy, cz);
    // Boundary keys first: the sort keeps boundaries in [0, nb) and fluid after them.
    key[i] = uint32_t(g.cellIndex(cx, cy, cz)) + (i >= nb ? uint32_t(g.cellCount()) : 0u);
    index[i] = i;
}

// start[k] = first sorted position whose key is >= k, for k in [0, 2 nc]. Each block first bounds the positions of
// its 128 keys with two searches over all keys; its threads then search only that stretch, which sits in L1.
__device__ uint32_t lowerBound(const uint32_t* key, uint32_t k, uint32_t lo, uint32_t hi) {
    while (lo < hi) {
        const uint32_t mid = (lo + hi) >> 1;
        if (key[mid] < k) lo = mid + 1;
        else hi = mid;
    }
    return lo;
}

__global__ void cellStarts(const uint32_t* key, uint32_t n, uint32_t nkeys, uint32_t* start) {
    __shared__ uint32_t stretch[2];
    const uint32_t k0 = blockIdx.x * blockDim.x;
    if (threadIdx.x < 2) stretch[threadIdx.x] = lowerBound(key, k0 + threadIdx.x * blockDim.x, 0, n);
    __syncthreads();
    const uint32_t k = k0 + threadIdx.x;
    if (k <= nkeys) start[k] = lowerBound(key, k, stretch[0], stretch[1]);
}

// The cell sort's gather of every per-particle array into the new order, fused with packing what the neighbour
// loop reads into 16-byte words: position relative to the domain corner in float (the double master copy stays
// for integration) with density, and velocity with pressure. One launch and one read of each array.
struct SortGather {
    const uint32_t* index;
    uint32_t n;
    const uint32_t* idp; uint32_t* idpOut;
    const Vec3d* pos; Vec3d* posOut;
    const Vec3d* posPre; Vec3d* posPreOut;  // null for Verlet, which never reads them
    const Vec3f* vel; Vec3f* velOut;
    const Vec3f* velPre; Vec3f* velPreOut;
    const float* rho; float* rhoOut;
    const float* rhoPre; float* rhoPreOut;
    float4* posRho;
    float4* velPress;
    Vec3d origin;
    TaitEos eos;
};

__global__ void gatherAndPack(SortGather g) {
    const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= g.n) return;
    const uint32_t j = g.index[i];
    const Vec3d q = g.pos[j];
    const Vec3f v = g.vel[j];
    const float r = g.rho[j];
    g.idpOut[i] = g.idp[j];
    g.posOut[i] = q;
    if (g.posPre) g.posPreOut[i] = g.posPre[j];
    g.velOut[i] = v;
    g.velPreOut[i] = g.velPre[j];
    g.rhoOut[i] = r;
    g.rhoPreOut[i] = g.rhoPre[j];
    g.posRho[i] = make_float4(float(q.x - g.origin.x), float(q.y - g.origin.y), float(q.z - g.origin.z), r);
    g.velPress[i] = make_float4(v.x, v.y, v.z, g.eos.pressure(r));
}

struct DeviceView {
    uint32_t n, nb;
    const Vec3d* pos;
    const Vec3f* vel;
    const float* rho;
    const uint32_t* start;
    CellGrid grid;
    float massBound, massFluid;
    Vec3f gravity;
};

// Which periodic images a traversal looks at, fixed per kernel: none (no periodic axis), rows wrapped by whole
// periods (aligned periodic sides) or the domain's shifted copies (periodic sides with increments).
enum class Images { None, Whole, Shifted };

// The shift of each of the 3^3 periodic images (index (wx+1) + 3 (wy+1) + 9 (wz+1); 13 is the particle itself):
// whole periods for Images::Whole, the copies' translations for Images::Shifted.
struct ImageShifts {
    float x[27], y[27], z[27];
};

constexpr uint32_t kFullWarp = 0xffffffffu;
// Measured on an H100 (bench/RESULTS.md): 48 hits of 32-candidate chunks keep the dam-break kernel at 64 registers
// and 24 KB of shared memory per block, 8 blocks per multiprocessor; 64 or 80 hits cost registers and blocks.
constexpr int kChunk = 32;         // candidates filtered between two checks of the hit lists
constexpr int kHitCapacity = 48;   // neighbours a lane holds before the warp evaluates them together
constexpr int kImageBits = 27;     // a hit is its neighbour's index, with the image in the bits above
constexpr uint32_t kIndexMask = (1u << kImageBits) - 1;
using HitBuffer = uint32_t[kHitCapacity][kBlock];

// Calls pair(b, posRho[b], dr, r2, bIsBoundary) for every neighbour b of particle a within the support. The 32
// lanes of a warp walk the same sequence of cell rows (a row the support misses is empty for that lane), filter
// candidates into their own columns of `hits`, and evaluate the hits together once any lane's column is
// nearly full: the pair physics then runs with nearly every lane busy, whatever the rows each lane's hits came
// from. Every lane of the warp must call this (inactive ones with active = false).
template <Images kImages, class Pair>
__device__ void forEachNeighbour(const DeviceView& v, const float4* __restrict__ posRho, bool active, const Vec3d& p,
                                 float4 pa4, bool withBoundary, float support2, const ImageShifts& shifts,
                                 HitBuffer& hits, Pair&& pair) {
    const uint32_t nc = uint32_t(v.grid.cellCount()), t = threadIdx.x;
    int count = 0;
    auto flush = [&]() {
        for (int k = 0; k < count; ++k) {
            const uint32_t e = hits[k][t];
            uint32_t b = e;
            float ax = pa4.x, ay = pa4.y, az = pa4.z;
            if constexpr (kImages != Images::None) {
                b = e & kIndexMask;
                const uint32_t image = e >> kImageBits;
                ax -= shifts.x[image], ay -= shifts.y[image], az -= shifts.z[image];
            }
            const float4 pb = posRho[b];
            const Vec3f dr{ax - pb.x, ay - pb.y, az - pb.z};
            pair(b, pb, dr, norm2(dr), b < v.nb);
        }
        count = 0;
    };
    auto scan = [&](uint32_t b0, uint32_t b1, uint32_t image) {
        float ax = pa4.x, ay = pa4.y, az = pa4.z;
        if constexpr (kImages != Images::None) ax -= shifts.x[image], ay -= shifts.y[image], az -= shifts.z[image];
        const uint32_t tag = kImages != Images::None ? image << kImageBits : 0u;
        for (uint32_t c0 = b0; __any_sync(kFullWarp, c0 < b1); c0 += kChunk) {
            if (__any_sync(kFullWarp, count > kHitCapacity - kChunk)) flush();
            const uint32_t c1 = min(c0 + uint32_t(kChunk), b1);
            for (uint32_t b = c0; b < c1; ++b) {
                const float4 pb = posRho[b];
                const float dx = ax - pb.x, dy = ay - pb.y, dz = az - pb.z;
                const float r2 = dx * dx + dy * dy + dz * dz;
                if (r2 < support2 && r2 >= 1e-18f) hits[count++][t] = b | tag;
            }
        }
    };
    auto rows = [&](const Vec3d& q, bool wrap, bool reachable, uint32_t copy) {
        forEachRowSegment(v.grid, RowSegments::around(v.grid, q), wrap, [&](bool ok, int c0, int c1, const int* w) {
            const uint32_t image = wrap ? uint32_t((w[0] + 1) + 3 * (w[1] + 1) + 9 * (w[2] + 1)) : copy;
            uint32_t bb0 = 0, bb1 = 0, fb0 = 0, fb1 = 0;
            if (ok && reachable) {
                if (withBoundary) bb0 = v.start[c0], bb1 = v.start[c1];
                fb0 = v.start[nc + c0], fb1 = v.start[nc + c1];
            }
            scan(bb0, bb1, image);
            scan(fb0, fb1, image);
        });
    };
    if constexpr (kImages == Images::Shifted) {
        forEachShiftedCopy(v.grid, p, [&](const Vec3d& q, const Vec3d&, int copy, bool reachable) {
            rows(q, false, active && reachable, uint32_t(copy));
        });
    } else {
        rows(p, true, active, 13u);
    }
    flush();
}

// Laminar+SPS in the force pass: each particle's T = tau/rho of the previous evaluation in the current order
// (zero for boundaries), and where each fluid particle's next stress is kept, by particle id.
struct SpsView {
    SpsTurbulence sps;
    const SymTensor* tau;
    SymTensor* tauById;
    const uint32_t* idp;
};

// One thread per particle gathers from its neighbours; with kSps the SPS stress divergence and strain rate
// come from the same traversal. Every lane runs the traversal (see forEachNeighbour), so none returns early.
template <class In, bool kSps, Images kImages>
__global__ void __launch_bounds__(kBlock) interact(In in, DeviceView v, const float4* __restrict__ posRho,
                                                   const float4* __restrict__ velPress, Vec3f* ace, float* arho,
                                                   float* stats, SpsView turbulence, ImageShifts shifts) {
    __shared__ HitBuffer hits;
    const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    const bool active = i < v.n;
    const uint32_t a = active ? i : 0;
    float myAce = 0.f, myVisc = 0.f, myVel = 0.f;
    const bool aFluid = active && a >= v.nb;
    const float4 pa4 = posRho[a], va4 = velPress[a];
    const Vec3f va{va4.x, va4.y, va4.z};
    const float rhoA = pa4.w, pA = va4.w;
    const FluidSelf self = in.self(rhoA, pA);
    InteractionSums sum;
    SpsPairSums turb;
    if constexpr (kSps)
        if (aFluid) turb.taOverRho = scaled(turbulence.tau[a], self.invRho);
    forEachNeighbour<kImages>(v, posRho, active, v.pos[a], pa4, aFluid, in.support2, shifts, hits,
                              [&](uint32_t b, float4 pb, Vec3f dr, float r2, bool bound) {
        const float4 vb = velPress[b];
        const Vec3f dv{va.x - vb.x, va.y - vb.y, va.z - vb.z};
        if (!aFluid) {
            in.boundaryFrom(dr, r2, dv, v.massFluid, sum);
            return;
        }
        // The side of b is known per hit only: the pair physics takes it as a value (selects, not branches).
        const float massB = bound ? v.massBound : v.massFluid;
        const PairFactors f = in.fluidFrom(dr, r2, dv, self, pb.w, vb.w, massB, bound, sum);
        if constexpr (kSps) turb.add(turbulence.sps, turbulence.tau[b], dv, dr, f.fac, f.invRhoB, massB);
    });
    if (active) {
        if (aFluid) {
            myAce = sqrtf(norm2(sum.ace));
            myVel = norm2(va);
            Vec3f total = sum.ace + v.gravity;
            if constexpr (kSps) {
                total += turb.ace;
                turbulence.tauById[turbulence.idp[a]] = turbulence.sps.stress(turb.strain);
            }
            ace[a] = total;
        } else {
            ace[a] = Vec3f{0.f, 0.f, 0.f};
        }
        arho[a] = aFluid ? in.densityRate(sum) : sum.arho;
        myVisc = sum.viscdt;
    }
    float bAce = blockMax(myAce);
    __syncthreads();
    float bVisc = blockMax(myVisc);
    __syncthreads();
    float bVel = blockMax(myVel);
    if (threadIdx.x == 0) {
        atomicMaxPositive(&stats[0], bAce);
        atomicMaxPositive(&stats[1], bVisc);
        atomicMaxPositive(&stats[2], bVel);  // max |v|^2 over fluid, for the time step
    }
}

// Each fluid particle's SPS stress from the velocities now: the extra traversal run at the start and after
// each output (see ForceEvaluator::refreshTurbulence).
template <class Kernel, Images kImages>
__global__ void __launch_bounds__(kBlock) spsStressKernel(Kernel k, float support2, SpsTurbulence sps, DeviceView v,
                                                          const float4* __restrict__ posRho,
                                                          const float4* __restrict__ velPress, SymTensor* tau,
                                                          ImageShifts shifts) {
    __shared__ HitBuffer hits;
    const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    const bool active = i < v.n;
    const uint32_t a = active ? i : 0;
    const bool aFluid = active && a >= v.nb;
    const float4 pa4 = posRho[a], va4 = velPress[a];
    StrainRate g;
    forEachNeighbour<kImages>(v, posRho, aFluid, v.pos[a], pa4, true, support2, shifts, hits,
                              [&](uint32_t b, float4 pb, Vec3f dr, float r2, bool bound) {
        const float4 vb = velPress[b];
        g.add(Vec3f{vb.x - va4.x, vb.y - va4.y, vb.z - va4.z}, dr, k.fac(sqrtf(r2)),
              (bound ? v.massBound : v.massFluid) / pb.w);
    });
    if (active) tau[a] = aFluid ? sps.stress(g) : SymTensor{};
}

// The previous evaluation's stresses, kept by particle id, in this evaluation's order.
__global__ void gatherStress(const SymTensor* tauById, const uint32_t* idp, uint32_t nb, uint32_t n, SymTensor* tau) {
    uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n) tau[i] = i < nb ? SymTensor{} : tauById[idp[i]];
}

template <class Kernel, PeriodicCopies kCopies>
__global__ void shepardKernel(Kernel k, float support2, DeviceView v, float* rhoNew) {
    uint32_t a = blockIdx.x * blockDim.x + threadIdx.x;
    if (a < v.nb || a >= v.n) return;
    const Vec3d pa = v.pos[a];
    const uint32_t nc = uint32_t(v.grid.cellCount());
    ShepardSums sum;
    sum.add(v.massFluid, v.rho[a], k.w(0.f));
    visitNeighbourRows<kCopies>(
        v.grid, pa, true, [&](int c) { return v.start[c]; }, [&](int c) { return v.start[nc + c]; },
        [&](uint32_t b0, uint32_t b1, bool bound, Vec3d shift) {
            for (uint32_t b = b0; b < b1; ++b) {
                if (b == a) continue;
                Vec3f dr = toFloat(pa - v.pos[b] - shift);
                float r2 = norm2(dr);
                if (r2 >= support2) continue;
                sum.add(bound ? v.massBound : v.massFluid, v.rho[b], k.w(sqrtf(r2)));
            }
        });
    rhoNew[a] = sum.density(v.rho[a]);
}

__global__ void copyFluidDensity(const float* src, float* dst, uint32_t nb, uint32_t n) {
    uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= nb && i < n) dst[i] = src[i];
}

struct StepArrays {
    uint32_t n, nb;
    Vec3d* pos;
    Vec3d* posPre;
    Vec3f* vel;
    Vec3f* velPre;
    float* rho;
    float* rhoPre;
    const Vec3f* ace;
    const float* arho;
    float rho0;
    bool twoD;
    double posY;
    CellGrid grid;
};

__global__ void verletKernel(StepArrays s, double dt, bool euler) {
    uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= s.n) return;
    if (i < s.nb) {
        verletBoundary(s.rho[i], s.rhoPre[i], s.arho[i], dt, euler, s.rho0);
        return;
    }
    verletFluid(s.pos[i], s.vel[i], s.velPre[i], s.rho[i], s.rhoPre[i], s.ace[i], s.arho[i], dt, euler);
    s.grid.wrap(s.pos[i]);
    if (s.twoD) { s.vel[i].y = 0.f; s.pos[i].y = s.posY; }
}

__global__ void symplecticPredictKernel(StepArrays s, double dt) {
    uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= s.n) return;
    if (i < s.nb) symplecticPredictBoundary(s.rho[i], s.rhoPre[i], s.arho[i], dt, s.rho0);
    else symplecticPredictFluid(s.pos[i], s.vel[i], s.rho[i], s.posPre[i], s.velPre[i], s.rhoPre[i], s.ace[i], s.arho[i], dt);
}

__global__ void symplecticCorrectKernel(StepArrays s, double dt) {
    uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= s.n) return;
    if (i < s.nb) {
        s.rho[i] = clampBoundaryDensity(symplecticDensity(s.rhoPre[i], s.rho[i], s.arho[i], dt), s.rho0);
        return;
    }
    symplecticCorrectFluid(s.pos[i], s.vel[i], s.rho[i], s.posPre[i], s.velPre[i], s.rhoPre[i], s.ace[i], s.arho[i], dt);
    s.grid.wrap(s.pos[i]);
    if (s.twoD) { s.vel[i].y = 0.f; s.pos[i].y = s.posY; }
}

__global__ void maxSpeedKernel(const Vec3f* vel, uint32_t from, uint32_t n, float* out) {
    uint32_t i = from + blockIdx.x * blockDim.x + threadIdx.x;
    float v = i < n ? norm2(vel[i]) : 0.f;
    v = blockMax(v);
    if (threadIdx.x == 0) atomicMaxPositive(out, v);
}

__global__ void moveKernel(const RigidMotionStep* steps, int nsteps, const uint32_t* idp, Vec3d* pos, Vec3f* vel,
                           uint32_t nb) {
    uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= nb) return;
    uint32_t id = idp[i];
    for (int k = 0; k < nsteps; ++k)
        if (id >= steps[k].idBegin && id < steps[k].idEnd) applyRigidStep(steps[k], pos[i], vel[i]);
}

struct ExclusionLimits {
    Vec3d lo, hi;
    float rhoMin, rhoMax;
};

__global__ void flagKernel(const Vec3d* pos, const float* rho, uint32_t nb, uint32_t n, ExclusionLimits l, uint32_t* count) {
    uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= n) return;
    float r = rho[i];
    bool bad;
    if (i < nb) {
        bad = !isfinite(r) || r > l.rhoMax;
    } else {
        Vec3d p = pos[i];
        bad = !isfinite(p.x) || !isfinite(p.y) || !isfinite(p.z) || !isfinite(r) || p.x < l.lo.x || p.x > l.hi.x ||
              p.y < l.lo.y || p.y > l.hi.y || p.z < l.lo.z || p.z > l.hi.z || r < l.rhoMin || r > l.rhoMax;
    }
    if (bad) atomicAdd(count, 1u);
}

template <class T> struct DeviceBuffer {
    T* p = nullptr;
    size_t n = 0;
    void alloc(size_t count) {
        n = count;
        CK(cudaMalloc(&p, sizeof(T) * (count ? count : 1)));
    }
    ~DeviceBuffer() {
        if (p) cudaFree(p);
    }
};

template <class In> class GpuBackend : public Backend {
public:
    GpuBackend(const In& in, const SimConfig& c, ParticleState& s, int device) : in_(in), c_(c), s_(s) {
        CK(cudaSetDevice(device));
        cudaDeviceProp prop{};
        CK(cudaGetDeviceProperties(&prop, device));
        name_ = std::string("GPU (CUDA, ") + prop.name + ")";
        grid_ = makeSimulationGrid(c);
        shifts_ = imageShifts(grid_);
        eos_ = TaitEos::make(c.b, c.rho0, c.gamma);
        size_t cap = s.idp.capacity();
        cap_ = cap;
        if (grid_.periodic() && cap > kIndexMask)
            throw std::runtime_error("-gpu: periodic runs hold at most " + std::to_string(kIndexMask) +
                                     " particles (a neighbour's index shares 32 bits with its periodic image)");
        idp_.alloc(cap); idpAlt_.alloc(cap);
        pos_.alloc(cap); posAlt_.alloc(cap);
        symplectic_ = c.step == StepKind::Symplectic;
        if (symplectic_) { posPre_.alloc(cap); posPreAlt_.alloc(cap); }  // Verlet never reads step-start positions
        vel_.alloc(cap); velAlt_.alloc(cap); velPre_.alloc(cap); velPreAlt_.alloc(cap);
        rho_.alloc(cap); rhoAlt_.alloc(cap); rhoPre_.alloc(cap); rhoPreAlt_.alloc(cap);
        ace_.alloc(cap); arho_.alloc(cap);
        key_.alloc(cap); keyAlt_.alloc(cap); index_.alloc(cap); indexAlt_.alloc(cap);
        nkeys_ = uint32_t(2 * grid_.cellCount());
        start_.alloc(nkeys_ + 1);
        stats_.alloc(4);
        posRho_.alloc(cap);
        velPress_.alloc(cap);
        if (c.visco == ViscoKind::LaminarSps) {
            sps_ = SpsTurbulence::make(c.dp, c.twoD);
            tau_.alloc(cap);
            uint32_t maxId = 0;
            for (size_t i = 0; i < s.n; ++i) maxId = std::max(maxId, s.idp[i]);
            tauById_.alloc(size_t(maxId) + 1);
        }
        count_.alloc(1);
        CK(cudaMallocHost(&pinned_, 4 * sizeof(float)));
        size_t tmp = 0;
        CK(cub::DeviceRadixSort::SortPairs(nullptr, tmp, key_.p, keyAlt_.p, index_.p, indexAlt_.p, int(cap)));
        sortTemp_.alloc(tmp);
        sortBits_ = 1;
        while ((1u << sortBits_) <= nkeys_) ++sortBits_;
        fromHost();
    }

    ~GpuBackend() override {
        if (pinned_) cudaFreeHost(pinned_);
    }

    const char* name() const override { return name_.c_str(); }

    size_t bytesPerParticle() const override {
        const size_t state = sizeof(uint32_t) + (symplectic_ ? 2 : 1) * sizeof(Vec3d) + 2 * sizeof(Vec3f) + 2 * sizeof(float);
        return 2 * state                                                      // state + sort copies
               + sizeof(Vec3f) + sizeof(float) + 4 * sizeof(uint32_t)       // forces, sort keys
               + 2 * sizeof(float4)                                         // packed for the loop
               + (sps_ ? 2 * sizeof(SymTensor) : 0);                        // SPS stresses
    }

    void fromHost() override {
        n_ = uint32_t(s_.n);
        nb_ = uint32_t(s_.nBound);
        CK(cudaMemcpy(idp_.p, s_.idp.data(), sizeof(uint32_t) * n_, cudaMemcpyHostToDevice));
        CK(cudaMemcpy(pos_.p, s_.pos.data(), sizeof(Vec3d) * n_, cudaMemcpyHostToDevice));
        if (symplectic_) CK(cudaMemcpy(posPre_.p, s_.posPre.data(), sizeof(Vec3d) * n_, cudaMemcpyHostToDevice));
        CK(cudaMemcpy(vel_.p, s_.vel.data(), sizeof(Vec3f) * n_, cudaMemcpyHostToDevice));
        CK(cudaMemcpy(velPre_.p, s_.velPre.data(), sizeof(Vec3f) * n_, cudaMemcpyHostToDevice));
        CK(cudaMemcpy(rho_.p, s_.rho.data(), sizeof(float) * n_, cudaMemcpyHostToDevice));
        CK(cudaMemcpy(rhoPre_.p, s_.rhoPre.data(), sizeof(float) * n_, cudaMemcpyHostToDevice));
    }

    void toHost() override {
        toHostForOutput();
        if (symplectic_) CK(cudaMemcpy(s_.posPre.data(), posPre_.p, sizeof(Vec3d) * n_, cudaMemcpyDeviceToHost));
        CK(cudaMemcpy(s_.velPre.data(), velPre_.p, sizeof(Vec3f) * n_, cudaMemcpyDeviceToHost));
        CK(cudaMemcpy(s_.rhoPre.data(), rhoPre_.p, sizeof(float) * n_, cudaMemcpyDeviceToHost));
    }

    void toHostForOutput() override {
        s_.n = n_;
        s_.nBound = nb_;
        CK(cudaMemcpy(s_.idp.data(), idp_.p, sizeof(uint32_t) * n_, cudaMemcpyDeviceToHost));
        CK(cudaMemcpy(s_.pos.data(), pos_.p, sizeof(Vec3d) * n_, cudaMemcpyDeviceToHost));
        CK(cudaMemcpy(s_.vel.data(), vel_.p, sizeof(Vec3f) * n_, cudaMemcpyDeviceToHost));
        CK(cudaMemcpy(s_.rho.data(), rho_.p, sizeof(float) * n_, cudaMemcpyDeviceToHost));
    }

    ForceStats computeForces() override {
        sortByCell();
        CK(cudaMemsetAsync(stats_.p, 0, 3 * sizeof(float)));
        launchInteract();
        const float* st = readBack(stats_.p, 3);
        maxVel2Fluid_ = st[2];
        return {double(st[0]), double(st[1])};
    }

    double maxSpeed(bool all) override {
        if (!all) return std::sqrt(double(maxVel2Fluid_));  // found by the interaction kernel
        uint32_t from = 0;
        CK(cudaMemsetAsync(stats_.p + 3, 0, sizeof(float)));
        if (n_ > from) maxSpeedKernel<<<blocks(n_ - from), kBlock>>>(vel_.p, from, n_, stats_.p + 3);
        CK_LAUNCH("maxSpeed");
        return std::sqrt(double(readBack(stats_.p + 3, 1)[0]));
    }

    void verlet(double dt, bool euler) override {
        verletKernel<<<blocks(n_), kBlock>>>(stepArrays(), dt, euler);
        CK_LAUNCH("verlet");
    }

    void symplectic(double dt) override {
        symplecticPredictKernel<<<blocks(n_), kBlock>>>(stepArrays(), dt);
        CK_LAUNCH("symplecticPredict");
        computeForces();
        symplecticCorrectKernel<<<blocks(n_), kBlock>>>(stepArrays(), dt);
        CK_LAUNCH("symplecticCorrect");
    }

    void refreshTurbulence() override { freshStress_ = true; }

    void shepard() override {
        sortByCell();
        withPeriodicCopies([&](auto copies) {
            shepardKernel<decltype(in_.kernel), decltype(copies)::value><<<blocks(n_), kBlock>>>(
                in_.kernel, in_.support2, view(), rhoAlt_.p);  // free until the next sort
        });
        CK_LAUNCH("shepard");
        copyFluidDensity<<<blocks(n_), kBlock>>>(rhoAlt_.p, rho_.p, nb_, n_);
        CK_LAUNCH("copyFluidDensity");
    }

    void moveBoundaries(const std::vector<RigidMotionStep>& steps) override {
        if (steps.empty()) return;
        if (steps.size() > motion_.n) {
            motion_.~DeviceBuffer();
            motion_.p = nullptr;
            motion_.alloc(steps.size());
        }
        CK(cudaMemcpy(motion_.p, steps.data(), sizeof(RigidMotionStep) * steps.size(), cudaMemcpyHostToDevice));
        moveKernel<<<blocks(nb_), kBlock>>>(motion_.p, int(steps.size()), idp_.p, pos_.p, vel_.p, nb_);
        CK_LAUNCH("move");
    }

    bool flagExclusions() override {
        CK(cudaMemsetAsync(count_.p, 0, sizeof(uint32_t)));
        ExclusionLimits l{{c_.mapMin[0], c_.mapMin[1], c_.mapMin[2]}, {c_.mapMax[0], c_.mapMax[1], c_.mapMax[2]},
                          float(c_.rhoOutMin), float(c_.rhoOutMax)};
        flagKernel<<<blocks(n_), kBlock>>>(pos_.p, rho_.p, nb_, n_, l, count_.p);
        CK_LAUNCH("flag");
        uint32_t cnt = 0;
        std::memcpy(&cnt, readBack(reinterpret_cast<const float*>(count_.p), 1), sizeof cnt);
        if (cnt) toHost();
        return cnt > 0;
    }

private:
    // The step's few scalars come back through pinned memory: one DMA, no staging copy, at each of the two
    // synchronisations of a step.
    const float* readBack(const float* device, size_t count) {
        CK(cudaMemcpyAsync(pinned_, device, sizeof(float) * count, cudaMemcpyDeviceToHost));
        CK(cudaStreamSynchronize(0));
        return pinned_;
    }

    DeviceView view() const {
        return {n_, nb_, pos_.p, vel_.p, rho_.p, start_.p, grid_, float(c_.massBound), float(c_.massFluid),
                Vec3f{float(c_.gx), float(c_.gy), float(c_.gz)}};
    }
    StepArrays stepArrays() {
        return {n_, nb_, pos_.p, posPre_.p, vel_.p, velPre_.p, rho_.p, rhoPre_.p, ace_.p, arho_.p, float(c_.rho0),
                c_.twoD, c_.data2dPosY, grid_};
    }

    // Calls use(copies) with the periodic search the grid needs, as a compile-time constant.
    template <class Use> void withPeriodicCopies(Use&& use) {
        if (grid_.skewed) use(std::integral_constant<PeriodicCopies, PeriodicCopies::Skewed>{});
        else use(std::integral_constant<PeriodicCopies, PeriodicCopies::Aligned>{});
    }

    // Calls use(images) with the periodic images the grid has, as a compile-time constant.
    template <class Use> void withImages(Use&& use) {
        if (grid_.skewed) use(std::integral_constant<Images, Images::Shifted>{});
        else if (grid_.periodic()) use(std::integral_constant<Images, Images::Whole>{});
        else use(std::integral_constant<Images, Images::None>{});
    }

    static ImageShifts imageShifts(const CellGrid& g) {
        ImageShifts s{};
        for (int iz = -1; iz <= 1; ++iz)
            for (int iy = -1; iy <= 1; ++iy)
                for (int ix = -1; ix <= 1; ++ix) {
                    const int k = (ix + 1) + 3 * (iy + 1) + 9 * (iz + 1);
                    const Vec3d t = g.skewed ? double(ix) * g.tx + double(iy) * g.ty + double(iz) * g.tz
                                             : Vec3d{ix * g.period.x, iy * g.period.y, iz * g.period.z};
                    s.x[k] = float(t.x), s.y[k] = float(t.y), s.z[k] = float(t.z);
                }
        return s;
    }

    void launchInteract() {
        withImages([&](auto images) {
            constexpr Images kImages = decltype(images)::value;
            if constexpr (std::is_same_v<typename In::ViscoType, LaminarViscosity>) {
                if (sps_) {
                    if (freshStress_)
                        spsStressKernel<decltype(in_.kernel), kImages><<<blocks(n_), kBlock>>>(
                            in_.kernel, in_.support2, *sps_, view(), posRho_.p, velPress_.p, tau_.p, shifts_);
                    else
                        gatherStress<<<blocks(n_), kBlock>>>(tauById_.p, idp_.p, nb_, n_, tau_.p);
                    CK_LAUNCH(freshStress_ ? "spsStress" : "gatherStress");
                    freshStress_ = false;
                    interact<In, true, kImages><<<blocks(n_), kBlock>>>(in_, view(), posRho_.p, velPress_.p, ace_.p,
                                                                        arho_.p, stats_.p,
                                                                        SpsView{*sps_, tau_.p, tauById_.p, idp_.p},
                                                                        shifts_);
                    CK_LAUNCH("interact");
                    return;
                }
            }
            interact<In, false, kImages><<<blocks(n_), kBlock>>>(in_, view(), posRho_.p, velPress_.p, ace_.p, arho_.p,
                                                                 stats_.p, SpsView{}, shifts_);
            CK_LAUNCH("interact");
        });
    }

    // Radix sort of (cell key, index), then every array gathered into the sorted order and packed for the loop.
    void sortByCell() {
        cellKeys<<<blocks(n_), kBlock>>>(grid_, pos_.p, n_, nb_, key_.p, index_.p);
        CK_LAUNCH("cellKeys");
        size_t tmp = sortTemp_.n;
        CK(cub::DeviceRadixSort::SortPairs(sortTemp_.p, tmp, key_.p, keyAlt_.p, index_.p, indexAlt_.p, int(n_), 0,
                                           sortBits_));
        cellStarts<<<blocks(nkeys_ + 1), kBlock>>>(keyAlt_.p, n_, nkeys_, start_.p);
        CK_LAUNCH("cellStarts");
        gatherAndPack<<<blocks(n_), kBlock>>>(SortGather{
            indexAlt_.p, n_, idp_.p, idpAlt_.p, pos_.p, posAlt_.p, symplectic_ ? posPre_.p : nullptr, posPreAlt_.p,
            vel_.p, velAlt_.p, velPre_.p, velPreAlt_.p, rho_.p, rhoAlt_.p, rhoPre_.p, rhoPreAlt_.p, posRho_.p,
            velPress_.p, grid_.min, eos_});
        CK_LAUNCH("gatherAndPack");
        std::swap(idp_.p, idpAlt_.p);
        std::swap(pos_.p, posAlt_.p);
        std::swap(posPre_.p, posPreAlt_.p);
        std::swap(vel_.p, velAlt_.p);
        std::swap(velPre_.p, velPreAlt_.p);
        std::swap(rho_.p, rhoAlt_.p);
        std::swap(rhoPre_.p, rhoPreAlt_.p);
    }

    In in_;
    const SimConfig& c_;
    ParticleState& s_;
    std::string name_;
    CellGrid grid_;
    ImageShifts shifts_{};
    TaitEos eos_;
    size_t cap_ = 0;
    uint32_t n_ = 0, nb_ = 0, nkeys_ = 0;
    int sortBits_ = 1;
    DeviceBuffer<uint32_t> idp_, idpAlt_, key_, keyAlt_, index_, indexAlt_, start_, count_;
    DeviceBuffer<Vec3d> pos_, posAlt_, posPre_, posPreAlt_;  // posPre only for Symplectic
    bool symplectic_ = false;
    DeviceBuffer<Vec3f> vel_, velAlt_, velPre_, velPreAlt_, ace_;
    DeviceBuffer<float> rho_, rhoAlt_, rhoPre_, rhoPreAlt_, arho_, stats_;
    DeviceBuffer<uint8_t> sortTemp_;
    DeviceBuffer<RigidMotionStep> motion_;
    DeviceBuffer<SymTensor> tau_, tauById_;  // this evaluation's order; the next evaluation's, by particle id
    bool freshStress_ = true;
    DeviceBuffer<float4> posRho_, velPress_;
    float maxVel2Fluid_ = 0;
    float* pinned_ = nullptr;
    std::optional<SpsTurbulence> sps_;
};

}  // namespace

std::unique_ptr<Backend> makeGpuBackend(const SimConfig& c, ParticleState& s, int deviceId) {
    int count = 0;
    if (cudaGetDeviceCount(&count) != cudaSuccess || count == 0)
        throw std::runtime_error("-gpu: no CUDA device is available on this machine");
    if (deviceId < 0 || deviceId >= count)
        throw std::runtime_error("-gpu:" + std::to_string(deviceId) + ": only " + std::to_string(count) + " device(s)");
    return dispatchInteraction(c, [&](const auto& in) -> std::unique_ptr<Backend> {
        using In = std::decay_t<decltype(in)>;
        return std::make_unique<GpuBackend<In>>(in, c, s, deviceId);
    });
}

bool gpuBackendBuilt() { return true; }

}  // namespace coast::sph
