#pragma once

// Hot loops compiled a second time for x86-64-v3 (AVX2), the copy chosen at run time by the CPU. Where the
// compiler can make such copies, COAST_X86_64_V3 is defined and COAST_X86_64_V3_COPY marks the function to
// compile for it (everything it calls inlined into it); hasX86_64V3() says whether this CPU runs them. (Not
// target_clones: GCC 12 takes its dispatcher for a function that cannot throw, and an exception through it
// calls std::terminate.)
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define COAST_X86_64_V3 1
#define COAST_X86_64_V3_COPY __attribute__((target("arch=x86-64-v3"), flatten))
#endif

namespace coast {

inline bool hasX86_64V3() {
#ifdef COAST_X86_64_V3
    static const bool v3 = __builtin_cpu_supports("x86-64-v3");
    return v3;
#else
    return false;
#endif
}

}  // namespace coast
