#include <gtest/gtest.h>

#include <cmath>

#include "physics/kernel_cubic_spline.h"
#include "physics/kernel_wendland.h"

using namespace coast::sph;

namespace {

struct LatticeSums { double w = 0, gx = 0, gy = 0, gz = 0; };

// Sums W*V and grad W * V over a cubic lattice of spacing dp around a lattice point.
template <class K> LatticeSums latticeSums(const K& k, double dp, bool twoD) {
    LatticeSums s;
    int n = int(std::ceil(2 * k.h / dp)) + 1;
    double v = twoD ? dp * dp : dp * dp * dp;
    for (int i = -n; i <= n; ++i)
        for (int j = twoD ? 0 : -n; j <= (twoD ? 0 : n); ++j)
            for (int l = -n; l <= n; ++l) {
                double x = i * dp, y = j * dp, z = l * dp;
                double r = std::sqrt(x * x + y * y + z * z);
                s.w += k.w(float(r)) * v;
                if (r > 0) {
                    double f = k.fac(float(r));
                    s.gx += f * x * v;
                    s.gy += f * y * v;
                    s.gz += f * z * v;
                }
            }
    return s;
}

template <class K> void checkKernel(const char* name) {
    for (bool twoD : {true, false})
        for (double hdp : {1.2, 1.5, 2.0}) {
            SCOPED_TRACE(std::string(name) + (twoD ? " 2-D" : " 3-D") + " h/dp=" + std::to_string(hdp));
            double dp = 0.01;
            K k = K::make(hdp * dp, twoD);
            LatticeSums s = latticeSums(k, dp, twoD);
            EXPECT_NEAR(s.w, 1.0, 0.02);  // partition of unity on a full lattice
            double gscale = 1.0 / (hdp * dp);
            EXPECT_NEAR(s.gx / gscale, 0.0, 1e-5);
            EXPECT_NEAR(s.gy / gscale, 0.0, 1e-5);
            EXPECT_NEAR(s.gz / gscale, 0.0, 1e-5);
        }
}

// Radial integral of W over the plane or space: exactly 1 for a normalised kernel.
template <class K> double radialIntegral(const K& k, bool twoD) {
    const int n = 200000;
    double h = k.h, sum = 0, dr = 2 * h / n;
    for (int i = 0; i < n; ++i) {
        double r = (i + 0.5) * dr;
        sum += k.w(float(r)) * (twoD ? 2 * M_PI * r : 4 * M_PI * r * r) * dr;
    }
    return sum;
}

}  // namespace

TEST(Kernels, CubicSplineOnLattice) { checkKernel<CubicSplineKernel>("cubic"); }
TEST(Kernels, WendlandOnLattice) { checkKernel<WendlandKernel>("wendland"); }

TEST(Kernels, NormalisedInTwoAndThreeDimensions) {
    for (bool twoD : {true, false}) {
        EXPECT_NEAR(radialIntegral(CubicSplineKernel::make(0.02, twoD), twoD), 1.0, 1e-5);
        EXPECT_NEAR(radialIntegral(WendlandKernel::make(0.02, twoD), twoD), 1.0, 1e-5);
    }
}

TEST(Kernels, GradientIsTheDerivative) {
    for (bool twoD : {true, false}) {
        auto c = CubicSplineKernel::make(0.03, twoD);
        auto w = WendlandKernel::make(0.03, twoD);
        for (double r : {0.005, 0.02, 0.031, 0.045, 0.059}) {
            double e = 1e-4;  // float kernels: a wider step keeps rounding out of the difference
            double dc = (c.w(float(r + e)) - double(c.w(float(r - e)))) / (2 * e);
            double dw = (w.w(float(r + e)) - double(w.w(float(r - e)))) / (2 * e);
            EXPECT_NEAR(c.fac(float(r)) * r, dc, 5e-3 * std::fabs(dc) + 1.0);
            EXPECT_NEAR(w.fac(float(r)) * r, dw, 5e-3 * std::fabs(dw) + 1.0);
        }
    }
}

TEST(Kernels, ConstantsOfTheFormatsSpec) {
    // Spec §4.9: Wendland 3-D alpha = 0.41778/h^3 = 1.3092e5 for h = 0.014722431864.
    auto w = WendlandKernel::make(0.014722431864, false);
    EXPECT_NEAR(w.alpha, 1.3092e5, 5);
    // Run.out of the reference run: Cubic.a1 = 0.3183099 (1/pi), od_wdeltap = 2.350684e-4 for h = 0.034641.
    auto c = CubicSplineKernel::make(0.034641016, false);
    EXPECT_NEAR(c.alpha * std::pow(0.034641016, 3), 0.3183099, 1e-6);
    EXPECT_NEAR(c.invWdp, 2.350684e-4, 2e-9);
}

TEST(Kernels, PairFormFromReciprocalRadiusEqualsTheSeparateFunctions) {
    // The pair loop evaluates W and (1/r) dW/dr together from r and 1/r, without the support test (r < 2h
    // there); both must be the plain functions, on both spline pieces.
    for (double h : {0.0147, 0.1732}) {
        auto c = CubicSplineKernel::make(h, false);
        auto w = WendlandKernel::make(h, false);
        for (int k = 1; k < 400; ++k) {
            float r = float(2 * h * k / 400.0), inv = 1.f / r;
            float wc, fc, ww, fw;
            c.wAndFacInside(r, inv, wc, fc);
            w.wAndFacInside(r, inv, ww, fw);
            EXPECT_EQ(c.facInside(r, inv), fc);
            EXPECT_EQ(w.facInside(r, inv), fw);
            EXPECT_NEAR(wc, c.w(r), 2e-6f * std::fabs(c.w(0)));
            EXPECT_NEAR(fc, c.fac(r), 2e-5f * std::fabs(c.fac(float(h))));
            EXPECT_NEAR(ww, w.w(r), 2e-6f * std::fabs(w.w(0)));
            EXPECT_NEAR(fw, w.fac(r), 2e-5f * std::fabs(w.fac(float(h))));
        }
    }
}
