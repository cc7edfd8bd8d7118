#include "free_particles.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "vec3.h"

namespace coast::gencase {

namespace {

// ceil with a relative slack, so that a ratio meant to be whole (R/dp = 20) is not pushed up by rounding.
int64_t ceilWhole(double v) {
    const double r = std::round(v);
    return std::fabs(v - r) <= 1e-9 * std::max(1.0, std::fabs(v)) ? static_cast<int64_t>(r) : static_cast<int64_t>(std::ceil(v));
}

// Calls f(i, j, k) for each lattice point closer than lim (< dp) to p: they lie in the 4×4×4 points around it.
template <class F> void forLatticePointsNear(const Lattice& l, const Double3& p, double lim, F&& f) {
    int64_t c[3];
    for (int a = 0; a < 3; ++a) c[a] = static_cast<int64_t>(std::floor(l.ratio(a, p[a])));
    for (int64_t i = c[0] - 1; i <= c[0] + 2; ++i)
        for (int64_t j = c[1] - 1; j <= c[1] + 2; ++j)
            for (int64_t k = c[2] - 1; k <= c[2] + 2; ++k) {
                if (!l.inside(i, j, k)) continue;
                const double dx = l.coord(0, i) - p[0], dy = l.coord(1, j) - p[1], dz = l.coord(2, k) - p[2];
                if (std::sqrt(dx * dx + dy * dy + dz * dz) < lim) f(i, j, k);
            }
}

// Marks the void lattice points within the clearance of the particles from `first` on (fills stop there).
void markBarrier(const std::vector<FreeParticle>& free, size_t first, PointGrid& g) {
    for (size_t f = first; f < free.size(); ++f)
        forLatticePointsNear(g.lattice(), free[f].pos, kFreeClearance * g.lattice().dp, [&](int64_t i, int64_t j, int64_t k) {
            if (g.at(i, j, k) == kVoid) g.set(i, j, k, kFreeBarrier);
        });
}

// Clears the drawn lattice points of the 2-D plane in the box lo..hi (x, z) that `covered` says the shape covers.
template <class Covered> void clearPlanePoints(PointGrid& g, const PlanePoint& lo, const PlanePoint& hi, Covered&& covered) {
    const Lattice& l = g.lattice();
    const int64_t i0 = std::max<int64_t>(0, static_cast<int64_t>(std::floor(l.ratio(0, lo[0]))) - 1);
    const int64_t i1 = std::min<int64_t>(l.n[0] - 1, static_cast<int64_t>(std::ceil(l.ratio(0, hi[0]))) + 1);
    const int64_t k0 = std::max<int64_t>(0, static_cast<int64_t>(std::floor(l.ratio(2, lo[1]))) - 1);
    const int64_t k1 = std::min<int64_t>(l.n[2] - 1, static_cast<int64_t>(std::ceil(l.ratio(2, hi[1]))) + 1);
    for (int64_t i = i0; i <= i1; ++i)
        for (int64_t k = k0; k <= k1; ++k)
            if (g.at(i, 0, k) != kVoid && covered(PlanePoint{l.coord(0, i), l.coord(2, k)})) g.set(i, 0, k, kVoid);
}

double segmentDistance(const PlanePoint& p, const PlanePoint& a, const PlanePoint& b) {
    const Double3 p3{p[0], 0, p[1]};
    return norm(sub(nearestOnSegment(p3, {a[0], 0, a[1]}, {b[0], 0, b[1]}), p3));
}

}  // namespace

std::vector<std::vector<PlanePoint>> polylineLayers(const std::vector<PlanePoint>& base, const std::vector<double>& vdp, double dp) {
    std::vector<std::array<PlanePoint, 2>> sides;
    for (size_t i = 0; i + 1 < base.size(); ++i) sides.push_back({base[i], base[i + 1]});
    std::vector<std::vector<PlanePoint>> out;
    double prev = 0;
    for (double v : vdp) {
        const double step = (v - prev) * dp;
        prev = v;
        for (auto& [a, b] : sides) {
            const double dx = b[0] - a[0], dz = b[1] - a[1], len = std::sqrt(dx * dx + dz * dz);
            const double nx = -dz / len, nz = dx / len;
            a = {a[0] + step * nx, a[1] + step * nz};
            b = {b[0] + step * nx, b[1] + step * nz};
        }
        std::vector<PlanePoint> verts{sides.front()[0]};
        for (size_t i = 0; i + 1 < sides.size(); ++i) {  // where side i meets side i+1, on side i
            const auto& [a, b] = sides[i];
            const auto& [q, e] = sides[i + 1];
            const double ux = b[0] - a[0], uz = b[1] - a[1], wx = e[0] - q[0], wz = e[1] - q[1];
            const double t = ((q[0] - a[0]) * wz - (q[1] - a[1]) * wx) / (ux * wz - uz * wx);
            verts.push_back({a[0] + ux * t, a[1] + uz * t});
        }
        verts.push_back(sides.back()[1]);
        out.push_back(std::move(verts));
    }
    return out;
}

void drawFreePolyline2D(const std::vector<PlanePoint>& base, const std::vector<double>& vdp, double y, PointLabel label,
                        PointGrid& g, std::vector<FreeParticle>& out) {
    const Lattice& l = g.lattice();
    const double dp = l.dp;
    const auto layers = polylineLayers(base, vdp, dp);
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (const auto& layer : layers)
        for (const auto& p : layer)
            for (int a = 0; a < 2; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
    const double clear = kFreeClearance * dp;
    clearPlanePoints(g, {lo[0] - clear, lo[1] - clear}, {hi[0] + clear, hi[1] + clear}, [&](const PlanePoint& q) {
        for (const auto& layer : layers)
            for (size_t s = 0; s + 1 < layer.size(); ++s)
                if (segmentDistance(q, layer[s], layer[s + 1]) < clear) return true;
        return false;
    });
    const size_t first = out.size();
    for (const auto& layer : layers)
        for (size_t s = 0; s + 1 < layer.size(); ++s) {
            const PlanePoint &a = layer[s], &b = layer[s + 1];
            const int64_t n = static_cast<int64_t>(
                std::ceil(std::hypot(base[s + 1][0] - base[s][0], base[s + 1][1] - base[s][1]) / dp));
            const double sx = (b[0] - a[0]) / static_cast<double>(n), sz = (b[1] - a[1]) / static_cast<double>(n);
            for (int64_t j = s == 0 ? 0 : 1; j <= n; ++j)
                out.push_back({{a[0] + sx * static_cast<double>(j), y, a[1] + sz * static_cast<double>(j)}, label});
        }
    markBarrier(out, first, g);
}

void drawFreeDisc2D(double cx, double y, double cz, double radius, PointLabel label, PointGrid& g,
                    std::vector<FreeParticle>& out) {
    const Lattice& l = g.lattice();
    const double dp = l.dp;
    // Clear the lattice points the disc covers, out to 0.75 dp beyond its radius.
    const double clear = radius + kFreeClearance * dp;
    clearPlanePoints(g, {cx - clear, cz - clear}, {cx + clear, cz + clear},
                     [&](const PlanePoint& q) {
                         const double dx = q[0] - cx, dz = q[1] - cz;
                         return std::sqrt(dx * dx + dz * dz) < clear;
                     });
    const size_t first = out.size();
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
    markBarrier(out, first, g);
}

PointLabel settleFreeParticles(PointGrid& g, std::vector<FreeParticle>& free) {
    if (free.empty()) return kVoid;  // nothing drawn free: no barrier either
    const Lattice& l = g.lattice();
    const double lim = kFreeClearance * l.dp;
    std::erase_if(free, [&](const FreeParticle& f) {  // outside pointmin..pointmax, as lattice shapes are clipped
        for (int a = 0; a < 3; ++a)
            if (f.pos[a] < l.pointMin[a] - 1e-9 * l.dp || f.pos[a] > l.pointMax[a] + 1e-9 * l.dp) return true;
        return false;
    });
    std::erase_if(free, [&](const FreeParticle& f) {
        bool near = false;
        forLatticePointsNear(l, f.pos, lim, [&](int64_t i, int64_t j, int64_t k) { near = near || isBound(g.at(i, j, k)); });
        return near;
    });
    // Fluid gives way to the free particles kept; the barrier goes.
    for (const auto& f : free)
        forLatticePointsNear(l, f.pos, lim, [&](int64_t i, int64_t j, int64_t k) {
            if (isFluid(g.at(i, j, k)) && g.at(i, j, k) != kFreeBarrier) g.set(i, j, k, kVoid);
        });
    std::vector<uint8_t> onLattice(65536, 0);
    for (auto& v : g.labels()) {
        if (v == kFreeBarrier) v = kVoid;
        onLattice[v] = 1;
    }
    std::stable_sort(free.begin(), free.end(), [](const FreeParticle& a, const FreeParticle& b) { return a.pos < b.pos; });
    for (const auto& f : free)
        if (onLattice[f.label]) return f.label;
    return kVoid;
}

}  // namespace coast::gencase
