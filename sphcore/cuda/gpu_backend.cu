// CUDA backend: the physics headers of sphcore/physics launched as kernels over device arrays.
// Data stays on the GPU; the host state is refreshed only for output and exclusions.
#include <cub/device/device_radix_sort.cuh>
#include <cub/device/device_scan.cuh>
#include <cuda_runtime.h>

#include <cmath>
#include <optional>
#include <type_traits>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "../solver/backend.h"
#include "../solver/cell_grid.h"
#include "../solver/gpu_backend_factory.h"
#include "../solver/interaction_dispatch.h"
#include "block_reduce.cuh"
#include "cell_sort_kernels.cuh"
#include "neighbour_kernels.cuh"
#include "phase_timer.h"
#include "step_kernels.cuh"
#include "surface_kernels.cuh"
#include "../physics/kernel_cubic_spline.h"
#include "../physics/kernel_wendland.h"

namespace coast::sph {

namespace {

void check(cudaError_t e, const char* what) {
    if (e != cudaSuccess) throw std::runtime_error(std::string("CUDA error in ") + what + ": " + cudaGetErrorString(e));
}
#define CK(x) check((x), #x)
#define CK_LAUNCH(name) check(cudaGetLastError(), name)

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
        name_ = std::string("GPU (CUDA, ") + prop.name;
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
        perCell_.alloc(nkeys_ + 1);
        CK(cudaMemset(perCell_.p, 0, sizeof(uint32_t) * (nkeys_ + 1)));
        stats_.alloc(kStatWords);
        posRho_.alloc(cap);
        velPress_.alloc(cap);
        if (c.visco == ViscoKind::LaminarSps) {
            sps_ = SpsTurbulence::make(c.dp, c.twoD);
            tau_.alloc(cap);
            uint32_t maxId = 0;
            for (size_t i = 0; i < s.n; ++i) maxId = std::max(maxId, s.idp[i]);
            tauById_.alloc(size_t(maxId) + 1);
        }
        // Each pair once, for both particles, where the domain has no periodic side and there is no SPS (whose
        // strain rates would double the reductions per pair). COAST_GPU_PASS=gather or =mirror overrides that
        // (mirror still only without periodic sides); the gather pass sums in a fixed order, so its runs repeat
        // bit for bit.
        const char* pass = std::getenv("COAST_GPU_PASS");
        const std::string asked = pass ? pass : "";
        if (!asked.empty() && asked != "gather" && asked != "mirror")
            throw std::runtime_error("COAST_GPU_PASS: expected gather or mirror, not '" + asked + "'");
        // Floating bodies take the gather pass: their particles gather from walls and other bodies there.
        bodies_ = !s.bodyById.empty();
        if (bodies_ && asked == "mirror")
            throw std::runtime_error("COAST_GPU_PASS=mirror: a case with floating bodies runs the gather pass");
        mirrored_ = !grid_.periodic() && !bodies_ && (asked == "mirror" || (asked.empty() && !sps_));
        name_ += mirrored_ ? "; each pair once for both particles)" : "; each particle gathers its pairs)";
        if (mirrored_) {
            aceRhoSum_.alloc(cap);
            diffusionSum_.alloc(cap);
            nearBoundary_.alloc(cap);
            mayTouchWall_.alloc(cap);
            CK(cudaMemset(aceRhoSum_.p, 0, sizeof(float4) * cap));
            CK(cudaMemset(diffusionSum_.p, 0, sizeof(float) * cap));
            if (sps_) {
                strainDiagXySum_.alloc(cap);
                strainXzYzSum_.alloc(cap);
                CK(cudaMemset(strainDiagXySum_.p, 0, sizeof(float4) * cap));
                CK(cudaMemset(strainXzYzSum_.p, 0, sizeof(float2) * cap));
            }
        }
        count_.alloc(1);
        CK(cudaMallocHost(&pinned_, kPinnedBytes));
        size_t sortBytes = 0, scanBytes = 0;
        CK(cub::DeviceRadixSort::SortPairs(nullptr, sortBytes, key_.p, keyAlt_.p, index_.p, indexAlt_.p, int(cap)));
        CK(cub::DeviceScan::ExclusiveSum(nullptr, scanBytes, perCell_.p, start_.p, int(nkeys_ + 1)));
        sortTemp_.alloc(std::max(sortBytes, scanBytes));
        sortBits_ = 1;
        while ((1u << sortBits_) <= nkeys_) ++sortBits_;
        if (bodies_) {  // by id, like the normals; the bodies' sums come back once per force evaluation
            bodyById_.alloc(s.bodyById.size());
            CK(cudaMemcpy(bodyById_.p, s.bodyById.data(), sizeof(int16_t) * s.bodyById.size(), cudaMemcpyHostToDevice));
            bodyMassp_.alloc(s.bodyMassp.size());
            CK(cudaMemcpy(bodyMassp_.p, s.bodyMassp.data(), sizeof(float) * s.bodyMassp.size(), cudaMemcpyHostToDevice));
            bodyCentres_.alloc(s.bodyMassp.size());
            bodySums_.alloc(6 * s.bodyMassp.size());
        }
        if (c.mdbc) {  // by id, so the sort leaves them alone; uploaded once, turned on the device with the blocks
            normalById_.alloc(s.normalById.size());
            CK(cudaMemcpy(normalById_.p, s.normalById.data(), sizeof(Vec3f) * s.normalById.size(), cudaMemcpyHostToDevice));
        }
        fromHost();
    }

