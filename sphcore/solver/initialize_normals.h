#pragma once
#include <cstdint>
#include <vector>

#include "../physics/vec3.h"
#include "coast/case_xml.h"

namespace coast::sph {

// <execution><special><initialize>: the solver-side definitions of mDBC normals. <boundnormal_plane mkbound=..>
// gives every particle of that boundary block the vector from itself to a plane (its <normal> direction times the
// distance), the plane through <point x y z>, or with <point auto="true"> dp/2 beyond the block's outermost
// particle along the normal (where GenCase puts a wall's surface); particles farther than <maxdisth v> times h
// (v = 0: no limit; default 2) keep no normal. <boundnormal_cylinder mkbound=..> gives each particle the radial
// vector to the cylinder of <radius v> about the line from <center1> to <center2>, with the same <maxdisth>;
// <inside v> must say on which side the particles are. Other children of <initialize> are refused with their line.
// Without mDBC the section changes nothing and is only checked. idp and pos are Case.bi4's (t = 0).
void applyInitializeNormals(const CaseXml& xml, const std::vector<uint32_t>& idp, const std::vector<double>& pos,
                            double dp, double h, bool mdbc, std::vector<Vec3f>& normalById);

}  // namespace coast::sph
