#pragma once
#include "vec3.h"

namespace coast::sph {

// Monaghan (1992) artificial viscosity: acts only on approaching pairs.
struct ArtificialViscosity {
    float alpha = 0.1f, alphaBound = 0.1f;  // alphaBound = alpha * ViscoBoundFactor (fluid-boundary pairs)
    float cs0 = 0, h = 0, eta2 = 0;

    // Contribution to dv_a/dt from b; gradW = fac * dr, dvdr = dv . dr, invR2eta = 1/(r^2 + eta^2).
    COAST_HD Vec3f accel(Vec3f dr, float /*r2*/, Vec3f /*dv*/, float dvdr, float invR2eta, float rhoA, float rhoB,
                         float massB, float fac, bool boundaryPair) const {
        if (dvdr >= 0.f) return {0.f, 0.f, 0.f};
        float mu = h * dvdr * invR2eta;
        float a = boundaryPair ? alphaBound : alpha;
        float pi = -a * cs0 * mu / (0.5f * (rhoA + rhoB));
        float s = -massB * pi * fac;
        return s * dr;
    }
};

}  // namespace coast::sph
