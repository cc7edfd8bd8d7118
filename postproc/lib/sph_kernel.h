#pragma once
#include <string>

#include "physics/kernel_cubic_spline.h"
#include "physics/kernel_wendland.h"

namespace coast::post {

// The two kernels of DualSPHysics, support 2h, in double: the solver's own kernel formulas
// (sphcore/physics) instantiated for double, chosen at run time because tools take -kernel.
enum class KernelKind { CubicSpline, Wendland };

class SphKernel {
public:
    SphKernel(KernelKind kind, double h, bool twoD);
    double support() const { return 2 * h_; }
    double h() const { return h_; }
    KernelKind kind() const { return kind_; }
    // W(r) for r = distance; 0 beyond the support.
    double w(double r) const { return kind_ == KernelKind::Wendland ? wendland_.w(r) : cubic_.w(r); }
    // The formulas themselves, for loops that choose the kernel once instead of at every w.
    const sph::WendlandKernelT<double>& wendland() const { return wendland_; }
    const sph::CubicSplineKernelT<double>& cubic() const { return cubic_; }

private:
    KernelKind kind_;
    double h_;
    sph::CubicSplineKernelT<double> cubic_;
    sph::WendlandKernelT<double> wendland_;
};

// "wendland" / "cubic" (case-insensitive); UsageError otherwise.
KernelKind parseKernelKind(const std::string& name);

}  // namespace coast::post
