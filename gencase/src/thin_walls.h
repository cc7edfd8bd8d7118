#pragma once
#include <cstdint>

#include "lattice.h"
#include "point_grid.h"

namespace coast::gencase {

// Fluid lattice points that see fluid on the other side of a wall through it: along an axis (x and z only in
// 2-D), the boundary points next to them end in fluid nearer than the kernel support 2h. Such a wall, thinner
// than the support, lets the two sides interact (and DBC lets fluid through it); a wall with void behind it,
// as a tank's single layer, is not one. `thinnest` is the fewest boundary points found across such a wall, `at`
// the first such fluid point (x, then y, then z) and `wall` the label of the wall's first point there.
struct ThinWalls {
    uint64_t fluidPoints = 0;
    int thinnest = 0;
    Double3 at{};
    PointLabel wall = 0;
};
ThinWalls findThinWalls(const PointGrid& g, double supportInDp);

}  // namespace coast::gencase
