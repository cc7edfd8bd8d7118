#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "lattice.h"
#include "point_grid.h"
#include "point_label.h"

namespace coast::gencase {

// A particle off the lattice, drawn under <setfrdrawmode auto="true">.
struct FreeParticle {
    Double3 pos{};
    PointLabel label = kVoid;
};

// Rules measured on the real GenCase (mdbc_05 and flexstruc_02 of the corpus); see gencase/README.md.
inline constexpr double kFreeClearance = 0.75;  // in dp: a free particle and a lattice point are never closer

// A 2-D disc of radius R about (cx, cz) in the x-z plane at y: the centre and rings k = 1..nr of radius
// (R/nr)·k, nr = ceil(R/dp); ring k holds n = ceil(2πr/dp) particles, the first straight above the centre
// (+z), each next one the previous turned by 360/n degrees towards −x about the centre (an affine turn of the
// absolute point, as GenCase's last bits show). Lattice points already drawn nearer the centre than
// R + 0.75 dp are cleared: the disc replaces them.
void drawFreeDisc2D(double cx, double y, double cz, double radius, PointLabel label, PointGrid& g,
                    std::vector<FreeParticle>& out);

// After drawing: a free particle closer than 0.75 dp to a lattice point drawn later is dropped, and the rest
// are ordered by x, then y, then z. GenCase's order is by x too, but particles less than about 0.04 dp apart in
// x may come in the other order there (its rule is not known; gencase/README.md).
void settleFreeParticles(const PointGrid& g, std::vector<FreeParticle>& free);

}  // namespace coast::gencase
