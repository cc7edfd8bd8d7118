#include "case_loader.h"

#include <algorithm>
#include <filesystem>

#include <tinyxml2.h>

#include "coast/case_xml.h"
#include "coast/error.h"
#include "initialize_normals.h"

namespace coast::sph {

LoadedCase loadCase(const std::string& casePath, const std::string& restartPart) {
    std::string xmlPath = casePath + ".xml", bi4Path = casePath + ".bi4";
    CaseXml xml = CaseXml::load(xmlPath);
    LoadedCase lc;
    PartDataFile cf = PartDataFile::open(bi4Path);
    lc.root = cf.info();
    const CaseParticles& cp = xml.particles();
    auto mismatch = [&](const std::string& what, uint64_t a, uint64_t b) {
        throw FormatError(bi4Path, "root item",
                          what + " is " + std::to_string(a) + " but " + xmlPath + " says " + std::to_string(b));
    };
    if (lc.root.caseNp != cp.np()) mismatch("CaseNp", lc.root.caseNp, cp.np());
    if (lc.root.caseNfixed != cp.nfixed()) mismatch("CaseNfixed", lc.root.caseNfixed, cp.nfixed());
    if (lc.root.caseNmoving != cp.blocks.count(ParticleType::Moving))
        mismatch("CaseNmoving", lc.root.caseNmoving, cp.blocks.count(ParticleType::Moving));
    if (lc.root.caseNfloat != cp.blocks.count(ParticleType::Floating))
        mismatch("CaseNfloat", lc.root.caseNfloat, cp.blocks.count(ParticleType::Floating));
    if (lc.root.data2d != xml.constants().data2d)
        throw FormatError(bi4Path, "root item", "Data2d differs from <constants><data2d> of " + xmlPath);
    // What <special> may hold: a section sphcore does not model (moorings, Chrono, inflow, damping, ...) would
    // otherwise run another case.
    if (const tinyxml2::XMLElement* sp = xml.execution()->FirstChildElement("special"))
        for (const tinyxml2::XMLElement* c = sp->FirstChildElement(); c; c = c->NextSiblingElement()) {
            const std::string n = c->Name();
            if (n.empty() || n[0] == '_' || n == "wavepaddles" || n == "gauges" || n == "initialize" ||
                n == "damping")
                continue;
            throw FormatError(xmlPath, "<special><" + n + ">",
                              "is not supported by sphcore yet (it models <wavepaddles>, <gauges>, <damping> and "
                              "<initialize>'s <boundnormal_plane>); comment it out "
                              "as <_" + n + "> to run the case without it",
                              -1, c->GetLineNum());
        }
    lc.blocks = cp.blocks;
    lc.config = loadSimConfig(xml, lc.root);
    lc.motion = BoundaryMotion(xml, lc.config.warnings);
    lc.gauges = GaugeSet(xml, lc.config.twoD, lc.config.dp, lc.config.massFluid);
    lc.damping = readDampingZones(xml);
    lc.floating = FloatingBodies(xml, lc.config.twoD, lc.config.gx, lc.config.gy, lc.config.gz);
    if (!lc.floating.empty()) {
        for (const auto& b : cp.blocks.blocks())
            if (b.type == ParticleType::Floating &&
                std::none_of(lc.floating.bodies().begin(), lc.floating.bodies().end(),
                             [&](const FloatingBody& f) { return f.idBegin == b.begin && f.idEnd == b.begin + b.count; }))
                throw FormatError(xmlPath, "<particles><floating>", "the floating block mkbound " +
                                                                        std::to_string(b.mkType) + " has no body");
        if (lc.config.mdbc)
            throw FormatError(xmlPath, "<parameters>", "floating bodies with mDBC (Boundary=2) are not supported yet");
        if (!restartPart.empty())
            throw FormatError(restartPart, "PART item",
                              "a restart of a case with floating bodies is not supported yet (the bodies' state is not "
                              "read back from the Part files)");
    }

    const PartDataFile* src = &cf;
    std::optional<PartDataFile> restart;
    if (!restartPart.empty()) {
        restart.emplace(PartDataFile::open(restartPart));
        src = &*restart;
        lc.timeStart = src->state().timeStep;
        lc.partStart = src->state().cpart;
        lc.stepStart = src->state().step;
        if (src->info().caseNp != lc.root.caseNp)
            throw FormatError(restartPart, "root item", "belongs to another case (CaseNp differs)");
    }
    size_t n = src->count();
    std::vector<uint32_t> idp(n);
    std::vector<double> pos(3 * n);
    std::vector<float> vel(3 * n), rho(n);
    src->readIdp(idp);
    src->readPos(std::span<double>(pos));
    src->readVel(vel);
    src->readRhop(rho);
    const uint64_t nbound = lc.root.nbound();
    ParticleState& s = lc.state;
    s.idp.reserve(n);
    s.resize(n);
    // Boundary particles first, as the solver requires; within each range keep the file order.
    size_t k = 0;
    for (int pass = 0; pass < 2; ++pass)
        for (size_t i = 0; i < n; ++i) {
            bool bound = idp[i] < nbound;
            if (bound != (pass == 0)) continue;
            if (bound && i >= nbound)
                throw FormatError(src->path(), "PART item",
                                  "boundary particle id " + std::to_string(idp[i]) + " is not among the first " +
                                      std::to_string(nbound) + " records");
            s.idp[k] = idp[i];
            s.pos[k] = {pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]};
            s.vel[k] = {vel[3 * i], vel[3 * i + 1], vel[3 * i + 2]};
            s.rho[k] = rho[i];
            if (!bound && (rho[i] < lc.config.rhoOutMin || rho[i] > lc.config.rhoOutMax))
                throw FormatError(src->path(), "array 'Rhop'",
                                  "fluid particle " + std::to_string(idp[i]) + " has density " +
                                      std::to_string(rho[i]) + " outside [RhopOutMin, RhopOutMax]");
            ++k;
            if (pass == 0) s.nBound = k;
        }
    if (s.nBound != nbound && restartPart.empty())
        throw FormatError(src->path(), "PART item", "holds " + std::to_string(s.nBound) + " boundary particles, expected " +
                                                        std::to_string(nbound));
    if (lc.config.mdbc) {
        std::vector<float> nor;
        const CaseParameter* bp = xml.parameter("Boundary");
        if (!cf.readBoundNor(nor))
            throw FormatError(bi4Path, "array 'BoundNor'",
                              "Boundary=2 (mDBC, " + xmlPath + " line " + std::to_string(bp ? bp->line : -1) +
                                  ") needs the boundary normals: give the case a <normals> section in its definition "
                                  "and run gencase again");
        if (nor.size() != 3 * nbound)
            throw FormatError(bi4Path, "array 'BoundNor'",
                              "holds " + std::to_string(nor.size() / 3) + " normals, expected one per boundary particle (" +
                                  std::to_string(nbound) + ")");
        s.normalById.resize(nbound);
        // In 2-D the normal lies in the x-z plane (the polygons of a 2-D case span y, and a point on a
        // diagonal edge of one gets a slight y part).
        const bool twoD = lc.config.twoD;
        for (size_t i = 0; i < nbound; ++i) s.normalById[i] = {nor[3 * i], twoD ? 0.f : nor[3 * i + 1], nor[3 * i + 2]};
        // <initialize>'s normals, from the particles at t = 0 (Case.bi4's, also for a restart).
        if (restartPart.empty()) {
            applyInitializeNormals(xml, idp, pos, lc.config.dp, lc.config.h, true, s.normalById);
        } else {
            std::vector<uint32_t> idp0(cf.count());
            std::vector<double> pos0(3 * cf.count());
            cf.readIdp(idp0);
            cf.readPos(std::span<double>(pos0));
            applyInitializeNormals(xml, idp0, pos0, lc.config.dp, lc.config.h, true, s.normalById);
        }
        // A restart: the moving blocks' normals turned as the blocks did since t = 0.
        if (lc.timeStart > 0 && !lc.motion.empty()) {
            std::vector<RigidMotionStep> steps;
            lc.motion.step(0, lc.timeStart, steps);
            rotateNormals(steps, s.normalById);
        }
    }
    if (!lc.floating.empty()) {
        s.bodyById = lc.floating.bodyById(nbound);
        for (double m : lc.floating.particleMasses()) s.bodyMassp.push_back(float(m));
        lc.floating.keepClearOfPeriodicSides(makeSimulationGrid(lc.config), s, 2 * lc.config.h);
    }
    if (!lc.config.mdbc) {  // checked all the same: nothing in it is silently passed over
        std::vector<Vec3f> unused;
        applyInitializeNormals(xml, idp, pos, lc.config.dp, lc.config.h, false, unused);
    }
    s.velPre = s.vel;
    s.rhoPre = s.rho;
    s.posPre = s.pos;
    return lc;
}

}  // namespace coast::sph
