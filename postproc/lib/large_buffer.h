#pragma once
#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace coast::post {

// Sizes a vector that holds a whole array of a part (megabytes). The first time it is that large, its
// fresh memory is asked to be backed by 2 MiB pages (madvise; a hint the kernel may ignore) and populated
// before it is touched: the first touch of 4 KiB pages costs one page fault each, which on a virtual machine is most
// of the time a tool spends on its first part (~0.3 s per 88 MB measured). Later calls with the same size
// reuse the memory untouched.
template <class T> void resizeLarge(std::vector<T>& v, size_t n) {
    constexpr size_t kHuge = size_t(2) << 20;
    if (n > v.capacity() && n * sizeof(T) >= 2 * kHuge) {
        std::vector<T>().swap(v);  // nothing worth keeping: the content is overwritten by the caller
        v.reserve(n);
        const uintptr_t a = reinterpret_cast<uintptr_t>(v.data()), e = a + n * sizeof(T);
        const uintptr_t a2 = (a + kHuge - 1) & ~(kHuge - 1), e2 = e & ~(kHuge - 1);
        if (e2 > a2) ::madvise(reinterpret_cast<void*>(a2), e2 - a2, MADV_HUGEPAGE);
#ifdef MADV_POPULATE_WRITE
        // And faulted in by one call: page by page, on this VM, the first touch of a part's buffer took
        // 200-500 ms, populated 50 ms. Where the kernel refuses, the pages fault in as before.
        const uintptr_t p0 = a & ~uintptr_t(4095);
        ::madvise(reinterpret_cast<void*>(p0), e - p0, MADV_POPULATE_WRITE);
#endif
    }
    v.resize(n);
}

// The same for a vector about to be filled by push_back: room for n without reallocation.
template <class T> void reserveLarge(std::vector<T>& v, size_t n) {
    if (n <= v.capacity()) return;
    const size_t keep = v.size();
    std::vector<T> old;
    old.swap(v);
    resizeLarge(v, n);
    v.resize(keep);
    std::copy(old.begin(), old.end(), v.begin());
}

}  // namespace coast::post
