#include "free_particles.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace coast::gencase {

namespace {

// ceil with a relative slack, so that a ratio meant to be whole (R/dp = 20) is not pushed up by rounding.
int64_t ceilWhole(double v) {
    const double r = std::round(v);
    return std::fabs(v - r) <= 1e-9 * std::max(1.0, std::fabs(v)) ? static_cast<int64_t>(r) : static_cast<int64_t>(std::ceil(v));
}

}  // namespace

void drawFreeDisc2D(double cx, double y, double cz, double radius, PointLabel label, PointGrid& g,
                    std::vector<FreeParticle>& out) {
    const Lattice& l = g.lattice();
    const double dp = l.dp;
    // Clear the lattice points the disc covers, out to 0.75 dp beyond its radius.
    const double clear = radius + kFreeClearance * dp;
    const int64_t i0 = std::max<int64_t>(0, static_cast<int64_t>(std::floor(l.ratio(0, cx - clear))) - 1);
    const int64_t i1 = std::min<int64_t>(l.n[0] - 1, static_cast<int64_t>(std::ceil(l.ratio(0, cx + clear))) + 1);
    const int64_t k0 = std::max<int64_t>(0, static_cast<int64_t>(std::floor(l.ratio(2, cz - clear))) - 1);
    const int64_t k1 = std::min<int64_t>(l.n[2] - 1, static_cast<int64_t>(std::ceil(l.ratio(2, cz + clear))) + 1);
    for (int64_t i = i0; i <= i1; ++i)
        for (int64_t k = k0; k <= k1; ++k) {
            const double dx = l.coord(0, i) - cx, dz = l.coord(2, k) - cz;
            if (std::sqrt(dx * dx + dz * dz) < clear) g.set(i, 0, k, kVoid);
        }
    out.push_back({{cx, y, cz}, label});
    const int64_t rings = ceilWhole(radius / dp);
    const double step = radius / static_cast<double>(rings);
    for (int64_t k = 1; k <= rings; ++k) {
        const double r = step * static_cast<double>(k);
        const int64_t n = static_cast<int64_t>(std::ceil(2 * std::numbers::pi * r / dp));
        const double a = (360.0 / static_cast<double>(n)) * (std::numbers::pi / 180.0);
        const double c = std::cos(a), s = std::sin(a);
        // The turn about the centre as one affine map: x' = c·x − s·z + tx, z' = s·x + c·z + tz.
        const double tx = (c * -cx - s * -cz) + cx, tz = (s * -cx + c * -cz) + cz;
        double x = cx, z = cz + r;
        for (int64_t j = 0; j < n; ++j) {
            out.push_back({{x, y, z}, label});
            const double nx = c * x - s * z + tx, nz = s * x + c * z + tz;
            x = nx, z = nz;
        }
    }
}

void settleFreeParticles(const PointGrid& g, std::vector<FreeParticle>& free) {
    const Lattice& l = g.lattice();
    const double lim = kFreeClearance * l.dp;
    std::erase_if(free, [&](const FreeParticle& f) {
        const int64_t ci = static_cast<int64_t>(std::floor(l.ratio(0, f.pos[0])));
        const int64_t cj = static_cast<int64_t>(std::floor(l.ratio(1, f.pos[1])));
        const int64_t ck = static_cast<int64_t>(std::floor(l.ratio(2, f.pos[2])));
        for (int64_t i = ci - 1; i <= ci + 2; ++i)
            for (int64_t j = cj - 1; j <= cj + 2; ++j)
                for (int64_t k = ck - 1; k <= ck + 2; ++k) {
                    if (!l.inside(i, j, k) || g.at(i, j, k) == kVoid) continue;
                    const double dx = l.coord(0, i) - f.pos[0], dy = l.coord(1, j) - f.pos[1], dz = l.coord(2, k) - f.pos[2];
                    if (std::sqrt(dx * dx + dy * dy + dz * dz) < lim) return true;
                }
        return false;
    });
    std::stable_sort(free.begin(), free.end(), [](const FreeParticle& a, const FreeParticle& b) { return a.pos < b.pos; });
}

}  // namespace coast::gencase
