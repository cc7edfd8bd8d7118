#pragma once
#include <string>
#include <vector>

#include "coast/point_cloud.h"

namespace coast {

// Legacy binary VTK POLYDATA in the exact layout of DualSPHysics's tools (formats spec §5.5): big-endian,
// one vertex per point, the first field as SCALARS and the others in one FIELD block. Written atomically.
void writeLegacyVtk(const std::string& path, const PointCloud& cloud);
// The same, without building the file in memory: arrays are byte-swapped into `scratch` (8 MiB, kept by the
// caller between files) and written from there in whole blocks, with O_DIRECT where the file system allows.
void writeLegacyVtk(const std::string& path, const PointCloud& cloud, std::vector<char>& scratch);
// The same bytes, for tests and for callers that write elsewhere.
std::string legacyVtkBytes(const PointCloud& cloud);

}  // namespace coast
