#include "study_summary.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "coast/atomic_file.h"
#include "gauges.h"
#include "line_chart.h"

namespace coast::study {

namespace fs = std::filesystem;
using post::ChartPanel;
using post::ChartSeries;
using post::chartColour;

namespace {

std::string num(double v, int prec = 6) {
    if (std::isnan(v)) return "";
    std::ostringstream o;
    o.precision(prec);
    o << v;
    return o.str();
}

// Free text in a ';' CSV cell: its own ';' and line breaks become ',' and ' '.
std::string cell(std::string t) {
    for (char& c : t) c = c == ';' ? ',' : (c == '\n' || c == '\r') ? ' ' : c;
    return t;
}

const RunResult* reference(const std::vector<RunResult>& runs, double dp) {
    for (const auto& r : runs)
        if (r.formation.type == FormationType::None && r.dp == dp && r.status == "done") return &r;
    return nullptr;
}

// Time and one column of a ';' CSV with one header line (runup's WetFront.csv).
bool readColumns(const fs::path& p, size_t tCol, size_t vCol, std::vector<double>& t, std::vector<double>& v) {
    std::ifstream f(p);
    std::string line;
    if (!std::getline(f, line)) return false;
    while (std::getline(f, line)) {
        std::vector<std::string> c;
        std::stringstream ss(line);
        std::string w;
        while (std::getline(ss, w, ';')) c.push_back(w);
        if (c.size() <= std::max(tCol, vCol)) continue;
        auto d = [](const std::string& s) { return s.empty() || s == "nan" ? std::nan("") : std::stod(s); };
        t.push_back(d(c[tCol]));
        v.push_back(d(c[vCol]));
    }
    return !t.empty();
}

// The finished runs of each formation done at two dp or more, coarse first (finest last).
std::map<std::string, std::vector<const RunResult*>> doneAtSeveralDp(const std::vector<RunResult>& runs) {
    std::map<std::string, std::vector<const RunResult*>> byName;
    for (const auto& r : runs)
        if (r.status == "done") byName[r.formation.name()].push_back(&r);
    std::erase_if(byName, [](const auto& e) { return e.second.size() < 2; });
    for (auto& [name, v] : byName)
        std::sort(v.begin(), v.end(), [](const RunResult* a, const RunResult* b) { return a->dp > b->dp; });
    return byName;
}

}  // namespace

double reductionPercent(double ref, double v) {
    return std::isfinite(ref) && ref != 0 && std::isfinite(v) ? 100.0 * (ref - v) / ref : std::nan("");
}

void writeSummaryCsv(const std::string& path, const std::vector<RunResult>& runs) {
    size_t ng = 0;
    for (const auto& r : runs) ng = std::max(ng, r.gaugeNames.size());
    std::vector<std::string> gnames;
    for (const auto& r : runs)
        if (r.gaugeNames.size() == ng) { gnames = r.gaugeNames; break; }
    std::vector<std::string> lnames;
    for (const auto& r : runs)
        if (r.levelNames.size() > lnames.size()) lnames = r.levelNames;
    std::string s = "Formation;Type;N;R;SpacingAcross [m];RowSpacing [m];Dp [m];Particles;Fluid;Status;RunUp R [m];"
                    "RunUpHeld [m];Inundation X [m];RunUpSensitivityMin [m];RunUpSensitivityMax [m];"
                    "RunUpSensitivityMinLayer4dp [m];RunUpSensitivityMaxLayer4dp [m];"
                    "ReductionR [%];ReductionRHeld [%];ReductionX [%]";
    for (const auto& g : gnames) s += ";PeakSpeed_" + g + " [m/s]";
    for (const auto& g : gnames) s += ";PeakVx_" + g + " [m/s]";
    for (const auto& g : gnames) s += ";PeakKernelSum_" + g;
    for (const auto& g : lnames) s += ";PeakLevel_" + g + " [m]";
    s += ";MaxFluidInTrees;MaxFluidBelowBed;PenetrationFirst;PartsChecked;Excluded;Steps;SimTime [s];SolverWall [s];PostWall [s];"
         "Segments;WetCriterion;Warnings;Message;Card;Commit\n";
    for (const auto& r : runs) {
        const RunResult* ref = reference(runs, r.dp);
        const bool ok = r.status == "done";
        auto v = [&](double x) { return ok ? num(x) : std::string(); };
        s += r.formation.name() + ";" + r.formation.typeName() + ";" + std::to_string(r.formation.n) + ";" +
             std::to_string(r.formation.r) + ";" + num(r.formation.spacingAcross()) + ";" + num(r.formation.rowSpacing()) +
             ";" + num(r.dp) + ";" + std::to_string(r.particles) + ";" + std::to_string(r.fluid) + ";" + r.status + ";" +
             v(r.runUp) + ";" + v(r.runUpHeld) + ";" + v(r.inundation) + ";" + v(r.runUpSensMin) + ";" + v(r.runUpSensMax) + ";" +
             v(r.runUpSensMin4dp) + ";" + v(r.runUpSensMax4dp);
        for (auto [a, b] : {std::pair{ref ? ref->runUp : NAN, r.runUp}, {ref ? ref->runUpHeld : NAN, r.runUpHeld},
                            {ref ? ref->inundation : NAN, r.inundation}})
            s += ";" + (ok && ref ? num(reductionPercent(a, b), 4) : std::string());
        for (size_t g = 0; g < gnames.size(); ++g) s += ";" + (ok && g < r.gaugePeakSpeed.size() ? num(r.gaugePeakSpeed[g]) : "");
        for (size_t g = 0; g < gnames.size(); ++g) s += ";" + (ok && g < r.gaugePeakVx.size() ? num(r.gaugePeakVx[g]) : "");
        for (size_t g = 0; g < gnames.size(); ++g)
            s += ";" + (ok && g < r.gaugePeakKernelSum.size() ? num(r.gaugePeakKernelSum[g], 3) : "");
        for (size_t g = 0; g < lnames.size(); ++g) s += ";" + (ok && g < r.levelPeak.size() ? num(r.levelPeak[g]) : "");
        s += ";" + (ok ? std::to_string(r.maxFluidInTrees) : "") + ";" + (ok ? std::to_string(r.maxFluidBelowBed) : "") + ";" + cell(r.penetrationFirst) + ";" +
             std::to_string(r.partsChecked) + ";" + std::to_string(r.excluded) + ";" + std::to_string(r.steps) + ";" +
             num(r.simTime) + ";" + num(r.solverSeconds, 5) + ";" + num(r.postSeconds, 4) + ";" + std::to_string(r.segments) +
             ";" + cell(r.wetCriterion) + ";" + cell(r.warnings) + ";" + cell(r.message) + ";" + cell(r.card) + ";" + cell(r.commit) + "\n";
    }
    writeFileAtomic(path, s);
}

bool writeResolutionCsv(const std::string& path, const std::vector<RunResult>& runs) {
    std::string s = "Formation;Dp [m];Particles;RunUp R [m];RunUpHeld [m];Inundation X [m];ReductionR [%];"
                    "ReductionX [%];RunUpChangeToFinest [%];ReductionRChangeToFinest [points];SolverWall [s];Steps;"
                    "ParticleStepsPerSecond;Card\n";
    bool any = false;
    for (const auto& [name, v] : doneAtSeveralDp(runs)) {
        const RunResult* fine = v.back();
        const RunResult* fineRef = reference(runs, fine->dp);
        const double fineRed = fineRef ? reductionPercent(fineRef->runUp, fine->runUp) : std::nan("");
        for (const RunResult* r : v) {
            const RunResult* ref = reference(runs, r->dp);
            const double red = ref ? reductionPercent(ref->runUp, r->runUp) : std::nan("");
            const double rate = r->solverSeconds > 0 ? double(r->particles) * double(r->steps) / r->solverSeconds : std::nan("");
            s += name + ";" + num(r->dp) + ";" + std::to_string(r->particles) + ";" + num(r->runUp) + ";" + num(r->runUpHeld) +
                 ";" + num(r->inundation) + ";" + num(red, 4) + ";" +
                 (ref ? num(reductionPercent(ref->inundation, r->inundation), 4) : "") + ";" +
                 num(std::round(100000.0 * (r->runUp - fine->runUp) / fine->runUp) / 1000 + 0.0, 4) + ";" + num(std::round((red - fineRed) * 1000) / 1000 + 0.0, 4) + ";" +
                 num(r->solverSeconds, 5) + ";" + std::to_string(r->steps) + ";" + num(rate, 4) + ";" + cell(r->card) + "\n";
        }
        any = true;
    }
    if (any) writeFileAtomic(path, s);
    return any;
}

void writeResolutionPlot(const std::string& path, const std::vector<RunResult>& runs) {
    ChartPanel ru{"Run-up R against particle spacing", "dp [m]", "R [m]", {}};
    ChartPanel wall{"Solver wall time against particle spacing", "dp [m]", "solver wall [s]", {}};
    size_t k = 0;
    for (const auto& [name, v] : doneAtSeveralDp(runs)) {
        ChartSeries a{name, {}, {}, chartColour(k)}, w{name, {}, {}, chartColour(k)};
        for (const RunResult* r : v) {
            a.x.push_back(r->dp), a.y.push_back(r->runUp);
            w.x.push_back(r->dp), w.y.push_back(r->solverSeconds);
        }
        ru.series.push_back(a), wall.series.push_back(w);
        ++k;
    }
    if (k) post::writeChartPng(path, {ru, wall});
}

void writeStudyPlots(const std::string& outDir, const std::vector<RunResult>& runs,
                     const std::function<std::string(const RunResult&)>& runFolder) {
    std::map<double, std::vector<const RunResult*>> byDp;
    for (const auto& r : runs)
        if (r.status == "done") byDp[r.dp].push_back(&r);
    for (const auto& [dp, v] : byDp) {
        const std::string tag = "_dp" + num(dp);
        const RunResult* ref = reference(runs, dp);
        // Reduction of R against trees per row, one curve per formation type and row count.
        if (ref) {
            std::map<std::pair<int, int>, ChartSeries> curves;
            for (const RunResult* r : v) {
                if (r->formation.type == FormationType::None) continue;
                auto& c = curves[{int(r->formation.type), r->formation.r}];
                c.name = r->formation.typeName() + ", R = " + std::to_string(r->formation.r);
                c.x.push_back(r->formation.n);
                c.y.push_back(reductionPercent(ref->runUpHeld, r->runUpHeld));
            }
            ChartPanel p{"Run-up reduction against the reference run (dp " + num(dp) + " m)", "trees per row N",
                         "reduction of R [%]", {}};
            size_t k = 0;
            for (auto& [key, c] : curves) c.colour = chartColour(k++), p.series.push_back(c);
            if (!p.series.empty()) post::writeChartPng((fs::path(outDir) / ("reduction_vs_trees" + tag + ".png")).string(), {p});
        }
        // The gauges of the reference run and of the forest run with the most trees.
        const RunResult* forest = nullptr;
        for (const RunResult* r : v)
            if (r->formation.type != FormationType::None && (!forest || r->formation.trees() > forest->formation.trees())) forest = r;
        std::vector<ChartPanel> gp;
        for (const RunResult* r : {ref, forest}) {
            if (!r) continue;
            const fs::path csv = fs::path(runFolder(*r)) / "post" / "gauges_Vel.m.csv";
            if (!fs::exists(csv)) continue;
            const auto m = readMeasureCsv(csv.string());
            ChartPanel p{"Gauge speeds, " + r->formation.name() + " (dp " + num(dp) + " m)", "time [s]", "speed [m/s]", {}};
            for (size_t g = 0; g < m.columns.size(); ++g)
                p.series.push_back({g < r->gaugeNames.size() ? r->gaugeNames[g] : "gauge " + std::to_string(g), m.time,
                                    m.columns[g], chartColour(g), false});
            gp.push_back(p);
        }
        if (!gp.empty()) post::writeChartPng((fs::path(outDir) / ("gauges" + tag + ".png")).string(), gp);
        // Run-up and front position against time, every run of this dp.
        ChartPanel ru{"Run-up (bed elevation of the wet front), dp " + num(dp) + " m", "", "run-up z [m]", {}};
        ChartPanel fx{"Wet front position", "time [s]", "front x [m]", {}};
        size_t k = 0;
        for (const RunResult* r : v) {
            const fs::path csv = fs::path(runFolder(*r)) / "post" / "runup_WetFront.csv";
            ChartSeries a{r->formation.name(), {}, {}, chartColour(k), false}, b = a;
            if (readColumns(csv, 1, 2, a.x, a.y) && readColumns(csv, 1, 6, b.x, b.y)) {
                ru.series.push_back(a), fx.series.push_back(b);
                ++k;
            }
        }
        if (!ru.series.empty()) post::writeChartPng((fs::path(outDir) / ("runup_time" + tag + ".png")).string(), {ru, fx}, 1000, 520);
    }
}

}  // namespace coast::study
