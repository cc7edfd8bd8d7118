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

}  // namespace coast::gencase
