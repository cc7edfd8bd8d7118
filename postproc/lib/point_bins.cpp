#include "point_bins.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "coast/error.h"
#include "large_buffer.h"

namespace coast::post {

void PointBins::build(const std::vector<std::array<double, 3>>& points, double reach, int cellsPerReach) {
    if (!(reach > 0)) throw UsageError("point bins: the reach must be positive");
    if (points.size() >= std::numeric_limits<uint32_t>::max()) throw UsageError("point bins: too many points");
    points_ = points;
    reach_ = reach;
    std::array<double, 3> lo, hi;
    lo.fill(std::numeric_limits<double>::max());
    hi.fill(std::numeric_limits<double>::lowest());
    auto finite = [](const std::array<double, 3>& q) {
        return std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2]);
    };
    bool any = false;
    for (const auto& q : points)
        if (finite(q)) {
            any = true;
            for (int k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], q[k]);
                hi[k] = std::max(hi[k], q[k]);
            }
        }
    begin_.assign(2, 0);  // without points: one cell with an empty list, where every position lands
    list_.clear();
    listed_.assign(8, 0);
    lookup_ = Lookup{};
    lookup_.extent = {1, 1, 1};
    lookup_.dims = {1, 1, 1};
    lookup_.begin = begin_.data();
    lookup_.list = list_.data();
    lookup_.listed = listed_.data();
    if (!any) return;
    if (cellsPerReach < 1) throw UsageError("point bins: cellsPerReach must be at least 1");
    size_ = reach / cellsPerReach;
    std::array<double, 3> origin;
    std::array<int64_t, 3> dims;
    int64_t cells = 0;
    for (;;) {
        double count = 1;  // in double: points far apart would overflow an integer before the test
        for (int k = 0; k < 3; ++k) count *= std::floor((hi[k] - lo[k] + 4 * (reach + size_)) / size_) + 1;
        if (count <= double(kMaxCells)) break;
        size_ *= 2;
    }
    cells = 1;
    for (int k = 0; k < 3; ++k) {
        // A cell of margin beyond the reach on each side: no list at the grid's edge is cut.
        origin[k] = lo[k] - 2 * (reach + size_);
        dims[k] = static_cast<int64_t>((hi[k] - lo[k] + 4 * (reach + size_)) / size_) + 1;
        cells *= dims[k];
    }
    // A particle's cell comes from one multiplication, which may put it a rounding (~1e-15 of the grid's
    // extent) off its true cell: the lists are built with `reach` grown by far more than that.
    double scale = 0;
    for (int k = 0; k < 3; ++k) scale = std::max({scale, std::fabs(lo[k]), std::fabs(hi[k])});
    const double grown = reach + 1e-9 * (reach + size_) + 1e-12 * scale;

    // Every cell whose box lies closer than `grown` to the point lists it: counted, then placed. The squared
    // distance to a box is the sum of the axes' (each 0 inside the box's extent), computed once per axis.
    auto forCellsOf = [&](const std::array<double, 3>& q, auto&& f) {
        int64_t c0[3], c1[3];
        std::array<std::vector<double>, 3> d2;  // per axis, of each cell in c0..c1
        for (int k = 0; k < 3; ++k) {
            c0[k] = std::max<int64_t>(static_cast<int64_t>(std::floor((q[k] - grown - origin[k]) / size_)), 0);
            c1[k] = std::min<int64_t>(static_cast<int64_t>(std::floor((q[k] + grown - origin[k]) / size_)), dims[k] - 1);
            for (int64_t c = c0[k]; c <= c1[k]; ++c) {
                const double a = origin[k] + double(c) * size_, b = a + size_;
                const double d = std::max({0.0, a - q[k], q[k] - b});
                d2[k].push_back(d * d);
            }
        }
        const double limit = grown * grown;
        for (int64_t z = c0[2]; z <= c1[2]; ++z)
            for (int64_t y = c0[1]; y <= c1[1]; ++y) {
                const double dyz = d2[2][size_t(z - c0[2])] + d2[1][size_t(y - c0[1])];
                if (!(dyz < limit)) continue;
                const size_t row = size_t((z * dims[1] + y) * dims[0]);
                for (int64_t x = c0[0]; x <= c1[0]; ++x)
                    if (dyz + d2[0][size_t(x - c0[0])] < limit) f(row + size_t(x));
            }
    };
    resizeLarge(begin_, static_cast<size_t>(cells) + 1);  // megabytes: fresh pages' faults cost on a VM
    std::fill(begin_.begin(), begin_.end(), 0u);
    for (const auto& q : points)
        if (finite(q)) forCellsOf(q, [&](size_t c) { ++begin_[c + 1]; });
    for (size_t c = 1; c < begin_.size(); ++c) {
        if (uint64_t(begin_[c]) + begin_[c - 1] > std::numeric_limits<uint32_t>::max())
            throw UsageError("point bins: too many points per cell (points far denser than the particles?)");
        begin_[c] += begin_[c - 1];
    }
    resizeLarge(list_, begin_.back());
    resizeLarge(fill_, begin_.size() - 1);
    std::copy(begin_.begin(), begin_.end() - 1, fill_.begin());
    for (size_t i = 0; i < points.size(); ++i)
        if (finite(points[i])) forCellsOf(points[i], [&](size_t c) { list_[fill_[c]++] = static_cast<uint32_t>(i); });
    // The count of cells with a list in every box from the grid's corner (a summed-volume table, one more
    // layer per axis), so that anyListIn asks about any box of cells with eight reads.
    const size_t sx = size_t(dims[0]) + 1, sy = size_t(dims[1]) + 1, sz = size_t(dims[2]) + 1;
    resizeLarge(listed_, sx * sy * sz);
    std::fill(listed_.begin(), listed_.begin() + sx * sy, 0u);
    for (size_t z = 1; z < sz; ++z) {
        uint32_t* plane = &listed_[z * sx * sy];
        const uint32_t* below = plane - sx * sy;
        std::fill(plane, plane + sx, 0u);
        for (size_t y = 1; y < sy; ++y) {
            uint32_t* row = plane + y * sx;
            row[0] = 0;
            uint32_t inRow = 0;  // cells with a list in this row up to x
            const size_t cell0 = ((z - 1) * size_t(dims[1]) + (y - 1)) * size_t(dims[0]);
            for (size_t x = 1; x < sx; ++x) {
                const size_t c = cell0 + x - 1;
                inRow += begin_[c + 1] > begin_[c];
                row[x] = inRow + row[x - sx] + below[y * sx + x] - below[(y - 1) * sx + x];
            }
        }
    }
    lookup_.listed = listed_.data();
    lookup_.origin = origin;
    lookup_.dims = dims;
    for (int k = 0; k < 3; ++k) lookup_.extent[k] = static_cast<double>(dims[k]);
    lookup_.inverseSize = 1 / size_;
    lookup_.begin = begin_.data();
    lookup_.list = list_.data();
}

}  // namespace coast::post
