#pragma once
#include "host_device.h"

namespace coast::sph {

// A vertical column of points (x, y, zmin + k dz), k = 0 .. n-1, at which the fluid's kernel sum
// Σ_j V_j W(|p_k - r_j|) is measured: about 1 inside the water, falling to 0 across the free surface. The water
// level is where it crosses a limit (0.4 in 2-D, 0.5 in 3-D), the criterion of measuretool's -elevation and of
// DualSPHysics's AWAS gauge (coefmasslimit).
struct SurfaceColumn {
    double x = 0, y = 0, zmin = 0, dz = 0;
    int n = 0;
};

// Adds fluid particle p's share V W to every point of the column inside its support (support2 = (2h)²);
// add(k, value) does the accumulation (a sum on the CPU, an atomic on the GPU). Points are visited from the
// lowest the support reaches, so a particle touches about 2 (2h / dz) of them.
template <class Kernel, class Add>
COAST_HD void addToColumn(const Kernel& kernel, double support2, const SurfaceColumn& col, double px, double py,
                          double pz, double volume, Add&& add) {
    const double dx = px - col.x, dy = py - col.y;
    const double rh2 = dx * dx + dy * dy;
    if (rh2 >= support2) return;
    const double reach = sqrt(support2 - rh2);
    int k0 = int(ceil((pz - reach - col.zmin) / col.dz));
    int k1 = int(floor((pz + reach - col.zmin) / col.dz));
    if (k0 < 0) k0 = 0;
    if (k1 > col.n - 1) k1 = col.n - 1;
    for (int k = k0; k <= k1; ++k) {
        const double dzk = col.zmin + k * col.dz - pz;
        const double r2 = rh2 + dzk * dzk;
        if (r2 < support2) add(k, volume * double(kernel.w(decltype(kernel.h)(sqrt(r2)))));
    }
}

// The water level from the column's sums: the highest point whose sum reaches `limit`, then linear
// interpolation to the crossing above it (measuretool's rule, which refines the crossing by bisection instead);
// `dry` when no point is wet, the top point when all are.
COAST_HD double levelFromColumn(const double* sums, const SurfaceColumn& col, double limit, double dry) {
    for (int k = col.n - 1; k >= 0; --k)
        if (sums[k] >= limit) {
            if (k == col.n - 1) return col.zmin + k * col.dz;
            const double f = (sums[k] - limit) / (sums[k] - sums[k + 1]);
            return col.zmin + (k + f) * col.dz;
        }
    return dry;
}

// Walking up the column from its lowest point, the first point whose sum falls below `limit`, interpolated
// linearly with the point below it (DualSPHysics's <swl> gauge walks its line so); the lowest point when
// already that one is dry; found is false when every point is wet (the top point is returned).
COAST_HD double firstDropInColumn(const double* sums, const SurfaceColumn& col, double limit, bool& found) {
    found = true;
    if (col.n <= 0 || sums[0] < limit) return col.zmin;
    for (int k = 1; k < col.n; ++k)
        if (sums[k] < limit) {
            const double f = (sums[k - 1] - limit) / (sums[k - 1] - sums[k]);
            return col.zmin + (k - 1 + f) * col.dz;
        }
    found = false;
    return col.zmin + (col.n - 1) * col.dz;
}

// A velocity gauge at point p (DualSPHysics's <velocity>): fluid particle j adds (m_j/ρ_j) W(|p - r_j|) v_j,
// not normalised by the kernel sum, as the real solver's gauge does.
template <class Kernel, class Add>
COAST_HD void addToVelocityGauge(const Kernel& kernel, double support2, double px, double py, double pz, double x,
                                 double y, double z, double volume, float vx, float vy, float vz, Add&& add) {
    const double dx = px - x, dy = py - y, dz = pz - z, r2 = dx * dx + dy * dy + dz * dz;
    if (r2 >= support2) return;
    const double w = volume * double(kernel.w(decltype(kernel.h)(sqrt(r2))));
    add(w * vx, w * vy, w * vz);
}

// The maxz gauge's column: a vertical cylinder of radius r about (x, y) from zmin to zmax (in 2-D a strip,
// |dx| <= r, the plane's y left out).
struct MaxZColumn {
    double x = 0, y = 0, zmin = 0, zmax = 0, r = 0;
    bool twoD = false;
};
COAST_HD bool inMaxZColumn(const MaxZColumn& c, double px, double py, double pz) {
    if (pz < c.zmin || pz > c.zmax) return false;
    const double dx = px - c.x, dy = c.twoD ? 0.0 : py - c.y;
    return dx * dx + dy * dy <= c.r * c.r;
}

}  // namespace coast::sph
