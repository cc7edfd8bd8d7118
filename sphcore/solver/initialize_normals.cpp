#include "initialize_normals.h"

#include <tinyxml2.h>

#include <cmath>
#include <string>

#include "case_xml_reader.h"

namespace coast::sph {

using tinyxml2::XMLElement;

namespace {

// <boundnormal_cylinder>: the vector from each particle of the block to the cylinder's surface, radially (the axis
// from center1 to center2 taken as a line: the end caps give no normals).
void cylinderNormals(const CaseXmlReader& rd, const XMLElement* e, const MkBlock& block, const std::vector<uint32_t>& idp,
                     const std::vector<double>& pos, double h, bool mdbc, std::vector<Vec3f>& normalById) {
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string cn = c->Name();
        if (!cn.empty() && cn[0] != '_' && cn != "center1" && cn != "center2" && cn != "radius" && cn != "inside" &&
            cn != "maxdisth")
            rd.fail(c, "unknown element in <boundnormal_cylinder> (known: center1, center2, radius, inside, maxdisth)");
    }
    const Vec3d c1 = rd.vec(e, "center1", {0, 0, 0}, true), c2 = rd.vec(e, "center2", {0, 0, 0}, true);
    Vec3d axis = c2 - c1;
    const double len = std::sqrt(norm2(axis));
    if (!(len > 0)) rd.fail(e, "center1 and center2 must differ");
    axis = (1 / len) * axis;
    const XMLElement* re = e->FirstChildElement("radius");
    if (!re) rd.fail(e, "missing <radius v=...>");
    const double radius = rd.num(re, "v", 0, true);
    if (!(radius > 0)) rd.fail(re, "the radius must be positive");
    // inside: which side of the surface the particles are on. The vector to the surface is the same rule on both
    // sides; the attribute is checked, and a particle on the other side than it says is an error.
    bool inside = true;
    if (const XMLElement* in = e->FirstChildElement("inside")) {
        const char* v = in->Attribute("v");
        if (!v || (std::string(v) != "true" && std::string(v) != "false")) rd.fail(in, "expected v=\"true\" or \"false\"");
        inside = std::string(v) == "true";
    }
    double maxDist = 2 * h;
    if (const XMLElement* md = e->FirstChildElement("maxdisth")) maxDist = rd.num(md, "v", 2, true) * h;
    if (!mdbc) return;
    for (size_t i = 0; i < idp.size(); ++i) {
        if (idp[i] < block.begin || idp[i] >= block.begin + block.count) continue;
        const Vec3d q = Vec3d{pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]} - c1;
        const Vec3d perp = q - dot(q, axis) * axis;
        const double r = std::sqrt(norm2(perp));
        if ((r < radius) != inside && std::fabs(r - radius) > 1e-9 * radius)
            rd.fail(e, "particle id " + std::to_string(idp[i]) + " of mkbound " + std::to_string(block.mkType) + " is " +
                           (inside ? "outside" : "inside") + " the cylinder (its <inside> says " +
                           (inside ? "true" : "false") + ")");
        const double d = radius - r;
        // On the axis the direction is undefined (and what rounding leaves of perp points anywhere): no normal.
        const bool keep = r > 1e-6 * radius && !(maxDist > 0 && std::fabs(d) > maxDist);
        normalById[idp[i]] = keep ? toFloat((d / r) * perp) : Vec3f{0.f, 0.f, 0.f};
    }
}

}  // namespace

void applyInitializeNormals(const CaseXml& xml, const std::vector<uint32_t>& idp, const std::vector<double>& pos,
                            double dp, double h, bool mdbc, std::vector<Vec3f>& normalById) {
    const XMLElement* sp = xml.execution()->FirstChildElement("special");
    const XMLElement* init = sp ? sp->FirstChildElement("initialize") : nullptr;
    if (!init) return;
    CaseXmlReader rd{xml};
    for (const XMLElement* e = init->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string n = e->Name();
        if (n.empty() || n[0] == '_') continue;
        if (n != "boundnormal_plane" && n != "boundnormal_cylinder")
            rd.fail(e, "is not supported by sphcore yet (of <initialize> it reads <boundnormal_plane> and "
                       "<boundnormal_cylinder>); comment it out as <_" + n + "> to run the case without it");
        const uint32_t mkbound = uint32_t(rd.num(e, "mkbound", 0, true));
        const MkBlock* block = nullptr;
        for (const auto& b : xml.particles().blocks.blocks())
            if (b.type != ParticleType::Fluid && b.mkType == mkbound) block = &b;
        if (!block) rd.fail(e, "mkbound " + std::to_string(mkbound) + " is not a boundary block of the case");
        if (n == "boundnormal_cylinder") {
            cylinderNormals(rd, e, *block, idp, pos, h, mdbc, normalById);
            continue;
        }
        Vec3d nor = rd.vec(e, "normal", {0, 0, 0}, true);
        const double len = std::sqrt(norm2(nor));
        if (!(len > 0)) rd.fail(e->FirstChildElement("normal"), "the normal must not be zero");
        nor = (1 / len) * nor;
        const XMLElement* pt = e->FirstChildElement("point");
        if (!pt) rd.fail(e, "missing <point x y z> or <point auto=\"true\">");
        const char* autoAttr = pt->Attribute("auto");
        const bool automatic = autoAttr && std::string(autoAttr) == "true";
        double maxDist = 2 * h;
        if (const XMLElement* md = e->FirstChildElement("maxdisth")) maxDist = rd.num(md, "v", 2, true) * h;
        for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
            const std::string cn = c->Name();
            if (!cn.empty() && cn[0] != '_' && cn != "point" && cn != "normal" && cn != "maxdisth")
                rd.fail(c, "unknown element in <boundnormal_plane> (known: point, normal, maxdisth)");
        }
        auto inBlock = [&](uint32_t id) { return id >= block->begin && id < block->begin + block->count; };
        auto along = [&](size_t i) { return pos[3 * i] * nor.x + pos[3 * i + 1] * nor.y + pos[3 * i + 2] * nor.z; };
        // The plane's offset along the normal.
        double plane = 0;
        if (automatic) {
            plane = -1e300;
            for (size_t i = 0; i < idp.size(); ++i)
                if (inBlock(idp[i])) plane = std::max(plane, along(i));
            plane += dp / 2;
        } else {
            const Vec3d p{rd.num(pt, "x", 0, true), rd.num(pt, "y", 0, true), rd.num(pt, "z", 0, true)};
            plane = dot(p, nor);
        }
        if (!mdbc) continue;
        for (size_t i = 0; i < idp.size(); ++i) {
            if (!inBlock(idp[i])) continue;
            const double d = plane - along(i);
            normalById[idp[i]] = maxDist > 0 && std::fabs(d) > maxDist ? Vec3f{0.f, 0.f, 0.f} : toFloat(d * nor);
        }
    }
}

}  // namespace coast::sph
