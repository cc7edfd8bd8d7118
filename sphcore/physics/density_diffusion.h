#pragma once
#include <cmath>

#include "host_device.h"

namespace coast::sph {

// Density diffusion terms added to the continuity equation of fluid particle a from neighbour b:
// delta h c0 * psi_ab . gradW * m_b/rho_b, psi_ab = 2 (rho_a - rho_b) r_ab / r^2.
struct NoDensityDiffusion {
    static constexpr bool kActive = false;
    static constexpr bool kWithBoundary = false;
    COAST_HD float term(float, float, float, float, float, float, float) const { return 0.f; }
    COAST_HD void terms(float, float, float, float, float, float, float, float, float, float& dA, float& dB) const {
        dA = dB = 0.f;
    }
};

// Molteni & Colagrossi (2009).
struct MolteniDiffusion {
    static constexpr bool kActive = true;
    static constexpr bool kWithBoundary = false;
    float coef = 0;  // delta * h * c0
    COAST_HD float term(float rhoA, float rhoB, float invRhoB, float dz, float fac, float massB,
                        float r2overR2eta) const {
        float dA, dB;  // dB is dead code once inlined
        terms(rhoA, rhoB, 0.f, invRhoB, dz, fac, 0.f, massB, r2overR2eta, dA, dB);
        return dA;
    }
    // Both sides of a pair at once: dA = term(rhoA, rhoB, ...), dB = term(rhoB, rhoA, ...) with the roles swapped.
    COAST_HD void terms(float rhoA, float rhoB, float invRhoA, float invRhoB, float /*dz*/, float fac, float massA,
                        float massB, float r2overR2eta, float& dA, float& dB) const {
        const float f = (coef * 2.f) * (rhoA - rhoB) * fac * r2overR2eta;
        dA = f * (massB * invRhoB);
        dB = -f * (massA * invRhoA);  // a's mass over a's density: the same for all of a's pairs
    }
};

// Fourtakas et al. (2019): diffuses only the dynamic part, removing the hydrostatic density difference.
// dz = z_a - z_b. kWithBoundary selects the "full" variant (fluid-boundary pairs too). kSeriesOnly: every pair's
// |u| is in the series' range (seriesCovers, known per case), so no per-pair test is compiled: a GPU kept it as a
// per-lane branch even when all lanes took the same side.
template <bool WithBoundary, bool SeriesOnly = false> struct FourtakasDiffusion {
    static constexpr bool kActive = true;
    static constexpr bool kWithBoundary = WithBoundary;
    static constexpr bool kSeriesOnly = SeriesOnly;
    float coef = 0;        // delta * h * c0
    float rho0 = 1000;
    float rho0gOverB = 0;  // rho0 |g| / B
    float invGamma = 1.f / 7.f;
    float c2 = 0, c3 = 0, c4 = 0;  // binomial coefficients of (1+u)^(1/gamma)

    static constexpr float kSeriesRange = 0.05f;

    // Whether |u| < kSeriesRange for every |dz| below the support (the largest |dz| of a pair, 2h).
    static bool seriesCovers(float rho0gOverB, double support) {
        return double(rho0gOverB) * support < double(kSeriesRange);
    }
    static FourtakasDiffusion make(float coef, float rho0, float rho0gOverB, float invGamma) {
        FourtakasDiffusion d{coef, rho0, rho0gOverB, invGamma};
        const double k = invGamma;
        d.c2 = float(k * (k - 1) / 2);
        d.c3 = float(k * (k - 1) * (k - 2) / 6);
        d.c4 = float(k * (k - 1) * (k - 2) * (k - 3) / 24);
        return d;
    }
    // rho^H_a - rho^H_b = rho0 ((1 + u)^(1/gamma) - 1), u = -rho0 g dz / B, for a at height dz above b, |dz|
    // below the support. There |u| is ~1e-3, where four terms of the binomial series are exact to float rounding.
    COAST_HD float hydrostaticDifference(float dz) const {
        const float u = -rho0gOverB * dz;
        if (inSeries(u)) {
            float odd, even;
            seriesParts(u, odd, even);
            return odd + even;
        }
        return rho0 * (powf(1.f + u, invGamma) - 1.f);
    }
    COAST_HD bool inSeries(float u) const { return SeriesOnly || (u > -kSeriesRange && u < kSeriesRange); }
    // The series' odd and even parts in u: the difference is odd + even for u and even - odd for -u. The products
    // of constants in parentheses are the same for every pair, so they are formed once per thread.
    COAST_HD void seriesParts(float u, float& odd, float& even) const {
        const float u2 = u * u;
        odd = u * ((rho0 * invGamma) + u2 * (rho0 * c3));
        even = u2 * ((rho0 * c2) + u2 * (rho0 * c4));
    }
    COAST_HD float term(float rhoA, float rhoB, float invRhoB, float dz, float fac, float massB,
                        float r2overR2eta) const {
        float dA, dB;  // dB is dead code once inlined
        terms(rhoA, rhoB, 0.f, invRhoB, dz, fac, 0.f, massB, r2overR2eta, dA, dB);
        return dA;
    }
    // Both sides of a pair at once, as term(rhoA, rhoB, invRhoB, dz, ...) and term(rhoB, rhoA, invRhoA, -dz, ...).
    // In the series the difference for -dz is the even part less the odd part, so one evaluation gives both.
    COAST_HD void terms(float rhoA, float rhoB, float invRhoA, float invRhoB, float dz, float fac, float massA,
                        float massB, float r2overR2eta, float& dA, float& dB) const {
        // massA * invRhoA is the same for every pair of a, so it is formed once per thread.
        const float f = (coef * 2.f) * fac * r2overR2eta;
        const float drho = rhoA - rhoB;
        const float u = -rho0gOverB * dz;
        if (inSeries(u)) {
            float odd, even;
            seriesParts(u, odd, even);
            const float t = drho - odd;
            dA = f * (t - even) * (massB * invRhoB);
            dB = -f * (t + even) * (massA * invRhoA);
            return;
        }
        dA = f * (drho - hydrostaticDifference(dz)) * (massB * invRhoB);
        dB = -f * (drho + hydrostaticDifference(-dz)) * (massA * invRhoA);
    }
};

}  // namespace coast::sph
