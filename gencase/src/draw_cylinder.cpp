#include "draw_cylinder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "draw_sphere.h"
#include "mesh_command_support.h"
#include "round_shape_mesh.h"
#include "face_mask.h"
#include "shape_bounds.h"

namespace coast::gencase {

using tinyxml2::XMLElement;

CylinderMask parseCylinderMask(const std::string& text, const XMLElement* e, DefReader& r) {
    const std::vector<bool> hidden = parseFaceMask(text, 3, e, r);  // 1, 2 covers, 3 tube
    CylinderMask m;
    m.cover1 = hidden[0];
    m.cover2 = hidden[1];
    m.tube = hidden[2];
    return m;
}

namespace {

// General axis: decided point by point from the distance to the axis (not verified against GenCase).
void drawTurnedCylinder(const Double3& p1, const Double3& p2, double radius, const CylinderMask& mask, DrawMode mode,
                        PointGrid& g, PointLabel v) {
    const Lattice& l = g.lattice();
    Double3 u{p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]};
    double len = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (auto& c : u) c /= len;
    const bool solid = (mode == DrawMode::Solid || mode == DrawMode::Full) && !mask.any();
    const bool face = mode == DrawMode::Face || mode == DrawMode::Full;
    const double half = 0.6 * l.dp, shellR = std::floor(radius / l.dp + 0.5) * l.dp;
    IndexRange rg[3];
    for (int a = 0; a < 3; ++a)
        rg[a] = clip(IndexRange{l.faceIndex(a, std::min(p1[a], p2[a]) - radius) - 1,
                                l.faceIndex(a, std::max(p1[a], p2[a]) + radius) + 1},
                     l.n[a]);
    for (int64_t i = rg[0].lo; i <= rg[0].hi; ++i)
        for (int64_t j = rg[1].lo; j <= rg[1].hi; ++j)
            for (int64_t k = rg[2].lo; k <= rg[2].hi; ++k) {
                Double3 q{l.coord(0, i) - p1[0], l.coord(1, j) - p1[1], l.coord(2, k) - p1[2]};
                double t = q[0] * u[0] + q[1] * u[1] + q[2] * u[2];
                double d2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] - t * t;
                double d = std::sqrt(std::max(0.0, d2));
                bool hit = solid && t > 0 && t < len && d <= radius;
                if (face && !hit) {
                    bool inSpan = t > -half && t < len + half;
                    if (!mask.tube && inSpan && std::fabs(d - shellR) < half) hit = true;
                    if (!mask.cover1 && std::fabs(t) < l.dp / 2 && d < shellR + half) hit = true;
                    if (!mask.cover2 && std::fabs(t - len) < l.dp / 2 && d < shellR + half) hit = true;
                }
                if (hit) g.set(i, j, k, v);
            }
}

// <setfrdrawmode auto="true">: the disc of a 2-D case's cylinder across the plane, as free particles.
void drawFreeCylinder(const XMLElement* e, DefReader& r, DrawState& s, PointGrid& g, const Double3& a1, const Double3& a2,
                      double radius, const CylinderMask& mask, int axis) {
    const Lattice& l = g.lattice();
    if (!l.data2d || axis != 1)
        r.fail(e, "free drawing (setfrdrawmode) of a cylinder is supported by gencase only in a 2-D case with the axis along y");
    if ((s.mode != DrawMode::Full && s.mode != DrawMode::Solid) || mask.any())
        r.fail(e, "free drawing (setfrdrawmode) of a cylinder is supported by gencase only as a whole disc (draw mode full or "
                  "solid, no mask)");
    if (isFluid(*s.label))
        r.fail(e, "free drawing (setfrdrawmode) of fluid is not supported by gencase (only boundary mk)");
    recordMeshShape([&](bool) { return cylinderSurface(a1, a2, radius, mask); }, s);
    if (isVoid(*s.label)) return;
    drawFreeDisc2D(a1[0], l.pointMin[1], a1[2], radius, *s.label, g, s.freeParticles);
}

}  // namespace

