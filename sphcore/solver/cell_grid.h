#pragma once
#include "../physics/vec3.h"

namespace coast::sph {

// The uniform grid of cells over the simulation domain, identical on host and device so both backends
// bin a particle into the same cell. A cell's side is at least support/reach, so every neighbour lies
// within `reach` cells. Periodic axes wrap: their cell side divides the period exactly.
struct CellGrid {
    Vec3d min{0, 0, 0};
    Vec3d inv{1, 1, 1};   // 1 / cell side, per axis
    Vec3d side{1, 1, 1};  // cell side, per axis
    int nx = 1, ny = 1, nz = 1;
    int reach = 1;        // cells searched on each side of a particle's own (1: side 2h, 2: side h)
    int reachX = 1;       // the same along x, whose cells may be finer: a row's cells are contiguous, so finer
                          // x cells trim each row's ends closer to the support at no cost in rows
    double support = 0;   // kernel support 2h, to skip cells that no neighbour can be in
    bool twoD = false;
    bool perX = false, perY = false, perZ = false;
    Vec3d period{0, 0, 0};  // domain lengths of the periodic axes
    // Translations that map the domain onto its periodic copies: p and p + tx are the same point. tx is
    // (Lx, XPeriodicIncY, XPeriodicIncZ), and likewise ty, tz; `skewed` when any increment is non-zero.
    Vec3d tx{0, 0, 0}, ty{0, 0, 0}, tz{0, 0, 0};
    bool skewed = false;

    COAST_HD int clampi(int v, int lo, int hi) const { return v < lo ? lo : (v > hi ? hi : v); }
    COAST_HD void cellCoords(const Vec3d& p, int& cx, int& cy, int& cz) const {
        cx = clampi(int((p.x - min.x) * inv.x), 0, nx - 1);
        cy = twoD ? 0 : clampi(int((p.y - min.y) * inv.y), 0, ny - 1);
        cz = clampi(int((p.z - min.z) * inv.z), 0, nz - 1);
    }
    COAST_HD int cellIndex(int cx, int cy, int cz) const { return (cz * ny + cy) * nx + cx; }
    COAST_HD int cellCount() const { return nx * ny * nz; }
    bool periodic() const { return perX || perY || perZ; }

    // Brings a position that left through a periodic side back in through the opposite one (with the
    // increments of that side, which may carry it across another periodic side: axes are taken in order).
    COAST_HD void wrap(Vec3d& p) const {
        for (int pass = 0; pass < (skewed ? 2 : 1); ++pass) {  // an increment may push p out along an earlier axis
            if (perX) { if (p.x < min.x) p = p + tx; else if (p.x >= min.x + period.x) p = p - tx; }
            if (perY) { if (p.y < min.y) p = p + ty; else if (p.y >= min.y + period.y) p = p - ty; }
            if (perZ) { if (p.z < min.z) p = p + tz; else if (p.z >= min.z + period.z) p = p - tz; }
        }
    }
    // A fluid particle after its step: back in through the periodic sides, and in 2-D on the plane y = planeY
    // with no velocity across it. Both backends call it.
    COAST_HD void settleFluid(Vec3d& p, Vec3f& v, double planeY) const {
        wrap(p);
        if (twoD) { v.y = 0.f; p.y = planeY; }
    }
};

struct PeriodicAxes {
    bool x = false, y = false, z = false;
    // Increments of the periodic copies (DualSPHysics's XPeriodicIncY, ...): incX = (0, XPeriodicIncY,
    // XPeriodicIncZ), incY = (YPeriodicIncX, 0, YPeriodicIncZ), incZ = (ZPeriodicIncX, ZPeriodicIncY, 0).
    Vec3d incX{0, 0, 0}, incY{0, 0, 0}, incZ{0, 0, 0};
};

// Cell side support/reach; along periodic axes the side is stretched so that a whole number of cells
// fills the period (at least 2 reach + 1, so that the cells searched around a particle are distinct).
// With xSplit > 1 the cells are xSplit times finer along x (reachX = reach * xSplit).
CellGrid makeCellGrid(const Vec3d& domainMin, const Vec3d& domainMax, double support, int reach, bool twoD,
                      PeriodicAxes periodic = {}, int xSplit = 1);

}  // namespace coast::sph
