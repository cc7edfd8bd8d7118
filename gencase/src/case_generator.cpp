#include "case_generator.h"

#include <chrono>
#include <cstdio>
#include <ostream>

#include "block_orientation.h"
#include "bound_normals.h"
#include "command_runner.h"
#include "density.h"
#include "initials.h"
#include "motion_def.h"
#include "normals_def.h"
#include "particle_set.h"
#include "special_def.h"
#include "thin_walls.h"

namespace coast::gencase {

namespace {

// Fluid on both sides of a wall thinner than the kernel support: the sides interact through it and DBC lets
// fluid through (a tank's single layer with void behind is not such a wall).
void warnThinWalls(const PointGrid& grid, CaseDefinition& def) {
    const double dp = def.geometry.dp;
    const double support = 2 * smoothingLength(def.constants, dp, grid.lattice().data2d) / dp;
    const ThinWalls tw = findThinWalls(grid, support);
    if (tw.fluidPoints == 0) return;
    char msg[512];
    std::snprintf(msg, sizeof msg,
                  "%llu fluid particles see fluid through a boundary only %d particle(s) thick (mk %u, the first at (%g, %g, "
                  "%g)): the kernel support 2h = %.3g dp reaches across it, so the two sides interact and fluid can pass "
                  "through; make the wall thicker than 2h or dp finer",
                  static_cast<unsigned long long>(tw.fluidPoints), tw.thinnest,
                  static_cast<unsigned>(mkTypeOf(tw.wall) + def.mkconfig.mkBoundFirst()), tw.at[0], tw.at[1], tw.at[2],
                  support);
    def.reader().warn(def.commands(), msg);
}



// GenCase's built-in variables, usable in the commands (not in <predefinition>).
void setBuiltinVariables(CaseDefinition& d) {
    Variables& v = d.reader().variables();
    const ConstantsDef& c = d.constants;
    const Lattice& l = d.lattice;
    v.set("Gravity_x", c.gravity[0]);
    v.set("Gravity_y", c.gravity[1]);
    v.set("Gravity_z", c.gravity[2]);
    v.set("Rhop0", c.rhop0);
    v.set("VResId", 0);
    v.set("Dp", d.geometry.dp);
    const char* ax[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        v.set(std::string("PosMin_") + ax[a], d.geometry.pointMin[a]);
        v.set(std::string("PosMax_") + ax[a], d.geometry.pointMax[a]);
    }
    v.set("Data2D", l.data2d ? 1 : 0);
    v.set("Data2DPosy", l.data2d ? l.pointMin[1] : 0);
    v.set("H", smoothingLength(c, d.geometry.dp, l.data2d));
    v.set("MassBound", particleMass(c, d.geometry.dp, l.data2d, false));
    v.set("MassFluid", particleMass(c, d.geometry.dp, l.data2d, true));
    // roundposx(v) and friends: v on the nearest lattice plane (faces round half up, as boxes do).
    v.roundPos = [lat = d.lattice](int axis, double x) { return lat.coord(axis, lat.faceIndex(axis, x)); };
}

// <normals>: from a <shapeout> file of this very run (GenCase reads it back from disk, in float).
std::vector<float> boundNormals(const NormalsDef& nd, const GeneratedCase& g, std::ostream& out) {
    const ShapeFile* file = nullptr;
    for (const ShapeFile& f : g.shapeFiles)
        if (f.name == nd.geometryFile) file = &f;
    if (!file)
        g.def->reader().fail(nd.geometry, "'" + nd.geometryFile + "' is not a <shapeout> file of this case (gencase " +
                                              "computes normals only from the shapes it drew)");
    const double reach = nd.distanceH * g.derived.h;
    BoundNormalsStats st;
    std::vector<float> nor = computeBoundNormals(file->shapes, g.particles, reach, &st);
    out << "Normals: " << st.evaluated << " boundary particles, " << file->shapes.polygons.size() << " shapes, distance "
        << reach << "; " << st.pairs << " pairs within it; non-zero " << st.nonZero << "\n";
    return nor;
}

}  // namespace

std::unique_ptr<GeneratedRun> generateCase(const std::string& defFile, const std::string& caseName,
                                           const GenerateOptions& opt, std::ostream& out) {
    auto t0 = std::chrono::steady_clock::now();
    auto run = std::make_unique<GeneratedRun>();
    run->def = CaseDefinition::load(defFile, opt.dp, opt.evars, opt.unsupportedAsWarnings);
    auto& def = run->def;
    setBuiltinVariables(*def);
    const Lattice& l = def->lattice;
    out << "Case limits: (" << l.pointMin[0] << "," << l.pointMin[1] << "," << l.pointMin[2] << ") - ("
        << l.pointMax[0] << "," << l.pointMax[1] << "," << l.pointMax[2] << ")\n"
        << "Distance between points (Dp): " << def->geometry.dp << "\n"
        << "Domain points: " << l.n[0] << " x " << l.n[1] << " x " << l.n[2] << " = " << l.count() << "\n";
    if (l.count() > 4'000'000'000ull) def->reader().fail(def->commands(), "the domain holds too many lattice points");

    auto lap = [&, last = t0](const char* what) mutable {
        auto now = std::chrono::steady_clock::now();
        char line[96];
        std::snprintf(line, sizeof line, "  [%s %.3f s]\n", what, std::chrono::duration<double>(now - last).count());
        out << line;
        last = now;
    };
    lap("load");
    PointGrid grid(l);
    DrawState state;
    state.mkBoundFirst = def->mkconfig.mkBoundFirst();
    state.mkFluidFirst = def->mkconfig.mkFluidFirst();
    state.boundCount = def->mkconfig.boundCount;
    state.fluidCount = def->mkconfig.fluidCount;
    CommandRunner(def->commands(), def->reader(), grid, state, caseName).runMain();
    for (const std::string& name : def->reader().variables().unusedLocks())
        def->reader().fail(def->casedef(), "-evars gives '" + name + "', which no newvarcte or newvar of the definition defines");
    lap("draw");
    run->types = BoundTypes::read(def->casedef(), def->reader());
    const BoundTypes& types = run->types;
    validateMotion(DefReader::child(def->casedef(), "motion"), def->reader());

    int64_t maxSteps = 0;
    GeneratedCase& g = run->generated;
    g.caseName = caseName;
    g.appName = opt.appName;
    g.date = opt.date;
    g.def = def.get();
    if (const PointLabel mixed = settleFreeParticles(grid, state.freeParticles); mixed != kVoid)
        def->reader().fail(def->commands(), "mk " + std::to_string(mkTypeOf(mixed) + def->mkconfig.mkBoundFirst()) +
                                                " has free particles (setfrdrawmode) and lattice points: GenCase's order of "
                                                "the two in one block is not known, so gencase refuses it");
    warnThinWalls(grid, *def);
    lap("thin walls");
    g.particles = assembleParticles(grid, def->mkconfig, types, def->constants, maxSteps, state.freeParticles);
    applyOrientations(g.particles, readOrientations(def->reader().requireChild(def->casedef(), "mkconfig"), def->reader()), l);
    if (g.particles.size() == 0) def->reader().fail(def->commands(), "the case has no particles");
    // GenCase accepts a case without fluid (bodies for a coupled solver): the automatic depth is then 0.
    if (g.particles.blocks.count(ParticleType::Fluid) == 0) {
        def->reader().warn(def->commands(), "No fluid particles were created in the defined domain.");
        if (def->constants.hswl.autoMode)
            def->reader().warn(def->commands(), "Automatic maximum depth is zero since there are no fluid particles.");
    }
    g.derived = deriveConstants(def->constants, def->geometry.dp, l.data2d, static_cast<double>(maxSteps) * def->geometry.dp);
    lap("particles");
    applyDensity(g.particles, def->constants, g.derived, def->geometry.dp);
    applyDensityToFluids(g.particles, densityDepthFluids(def->casedef(), def->reader()), def->constants, g.derived,
                         def->geometry.dp);
    lap("density");
    for (const auto& b : g.particles.blocks.blocks())
        if (b.type == ParticleType::Moving) g.movingRefs.push_back(b.mkType);
    const tinyxml2::XMLElement* execution = DefReader::child(def->caseElement(), "execution");
    validateSpecial(DefReader::child(execution, "special"), g.particles.blocks, def->reader());
    checkRequiredParameters(execution, def->reader());
    g.vel = initialVelocities(def->casedef(), g.particles, def->reader());
    g.shapeFiles = state.shapeFiles;
    if (auto nd = readNormalsDef(def->casedef(), def->reader(), caseName)) g.boundNor = boundNormals(*nd, g, out);
    g.types = &types;
    run->caseXmlText = genCaseXmlText(buildCaseXml(g));
    return run;
}

}  // namespace coast::gencase
