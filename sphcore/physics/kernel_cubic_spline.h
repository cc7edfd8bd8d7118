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
    // For r inside the support (the pair loop has r < 2h), with selects instead of a branch: the lanes of a warp
    // hold neighbours on both pieces, and a branch made them run both paths plus its own bookkeeping.
    COAST_HD void wAndFacInside(Real r, Real invR, Real& w, Real& f) const {
        wScaledAndFacInside(r, invR, alpha, w, f);
    }
    // As wAndFacInside with W / W(2h/3) for w, the tensile correction's ratio: the scale alpha/W(2h/3) is the same
    // for every pair, so the ratio costs no multiply of its own.
    COAST_HD void wOverWdpAndFacInside(Real r, Real invR, Real& wRatio, Real& f) const {
        wScaledAndFacInside(r, invR, alpha * invWdp, wRatio, f);
    }
    COAST_HD void wScaledAndFacInside(Real r, Real invR, Real scale, Real& w, Real& f) const {
        const Real q = r * invH, t = Real(2) - q, t2 = t * t;
        const bool nearPiece = q <= Real(1);
        const Real wn = Real(1) + q * q * (Real(0.75) * q - Real(1.5)), wf = Real(0.25) * t2 * t;
        w = scale * (nearPiece ? wn : wf);
        f = facShape(q, t2, nearPiece) * invR;
    }
    COAST_HD Real facInside(Real r, Real invR) const {
        const Real q = r * invH, t = Real(2) - q;
        return facShape(q, t * t, q <= Real(1)) * invR;
    }
    // dW/dr on either piece: -0.75 alpha/h times q (4 - 3q) near, (2 - q)^2 far.
    COAST_HD Real facShape(Real q, Real t2, bool nearPiece) const {
        return -Real(0.75) * alpha * invH * (nearPiece ? q * (Real(4) - Real(3) * q) : t2);
    }
    static constexpr bool kTensileCorrection = true;
};

// The solver works in float.
using CubicSplineKernel = CubicSplineKernelT<float>;

}  // namespace coast::sph
