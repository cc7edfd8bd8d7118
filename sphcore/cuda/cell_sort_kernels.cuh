// The per-step cell sort on the GPU: cell keys, cell starts, and the gather of every array into the sorted order.
#pragma once
#include <cuda_runtime.h>
#include <cstdint>

#include "../physics/exclusion_rule.h"
#include "../physics/tait_eos.h"
#include "../physics/vec3.h"
#include "../solver/cell_grid.h"

namespace coast::sph {
namespace {  // internal linkage: included by gpu_backend.cu only

// With `flagged`, the exclusion check of the step that just ended rides on the sort: fluid to exclude gets the
// key past every cell (sorted last, in no cell's range, so no neighbour sees it) and is counted, as is a broken
// boundary particle. Each key is also counted into perCell (zeroed before), the cell starts' exclusive sum: one
// atomic per run of equal keys in a warp, since the particles arrive in the last sort's order.
__global__ void cellKeys(CellGrid g, const Vec3d* pos, const float* rho, uint32_t n, uint32_t nb, uint32_t* key,
                         uint32_t* index, ExclusionLimits limits, uint32_t* flagged, uint32_t* perCell) {
    uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= n) return;
    const Vec3d p = pos[i];
    const uint32_t nc = uint32_t(g.cellCount());
    index[i] = i;
    const bool excluded = flagged && exclusionOf(limits, p, rho[i], i < nb) != Exclusion::Kept;
    if (excluded) atomicAdd(flagged, 1u);
    uint32_t k;
    if (excluded && i >= nb) {
        k = 2 * nc;
    } else {
        int cx, cy, cz;
        g.cellCoords(p, cx, cy, cz);
        // Boundary keys first: the sort keeps boundaries in [0, nb) and fluid after them.
        k = uint32_t(g.cellIndex(cx, cy, cz)) + (i >= nb ? nc : 0u);
    }
    key[i] = k;
    const uint32_t peers = __match_any_sync(__activemask(), k);
    if (uint32_t(__ffs(peers) - 1) == (threadIdx.x & 31u)) atomicAdd(perCell + k, uint32_t(__popc(peers)));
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

}  // namespace
}  // namespace coast::sph