    ~GpuBackend() override {
        if (pinned_) cudaFreeHost(pinned_);
    }

    const char* name() const override { return name_.c_str(); }

    size_t bytesForCells() const override { return 2 * size_t(nkeys_ + 1) * sizeof(uint32_t); }  // counts, starts
    size_t bytesPerParticle() const override {
        const size_t state = sizeof(uint32_t) + (symplectic_ ? 2 : 1) * sizeof(Vec3d) + 2 * sizeof(Vec3f) + 2 * sizeof(float);
        return 2 * state                                                      // state + sort copies
               + sizeof(Vec3f) + sizeof(float) + 4 * sizeof(uint32_t)       // forces, sort keys
               + 2 * sizeof(float4)                                         // packed for the loop
               + (sps_ ? 2 * sizeof(SymTensor) : 0)                         // SPS stresses
               + (mirrored_ ? sizeof(float4) + sizeof(float) + 2 : 0)       // the mirrored pass's sums
               + (mirrored_ && sps_ ? sizeof(float4) + sizeof(float2) : 0)  // and its strain rates
               + (c_.mdbc ? sizeof(Vec3f) : 0);                             // mDBC normals (boundaries only)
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
        phases_.stepStart("step start");
        const bool flag = deferredFlag_;
        deferredFlag_ = false;
        return evaluateForces(flag);
    }

    double maxSpeed(bool all) override {
        if (!all) return std::sqrt(double(maxVel2Fluid_));  // found by the interaction kernel
        uint32_t from = 0;
        CK(cudaMemsetAsync(stats_.p + kSpeedWord, 0, sizeof(float)));
        if (n_ > from) maxSpeedKernel<<<blocks(n_ - from), kBlock>>>(vel_.p, from, n_, stats_.p + kSpeedWord);
        CK_LAUNCH("maxSpeed");
        return std::sqrt(double(readBack(stats_.p + kSpeedWord, 1)[0]));
    }

    void verlet(double dt, bool euler) override {
        phases_.mark("verlet");
        verletKernel<<<blocks(n_), kBlock>>>(stepArrays(), dt, euler);
        CK_LAUNCH("verlet");
        phases_.mark("verlet done");
    }

    void symplecticPredict(double dt) override {
        symplecticPredictKernel<<<blocks(n_), kBlock>>>(stepArrays(), dt);
        CK_LAUNCH("symplecticPredict");
    }
    void halfStepForces() override { evaluateForces(false); }
    void symplecticCorrect(double dt) override {
        symplecticCorrectKernel<<<blocks(n_), kBlock>>>(stepArrays(), dt);
        CK_LAUNCH("symplecticCorrect");
    }

    void refreshTurbulence() override { freshStress_ = true; }

    void shepard() override {
        sortByCell(nullptr);
        withPeriodicCopies([&](auto copies) {
            shepardKernel<decltype(in_.kernel), decltype(copies)::value><<<blocks(n_), kBlock>>>(
                in_.kernel, in_.support2, view(), rhoAlt_.p);  // free until the next sort
        });
        CK_LAUNCH("shepard");
        copyFluidDensity<<<blocks(n_), kBlock>>>(rhoAlt_.p, rho_.p, nb_, n_);
        CK_LAUNCH("copyFluidDensity");
    }

