#pragma once
#include <cmath>

namespace coast::sph {

// Regular waves from a piston wavemaker, first or second order (Madsen 1971): the first-order stroke S0 follows
// from linear wavemaker theory, H/S0 = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd), and second order adds the 2ω term
// that cancels the spurious free second harmonic:
//   X(t) = r(τ) [ S0/2 sin θ + (H²/(32 d)) (3 cosh kd / sinh³ kd - 2/m1) sin 2θ ],  θ = ω t' + φ,  m1 = H/S0.
// The ramp r(τ) = 1 - (1-τ)³ (1+3τ), τ = t'/(ramp·T), rises from 0 to 1 with zero slope at both ends; this is
// the ramp the real solver's WavePaddle CSV shows (it matches its 400 positions to the printed 6 decimals).
struct RegularWaveSpec {
    int order = 1;              // 1 or 2
    double depth = 0;           // still water depth d [m]
    double height = 0;          // H [m]
    double period = 0;          // T [s]
    double phase = 0;           // φ [rad]
    double start = 0;           // t' = t - start
    double duration = 0;        // motion ends at start + duration; 0: never
    double rampPeriods = 0;     // ramp length in periods; 0: none
    double gainStroke = 1;      // scales the whole paddle motion
    double g = 9.81;
};

// Wave number of a linear wave of angular frequency w in depth d: w² = g k tanh(k d), by Newton from the deep
// water guess (f is increasing and concave in k, so Newton from above the root converges monotonically).
inline double linearWaveNumber(double w, double d, double g) {
    double k = std::fmax(w * w / g, w / std::sqrt(g * d));
    for (int it = 0; it < 100; ++it) {
        double th = std::tanh(k * d);
        double f = g * k * th - w * w;
        double df = g * th + g * k * d * (1 - th * th);
        double step = f / df;
        k -= step;
        if (std::fabs(step) < 1e-15 * k) break;
    }
    return k;
}

// The paddles' ramp r(τ) = 1 - (1-τ)³ (1+3τ), τ = tl/len, and its time derivative; 1 and 0 from len on (or
// without a ramp, len <= 0).
inline double smoothRamp(double tl, double len) {
    if (len <= 0 || tl >= len) return 1;
    const double tau = tl / len, u = 1 - tau;
    return 1 - u * u * u * (1 + 3 * tau);
}
inline double smoothRampRate(double tl, double len) {
    if (len <= 0 || tl >= len) return 0;
    const double tau = tl / len, u = 1 - tau;
    return 12 * tau * u * u / len;  // d/dτ [1 - u³(1+3τ)] = 12 τ u²
}

class PistonRegular {
public:
    explicit PistonRegular(const RegularWaveSpec& s) : s_(s) {
        w_ = 2 * M_PI / s.period;
        k_ = linearWaveNumber(w_, s.depth, s.g);
        const double kd = k_ * s.depth;
        m1_ = 2 * (std::cosh(2 * kd) - 1) / (std::sinh(2 * kd) + 2 * kd);
        a1_ = s.gainStroke * 0.5 * s.height / m1_;
        const double sh = std::sinh(kd);
        a2_ = s.order >= 2 ? s.gainStroke * s.height * s.height / (32 * s.depth) * (3 * std::cosh(kd) / (sh * sh * sh) - 2 / m1_)
                           : 0;
    }

    const RegularWaveSpec& spec() const { return s_; }
    double waveNumber() const { return k_; }
    double wavelength() const { return 2 * M_PI / k_; }
    double stroke() const { return 2 * a1_; }  // first-order stroke S0 (with the gain)
    double firstOrderAmplitude() const { return a1_; }
    double secondOrderAmplitude() const { return a2_; }
    // Where the motion stops (infinite when it never does).
    double end(double tmax) const { return s_.duration > 0 ? s_.start + s_.duration : tmax; }

    // Ramp factor and its time derivative at local time tl >= 0.
    double ramp(double tl) const { return smoothRamp(tl, s_.rampPeriods * s_.period); }
    double rampRate(double tl) const { return smoothRampRate(tl, s_.rampPeriods * s_.period); }

    // Paddle displacement along its direction from the rest position (0 before start, held after the end).
    double displacement(double t) const {
        double tl = local(t);
        if (tl <= 0) return 0;
        return ramp(tl) * shape(tl);
    }
    double velocity(double t) const {
        double tl = t - s_.start;
        if (tl <= 0 || (s_.duration > 0 && tl > s_.duration)) return 0;
        const double th = w_ * tl + s_.phase;
        const double dshape = a1_ * w_ * std::cos(th) + 2 * w_ * a2_ * std::cos(2 * th);
        return rampRate(tl) * shape(tl) + ramp(tl) * dshape;
    }

    // Theoretical free surface at distance x from the paddle's rest position (Stokes first or second order), with
    // the paddle's ramp, for time t (still water before the start).
    double elevation(double x, double t, int order) const {
        double tl = t - s_.start;
        if (tl <= 0) return 0;
        const double kd = k_ * s_.depth, sh = std::sinh(kd);
        const double th = w_ * tl + s_.phase - k_ * x;
        double eta = 0.5 * s_.height * std::cos(th);
        if (order >= 2)
            eta += M_PI * s_.height * s_.height / (8 * wavelength()) * std::cosh(kd) * (2 + std::cosh(2 * kd)) / (sh * sh * sh) *
                   std::cos(2 * th);
        return ramp(tl) * eta;
    }
    // Theoretical orbital velocity (u along the paddle direction, w vertical) at x and z (z from the still water
    // level, negative below it).
    void orbitalVelocity(double x, double z, double t, int order, double& u, double& w) const {
        u = w = 0;
        double tl = t - s_.start;
        if (tl <= 0) return;
        const double kd = k_ * s_.depth, sh = std::sinh(kd), kz = k_ * (s_.depth + z);
        const double th = w_ * tl + s_.phase - k_ * x;
        const double c1 = 0.5 * s_.height * w_ / sh;
        u = c1 * std::cosh(kz) * std::cos(th);
        w = -c1 * std::sinh(kz) * std::sin(th);
        if (order >= 2) {
            const double c2 = 3.0 / 16 * s_.height * s_.height * w_ * k_ / (sh * sh * sh * sh);
            u += c2 * std::cosh(2 * kz) * std::cos(2 * th);
            w -= c2 * std::sinh(2 * kz) * std::sin(2 * th);
        }
        const double r = ramp(tl);
        u *= r;
        w *= r;
    }

private:
    double local(double t) const {
        double tl = t - s_.start;
        if (s_.duration > 0 && tl > s_.duration) tl = s_.duration;
        return tl;
    }
    double shape(double tl) const {
        const double th = w_ * tl + s_.phase;
        return a1_ * std::sin(th) + a2_ * std::sin(2 * th);
    }

    RegularWaveSpec s_;
    double w_ = 0, k_ = 0, m1_ = 0, a1_ = 0, a2_ = 0;
};

}  // namespace coast::sph
