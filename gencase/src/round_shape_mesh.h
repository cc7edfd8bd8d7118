#pragma once
#include "draw_cylinder.h"
#include "triangle_mesh.h"

namespace coast::gencase {

// Outward triangle meshes of spheres and cylinders, only for <shapeout> files (GenCase's own
// tessellation of them is not known; the particles never come from these).

constexpr int kSphereRings = 12;      // latitude bands pole to pole
constexpr int kRoundSegments = 24;    // around a ring

// Two poles and kSphereRings − 1 rings of kRoundSegments points: 266 points, 528 triangles.
TriangleMesh sphereSurface(const Double3& centre, double radius);
// Rings of kRoundSegments points at both ends, joined by the tube, each cover a fan about its centre;
// faces the mask hides are left out (and a cover's centre with it). 50 points, 96 triangles in all.
TriangleMesh cylinderSurface(const Double3& p1, const Double3& p2, double radius, const CylinderMask& mask);

}  // namespace coast::gencase
