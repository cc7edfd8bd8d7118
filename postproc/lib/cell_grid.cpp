#include "cell_grid.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "coast/error.h"
#include "large_buffer.h"

namespace coast::post {

void CellGrid::build(const std::vector<double>& pos, const std::vector<uint32_t>& members, double cellSize,
                     const std::vector<QueryBox>* reach) {
    if (!(cellSize > 0)) throw UsageError("cell size must be positive");
    pos_ = &pos;
    size_ = cellSize;
    members_ = members.size();
    binnedAll_ = reach == nullptr;
    if (members.empty()) {
        sorted_.clear();
        return;
    }
    // The bounds of every member (not only of the binned ones): they fix the cells, so a reach never
    // changes which cell a particle is in, nor the order of a query's sums.
    std::array<double, 3> lo, hi;
    lo.fill(std::numeric_limits<double>::max());
    hi.fill(std::numeric_limits<double>::lowest());
    const long nm = static_cast<long>(members.size());
    const uint32_t* mem = members.data();
    const double* xyz = pos.data();
    // Few members (a grid for gauges) run on this thread: waking the other, which the part reader may be
    // holding, costs milliseconds.
    const bool parallel = nm >= kParallelMembers;
#pragma omp parallel if (parallel)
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
    if (!binnedAll_) markReach(*reach);
    // The cell of every member (in parallel: three divisions each), then those binned counted by cell
    // and placed by a counting sort, which keeps the members' order within a cell.
    resizeLarge(cellOfMember_, members.size());
    uint32_t* cellOf = cellOfMember_.data();
    const double size = size_;
    const std::array<int64_t, 3> dims = dims_;
#pragma omp parallel for schedule(static) if (parallel)
    for (long m = 0; m < nm; ++m) {
        const double* p = &xyz[3 * size_t(mem[m])];
        int64_t c[3];
        for (int k = 0; k < 3; ++k) c[k] = std::min<int64_t>(static_cast<int64_t>((p[k] - lo[k]) / size), dims[k] - 1);
        cellOf[m] = static_cast<uint32_t>((c[2] * dims[1] + c[1]) * dims[0] + c[0]);
    }
    begin_.assign(static_cast<size_t>(cells) + 1, 0);
    const uint8_t* reached = binnedAll_ ? nullptr : reached_.data();
    for (long m = 0; m < nm; ++m)
        if (!reached || reached[cellOf[m]]) ++begin_[cellOf[m] + 1];
    for (size_t c = 1; c < begin_.size(); ++c) begin_[c] += begin_[c - 1];
    fill_.assign(begin_.begin(), begin_.end() - 1);
    reserveLarge(sorted_, members.size());  // room for every member: a part binning more reallocates nothing
    sorted_.resize(begin_.back());
    for (long m = 0; m < nm; ++m)
        if (!reached || reached[cellOf[m]]) sorted_[fill_[cellOf[m]]++] = mem[m];
}

void CellGrid::markReach(const std::vector<QueryBox>& reach) {
    // A query at p visits the cells floor((p - origin) / size) ± 1 on each axis; floor is monotone, so
    // the cells of a box's corners, grown by one, hold every cell any query inside it visits.
    reached_.assign(static_cast<size_t>(dims_[0] * dims_[1] * dims_[2]), 0);
    for (const QueryBox& b : reach) {
        int64_t c0[3], c1[3];
        bool outside = false;
        for (int k = 0; k < 3; ++k) {
            const double a = std::floor((b.lo[k] - origin_[k]) / size_) - 1, e = std::floor((b.hi[k] - origin_[k]) / size_) + 1;
            if (!(e >= 0 && a < double(dims_[k]))) outside = true;  // also NaN: nothing of the grid reached
            if (outside) break;
            c0[k] = static_cast<int64_t>(std::max(a, 0.0));
            c1[k] = static_cast<int64_t>(std::min(e, double(dims_[k] - 1)));
        }
        if (outside) continue;
        for (int64_t z = c0[2]; z <= c1[2]; ++z)
            for (int64_t y = c0[1]; y <= c1[1]; ++y) {
                uint8_t* row = &reached_[size_t((z * dims_[1] + y) * dims_[0])];
                std::fill(row + c0[0], row + c1[0] + 1, uint8_t(1));
            }
    }
}

void CellGrid::throwOutsideReach() {
    throw std::logic_error("CellGrid: a query outside the reach the grid was built for");
}

}  // namespace coast::post
