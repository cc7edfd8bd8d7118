#include "damping_zones.h"

#include <cmath>
#include <cstdio>

#include "case_xml_reader.h"

namespace coast::sph {

using tinyxml2::XMLElement;

namespace {

DampingZone readZone(const CaseXmlReader& rd, const XMLElement* e) {
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string n = c->Name();
        if (n.empty() || n[0] == '_' || n == "limitmin" || n == "limitmax" || n == "overlimit" || n == "redumax" ||
            n == "factorxyz")
            continue;
        rd.fail(c, "is not an option of <dampingzone> that sphcore models (it reads limitmin, limitmax, overlimit, "
                   "redumax and factorxyz)");
    }
    DampingZone z;
    const Vec3d a = rd.vec(e, "limitmin", {0, 0, 0}, true), b = rd.vec(e, "limitmax", {0, 0, 0}, true);
    const Vec3d d = b - a;
    z.length = std::sqrt(norm2(d));
    if (!(z.length > 0)) rd.fail(e, "limitmin and limitmax are the same point: the zone has no direction");
    z.origin = a;
    z.direction = Vec3d{d.x / z.length, d.y / z.length, d.z / z.length};
    z.overLimit = rd.childValue(e, "overlimit", 0);
    z.reduMax = rd.childValue(e, "redumax", 10);
    if (z.overLimit < 0) rd.fail(e->FirstChildElement("overlimit"), "overlimit must not be negative");
    if (z.reduMax < 0) rd.fail(e->FirstChildElement("redumax"), "redumax must not be negative");
    if (const XMLElement* f = e->FirstChildElement("factorxyz")) {
        // An attribute left out of factorxyz keeps its default of 1, as in DualSPHysics.
        z.factor = {rd.num(f, "x", 1), rd.num(f, "y", 1), rd.num(f, "z", 1)};
        if (z.factor.x < 0 || z.factor.y < 0 || z.factor.z < 0) rd.fail(f, "factors must not be negative");
    }
    return z;
}

}  // namespace

std::vector<DampingZone> readDampingZones(const CaseXml& xml) {
    std::vector<DampingZone> zones;
    const XMLElement* sp = xml.execution()->FirstChildElement("special");
    const XMLElement* dm = sp ? sp->FirstChildElement("damping") : nullptr;
    if (!dm) return zones;
    CaseXmlReader rd{xml};
    for (const XMLElement* c = dm->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string n = c->Name();
        if (n.empty() || n[0] == '_') continue;
        if (n != "dampingzone")
            rd.fail(c, "is not supported by sphcore yet (of <damping> it models <dampingzone>, a slab between two "
                       "points); comment it out as <_" + n + "> to run the case without it");
        zones.push_back(readZone(rd, c));
    }
    return zones;
}

std::vector<std::string> describeDampingZones(const std::vector<DampingZone>& zones) {
    std::vector<std::string> lines;
    for (const auto& z : zones) {
        char b[320];
        const Vec3d e{z.origin.x + z.length * z.direction.x, z.origin.y + z.length * z.direction.y,
                      z.origin.z + z.length * z.direction.z};
        std::snprintf(b, sizeof b,
                      "zone from (%g,%g,%g) to (%g,%g,%g), %g m at full reduction beyond, redumax %g 1/s, "
                      "factors (%g,%g,%g)",
                      z.origin.x, z.origin.y, z.origin.z, e.x, e.y, e.z, z.overLimit, z.reduMax, z.factor.x, z.factor.y,
                      z.factor.z);
        lines.push_back(b);
    }
    return lines;
}

}  // namespace coast::sph
