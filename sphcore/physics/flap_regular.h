#pragma once
#include <cmath>

#include "piston_regular.h"

namespace coast::sph {

// Linear wavemaker theory (Biesel) for a paddle whose horizontal displacement is S/2 f(z) sin(ωt), f(0) = 1 at
// the still water level: far from it the wave height is H = S · 4 k sinh kd I / (sinh 2kd + 2kd), with
// I = ∫_{-d}^{0} f(z) cosh k(d+z) dz. A flap turning about a hinge l below the bed (l < 0: |l| above it, the
// water below the hinge then stays still) has f(z) = (z + d + l)/(d + l), which integrates to
//   I = [(d + l) sinh kd / k - (cosh kd - cosh(k max(0, -l))) / k²] / (d + l).
// l = 0 gives Dean & Dalrymple's 4 sinh kd (kd sinh kd - cosh kd + 1) / (kd (sinh 2kd + 2kd)); l → ∞ the piston's.
inline double flapHeightToStroke(double k, double d, double l) {
    const double kd = k * d, arm = d + l, low = std::cosh(k * std::fmax(0.0, -l));
    const double integral = (arm * std::sinh(kd) / k - (std::cosh(kd) - low) / (k * k)) / arm;
    return 4 * k * std::sinh(kd) * integral / (std::sinh(2 * kd) + 2 * kd);
}

inline double pistonHeightToStroke(double kd) { return 2 * (std::cosh(2 * kd) - 1) / (std::sinh(2 * kd) + 2 * kd); }

// Regular waves of first order from a flap: its displacement at the still water level is that of a piston
// making the same wave with the stroke scaled by the ratio of the two transfer functions (same ramp, phase and
// timing), and the flap turns by atan(X / (d + l)) about its hinge.
class FlapRegular {
public:
    FlapRegular(const RegularWaveSpec& s, double hingeBelowBed)
        : l_(hingeBelowBed), arm_(s.depth + hingeBelowBed),
          m1_(flapHeightToStroke(linearWaveNumber(2 * M_PI / s.period, s.depth, s.g), s.depth, hingeBelowBed)),
          surface_(surfaceSpec(s, m1_)) {}
    const PistonRegular& surfaceMotion() const { return surface_; }  // the displacement at the still water level
    double heightToStroke() const { return m1_; }
    double stroke() const { return surface_.stroke(); }  // at the still water level
    double hingeBelowBed() const { return l_; }
    double angle(double t) const { return std::atan(surface_.displacement(t) / arm_); }
    double angularVelocity(double t) const {
        const double q = surface_.displacement(t) / arm_;
        return surface_.velocity(t) / arm_ / (1 + q * q);
    }

private:
    static RegularWaveSpec surfaceSpec(RegularWaveSpec s, double m1) {
        s.gainStroke *= pistonHeightToStroke(linearWaveNumber(2 * M_PI / s.period, s.depth, s.g) * s.depth) / m1;
        s.order = 1;
        return s;
    }
    double l_, arm_, m1_;
    PistonRegular surface_;
};

}  // namespace coast::sph
