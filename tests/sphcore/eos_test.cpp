#include <gtest/gtest.h>

#include <cmath>

#include "physics/artificial_viscosity.h"
#include "physics/density_diffusion.h"
#include "physics/fluid_interaction.h"
#include "physics/kernel_cubic_spline.h"
#include "physics/tait_eos.h"
#include "physics/time_step.h"

using namespace coast::sph;

TEST(TaitEos, RoundTripAndReferenceValues) {
    TaitEos e = TaitEos::make(156960, 1000, 7);
    EXPECT_FLOAT_EQ(e.pressure(1000.f), 0.f);
    for (float rho : {980.f, 1000.5f, 1010.f, 1100.f}) EXPECT_NEAR(e.density(e.pressure(rho)), rho, 2e-3f);
    // p = B((rho/rho0)^7 - 1) at rho = 1010: 156960 * (1.01^7 - 1) = 11315.6 Pa.
    EXPECT_NEAR(e.pressure(1010.f), 156960.0 * (std::pow(1.01, 7) - 1), 1e-5 * 11315.6);
    // cs0 = sqrt(gamma B / rho0), the reference run's Cs0 = 33.14694556.
    EXPECT_NEAR(e.soundSpeed(), 33.14694556, 1e-5);
    TaitEos g5 = TaitEos::make(1e5, 1000, 5);
    EXPECT_NEAR(g5.pressure(1020.f), 1e5 * (std::pow(1.02, 5) - 1), 1e-5 * 1e4);
}

TEST(TimeStep, DualSPHysicsLimits) {
    TimeStepLimits l{0.034641, 33.146946, 0.2, 5.2e-5};
    // At rest: dt = CFL * h / cs0 (the reference DtIni times CFL).
    EXPECT_NEAR(variableTimeStep(l, 0, 0, 0), 0.2 * 0.001045074, 1e-9);
    // A large acceleration takes over: sqrt(h / a).
    EXPECT_NEAR(variableTimeStep(l, 1e5, 0, 0), 0.2 * std::sqrt(0.034641 / 1e5), 1e-9);
    // Never below DtMin.
    EXPECT_EQ(variableTimeStep(l, 1e12, 0, 0), 5.2e-5);
}

TEST(FourtakasDiffusion, HydrostaticDifferenceMatchesThePowerLaw) {
    // rho0 ((1 - rho0 g dz / B)^(1/gamma) - 1) in double, against the float series/power used per pair:
    // the dam break (B = 168171) and the forest flume (cs0 90.8 m/s) over +-2h and far beyond the series' range.
    // A support of 20 m reaches beyond the series' range (the per-pair test decides); one of 0.07 m does not.
    for (double b : {168171.43, 1000 * 90.8 * 90.8 / 7}) {
        for (double support : {20.0, 0.07}) {
            const float rho0gOverB = float(1000 * 9.81 / b);
            const bool series = FourtakasDiffusion<false>::seriesCovers(rho0gOverB, support);
            EXPECT_EQ(series, support < 1);
            const auto general = FourtakasDiffusion<false>::make(1.f, 1000.f, rho0gOverB, 1.f / 7.f);
            const auto seriesOnly = FourtakasDiffusion<false, true>::make(1.f, 1000.f, rho0gOverB, 1.f / 7.f);
            for (double dz : {-10.0, -3.0, -0.35, -0.069, -0.03, -1e-3, -1e-5, 1e-5, 1e-3, 0.03, 0.069, 0.35, 3.0,
                              10.0}) {
                if (std::fabs(dz) >= support) continue;
                const double exact = 1000 * (std::pow(1 - 1000 * 9.81 / b * dz, 1 / 7.0) - 1);
                const float got = series ? seriesOnly.hydrostaticDifference(float(dz))
                                         : general.hydrostaticDifference(float(dz));
                EXPECT_NEAR(got, exact, 2e-5 * std::fabs(exact) + 1e-9)
                    << "B " << b << ", dz " << dz << ", support " << support;
                // Where the series covers the support, the general form (test per pair) gives the same value.
                if (series) {
                    EXPECT_EQ(got, general.hydrostaticDifference(float(dz)));
                }
            }
        }
    }
}

