#pragma once
#include <cmath>

#include "host_device.h"
#include "vec3.h"

namespace coast::sph {

// When a particle leaves the run, one rule for both backends (the host's exclusion pass; the GPU's cell sort).
enum class Exclusion { Kept, NotFinite, Position, Density, BrokenBoundary };

struct ExclusionLimits {
    Vec3d lo, hi;          // the domain (map) limits
    float rhoMin, rhoMax;  // RhopOutMin, RhopOutMax
};

// Fluid leaves when it is not finite, outside the domain or outside the density range, in that order of reasons.
// A boundary particle never leaves: a broken density (not finite, or above the range) means the run is broken.
COAST_HD Exclusion exclusionOf(const ExclusionLimits& l, const Vec3d& p, float rho, bool boundary) {
    using std::isfinite;
    if (boundary) return !isfinite(rho) || rho > l.rhoMax ? Exclusion::BrokenBoundary : Exclusion::Kept;
    if (!isfinite(p.x) || !isfinite(p.y) || !isfinite(p.z) || !isfinite(rho)) return Exclusion::NotFinite;
    if (p.x < l.lo.x || p.x > l.hi.x || p.y < l.lo.y || p.y > l.hi.y || p.z < l.lo.z || p.z > l.hi.z)
        return Exclusion::Position;
    if (rho < l.rhoMin || rho > l.rhoMax) return Exclusion::Density;
    return Exclusion::Kept;
}

}  // namespace coast::sph
