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
    const long nm = static_cast<long>(members.size());
    const uint32_t* mem = members.data();
    const double* xyz = pos.data();
#pragma omp parallel
    {
        std::array<double, 3> l = lo, h = hi;
#pragma omp for schedule(static) nowait
        for (long m = 0; m < nm; ++m)
            for (int k = 0; k < 3; ++k) {
                const double v = xyz[3 * size_t(mem[m]) + k];
                l[k] = std::min(l[k], v);
                h[k] = std::max(h[k], v);
            }
#pragma omp critical
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], l[k]);
            hi[k] = std::max(hi[k], h[k]);
        }
    }
    origin_ = lo;
    int64_t cells = 1;
    for (int k = 0; k < 3; ++k) {
        dims_[k] = static_cast<int64_t>((hi[k] - lo[k]) / size_) + 1;
        cells *= dims_[k];
    }
    if (cells > int64_t(1) << 31)
        throw FormatError("", "cell grid", "particles spread over too many cells (a particle far outside the domain?)");
    // The cell of every member once (in parallel: three divisions each), then a counting sort by cell
    // (count, prefix sum, fill), which keeps the members' order within a cell.
    resizeLarge(cellOfMember_, members.size());
    uint32_t* cellOf = cellOfMember_.data();
    const double size = size_;
    const std::array<int64_t, 3> dims = dims_;
#pragma omp parallel for schedule(static)
    for (long m = 0; m < nm; ++m) {
        const double* p = &xyz[3 * size_t(mem[m])];
        int64_t c[3];
        for (int k = 0; k < 3; ++k) c[k] = std::min<int64_t>(static_cast<int64_t>((p[k] - lo[k]) / size), dims[k] - 1);
        cellOf[m] = static_cast<uint32_t>((c[2] * dims[1] + c[1]) * dims[0] + c[0]);
    }
    begin_.assign(static_cast<size_t>(cells) + 1, 0);
    for (long m = 0; m < nm; ++m) ++begin_[cellOf[m] + 1];
    for (size_t c = 1; c < begin_.size(); ++c) begin_[c] += begin_[c - 1];
    fill_.assign(begin_.begin(), begin_.end() - 1);
    for (long m = 0; m < nm; ++m) sorted_[fill_[cellOf[m]]++] = mem[m];
}

}  // namespace coast::post
