#include "cell_grid.h"

#include <algorithm>
#include <limits>

#include "coast/error.h"
#include "large_buffer.h"

namespace coast::post {

void CellGrid::build(const std::vector<double>& pos, const std::vector<uint32_t>& members, double cellSize) {
    if (!(cellSize > 0)) throw UsageError("cell size must be positive");
    pos_ = &pos;
    size_ = cellSize;
    members_ = members.size();
    resizeLarge(sorted_, members.size());
    if (members.empty()) return;
    std::array<double, 3> lo, hi;
    lo.fill(std::numeric_limits<double>::max());
    hi.fill(std::numeric_limits<double>::lowest());
    for (uint32_t i : members)
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], pos[3 * size_t(i) + k]);
            hi[k] = std::max(hi[k], pos[3 * size_t(i) + k]);
        }
    origin_ = lo;
    int64_t cells = 1;
    for (int k = 0; k < 3; ++k) {
        dims_[k] = static_cast<int64_t>((hi[k] - lo[k]) / size_) + 1;
        cells *= dims_[k];
    }
    if (cells > int64_t(1) << 31)
        throw FormatError("", "cell grid", "particles spread over too many cells (a particle far outside the domain?)");
    auto cellOf = [&](uint32_t i) {
        const double* p = &pos[3 * size_t(i)];
        int64_t c[3];
        for (int k = 0; k < 3; ++k) c[k] = std::min<int64_t>(static_cast<int64_t>((p[k] - lo[k]) / size_), dims_[k] - 1);
        return (c[2] * dims_[1] + c[1]) * dims_[0] + c[0];
    };
    // Counting sort by cell: count, prefix sum, fill.
    begin_.assign(static_cast<size_t>(cells) + 1, 0);
    for (uint32_t i : members) ++begin_[cellOf(i) + 1];
    for (size_t c = 1; c < begin_.size(); ++c) begin_[c] += begin_[c - 1];
    fill_.assign(begin_.begin(), begin_.end() - 1);
    for (uint32_t i : members) sorted_[fill_[cellOf(i)]++] = i;
}

}  // namespace coast::post
