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
        const float approach = mu < 0.f ? mu : 0.f;
        const float a = boundaryPair ? alphaBound : alpha;
        // -m_b Pi_ab fac, Pi_ab = -a c0 mu / rho_ab, rho_ab = (rho_a + rho_b) / 2
        const float s = massB * a * cs0 * approach * fac * (2.f / (rhoA + rhoB));
        return s * dr;
    }
};

}  // namespace coast::sph
