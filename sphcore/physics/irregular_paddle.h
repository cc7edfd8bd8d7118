#pragma once
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "flap_regular.h"
#include "piston_regular.h"
#include "wave_spectrum.h"

namespace coast::sph {

// Irregular waves of first order from a piston or a flap (Liu & Frigaard 2001): the spectrum's band [fmin, fmax], where
// it stays above 1 % of its peak, split into N parts; one linear wave per part, amplitude a_i = sqrt(2 S(f_i) Δf),
// scaled so that the set's Hm0 = 4 sqrt(Σ a_i²/2) is Hs exactly, with a random phase; each made by Biesel's
// transfer function, stroke amplitude a_i / m1(k_i d) (a flap's m1 for its hinge: X is then the displacement at the
// still water level, and the flap turns by atan(X / (d + l))). The paddle follows the sum:
//   X(t) = r(t') Σ a_i/m1_i sin(ω_i τ + φ_i),  η(x, t) = r(t') Σ a_i cos(ω_i τ + φ_i - k_i x),
// τ = t - start + serieStart, t' = t - start, r the regular piston's ramp over rampTime seconds.
// Frequencies: `regular` at the parts' centres; `random` uniformly within each part. Phases uniform in [0, 2π),
// both from a Mersenne twister seeded with `seed` (the series is reproducible, not DualSPHysics's own).
enum class SpectrumSplit { Regular, Random };

struct IrregularWaveSpec {
    SpectrumSpec spectrum;
    SpectrumSplit split = SpectrumSplit::Regular;
    int waves = 50;
    uint32_t seed = 0;
    double depth = 0;
    double start = 0, duration = 0;  // the motion ends at start + duration; 0: never
    double serieStart = 0;           // τ at t = start
    double rampTime = 0;             // seconds; 0: none
    double g = 9.81;
    bool flap = false;         // a flap hinged hingeBelowBed below the bed instead of a piston
    double hingeBelowBed = 0;
};

class IrregularPaddle {
public:
    struct Component {
        double f, a, stroke, k, phase;  // stroke: the paddle's amplitude a / m1
    };

    explicit IrregularPaddle(const IrregularWaveSpec& s) : s_(s) {
        double fmin, fmax;
        spectrumBand(s.spectrum, 0.01, fmin, fmax);
        const int n = s.waves;
        const double df = (fmax - fmin) / n;
        std::mt19937 rng(s.seed);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        double m0 = 0;
        for (int i = 0; i < n; ++i) {
            Component c;
            c.f = fmin + (i + (s.split == SpectrumSplit::Random ? unit(rng) : 0.5)) * df;
            c.a = std::sqrt(2 * spectrumDensity(s.spectrum, c.f) * df);
            c.phase = 2 * M_PI * unit(rng);
            m0 += 0.5 * c.a * c.a;
            comps_.push_back(c);
        }
        const double scale = s.spectrum.hs / (4 * std::sqrt(m0));
        for (Component& c : comps_) {
            c.a *= scale;
            const double w = 2 * M_PI * c.f;
            c.k = linearWaveNumber(w, s.depth, s.g);
            const double kd = c.k * s.depth;
            c.stroke = c.a / (s.flap ? flapHeightToStroke(c.k, s.depth, s.hingeBelowBed) : pistonHeightToStroke(kd));
        }
        fmin_ = fmin, fmax_ = fmax;
    }

    const IrregularWaveSpec& spec() const { return s_; }
    const std::vector<Component>& components() const { return comps_; }
    double bandMin() const { return fmin_; }
    double bandMax() const { return fmax_; }
    double hm0() const {
        double m0 = 0;
        for (const Component& c : comps_) m0 += 0.5 * c.a * c.a;
        return 4 * std::sqrt(m0);
    }

    // The paddle's displacement x and velocity v at t, from one pass over the components (held after the end).
    void motion(double t, double& x, double& v) const {
        x = v = 0;
        double tl = t - s_.start;
        if (tl <= 0) return;
        const bool ended = s_.duration > 0 && tl > s_.duration;
        if (ended) tl = s_.duration;
        double sx, sv;
        series(tl + s_.serieStart, sx, sv);
        x = ramp(tl) * sx;
        v = ended ? 0 : rampRate(tl) * sx + ramp(tl) * sv;
    }
    double displacement(double t) const {
        double x, v;
        motion(t, x, v);
        return x;
    }
    double velocity(double t) const {
        double x, v;
        motion(t, x, v);
        return v;
    }
    // Linear theory's elevation at distance x from the paddle's rest position.
    double elevation(double x, double t) const {
        const double tl = t - s_.start;
        if (tl <= 0) return 0;
        double e = 0;
        for (const Component& c : comps_) e += c.a * std::cos(2 * M_PI * c.f * (tl + s_.serieStart) + c.phase - c.k * x);
        return ramp(tl) * e;
    }
    double end(double tmax) const { return s_.duration > 0 ? s_.start + s_.duration : tmax; }
    // A flap's angle and its rate at t (X at the still water level over the arm d + l).
    void flapMotion(double t, double& angle, double& rate) const {
        const double arm = s_.depth + s_.hingeBelowBed;
        double x, v;
        motion(t, x, v);
        const double q = x / arm;
        angle = std::atan(q);
        rate = v / arm / (1 + q * q);
    }
    double angle(double t) const {
        double a, r;
        flapMotion(t, a, r);
        return a;
    }
    double angularVelocity(double t) const {
        double a, r;
        flapMotion(t, a, r);
        return r;
    }

    // A quiet moment of the series from τ0 on: the τ in [τ0, τ0 + 5 Tp], sampled every Tp/100, where
    // X² + (V/ωp)² of the unramped paddle is least, so that a series entered there starts near rest.
    double quietStart(double tau0) const {
        const double tp = s_.spectrum.tp, wp = 2 * M_PI / tp;
        double best = tau0, bestValue = 1e300;
        for (int k = 0; k <= 500; ++k) {
            const double tau = tau0 + k * tp / 100;
            double x, v;
            series(tau, x, v);
            const double value = x * x + (v / wp) * (v / wp);
            if (value < bestValue) bestValue = value, best = tau;
        }
        return best;
    }
    void setSerieStart(double tau) { s_.serieStart = tau; }

private:
    // The unramped paddle's Σ stroke_i sin(ω_i τ + φ_i) and its τ derivative at series time τ.
    void series(double tau, double& x, double& v) const {
        x = v = 0;
        for (const Component& c : comps_) {
            const double w = 2 * M_PI * c.f, th = w * tau + c.phase;
            x += c.stroke * std::sin(th);
            v += c.stroke * w * std::cos(th);
        }
    }
    double ramp(double tl) const { return smoothRamp(tl, s_.rampTime); }
    double rampRate(double tl) const { return smoothRampRate(tl, s_.rampTime); }

    IrregularWaveSpec s_;
    std::vector<Component> comps_;
    double fmin_ = 0, fmax_ = 0;
};

}  // namespace coast::sph
