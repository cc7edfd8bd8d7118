#include "gauges.h"

#include <tinyxml2.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "backend.h"
#include "coast/atomic_file.h"
#include "coast/error.h"

namespace coast::sph {

namespace {

using tinyxml2::XMLElement;

struct GaugeReader {
    const CaseXml& xml;
    [[noreturn]] void fail(const XMLElement* e, const std::string& what) const {
        throw FormatError(xml.path(), std::string("<") + e->Name() + ">", what, -1, e->GetLineNum());
    }
    double num(const XMLElement* e, const char* a) const {
        const char* v = e->Attribute(a);
        if (!v) fail(e, std::string("attribute '") + a + "' is missing");
        char* end = nullptr;
        const double d = std::strtod(v, &end);
        if (end == v || *end) fail(e, std::string("attribute '") + a + "' = '" + v + "' is not a number");
        return d;
    }
    bool flag(const XMLElement* e, const char* a) const {
        const char* v = e->Attribute(a);
        if (!v) fail(e, std::string("attribute '") + a + "' is missing");
        std::string s = v;
        if (s == "true" || s == "1") return true;
        if (s == "false" || s == "0") return false;
        fail(e, std::string("attribute '") + a + "' = '" + v + "': expected true or false");
    }
    Vec3d point(const XMLElement* e) const { return {num(e, "x"), num(e, "y"), num(e, "z")}; }
};

// The options every gauge and <default> share; returns false for a child that is not one of them.
bool commonOption(const GaugeReader& rd, const XMLElement* c, GaugeSet::Gauge& g) {
    const std::string n = c->Name();
    if (n == "computedt") g.computeDt = rd.num(c, "value");
    else if (n == "computetime") g.computeStart = rd.num(c, "start"), g.computeEnd = rd.num(c, "end");
    else if (n == "output") g.output = rd.flag(c, "value");
    else if (n == "outputdt") g.outputDt = rd.num(c, "value");
    else if (n == "outputtime") g.outputStart = rd.num(c, "start"), g.outputEnd = rd.num(c, "end");
    else if (n == "savevtkpart") {
        if (rd.flag(c, "value")) rd.fail(c, "gauge VTK files (savevtkpart true) are not written by sphcore yet");
    } else return false;
    return true;
}

std::string fmtRow(double t, std::initializer_list<double> v) {
    std::string s;
    char b[64];
    std::snprintf(b, sizeof b, "%f", t);
    s = b;
    for (double x : v) {
        std::snprintf(b, sizeof b, ";%g", x);
        s += b;
    }
    return s;
}

}  // namespace

GaugeSet::GaugeSet(const CaseXml& xml, bool twoD, double dp, double massFluid) : twoD_(twoD) {
    XMLElement* sp = xml.execution()->FirstChildElement("special");
    if (!sp) return;
    XMLElement* gs = sp->FirstChildElement("gauges");
    if (!gs) return;
    GaugeReader rd{xml};
    if (gs->Attribute("active") && !rd.flag(gs, "active")) return;
    Gauge def;
    std::set<std::string> names;
    for (XMLElement* e = gs->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string n = e->Name();
        if (n.empty() || n[0] == '_') continue;
        if (n == "default") {
            for (XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
                if (c->Name()[0] != '_' && !commonOption(rd, c, def)) rd.fail(c, "unknown element in <default>");
            continue;
        }
        if (n == "force" || n == "mesh")
            rd.fail(e, "<" + n + "> gauges are not computed by sphcore yet (velocity, swl and maxz are)");
        if (n != "velocity" && n != "swl" && n != "maxz")
            rd.fail(e, "unknown gauge (known: velocity, swl, maxz; force, mesh not yet)");
        if (e->Attribute("active") && !rd.flag(e, "active")) continue;
        Gauge g = def;
        g.kind = n == "velocity" ? Gauge::Kind::Velocity : n == "swl" ? Gauge::Kind::Swl : Gauge::Kind::MaxZ;
        const char* nm = e->Attribute("name");
        if (!nm || !*nm) rd.fail(e, "a gauge needs a name");
        g.name = nm;
        if (!names.insert(g.name).second) rd.fail(e, "gauge name '" + g.name + "' is used twice");
        bool havePoint = false, have0 = false, have2 = false, haveHeight = false;
        g.distLimit = dp;  // DualSPHysics's default: coefdp 1
        double coefLimit = twoD ? 0.4 : 0.5, pointDp = -1;
        for (XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
            const std::string cn = c->Name();
            if (cn.empty() || cn[0] == '_' || commonOption(rd, c, g)) continue;
            if (g.kind == Gauge::Kind::Velocity && cn == "point") g.point = rd.point(c), havePoint = true;
            else if (g.kind != Gauge::Kind::Velocity && cn == "point0") g.p0 = rd.point(c), have0 = true;
            else if (g.kind == Gauge::Kind::MaxZ && cn == "height") g.height = rd.num(c, "value"), haveHeight = true;
            else if (g.kind == Gauge::Kind::MaxZ && cn == "distlimit")
                g.distLimit = c->Attribute("coefdp") ? rd.num(c, "coefdp") * dp : rd.num(c, "value");
            else if (g.kind == Gauge::Kind::Swl && cn == "point2") g.p2 = rd.point(c), have2 = true;
            else if (g.kind == Gauge::Kind::Swl && cn == "masslimit")
                coefLimit = c->Attribute("coef") ? rd.num(c, "coef") : rd.num(c, "value") / massFluid;
            else if (g.kind == Gauge::Kind::Swl && cn == "pointdp")
                pointDp = c->Attribute("coefdp") ? rd.num(c, "coefdp") * dp : rd.num(c, "value");
            else rd.fail(c, "unknown element in <" + n + ">");
        }
        if (g.kind == Gauge::Kind::Velocity && !havePoint) rd.fail(e, "missing <point x y z>");
        if (g.kind == Gauge::Kind::MaxZ) {
            if (!have0 || !haveHeight) rd.fail(e, "missing <point0 x y z> or <height value>");
            if (!(g.height > 0) || !(g.distLimit > 0)) rd.fail(e, "height and distlimit must be positive");
        }
        if (g.kind == Gauge::Kind::Swl) {
            if (!have0 || !have2) rd.fail(e, "missing <point0> or <point2>");
            if (g.p0.x != g.p2.x || g.p0.y != g.p2.y || !(g.p2.z > g.p0.z))
                rd.fail(e, "only vertical lines, point2 above point0, are computed by sphcore's swl gauge");
            g.dz = pointDp > 0 ? pointDp : dp / 2;  // DualSPHysics's default step is not published: dp/2
            g.limit = coefLimit;
        }
        if (g.computeDt < -0.5) g.computeDt = -1;  // resolved from TimeOut
        gauges_.push_back(g);
    }
}

void GaugeSet::resolveTimes(double timeOut) {
    for (auto& g : gauges_) {
        if (g.computeDt < 0) g.computeDt = timeOut;
        if (g.outputDt < 0) g.outputDt = timeOut;
        if (g.computeEnd < 0) g.computeEnd = 1e300;  // the whole run, its last step (which may pass TimeMax) too
        if (g.outputEnd < 0) g.outputEnd = 1e300;
        g.nextCompute = g.computeStart;
        g.nextOutput = g.outputStart;
        g.rows.clear();
    }
}

void GaugeSet::update(double t, Backend& backend) {
    const double eps = 1e-9;
    for (auto& g : gauges_) {
        const bool compute = t >= g.nextCompute - eps && t <= g.computeEnd + eps;
        if (compute) {
            if (g.kind == Gauge::Kind::Velocity) {
                points_.assign(1, g.point);
                backend.pointVelocitySums(points_, vels_);
                g.value = vels_[0];
            } else if (g.kind == Gauge::Kind::MaxZ) {
                MaxZColumn col;
                col.x = g.p0.x, col.y = g.p0.y, col.zmin = g.p0.z, col.zmax = g.p0.z + g.height, col.r = g.distLimit;
                col.twoD = twoD_;
                g.value = Vec3d{g.p0.x, g.p0.y, backend.fluidMaxZ(col)};
            } else {
                SurfaceColumn col;
                col.x = g.p0.x, col.y = g.p0.y, col.zmin = g.p0.z, col.dz = g.dz;
                col.n = int(std::floor((g.p2.z - g.p0.z) / g.dz + 1e-9)) + 1;
                backend.columnKernelSums(col, sums_);
                bool found = false;
                g.value = Vec3d{g.p0.x, g.p0.y, firstDropInColumn(sums_.data(), col, g.limit, found)};
            }
            g.computed = true;
            if (g.computeDt > 0)
                while (g.nextCompute <= t + eps) g.nextCompute += g.computeDt;
        }
        if (g.output && g.computed && t >= g.nextOutput - eps && t <= g.outputEnd + eps) {
            if (g.kind == Gauge::Kind::Velocity)
                g.rows.push_back(fmtRow(t, {g.value.x, g.value.y, g.value.z, g.point.x, g.point.y, g.point.z}));
            else if (g.kind == Gauge::Kind::MaxZ)
                g.rows.push_back(fmtRow(t, {g.value.z, g.p0.x, g.p0.y, g.p0.z}));
            else
                g.rows.push_back(fmtRow(t, {g.value.x, g.value.y, g.value.z, g.p0.x, g.p0.y, g.p0.z, g.p2.x, g.p2.y, g.p2.z}));
            if (g.outputDt > 0)
                while (g.nextOutput <= t + eps) g.nextOutput += g.outputDt;
        }
    }
}

std::vector<std::string> GaugeSet::save(const std::string& outDir) const {
    std::vector<std::string> files;
    for (const auto& g : gauges_) {
        if (!g.output) continue;
        const bool vel = g.kind == Gauge::Kind::Velocity, maxz = g.kind == Gauge::Kind::MaxZ;
        std::string text = vel    ? "time [s];velx [m/s];vely [m/s];velz [m/s];posx [m];posy [m];posz [m]\n"
                           : maxz ? "time [s];zmax [m];posx [m];posy [m];posz [m]\n"
                                  : "time [s];swlx [m];swly [m];swlz [m];pos0x [m];pos0y [m];pos0z [m];pos2x [m];pos2y [m];"
                                    "pos2z [m]\n";
        for (const auto& r : g.rows) text += r + "\n";
        files.push_back(outDir + "/" + (vel ? "GaugesVel_" : maxz ? "GaugesMaxZ_" : "GaugesSWL_") + g.name + ".csv");
        writeFileAtomic(files.back(), text);
    }
    return files;
}

std::vector<std::string> GaugeSet::describe() const {
    std::vector<std::string> d;
    for (const auto& g : gauges_) {
        char b[300];
        if (g.kind == Gauge::Kind::Velocity)
            std::snprintf(b, sizeof b, "velocity gauge %s at (%g, %g, %g), every %g s%s", g.name.c_str(), g.point.x,
                          g.point.y, g.point.z, g.computeDt, g.output ? "" : " (output false: no file)");
        else if (g.kind == Gauge::Kind::MaxZ)
            std::snprintf(b, sizeof b, "maxz gauge %s above (%g, %g, %g) up %g, within %g, every %g s%s", g.name.c_str(),
                          g.p0.x, g.p0.y, g.p0.z, g.height, g.distLimit, g.computeDt,
                          g.output ? "" : " (output false: no file)");
        else
            std::snprintf(b, sizeof b, "swl gauge %s at (%g, %g) from z %g to %g step %g, kernel sum %g, every %g s%s",
                          g.name.c_str(), g.p0.x, g.p0.y, g.p0.z, g.p2.z, g.dz, g.limit, g.computeDt,
                          g.output ? "" : " (output false: no file)");
        d.push_back(b);
    }
    return d;
}

}  // namespace coast::sph
