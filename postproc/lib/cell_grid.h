#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace coast::post {

// A box that every later query point lies in (lo == hi for one point).
struct QueryBox {
    std::array<double, 3> lo{}, hi{};
};

// Particles binned into cubic cells of one kernel support, so a query visits 27 cells, never all pairs.
class CellGrid {
public:
    static constexpr long kParallelMembers = 65536;  // below, a build runs on one thread
    // pos: 3·n coordinates; only the particles listed in `members` are binned. With `reach`, only those
    // in cells some query inside one of its boxes visits (the cells and their order are the same as
    // without it, so sums come out bit for bit the same); a query elsewhere throws std::logic_error.
    void build(const std::vector<double>& pos, const std::vector<uint32_t>& members, double cellSize,
               const std::vector<QueryBox>* reach = nullptr);

    // Calls f(index, distance) for every binned particle within `radius` (<= cellSize) of p.
    template <class F> void forEachNear(const std::array<double, 3>& p, double radius, F&& f) const {
        forEachSlotNear(p, radius, [&](uint32_t slot, double r) { f(sorted_[slot], r); });
    }
    // The same with the particle's slot in cell order (0..binned()-1) instead of its index.
    template <class F> void forEachSlotNear(const std::array<double, 3>& p, double radius, F&& f) const {
        if (members_ == 0) return;
        const double r2 = radius * radius;
        int64_t c[3];
        for (int k = 0; k < 3; ++k) c[k] = static_cast<int64_t>(std::floor((p[k] - origin_[k]) / size_));
        for (int64_t z = c[2] - 1; z <= c[2] + 1; ++z) {
            if (z < 0 || z >= dims_[2]) continue;
            for (int64_t y = c[1] - 1; y <= c[1] + 1; ++y) {
                if (y < 0 || y >= dims_[1]) continue;
                const int64_t x0 = std::max<int64_t>(c[0] - 1, 0), x1 = std::min<int64_t>(c[0] + 1, dims_[0] - 1);
                if (x0 > x1) continue;
                // Cells of one row are contiguous, so x0..x1 is one range of the sorted list.
                const int64_t row = (z * dims_[1] + y) * dims_[0];
                if (!binnedAll_)
                    for (int64_t x = row + x0; x <= row + x1; ++x)
                        if (!reached_[size_t(x)]) throwOutsideReach();
                // In chunks: the hits are first listed without a branch (most candidates miss, and a
                // mispredicted branch per candidate cost more than the distance), then visited in order.
                const double* q = pos_->data();
                constexpr uint32_t kChunk = 128;
                uint32_t hit[kChunk];
                double hitD2[kChunk];
                for (uint32_t s0 = begin_[row + x0], end = begin_[row + x1 + 1]; s0 < end; s0 += kChunk) {
                    const uint32_t s1 = std::min(end, s0 + kChunk);
                    uint32_t n = 0;
                    for (uint32_t s = s0; s < s1; ++s) {
                        const double* x = &q[3 * size_t(sorted_[s])];
                        const double dx = x[0] - p[0], dy = x[1] - p[1], dz = x[2] - p[2];
                        const double d2 = dx * dx + dy * dy + dz * dz;
                        hit[n] = s;
                        hitD2[n] = d2;
                        n += d2 < r2;
                    }
                    for (uint32_t k = 0; k < n; ++k) f(hit[k], std::sqrt(hitD2[k]));
                }
            }
        }
    }
    double cellSize() const { return size_; }
    size_t binned() const { return sorted_.size(); }
    uint32_t particleAt(uint32_t slot) const { return sorted_[slot]; }

private:
    void markReach(const std::vector<QueryBox>& reach);
    [[noreturn]] static void throwOutsideReach();

    const std::vector<double>* pos_ = nullptr;
    std::array<double, 3> origin_{};
    std::array<int64_t, 3> dims_{};
    double size_ = 0;
    size_t members_ = 0;
    bool binnedAll_ = true;
    std::vector<uint32_t> begin_;     // per cell, first slot in sorted_ (size cells+1)
    std::vector<uint32_t> sorted_;    // particle indices by cell
    std::vector<uint8_t> reached_;    // per cell: some query may visit it (only with a reach)
    std::vector<uint32_t> fill_;      // build's cursor per cell, kept so a rebuild allocates nothing
    std::vector<uint32_t> cellOfMember_;  // build's cell of each member
};

}  // namespace coast::post