void drawCylinder(const XMLElement* e, DefReader& r, DrawState& s, PointGrid& g) {
    double radius = r.number(e, "radius");
    if (!(radius > 0)) r.fail(e, "radius must be positive");
    const XMLElement* pe1 = r.requireChild(e, "point");
    const XMLElement* pe2 = pe1->NextSiblingElement("point");
    if (!pe2) r.fail(e, "drawcylinder needs two <point> elements (the ends of its axis)");
    Double3 p1 = r.xyz(pe1), p2 = r.xyz(pe2);
    CylinderMask mask;
    if (e->Attribute("mask")) mask = parseCylinderMask(e->Attribute("mask"), e, r);
    if (s.mode == DrawMode::Wire) r.fail(e, "DrawMode wire is not supported by DrawCylinder command.");
    if (!s.label) return;
    const Lattice& l = g.lattice();
    Double3 a1 = s.matrix.apply(p1), a2 = s.matrix.apply(p2);
    radius *= lengthScale(s.matrix);
    if (!insideDomain(l, {std::min(a1[0], a2[0]) - radius, std::min(a1[1], a2[1]) - radius, std::min(a1[2], a2[2]) - radius},
                    {std::max(a1[0], a2[0]) + radius, std::max(a1[1], a2[1]) + radius, std::max(a1[2], a2[2]) + radius}, r, e))
        return;
    if (s.drawPoints && !isVoid(*s.label) && 2 * radius < 3 * l.dp * (1 - 1e-9)) {  // 0.3 m at dp 0.1 is 3 dp
        char msg[256];
        std::snprintf(msg, sizeof msg, "a cylinder %g m across is under 3 dp (%.3g dp): too few particles across it to keep "
                      "fluid out and to resolve the flow round it (dp %g)", 2 * radius, 2 * radius / l.dp, l.dp);
        r.warn(e, msg);
    }
    int axis = -1, differing = 0;
    for (int a = 0; a < 3; ++a)
        if (a1[a] != a2[a]) { axis = a; ++differing; }
    if (s.freeDraw) {
        drawFreeCylinder(e, r, s, g, a1, a2, radius, mask, differing == 1 ? axis : -1);
        return;
    }
    if (differing != 1) {
        if (differing == 0) r.fail(e, "the two points of the cylinder coincide");
        r.warn(e, "cylinder axis not along x, y or z: points decided by distance to the axis (not verified against GenCase)");
        recordMeshShape(cylinderSurface(a1, a2, radius, mask), s);
        drawTurnedCylinder(a1, a2, radius, mask, s.mode, g, *s.label);
        return;
    }
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    const int64_t cu = l.faceIndex(u, a1[u]), cw = l.faceIndex(w, a1[w]);
    recordMeshShape([&](bool dp) {
        if (!dp) return cylinderSurface(a1, a2, radius, mask);
        Double3 s1 = a1, s2 = a2;  // dp mode shows the axis where the particles are: on its lattice line, ends snapped
        s1[u] = s2[u] = l.coord(u, cu);
        s1[w] = s2[w] = l.coord(w, cw);
        s1[axis] = l.coord(axis, l.faceIndex(axis, a1[axis]));
        s2[axis] = l.coord(axis, l.faceIndex(axis, a2[axis]));
        return cylinderSurface(s1, s2, radius, mask);
    }, s);
    const double rr = radius / l.dp, shellR = std::floor(rr + 0.5);
    const bool low1 = a1[axis] < a2[axis];
    const double lo = std::min(a1[axis], a2[axis]), hi = std::max(a1[axis], a2[axis]);
    const int64_t fLo = l.faceIndex(axis, lo), fHi = l.faceIndex(axis, hi);
    const IndexRange inner = interiorRange(l.ratio(axis, lo), l.ratio(axis, hi));
    const bool coverLoHidden = low1 ? mask.cover1 : mask.cover2, coverHiHidden = low1 ? mask.cover2 : mask.cover1;
    const bool solid = (s.mode == DrawMode::Solid || s.mode == DrawMode::Full) && !mask.any();
    const bool face = s.mode == DrawMode::Face || s.mode == DrawMode::Full;
    const int64_t span = static_cast<int64_t>(std::ceil(shellR + 1)) + 1;
    const IndexRange along = clip(IndexRange{std::min(fLo, inner.lo), std::max(fHi, inner.hi)}, l.n[axis]);
    for (int64_t du = -span; du <= span; ++du)
        for (int64_t dw = -span; dw <= span; ++dw) {
            const double d = std::sqrt(double(du * du + dw * dw));
            const bool inDisc = d <= rr, onRing = std::fabs(d - shellR) < 0.6, inCover = d < shellR + 0.6;
            for (int64_t t = along.lo; t <= along.hi; ++t) {
                bool hit = solid && inDisc && inner.contains(t);
                if (face && !hit) {
                    if (!mask.tube && onRing && t >= fLo && t <= fHi) hit = true;
                    if (!coverLoHidden && inCover && t == fLo) hit = true;
                    if (!coverHiHidden && inCover && t == fHi) hit = true;
                }
                if (!hit) continue;
                int64_t idx[3];
                idx[axis] = t;
                idx[u] = cu + du;
                idx[w] = cw + dw;
                g.set(idx[0], idx[1], idx[2], *s.label);
            }
        }
}

}  // namespace coast::gencase
