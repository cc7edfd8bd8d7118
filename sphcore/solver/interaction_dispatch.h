#pragma once
#include <cmath>
#include <type_traits>

#include "../physics/artificial_viscosity.h"
#include "../physics/density_diffusion.h"
#include "../physics/fluid_interaction.h"
#include "../physics/kernel_cubic_spline.h"
#include "../physics/kernel_wendland.h"
#include "../physics/laminar_viscosity.h"
#include "sim_config.h"

namespace coast::sph {

// Builds the FluidInteraction specialisation a case asks for and hands it to `use`, once per run;
// both backends instantiate their loops through this one selection.
template <class Use> auto dispatchInteraction(const SimConfig& c, Use&& use) {
    const float eta2 = float(0.01 * c.h * c.h);
    auto finish = [&](auto kernel, auto visco, auto diffusion) {
        FluidInteraction<decltype(kernel), decltype(visco), decltype(diffusion)> in;
        in.kernel = kernel;
        in.visco = visco;
        in.diffusion = diffusion;
        in.h = float(c.h);
        in.eta2 = eta2;
        in.support2 = float(4.0 * c.h * c.h);
        return use(in);
    };
    auto withDiffusion = [&](auto kernel, auto visco) {
        const float coef = float(c.diffusionValue * c.h * c.cs0);
        const double g = std::sqrt(c.gx * c.gx + c.gy * c.gy + c.gz * c.gz);
        const float rho0gOverB = float(c.rho0 * g / c.b), invGamma = float(1 / c.gamma), rho0 = float(c.rho0);
        const double support = 2 * c.h;
        const bool series = FourtakasDiffusion<false>::seriesCovers(rho0gOverB, support);
        auto fourtakas = [&](auto withBoundary) {
            constexpr bool kFull = decltype(withBoundary)::value;
            if (series) return finish(kernel, visco, FourtakasDiffusion<kFull, true>::make(coef, rho0, rho0gOverB, invGamma));
            return finish(kernel, visco, FourtakasDiffusion<kFull, false>::make(coef, rho0, rho0gOverB, invGamma));
        };
        switch (c.diffusion) {
            case DiffusionKind::Molteni: return finish(kernel, visco, MolteniDiffusion{coef});
            case DiffusionKind::Fourtakas: return fourtakas(std::false_type{});
            case DiffusionKind::FourtakasFull: return fourtakas(std::true_type{});
            default: return finish(kernel, visco, NoDensityDiffusion{});
        }
    };
    auto withVisco = [&](auto kernel) {
        if (c.visco == ViscoKind::Artificial)
            return withDiffusion(kernel, ArtificialViscosity{float(c.viscoValue), float(c.viscoValue * c.viscoBoundFactor),
                                                             float(c.cs0)});
        return withDiffusion(kernel, LaminarViscosity{float(c.viscoValue), float(c.viscoValue * c.viscoBoundFactor), eta2});
    };
    if (c.kernel == KernelKind::CubicSpline) return withVisco(CubicSplineKernel::make(c.h, c.twoD));
    return withVisco(WendlandKernel::make(c.h, c.twoD));
}

}  // namespace coast::sph
