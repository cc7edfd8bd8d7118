// Launch shape of every kernel of the GPU backend, and the block-wide maxima the force pass reports.
#pragma once
#include <cuda_runtime.h>
#include <cstddef>

namespace coast::sph {
namespace {  // internal linkage: included by gpu_backend.cu only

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

}  // namespace
}  // namespace coast::sph
