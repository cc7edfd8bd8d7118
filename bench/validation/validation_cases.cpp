#include "validation_cases.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "analysis/flow_metrics.h"
#include "box_case.h"
#include "coast/particle_files.h"
#include "physics/piston_solitary.h"
#include "physics/tait_eos.h"
#include "runup_tool.h"
#include "solver/simulation.h"

namespace coast::validation {

namespace fs = std::filesystem;
using sph::RunOptions;
using sph::RunSummary;
using sph::Simulation;

double ValidationRun::error(const std::string& name) const {
    for (const auto& [k, v] : errors)
        if (k == name) return v;
    throw std::runtime_error("no error '" + name + "' in " + caseName);
}

namespace {

// The solver options of both cases: those of DualSPHysics's 2-D dam break example, Verlet with the cubic spline.
void parameters(test::BoxCase& c, const std::string& tmax, const std::string& tout, bool mdbc) {
    for (auto [k, v] : {std::pair{"StepAlgorithm", "1"}, {"VerletSteps", "40"}, {"Kernel", "1"}, {"ViscoTreatment", "1"},
                        {"Visco", "0.1"}, {"DensityDT", "2"}, {"DensityDTvalue", "0.1"}})
        c.parameter(k, v);
    c.parameter("TimeMax", tmax);
    c.parameter("TimeOut", tout);
    if (mdbc) c.parameter("Boundary", "2");
}

std::string number(double v) {
    std::ostringstream s;
    s.precision(10);
    s << v;
    return s.str();
}

ValidationRun runOf(const std::string& caseName, bool mdbc, double dp, const std::string& base, const std::string& out,
                    const RunSetup& setup, double tmax = -1) {
    RunOptions o;
    o.casePath = base;
    o.outDir = out;
    o.tmax = tmax;
    o.quiet = true;
    o.gpu = setup.gpu;
    // The solver's own log goes to its Run.out; the console keeps validate's one line per run.
    std::fflush(stdout);
    const int saved = dup(1), devNull = open("/dev/null", O_WRONLY);
    if (devNull >= 0) dup2(devNull, 1);
    RunSummary s;
    try {
        s = Simulation(o).run();
    } catch (...) {
        std::fflush(stdout), dup2(saved, 1), close(saved);
        if (devNull >= 0) close(devNull);
        throw;
    }
    std::fflush(stdout), dup2(saved, 1), close(saved);
    if (devNull >= 0) close(devNull);
    ValidationRun r;
    r.caseName = caseName;
    r.variant = mdbc ? "mDBC" : "DBC";
    r.dp = dp;
    r.particles = s.particles;
    r.steps = s.steps;
    r.simTime = s.simTime;
    r.wallSeconds = s.wallSeconds;
    r.backend = setup.gpu ? "GPU" : "CPU";
    r.stable = !s.unstable;
    r.stopReason = s.stopReason;
    return r;
}

// A 2-D tank [0, width] x [0, height]: two rows of DBC walls, or three of mDBC walls whose surface lies half a
// spacing in front of their first row, where the fluid lattice begins.
test::BoxCase tank2D(double dp, double width, double height, bool mdbc) {
    test::BoxCase c(dp, true);
    c.tankWalls({0, 0, 0}, {width, 0, height}, mdbc ? 3 : 2);
    if (mdbc) c.wallNormalsTo({dp / 2, 0, dp / 2}, {width - dp / 2, 0, 1e9}, 2 * c.h());
    return c;
}

// Writes the case into a fresh <work>/<prefix>_<dbc|mdbc>_dp<dp>; returns its folder and the case path.
std::pair<std::string, std::string> writeFresh(const test::BoxCase& c, const RunSetup& setup, const std::string& prefix,
                                               bool mdbc, double dp, const std::string& name) {
    const std::string dir = (fs::path(setup.workDir) / (prefix + (mdbc ? "_mdbc" : "_dbc") + "_dp" + number(dp))).string();
    fs::remove_all(dir);
    fs::create_directories(dir);
    return {dir, c.write(dir, name)};
}

struct PartArrays {
    std::vector<uint32_t> idp;
    std::vector<double> pos;
    std::vector<float> vel, rho;
    double b = 0;
};

PartArrays readPart(const std::string& path) {
    PartDataFile f = PartDataFile::open(path);
    PartArrays a;
    const size_t n = f.count();
    a.idp.resize(n), a.pos.resize(3 * n), a.vel.resize(3 * n), a.rho.resize(n);
    f.readIdp(a.idp), f.readPos(std::span<double>(a.pos)), f.readVel(a.vel), f.readRhop(a.rho);
    a.b = f.info().b;
    return a;
}

}  // namespace

ValidationRun stillWater(double dp, double tmax, bool mdbc, bool threeD, const RunSetup& setup) {
    // 2-D: 0.6 m wide, 0.4 m of water; 3-D: 0.4 m square, 0.3 m of water (a tenth of the particles of a 0.6 m one).
    const double depth = threeD ? 0.3 : 0.4, width = threeD ? 0.4 : 0.6, g = 9.81, side = threeD ? 0.1 : 0.15;
    test::BoxCase c(dp, !threeD);
    c.tankWalls({0, 0, 0}, {width, threeD ? width : 0, 0.6}, mdbc ? 3 : 2);
    if (mdbc) c.wallNormalsTo({dp / 2, threeD ? dp / 2 : 0, dp / 2}, {width - dp / 2, threeD ? width - dp / 2 : 0, 1e9}, 2 * c.h());
    c.fluidBlock({dp, threeD ? dp : 0, dp}, {width - dp, threeD ? width - dp : 0, depth});
    parameters(c, number(tmax), number(tmax), mdbc);
    const auto [dir, base] = writeFresh(c, setup, threeD ? "still_water_3d" : "still_water", mdbc, dp, "Tank");
    ValidationRun r = runOf(threeD ? "still water 3-D" : "still water 2-D", mdbc, dp, base, dir + "/out", setup);
    r.description =
        std::string(threeD ? "A 3-D tank 0.4 m x 0.4 m with 0.3 m of water" : "A 2-D tank 0.6 m wide with 0.4 m of water") +
        " at rest (rho0 1000, Tait gamma 7, coefsound 20; Verlet, cubic spline, artificial viscosity 0.1, Fourtakas "
        "density diffusion 0.1), run for " + number(tmax) +
        " s. Reference: hydrostatics. *bed pressure*: the least-squares pressure profile of the column (3 dp from bed "
        "and surface, " + number(side) + " m from the side walls) at the bed, against rho g d; *dp/dz* against rho g; "
        "*wall row pressure*: the bed's first boundary row against rho g (eta - z) at its own depth; *max speed*: the "
        "fastest fluid particle at the end against sqrt(g d).";
    if (!r.stable) return r;
    const PartArrays p = readPart(dir + "/out/data/" + partFileName(1));
    const sph::TaitEos eos = sph::TaitEos::make(p.b, 1000, 7);
    const double surface = depth + dp / 2;  // half a spacing above the top row, as the bed is below the lowest
    auto central = [&](double x, double y) {
        return x > side && x < width - side && (!threeD || (y > side && y < width - side));
    };
    double Sz = 0, Szz = 0, Sp = 0, Szp = 0, wall = 0, vmax = 0;
    int nColumn = 0, nWall = 0;
    for (size_t i = 0; i < p.idp.size(); ++i) {
        const double x = p.pos[3 * i], y = p.pos[3 * i + 1], z = p.pos[3 * i + 2], pr = eos.pressure(p.rho[i]);
        if (p.idp[i] < c.boundaryCount()) {
            if (central(x, y) && std::fabs(z) < 0.1 * dp) wall += pr, ++nWall;
            continue;
        }
        vmax = std::max(vmax, std::sqrt(double(p.vel[3 * i]) * p.vel[3 * i] + double(p.vel[3 * i + 1]) * p.vel[3 * i + 1] +
                                        double(p.vel[3 * i + 2]) * p.vel[3 * i + 2]));
        if (!central(x, y)) continue;  // away from the side walls
        if (z > 3 * dp && z < depth - 3 * dp) Sz += z, Szz += z * z, Sp += pr, Szp += z * pr, ++nColumn;
    }
    const double slope = (nColumn * Szp - Sz * Sp) / (nColumn * Szz - Sz * Sz);
    const double bed = (Sp - slope * Sz) / nColumn + slope * (dp / 2);
    const double rhoG = 1000 * g;
    r.errors = {{"bed pressure", 100 * (bed - rhoG * depth) / (rhoG * depth)},
                {"dp/dz", 100 * (-slope - rhoG) / rhoG},
                {"wall row pressure", 100 * (wall / std::max(nWall, 1) - rhoG * surface) / (rhoG * surface)},
                {"max speed / sqrt(g d)", 100 * vmax / std::sqrt(g * depth)}};
    return r;
}

ValidationRun stillWater2D(double dp, double tmax, bool mdbc, const RunSetup& setup) {
    return stillWater(dp, tmax, mdbc, false, setup);
}

ValidationRun stillWater3D(double dp, double tmax, bool mdbc, const RunSetup& setup) {
    return stillWater(dp, tmax, mdbc, true, setup);
}

ValidationRun damBreak2D(double dp, bool mdbc, const std::vector<std::pair<double, double>>& experiment,
                         const RunSetup& setup) {
    test::BoxCase c = tank2D(dp, 5.0, 2.5, mdbc);
    c.fluidBlock({dp, 0, dp}, {1.0, 0, 2.0});
    parameters(c, "0.76", "0.01", mdbc);
    const auto [dir, base] = writeFresh(c, setup, "dam_break", mdbc, dp, "DamBreak2D");
    ValidationRun r = runOf("dam break 2-D", mdbc, dp, base, dir + "/out", setup);
    r.description =
        "Koshizuka & Oka (1996): a 1 m x 2 m water column released in a 5 m tank (2-D, the same options as above), to "
        "0.76 s. Reference: the experiment's 15 front positions (../shared/reference/experiments); the front is the "
        "99.9th percentile of fluid x, interpolated between Parts 0.01 s apart.";
    if (!r.stable) return r;
    double sum2 = 0, worst = 0;
    for (auto [tm, xm] : experiment) {
        // The front between the two saved parts around the measured time.
        uint32_t k = uint32_t(std::lround(tm / 0.01));
        auto at = [&](uint32_t part) { return sph::flowMetrics(dir + "/out/data/" + partFileName(part), 1); };
        sph::FlowMetrics a = at(k), b = at(k + 1);
        if (a.time > tm) b = a, a = at(k - 1);
        const double front = a.frontX999 + (tm - a.time) / (b.time - a.time) * (b.frontX999 - a.frontX999);
        const double e = (front - xm) / xm;
        sum2 += e * e;
        worst = std::max(worst, std::fabs(e));
    }
    r.errors = {{"front RMS", 100 * std::sqrt(sum2 / double(experiment.size()))}, {"front max", 100 * worst}};
    return r;
}

namespace {

// (time, level) rows of an in-solver GaugesSWL_<name>.csv.
std::vector<std::pair<double, double>> readLevelGauge(const std::string& path) {
    std::ifstream f(path);
    if (!f) throw std::runtime_error("cannot read " + path);
    std::string line;
    std::getline(f, line);  // header
    std::vector<std::pair<double, double>> rows;
    while (std::getline(f, line)) {
        for (char& ch : line)
            if (ch == ';') ch = ' ';
        std::istringstream in(line);
        double t, x, y, z;
        if (in >> t >> x >> y >> z) rows.emplace_back(t, z);
    }
    return rows;
}

// The crest of a level record: its height (the parabola through the highest sample and its two neighbours) and
// the time of the wave's centre, the eta-weighted mean time of the samples above half the crest (a crest still
// changing shape moves its highest point back and forth on the wave; the centre of the wave does not).
std::pair<double, double> crestOf(const std::vector<std::pair<double, double>>& r) {
    size_t k = 0;
    for (size_t i = 1; i < r.size(); ++i)
        if (r[i].second > r[k].second) k = i;
    double height = r[k].second;
    if (k > 0 && k + 1 < r.size()) {
        const double y0 = r[k - 1].second, y1 = r[k].second, y2 = r[k + 1].second, den = y0 - 2 * y1 + y2;
        const double s = den < 0 ? 0.5 * (y0 - y2) / den : 0;
        height = y1 - 0.25 * (y0 - y2) * s;
    }
    double sw = 0, swt = 0;
    for (size_t i = k; i < r.size() && r[i].second > 0.5 * height; ++i) sw += r[i].second, swt += r[i].second * r[i].first;
    for (size_t i = k; i-- > 0 && r[i].second > 0.5 * height;) sw += r[i].second, swt += r[i].second * r[i].first;
    return {swt / sw, height};
}

}  // namespace

ValidationRun solitaryWave2D(double dp, double heightRatio, int theory, const RunSetup& setup) {
    // The flume runs on past the second gauge by twice the wave's half length (where sech^2 falls to 1 %), so that
    // the wall's reflection of the wave's front cannot reach the gauge before the crest has passed it.
    const double d = 0.2, H = heightRatio * d, g = 9.81, xa = 1.6, xb = xa + 10 * d;
    const double kTheory = std::sqrt(3 * H / (4 * d * d * d)), length = std::ceil(xb + 2 * 3 / kTheory + 0.5);
    test::BoxCase c(dp, true);
    c.tankWalls({0, 0, 0}, {length, 0, 0.5}, 2);
    c.movingBlock({0.04, 0, dp}, {0.04 + 2 * dp, 0, 0.45});
    c.fluidBlock({0.04 + 3 * dp, 0, dp}, {length - dp, 0, d});
    for (auto [k, v] : {std::pair{"StepAlgorithm", "2"}, {"Kernel", "2"}, {"ViscoTreatment", "1"}, {"Visco", "0.01"},
                        {"ViscoBoundFactor", "0"}, {"DensityDT", "2"}, {"DensityDTvalue", "0.1"}})
        c.parameter(k, v);
    // The crest leaves the piston half way through its motion and passes the second gauge (xb - 0.2) / c later; the
    // run goes on until the crest's window of the shape measure has passed too.
    const double celerity = std::sqrt(g * (d + H));
    const sph::PistonSolitary piston(sph::SolitaryTheory(theory), d, H, 0, 1.1);
    c.parameter("TimeMax", number(std::ceil(10 * (0.5 * piston.duration() + (xb - 0.2) / celerity + 2.5 / (kTheory * celerity))) / 10));
    c.parameter("TimeOut", "0.1");
    c.executionXml(R"(<motion><objreal ref="0"><begin mov="1" start="0"/><mvnull id="1"/></objreal></motion>)");
    const auto gauge = [&](const char* name, double x) {
        return "<swl name=\"" + std::string(name) + "\"><point0 x=\"" + number(x) + "\" y=\"0\" z=\"0.05\"/><point2 x=\"" +
               number(x) + "\" y=\"0\" z=\"0.45\"/><pointdp coefdp=\"0.25\"/></swl>";
    };
    c.executionXml("<special><wavepaddles><piston_solitary><mkbound value=\"1\"/><start value=\"0\"/><depth value=\"" +
                   number(d) + "\"/><waveheight value=\"" + number(H) + "\"/><theory value=\"" + std::to_string(theory) +
                   "\"/></piston_solitary></wavepaddles><gauges><default><computedt value=\"0.002\"/><outputdt "
                   "value=\"0.002\"/><output value=\"true\"/></default>" + gauge("A", xa) + gauge("B", xb) +
                   "</gauges></special>");
    const char* theoryName = theory == 1 ? "Rayleigh" : theory == 3 ? "KdV" : "Boussinesq (Goring)";
    const std::string name = "solitary wave 2-D, H/d " + number(heightRatio);
    const auto [dir, base] = writeFresh(c, setup, "solitary_" + number(heightRatio) + "_theory" + std::to_string(theory),
                                        false, dp, "Solitary");
    ValidationRun r = runOf(name, false, dp, base, dir + "/out", setup);
    r.variant = theoryName;
    r.description =
        "A solitary wave of H = " + number(heightRatio) + " d made by a piston in a 2-D flume d = 0.2 m deep and " +
        number(length) + " m long (Symplectic, Wendland, artificial viscosity 0.01 not applied at walls, Fourtakas density diffusion 0.1, "
        "DBC), the piston moved by DualSPHysics's `<piston_solitary>` with the named theory. Two in-solver level "
        "gauges (`<swl>`, every 2 ms) at x = 1.6 m and 10 depths further; levels taken from each gauge's still-water "
        "reading. Reference: the solitary wave. *crest at gauge 1*: against H; *crest change over 10 d*: gauge 2 "
        "against gauge 1; *celerity*: the travel of the wave's centre (the eta-weighted mean time of the record "
        "above half the crest) against sqrt(g (d + H)), H the two crests' mean; *shape rms*: gauge 2's record against "
        "H2 sech^2(k c (t - t2)), k = sqrt(3 H2 / (4 d^3)), over |t - t2| < 2/(k c), in % of H2.";
    if (!r.stable) return r;
    auto a = readLevelGauge(dir + "/out/GaugesSWL_A.csv"), b = readLevelGauge(dir + "/out/GaugesSWL_B.csv");
    if (a.size() < 10 || b.size() < 10) throw std::runtime_error("solitary wave: the level gauges wrote too few rows");
    const double stillA = a.front().second, stillB = b.front().second;
    for (auto& p : a) p.second -= stillA;
    for (auto& p : b) p.second -= stillB;
    const auto [ta, ha] = crestOf(a);
    // The second gauge's crest before the end wall's reflection can come back (twice the distance the crest
    // still had to the wall, at the theory's celerity).
    b.erase(std::remove_if(b.begin(), b.end(), [&](const auto& p) { return p.first > ta + (xb - xa + 1.5 * (length - xb)) / celerity; }),
            b.end());
    const auto [tb, hb] = crestOf(b);
    const double c0 = std::sqrt(g * (d + 0.5 * (ha + hb))), cm = (xb - xa) / (tb - ta);
    const double k = std::sqrt(3 * hb / (4 * d * d * d));
    double sq = 0;
    int n = 0;
    for (const auto& [t, eta] : b)
        if (std::fabs(t - tb) < 2 / (k * c0)) {
            const double sech = 1 / std::cosh(k * c0 * (t - tb));
            sq += (eta - hb * sech * sech) * (eta - hb * sech * sech), ++n;
        }
    r.errors = {{"crest at gauge 1", 100 * (ha - H) / H},
                {"crest change over 10 d", 100 * (hb - ha) / ha},
                {"celerity", 100 * (cm - c0) / c0},
                {"shape rms", 100 * std::sqrt(sq / std::max(n, 1)) / hb}};
    return r;
}

ValidationRun damBreak3DAgainstDualSPHysics(const std::string& referenceDir, const RunSetup& setup) {
    const std::string dir = (fs::path(setup.workDir) / "dam_break_3d_dualsphysics").string();
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string base = (fs::path(referenceDir) / "CaseDambreakCoarse").string();
    ValidationRun r = runOf("dam break 3-D against DualSPHysics", false, 0.02, base, dir + "/out", setup);
    r.variant = "DBC (DualSPHysics's case)";
    r.description =
        "DualSPHysics's coarse 3-D dam break: the real GenCase's Case.xml and Case.bi4 (17,446 particles, dp 0.02; a "
        "water column released towards a building; Verlet, cubic spline, artificial viscosity 0.1 also at walls, "
        "Fourtakas density diffusion 0.1, DBC) run unchanged to 0.3 s. Reference: DualSPHysics 5.4's own run of the "
        "same files (../shared/reference/dambreak_coarse: 1,503 steps, 54.1 s on two threads of the 2-core machine). "
        "*front at t*: the 99.9th percentile of fluid x against DualSPHysics's at the same Part; *kinetic energy*: "
        "the fluid's at 0.3 s against DualSPHysics's. Not an experiment: the difference of two solvers.";
    if (!r.stable) return r;
    const double mass = 1000 * 0.02 * 0.02 * 0.02;
    for (uint32_t part = 1; part <= 3; ++part) {
        const sph::FlowMetrics ours = sph::flowMetrics(dir + "/out/data/" + partFileName(part), mass);
        const sph::FlowMetrics theirs = sph::flowMetrics(referenceDir + "/data/" + partFileName(part), mass);
        r.errors.push_back({"front at " + number(0.1 * part) + " s", 100 * (ours.frontX999 - theirs.frontX999) / theirs.frontX999});
        if (part == 3) r.errors.push_back({"kinetic energy at 0.3 s", 100 * (ours.kinetic - theirs.kinetic) / theirs.kinetic});
    }
    return r;
}

namespace {

// (T, value) rows of one of main_11's reference files: two lines of heading, then two numbers a line.
std::vector<std::pair<double, double>> readSphereReference(const fs::path& path) {
    std::ifstream f(path);
    if (!f) throw std::runtime_error("cannot open " + path.string());
    std::vector<std::pair<double, double>> rows;
    std::string line;
    for (int k = 0; k < 2; ++k) std::getline(f, line);
    double a, b;
    while (f >> a >> b) rows.push_back({a, b});
    if (rows.size() < 10) throw std::runtime_error(path.string() + ": expected a table of (T, value) rows");
    return rows;
}

// Linear interpolation in (x, y) rows sorted by x.
double interpolate(const std::vector<std::pair<double, double>>& r, double x) {
    auto it = std::lower_bound(r.begin(), r.end(), x, [](const auto& p, double v) { return p.first < v; });
    if (it == r.begin()) return it->second;
    if (it == r.end()) return r.back().second;
    const auto& [x1, y1] = *it;
    const auto& [x0, y0] = *(it - 1);
    return y0 + (y1 - y0) * (x - x0) / (x1 - x0);
}

}  // namespace

ValidationRun floatingCylinder2D(const std::string& caseDir, const RunSetup& setup) {
    const std::string name = "main_11_CaseFloatingSphereVal2D";
    const fs::path src(caseDir);
    const std::string dir = (fs::path(setup.workDir) / "floating_cylinder_2d").string();
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy_file(src / (name + ".xml"), dir + "/Case.xml");
    const std::string unpack = "xz -dc '" + (src / (name + ".bi4.xz")).string() + "' > '" + dir + "/Case.bi4'";
    if (std::system(unpack.c_str()) != 0) throw std::runtime_error("cannot unpack " + name + ".bi4.xz");
    const double g = 9.81, R = 1.0, release = 1.0, z0 = 14.0, scale = std::sqrt(g / R);
    ValidationRun r = runOf("floating cylinder 2-D", false, 0.025, dir + "/Case", dir + "/out", setup, release + 8.0 / scale);
    r.variant = "DBC (DualSPHysics's case)";
    r.description =
        "DualSPHysics's floating-body validation case main_11_CaseFloatingSphereVal2D, the real GenCase's Case.xml and "
        "Case.bi4 unchanged (227,509 particles, dp 0.025; Wendland, laminar+SPS, Fourtakas density diffusion, "
        "Symplectic, DBC): a 2-D cylinder of radius R = 1 m and 1.2 times the water's density, half submerged in a "
        "tank 10 m wide and 14 m deep (periodic in x), held still for FtPause = 1 s and then let fall. References: the "
        "two curves the case ships with, Fekken (2004, a numerical model) and Moyo & Greenhow (2000), which differ by "
        "1.4 R at the end. *fall rms*: the rms of (z - z0)/R against each's over its T = t sqrt(g/R) in [0, 7.8], in % "
        "of R; *velocity rms*: the same for v / sqrt(g R); *fall at T 7.8*: ours against each's there.";
    if (!r.stable) return r;
    // Centre and velocity of the body at every Part, from FloatingMotion.csv (time, part, mkbound, centre, velocity).
    std::vector<std::pair<double, double>> fall, speed;
    {
        std::ifstream f(dir + "/out/FloatingMotion.csv");
        std::string line;
        std::getline(f, line);
        while (std::getline(f, line)) {
            std::vector<double> v;
            std::stringstream in(line);
            for (std::string c; std::getline(in, c, ';');) v.push_back(std::stod(c));
            if (v.size() < 9 || v[0] < release - 1e-9) continue;
            fall.push_back({(v[0] - release) * scale, (v[5] - z0) / R});
            speed.push_back({(v[0] - release) * scale, v[8] / std::sqrt(g * R)});
        }
    }
    if (fall.size() < 20) throw std::runtime_error(dir + "/out/FloatingMotion.csv: too few rows after the release");
    const std::pair<const char*, const char*> refs[] = {{"Fekken", "Fekken2004"}, {"Moyo & Greenhow", "Moyo&Greenhow2000"}};
    for (const auto& [label, file] : refs) {
        const auto d = readSphereReference(src / ("EXP_FloatingSphereVal2D_Displacement_" + std::string(file) + ".txt"));
        const auto v = readSphereReference(src / ("EXP_FloatingSphereVal2D_Velocity_" + std::string(file) + ".txt"));
        auto rms = [&](const std::vector<std::pair<double, double>>& ref, const std::vector<std::pair<double, double>>& ours) {
            double s = 0;
            int n = 0;
            for (const auto& [T, y] : ref)
                if (T <= 7.8) s += std::pow(interpolate(ours, T) - y, 2), ++n;
            return 100 * std::sqrt(s / std::max(n, 1));
        };
        r.errors.push_back({std::string("fall rms vs ") + label, rms(d, fall)});
        r.errors.push_back({std::string("velocity rms vs ") + label, rms(v, speed)});
        const double theirs = interpolate(d, 7.8), ours = interpolate(fall, 7.8);
        r.errors.push_back({std::string("fall at T 7.8 vs ") + label, 100 * (ours - theirs) / std::fabs(theirs)});
    }
    return r;
}

double synolakisRunUpLaw(double heightRatio) {
    const double cotBeta = 19.85;
    return heightRatio <= 0.045 ? 2.831 * std::sqrt(cotBeta) * std::pow(heightRatio, 1.25)
                                : 1.109 * std::pow(heightRatio, 0.582);
}

std::vector<std::pair<double, double>> readSynolakis(const std::string& path) {
    std::vector<std::pair<double, double>> m;
    std::ifstream f(path);
    std::string line;
    while (std::getline(f, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream in(line);
        double h, r;
        if (in >> h >> r) m.emplace_back(h, r);
    }
    return m;
}

namespace {

// One quantity of the runup tool's <stem>_Summary.csv ("Quantity;Value" rows); NaN when empty.
double summaryValue(const std::string& path, const std::string& key) {
    std::ifstream f(path);
    if (!f) throw std::runtime_error("cannot read " + path);
    for (std::string line; std::getline(f, line);)
        if (line.rfind(key + ";", 0) == 0) {
            const std::string v = line.substr(key.size() + 1);
            return v.empty() ? NAN : std::stod(v);
        }
    throw std::runtime_error(path + ": no '" + key + "'");
}

}  // namespace

ValidationRun solitaryRunUp2D(double dp, double heightRatio, bool mdbc, bool smoothBeach,
                              const std::vector<std::pair<double, double>>& lab, const RunSetup& setup) {
    // Synolakis's beach: flat bed to the toe, then 1:19.85 up past the highest run-up the law allows twice over.
    // The toe lies 6/k from the piston, twice the distance in which the wave's sech^2 falls to 1 %, so that the
    // wave has formed before it feels the beach.
    const double d = 0.2, H = heightRatio * d, g = 9.81, slope = 1 / 19.85;
    const double kTheory = std::sqrt(3 * H / (4 * d * d * d)), celerity = std::sqrt(g * (d + H));
    const double xToe = std::ceil(10 * (0.5 + 6 / kTheory)) / 10, xGauge = xToe - 2 * d;
    const double lawR = synolakisRunUpLaw(heightRatio) * d, zTop = d + 2 * lawR + 0.05;
    const double length = xToe + zTop / slope, wallTop = zTop + 0.1;
    test::BoxCase c(dp, true);
    c.tankWalls({0, 0, 0}, {length, 0, wallTop}, mdbc ? 3 : 2);
    c.beach(xToe, slope, length, mdbc ? 3 : 2, !smoothBeach);
    if (mdbc) c.wallNormalsTo({dp / 2, 0, dp / 2}, {length - dp / 2, 0, 1e9}, 2 * c.h());
    c.movingBlock({0.04, 0, dp}, {0.04 + 2 * dp, 0, wallTop - 0.05});
    c.fluidBlock({0.04 + 3 * dp, 0, dp}, {length - dp, 0, d});
    for (auto [k, v] : {std::pair{"StepAlgorithm", "2"}, {"Kernel", "2"}, {"ViscoTreatment", "1"}, {"Visco", "0.01"},
                        {"ViscoBoundFactor", "0"}, {"DensityDT", "2"}, {"DensityDTvalue", "0.1"}})
        c.parameter(k, v);
    if (mdbc) c.parameter("Boundary", "2");
    // A linear long wave would reach the still-water shoreline after half the piston's motion, the flat bed at the
    // wave's celerity and the beach in 2 sqrt(d/g)/slope; the solitary wave, faster in shallow water, runs up to
    // its highest 0.7 to 2.1 s before that (measured at dp 0.02 to 0.005). The run ends 1 s after it.
    const sph::PistonSolitary piston(sph::SolitaryTheory::Boussinesq, d, H, 0, 1.1);
    const double tShore = 0.5 * piston.duration() + (xToe - 0.04) / celerity + 2 * std::sqrt(d / g) / slope;
    const double tmax = std::ceil(10 * (tShore + 1.0)) / 10;
    c.parameter("TimeMax", number(tmax));
    c.parameter("TimeOut", "0.02");
    c.executionXml(R"(<motion><objreal ref="0"><begin mov="1" start="0"/><mvnull id="1"/></objreal></motion>)");
    c.executionXml("<special><wavepaddles><piston_solitary><mkbound value=\"1\"/><start value=\"0\"/><depth value=\"" +
                   number(d) + "\"/><waveheight value=\"" + number(H) + "\"/><theory value=\"2\"/></piston_solitary>"
                   "</wavepaddles><gauges><default><computedt value=\"0.002\"/><outputdt value=\"0.002\"/><output "
                   "value=\"true\"/></default><swl name=\"Incident\"><point0 x=\"" + number(xGauge) +
                   "\" y=\"0\" z=\"0.05\"/><point2 x=\"" + number(xGauge) + "\" y=\"0\" z=\"" + number(wallTop - 0.05) +
                   "\"/><pointdp coefdp=\"0.25\"/></swl></gauges></special>");
    const auto [dir, base] = writeFresh(c, setup, "runup_" + number(heightRatio) + (smoothBeach ? "_smooth" : ""), mdbc, dp, "RunUp");
    ValidationRun r = runOf(std::string("solitary run-up 2-D, 1:19.85 beach, H/d ") + number(heightRatio) +
                                (heightRatio <= 0.045 ? " (non-breaking)" : " (breaking)"),
                            mdbc, dp, base, dir + "/out", setup);
    if (smoothBeach) r.variant += ", smooth beach";
    r.description =
        "Synolakis (1987): a solitary wave of H = " + number(heightRatio) + " d (Goring's piston) runs up a 1:19.85 "
        "beach in a 2-D flume d = 0.2 m deep, the toe " + number(xToe) + " m from the piston (the solver options of "
        "the solitary waves above, the beach frictionless as the walls: ViscoBoundFactor 0; DBC with two rows of "
        "walls, bed and beach, or mDBC with three and their normals, the piston DBC; the beach's particles on the lattice, a staircase as "
        "GenCase draws a slope, or *smooth*: rows along the slope, dp apart). The run-up R is the "
        "runup tool's `MaxRunUpHeld` (its documented wet criterion, the highest level held for 3 Parts 0.02 s apart) "
        "above the still water, on the beach's surface half a spacing above its particles. *incident crest*: a level "
        "gauge 2 d before the toe against H; *R/d vs laboratory*: against the mean R/d of Synolakis's laboratory "
        "points within 10 % of this H/d (../shared/reference/experiments); *R/d vs law*: against his law, " +
        std::string(heightRatio <= 0.045 ? "the non-breaking 2.831 sqrt(cot beta) (H/d)^(5/4), which holds up to "
                                           "H/d 0.045 where his waves began to break"
                                         : "the fit to his breaking waves 1.109 (H/d)^0.582, for H/d above 0.045 "
                                           "(below it the non-breaking 2.831 sqrt(cot beta) (H/d)^(5/4) holds)") +
        "; *R/d vs law at the measured crest*: against the law at the incident crest the gauge measured, the wave's "
        "loss on the way taken out.";
    if (!r.stable) return r;
    auto incident = readLevelGauge(dir + "/out/GaugesSWL_Incident.csv");
    if (incident.size() < 10) throw std::runtime_error("run-up: the level gauge wrote too few rows");
    const double still = incident.front().second;
    for (auto& p : incident) p.second -= still;
    // The incident crest before the beach's reflection can return to the gauge.
    incident.erase(std::remove_if(incident.begin(), incident.end(),
                                  [&](const auto& p) { return p.first > tShore - 2 * std::sqrt(d / g) / slope + 4 * d / celerity; }),
                   incident.end());
    const double crest = crestOf(incident).second;
    // The beach's surface lies half a spacing above its particles as the bed's lies above its top row, and so does
    // the still water above the fluid's top row.
    const std::string stem = dir + "/runup/RunUp";
    const std::vector<std::string> args{"-dirdata", dir + "/out/data", "-slope:" + number(xToe) + ":0:" + number(dp / 2) +
                                        ":" + number(-slope) + ":0:1", "-swl:" + number(d + dp / 2), "-savecsv", stem, "-quiet"};
    if (post::runRunUp(args) != 0) throw std::runtime_error("run-up: the runup tool failed on " + dir + "/out/data");
    const double runUp = summaryValue(stem + "_Summary.csv", "MaxRunUpHeld [m]") - (d + dp / 2);
    const double tRunUp = summaryValue(stem + "_Summary.csv", "TimeOfMaxRunUpHeld [s]");
    if (!(tRunUp < tmax - 0.2))
        throw std::runtime_error("run-up: the front was still rising at the end of the run (" + number(tRunUp) + " s)");
    double labSum = 0;
    int labN = 0;
    for (auto [h, rr] : lab)
        if (std::fabs(h - heightRatio) <= 0.1 * heightRatio) labSum += rr, ++labN;
    const double Rd = runUp / d;
    r.errors.push_back({"incident crest", 100 * (crest - H) / H});
    if (labN > 0) r.errors.push_back({"R/d vs laboratory", 100 * (Rd - labSum / labN) / (labSum / labN)});
    r.errors.push_back({"R/d vs law", 100 * (Rd - synolakisRunUpLaw(heightRatio)) / synolakisRunUpLaw(heightRatio)});
    const double lawAtCrest = synolakisRunUpLaw(crest / d);
    r.errors.push_back({"R/d vs law at the measured crest", 100 * (Rd - lawAtCrest) / lawAtCrest});
    std::fprintf(stderr, "    run-up R/d %.4f at %.2f s (law %.4f, %d laboratory points mean %.4f); incident crest H/d %.4f\n",
                 Rd, tRunUp, synolakisRunUpLaw(heightRatio), labN, labN ? labSum / labN : NAN, crest / d);
    return r;
}

std::vector<std::pair<double, double>> readKoshizukaOka(const std::string& path) {
    std::vector<std::pair<double, double>> m;
    std::ifstream f(path);
    if (!f) return m;
    std::string line;
    std::getline(f, line), std::getline(f, line);  // two header lines
    double t, x;
    while (f >> t >> x) m.emplace_back(t, x);
    return m;
}

}  // namespace coast::validation
