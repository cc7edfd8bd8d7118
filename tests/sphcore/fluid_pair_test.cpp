#include <gtest/gtest.h>

#include <cmath>

#include "physics/artificial_viscosity.h"
#include "physics/density_diffusion.h"
#include "physics/fluid_interaction.h"
#include "physics/kernel_cubic_spline.h"

using namespace coast::sph;

namespace {

// The pair terms of fluid particle a from neighbour b written out in double from the textbook formulas
// (Monaghan & Lattanzio 1985 kernel, Monaghan 1992 viscosity, Monaghan 2000 tensile correction, Fourtakas et al.
// 2019 diffusion), independently of the solver's float forms.
struct TextbookPair {
    double h, cs0, alpha, alphaBound, delta, rho0, b, gamma, g;

    double sigma() const { return 1.0 / (M_PI * h * h * h); }
    double w(double r) const {
        const double q = r / h;
        if (q <= 1) return sigma() * (1 - 1.5 * q * q + 0.75 * q * q * q);
        if (q <= 2) return sigma() * 0.25 * std::pow(2 - q, 3);
        return 0;
    }
    double dwdr(double r) const {
        const double q = r / h;
        if (q <= 1) return sigma() / h * (-3 * q + 2.25 * q * q);
        if (q <= 2) return -sigma() / h * 0.75 * (2 - q) * (2 - q);
        return 0;
    }
    static double tensileR(double p, double rho) { return (p > 0 ? 0.01 : -0.2) * p / (rho * rho); }

    // dv/dt, drho/dt without and with diffusion, and h v.r / (r^2 + eta^2).
    void eval(const double dr[3], const double dv[3], double rhoA, double pA, double rhoB, double pB, double massB,
              bool boundary, double ace[3], double& arho, double& diffusion, double& mu) const {
        const double r2 = dr[0] * dr[0] + dr[1] * dr[1] + dr[2] * dr[2], r = std::sqrt(r2);
        const double eta2 = 0.01 * h * h;
        const double grad = dwdr(r) / r;  // gradW = grad * dr
        const double vr = dv[0] * dr[0] + dv[1] * dr[1] + dv[2] * dr[2];
        mu = h * vr / (r2 + eta2);
        const double fn = w(r) / w(2 * h / 3);
        const double tensile = (tensileR(pA, rhoA) + tensileR(pB, rhoB)) * std::pow(fn, 4);
        const double a = boundary ? alphaBound : alpha;
        const double viscous = vr < 0 ? -a * cs0 * mu / (0.5 * (rhoA + rhoB)) : 0.0;
        const double s = -massB * ((pA + pB) / (rhoA * rhoB) + tensile + viscous) * grad;
        for (int k = 0; k < 3; ++k) ace[k] = s * dr[k];
        arho = massB * vr * grad;
        const double hydro = rho0 * (std::pow(1 - rho0 * g * dr[2] / b, 1 / gamma) - 1);
        diffusion = boundary ? 0.0
                             : delta * h * cs0 * 2 * (rhoA - rhoB - hydro) * grad * r2 / (r2 + eta2) * massB / rhoB;
    }
};

// CaseDambreak-like constants: h = 0.0147, B = 1.6817e5, cs0 = sqrt(7 B / rho0), alpha 0.1, delta 0.1.
TextbookPair damBreakPair() { return {0.0147, std::sqrt(7 * 168171.0 / 1000), 0.1, 0.05, 0.1, 1000, 168171, 7, 9.81}; }

// The solver's pair physics for those constants, with the series-only diffusion that the dispatch picks for such
// a case (seriesCovers).
using DamBreakPair = FluidInteraction<CubicSplineKernel, ArtificialViscosity, FourtakasDiffusion<false, true>>;
DamBreakPair damBreakInteraction(const TextbookPair& ref) {
    DamBreakPair in{};
    in.kernel = CubicSplineKernel::make(ref.h, false);
    in.visco = ArtificialViscosity{float(ref.alpha), float(ref.alphaBound), float(ref.cs0)};
    in.diffusion = FourtakasDiffusion<false, true>::make(float(ref.delta * ref.h * ref.cs0), 1000.f,
                                                         float(1000 * 9.81 / ref.b), 1.f / 7.f);
    in.h = float(ref.h);
    in.eta2 = float(0.01 * ref.h * ref.h);
    in.support2 = float(4 * ref.h * ref.h);
    return in;
}

}  // namespace

