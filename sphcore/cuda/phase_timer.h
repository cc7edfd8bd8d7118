// Where a GPU step's time goes, kernels and the gaps between them: CUDA events at marks in the stream, enabled
// by COAST_GPU_PHASES=1 (a benchmark aid; off, a mark costs one branch). The mean time from each mark to the
// next is printed at the end of the run.
#pragma once
#include <cuda_runtime.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace coast::sph {

class PhaseTimer {
public:
    PhaseTimer() : on_(std::getenv("COAST_GPU_PHASES") != nullptr) {}
    PhaseTimer(const PhaseTimer&) = delete;
    PhaseTimer& operator=(const PhaseTimer&) = delete;

    ~PhaseTimer() {
        if (on_ && steps_ > 0) {
            double total = 0;
            for (const Interval& s : sums_) total += s.ms;
            std::fprintf(stderr, "GPU phases, ms per step over %d steps (total %.4f):\n", steps_, total / steps_);
            for (const Interval& s : sums_)
                std::fprintf(stderr, "  %-40s %.4f\n", (s.from + " -> " + s.to).c_str(), s.ms / steps_);
        }
        for (auto& m : marks_) cudaEventDestroy(m.event);
        for (auto e : pool_) cudaEventDestroy(e);
    }

    // A step starts. The step before the previous one is added up (its marks completed long ago, so no
    // synchronisation is added); the first steps are left out as warm-up.
    void stepStart(const char* label) {
        if (!on_) return;
        size_t prev = marks_.size();
        for (size_t k = 1; k < marks_.size(); ++k)
            if (marks_[k].start) prev = k;
        if (prev < marks_.size()) {
            if (++seen_ > kWarmup) {
                for (size_t k = 0; k < prev; ++k) add(marks_[k].label, marks_[k + 1].label, elapsed(k));
                ++steps_;
            }
            for (size_t k = 0; k < prev; ++k) pool_.push_back(marks_[k].event);
            marks_.erase(marks_.begin(), marks_.begin() + long(prev));
        }
        mark(label, true);
    }

    void mark(const char* label, bool start = false) {
        if (!on_) return;
        cudaEvent_t e;
        if (pool_.empty()) cudaEventCreate(&e);
        else e = pool_.back(), pool_.pop_back();
        cudaEventRecord(e, 0);
        marks_.push_back({label, e, start});
    }

private:
    static constexpr int kWarmup = 20;
    struct Mark { const char* label; cudaEvent_t event; bool start; };
    struct Interval { std::string from, to; double ms; };

    double elapsed(size_t k) {
        float ms = 0;
        cudaEventSynchronize(marks_[k + 1].event);
        cudaEventElapsedTime(&ms, marks_[k].event, marks_[k + 1].event);
        return ms;
    }
    void add(const char* from, const char* to, double ms) {
        for (Interval& s : sums_)
            if (s.from == from && s.to == to) { s.ms += ms; return; }
        sums_.push_back({from, to, ms});
    }

    bool on_;
    int seen_ = 0, steps_ = 0;
    std::vector<Mark> marks_;
    std::vector<cudaEvent_t> pool_;
    std::vector<Interval> sums_;
};

}  // namespace coast::sph
