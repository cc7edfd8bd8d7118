#pragma once
#include <string>
#include <vector>

#include "coast/point_cloud.h"
#include "coast/staged_file_writer.h"

namespace coast {

// Legacy binary VTK POLYDATA in the exact layout of DualSPHysics's tools (formats spec §5.5): big-endian,
// one vertex per point, the first field as SCALARS and the others in one FIELD block. Written atomically, without
// building the file in memory: the arrays are byte-swapped into StagedFileWriter's buffers (in `scratch`, 8 MiB,
// where a caller keeps them between files) and written from there.
void writeLegacyVtk(const std::string& path, const PointCloud& cloud, PageCache cache = PageCache::Keep,
                    std::vector<char>* scratch = nullptr);
// The same bytes, for tests and for callers that write elsewhere.
std::string legacyVtkBytes(const PointCloud& cloud);

}  // namespace coast
