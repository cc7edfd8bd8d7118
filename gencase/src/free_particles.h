#pragma once
#include <array>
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
// Lattice points within the clearance of a free particle hold this while drawing, so that a later void fill
// stops at the free shape as at a lattice one; they are void again once drawing ends. (0x8000 is no mk's label.)
inline constexpr PointLabel kFreeBarrier = 0x8000;

using PlanePoint = std::array<double, 2>;  // x, z of a 2-D case

// A 2-D disc of radius R about (cx, cz) in the x-z plane at y: the centre and rings k = 1..nr of radius
// (R/nr)·k, nr = ceil(R/dp); ring k holds n = ceil(2πr/dp) particles, the first straight above the centre
// (+z), each next one the previous turned by 360/n degrees towards −x about the centre (an affine turn of the
// absolute point, as GenCase's last bits show). Lattice points already drawn nearer the centre than
// R + 0.75 dp are cleared: the disc replaces them.
void drawFreeDisc2D(double cx, double y, double cz, double radius, PointLabel label, PointGrid& g,
                    std::vector<FreeParticle>& out);

// A 2-D open polyline (x-z, at y) and its layers: layer k is layer k−1 moved by (vdp_k − vdp_{k−1})·dp along
// each side's left normal (−dz, dx), corners where the moved sides meet (layer 0 is the polyline moved by
// vdp_0·dp); side i of every layer holds n_i = ceil(L_i/dp) steps of the unmoved side's length L_i, the
// particles p + ((q − p)/n_i)·j, a corner once. Lattice points already drawn nearer a layer than 0.75 dp are
// cleared. (GenCase's bits: mdbc_06 of the corpus.)
std::vector<std::vector<PlanePoint>> polylineLayers(const std::vector<PlanePoint>& base, const std::vector<double>& vdp, double dp);
void drawFreePolyline2D(const std::vector<PlanePoint>& base, const std::vector<double>& vdp, double y, PointLabel label,
                        PointGrid& g, std::vector<FreeParticle>& out);

// After drawing: a free particle outside pointmin..pointmax is dropped (our rule: no corpus case has one), one closer than 0.75 dp to a boundary lattice point drawn later is dropped, fluid
// lattice points closer than 0.75 dp to a free particle that is kept are cleared (fluid gives way, as GenCase's
// mdbc_06 shows), the barrier is cleared, and the free particles are ordered by x, then y, then z. GenCase's order is by x too, but particles less than about 0.04 dp apart in
// x may come in the other order there (its rule is not known; gencase/README.md).
// Returns a label that has both free particles and lattice points (GenCase's order of the two in one block is not
// known: the caller refuses it), else kVoid.
PointLabel settleFreeParticles(PointGrid& g, std::vector<FreeParticle>& free);

}  // namespace coast::gencase
