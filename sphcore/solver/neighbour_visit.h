#pragma once
#include "../physics/host_device.h"
#include "cell_grid.h"

namespace coast::sph {

// Distance along one axis from offset o (metres from the low face of the particle's own cell) to
// the cell d cells away, whose side is s; zero for the own cell (and for a particle clamped into it).
COAST_HD float cellGap(float o, int d, float s) {
    float g = d > 0 ? float(d) * s - o : (d < 0 ? o - float(d + 1) * s : 0.f);
    return g > 0.f ? g : 0.f;
}

// Index of the periodic image or copy (ix, iy, iz), each -1, 0 or 1, among the 27; 13 is the domain itself.
COAST_HD int imageIndex(int ix, int iy, int iz) { return (ix + 1) + 3 * (iy + 1) + 9 * (iz + 1); }

// Where a particle sits in the grid, from which the cell rows its support reaches are enumerated. Row
// (dz, dy) has up to three segments: part 0, its cells inside the domain, and across a periodic x side
// part 1 (cells wrapped in from the high side, for x < 0) and part 2 (from the low side). Both traversals
// below, the host's and the GPU's warp-uniform one, enumerate rows through `segment`.
struct RowSegments {
    int cx = 0, cy = 0, cz = 0;
    float ox = 0, oy = 0, oz = 0;  // metres from the low faces of the particle's own cell
    float lim2 = 0;

    COAST_HD static RowSegments around(const CellGrid& g, const Vec3d& p) {
        RowSegments r;
        g.cellCoords(p, r.cx, r.cy, r.cz);
        r.ox = float(p.x - g.min.x - r.cx * g.side.x);
        r.oy = float(p.y - g.min.y - r.cy * g.side.y);
        r.oz = float(p.z - g.min.z - r.cz * g.side.z);
        // A little above support^2: float rounding must never skip a cell holding a neighbour.
        r.lim2 = float(g.support * g.support) * 1.0001f;
        return r;
    }

    // Brings cell index i of an axis of n cells into the domain across a periodic side, w the periods crossed.
    COAST_HD static bool intoDomain(int& i, int n, bool periodic, int& w) {
        w = 0;
        if (i >= 0 && i < n) return true;
        if (!periodic) return false;
        w = i < 0 ? -1 : 1;
        i -= w * n;
        return true;
    }

