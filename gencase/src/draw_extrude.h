#pragma once
#include <vector>

#include <tinyxml2.h>

#include "def_reader.h"
#include "draw_state.h"
#include "point_grid.h"
#include "triangle_mesh.h"

namespace coast::gencase {

// The side walls of a polyline moved along `along`: one quad (two triangles) per segment, plus the
// segment from the last point back to the first when `closed`. No caps.
TriangleMesh extrudeMesh(const std::vector<Double3>& points, const Double3& along, bool closed);

// <drawextrude closed="true|false"><extrude x y z/><point/>…</drawextrude>: the walls above, always a
// surface: GenCase does not fill a closed extrusion (gencase-behaviour.md), so solid mode draws nothing.
void drawExtrude(const tinyxml2::XMLElement* e, DefReader& r, DrawState& s, PointGrid& g);

}  // namespace coast::gencase
