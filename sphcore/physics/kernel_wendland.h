#pragma once
#include "host_device.h"

namespace coast::sph {

// Wendland C2 kernel (Wendland 1995), support 2h; constants per formats spec §4.8.
template <class Real> struct WendlandKernelT {
    Real h = 0, alpha = 0;  // 7/(4 pi h^2) in 2-D, 21/(16 pi h^3) in 3-D
    Real invWdp = 0;
    Real invH = 0, facCoef = 0;  // 1/h, -5 alpha / h^2

    static WendlandKernelT make(double h, bool twoD) {
        constexpr double pi = 3.14159265358979323846;
        WendlandKernelT k;
        k.h = Real(h);
        k.alpha = Real(twoD ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h));
        k.invH = Real(1.0 / h);
        k.facCoef = Real(-5.0 * double(k.alpha) / (h * h));
        k.invWdp = Real(1) / k.w(Real(2.0 * h / 3.0));
        return k;
    }
    // The kernel and its (1/r) dW/dr for q = r/h in [0, 2]; every form below is built from these.
    COAST_HD Real wOf(Real q) const {
        Real t = Real(1) - Real(0.5) * q;
        Real t2 = t * t;
        return alpha * t2 * t2 * (Real(2) * q + Real(1));
    }
    COAST_HD Real facOf(Real q) const {
        Real t = Real(1) - Real(0.5) * q;
        return facCoef * t * t * t;
    }

    COAST_HD Real w(Real r) const {
        Real q = r * invH;
        return q >= Real(2) ? Real(0) : wOf(q);
    }
    // (1/r) dW/dr, so that grad W = fac * r_ab; Wendland's needs no 1/r (the pair loop's form takes it anyway).
    COAST_HD Real fac(Real r, Real /*invR*/) const {
        Real q = r * invH;
        return q >= Real(2) ? Real(0) : facOf(q);
    }
    COAST_HD Real fac(Real r) const { return fac(r, Real(0)); }
    // For r inside the support (the pair loop has r < 2h): no support test.
    COAST_HD Real facInside(Real r, Real /*invR*/) const { return facOf(r * invH); }
    COAST_HD void wAndFacInside(Real r, Real /*invR*/, Real& w, Real& f) const {
        Real q = r * invH;
        w = wOf(q);
        f = facOf(q);
    }
    static constexpr bool kTensileCorrection = false;
};

// The solver works in float.
using WendlandKernel = WendlandKernelT<float>;

}  // namespace coast::sph