TEST(FluidPair, TermsMatchTheTextbookFormulas) {
    const TextbookPair ref = damBreakPair();
    ASSERT_TRUE(FourtakasDiffusion<false>::seriesCovers(float(1000 * 9.81 / ref.b), 2 * ref.h));
    const DamBreakPair in = damBreakInteraction(ref);
    struct Case { double dr[3], dv[3], rhoB, pB; bool boundary; const char* what; };
    const Case cases[] = {
        {{0.006, -0.002, 0.004}, {-0.3, 0.1, -0.2}, 1003, 1500, false, "near piece, approaching, fluid"},
        {{0.006, -0.002, 0.004}, {0.3, -0.1, 0.2}, 1003, 1500, false, "near piece, receding, fluid"},
        {{0.012, 0.011, -0.015}, {-0.5, -0.4, 0.6}, 998, -300, false, "far piece, approaching, tension"},
        {{-0.020, 0.004, 0.009}, {0.2, 0.0, 0.1}, 1001, 700, false, "far piece, receding"},
        {{0.003, 0.008, 0.013}, {0.1, -0.4, -0.7}, 1012, 2100, true, "boundary neighbour, approaching"},
        {{0.0147, 0.0, 0.0}, {-1.0, 0.0, 0.0}, 1000, 0, false, "q = 1 exactly"},
    };
    const double rhoA = 1006, pA = 900, massB = 3.2e-6;
    for (const Case& c : cases) {
        double ace[3], arho, diffusion, mu;
        ref.eval(c.dr, c.dv, rhoA, pA, c.rhoB, c.pB, massB, c.boundary, ace, arho, diffusion, mu);
        const Vec3f dr{float(c.dr[0]), float(c.dr[1]), float(c.dr[2])};
        const Vec3f dv{float(c.dv[0]), float(c.dv[1]), float(c.dv[2])};
        InteractionSums s;
        in.fluidFrom(dr, norm2(dr), dv, in.self(float(rhoA), float(pA)), float(c.rhoB), float(c.pB), float(massB),
                     c.boundary, s);
        const double scale = std::sqrt(ace[0] * ace[0] + ace[1] * ace[1] + ace[2] * ace[2]);
        EXPECT_NEAR(s.ace.x, ace[0], 2e-5 * scale) << c.what;
        EXPECT_NEAR(s.ace.y, ace[1], 2e-5 * scale) << c.what;
        EXPECT_NEAR(s.ace.z, ace[2], 2e-5 * scale) << c.what;
        EXPECT_NEAR(s.arho, arho, 2e-5 * std::fabs(arho)) << c.what;
        EXPECT_NEAR(s.diffusion, diffusion, 2e-4 * std::fabs(diffusion) + 1e-12) << c.what;
        EXPECT_NEAR(s.viscdt, std::max(mu, 0.0), 2e-5 * std::fabs(mu)) << c.what;
        EXPECT_EQ(s.nearBoundary, int(c.boundary)) << c.what;
    }
}

