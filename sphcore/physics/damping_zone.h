#pragma once
#include <cmath>

#include "host_device.h"
#include "vec3.h"

namespace coast::sph {

// Passive wave absorption (DualSPHysics's <dampingzone>): a slab along the direction from limitmin to limitmax in
// which each step reduces the fluid's velocity, component c by the factor 1 - dt β f² factor_c, where f is the
// fraction of the way from limitmin to limitmax. f stays 1 for overLimit metres past limitmax; beyond that and
// before limitmin nothing is damped. The quadratic ramp keeps the zone's entrance from reflecting the wave itself.
struct DampingZone {
    Vec3d origin{0, 0, 0};     // limitmin
    Vec3d direction{1, 0, 0};  // unit vector from limitmin towards limitmax
    double length = 1;         // |limitmax - limitmin| [m]
    double overLimit = 0;      // [m]
    double reduMax = 10;       // β [1/s]
    Vec3d factor{1, 1, 1};
};

// f² at p: 0 outside the zone.
COAST_HD double dampingRamp(const DampingZone& z, const Vec3d& p) {
    const double s = dot(p - z.origin, z.direction);
    if (s <= 0 || s > z.length + z.overLimit) return 0;
    const double f = s < z.length ? s / z.length : 1.0;
    return f * f;
}

// One step's reduction of the velocity v of a fluid particle at p; a factor never goes below zero (a step longer
// than 1/β would otherwise turn the flow round).
COAST_HD void dampVelocity(const DampingZone& z, const Vec3d& p, Vec3f& v, double dt) {
    const double r = dt * z.reduMax * dampingRamp(z, p);
    if (r <= 0) return;
    auto keep = [r](double factor) { const double k = 1 - r * factor; return k > 0 ? k : 0.0; };
    v.x = float(v.x * keep(z.factor.x));
    v.y = float(v.y * keep(z.factor.y));
    v.z = float(v.z * keep(z.factor.z));
}

}  // namespace coast::sph
