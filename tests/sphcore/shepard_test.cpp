#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "physics/kernel_cubic_spline.h"
#include "solver/cell_list.h"
#include "solver/force_evaluator.h"

using namespace coast::sph;

namespace {

// A periodic-free 2-D lattice block of fluid, dp = 0.01, with one density per particle.
ParticleState lattice(int nx, int nz, double dp) {
    ParticleState s;
    s.idp.reserve(size_t(nx * nz));
    s.resize(size_t(nx * nz));
    s.nBound = 0;
    size_t k = 0;
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < nz; ++j, ++k) {
            s.idp[k] = uint32_t(k);
            s.pos[k] = {i * dp, 0, j * dp};
            s.vel[k] = {0, 0, 0};
            s.rho[k] = 1000.f;
        }
    return s;
}

SimConfig config(double dp) {
    SimConfig c;
    c.twoD = true;
    c.dp = dp;
    c.h = std::sqrt(2.0) * dp;
    c.b = 1e5;
    c.cs0 = 10;
    c.massBound = c.massFluid = 1000 * dp * dp;
    c.kernel = KernelKind::CubicSpline;
    return c;
}

}  // namespace

TEST(ShepardFilter, RestoresAPerturbedUniformField) {
    const double dp = 0.01;
    ParticleState s = lattice(40, 40, dp);
    SimConfig c = config(dp);
    auto eval = makeCpuForceEvaluator(c);
    CellList cells;
    cells.configure(makeCellGrid({-0.05, -0.05, -0.05}, {0.45, 0.05, 0.45}, 2 * c.h, 1, true));
    // Masses m = rho0 dp^2 with densities 1000 (1 + 2% noise): the filter takes each particle back
    // towards the density its neighbourhood implies (eq. 8-9: sum m W / sum (m/rho) W).
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-0.02f, 0.02f);
    for (auto& r : s.rho) r = 1000.f * (1.f + u(rng));
    auto interior = [&](size_t i) {
        return s.pos[i].x > 0.05 && s.pos[i].x < 0.34 && s.pos[i].z > 0.05 && s.pos[i].z < 0.34;
    };
    auto spread = [&]() {
        double sum = 0, sum2 = 0;
        int n = 0;
        for (size_t i = 0; i < s.n; ++i)
            if (interior(i)) { sum += s.rho[i]; sum2 += double(s.rho[i]) * s.rho[i]; ++n; }
        double mean = sum / n;
        return std::pair{mean, std::sqrt(sum2 / n - mean * mean)};
    };
    auto [mean0, sd0] = spread();
    cells.sortParticles(s);
    // Independent brute-force evaluation of eq. 8-9 with the same kernel, before filtering.
    CubicSplineKernel k = CubicSplineKernel::make(c.h, true);
    std::vector<double> expected(s.n);
    for (size_t a = 0; a < s.n; ++a) {
        double num = 0, den = 0;
        for (size_t b = 0; b < s.n; ++b) {
            double dx = s.pos[a].x - s.pos[b].x, dz = s.pos[a].z - s.pos[b].z;
            double w = k.w(float(std::sqrt(dx * dx + dz * dz)));
            num += c.massFluid * w;
            den += c.massFluid / s.rho[b] * w;
        }
        expected[a] = num / den;
    }
    eval->shepard(s, cells);
    for (size_t a = 0; a < s.n; ++a) ASSERT_NEAR(s.rho[a], expected[a], 1e-3) << a;
    auto [mean1, sd1] = spread();
    EXPECT_LT(sd1, 0.4 * sd0) << sd0 << " -> " << sd1;  // the noise is smoothed out...
    EXPECT_NEAR(mean1, mean0, 0.002 * mean0);           // ...around the same mean

    // An already uniform field is a fixed point of the filter in the interior.
    for (auto& r : s.rho) r = 1000.f;
    eval->shepard(s, cells);
    for (size_t i = 0; i < s.n; ++i)
        if (interior(i)) {
            ASSERT_NEAR(s.rho[i], 1000.f, 0.01f);
        }
}
