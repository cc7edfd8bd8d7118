// Time integration, boundary motion and the exclusion test, one thread per particle.
#pragma once
#include <cuda_runtime.h>
#include <cstdint>

#include "../physics/damping_zone.h"
#include "../physics/exclusion_rule.h"
#include "../physics/floating_body.h"
#include "../physics/rigid_motion.h"
#include "../physics/surface_column.h"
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
    double posY;  // the plane of 2-D data
    CellGrid grid;
};

// The integration kernels load a particle's state into registers, integrate it there and store it once: through
// the arrays' references, a store to one field could alias the next field's load (the arrays are not restrict),
// which chained the loads behind the stores (ncu, H200, 0.9 M: Verlet at 35% of DRAM bandwidth).

__global__ void verletKernel(StepArrays s, double dt, bool euler) {
    uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= s.n) return;
    float rho = s.rho[i], rhoPre = s.rhoPre[i];
    const float arho = s.arho[i];
    if (i < s.nb) {
        verletBoundary(rho, rhoPre, arho, dt, euler, s.rho0);
    } else {
        Vec3d pos = s.pos[i];
        Vec3f vel = s.vel[i], velPre = s.velPre[i];
        verletFluid(pos, vel, velPre, rho, rhoPre, s.ace[i], arho, dt, euler);
        s.grid.settleFluid(pos, vel, s.posY);
        s.pos[i] = pos, s.vel[i] = vel, s.velPre[i] = velPre;
    }
    s.rho[i] = rho, s.rhoPre[i] = rhoPre;
}

__global__ void symplecticPredictKernel(StepArrays s, double dt) {
    uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= s.n) return;
    float rho = s.rho[i], rhoPre;
    const float arho = s.arho[i];
    if (i < s.nb) {
        symplecticPredictBoundary(rho, rhoPre, arho, dt, s.rho0);
    } else {
        Vec3d pos = s.pos[i], posPre;
        Vec3f vel = s.vel[i], velPre;
        symplecticPredictFluid(pos, vel, rho, posPre, velPre, rhoPre, s.ace[i], arho, dt);
        s.pos[i] = pos, s.vel[i] = vel, s.posPre[i] = posPre, s.velPre[i] = velPre;
    }
    s.rho[i] = rho, s.rhoPre[i] = rhoPre;
}

__global__ void symplecticCorrectKernel(StepArrays s, double dt) {
    uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= s.n) return;
    const float rhoPre = s.rhoPre[i], arho = s.arho[i];
    float rho = s.rho[i];
    if (i < s.nb) {
        s.rho[i] = clampBoundaryDensity(symplecticDensity(rhoPre, rho, arho, dt), s.rho0);
        return;
    }
    const Vec3d posPre = s.posPre[i];
    const Vec3f velPre = s.velPre[i];
    Vec3d pos;
    Vec3f vel;
    symplecticCorrectFluid(pos, vel, rho, posPre, velPre, rhoPre, s.ace[i], arho, dt);
    s.grid.settleFluid(pos, vel, s.posY);
    s.pos[i] = pos, s.vel[i] = vel, s.rho[i] = rho;
}

__global__ void maxSpeedKernel(const Vec3f* vel, uint32_t from, uint32_t n, float* out) {
    uint32_t i = from + blockIdx.x * blockDim.x + threadIdx.x;
    float v = i < n ? norm2(vel[i]) : 0.f;
    v = blockMax(v);
    if (threadIdx.x == 0) atomicMaxPositive(out, v);
}

__global__ void dampKernel(const DampingZone* zones, int nzones, const Vec3d* pos, Vec3f* vel, uint32_t nb,
                           uint32_t n, double dt) {
    const uint32_t i = nb + blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= n) return;
    const Vec3d p = pos[i];
    Vec3f v = vel[i];
    for (int k = 0; k < nzones; ++k) dampVelocity(zones[k], p, v, dt);
    vel[i] = v;
}

// The maxz gauge: z - zmin + 1 of the fluid in the column, maximised (positive, so float bits order as ints).
__global__ void fluidMaxZKernel(MaxZColumn col, const Vec3d* pos, uint32_t nb, uint32_t n, float* out) {
    const uint32_t i = nb + blockIdx.x * blockDim.x + threadIdx.x;
    float v = 0.f;
    if (i < n) {
        const Vec3d p = pos[i];
        if (inMaxZColumn(col, p.x, p.y, p.z)) v = float(p.z - col.zmin + 1.0);
    }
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

// Floating bodies: each body particle's pair-term mass times its acceleration, and its moment about the body's
// centre, added into six doubles per body (force, then moment).
__global__ void bodySumsKernel(const uint32_t* idp, const Vec3d* pos, const Vec3f* ace, const int16_t* bodyById,
                               const float* massp, const Vec3d* centres, uint32_t nb, double* sums) {
    const uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= nb) return;
    const int k = bodyById[idp[i]];
    if (k < 0) return;
    const double m = massp[k];
    const Vec3f a = ace[i];
    BodyForceSums s;
    addToBodySums(s, pos[i] - centres[k], Vec3d{m * a.x, m * a.y, m * a.z});
    double* out = sums + 6 * k;
    atomicAdd(out + 0, s.force.x), atomicAdd(out + 1, s.force.y), atomicAdd(out + 2, s.force.z);
    atomicAdd(out + 3, s.moment.x), atomicAdd(out + 4, s.moment.y), atomicAdd(out + 5, s.moment.z);
}

__global__ void flagKernel(const Vec3d* pos, const float* rho, uint32_t nb, uint32_t n, ExclusionLimits l, uint32_t* count) {
    uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n && exclusionOf(l, pos[i], rho[i], i < nb) != Exclusion::Kept) atomicAdd(count, 1u);
}

}  // namespace
}  // namespace coast::sph
