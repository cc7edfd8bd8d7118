#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace coast::post {

// Fixed query points binned by cells, so that a particle finds the few points within `reach` of it with
// one lookup: each cell lists every point closer than `reach` to some position in the cell (a superset of
// a particle's points: callers still test the distance). Built once for points that do not move.
class PointBins {
public:
    static constexpr int64_t kMaxCells = int64_t(1) << 22;  // beyond, cells grow (sparse gauges far apart)

    PointBins() = default;
    PointBins(const PointBins&) = delete;  // its lookup points into its own lists
    PointBins& operator=(const PointBins&) = delete;
    PointBins(PointBins&&) = default;  // a moved vector keeps its storage: the lookup stays valid
    PointBins& operator=(PointBins&&) = default;

    // Non-finite points are listed in no cell (they see no particle). Cells of reach / cellsPerReach: the
    // smaller, the fewer candidates per particle (2.2 M for the bench's 5,000 points with 2, 1.7 M with 3,
    // 1.4 M with 4) but the more cells to look up; 4 measured fastest (3 before measuretool read its parts
    // in slices that stay in cache; 5 slower again).
    void build(const std::vector<std::array<double, 3>>& points, double reach, int cellsPerReach = 4);

    // Where a position's list is: plain values and pointers, to copy into a hot loop's locals.
    struct Lookup {
        std::array<double, 3> origin{}, extent{};  // extent: the cells per axis, as doubles for the bounds test
        std::array<int64_t, 3> dims{};
        double inverseSize = 0;
        const uint32_t* begin = nullptr;  // per cell, its first entry in list (cells+1)
        const uint32_t* list = nullptr;
        const uint32_t* listed = nullptr;  // summed-volume table of the cells with a list, (dims+1) per axis

        // The points possibly within reach of p (3 coordinates); empty outside the points' reach (and for
        // NaN). Without a branch: a position beyond the grid is clamped into its outer layer of cells, whose
        // lists are empty (the grid has a cell of margin beyond the reach), and max(0, NaN) is 0.
        std::span<const uint32_t> near(const double* p) const {
            uint32_t cell;
            cells(p, 1, &cell);
            return listOf(cell);
        }
        // The cell near() looks up, for n positions (3 coordinates each) at once: integer-valued doubles
        // throughout (cells < 2^22), so the loop is one the compiler vectorises. near(p) = listOf(cell of p).
        void cells(const double* p, size_t n, uint32_t* out) const {
            const double d0 = double(dims[0]), d1 = double(dims[1]);
            for (size_t j = 0; j < n; ++j) {
                double c[3];
                for (int k = 0; k < 3; ++k) c[k] = double(static_cast<int32_t>(axisCell(p[3 * j + k], k)));
                out[j] = static_cast<uint32_t>(static_cast<int32_t>((c[2] * d1 + c[1]) * d0 + c[0]));
            }
        }
        std::span<const uint32_t> listOf(uint32_t cell) const { return {list + begin[cell], list + begin[cell + 1]}; }
        // A coordinate's cell along axis k, clamped into the grid (max(0, NaN) is 0), before truncation.
        double axisCell(double x, int k) const { return std::min(std::max(0.0, (x - origin[k]) * inverseSize), extent[k] - 1); }
        // Whether some position in the box lo..hi (3 coordinates each; NaN taken as the grid's first cell, as
        // near() does) has a list: false means every position in it has an empty one.
        bool anyListIn(const double* lo, const double* hi) const {
            size_t a[3], b[3];
            for (int k = 0; k < 3; ++k) {
                a[k] = size_t(axisCell(lo[k], k));
                b[k] = size_t(axisCell(hi[k], k)) + 1;
            }
            const size_t sx = size_t(dims[0]) + 1, sxy = sx * (size_t(dims[1]) + 1);
            auto at = [&](size_t x, size_t y, size_t z) { return listed[z * sxy + y * sx + x]; };
            // Unsigned wrap-around: the eight terms sum to the box's count, which is below 2^32.
            const uint32_t n = at(b[0], b[1], b[2]) - at(a[0], b[1], b[2]) - at(b[0], a[1], b[2]) - at(b[0], b[1], a[2]) +
                               at(a[0], a[1], b[2]) + at(a[0], b[1], a[2]) + at(b[0], a[1], a[2]) - at(a[0], a[1], a[2]);
            return n != 0;
        }
    };
    Lookup lookup() const { return lookup_; }
    std::span<const uint32_t> near(const double* p) const { return lookup_.near(p); }

    const std::vector<std::array<double, 3>>& points() const { return points_; }
    double reach() const { return reach_; }
    double cellSize() const { return size_; }
    size_t cells() const { return begin_.empty() ? 0 : begin_.size() - 1; }
    size_t entries() const { return list_.size(); }

private:
    std::vector<std::array<double, 3>> points_;
    double reach_ = 0, size_ = 0;
    Lookup lookup_;
    std::vector<uint32_t> begin_;  // per cell, its first entry in list_ (size cells+1)
    std::vector<uint32_t> list_;   // point indices by cell, ascending within a cell
    std::vector<uint32_t> fill_;   // build's cursor per cell, kept: moving points rebuild every part
    std::vector<uint32_t> listed_;  // Lookup::listed
};

}  // namespace coast::post