    void damp(const std::vector<DampingZone>& zones, double dt) override {
        if (zones.empty() || n_ <= nb_) return;
        // The zones are the run's constants: uploaded once, again only if they differ from the copy.
        if (zones.size() != dampingHost_.size() ||
            std::memcmp(zones.data(), dampingHost_.data(), sizeof(DampingZone) * zones.size()) != 0) {
            dampingZones_.~DeviceBuffer();
            dampingZones_.p = nullptr;
            dampingZones_.alloc(zones.size());
            CK(cudaMemcpy(dampingZones_.p, zones.data(), sizeof(DampingZone) * zones.size(), cudaMemcpyHostToDevice));
            dampingHost_ = zones;
        }
        phases_.mark("damping");
        dampKernel<<<blocks(n_ - nb_), kBlock>>>(dampingZones_.p, int(zones.size()), pos_.p, vel_.p, nb_, n_, dt);
        CK_LAUNCH("damp");
    }

    void moveBoundaries(const std::vector<RigidMotionStep>& steps) override {
        if (steps.empty()) return;
        if (steps.size() > motion_.n) {
            motion_.~DeviceBuffer();
            motion_.p = nullptr;
            motion_.alloc(steps.size());
        }
        phases_.mark("motion");
        CK(cudaMemcpy(motion_.p, steps.data(), sizeof(RigidMotionStep) * steps.size(), cudaMemcpyHostToDevice));
        moveKernel<<<blocks(nb_), kBlock>>>(motion_.p, int(steps.size()), idp_.p, pos_.p, vel_.p, nb_);
        CK_LAUNCH("move");
        if (c_.mdbc) {
            rotateNormalsKernel<<<blocks(nb_), kBlock>>>(motion_.p, int(steps.size()), normalById_.p,
                                                         uint32_t(normalById_.n));
            CK_LAUNCH("rotateNormals");
        }
    }

    void columnKernelSums(const SurfaceColumn& col, std::vector<double>& sums) override {
        sums.assign(size_t(std::max(col.n, 0)), 0.0);
        if (col.n <= 0 || n_ <= nb_) return;
        if (size_t(col.n) > columnSums_.n) {
            columnSums_.~DeviceBuffer();
            columnSums_.p = nullptr;
            columnSums_.alloc(size_t(col.n));
        }
        CK(cudaMemset(columnSums_.p, 0, sizeof(double) * size_t(col.n)));
        const double support2 = 4 * c_.h * c_.h;
        if (c_.kernel == KernelKind::CubicSpline)
            columnSumKernel<<<blocks(n_ - nb_), kBlock>>>(CubicSplineKernelT<double>::make(c_.h, c_.twoD), support2, col,
                                                          pos_.p, rho_.p, c_.massFluid, nb_, n_, columnSums_.p);
        else
            columnSumKernel<<<blocks(n_ - nb_), kBlock>>>(WendlandKernelT<double>::make(c_.h, c_.twoD), support2, col,
                                                          pos_.p, rho_.p, c_.massFluid, nb_, n_, columnSums_.p);
        CK_LAUNCH("columnSum");
        CK(cudaMemcpy(sums.data(), columnSums_.p, sizeof(double) * size_t(col.n), cudaMemcpyDeviceToHost));
    }

    void floatingSums(const std::vector<Vec3d>& centres, std::vector<BodyForceSums>& sums) override {
        const size_t nbodies = centres.size();
        sums.assign(nbodies, BodyForceSums{});
        if (!bodies_ || nbodies == 0 || nb_ == 0) return;
        CK(cudaMemcpy(bodyCentres_.p, centres.data(), sizeof(Vec3d) * nbodies, cudaMemcpyHostToDevice));
        CK(cudaMemsetAsync(bodySums_.p, 0, sizeof(double) * 6 * nbodies));
        bodySumsKernel<<<blocks(nb_), kBlock>>>(idp_.p, pos_.p, ace_.p, bodyById_.p, bodyMassp_.p, bodyCentres_.p, nb_,
                                                bodySums_.p);
        CK_LAUNCH("bodySums");
        bodySumsHost_.resize(6 * nbodies);
        CK(cudaMemcpy(bodySumsHost_.data(), bodySums_.p, sizeof(double) * 6 * nbodies, cudaMemcpyDeviceToHost));
        for (size_t k = 0; k < nbodies; ++k) {
            const double* h = bodySumsHost_.data() + 6 * k;
            sums[k].force = {h[0], h[1], h[2]};
            sums[k].moment = {h[3], h[4], h[5]};
        }
    }

