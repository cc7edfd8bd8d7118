#pragma once
#include <cmath>

#include "host_device.h"
#include "vec3.h"

namespace coast::sph {

// Sub-particle-scale turbulence (Gotoh et al. 2001; Dalrymple & Rogers 2006): an eddy-viscosity stress
// tau/rho = 2 nu_t S - (2/3) k I with nu_t = (Cs dl)^2 |S| and k = CI dl^2 |S|^2, from the velocity
// gradient of each fluid particle; its divergence is added to the momentum equation.
struct SymTensor {
    float xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
};

// Symmetric part of the SPH velocity gradient, S_ij = (dv_i/dx_j + dv_j/dx_i) / 2, gathered pair by pair.
struct StrainRate {
    float xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;

    // Neighbour b with volume vb: dv_i/dx_j += vb (v_b - v_a)_i dW/dx_j, gradW = fac * (r_a - r_b).
    COAST_HD static StrainRate term(Vec3f dvBA, Vec3f dr, float fac, float vb) {
        const float f = fac * vb, gx = f * dr.x, gy = f * dr.y, gz = f * dr.z;
        return {dvBA.x * gx, 0.5f * (dvBA.x * gy + dvBA.y * gx), 0.5f * (dvBA.x * gz + dvBA.z * gx), dvBA.y * gy,
                0.5f * (dvBA.y * gz + dvBA.z * gy), dvBA.z * gz};
    }
    COAST_HD void add(Vec3f dvBA, Vec3f dr, float fac, float vb) {
        const StrainRate t = term(dvBA, dr, fac, vb);
        xx += t.xx, xy += t.xy, xz += t.xz, yy += t.yy, yz += t.yz, zz += t.zz;
    }
};

struct SpsTurbulence {
    float smag = 0;  // (Cs dl)^2, Cs = 0.12
    float blin = 0;  // CI dl^2, CI = 0.0066
    // dl = sqrt(dim dp^2)/dim, as DualSPHysics defines the SPS length (formats spec §4.8).
    static SpsTurbulence make(double dp, bool twoD) {
        double dim = twoD ? 2 : 3;
        double dl = std::sqrt(dim * dp * dp) / dim;
        return {float(0.12 * 0.12 * dl * dl), float(0.0066 * dl * dl)};
    }

    // tau / rho of a particle from its strain rate.
    COAST_HD SymTensor stress(const StrainRate& v) const {
        const float sxx = v.xx, syy = v.yy, szz = v.zz, sxy = v.xy, sxz = v.xz, syz = v.yz;
        float s2 = 2.f * (sxx * sxx + syy * syy + szz * szz + 2.f * (sxy * sxy + sxz * sxz + syz * syz));
        float smod = sqrtf(s2);
        float nut = smag * smod;
        float iso = (2.f / 3.f) * blin * s2;
        SymTensor t;
        t.xx = 2.f * nut * sxx - iso;
        t.yy = 2.f * nut * syy - iso;
        t.zz = 2.f * nut * szz - iso;
        t.xy = 2.f * nut * sxy;
        t.xz = 2.f * nut * sxz;
        t.yz = 2.f * nut * syz;
        return t;
    }

    // dv_a/dt from b with tau stored as T = tau/rho: the SPH divergence m_b (tau_a/rho_a^2 + tau_b/rho_b^2) . gradW
    // = m_b (T_a/rho_a + T_b/rho_b) . gradW; taOverRhoA = T_a/rho_a is formed once per particle.
    COAST_HD Vec3f accel(const SymTensor& taOverRhoA, const SymTensor& tb, float invRhoB, float massB, Vec3f dr,
                         float fac) const {
        const float gx = fac * dr.x, gy = fac * dr.y, gz = fac * dr.z;
        const SymTensor& a = taOverRhoA;
        const float xx = a.xx + tb.xx * invRhoB, xy = a.xy + tb.xy * invRhoB, xz = a.xz + tb.xz * invRhoB;
        const float yy = a.yy + tb.yy * invRhoB, yz = a.yz + tb.yz * invRhoB, zz = a.zz + tb.zz * invRhoB;
        return {massB * (xx * gx + xy * gy + xz * gz), massB * (xy * gx + yy * gy + yz * gz),
                massB * (xz * gx + yz * gy + zz * gz)};
    }
};

COAST_HD SymTensor scaled(const SymTensor& t, float f) {
    return {t.xx * f, t.xy * f, t.xz * f, t.yy * f, t.yz * f, t.zz * f};
}

// The turbulence a fluid particle gathers in the force pass (DualSPHysics's scheme): the divergence of the
// stresses of the previous evaluation, and the strain rate from which its next stress is formed, in one
// neighbour traversal instead of a stress pass before the forces and a divergence pass after them.
struct SpsPairSums {
    SymTensor taOverRho;  // T_a / rho_a, T = tau/rho of the previous evaluation
    StrainRate strain;
    Vec3f ace{0.f, 0.f, 0.f};

    // dv = v_a - v_b, dr = r_a - r_b, fac and 1/rho_b as the pair physics computed them.
    COAST_HD void add(const SpsTurbulence& sps, const SymTensor& tb, Vec3f dv, Vec3f dr, float fac, float invRhoB,
                      float massB) {
        strain.add(Vec3f{-dv.x, -dv.y, -dv.z}, dr, fac, massB * invRhoB);
        ace += sps.accel(taOverRho, tb, invRhoB, massB, dr, fac);
    }

    // The same pair for fluid neighbour b as well (see FluidInteraction::fluidWithMirror): b's strain term is a's
    // with a's volume, and b's stress divergence is a's with the sign turned (equal masses, the same tensor sum).
    COAST_HD void addWithMirror(const SpsTurbulence& sps, const SymTensor& tb, Vec3f dv, Vec3f dr, float fac,
                                float invRhoB, float massB, float volumeA, StrainRate& strainB, Vec3f& aceB) {
        const Vec3f dvBA{-dv.x, -dv.y, -dv.z};
        strain.add(dvBA, dr, fac, massB * invRhoB);
        strainB = StrainRate::term(dvBA, dr, fac, volumeA);
        const Vec3f t = sps.accel(taOverRho, tb, invRhoB, massB, dr, fac);
        ace += t;
        aceB = Vec3f{-t.x, -t.y, -t.z};
    }
};

}  // namespace coast::sph
