#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace coast {

// The polygons of a legacy VTK POLYDATA file and its integer cell arrays: the shape files GenCase writes for
// <shapeout> (cell data Mk and ObjId), read by gencase (meshes) and boundaryvtk (bodies to move).
struct PolyData {
    std::vector<std::array<double, 3>> points;
    std::vector<std::vector<int>> polygons;
    std::vector<std::pair<std::string, std::vector<int32_t>>> cellInts;  // one value per polygon, in file order
    // The VTK type each cellInts array is written as: "int" (also for an array past the end of this list),
    // "unsigned_short" or "unsigned_char" (GenCase's _MkCells.vtk); values must fit it.
    std::vector<std::string> cellIntTypes;

    const std::vector<int32_t>* cellInt(const std::string& name) const {
        for (const auto& [n, v] : cellInts)
            if (n == name) return &v;
        return nullptr;
    }
};

// Reads ASCII or BINARY (big-endian) POLYDATA: POINTS (float or double), POLYGONS, and the int arrays of
// CELL_DATA (SCALARS or FIELD); LINES and VERTICES are skipped, POINT_DATA ends the read, TRIANGLE_STRIPS and
// anything else are refused. FormatError naming the file, the byte offset and what was expected.
PolyData readLegacyPolyData(const std::string& path);

// Writes POINTS (float), POLYGONS and the cell arrays (the first as SCALARS, the rest in one FIELD, each as its
// cellIntTypes type) big-endian, byte for byte as GenCase writes its shape and MkCells files. Atomic.
void writeLegacyPolyData(const std::string& path, const PolyData& d);

}  // namespace coast
