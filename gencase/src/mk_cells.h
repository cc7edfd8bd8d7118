#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "case_outputs.h"

namespace coast::gencase {

// GenCase's <case>_MkCells.vtk (-save:all): each particle owns the dp cube centred on it, and every face of a
// cube whose neighbour across it is empty or of another mk is drawn, as a quad inset dp/1000 into its own
// cube. Faces are merged into rectangles one plane (and side) at a time: maximal runs of one mk along the
// plane's first axis (y for x-faces, x otherwise), a run joined to the rectangle above it when the run of the
// previous row was the same. Planes in x, then y, then z, by position; rectangles by row, then run.
struct MkCellQuad {
    std::array<std::array<double, 3>, 4> corners;
    uint16_t mk = 0;
    uint8_t type = 0;  // 0 fixed, 1 moving, 2 floating, 3 fluid
};
std::vector<MkCellQuad> mkCellQuads(const GeneratedCase& c);

// Legacy binary POLYDATA as GenCase writes it (writeLegacyPolyData): POINTS float, POLYGONS, cell SCALARS Mk
// unsigned_short and a FIELD with Type unsigned_char. Atomic.
void writeMkCellsVtk(const std::string& path, const std::vector<MkCellQuad>& quads);

}  // namespace coast::gencase
