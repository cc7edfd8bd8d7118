#include "cpu_backend.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "../physics/kernel_cubic_spline.h"
#include "../physics/kernel_wendland.h"
#include "../physics/time_integration.h"
#include "boundary_motion.h"

namespace coast::sph {

CpuBackend::CpuBackend(const SimConfig& c, ParticleState& s) : c_(c), s_(s), eval_(makeCpuForceEvaluator(c)) {
    cells_.configure(makeSimulationGrid(c));
    f_.resize(s.idp.capacity());
}

size_t CpuBackend::bytesPerParticle() const {
    return sizeof(uint32_t) + 2 * sizeof(Vec3d) + 2 * sizeof(Vec3f) + 2 * sizeof(float)  // state
           + sizeof(Vec3f) + 2 * sizeof(float)                                          // forces, pressure
           + 2 * sizeof(uint32_t);                                                      // cell sort
}

size_t CpuBackend::bytesForCells() const { return 3 * (cells_.cellCount() + 1) * sizeof(uint32_t); }

ForceStats CpuBackend::computeForces() {
    cells_.sortParticles(s_);
    if (c_.mdbc) eval_->mdbcDensity(s_, cells_);
    ForceStats st = eval_->compute(s_, cells_, f_);
    Vec3f g{float(c_.gx), float(c_.gy), float(c_.gz)};
    for (size_t i = s_.nBound; i < s_.n; ++i) f_.ace[i] += g;
    return st;
}

double CpuBackend::maxSpeed(bool all) {
    double m = 0;
    for (size_t i = all ? 0 : s_.nBound; i < s_.n; ++i) m = std::max(m, double(norm2(s_.vel[i])));
    return std::sqrt(m);
}

void CpuBackend::verlet(double dt, bool euler) {
    const float rho0 = float(c_.rho0);
    #pragma omp parallel for schedule(static)
    for (long long ii = 0; ii < (long long)s_.n; ++ii) {
        size_t i = size_t(ii);
        if (i < s_.nBound) {
            verletBoundary(s_.rho[i], s_.rhoPre[i], f_.arho[i], dt, euler, rho0);
            continue;
        }
        verletFluid(s_.pos[i], s_.vel[i], s_.velPre[i], s_.rho[i], s_.rhoPre[i], f_.ace[i], f_.arho[i], dt, euler);
        cells_.grid().settleFluid(s_.pos[i], s_.vel[i], c_.data2dPosY);
    }
}

void CpuBackend::symplecticPredict(double dt) {
    const float rho0 = float(c_.rho0);
    #pragma omp parallel for schedule(static)
    for (long long ii = 0; ii < (long long)s_.n; ++ii) {
        size_t i = size_t(ii);
        if (i < s_.nBound) symplecticPredictBoundary(s_.rho[i], s_.rhoPre[i], f_.arho[i], dt, rho0);
        else
            symplecticPredictFluid(s_.pos[i], s_.vel[i], s_.rho[i], s_.posPre[i], s_.velPre[i], s_.rhoPre[i], f_.ace[i],
                                   f_.arho[i], dt);
    }
}

void CpuBackend::symplecticCorrect(double dt) {
    const float rho0 = float(c_.rho0);
    #pragma omp parallel for schedule(static)
    for (long long ii = 0; ii < (long long)s_.n; ++ii) {
        size_t i = size_t(ii);
        if (i < s_.nBound) {
            s_.rho[i] = clampBoundaryDensity(symplecticDensity(s_.rhoPre[i], s_.rho[i], f_.arho[i], dt), rho0);
            continue;
        }
        symplecticCorrectFluid(s_.pos[i], s_.vel[i], s_.rho[i], s_.posPre[i], s_.velPre[i], s_.rhoPre[i], f_.ace[i],
                               f_.arho[i], dt);
        cells_.grid().settleFluid(s_.pos[i], s_.vel[i], c_.data2dPosY);
    }
}

void CpuBackend::floatingSums(const std::vector<Vec3d>& centres, std::vector<BodyForceSums>& sums) {
    sums.assign(centres.size(), BodyForceSums{});
    if (s_.bodyById.empty()) return;
    // Sequential and in particle order: the sums (a few thousand particles) are the same on every run.
    for (size_t i = 0; i < s_.nBound; ++i) {
        const int k = s_.bodyById[s_.idp[i]];
        if (k < 0) continue;
        const Vec3f a = f_.ace[i];
        const double m = s_.bodyMassp[size_t(k)];
        addToBodySums(sums[size_t(k)], s_.pos[i] - centres[size_t(k)], Vec3d{m * a.x, m * a.y, m * a.z});
    }
}

void CpuBackend::moveBoundaries(const std::vector<RigidMotionStep>& steps) {
    for (size_t i = 0; i < s_.nBound; ++i)
        for (const auto& m : steps)
            if (s_.idp[i] >= m.idBegin && s_.idp[i] < m.idEnd) applyRigidStep(m, s_.pos[i], s_.vel[i]);
    if (!s_.normalById.empty()) rotateNormals(steps, s_.normalById);
}

void CpuBackend::shepard() {
    cells_.sortParticles(s_);
    eval_->shepard(s_, cells_);
}

void CpuBackend::damp(const std::vector<DampingZone>& zones, double dt) {
    #pragma omp parallel for schedule(static)
    for (long long ii = (long long)s_.nBound; ii < (long long)s_.n; ++ii)
        for (const DampingZone& z : zones) dampVelocity(z, s_.pos[size_t(ii)], s_.vel[size_t(ii)], dt);
}

double CpuBackend::fluidMaxZ(const MaxZColumn& col) {
    double best = -double(std::numeric_limits<float>::max());
    for (size_t i = s_.nBound; i < s_.n; ++i)
        if (inMaxZColumn(col, s_.pos[i].x, s_.pos[i].y, s_.pos[i].z)) best = std::max(best, s_.pos[i].z);
    return best;
}

void CpuBackend::columnKernelSums(const SurfaceColumn& col, std::vector<double>& sums) {
    sums.assign(size_t(std::max(col.n, 0)), 0.0);
    const double support2 = 4 * c_.h * c_.h;
    auto sweep = [&](const auto& kernel) {
        for (size_t i = s_.nBound; i < s_.n; ++i)
            addToColumn(kernel, support2, col, s_.pos[i].x, s_.pos[i].y, s_.pos[i].z, c_.massFluid / s_.rho[i],
                        [&](int k, double v) { sums[size_t(k)] += v; });
    };
    if (c_.kernel == KernelKind::CubicSpline) sweep(CubicSplineKernelT<double>::make(c_.h, c_.twoD));
    else sweep(WendlandKernelT<double>::make(c_.h, c_.twoD));
}

void CpuBackend::pointVelocitySums(const std::vector<Vec3d>& points, std::vector<Vec3d>& sums) {
    sums.assign(points.size(), Vec3d{0, 0, 0});
    const double support2 = 4 * c_.h * c_.h;
    auto sweep = [&](const auto& kernel) {
        for (size_t k = 0; k < points.size(); ++k)
            for (size_t i = s_.nBound; i < s_.n; ++i)
                addToVelocityGauge(kernel, support2, points[k].x, points[k].y, points[k].z, s_.pos[i].x, s_.pos[i].y,
                                   s_.pos[i].z, c_.massFluid / s_.rho[i], s_.vel[i].x, s_.vel[i].y, s_.vel[i].z,
                                   [&](double vx, double vy, double vz) { sums[k] = sums[k] + Vec3d{vx, vy, vz}; });
    };
    if (c_.kernel == KernelKind::CubicSpline) sweep(CubicSplineKernelT<double>::make(c_.h, c_.twoD));
    else sweep(WendlandKernelT<double>::make(c_.h, c_.twoD));
}

}  // namespace coast::sph
