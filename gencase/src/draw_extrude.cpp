#include "draw_extrude.h"

#include <algorithm>

#include "draw_box.h"
#include "draw_mesh.h"
#include "free_particles.h"
#include "mesh_command_support.h"
#include "vec3.h"

namespace coast::gencase {

using tinyxml2::XMLElement;

TriangleMesh extrudeMesh(const std::vector<Double3>& points, const Double3& along, bool closed) {
    TriangleMesh m;
    const int n = static_cast<int>(points.size());
    m.vertices = points;  // 0..n−1 the polyline, n..2n−1 the moved copy
    for (const auto& p : points) m.vertices.push_back(add(p, along));
    const int segments = closed ? n : n - 1;
    for (int i = 0; i < segments; ++i) {
        const int j = (i + 1) % n;
        m.triangles.push_back({i, j, n + j});
        m.triangles.push_back({i, n + j, n + i});
    }
    return m;
}

namespace {

// <layers> or <setfrdrawmode auto="true">: a line of the x-z plane swept along y, its layers moved in that plane
// (free_particles.h); free particles when drawing free, else (under <setactive drawpoints="0">) their shapes only.
void drawLayeredExtrude(const XMLElement* e, DefReader& r, DrawState& s, PointGrid& g, const std::vector<Double3>& p,
                        const Double3& along, bool closed, const std::vector<double>& vdp, const XMLElement* layers) {
    const Lattice& l = g.lattice();
    const char* what = s.freeDraw ? "free drawing (setfrdrawmode) of a drawextrude" : "<layers> of a drawextrude";
    if (s.drawPoints && !s.freeDraw)
        r.fail(layers, "<layers> of <drawextrude> is supported by gencase only for shapes (setactive drawpoints=\"0\") "
                       "and under free drawing (setfrdrawmode)");
    if (closed) r.fail(e, std::string(what) + " is supported by gencase only open (closed=\"false\")");
    bool flat = along[0] == 0 && along[2] == 0;
    for (const auto& q : p) flat = flat && q[1] == p[0][1];
    if (!flat) r.fail(e, std::string(what) + " is supported by gencase only for a line of the x-z plane swept along y");
    if (s.freeDraw) {
        if (!l.data2d) r.fail(e, std::string(what) + " is supported by gencase only in a 2-D case");
        if (s.mode == DrawMode::Wire) r.fail(e, std::string(what) + ": draw mode wire is not supported");
        if (isFluid(*s.label)) r.fail(e, "free drawing (setfrdrawmode) of fluid is not supported by gencase (only boundary mk)");
        const double y0 = std::min(p[0][1], p[0][1] + along[1]), y1 = std::max(p[0][1], p[0][1] + along[1]);
        if (l.pointMin[1] < y0 || l.pointMin[1] > y1)
            r.fail(e, std::string(what) + ": the sweep (y " + std::to_string(y0) + " to " + std::to_string(y1) +
                          ") does not cross the 2-D plane");
    }
    std::vector<PlanePoint> base;
    for (const auto& q : p) base.push_back({q[0], q[2]});
    for (const auto& layer : polylineLayers(base, vdp, l.dp)) {
        std::vector<Double3> pts;
        for (const auto& q : layer) pts.push_back({q[0], p[0][1], q[1]});
        recordMeshShape(extrudeMesh(pts, along, false), s);
    }
    if (s.freeDraw && !isVoid(*s.label)) drawFreePolyline2D(base, vdp, l.pointMin[1], *s.label, g, s.freeParticles);
}

}  // namespace

void drawExtrude(const XMLElement* e, DefReader& r, DrawState& s, PointGrid& g) {
    requireMeshSupport(e, r);
    const bool closed = r.boolean(e, "closed", false);
    const Double3 along = r.xyz(r.requireChild(e, "extrude"));
    if (along[0] == 0 && along[1] == 0 && along[2] == 0) r.fail(e, "the extrude vector x, y, z is zero");
    auto p = readPoints(e, r);
    const size_t least = closed ? 3 : 2;
    if (p.size() < least)
        r.fail(e, std::string("drawextrude needs at least ") + (closed ? "three points (closed)" : "two points") +
                      "; got " + std::to_string(p.size()));
    const int segments = static_cast<int>(closed ? p.size() : p.size() - 1);
    for (int i = 0; i < segments; ++i) {
        const Double3& a = p[i];
        const Double3& b = p[(i + 1) % p.size()];
        // A side along the extrude vector (or of zero length) would be a wall without area.
        if (!(norm(cross(sub(b, a), along)) > 1e-12 * norm(sub(b, a)) * norm(along)))
            r.fail(e, "drawextrude: the side from point " + std::to_string(i + 1) + " to point " +
                          std::to_string((i + 1) % p.size() + 1) + " is empty or parallel to the extrude vector");
    }
    const XMLElement* layersElement = DefReader::child(e, "layers");
    std::vector<double> vdp{0};
    if (layersElement) vdp = layerOffsets(layersElement, r);
    if (!s.label) return;
    for (auto& q : p) q = s.matrix.apply(q);
    const Double3 alongNow = s.matrix.applyLinear(along);  // a vector: no translation
    if (layersElement || s.freeDraw) {
        drawLayeredExtrude(e, r, s, g, p, alongNow, closed, vdp, layersElement);
        return;
    }
    if (s.mode == DrawMode::Solid)
        r.warn(e, "drawextrude is a surface (GenCase does not fill it): solid mode draws nothing; use face or full");
    TriangleMesh m = extrudeMesh(p, alongNow, closed);
    recordMeshShape(m, s);
    if (!meshInDomain(m, g.lattice(), r, e)) return;
    if (s.mode == DrawMode::Solid) return;
    rasterizeMesh(m, true, false, g, *s.label);
}

}  // namespace coast::gencase
