#pragma once
#include <cmath>

#include "lattice.h"

namespace coast::gencase {

// Small vector helpers for the shape builders (Double3 is a plain std::array).
inline Double3 sub(const Double3& a, const Double3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Double3 add(const Double3& a, const Double3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Double3 scaled(const Double3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Double3& a, const Double3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Double3 cross(const Double3& a, const Double3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Double3& a) { return std::sqrt(dot(a, a)); }
// The point of segment a–b nearest p.
inline Double3 nearestOnSegment(const Double3& p, const Double3& a, const Double3& b) {
    const Double3 ab = sub(b, a);
    const double l2 = dot(ab, ab);
    double t = l2 > 0 ? dot(sub(p, a), ab) / l2 : 0;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    return add(a, scaled(ab, t));
}

}  // namespace coast::gencase
