#include "particle_filter.h"

#include <numeric>

#include <algorithm>

#include "large_buffer.h"
#include "tool_options.h"

namespace coast::post {

void ParticleFilter::setTypes(const std::string& onlyType) {
    auto chosen = parseSelection(onlyType, {"bound", "fixed", "moving", "floating", "fluid"},
                                 {"fixed", "moving", "floating", "fluid"}, "-onlytype");
    types_ = {false, false, false, false};
    for (const auto& c : chosen) {
        if (c == "bound") types_[0] = types_[1] = types_[2] = true;
        if (c == "fixed") types_[0] = true;
        if (c == "moving") types_[1] = true;
        if (c == "floating") types_[2] = true;
        if (c == "fluid") types_[3] = true;
    }
}

void ParticleFilter::setBox(const std::array<double, 3>& min, const std::array<double, 3>& max) {
    hasBox_ = true;
    min_ = min;
    max_ = max;
}

ParticleFilter ParticleFilter::within(const std::array<double, 3>& min, const std::array<double, 3>& max) const {
    ParticleFilter f = *this;
    for (int k = 0; k < 3; ++k) {
        f.min_[k] = hasBox_ ? std::max(min_[k], min[k]) : min[k];
        f.max_[k] = hasBox_ ? std::min(max_[k], max[k]) : max[k];
    }
    f.hasBox_ = true;
    return f;
}

void ParticleFilter::select(const PartSnapshot& s, const CaseBlocks& blocks, std::vector<uint32_t>& keep) const {
    keep.clear();
    const size_t n = s.size();
    reserveLarge(keep, n);
    if (keepsEverything()) {
        keep.resize(n);
        std::iota(keep.begin(), keep.end(), 0u);
        return;
    }
    BlockLookup lookup(blocks);
    for (size_t i = 0; i < n; ++i) {
        if (!keeps(lookup, s.idp[i], &s.pos[3 * i])) continue;
        keep.push_back(static_cast<uint32_t>(i));
    }
}

}  // namespace coast::post
