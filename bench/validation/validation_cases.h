#pragma once
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace coast::validation {

// How the runs are made: backend, where their files go.
struct RunSetup {
    bool gpu = false;
    std::string workDir;  // one folder per run below it
};

// One run of a reference case at one dp, with what it measured against its reference.
struct ValidationRun {
    std::string caseName;  // "still water 2-D", "dam break 2-D"
    std::string variant;   // "DBC", "mDBC", or the piston theory of a solitary wave
    std::string description;  // the case and its reference, for the report (markdown)
    double dp = 0;
    size_t particles = 0;
    uint64_t steps = 0;
    double simTime = 0, wallSeconds = 0;
    std::string backend;
    bool stable = true;
    std::string stopReason;
    // Errors in %, by name ("bed pressure", "front RMS", ...), in the order they are reported.
    std::vector<std::pair<std::string, double>> errors;
    double particleStepsPerSecond() const { return wallSeconds > 0 ? double(particles) * double(steps) / wallSeconds : 0; }
    double error(const std::string& name) const;
};

// Still water in a 2-D tank 0.6 m wide, 0.4 m deep, for tmax seconds. Errors: the bed pressure of the column's
// least-squares profile against rho g d; dp/dz against rho g; the bed's first boundary row's pressure against
// rho g (eta - z) there; the largest fluid speed at the end against sqrt(g d) (the spurious motion).
ValidationRun stillWater2D(double dp, double tmax, bool mdbc, const RunSetup& setup);
// The same in 3-D: a tank 0.4 m x 0.4 m with 0.3 m of water, the column 0.1 m from the side walls.
ValidationRun stillWater3D(double dp, double tmax, bool mdbc, const RunSetup& setup);

// Koshizuka & Oka's dam break (2-D, a 1 m x 2 m column in a 5 m tank) to 0.76 s; errors: RMS and largest
// relative error of the front (99.9th percentile of fluid x) over the experiment's 15 times.
// `experiment`: (t, x) pairs, from ../shared/reference/experiments/koshizuka_oka_1996_front.txt.
ValidationRun damBreak2D(double dp, bool mdbc, const std::vector<std::pair<double, double>>& experiment,
                         const RunSetup& setup);

// A solitary wave of height H = heightRatio d made by the piston (DualSPHysics's <piston_solitary>, theory 1
// Rayleigh, 2 Boussinesq (Goring), 3 KdV) in a 2-D flume 0.2 m deep, measured by two in-solver level gauges 10 depths
// apart. Errors against the solitary wave's theory: the crest at the first gauge against H; the crest's change over
// the 10 depths; its celerity against sqrt(g (d + H)); the rms departure of the second gauge's record from
// H2 sech^2(k c (t - t2)), k = sqrt(3 H2 / (4 d^3)), over the crest's |t - t2| < 2 / (k c), in % of H2.
ValidationRun solitaryWave2D(double dp, double heightRatio, int theory, const RunSetup& setup);

// Synolakis's laboratory run-up of solitary waves on a 1:19.85 beach, (H/d, R/d) pairs, from
// ../shared/reference/experiments/synolakis_1987_runup_1to19.85.txt; empty when the file is absent.
std::vector<std::pair<double, double>> readSynolakis(const std::string& path);

// Synolakis's (1987) run-up laws for a solitary wave on a 1:19.85 beach, R/d: the non-breaking law
// 2.831 sqrt(cot beta) (H/d)^(5/4) (linear shallow-water theory) for H/d up to 0.045, where his waves begin to
// break, and beyond it the breaking waves' fit to his laboratory points, 1.109 (H/d)^0.582.
double synolakisRunUpLaw(double heightRatio);

// The run-up of a solitary wave H = heightRatio d (Goring's piston) on a 1:19.85 beach in a 2-D flume d = 0.2 m
// deep, measured from the Part files by the runup tool's wet criterion (MaxRunUpHeld above the still water).
// Errors: the incident crest at a level gauge 2 d before the toe against H; R/d against the mean of the
// laboratory points within 10 % of H/d (`lab`; left out when empty), against the law, and against the law at the
// measured incident crest (the run-up's own error, the wave's loss on the way taken out).
// mdbc: the walls, bed and beach as mDBC (three rows, normals to their surface); the piston stays DBC.
// smoothBeach: the beach's particles in rows along its line instead of GenCase's lattice staircase.
ValidationRun solitaryRunUp2D(double dp, double heightRatio, bool mdbc, bool smoothBeach,
                              const std::vector<std::pair<double, double>>& lab, const RunSetup& setup);

// DualSPHysics's coarse 3-D dam break (the real GenCase's Case.xml + Case.bi4 in `referenceDir`, 17,446 particles,
// dp 0.02) run to 0.3 s, against DualSPHysics 5.4's own run of it there: the 99.9th-percentile front at 0.1, 0.2 and
// 0.3 s and the fluid's kinetic energy at 0.3 s.
ValidationRun damBreak3DAgainstDualSPHysics(const std::string& referenceDir, const RunSetup& setup);

// DualSPHysics's floating-body validation case main_11_CaseFloatingSphereVal2D (the real GenCase's files in
// `caseDir`: a 2-D cylinder of radius R = 1 m, 1.2 times as dense as water, released half submerged after FtPause
// = 1 s in a 10 m wide tank, periodic in x; 227,509 particles, dp 0.025), run to T = t sqrt(g/R) = 8 after the
// release. Errors against the two references the case ships with (Fekken 2004, Moyo & Greenhow 2000): the rms of
// the centre's fall against each's over its T in [0, 7.8], in % of R, and of the fall velocity, in % of sqrt(g R);
// and the fall at T = 7.8 against each's. GPU only in practice (hours on two cores).
ValidationRun floatingCylinder2D(const std::string& caseDir, const RunSetup& setup);

// The experiment's fronts; empty when the file is absent.
std::vector<std::pair<double, double>> readKoshizukaOka(const std::string& path);

}  // namespace coast::validation
