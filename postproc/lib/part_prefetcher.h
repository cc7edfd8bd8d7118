#pragma once
#include <cstdint>
#include <functional>
#include <future>
#include <vector>

#include "part_series.h"
#include "part_snapshot.h"

namespace coast::post {

// Hands out the snapshots of a list of parts in order, reading the next one in the background while
// the caller works on the current one, so reading and writing overlap. Two buffers, reused.
// Without `inBackground`, the caller runs the read of the next part itself (readAheadTask) as one more task
// of its own parallel work: a background thread competing with that work made it wait for the read with
// a core idle.
class PartPrefetcher {
public:
    explicit PartPrefetcher(std::vector<PartFileRef> parts, bool inBackground = true);
    ~PartPrefetcher();
    PartPrefetcher(const PartPrefetcher&) = delete;
    PartPrefetcher& operator=(const PartPrefetcher&) = delete;

    size_t size() const { return parts_.size(); }
    // The next part (read errors surface here); the snapshot returned before stays valid until this call.
    PartSnapshot& next();
    // Without inBackground: the read of the part after the one next() returned last into the other buffer
    // (empty after the last part). Run it at most once, before the next call of next(); its read errors are
    // thrown from it.
    std::function<void()> readAheadTask();

private:
    void start(size_t index);
    std::vector<PartFileRef> parts_;
    PartSnapshot buffers_[2];
    std::future<void> pending_;
    size_t next_ = 0;
    bool inBackground_ = true;
    size_t readAhead_ = SIZE_MAX;  // without inBackground: the part a task has read into its buffer
};

}  // namespace coast::post
