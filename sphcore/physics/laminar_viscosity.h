#pragma once
#include "vec3.h"

namespace coast::sph {

// Laminar viscosity of Lo & Shao (2002): 4 nu (r.gradW) v_ab / ((rho_a+rho_b)(r^2+eta^2)).
struct LaminarViscosity {
    float nu = 1e-6f, nuBound = 1e-6f;
    float eta2 = 0;
    static constexpr bool kAlongDr = false;  // the term is along v_ab

    COAST_HD Vec3f accel(Vec3f /*dr*/, float r2, Vec3f dv, float /*mu*/, float invR2eta, float rhoA, float rhoB,
                         float massB, float fac, bool boundaryPair) const {
        float n = boundaryPair ? nuBound : nu;
        float s = massB * 4.f * n * (fac * r2) * invR2eta / (rhoA + rhoB);
        return s * dv;
    }
};

}  // namespace coast::sph
