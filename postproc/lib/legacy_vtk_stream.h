#pragma once
#include <string>
#include <vector>

#include "coast/point_cloud.h"

namespace coast::post {

// The legacy binary VTK of coast::writeLegacyVtk (the same bytes, checked by the tests), written without
// building the file in memory: each array is byte-swapped to big-endian through a small reused buffer
// (1 MiB, stays in cache) and written in large blocks, so the cost is one pass over the data plus the
// kernel's copy. Atomic like every output. `scratch` is the swap buffer, kept by the caller between files.
void writeLegacyVtkStreamed(const std::string& path, const PointCloud& cloud, std::vector<char>& scratch);

}  // namespace coast::post
