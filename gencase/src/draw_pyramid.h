#pragma once
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "def_reader.h"
#include "draw_state.h"
#include "point_grid.h"
#include "triangle_mesh.h"

namespace coast::gencase {

// The closed, outward-oriented mesh of a pyramid: the base polygon as a fan, one triangle per base edge
// up to the apex. Empty text when the base is valid; otherwise what is wrong with it (for the error).
std::string pyramidProblem(const std::vector<Double3>& base, const Double3& apex);
TriangleMesh pyramidMesh(std::vector<Double3> base, const Double3& apex);

// <drawpyramid><point/>…<point/></drawpyramid>: three or more base vertices of a planar convex polygon,
// then the apex (the last point). Filled through the mesh path like drawprism (solid inside, face the
// surface, full both), whatever the base's winding.
void drawPyramid(const tinyxml2::XMLElement* e, DefReader& r, DrawState& s, PointGrid& g);

}  // namespace coast::gencase
