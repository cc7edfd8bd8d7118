#include <gtest/gtest.h>

#include <cmath>

#include "physics/kernel_wendland.h"
#include "physics/sps_turbulence.h"

using namespace coast::sph;

// Simple shear v_x = G z: S_xz = G/2, |S| = sqrt(2 S:S) = G, nu_t = (Cs dl)^2 G, tau_xz/rho = nu_t G,
// and the isotropic part -(2/3) CI dl^2 G^2 on the diagonal.
TEST(SpsTurbulence, StressOfASimpleShear) {
    const double dp = 0.01;
    SpsTurbulence sps = SpsTurbulence::make(dp, false);
    double dl = std::sqrt(3 * dp * dp) / 3;
    EXPECT_NEAR(sps.smag, 0.12 * 0.12 * dl * dl, 1e-12);
    EXPECT_NEAR(sps.blin, 0.0066 * dl * dl, 1e-12);
    const float G = 3.f;
    StrainRate g;
    g.xz = G / 2;  // dvx/dz = G
    SymTensor t = sps.stress(g);
    EXPECT_NEAR(t.xz, sps.smag * G * G, 1e-9);
    EXPECT_NEAR(t.xx, -(2.0 / 3.0) * sps.blin * G * G, 1e-12);
    EXPECT_NEAR(t.zz, t.xx, 1e-12);
    EXPECT_EQ(t.xy, 0.f);
    EXPECT_EQ(t.yz, 0.f);
}

// The SPH strain rate on a full lattice recovers a linear field's: v_x = G z gives S_xz = G/2, no diagonal.
TEST(SpsTurbulence, LatticeStrainRate) {
    const double dp = 0.01, h = 1.5 * dp;
    WendlandKernel k = WendlandKernel::make(h, false);
    const float G = 2.f, V = float(dp * dp * dp);
    StrainRate g;
    for (int i = -3; i <= 3; ++i)
        for (int j = -3; j <= 3; ++j)
            for (int l = -3; l <= 3; ++l) {
                if (!i && !j && !l) continue;
                Vec3f dr{float(-i * dp), float(-j * dp), float(-l * dp)};  // r_a - r_b with a at the origin
                float r = std::sqrt(norm2(dr));
                if (r >= 2 * h) continue;
                Vec3f vb{G * float(l * dp), 0.f, 0.f};  // v_x = G z at b
                g.add(vb, dr, k.fac(r), V);
            }
    EXPECT_NEAR(g.xz, G / 2, 0.03 * G / 2);
    EXPECT_NEAR(g.xx, 0.f, 1e-4);
    EXPECT_NEAR(g.zz, 0.f, 1e-4);
    EXPECT_NEAR(g.xy, 0.f, 1e-4);
    EXPECT_NEAR(g.yz, 0.f, 1e-4);
}
