#pragma once
#include <cstdint>
#include <future>
#include <vector>

#include "part_series.h"
#include "part_snapshot.h"

namespace coast::post {

// Hands out the snapshots of a list of parts in order, reading the next one in the background while
// the caller works on the current one, so reading and writing overlap. Two buffers, reused.
// (measuretool's scatter reads its parts in slices instead: ScatterInterpolator.)
class PartPrefetcher {
public:
    explicit PartPrefetcher(std::vector<PartFileRef> parts);
    ~PartPrefetcher();
    PartPrefetcher(const PartPrefetcher&) = delete;
    PartPrefetcher& operator=(const PartPrefetcher&) = delete;

    size_t size() const { return parts_.size(); }
    // The next part (read errors surface here); the snapshot returned before stays valid until this call.
    PartSnapshot& next();

private:
    void start(size_t index);
    std::vector<PartFileRef> parts_;
    PartSnapshot buffers_[2];
    std::future<void> pending_;
    size_t next_ = 0;
};

}  // namespace coast::post
