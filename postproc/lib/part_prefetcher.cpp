#include "part_prefetcher.h"

#include "coast/error.h"

namespace coast::post {

PartPrefetcher::PartPrefetcher(std::vector<PartFileRef> parts) : parts_(std::move(parts)) {}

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
    if (next_ == 0) start(0);
    pending_.get();  // rethrows a read error of this part
    PartSnapshot& current = buffers_[next_ % 2];
    ++next_;
    start(next_);  // into the other buffer, which the caller has finished with
    return current;
}

}  // namespace coast::post
