#pragma once
#include "host_device.h"

namespace coast::sph {

// Cubic spline kernel (Monaghan & Lattanzio 1985), support 2h; constants per formats spec §4.8.
template <class Real> struct CubicSplineKernelT {
    Real h = 0, alpha = 0;  // alpha = 10/(7 pi h^2) in 2-D, 1/(pi h^3) in 3-D
    Real invH = 0;
    Real invWdp = 0;        // 1/W(2h/3): normalises the tensile correction

    static CubicSplineKernelT make(double h, bool twoD) {
        constexpr double pi = 3.14159265358979323846;
        CubicSplineKernelT k;
        k.h = Real(h);
        k.invH = Real(1.0 / h);
        k.alpha = Real(twoD ? 10.0 / (7.0 * pi * h * h) : 1.0 / (pi * h * h * h));
        k.invWdp = Real(1) / k.w(Real(2.0 * h / 3.0));
        return k;
    }
    COAST_HD Real w(Real r) const {
        Real q = r * invH;
        if (q <= Real(1)) return alpha * (Real(1) - Real(1.5) * q * q + Real(0.75) * q * q * q);
        if (q <= Real(2)) { Real t = Real(2) - q; return Real(0.25) * alpha * t * t * t; }
        return Real(0);
    }
    // (1/r) dW/dr from r and 1/r (the pair loop has both from one rsqrt), so that grad W = fac * r_ab.
    COAST_HD Real fac(Real r, Real invR) const {
        Real q = r * invH;
        Real aa = alpha * invH;
        if (q <= Real(1)) return aa * (-Real(3) * q + Real(2.25) * q * q) * invR;
        if (q <= Real(2)) { Real t = Real(2) - q; return -Real(0.75) * aa * t * t * invR; }
        return Real(0);
    }
    COAST_HD Real fac(Real r) const { return fac(r, Real(1) / r); }
    COAST_HD void wAndFac(Real r, Real invR, Real& w, Real& f) const {
        w = this->w(r);
        f = fac(r, invR);
    }
    static constexpr bool kTensileCorrection = true;
};

// The solver works in float.
using CubicSplineKernel = CubicSplineKernelT<float>;

}  // namespace coast::sph
