#include "round_shape_mesh.h"

#include <cmath>
#include <numbers>

#include "vec3.h"

namespace coast::gencase {

TriangleMesh sphereSurface(const Double3& c, double radius) {
    TriangleMesh m;
    m.vertices.push_back({c[0], c[1], c[2] + radius});  // north pole: 0
    for (int k = 1; k < kSphereRings; ++k) {
        const double phi = std::numbers::pi * k / kSphereRings;
        for (int j = 0; j < kRoundSegments; ++j) {
            const double th = 2 * std::numbers::pi * j / kRoundSegments;
            m.vertices.push_back({c[0] + radius * std::sin(phi) * std::cos(th), c[1] + radius * std::sin(phi) * std::sin(th),
                                  c[2] + radius * std::cos(phi)});
        }
    }
    const int south = static_cast<int>(m.vertices.size());
    m.vertices.push_back({c[0], c[1], c[2] - radius});
    auto ring = [](int k, int j) { return 1 + (k - 1) * kRoundSegments + (j % kRoundSegments); };
    for (int j = 0; j < kRoundSegments; ++j) m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
    for (int k = 1; k + 1 < kSphereRings; ++k)
        for (int j = 0; j < kRoundSegments; ++j) {
            m.triangles.push_back({ring(k, j), ring(k + 1, j), ring(k + 1, j + 1)});
            m.triangles.push_back({ring(k, j), ring(k + 1, j + 1), ring(k, j + 1)});
        }
    for (int j = 0; j < kRoundSegments; ++j) m.triangles.push_back({south, ring(kSphereRings - 1, j + 1), ring(kSphereRings - 1, j)});
    return m;
}

TriangleMesh cylinderSurface(const Double3& p1, const Double3& p2, double radius, const CylinderMask& mask) {
    const Double3 axis = sub(p2, p1);
    const Double3 u = scaled(axis, 1 / norm(axis));
    // A direction across the axis: crossed with the coordinate axis it is least aligned with.
    int least = 0;
    for (int a = 1; a < 3; ++a)
        if (std::fabs(u[a]) < std::fabs(u[least])) least = a;
    Double3 ref{};
    ref[least] = 1;
    Double3 e1 = cross(u, ref);
    e1 = scaled(e1, 1 / norm(e1));
    const Double3 e2 = cross(u, e1);  // (e1, e2, u) right-handed: rings run counter-clockwise about u
    TriangleMesh m;
    for (const Double3& end : {p1, p2})
        for (int j = 0; j < kRoundSegments; ++j) {
            const double th = 2 * std::numbers::pi * j / kRoundSegments;
            m.vertices.push_back(add(end, add(scaled(e1, radius * std::cos(th)), scaled(e2, radius * std::sin(th)))));
        }
    auto a = [](int j) { return j % kRoundSegments; };                    // ring at p1
    auto b = [](int j) { return kRoundSegments + j % kRoundSegments; };   // ring at p2
    if (!mask.tube)
        for (int j = 0; j < kRoundSegments; ++j) {
            m.triangles.push_back({a(j), a(j + 1), b(j + 1)});
            m.triangles.push_back({a(j), b(j + 1), b(j)});
        }
    if (!mask.cover1) {
        const int c = static_cast<int>(m.vertices.size());
        m.vertices.push_back(p1);
        for (int j = 0; j < kRoundSegments; ++j) m.triangles.push_back({c, a(j + 1), a(j)});
    }
    if (!mask.cover2) {
        const int c = static_cast<int>(m.vertices.size());
        m.vertices.push_back(p2);
        for (int j = 0; j < kRoundSegments; ++j) m.triangles.push_back({c, b(j), b(j + 1)});
    }
    return m;
}

}  // namespace coast::gencase
