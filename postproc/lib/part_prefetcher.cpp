#include "part_prefetcher.h"

#include "coast/error.h"

namespace coast::post {

PartPrefetcher::PartPrefetcher(std::vector<PartFileRef> parts, bool inBackground)
    : parts_(std::move(parts)), inBackground_(inBackground) {}

PartPrefetcher::~PartPrefetcher() {
    if (pending_.valid()) pending_.wait();
}

void PartPrefetcher::start(size_t index) {
    if (index >= parts_.size()) return;
    PartSnapshot* dst = &buffers_[index % 2];
    const std::string path = parts_[index].path;
    pending_ = std::async(std::launch::async, [dst, path] { readSnapshot(path, *dst); });
}

PartSnapshot& PartPrefetcher::next() {
    if (next_ >= parts_.size()) throw UsageError("PartPrefetcher: no more parts");
    if (!inBackground_) {
        PartSnapshot& s = buffers_[next_ % 2];
        if (readAhead_ != next_) readSnapshot(parts_[next_].path, s);
        readAhead_ = SIZE_MAX;
        ++next_;
        return s;
    }
    if (next_ == 0) start(0);
    pending_.get();  // rethrows a read error of this part
    PartSnapshot& current = buffers_[next_ % 2];
    ++next_;
    start(next_);  // into the other buffer, which the caller has finished with
    return current;
}

std::function<void()> PartPrefetcher::readAheadTask() {
    if (inBackground_) throw UsageError("PartPrefetcher: reads ahead in the background already");
    if (next_ >= parts_.size()) return {};
    return [this, index = next_] {
        readSnapshot(parts_[index].path, buffers_[index % 2]);
        readAhead_ = index;
    };
}

}  // namespace coast::post
