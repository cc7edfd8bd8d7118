// Launch shape of every kernel of the GPU backend, and the block-wide maxima the force pass reports.
#pragma once
#include <cuda_runtime.h>
#include <cstddef>

namespace coast::sph {
namespace {  // internal linkage: included by gpu_backend.cu only

constexpr int kBlock = 128;
inline int blocks(size_t n, int threads = kBlock) { return int((n + threads - 1) / threads); }

// Non-negative floats order like their bit patterns, so atomicMax on the bits is a float max.
__device__ void atomicMaxPositive(float* addr, float v) {
    if (v > 0.f) atomicMax(reinterpret_cast<int*>(addr), __float_as_int(v));
}

// The maximum over a block of kThreads threads, in thread 0; every thread must call it. A block of one warp
// needs no barrier; a larger one ends with one, so that the next call may reuse the shared words.
template <int kThreads = kBlock> __device__ float blockMax(float v) {
    static_assert(kThreads % 32 == 0 && kThreads <= 1024, "whole warps");
    for (int o = 16; o > 0; o >>= 1) v = fmaxf(v, __shfl_down_sync(0xffffffffu, v, o));
    if constexpr (kThreads > 32) {
        __shared__ float warpMax[kThreads / 32];
        int lane = threadIdx.x & 31, warp = threadIdx.x >> 5;
        if (lane == 0) warpMax[warp] = v;
        __syncthreads();
        if (warp == 0) {
            v = lane < kThreads / 32 ? warpMax[lane] : 0.f;
            for (int o = 16; o > 0; o >>= 1) v = fmaxf(v, __shfl_down_sync(0xffffffffu, v, o));
        }
        __syncthreads();
    }
    return v;
}

}  // namespace
}  // namespace coast::sph
