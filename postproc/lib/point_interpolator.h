#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "cell_grid.h"
#include "part_snapshot.h"
#include "sph_kernel.h"

namespace coast::post {

// Raw SPH sums at a point over the chosen particles j (V_j = m_j/ρ_j): the kernel sum Σ V_j W and
// the V_j W-weighted sums of velocity, speed, density and pressure.
struct KernelSums {
    double kernelSum = 0;   // Σ V_j W_j (1 inside a full kernel; ~0.5 at a free surface)
    std::array<double, 3> vel{};
    double velMag = 0;      // Σ V_j W |v_j|: MeasureTool's Vel.m interpolates the speed, not the vector
    double rhop = 0, press = 0;
    uint32_t neighbours = 0;

    // One particle's terms, W = w at its distance: volume m/rho, velocity v (3 floats), speed |v| and pressure,
    // the last two only where asked for; the one formula of both the gather (PointInterpolator) and the
    // scatter (ScatterInterpolator).
    void add(double volume, double w, const float* v, double speed, double rho, double pressure, bool withSpeed,
             bool withPressure) {
        const double vw = volume * w;
        kernelSum += vw;
        for (int k = 0; k < 3; ++k) vel[k] += vw * v[k];
        if (withSpeed) velMag += vw * speed;
        rhop += vw * rho;
        if (withPressure) press += vw * pressure;
        ++neighbours;
    }
};

// Values at a point after the Shepard (kernel-sum) correction, or the dummy value where the kernel
// sum is below the limit (too few particles for a meaningful value).
struct PointValues {
    bool valid = false;
    double kernelSum = 0;
    std::array<double, 3> vel{};
    double velMag = 0, rhop = 0, press = 0;
};

// Shepard: divide by the kernel sum (zeroth order, what DualSPHysics's MeasureTool does).
// Linear: a first-order (moving least squares) fit that reproduces linear fields exactly; it falls
// back to Shepard where the neighbours do not span the space (too few or all in one plane).
enum class Correction { Shepard, Linear };

struct InterpolationSettings {
    double kcLimit = 0.5;     // minimum kernel sum for the correction to apply
    bool useDummy = true;     // below the limit: dummy value (true) or the uncorrected sums (false)
    double dummy = 0;
    Correction correction = Correction::Shepard;
    bool twoD = false;        // the linear fit then ignores y
    bool pressure = true;     // false: pressures are neither computed nor interpolated (press stays 0)
    bool speed = true;        // false: speeds are neither computed nor interpolated (velMag stays 0)
};

// Whether a point's kernel sum is enough for the Shepard correction (the settings' limit, and above zero).
inline bool shepardApplies(double kernelSum, const InterpolationSettings& set) {
    return kernelSum >= set.kcLimit && kernelSum > 0;
}

// The Shepard-corrected values of one point's sums, or the dummy (or the raw sums) below the limit;
// shared by the gather (PointInterpolator) and the scatter (ScatterInterpolator) paths.
PointValues shepardValues(const KernelSums& s, const InterpolationSettings& set);

class PointInterpolator {
public:
    PointInterpolator(SphKernel kernel, InterpolationSettings s) : kernel_(kernel), set_(s) {}
    // Uses the snapshot's particles listed in `members`; mass per particle from their type. Called once per
    // part on the same interpolator, it reuses its buffers (no allocation after the first part). With
    // `reach`, every later query must lie in one of its boxes (see CellGrid::build): the same values, and
    // only the particles near those boxes are binned.
    void setParticles(const PartSnapshot& snap, const std::vector<uint32_t>& members, const std::vector<float>& mass,
                      const std::vector<QueryBox>* reach = nullptr);

    KernelSums sums(const std::array<double, 3>& p) const;
    PointValues values(const std::array<double, 3>& p) const;

    // The nearest chosen particle within the kernel support of p (its index in the snapshot), or -1.
    int64_t nearest(const std::array<double, 3>& p) const {
        int64_t best = -1;
        double bestR = 0;
        grid_.forEachNear(p, kernel_.support(), [&](uint32_t j, double r) {
            if (best < 0 || r < bestR || (r == bestR && j < best)) best = j, bestR = r;  // ties: the lower index
        });
        return best;
    }
    // Σ V_j W f(j) / Σ V_j W at p for any per-particle scalar f, or the settings' dummy below the kernel-sum limit.
    template <class F> double shepardOf(const std::array<double, 3>& p, F&& f) const {
        double sum = 0, weighted = 0;
        forEachWeight(p, [&](uint32_t j, double volume, double w) {
            sum += volume * w;
            weighted += volume * w * f(j);
        });
        if (shepardApplies(sum, set_)) return weighted / sum;
        return set_.useDummy ? set_.dummy : weighted;
    }
    const SphKernel& kernel() const { return kernel_; }

private:
    // Calls f(j, V_j = m_j/ρ_j, W(r_j)) for every chosen particle within the kernel support of p: the one
    // place the interpolation's weights are formed.
    template <class F> void forEachWeight(const std::array<double, 3>& p, F&& f) const {
        grid_.forEachNear(p, kernel_.support(),
                          [&](uint32_t j, double r) { f(j, double((*mass_)[j]) / snap_->rhop[j], kernel_.w(r)); });
    }
    bool linearFit(const std::array<double, 3>& p, PointValues& v) const;

    SphKernel kernel_;
    InterpolationSettings set_;
    const PartSnapshot* snap_ = nullptr;
    const std::vector<float>* mass_ = nullptr;
    std::vector<float> press_;
    CellGrid grid_;
};

}  // namespace coast::post