TEST(FourtakasDiffusion, InnerVariantLeavesOutFluidNextToABoundary) {
    // A fluid particle denser than its fluid neighbour diffuses towards it, unless a boundary particle is among
    // its neighbours (inner variant, as DualSPHysics); the full variant keeps the term there too.
    using namespace coast::sph;
    const float h = 0.0346f;
    auto inner = FluidInteraction<CubicSplineKernel, ArtificialViscosity, FourtakasDiffusion<false>>{};
    inner.kernel = CubicSplineKernel::make(h, false);
    inner.visco = ArtificialViscosity{0.1f, 0.1f, 33.f};
    const float rho0gOverB = 1000.f * 9.81f / 156960.f;
    inner.diffusion = FourtakasDiffusion<false>::make(0.1f * h * 33.f, 1000.f, rho0gOverB, 1.f / 7.f);
    inner.h = h;
    inner.eta2 = 0.01f * h * h;
    inner.support2 = 4 * h * h;
    auto full = FluidInteraction<CubicSplineKernel, ArtificialViscosity, FourtakasDiffusion<true>>{};
    full.kernel = inner.kernel;
    full.visco = inner.visco;
    full.diffusion = FourtakasDiffusion<true>::make(0.1f * h * 33.f, 1000.f, rho0gOverB, 1.f / 7.f);
    full.h = h;
    full.eta2 = inner.eta2;
    full.support2 = inner.support2;
    const Vec3f dr{0.02f, 0.f, 0.f}, dv{0.f, 0.f, 0.f};
    const float r2 = norm2(dr);
    InteractionSums fluidOnly, withWall, fullWall;
    inner.fluidFrom(dr, r2, dv, inner.self(1010.f, 0.f), 1000.f, 0.f, 0.008f, false, fluidOnly);
    EXPECT_FALSE(fluidOnly.nearBoundary);
    EXPECT_LT(inner.densityRate(fluidOnly), 0.f);  // denser than the neighbour: density falls
    inner.fluidFrom(dr, r2, dv, inner.self(1010.f, 0.f), 1000.f, 0.f, 0.008f, false, withWall);
    inner.fluidFrom(Vec3f{0.f, 0.f, 0.02f}, r2, dv, inner.self(1010.f, 0.f), 1000.f, 0.f, 0.008f, true, withWall);
    EXPECT_TRUE(withWall.nearBoundary);
    EXPECT_EQ(inner.densityRate(withWall), withWall.arho);  // no diffusion next to the wall
    full.fluidFrom(dr, r2, dv, full.self(1010.f, 0.f), 1000.f, 0.f, 0.008f, false, fullWall);
    full.fluidFrom(Vec3f{0.f, 0.f, 0.02f}, r2, dv, full.self(1010.f, 0.f), 1000.f, 0.f, 0.008f, true, fullWall);
    EXPECT_LT(full.densityRate(fullWall), 2.f * inner.densityRate(fluidOnly) * 0.99f);  // both pairs diffuse
}

namespace {
// Density diffusion of a from b in double, from Fourtakas et al. (2019) (hydrostatic: the exact power law) or
// Molteni & Colagrossi (2009) (hydrostatic = false):
// 2 delta h c0 ((rho_a - rho_b) - (rho^H_a - rho^H_b)) F r^2/(r^2+eta^2) m_b/rho_b.
double diffusionOf(double coef, double rhoA, double rhoB, double dz, double fac, double ratio, double massB,
                   double rho0gOverB, bool hydrostatic) {
    const double h = hydrostatic ? 1000 * (std::pow(1 - rho0gOverB * dz, 1 / 7.0) - 1) : 0.0;
    return coef * 2 * ((rhoA - rhoB) - h) * fac * ratio * massB / rhoB;
}
}  // namespace

TEST(DensityDiffusion, MirroredTermsAreEachSidesOwnTerm) {
    // terms() gives both sides of a pair from one evaluation: each must be that side's own term (roles and the
    // sign of dz swapped), for Molteni, for Fourtakas in the series and, beyond its range, in the power law.
    const float coef = 0.1f * 0.0346f * 33.f, fac = -41.7f, ratio = 0.93f, massA = 8e-6f, massB = 7.1e-6f;
    const struct { float rhoA, rhoB, dz; } pairs[] = {
        {1006.f, 1002.f, 0.021f}, {999.5f, 1003.2f, -0.034f}, {1000.1f, 1000.1f, 0.012f}, {1012.f, 998.f, 0.f}};
    for (float rho0gOverB : {1000.f * 9.81f / 156960.f, 2.f}) {  // 2 /m: |u| up to 0.068, past the series' 0.05
        const auto fourtakas = FourtakasDiffusion<false>::make(coef, 1000.f, rho0gOverB, 1.f / 7.f);
        const MolteniDiffusion molteni{coef};
        for (const auto& p : pairs) {
            float dA, dB;
            fourtakas.terms(p.rhoA, p.rhoB, 1.f / p.rhoA, 1.f / p.rhoB, p.dz, fac, massA, massB, ratio, dA, dB);
            const double wantA = diffusionOf(coef, p.rhoA, p.rhoB, p.dz, fac, ratio, massB, rho0gOverB, true);
            const double wantB = diffusionOf(coef, p.rhoB, p.rhoA, -p.dz, fac, ratio, massA, rho0gOverB, true);
            const double scale =
                std::fabs(coef * 2 * fac * ratio * massB / p.rhoB) * (std::fabs(p.rhoA - p.rhoB) + 0.5);
            EXPECT_NEAR(dA, wantA, 2e-5 * scale) << "Fourtakas, rho0g/B " << rho0gOverB << ", dz " << p.dz;
            EXPECT_NEAR(dB, wantB, 2e-5 * scale) << "Fourtakas, rho0g/B " << rho0gOverB << ", dz " << p.dz;
            molteni.terms(p.rhoA, p.rhoB, 1.f / p.rhoA, 1.f / p.rhoB, p.dz, fac, massA, massB, ratio, dA, dB);
            EXPECT_NEAR(dA, diffusionOf(coef, p.rhoA, p.rhoB, p.dz, fac, ratio, massB, 0, false), 2e-6 * scale);
            EXPECT_NEAR(dB, diffusionOf(coef, p.rhoB, p.rhoA, -p.dz, fac, ratio, massA, 0, false), 2e-6 * scale);
        }
    }
    float dA = 1.f, dB = 1.f;
    NoDensityDiffusion{}.terms(1001.f, 1000.f, 1e-3f, 1e-3f, 0.01f, fac, massA, massB, ratio, dA, dB);
    EXPECT_EQ(dA, 0.f);
    EXPECT_EQ(dB, 0.f);
}
