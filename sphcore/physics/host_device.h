#pragma once
// Physics terms are compiled for both backends: plain inline functions on the host, __host__ __device__ under nvcc.
#if defined(__CUDACC__)
#define COAST_HD __host__ __device__ __forceinline__
#else
#define COAST_HD inline
#endif

#include <cmath>

namespace coast::sph {
// 1/sqrt(x): one hardware instruction on the GPU, from which a pair gets both r and 1/r.
COAST_HD float reciprocalSqrt(float x) {
#if defined(__CUDA_ARCH__)
    return rsqrtf(x);
#else
    return 1.f / std::sqrt(x);
#endif
}
}  // namespace coast::sph
