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
    // The spline's two pieces, q = r/h in [0, 1] and in [1, 2]; every form below is built from these.
    COAST_HD Real wNear(Real q) const { return alpha * (Real(1) - Real(1.5) * q * q + Real(0.75) * q * q * q); }
    COAST_HD Real wFar(Real q) const { Real t = Real(2) - q; return Real(0.25) * alpha * t * t * t; }
    COAST_HD Real facNear(Real q, Real invR) const { return alpha * invH * (-Real(3) * q + Real(2.25) * q * q) * invR; }
    COAST_HD Real facFar(Real q, Real invR) const {
        Real t = Real(2) - q;
        return -Real(0.75) * alpha * invH * t * t * invR;
    }

    COAST_HD Real w(Real r) const {
        Real q = r * invH;
        if (q <= Real(1)) return wNear(q);
        if (q <= Real(2)) return wFar(q);
        return Real(0);
    }
    // (1/r) dW/dr from r and 1/r, so that grad W = fac * r_ab.
    COAST_HD Real fac(Real r, Real invR) const {
        Real q = r * invH;
        if (q <= Real(1)) return facNear(q, invR);
        if (q <= Real(2)) return facFar(q, invR);
        return Real(0);
    }
    COAST_HD Real fac(Real r) const { return fac(r, Real(1) / r); }
    // For r inside the support (the pair loop has r < 2h): one branch picks the piece for both.
    COAST_HD Real facInside(Real r, Real invR) const {
        Real q = r * invH;
        return q <= Real(1) ? facNear(q, invR) : facFar(q, invR);
    }
    COAST_HD void wAndFacInside(Real r, Real invR, Real& w, Real& f) const {
        Real q = r * invH;
        if (q <= Real(1)) {
            w = wNear(q);
            f = facNear(q, invR);
        } else {
            w = wFar(q);
            f = facFar(q, invR);
        }
    }
    static constexpr bool kTensileCorrection = true;
};

// The solver works in float.
using CubicSplineKernel = CubicSplineKernelT<float>;

}  // namespace coast::sph