    // Segment `part` of row (dz, dy): cells [c0, c1) and the whole periods w (per axis -1, 0 or 1) that its
    // particles' images are shifted by; false where the support misses it. Without `wrap`, rows are cut at
    // the domain.
    COAST_HD bool segment(const CellGrid& g, bool wrap, int dz, int dy, int part, int& c0, int& c1, int w[3]) const {
        const float gz = cellGap(oz, dz, float(g.side.z));
        if (gz * gz >= lim2) return false;
        int z = cz + dz;
        if (!intoDomain(z, g.nz, wrap && g.perZ, w[2])) return false;
        const float gy = g.twoD ? 0.f : cellGap(oy, dy, float(g.side.y));
        const float rem = lim2 - gz * gz - gy * gy;
        if (rem <= 0.f) return false;
        int y = cy + dy;
        if (!intoDomain(y, g.ny, wrap && g.perY, w[1])) return false;
        // The cells of this row within reach in x.
        const float sx = float(g.side.x);
        auto reaches = [&](int d) { const float gx = cellGap(ox, d, sx); return gx * gx < rem; };
        int kLo = 0, kHi = 0;
        while (kLo < g.reachX && reaches(-(kLo + 1))) ++kLo;
        while (kHi < g.reachX && reaches(kHi + 1)) ++kHi;
        const int x0 = cx - kLo, x1 = cx + kHi;
        if (part == 0) {
            w[0] = 0;
            c0 = g.cellIndex(x0 < 0 ? 0 : x0, y, z);
            c1 = g.cellIndex(x1 > g.nx - 1 ? g.nx - 1 : x1, y, z) + 1;
            return true;
        }
        if (!(wrap && g.perX)) return false;
        if (part == 1) {
            if (x0 >= 0) return false;
            w[0] = -1;
            c0 = g.cellIndex(x0 + g.nx, y, z);
            c1 = g.cellIndex(g.nx - 1, y, z) + 1;
            return true;
        }
        if (x1 <= g.nx - 1) return false;
        w[0] = 1;
        c0 = g.cellIndex(0, y, z);
        c1 = g.cellIndex(x1 - g.nx, y, z) + 1;
        return true;
    }
};

// Calls use(ok, c0, c1, w) for every row segment around a particle (see RowSegments::segment), in one order
// whatever the particle's position, so that the lanes of a warp can walk them together; ok is false where the
// support misses the segment.
template <class Use>
COAST_HD void forEachRowSegment(const CellGrid& g, const RowSegments& rows, bool wrap, Use&& use) {
    const int R = g.reach, parts = wrap && g.perX ? 3 : 1;
    const int dyLo = g.twoD ? 0 : -R, dyHi = g.twoD ? 0 : R;
    for (int dz = -R; dz <= R; ++dz)
        for (int dy = dyLo; dy <= dyHi; ++dy)
            for (int part = 0; part < parts; ++part) {
                int c0 = 0, c1 = 0, w[3] = {0, 0, 0};
                const bool ok = rows.segment(g, wrap, dz, dy, part, c0, c1, w);
                use(ok, c0, c1, w);
            }
}

// Periodic copies shifted by increments do not line up with the cells: the neighbours whose image b + T is near p
// are searched around q = p - T, for each copy T of the domain. Calls use(q, T, copy, reachable) for each, with
// copy = imageIndex(ix, iy, iz) and reachable false where that copy lies beyond the support.
template <class Use>
COAST_HD void forEachShiftedCopy(const CellGrid& g, const Vec3d& p, Use&& use) {
    const double reach2 = g.support * g.support;
    const Vec3d hi{g.min.x + g.nx * g.side.x, g.min.y + g.ny * g.side.y, g.min.z + g.nz * g.side.z};
    auto out = [](double v, double lo, double up) { return v < lo ? lo - v : (v > up ? v - up : 0.0); };
    for (int ix = g.perX ? -1 : 0; ix <= (g.perX ? 1 : 0); ++ix)
        for (int iy = g.perY ? -1 : 0; iy <= (g.perY ? 1 : 0); ++iy)
            for (int iz = g.perZ ? -1 : 0; iz <= (g.perZ ? 1 : 0); ++iz) {
                const Vec3d t = double(ix) * g.tx + double(iy) * g.ty + double(iz) * g.tz;
                const Vec3d q = p - t;
                const double ex = out(q.x, g.min.x, hi.x), ey = g.twoD ? 0.0 : out(q.y, g.min.y, hi.y),
                             ez = out(q.z, g.min.z, hi.z);
                use(q, t, imageIndex(ix, iy, iz), ex * ex + ey * ey + ez * ez < reach2);
            }
}

// The cell rows around position p that the support reaches, each reported as visit(begin, end, bound,
// base + wrap shift). With `wrap`, rows beyond a periodic side come from the opposite side (whole
// periods); without, they are cut at the domain.
template <class BoundStart, class FluidStart, class Visit>
COAST_HD void visitRowsAround(const CellGrid& g, const Vec3d& p, const Vec3d& base, bool wrap, bool withBoundary,
                              BoundStart& boundStart, FluidStart& fluidStart, Visit& visit) {
    forEachRowSegment(g, RowSegments::around(g, p), wrap, [&](bool ok, int c0, int c1, const int* w) {
        if (!ok) return;
        const Vec3d shift{base.x + w[0] * g.period.x, base.y + w[1] * g.period.y, base.z + w[2] * g.period.z};
        if (withBoundary) visit(boundStart(c0), boundStart(c1), true, shift);
        visit(fluidStart(c0), fluidStart(c1), false, shift);
    });
}

// Which periodic search a traversal is compiled for: Aligned (no increments: whole-period wraps of the cell
// rows), Skewed (a search per shifted copy of the domain) or Either (chosen per call from the grid; the host
// loops). The GPU kernels are compiled for one of the first two, so the common case carries no copy loop.
enum class PeriodicCopies { Aligned, Skewed, Either };

// Visits the particles of the cells around position p that the kernel support can reach, as
// contiguous ranges: visit(begin, end, isBoundaryRange, shift), where a neighbour's image is at its
// position + shift (non-zero only across a periodic side). Cells (2 reach + 1 per axis) farther than the
// support from p are skipped, and so are whole rows. `boundStart`/`fluidStart` give each cell's first
// particle, cell c holding [start(c), start(c+1)); consecutive cells of a row are consecutive in memory.
// Both backends and every pass (forces, SPS, Shepard) traverse neighbours through this one function.
template <PeriodicCopies kCopies = PeriodicCopies::Either, class BoundStart, class FluidStart, class Visit>
COAST_HD void visitNeighbourRows(const CellGrid& g, const Vec3d& p, bool withBoundary, BoundStart boundStart,
                                 FluidStart fluidStart, Visit&& visit) {
    if constexpr (kCopies == PeriodicCopies::Either) {
        if (g.skewed) visitNeighbourRows<PeriodicCopies::Skewed>(g, p, withBoundary, boundStart, fluidStart, visit);
        else visitNeighbourRows<PeriodicCopies::Aligned>(g, p, withBoundary, boundStart, fluidStart, visit);
    } else if constexpr (kCopies == PeriodicCopies::Aligned) {
        visitRowsAround(g, p, Vec3d{0, 0, 0}, true, withBoundary, boundStart, fluidStart, visit);
    } else {
        forEachShiftedCopy(g, p, [&](const Vec3d& q, const Vec3d& t, int, bool reachable) {
            if (reachable) visitRowsAround(g, q, t, false, withBoundary, boundStart, fluidStart, visit);
        });
    }
}

}  // namespace coast::sph
