// Time integration, boundary motion and the exclusion test, one thread per particle.
#pragma once
#include <cuda_runtime.h>
#include <cstdint>

#include "../physics/exclusion_rule.h"
#include "../physics/rigid_motion.h"
#include "../physics/time_integration.h"
#include "../solver/cell_grid.h"
#include "block_reduce.cuh"

namespace coast::sph {
namespace {  // internal linkage: included by gpu_backend.cu only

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

__global__ void flagKernel(const Vec3d* pos, const float* rho, uint32_t nb, uint32_t n, ExclusionLimits l, uint32_t* count) {
    uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n && exclusionOf(l, pos[i], rho[i], i < nb) != Exclusion::Kept) atomicAdd(count, 1u);
}

}  // namespace
}  // namespace coast::sph