TEST(FluidPair, MirrorIsWhatTheNeighbourGathers) {
    // A pair evaluated once for both: a's sums are fluidFrom's to the bit, and b's terms are the textbook terms
    // of b gathering from a (dr and dv reversed); for a boundary b, its continuity term with a's mass.
    const TextbookPair ref = damBreakPair();
    const DamBreakPair in = damBreakInteraction(ref);
    struct Case { double dr[3], dv[3], rhoB, pB; bool boundary; const char* what; };
    const Case cases[] = {
        {{0.006, -0.002, 0.004}, {-0.3, 0.1, -0.2}, 1003, 1500, false, "near piece, approaching"},
        {{0.012, 0.011, -0.015}, {-0.5, -0.4, 0.6}, 998, -300, false, "far piece, approaching, tension"},
        {{-0.020, 0.004, 0.009}, {0.2, 0.0, 0.1}, 1001, 700, false, "far piece, receding"},
        {{0.003, 0.008, 0.013}, {0.1, -0.4, -0.7}, 1012, 2100, true, "boundary neighbour"},
    };
    const double rhoA = 1006, pA = 900, massFluid = 3.2e-6, massBound = 2.9e-6;
    for (const Case& c : cases) {
        const double massB = c.boundary ? massBound : massFluid;
        const Vec3f dr{float(c.dr[0]), float(c.dr[1]), float(c.dr[2])};
        const Vec3f dv{float(c.dv[0]), float(c.dv[1]), float(c.dv[2])};
        const FluidSelf a = in.self(float(rhoA), float(pA));
        InteractionSums gathered, withMirror;
        MirrorTerms m;
        in.fluidFrom(dr, norm2(dr), dv, a, float(c.rhoB), float(c.pB), float(massB), c.boundary, gathered);
        in.fluidWithMirror(dr, norm2(dr), dv, a, float(c.rhoB), float(c.pB), float(massB), float(massFluid),
                           c.boundary, withMirror, m);
        EXPECT_EQ(withMirror.ace.x, gathered.ace.x) << c.what;
        EXPECT_EQ(withMirror.ace.y, gathered.ace.y) << c.what;
        EXPECT_EQ(withMirror.ace.z, gathered.ace.z) << c.what;
        EXPECT_EQ(withMirror.arho, gathered.arho) << c.what;
        EXPECT_EQ(withMirror.diffusion, gathered.diffusion) << c.what;
        EXPECT_EQ(withMirror.viscdt, gathered.viscdt) << c.what;
        const double back[3] = {-c.dr[0], -c.dr[1], -c.dr[2]}, dvBack[3] = {-c.dv[0], -c.dv[1], -c.dv[2]};
        double ace[3], arho, diffusion, mu;
        ref.eval(back, dvBack, c.rhoB, c.pB, rhoA, pA, massFluid, false, ace, arho, diffusion, mu);
        EXPECT_NEAR(m.arho, arho, 2e-5 * std::fabs(arho)) << c.what;
        if (c.boundary) continue;  // a wall particle keeps only its continuity term
        const double scale = std::sqrt(ace[0] * ace[0] + ace[1] * ace[1] + ace[2] * ace[2]);
        EXPECT_NEAR(m.ace.x, ace[0], 2e-5 * scale) << c.what;
        EXPECT_NEAR(m.ace.y, ace[1], 2e-5 * scale) << c.what;
        EXPECT_NEAR(m.ace.z, ace[2], 2e-5 * scale) << c.what;
        EXPECT_NEAR(m.diffusion, diffusion, 2e-4 * std::fabs(diffusion) + 1e-12) << c.what;
    }
}

TEST(FluidPair, ViscosityActsOnApproachingPairsOnly) {
    // Reversing the relative velocity of a receding pair leaves the pressure force and flips the continuity term;
    // only the approaching one gets the viscous push apart, so their accelerations differ by exactly that.
    using Pair = FluidInteraction<CubicSplineKernel, ArtificialViscosity, NoDensityDiffusion>;
    Pair in{};
    const float h = 0.02f;
    in.kernel = CubicSplineKernel::make(h, false);
    in.visco = ArtificialViscosity{0.1f, 0.1f, 30.f};
    in.h = h;
    in.eta2 = 0.01f * h * h;
    in.support2 = 4 * h * h;
    Pair noVisco = in;
    noVisco.visco = ArtificialViscosity{0.f, 0.f, 30.f};
    const Vec3f dr{0.01f, 0.005f, 0.f}, away{0.4f, 0.2f, 0.f}, towards{-0.4f, -0.2f, 0.f};
    const FluidSelf a = in.self(1000.f, 100.f);
    InteractionSums receding, receding0, approaching, approaching0;
    in.fluidFrom(dr, norm2(dr), away, a, 1000.f, 100.f, 1e-5f, false, receding);
    noVisco.fluidFrom(dr, norm2(dr), away, a, 1000.f, 100.f, 1e-5f, false, receding0);
    in.fluidFrom(dr, norm2(dr), towards, a, 1000.f, 100.f, 1e-5f, false, approaching);
    noVisco.fluidFrom(dr, norm2(dr), towards, a, 1000.f, 100.f, 1e-5f, false, approaching0);
    EXPECT_EQ(receding.ace.x, receding0.ace.x);
    EXPECT_EQ(receding.ace.y, receding0.ace.y);
    EXPECT_EQ(receding.ace.z, receding0.ace.z);
    EXPECT_GT(receding.viscdt, 0.f);     // h v.r / (r^2 + eta^2) of the receding pair
    EXPECT_EQ(approaching.viscdt, 0.f);  // an approaching pair does not raise it above the start
    // The approaching pair is pushed apart along dr (x and y grow) by the viscous term.
    EXPECT_GT(approaching.ace.x, approaching0.ace.x);
    EXPECT_GT(approaching.ace.y, approaching0.ace.y);
    EXPECT_FLOAT_EQ(approaching.arho, -receding.arho);
}
