#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace coast::post {

// Particles binned into cubic cells of one kernel support, so a query visits 27 cells, never all pairs.
class CellGrid {
public:
    // pos: 3·n coordinates; only the particles listed in `members` are binned.
    void build(const std::vector<double>& pos, const std::vector<uint32_t>& members, double cellSize);

    // Calls f(index) for every binned particle within `radius` (<= cellSize) of p.
    template <class F> void forEachNear(const std::array<double, 3>& p, double radius, F&& f) const {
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
                for (uint32_t s = begin_[row + x0]; s < begin_[row + x1 + 1]; ++s) {
                    const uint32_t i = sorted_[s];
                    const double* q = &pos_->data()[3 * size_t(i)];
                    const double dx = q[0] - p[0], dy = q[1] - p[1], dz = q[2] - p[2];
                    const double d2 = dx * dx + dy * dy + dz * dz;
                    if (d2 < r2) f(i, std::sqrt(d2));
                }
            }
        }
    }
    double cellSize() const { return size_; }

private:
    const std::vector<double>* pos_ = nullptr;
    std::array<double, 3> origin_{};
    std::array<int64_t, 3> dims_{};
    double size_ = 0;
    size_t members_ = 0;
    std::vector<uint32_t> begin_;   // per cell, first slot in sorted_ (size cells+1)
    std::vector<uint32_t> sorted_;  // particle indices by cell
    std::vector<uint32_t> fill_;    // build's cursor per cell, kept so a rebuild allocates nothing
    std::vector<uint32_t> cellOfMember_;  // build's cell of each member
};

}  // namespace coast::post
