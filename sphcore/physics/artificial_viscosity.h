#pragma once
#include "vec3.h"

namespace coast::sph {

// Monaghan (1992) artificial viscosity: acts only on approaching pairs.
struct ArtificialViscosity {
    float alpha = 0.1f, alphaBound = 0.1f;  // alphaBound = alpha * ViscoBoundFactor (fluid-boundary pairs)
    float cs0 = 0;

    // Contribution to dv_a/dt from b; gradW = fac * dr, mu = h (v_ab . r_ab) / (r^2 + eta^2). Receding pairs
    // (mu >= 0) add exactly zero through min(mu, 0), not a branch: the lanes of a warp hold pairs of both kinds.
    COAST_HD Vec3f accel(Vec3f dr, float /*r2*/, Vec3f /*dv*/, float mu, float /*invR2eta*/, float rhoA, float rhoB,
                         float massB, float fac, bool boundaryPair) const {
        return scaleAlongDr(mu, rhoA, rhoB, massB, fac, boundaryPair) * dr;
    }
    // The term is a multiple of r_ab, as the pressure term is: the pair sums the two multiples before scaling.
    static constexpr bool kAlongDr = true;
    COAST_HD float scaleAlongDr(float mu, float rhoA, float rhoB, float massB, float fac, bool boundaryPair) const {
        const float approach = mu < 0.f ? mu : 0.f;
        // Both products are the same for every pair, so the select picks one formed once per thread.
        const float aCs0 = boundaryPair ? alphaBound * cs0 : alpha * cs0;
        // -m_b Pi_ab fac, Pi_ab = -a c0 mu / rho_ab, rho_ab = (rho_a + rho_b) / 2
        return massB * aCs0 * approach * fac * (2.f / (rhoA + rhoB));
    }
};

}  // namespace coast::sph
