#pragma once
#include <cmath>

namespace coast::sph {

// Sea-state spectra in frequency f [Hz] for a significant height Hs and peak period Tp (fp = 1/Tp):
//   Pierson-Moskowitz (in its Hs, Tp form): S(f) = 5/16 Hs² fp⁴ f⁻⁵ exp(-5/4 (fp/f)⁴), whose area is Hs²/16;
//   JONSWAP: A(γ) S_PM(f) γ^exp(-(f - fp)² / (2 σ² fp²)), σ = 0.07 below fp and 0.09 above, with
//   A(γ) = 1 - 0.287 ln γ, which keeps the area near Hs²/16 (within 1-2 % for γ 1-7).
enum class SpectrumKind { Jonswap, PiersonMoskowitz };

struct SpectrumSpec {
    SpectrumKind kind = SpectrumKind::Jonswap;
    double hs = 0, tp = 0, gamma = 3.3;
};

inline double piersonMoskowitz(double f, double hs, double fp) {
    if (f <= 0) return 0;
    const double r = fp / f, r4 = r * r * r * r;
    return 5.0 / 16.0 * hs * hs * fp * fp * fp * fp / (f * f * f * f * f) * std::exp(-1.25 * r4);
}

inline double spectrumDensity(const SpectrumSpec& s, double f) {
    const double fp = 1 / s.tp, pm = piersonMoskowitz(f, s.hs, fp);
    if (s.kind == SpectrumKind::PiersonMoskowitz) return pm;
    const double sigma = f <= fp ? 0.07 : 0.09, q = (f - fp) / (sigma * fp);
    return (1 - 0.287 * std::log(s.gamma)) * pm * std::pow(s.gamma, std::exp(-0.5 * q * q));
}

// The band where the density is at least `fraction` of its value at fp, by bisection on each side of the peak
// (both spectra rise monotonically to fp and fall after it).
inline void spectrumBand(const SpectrumSpec& s, double fraction, double& fmin, double& fmax) {
    const double fp = 1 / s.tp, target = fraction * spectrumDensity(s, fp);
    auto solve = [&](double lo, double hi, bool rising) {
        for (int it = 0; it < 200; ++it) {
            const double mid = 0.5 * (lo + hi);
            const bool above = spectrumDensity(s, mid) >= target;
            if (above == rising) hi = mid;
            else lo = mid;
        }
        return 0.5 * (lo + hi);
    };
    fmin = solve(1e-3 * fp, fp, true);
    fmax = solve(fp, 20 * fp, false);
}

}  // namespace coast::sph
