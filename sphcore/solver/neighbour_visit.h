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

// Visits the particles of the cells around position p that the kernel support can reach, as
// contiguous ranges: visit(begin, end, isBoundaryRange, shift), where a neighbour's image is at its
// position + shift (non-zero only across a periodic side). Cells (2 reach + 1 per axis) farther than the
// support from p are skipped, and so are whole rows. `boundStart`/`fluidStart` give each cell's first
// particle, cell c holding [start(c), start(c+1)); consecutive cells of a row are consecutive in memory.
// Both backends and every pass (forces, SPS, Shepard) traverse neighbours through this one function.
template <class BoundStart, class FluidStart, class Visit>
COAST_HD void visitNeighbourRows(const CellGrid& g, const Vec3d& p, bool withBoundary, BoundStart boundStart,
                                 FluidStart fluidStart, Visit&& visit) {
    int cx, cy, cz;
    g.cellCoords(p, cx, cy, cz);
    const int R = g.reach;
    const float sx = float(g.side.x), sy = float(g.side.y), sz = float(g.side.z);
    const float ox = float(p.x - g.min.x - cx * g.side.x), oy = float(p.y - g.min.y - cy * g.side.y),
                oz = float(p.z - g.min.z - cz * g.side.z);
    // A little above support^2: float rounding must never skip a cell holding a neighbour.
    const float lim2 = float(g.support * g.support) * 1.0001f;
    const int dyLo = g.twoD ? 0 : -R, dyHi = g.twoD ? 0 : R;
    auto range = [&](int c0, int c1, Vec3d shift) {  // cells c0..c1-1 of one row
        if (withBoundary) visit(boundStart(c0), boundStart(c1), true, shift);
        visit(fluidStart(c0), fluidStart(c1), false, shift);
    };
    for (int dz = -R; dz <= R; ++dz) {
        const float gz = cellGap(oz, dz, sz);
        if (gz * gz >= lim2) continue;
        int z = cz + dz;
        double shz = 0;
        if (z < 0 || z >= g.nz) {
            if (!g.perZ) continue;
            shz = z < 0 ? -g.period.z : g.period.z;
            z = z < 0 ? z + g.nz : z - g.nz;
        }
        for (int dy = dyLo; dy <= dyHi; ++dy) {
            const float gy = g.twoD ? 0.f : cellGap(oy, dy, sy);
            const float rem = lim2 - gz * gz - gy * gy;
            if (rem <= 0.f) continue;
            int y = cy + dy;
            double shy = 0;
            if (y < 0 || y >= g.ny) {
                if (!g.perY) continue;
                shy = y < 0 ? -g.period.y : g.period.y;
                y = y < 0 ? y + g.ny : y - g.ny;
            }
            // The cells of this row within reach in x.
            int kLo = 0, kHi = 0;
            while (kLo < R && cellGap(ox, -(kLo + 1), sx) * cellGap(ox, -(kLo + 1), sx) < rem) ++kLo;
            while (kHi < R && cellGap(ox, kHi + 1, sx) * cellGap(ox, kHi + 1, sx) < rem) ++kHi;
            int x0 = cx - kLo, x1 = cx + kHi;
            if (!g.perX) {
                x0 = x0 < 0 ? 0 : x0;
                x1 = x1 > g.nx - 1 ? g.nx - 1 : x1;
                range(g.cellIndex(x0, y, z), g.cellIndex(x1, y, z) + 1, Vec3d{0, shy, shz});
                continue;
            }
            const int a0 = x0 < 0 ? 0 : x0, a1 = x1 > g.nx - 1 ? g.nx - 1 : x1;
            range(g.cellIndex(a0, y, z), g.cellIndex(a1, y, z) + 1, Vec3d{0, shy, shz});
            if (x0 < 0) range(g.cellIndex(x0 + g.nx, y, z), g.cellIndex(g.nx - 1, y, z) + 1, Vec3d{-g.period.x, shy, shz});
            if (x1 > g.nx - 1) range(g.cellIndex(0, y, z), g.cellIndex(x1 - g.nx, y, z) + 1, Vec3d{g.period.x, shy, shz});
        }
    }
}

}  // namespace coast::sph
