#include "bound_normals.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vec3.h"

namespace coast::gencase {

namespace {

using V = Double3;

// One planar convex polygon of the geometry, with the side it faces (right-hand rule of its vertex order).
struct Polygon {
    std::vector<V> v;
    V n{};        // unit normal, towards the side it faces
    V winding{};  // unit normal of the vertex order (n, or −n when inverted)
    V lo{}, hi{};
    int mk = -1;
};

std::vector<Polygon> polygonsOf(const ShapeCollector& g) {
    std::vector<Polygon> out;
    for (size_t i = 0; i < g.polygons.size(); ++i) {
        Polygon p;
        p.mk = g.mk[i];
        for (int k : g.polygons[i]) {
            V q = g.points[k];
            for (double& c : q) c = static_cast<float>(c);  // as stored in the VTK file
            p.v.push_back(q);
        }
        V n{0, 0, 0};  // Newell's normal: robust for quads
        for (size_t a = 0; a < p.v.size(); ++a) n = add(n, cross(p.v[a], p.v[(a + 1) % p.v.size()]));
        const double len = std::sqrt(dot(n, n));
        if (p.v.size() < 3 || len == 0) continue;  // degenerate: no side to face
        const bool inverted = i < g.inverted.size() && g.inverted[i];
        p.winding = scaled(n, 1 / len);
        p.n = scaled(p.winding, inverted ? -1 : 1);
        p.lo = p.hi = p.v[0];
        for (const V& q : p.v)
            for (int a = 0; a < 3; ++a) {
                p.lo[a] = std::min(p.lo[a], q[a]);
                p.hi[a] = std::max(p.hi[a], q[a]);
            }
        out.push_back(std::move(p));
    }
    return out;
}

// Nearest point of a convex polygon: the projection when it falls inside, else the nearest point of its edges.
// "Inside" holds up to a few float roundings of the vertices beyond an edge: a particle on the edge line of a
// face (a tank's end) then gets GenCase's normal straight across the face, with an exact zero along it.
V nearestOnPolygon(const V& p, const Polygon& poly) {
    const V proj = sub(p, scaled(poly.n, dot(sub(p, poly.v[0]), poly.n)));
    const double scale = std::max({1.0, std::fabs(p[0]), std::fabs(p[1]), std::fabs(p[2])});
    const double slack = 4 * std::numeric_limits<float>::epsilon() * scale;
    bool inside = true;
    for (size_t a = 0; a < poly.v.size() && inside; ++a) {
        const V& e0 = poly.v[a];
        const V& e1 = poly.v[(a + 1) % poly.v.size()];
        const V edge = sub(e1, e0);
        inside = dot(cross(edge, sub(proj, e0)), poly.winding) >= -slack * std::sqrt(dot(edge, edge));
    }
    if (inside) return proj;
    V best{};
    double bestD = std::numeric_limits<double>::infinity();
    for (size_t a = 0; a < poly.v.size(); ++a) {
        const V q = nearestOnSegment(p, poly.v[a], poly.v[(a + 1) % poly.v.size()]);
        const V d = sub(q, p);
        if (double dd = dot(d, d); dd < bestD) {
            bestD = dd;
            best = q;
        }
    }
    return best;
}

}  // namespace

std::vector<float> computeBoundNormals(const ShapeCollector& geometry, const ParticleSet& particles,
                                       double maxDistance, BoundNormalsStats* stats) {
    const std::vector<Polygon> polys = polygonsOf(geometry);
    uint64_t nbound = 0;
    for (const auto& b : particles.blocks.blocks())
        if (b.type != ParticleType::Fluid) nbound = std::max<uint64_t>(nbound, uint64_t(b.begin) + b.count);
    std::vector<float> out(3 * nbound, 0.0f);
    BoundNormalsStats st;
    st.evaluated = nbound;
    // Distances this close count as equal: they differ by float rounding of the vertices only (not pinned finer).
    const double tieTolerance = maxDistance * 1e-4;
    for (const auto& b : particles.blocks.blocks()) {
        if (b.type == ParticleType::Fluid) continue;
        std::vector<const Polygon*> own;
        for (const Polygon& p : polys)
            if (p.mk == static_cast<int>(b.mk)) own.push_back(&p);
        if (own.empty()) continue;
        uint64_t pairs = 0, nonZero = 0;
#pragma omp parallel for schedule(dynamic, 1024) reduction(+ : pairs, nonZero)
        for (int64_t i = b.begin; i < int64_t(b.begin) + b.count; ++i) {
            const V p{particles.posd[3 * i], particles.posd[3 * i + 1], particles.posd[3 * i + 2]};
            double bestD = std::numeric_limits<double>::infinity();
            V best{};
            for (const Polygon* poly : own) {
                bool near = true;
                for (int a = 0; a < 3 && near; ++a)
                    near = p[a] >= poly->lo[a] - maxDistance && p[a] <= poly->hi[a] + maxDistance;
                const double side = dot(sub(p, poly->v[0]), poly->n);
                if (!near || side >= 0 || -side > maxDistance) continue;  // in front (fluid side) or too far behind
                const V d = sub(nearestOnPolygon(p, *poly), p);
                const double dist = std::sqrt(dot(d, d));
                ++pairs;
                if (dist < bestD - tieTolerance) {
                    bestD = dist;
                    best = d;
                } else if (dist <= bestD + tieTolerance) {
                    // Equally near polygons (a particle on a corner's bisector): towards the corner, each
                    // component the larger of the two (mdbc_04's obstacle edges).
                    for (int a = 0; a < 3; ++a)
                        if (std::fabs(d[a]) > std::fabs(best[a])) best[a] = d[a];
                    bestD = std::min(bestD, dist);
                }
            }
            if (bestD == std::numeric_limits<double>::infinity()) continue;
            for (int a = 0; a < 3; ++a) out[3 * i + a] = static_cast<float>(best[a]);
            ++nonZero;
        }
        st.pairs += pairs;
        st.nonZero += nonZero;
    }
    if (stats) *stats = st;
    return out;
}

}  // namespace coast::gencase
