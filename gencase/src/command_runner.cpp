#include "command_runner.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <set>
#include <sstream>

#include "draw_box.h"
#include "draw_cylinder.h"
#include "draw_extrude.h"
#include "draw_line.h"
#include "draw_mesh.h"
#include "draw_pyramid.h"
#include "draw_sphere.h"
#include "fill_box.h"
#include "variable_commands.h"

namespace coast::gencase {

using tinyxml2::XMLElement;

namespace {

// GenCase's other command names (its XML guide's template): known, so -unsupported:warn may leave them out.
bool isGenCaseCommand(const std::string& n) {
    static const std::set<std::string> names = {
        "statesave", "stateload", "dpctessave", "dpctesload", "dpctesreset", "setdpctes", "mksave", "mkload",
        "setmknextfluid", "setmknextbound", "setmknextauto", "setnormalinvert", "setboxlimitmode", "setpattern",
        "setmkbackvoid", "setmkbackfluid", "setmkbackbound", "setmkbackclear", "setfrdrawmode", "resetdraw",
        "setactive", "drawpoint", "drawpoints", "setlinebegin", "drawlineto", "drawline", "drawlines",
        "drawtriangle", "drawquadri", "drawtrianglesstrip", "drawtrianglesfan", "drawfigure", "drawbeach",
        "drawellipsoid", "drawwave", "drawfilevtk", "drawfilecsv", "fillvoidpoint", "fillvoidbox", "redraw",
        "redrawnear", "debugout", "boundnormal_plane", "boundnormal_cylinder", "boundnormal_sphere",
        "boundnormal_parts", "computenormals"};
    return names.count(n) > 0;
}

}  // namespace

void CommandRunner::runMain() { runList(r_.requireChild(commands_, "mainlist"), 0); }

void CommandRunner::runList(const XMLElement* list, int depth) {
    if (depth > 32) r_.fail(list, "runlist calls nest too deeply (a list calling itself?)");
    for (const XMLElement* e = list->FirstChildElement(); e; e = e->NextSiblingElement()) {
        if (DefReader::disabled(e)) continue;
        run(e, depth);
    }
}

void CommandRunner::run(const XMLElement* e, int depth) {
    const std::string n = e->Name();
    if ((n == "fillbox" || n == "fillpoint" || n == "drawpoint" || n == "drawpoints") && !s_.drawPoints)
        r_.fail(e, "<" + n + "> under <setactive drawpoints=\"0\"> is not supported by gencase");
    static const std::set<std::string> freeDrawable = {"drawcylinder", "drawextrude"};
    if (s_.freeDraw && (n.rfind("draw", 0) == 0 || n.rfind("fill", 0) == 0) && !freeDrawable.count(n))
        r_.fail(e, "<" + n + "> under <setfrdrawmode auto=\"true\">: free drawing is supported by gencase for drawcylinder "
                   "(a 2-D disc) and drawextrude (a 2-D line) only");
    if (n == "setdrawmode") setDrawMode(e);
    else if (n == "setshapemode") setShapeMode(e);
    else if (n == "setmkfluid") setMk(e, true);
    else if (n == "setmkbound") setMk(e, false);
    else if (n == "setmkvoid") s_.label = kVoid;
    else if (n == "setboxlimitmode") {
        const std::string m = Variables::lower(r_.text(e, "mode"));
        if (m != "full" && m != "inner") r_.fail(e, "unknown box limit mode '" + m + "' (expected inner or full)");
        s_.boxLimitFull = m == "full";
    }
    else if (n == "setmknextbound" || n == "setmknextfluid") setMkNext(e, n == "setmknextfluid");
    else if (n == "drawpoint") drawPoint(e, r_.xyz(e));
    else if (n == "drawpoints") {
        for (const XMLElement* p = e->FirstChildElement(); p; p = p->NextSiblingElement()) {
            if (DefReader::disabled(p)) continue;
            if (std::string(p->Name()) != "point") r_.fail(p, "expected <point> in <drawpoints>");
            drawPoint(p, r_.xyz(p));
        }
    }
    else if (n == "setactive") setActive(e);
    else if (n == "setfrdrawmode") setFreeDrawMode(e);
    else if (n == "setnormalinvert") s_.normalInvert = r_.boolean(e, "invert", true);
    else if (n == "resetdraw") resetDraw(e);
    else if (n == "drawbox") drawShape(e, drawBox);
    else if (n == "drawsphere") drawShape(e, drawSphere);
    else if (n == "drawcylinder") drawShape(e, drawCylinder);
    else if (n == "drawprism") drawShape(e, drawPrism);
    else if (n == "drawbeach") drawShape(e, drawBeach);
    else if (n == "drawline") drawShape(e, drawLine);
    else if (n == "drawpyramid") drawShape(e, drawPyramid);
    else if (n == "drawextrude") drawShape(e, drawExtrude);
    else if (n == "drawtriangles") drawShape(e, drawTriangles);
    else if (n == "drawfilestl") drawShape(e, drawFileStl);
    else if (n == "drawfileply") drawShape(e, drawFilePly);
    else if (n == "drawfilevtk") drawShape(e, drawFileVtk);
    else if (n == "drawpolygon") drawShape(e, drawPolygon);
    else if (n == "fillbox") fillBox(e, r_, s_, g_);
    else if (n == "fillpoint") fillPoint(e, r_, s_, g_);
    else if (n == "redrawnear") redrawNear(e);
    else if (n == "fillvoidpoint") {  // fillpoint with modefill void, in GenCase's short form
        if (DefReader::child(e, "modefill")) r_.fail(e, "fillvoidpoint fills void points: it takes no <modefill>");
        fillPoint(e, r_, s_, g_);
    }
    else if (n == "shapeout") shapeOut(e);
    else if (n == "move") s_.matrix = s_.matrix.then(Transform::translation(r_.xyz(e, true)));
    else if (n == "scale") s_.matrix = s_.matrix.then(Transform::scaling(r_.xyz(e, true, 1)));
    else if (n == "rotate") {
        Double3 axis = r_.xyz(e, true);
        if (axis[0] == 0 && axis[1] == 0 && axis[2] == 0) r_.fail(e, "the rotation axis x, y, z is zero");
        s_.matrix = s_.matrix.then(Transform::rotationAbout(r_.number(e, "ang"), {0, 0, 0}, axis));
    } else if (n == "rotateline") {
        // <point1/><point2/>, or two <point/> as in GenCase's template.
        const XMLElement* e1 = DefReader::child(e, "point1");
        const XMLElement* e2 = DefReader::child(e, "point2");
        if (!e1 && !e2) {
            e1 = DefReader::child(e, "point");
            e2 = e1 ? e1->NextSiblingElement("point") : nullptr;
            if (!e2) r_.fail(e, "a rotation line needs <point1> and <point2> (or two <point>)");
        }
        Double3 p1 = r_.xyz(e1 ? e1 : r_.requireChild(e, "point1")), p2 = r_.xyz(e2 ? e2 : r_.requireChild(e, "point2"));
        if (p1 == p2) r_.fail(e, "point1 and point2 of the rotation line coincide");
        s_.matrix = s_.matrix.then(Transform::rotationAbout(r_.number(e, "ang"), p1, p2));
    } else if (n == "matrixreset") s_.matrix = Transform();
    else if (n == "matrixsave") s_.saved.push_back(s_.matrix);
    else if (n == "matrixload") {
        if (s_.saved.empty()) r_.fail(e, "matrixload without an earlier matrixsave");
        s_.matrix = s_.saved.back();
    } else if (n == "runlist") {
        std::string name = r_.text(e, "name");
        const long long times = e->Attribute("times") ? r_.integer(e, "times") : 1;
        if (times < 0) r_.fail(e, "attribute 'times' must not be negative");
        for (const XMLElement* l = commands_->FirstChildElement("list"); l; l = l->NextSiblingElement("list"))
            if (l->Attribute("name") && name == l->Attribute("name")) {
                for (long long i = 0; i < times; ++i) runList(l, depth + 1);
                return;
            }
        r_.fail(e, "no <list name=\"" + name + "\"> in <commands>");
    } else if (!runVariableCommand(e, r_)) {
        if (!isGenCaseCommand(n))
            r_.fail(e, "unknown element '" + n + "' in a command list (a typo? GenCase has no such command)");
        r_.warnUnsupported(e);
    }
}

// A draw command under the <setactive>/<setnormalinvert> settings: with drawpoints="0" the lattice is left as it was
// (only the outline is recorded); under inverted normals the new polygons are marked so (vertex order kept).
void CommandRunner::drawShape(const XMLElement* e, void (*draw)(const XMLElement*, DefReader&, DrawState&, PointGrid&)) {
    if (const XMLElement* l = DefReader::child(e, "layers"); l && std::string(e->Name()) != "drawbox" &&
                                                              std::string(e->Name()) != "drawextrude")
        r_.fail(l, std::string("<layers> of <") + e->Name() + "> is not supported by gencase (only drawbox's and drawextrude's)");
    const size_t firstDp = s_.shapesDp.polygons.size(), firstReal = s_.shapesReal.polygons.size();
    if (s_.drawPoints) {
        draw(e, r_, s_, g_);
    } else {
        BigVector<PointLabel> kept = g_.labels();
        const size_t freeKept = s_.freeParticles.size();
        g_.muted = true;
        draw(e, r_, s_, g_);
        g_.muted = false;
        g_.labels() = std::move(kept);
        s_.freeParticles.resize(freeKept);
    }
    if (!s_.normalInvert) return;
    for (auto [c, first] : {std::pair{&s_.shapesDp, firstDp}, std::pair{&s_.shapesReal, firstReal}}) {
        c->inverted.resize(c->polygons.size(), 0);
        std::fill(c->inverted.begin() + static_cast<std::ptrdiff_t>(first), c->inverted.end(), 1);
    }
}

// <setactive drawpoints="0|1" drawshapes="0|1"/>: each left out keeps its current value.
// <setfrdrawmode auto="true|false|#expression">: the shapes after it are drawn with free particles.
void CommandRunner::setFreeDrawMode(const XMLElement* e) {
    r_.onlyAttributes(e, {"auto"});
    const std::string v = r_.text(e, "auto");
    s_.freeDraw = !v.empty() && v[0] == '#' ? r_.number(e, "auto") != 0 : r_.boolean(e, "auto", false);
}

void CommandRunner::setActive(const XMLElement* e) {
    r_.onlyAttributes(e, {"drawpoints", "drawshapes"});
    s_.drawPoints = r_.boolean(e, "drawpoints", s_.drawPoints);
    s_.drawShapes = r_.boolean(e, "drawshapes", s_.drawShapes);
}

// <resetdraw/>: back to the draw settings a case starts with (mk and matrix are kept: no corpus case tells otherwise).
void CommandRunner::resetDraw(const XMLElement* e) {
    r_.onlyAttributes(e, {});
    DrawState fresh;
    s_.mode = fresh.mode;
    s_.drawPoints = fresh.drawPoints;
    s_.drawShapes = fresh.drawShapes;
    s_.normalInvert = fresh.normalInvert;
    s_.shapeBound = fresh.shapeBound;
    s_.shapeFluid = fresh.shapeFluid;
    s_.shapeVoid = fresh.shapeVoid;
    s_.shapeDp = fresh.shapeDp;
    s_.shapeReal = fresh.shapeReal;
}

void CommandRunner::setDrawMode(const XMLElement* e) {
    std::string m = Variables::lower(r_.text(e, "mode"));
    if (m == "full") s_.mode = DrawMode::Full;
    else if (m == "solid") s_.mode = DrawMode::Solid;
    else if (m == "face") s_.mode = DrawMode::Face;
    else if (m == "wire") s_.mode = DrawMode::Wire;
    else r_.fail(e, "unknown draw mode '" + m + "' (expected full, solid, face or wire)");
}

void CommandRunner::setShapeMode(const XMLElement* e) {
    // Text such as "actual | dp | bound": the files (dp, actual/real) and the kinds of shape (bound, fluid, void).
    std::stringstream ss(e->GetText() ? e->GetText() : "");
    std::string w;
    bool bound = false, fluid = false, voids = false, dp = false, real = false, none = false;
    while (std::getline(ss, w, '|')) {
        w.erase(0, w.find_first_not_of(" \t\r\n"));
        w.erase(w.find_last_not_of(" \t\r\n") + 1);
        w = Variables::lower(w);
        if (w == "dp") dp = true;
        else if (w == "real" || w == "actual") real = true;
        else if (w == "bound") bound = true;
        else if (w == "fluid") fluid = true;
        else if (w == "void") voids = true;
        else if (w == "all") bound = fluid = voids = true;
        else if (w == "null") none = true;
        else if (!w.empty())
            r_.fail(e, "unknown shape mode '" + w + "' (expected dp, actual, real, bound, fluid, void, all or null)");
    }
    if (none) bound = fluid = voids = false;
    else if (!bound && !fluid && !voids) bound = fluid = true;
    s_.shapeBound = bound;
    s_.shapeFluid = fluid;
    s_.shapeVoid = voids;
    s_.shapeDp = dp;
    s_.shapeReal = real || !dp;
}

// <setmknextbound next="true"/>: the mk of the following shapes is the next one (chrono_03's repeated gate blocks).
void CommandRunner::setMkNext(const XMLElement* e, bool fluid) {
    if (!r_.boolean(e, "next", true)) r_.fail(e, "next=\"false\" is not supported by gencase (its meaning is not known)");
    if (!s_.label || isVoid(*s_.label) || isFluid(*s_.label) != fluid)
        r_.fail(e, std::string("no ") + (fluid ? "setmkfluid" : "setmkbound") + " before it to take the next mk from");
    const uint32_t mk = mkTypeOf(*s_.label) + 1;
    const uint32_t count = fluid ? s_.fluidCount : s_.boundCount;
    if (mk >= count || mk > kMaxMkType)
        r_.fail(e, "the next mk " + std::to_string(mk) + " lies beyond <mkconfig " + (fluid ? "fluidcount" : "boundcount") +
                       "=\"" + std::to_string(count) + "\">");
    s_.label = fluid ? fluidLabel(mk) : boundLabel(mk);
}

// <drawpoint x y z/>: the lattice point nearest the (transformed) point, when it lies in the domain.
void CommandRunner::drawPoint(const XMLElement* e, const Double3& p) {
    if (!s_.label) return;
    const Lattice& l = g_.lattice();
    const Double3 q = s_.matrix.apply(p);
    int64_t k[3];
    for (int a = 0; a < 3; ++a) k[a] = l.faceIndex(a, q[a]);
    if (!l.inside(k[0], k[1], k[2])) {
        r_.warn(e, "the point lies outside the domain: it gives no particle");
        return;
    }
    g_.set(k[0], k[1], k[2], *s_.label);
}

// <redrawnear times="3" targettp="void" bordertp="bound"/>: the target points next to a border point take the
// current mk, `times` layers deep (mphase_liquidgas_03 thickens its walls so).
void CommandRunner::redrawNear(const XMLElement* e) {
    if (!s_.label) return;
    auto kind = [&](const char* attr) {
        const std::string k = Variables::lower(r_.text(e, attr));
        if (k != "void" && k != "bound" && k != "fluid")
            r_.fail(e, std::string("attribute '") + attr + "': expected void, bound or fluid, got '" + k + "'");
        return k;
    };
    const std::string target = kind("targettp"), border = kind("bordertp");
    auto is = [](PointLabel p, const std::string& k) { return k == "void" ? isVoid(p) : k == "bound" ? isBound(p) : isFluid(p); };
    const long long times = e->Attribute("times") ? r_.integer(e, "times") : 1;
    const Lattice& l = g_.lattice();
    for (long long t = 0; t < times; ++t) {
        std::vector<std::array<int64_t, 3>> hits;
        for (int64_t i = 0; i < l.n[0]; ++i)
            for (int64_t j = 0; j < l.n[1]; ++j)
                for (int64_t k = 0; k < l.n[2]; ++k) {
                    if (!is(g_.at(i, j, k), target)) continue;
                    bool near = false;
                    for (int di = -1; di <= 1 && !near; ++di)
                        for (int dj = -1; dj <= 1 && !near; ++dj)
                            for (int dk = -1; dk <= 1 && !near; ++dk) {
                                if ((di || dj || dk) == 0) continue;  // all 26 neighbours (the case's walls match so)
                                if (l.inside(i + di, j + dj, k + dk) && is(g_.at(i + di, j + dj, k + dk), border)) near = true;
                            }
                    if (near) hits.push_back({i, j, k});
                }
        for (const auto& h : hits) g_.set(h[0], h[1], h[2], *s_.label);
    }
}

void CommandRunner::setMk(const XMLElement* e, bool fluid) {
    long long mk = r_.integer(e, "mk");
    // mk = mkfluid + 1 and mkbound + fluidcount + 1: a value beyond the counts would share another's mk.
    const long long count = fluid ? s_.fluidCount : s_.boundCount;
    if (mk < 0 || mk >= count || mk > kMaxMkType)
        r_.fail(e, std::string(fluid ? "mkfluid" : "mkbound") + " " + std::to_string(mk) + " must lie in 0.." +
                       std::to_string(std::min<long long>(count, kMaxMkType + 1) - 1) + " (<mkconfig " +
                       (fluid ? "fluidcount" : "boundcount") + "=\"" + std::to_string(count) + "\">)");
    s_.label = fluid ? fluidLabel(static_cast<uint32_t>(mk)) : boundLabel(static_cast<uint32_t>(mk));
}

void CommandRunner::shapeOut(const XMLElement* e) {
    std::string file = r_.text(e, "file");
    if (s_.shapesDp.polygons.empty() && s_.shapesReal.polygons.empty()) {
        r_.warn(e, "no shape drawn since the last shapeout; no file written");
    } else {
        std::string base = std::filesystem::path(outPrefix_).filename().string() + "_" + file;
        if (!s_.shapesDp.polygons.empty())
            s_.shapeFiles.push_back({base + "_Dp.vtk", s_.shapeMks, s_.shapeMkbounds, s_.shapesDp});
        if (!s_.shapesReal.polygons.empty())
            s_.shapeFiles.push_back({base + "_Actual.vtk", s_.shapeMks, s_.shapeMkbounds, s_.shapesReal});
    }
    s_.shapesDp.clear();
    s_.shapesReal.clear();
    s_.shapeMks.clear();
    s_.shapeMkbounds.clear();
}

}  // namespace coast::gencase
