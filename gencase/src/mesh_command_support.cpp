#include "mesh_command_support.h"

#include <algorithm>

#include "draw_mesh.h"

namespace coast::gencase {

using tinyxml2::XMLElement;

std::vector<Double3> readPoints(const XMLElement* e, DefReader& r) {
    std::vector<Double3> p;
    for (const XMLElement* c = e->FirstChildElement("point"); c; c = c->NextSiblingElement("point")) p.push_back(r.xyz(c));
    return p;
}

void requireMeshSupport(const XMLElement* e, DefReader& r) {
    if (!meshSupportBuilt()) r.fail(e, "this gencase was built without CGAL, needed for mesh shapes");
}

std::pair<bool, bool> meshModeParts(DrawMode m) {
    switch (m) {
        case DrawMode::Full: return {true, true};
        case DrawMode::Solid: return {false, true};
        default: return {true, false};
    }
}

void recordMeshShape(const TriangleMesh& m, DrawState& s) {
    if (!s.recordsShapes()) return;
    const int base = static_cast<int>(s.shapes.points.size());
    s.shapes.points.insert(s.shapes.points.end(), m.vertices.begin(), m.vertices.end());
    for (const auto& t : m.triangles) {
        s.shapes.polygons.push_back({base + t[0], base + t[1], base + t[2]});
        s.shapes.mk.push_back(s.currentMk());
        s.shapes.objId.push_back(s.shapes.shapes);
    }
    s.shapes.shapes++;
    const unsigned mk = static_cast<unsigned>(s.currentMk());
    if (std::find(s.shapeMks.begin(), s.shapeMks.end(), mk) == s.shapeMks.end()) {
        s.shapeMks.push_back(mk);
        s.shapeMkbounds.push_back(mkTypeOf(*s.label));
    }
}

}  // namespace coast::gencase
