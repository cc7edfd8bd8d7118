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

// The cell rows around position p that the support reaches, each reported as visit(begin, end, bound,
// base + wrap shift). With `wrap`, rows beyond a periodic side come from the opposite side (whole
// periods); without, they are cut at the domain.
template <class BoundStart, class FluidStart, class Visit>
COAST_HD void visitRowsAround(const CellGrid& g, const Vec3d& p, const Vec3d& base, bool wrap, bool withBoundary,
                              BoundStart& boundStart, FluidStart& fluidStart, Visit& visit) {
    int cx, cy, cz;
    g.cellCoords(p, cx, cy, cz);
    const int R = g.reach;
    const float sx = float(g.side.x), sy = float(g.side.y), sz = float(g.side.z);
    const float ox = float(p.x - g.min.x - cx * g.side.x), oy = float(p.y - g.min.y - cy * g.side.y),
                oz = float(p.z - g.min.z - cz * g.side.z);
    // A little above support^2: float rounding must never skip a cell holding a neighbour.
    const float lim2 = float(g.support * g.support) * 1.0001f;
    const int dyLo = g.twoD ? 0 : -R, dyHi = g.twoD ? 0 : R;
    const bool perX = wrap && g.perX, perY = wrap && g.perY, perZ = wrap && g.perZ;
    auto range = [&](int c0, int c1, Vec3d shift) {  // cells c0..c1-1 of one row
        if (withBoundary) visit(boundStart(c0), boundStart(c1), true, shift);
        visit(fluidStart(c0), fluidStart(c1), false, shift);
    };
    for (int dz = -R; dz <= R; ++dz) {
        const float gz = cellGap(oz, dz, sz);
        if (gz * gz >= lim2) continue;
        int z = cz + dz;
        double shz = base.z;
        if (z < 0 || z >= g.nz) {
            if (!perZ) continue;
            shz += z < 0 ? -g.period.z : g.period.z;
            z = z < 0 ? z + g.nz : z - g.nz;
        }
        for (int dy = dyLo; dy <= dyHi; ++dy) {
            const float gy = g.twoD ? 0.f : cellGap(oy, dy, sy);
            const float rem = lim2 - gz * gz - gy * gy;
            if (rem <= 0.f) continue;
            int y = cy + dy;
            double shy = base.y;
            if (y < 0 || y >= g.ny) {
                if (!perY) continue;
                shy += y < 0 ? -g.period.y : g.period.y;
                y = y < 0 ? y + g.ny : y - g.ny;
            }
            // The cells of this row within reach in x.
            auto reaches = [&](int d) { const float gx = cellGap(ox, d, sx); return gx * gx < rem; };
            int kLo = 0, kHi = 0;
            while (kLo < R && reaches(-(kLo + 1))) ++kLo;
            while (kHi < R && reaches(kHi + 1)) ++kHi;
            int x0 = cx - kLo, x1 = cx + kHi;
            const int a0 = x0 < 0 ? 0 : x0, a1 = x1 > g.nx - 1 ? g.nx - 1 : x1;
            range(g.cellIndex(a0, y, z), g.cellIndex(a1, y, z) + 1, Vec3d{base.x, shy, shz});
            if (!perX) continue;
            if (x0 < 0)
                range(g.cellIndex(x0 + g.nx, y, z), g.cellIndex(g.nx - 1, y, z) + 1, Vec3d{base.x - g.period.x, shy, shz});
            if (x1 > g.nx - 1)
                range(g.cellIndex(0, y, z), g.cellIndex(x1 - g.nx, y, z) + 1, Vec3d{base.x + g.period.x, shy, shz});
        }
    }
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
        // Periodic copies shifted by increments do not line up with the cells: search each copy T of the
        // domain around p - T (the neighbours whose image b + T is near p), skipping copies out of reach.
        const double reach2 = g.support * g.support;
        const Vec3d hi{g.min.x + g.nx * g.side.x, g.min.y + g.ny * g.side.y, g.min.z + g.nz * g.side.z};
        for (int ix = g.perX ? -1 : 0; ix <= (g.perX ? 1 : 0); ++ix)
            for (int iy = g.perY ? -1 : 0; iy <= (g.perY ? 1 : 0); ++iy)
                for (int iz = g.perZ ? -1 : 0; iz <= (g.perZ ? 1 : 0); ++iz) {
                    const Vec3d t = double(ix) * g.tx + double(iy) * g.ty + double(iz) * g.tz;
                    const Vec3d q = p - t;
                    auto out = [](double v, double lo, double up) { return v < lo ? lo - v : (v > up ? v - up : 0.0); };
                    const double ex = out(q.x, g.min.x, hi.x), ey = g.twoD ? 0.0 : out(q.y, g.min.y, hi.y),
                                 ez = out(q.z, g.min.z, hi.z);
                    if (ex * ex + ey * ey + ez * ez >= reach2) continue;
                    visitRowsAround(g, q, t, false, withBoundary, boundStart, fluidStart, visit);
                }
    }
}

}  // namespace coast::sph
