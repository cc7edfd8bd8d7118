#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "case_blocks.h"
#include "part_snapshot.h"
#include "coast/point_cloud.h"

namespace coast::post {

// The per-particle variables partvtk can write, lower-case as typed in -vars, in output order.
const std::vector<std::string>& particleVarNames();        // idp vel rhop mass press vol type mk
const std::vector<std::string>& defaultParticleVars();     // idp vel rhop press type (PartVTK's default)

// Builds the points and the chosen fields (DualSPHysics's names and types) of the kept particles.
void buildParticleCloud(const PartSnapshot& s, const CaseBlocks& blocks, const std::vector<uint32_t>& keep,
                        const std::vector<std::string>& vars, PointCloud& out);
// The same cloud, but when every particle is kept, Idp, Vel and Rhop are not copied: the snapshot's arrays
// are exchanged with the cloud's (the cloud's old arrays, of an earlier part, become the snapshot's
// buffers for a later read). The snapshot's arrays are then no longer this part's.
void buildParticleCloudTaking(PartSnapshot& s, const CaseBlocks& blocks, const std::vector<uint32_t>& keep,
                              const std::vector<std::string>& vars, PointCloud& out);

}  // namespace coast::post