    double fluidMaxZ(const MaxZColumn& col) override {
        const double none = -double(std::numeric_limits<float>::max());
        if (n_ <= nb_) return none;
        CK(cudaMemsetAsync(stats_.p + kGaugeWord, 0, sizeof(float)));
        fluidMaxZKernel<<<blocks(n_ - nb_), kBlock>>>(col, pos_.p, nb_, n_, stats_.p + kGaugeWord);
        CK_LAUNCH("fluidMaxZ");
        // The float offset from zmin loses what double positions hold beyond 1e-7 of it: well below dp.
        const float v = readBack(stats_.p + kGaugeWord, 1)[0];
        return v > 0.f ? col.zmin + double(v) - 1.0 : none;
    }

    void pointVelocitySums(const std::vector<Vec3d>& points, std::vector<Vec3d>& sums) override {
        sums.assign(points.size(), Vec3d{0, 0, 0});
        if (points.empty() || n_ <= nb_) return;
        const size_t words = 3 * points.size();
        if (words > gaugeSums_.n) {
            gaugeSums_.~DeviceBuffer();
            gaugeSums_.p = nullptr;
            gaugeSums_.alloc(words);
            gaugePoints_.~DeviceBuffer();
            gaugePoints_.p = nullptr;
            gaugePoints_.alloc(points.size());
        }
        CK(cudaMemcpy(gaugePoints_.p, points.data(), sizeof(Vec3d) * points.size(), cudaMemcpyHostToDevice));
        CK(cudaMemset(gaugeSums_.p, 0, sizeof(double) * words));
        const double support2 = 4 * c_.h * c_.h;
        if (c_.kernel == KernelKind::CubicSpline)
            pointVelocityKernel<<<blocks(n_ - nb_), kBlock>>>(CubicSplineKernelT<double>::make(c_.h, c_.twoD), support2,
                                                              gaugePoints_.p, int(points.size()), pos_.p, vel_.p, rho_.p,
                                                              c_.massFluid, nb_, n_, gaugeSums_.p);
        else
            pointVelocityKernel<<<blocks(n_ - nb_), kBlock>>>(WendlandKernelT<double>::make(c_.h, c_.twoD), support2,
                                                              gaugePoints_.p, int(points.size()), pos_.p, vel_.p, rho_.p,
                                                              c_.massFluid, nb_, n_, gaugeSums_.p);
        CK_LAUNCH("pointVelocity");
        std::vector<double> h(words);
        CK(cudaMemcpy(h.data(), gaugeSums_.p, sizeof(double) * words, cudaMemcpyDeviceToHost));
        for (size_t k = 0; k < points.size(); ++k) sums[k] = Vec3d{h[3 * k], h[3 * k + 1], h[3 * k + 2]};
    }

    bool flagExclusions(bool deferrable) override {
        if (deferrable) {
            deferredFlag_ = true;  // the next step's cell sort checks, and its one synchronisation reports
            return false;
        }
        phases_.mark("flag");
        CK(cudaMemsetAsync(count_.p, 0, sizeof(uint32_t)));
        flagKernel<<<blocks(n_), kBlock>>>(pos_.p, rho_.p, nb_, n_, exclusionLimits(c_), count_.p);
        CK_LAUNCH("flag");
        const uint32_t cnt = readBack(count_.p, 1)[0];
        phases_.mark("flag read");
        if (cnt) toHost();
        return cnt > 0;
    }

private:
    // With `flag`, the sort also makes the exclusion check of the step before (see cellKeys); what it found
    // comes back with the time-step maxima. The evaluation is then to be made again after the exclusion.
    ForceStats evaluateForces(bool flag) {
        CK(cudaMemsetAsync(stats_.p, 0, kStatWords * sizeof(float)));
        auto* flagged = reinterpret_cast<uint32_t*>(stats_.p + kFlaggedWord);
        sortByCell(flag ? flagged : nullptr);
        phases_.mark("sorted");
        if (c_.mdbc && nb_ > 0) {
            withPeriodicCopies([&](auto copies) {
                mdbcDensityKernel<decltype(in_.kernel), decltype(copies)::value><<<blocks(nb_), kBlock>>>(
                    in_.kernel, in_.support2, view(), idp_.p, normalById_.p, c_.twoD, float(c_.mdbcDetMin), float(mdbcSlack(c_)),
                    float(c_.rho0), eos_, rho_.p, posRho_.p, velPress_.p);
            });
            CK_LAUNCH("mdbcDensity");
            phases_.mark("mdbc");
        }
        launchInteract();
        if (c_.mdbc && nb_ > 0) {
            mdbcNoDensityRate<<<blocks(nb_), kBlock>>>(idp_.p, normalById_.p, nb_, arho_.p);
            CK_LAUNCH("mdbcNoDensityRate");
        }
        phases_.mark("interacted");
        const float* st = readBack(stats_.p, kFlaggedWord + 1);
        maxVel2Fluid_ = st[2];
        ForceStats r{double(st[0]), double(st[1])};
        uint32_t found = 0;
        std::memcpy(&found, st + kFlaggedWord, sizeof(found));
        if (found) {
            toHost();
            r.exclusionsPending = true;
        }
        return r;
    }

