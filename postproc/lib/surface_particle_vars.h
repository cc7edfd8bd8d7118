#pragma once
#include <string>
#include <vector>

#include "case_blocks.h"
#include "part_snapshot.h"
#include "point_interpolator.h"

class vtkPolyData;

namespace coast::post {

// The per-particle variables of IsoSurface's -vars on a surface mesh's vertices, beyond the Vel, Rhop and Press
// freeSurfaceMesh interpolates: Idp, Type and Mk are labels, so a vertex takes those of its nearest particle
// (within the kernel support; none: Idp 4294967295, Type 255, Mk 65535); Mass and Vol (m/rho) are
// Shepard-interpolated as the other fields. vars holds IsoSurface's names (idp, type, mk, mass, vol; others are
// left alone).
void addSurfaceParticleVars(vtkPolyData* mesh, const std::vector<std::string>& vars, const PointInterpolator& interp,
                            const PartSnapshot& snap, const std::vector<float>& mass, const CaseBlocks& blocks);

}  // namespace coast::post