    // The step's few scalars come back through pinned memory: one DMA, no staging copy, at the step's one
    // synchronisation (and at an exclusion check that cannot wait for the next sort).
    template <class T> const T* readBack(const T* device, size_t count) {
        CK(cudaMemcpyAsync(pinned_, device, sizeof(T) * count, cudaMemcpyDeviceToHost));
        CK(cudaStreamSynchronize(0));
        return static_cast<const T*>(pinned_);
    }

    DeviceView view() const {
        return {n_, nb_, pos_.p, vel_.p, rho_.p, start_.p, grid_, float(c_.massBound), float(c_.massFluid),
                Vec3f{float(c_.gx), float(c_.gy), float(c_.gz)}, bodies_ ? bodyById_.p : nullptr, bodyMassp_.p,
                idp_.p};
    }
    StepArrays stepArrays() {
        return {n_, nb_, pos_.p, posPre_.p, vel_.p, velPre_.p, rho_.p, rhoPre_.p, ace_.p, arho_.p, float(c_.rho0),
                c_.data2dPosY, grid_};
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
                    const int k = imageIndex(ix, iy, iz);
                    const Vec3d t = g.skewed ? double(ix) * g.tx + double(iy) * g.ty + double(iz) * g.tz
                                             : Vec3d{ix * g.period.x, iy * g.period.y, iz * g.period.z};
                    s.x[k] = float(t.x), s.y[k] = float(t.y), s.z[k] = float(t.z);
                }
        return s;
    }

    // The stresses T = tau/rho the force pass divides: fresh from the velocities (at the start and after an
    // output), otherwise the previous evaluation's, brought into this evaluation's order.
    template <Images kImages> void prepareStress() {
        if (freshStress_)
            spsStressKernel<decltype(in_.kernel), kImages><<<traversalBlocks(n_), kTraversalBlock>>>(
                in_.kernel, in_.support2, *sps_, view(), posRho_.p, velPress_.p, tau_.p, shifts_);
        else
            gatherStress<<<blocks(n_), kBlock>>>(tauById_.p, idp_.p, nb_, n_, tau_.p);
        CK_LAUNCH(freshStress_ ? "spsStress" : "gatherStress");
        freshStress_ = false;
    }

    template <bool kSps> void launchMirrored() {
        const MirrorSums sums{aceRhoSum_.p,     diffusionSum_.p,  nearBoundary_.p,
                              mayTouchWall_.p, strainDiagXySum_.p, strainXzYzSum_.p};
        const SpsView turbulence = kSps ? SpsView{*sps_, tau_.p, tauById_.p, idp_.p} : SpsView{};
        if (kDiffusionApart<In> && n_ > nb_) {
            markMayTouchWall<<<blocks(n_ - nb_), kBlock>>>(view(), mayTouchWall_.p, posRho_.p);
            CK_LAUNCH("markMayTouchWall");
        }
        if (n_ > nb_)
            interactMirrored<In, kSps><<<traversalBlocks(n_ - nb_), kTraversalBlock>>>(in_, view(), posRho_.p,
                                                                                      velPress_.p, sums, stats_.p,
                                                                                      turbulence);
        CK_LAUNCH("interactMirrored");
        finishForces<In, kSps><<<blocks(n_), kBlock>>>(in_, n_, nb_, sums, velPress_.p, view().gravity, ace_.p,
                                                       arho_.p, stats_.p, turbulence);
        CK_LAUNCH("finishForces");
    }

    void launchInteract() {
        if (mirrored_) {
            if constexpr (std::is_same_v<typename In::ViscoType, LaminarViscosity>) {
                if (sps_) {
                    prepareStress<Images::None>();
                    launchMirrored<true>();
                    return;
                }
            }
            launchMirrored<false>();
            return;
        }
        withImages([&](auto images) {
            constexpr Images kImages = decltype(images)::value;
            if constexpr (std::is_same_v<typename In::ViscoType, LaminarViscosity>) {
                if (sps_) {
                    prepareStress<kImages>();
                    interact<In, true, kImages><<<traversalBlocks(n_), kTraversalBlock>>>(
                        in_, view(), posRho_.p, velPress_.p, ace_.p, arho_.p, stats_.p,
                        SpsView{*sps_, tau_.p, tauById_.p, idp_.p}, shifts_);
                    CK_LAUNCH("interact");
                    return;
                }
            }
            interact<In, false, kImages><<<traversalBlocks(n_), kTraversalBlock>>>(
                in_, view(), posRho_.p, velPress_.p, ace_.p, arho_.p, stats_.p, SpsView{}, shifts_);
            CK_LAUNCH("interact");
        });
    }

    // Radix sort of (cell key, index), then every array gathered into the sorted order and packed for the loop;
    // with `flagged`, the exclusion check is made on the way (see cellKeys).
    void sortByCell(uint32_t* flagged) {
        cellKeys<<<blocks(n_), kBlock>>>(grid_, pos_.p, rho_.p, n_, nb_, key_.p, index_.p, exclusionLimits(c_), flagged,
                                         perCell_.p);
        CK_LAUNCH("cellKeys");
        phases_.mark("keys");
        size_t tmp = sortTemp_.n;
        CK(cub::DeviceRadixSort::SortPairs(sortTemp_.p, tmp, key_.p, keyAlt_.p, index_.p, indexAlt_.p, int(n_), 0,
                                           sortBits_));
        phases_.mark("radix sort");
        // start[k] = how many keys are below k, for k in [0, 2 nc]: the sorted keys' lower bounds, without a search.
        tmp = sortTemp_.n;
        CK(cub::DeviceScan::ExclusiveSum(sortTemp_.p, tmp, perCell_.p, start_.p, int(nkeys_ + 1)));
        CK(cudaMemsetAsync(perCell_.p, 0, sizeof(uint32_t) * (nkeys_ + 1)));
        phases_.mark("cell starts");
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
    DeviceBuffer<uint32_t> idp_, idpAlt_, key_, keyAlt_, index_, indexAlt_, start_, perCell_, count_;
    DeviceBuffer<double> columnSums_, gaugeSums_;  // gauges' kernel sums
    DeviceBuffer<Vec3d> gaugePoints_;
    DeviceBuffer<Vec3d> pos_, posAlt_, posPre_, posPreAlt_;  // posPre only for Symplectic
    bool symplectic_ = false;
    DeviceBuffer<Vec3f> vel_, velAlt_, velPre_, velPreAlt_, ace_;
    DeviceBuffer<float> rho_, rhoAlt_, rhoPre_, rhoPreAlt_, arho_, stats_;
    DeviceBuffer<uint8_t> sortTemp_;
    DeviceBuffer<RigidMotionStep> motion_;
    DeviceBuffer<DampingZone> dampingZones_;
    std::vector<DampingZone> dampingHost_;
    DeviceBuffer<Vec3f> normalById_;  // mDBC only
    DeviceBuffer<SymTensor> tau_, tauById_;  // this evaluation's order; the next evaluation's, by particle id
    bool freshStress_ = true;
    DeviceBuffer<float4> posRho_, velPress_;
    bool mirrored_ = false;
    bool bodies_ = false;  // floating bodies
    DeviceBuffer<int16_t> bodyById_;
    DeviceBuffer<float> bodyMassp_;
    DeviceBuffer<Vec3d> bodyCentres_;
    DeviceBuffer<double> bodySums_;
    std::vector<double> bodySumsHost_;
    DeviceBuffer<float4> aceRhoSum_;
    DeviceBuffer<float> diffusionSum_;
    DeviceBuffer<uint8_t> nearBoundary_, mayTouchWall_;
    DeviceBuffer<float4> strainDiagXySum_;
    DeviceBuffer<float2> strainXzYzSum_;
    float maxVel2Fluid_ = 0;
    // stats_: the three maxima of the force pass, the maximum speed of all particles, and the count of the
    // deferred exclusion check (a uint32).
    static constexpr int kSpeedWord = 3, kFlaggedWord = 4, kGaugeWord = 5, kStatWords = 6;
    static constexpr size_t kPinnedBytes = kStatWords * sizeof(float);
    bool deferredFlag_ = false;
    void* pinned_ = nullptr;
    std::optional<SpsTurbulence> sps_;
    PhaseTimer phases_;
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
