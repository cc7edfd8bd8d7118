// validate: the reference cases at several dp (DBC and mDBC; the solitary waves with three piston theories), each
// against its reference, into docs/validation.md
// with error-against-cost plots; --quick is the CI subset (coarser dp, shorter still water) whose pass marks
// make the exit status.
//   validate [--quick] [--gpu] [--only=still,dam,solitary,runup,floating] [--dp=LIST] [--boundary=dbc|mdbc] [--save=FILE.tsv] [--with=FILE.tsv,...] [--work=DIR] [--doc=FILE.md] [--plots=DIR] [--machine=TEXT] [--commit=HASH]
#include <chrono>
#include <functional>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "coast/command_line.h"
#include "coast/error.h"
#include "test_support.h"
#include "validation_cases.h"
#include "validation_report.h"

using namespace coast;
using namespace coast::validation;
namespace fs = std::filesystem;

namespace {

std::string gitHead() {
    std::string cmd = "git -C '" + std::string(COAST_SOURCE_DIR) + "' rev-parse --short=7 HEAD 2>/dev/null";
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return "unknown";
    char b[64] = {};
    const bool ok = std::fgets(b, sizeof b, p) != nullptr;
    pclose(p);
    std::string s = ok ? b : "unknown";
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    return s;
}

// The items of a comma-separated option value, empty ones left out.
std::vector<std::string> commaList(const std::string& v) {
    std::vector<std::string> items;
    for (std::string k; const char ch : v + ",") {
        if (ch != ',') {
            k += ch;
        } else if (!k.empty()) {
            items.push_back(k);
            k.clear();
        }
    }
    return items;
}

std::string today() {
    std::time_t t = std::time(nullptr);
    char b[32];
    std::strftime(b, sizeof b, "%Y-%m-%d", std::gmtime(&t));
    return b;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        CommandLine cl(argc, argv);
        cl.checkKnown({"quick", "gpu", "work", "doc", "plots", "machine", "commit", "only", "dp", "boundary", "save", "with", "help", "h"});
        if (cl.has("help") || cl.has("h")) {
            std::cout << "validate [--quick] [--gpu] [--only=still,dam,solitary,runup,floating] [--dp=LIST] [--boundary=dbc|mdbc] [--save=FILE.tsv] [--with=FILE.tsv,...] [--work=DIR] [--doc=FILE.md] [--plots=DIR] "
                         "[--machine=TEXT] [--commit=HASH]\n";
            return 0;
        }
        for (const char* k : {"work", "doc", "plots", "machine", "commit", "only", "dp", "boundary", "save", "with"})
            if (cl.has(k) && cl.value(k).value_or("").empty())
                throw UsageError(std::string("validate: --") + k + " needs a value (--" + k + "=...)");
        if (!cl.positionals().empty()) throw UsageError("validate: unexpected argument '" + cl.positionals().front() + "'");
        const bool quick = cl.has("quick");
        RunSetup setup;
        setup.gpu = cl.has("gpu");
        setup.workDir = cl.value("work").value_or((fs::path(COAST_BINARY_DIR) / "validation_runs").string());
        const std::string src = COAST_SOURCE_DIR;
        const std::string doc = cl.value("doc").value_or(quick ? setup.workDir + "/validation.md" : src + "/docs/validation.md");
        const std::string plots = cl.value("plots").value_or((fs::path(doc).parent_path() / "validation").string());
        fs::create_directories(setup.workDir);

        const auto experiment = readKoshizukaOka((test::referenceDir() / "experiments" / "koshizuka_oka_1996_front.txt").string());
        // --dp=LIST: these spacings for every case run instead of each case's own (finer ones for the GPU).
        std::vector<double> dpList;
        for (const std::string& k : commaList(cl.value("dp").value_or(""))) {
            char* end = nullptr;
            const double x = std::strtod(k.c_str(), &end);
            if (*end != '\0' || !(x > 0 && x < 1)) throw UsageError("validate: --dp: expected spacings in metres, not '" + k + "'");
            dpList.push_back(x);
        }
        // --boundary=dbc|mdbc: one boundary treatment only (both by default) for the cases run with both.
        const std::string boundary = cl.value("boundary").value_or("both");
        if (boundary != "both" && boundary != "dbc" && boundary != "mdbc")
            throw UsageError("validate: --boundary: expected dbc or mdbc, not '" + boundary + "'");
        std::vector<bool> treatments;
        if (boundary != "mdbc") treatments.push_back(false);
        if (boundary != "dbc") treatments.push_back(true);
        auto dps = [&](std::vector<double> own) { return dpList.empty() ? own : dpList; };
        const std::vector<double> stillDp = dps(quick ? std::vector<double>{0.04, 0.02} : std::vector<double>{0.04, 0.02, 0.01});
        const std::vector<double> damDp = dps(quick ? std::vector<double>{0.05, 0.025} : std::vector<double>{0.05, 0.025, 0.0125});
        const double stillTime = quick ? 5 : 10;
        // --only=still,dam,solitary,runup: a subset of the cases (all by default; none: only the runs of --with).
        const std::string only = cl.value("only").value_or("still,dam,solitary,runup,floating");
        auto wanted = [&](const std::string& k) { return ("," + only + ",").find("," + k + ",") != std::string::npos; };
        for (const std::string& k : commaList(only))
            if (k != "still" && k != "dam" && k != "solitary" && k != "runup" && k != "floating" && k != "none")
                throw UsageError("validate: --only: expected still, dam, solitary, runup, floating or none, not '" + k + "'");
        struct Job {
            std::string label;
            std::function<ValidationRun()> run;
        };
        std::vector<Job> jobs;
        auto dpName = [](double dp) { return std::to_string(dp).substr(0, 6); };
        for (bool mdbc : treatments) {
            const std::string b = mdbc ? "mDBC" : "DBC";
            if (wanted("still"))
                for (double dp : stillDp)
                    jobs.push_back({"still water 2-D " + b + " dp " + dpName(dp), [=, &setup] { return stillWater2D(dp, stillTime, mdbc, setup); }});
            // 3-D still water (the full run only): 0.3 m of water at 7.5 and 15 rows, 2 s.
            if (wanted("still") && !quick)
                for (double dp : dps({0.04, 0.02}))
                    jobs.push_back({"still water 3-D " + b + " dp " + dpName(dp), [=, &setup] { return stillWater3D(dp, 2.0, mdbc, setup); }});
            if (wanted("dam") && !experiment.empty())
                for (double dp : damDp)
                    jobs.push_back({"dam break 2-D " + b + " dp " + dpName(dp), [=, &setup, &experiment] { return damBreak2D(dp, mdbc, experiment, setup); }});
        }
        // DualSPHysics's own coarse 3-D dam break, run from the real GenCase's files, against its run (both runs).
        const fs::path coarse = test::referenceDir().empty() ? fs::path() : test::referenceDir() / "dambreak_coarse";
        if (wanted("dam") && !coarse.empty() && fs::exists(coarse / "CaseDambreakCoarse.bi4") && dpList.empty())
            jobs.push_back({"dam break 3-D against DualSPHysics dp 0.02", [=, &setup] { return damBreak3DAgainstDualSPHysics(coarse.string(), setup); }});
        if (wanted("dam") && experiment.empty()) std::cerr << "validate: ../shared/reference/experiments absent: the dam break is left out\n";
        // The solitary waves (the full run only: minutes each on two cores): H/d 0.1 and 0.3 at 10, 15 and 20
        // particles per depth with Goring's piston, and at 20 per depth the other two piston theories for H/d 0.3.
        if (wanted("solitary") && !quick) {
            for (double ratio : {0.1, 0.3})
                for (double dp : dps({0.02, 0.2 / 15, 0.01}))
                    jobs.push_back({"solitary wave 2-D H/d " + dpName(ratio) + " dp " + dpName(dp), [=, &setup] { return solitaryWave2D(dp, ratio, 2, setup); }});
            for (int theory : {1, 3})
                if (dpList.empty()) jobs.push_back({"solitary wave 2-D H/d 0.3 theory " + std::to_string(theory), [=, &setup] { return solitaryWave2D(0.01, 0.3, theory, setup); }});
        }
        // Synolakis's breaking run-up (H/d 0.3) on the 1:19.85 beach at 10, 15 and 20 particles per depth, DBC and mDBC.
        const auto synolakis = readSynolakis((test::referenceDir() / "experiments" / "synolakis_1987_runup_1to19.85.txt").string());
        if (wanted("runup") && !quick)
            for (bool mdbc : treatments)
                for (double dp : dps({0.02, 0.2 / 15, 0.01}))
                    for (bool smooth : {false, true})
                        jobs.push_back({"solitary run-up 2-D H/d 0.3 " + std::string(mdbc ? "mDBC" : "DBC") +
                                            (smooth ? " smooth beach" : "") + " dp " + dpName(dp),
                                        [=, &setup, &synolakis] { return solitaryRunUp2D(dp, 0.3, mdbc, smooth, synolakis, setup); }});
        // DualSPHysics's falling-cylinder validation case from the real GenCase's files (the full run on the GPU only:
        // 227,509 particles, hours on two cores).
        const fs::path sphere =
            test::referenceDir().empty() ? fs::path() : test::referenceDir() / "gencase_examples" / "main_11_CaseFloatingSphereVal2D";
        if (wanted("floating") && !quick && setup.gpu && dpList.empty() && fs::exists(sphere))
            jobs.push_back({"floating cylinder 2-D dp 0.025", [=, &setup] { return floatingCylinder2D(sphere.string(), setup); }});
        if (wanted("floating") && !setup.gpu && cl.value("only"))
            std::cerr << "validate: the floating cylinder (227,509 particles) runs with --gpu only: left out\n";
        // --with=FILE,...: runs an earlier invocation kept with --save, reported beside this one's.
        std::vector<ValidationRun> runs;
        for (const std::string& file : commaList(cl.value("with").value_or("")))
            for (auto& r : readRunsTsv(file)) runs.push_back(std::move(r));
        const size_t kept = runs.size();
        const std::string save = cl.value("save").value_or("");
        const auto t0 = std::chrono::steady_clock::now();
        for (size_t i = 0; i < jobs.size(); ++i) {
            const Job& j = jobs[i];
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            std::fprintf(stderr, "[%zu/%zu] %s (%.0f s elapsed)\n", i + 1, jobs.size(), j.label.c_str(), elapsed);
            runs.push_back(j.run());
            if (setup.gpu && cl.has("machine")) runs.back().backend = "GPU (" + *cl.value("machine") + ")";
            if (!save.empty()) appendRunTsv(save, runs.back());
            const ValidationRun& r = runs.back();
            std::fprintf(stderr, "    %zu particles, %llu steps, %.1f s:", r.particles, (unsigned long long)r.steps, r.wallSeconds);
            for (const auto& [k, v] : r.errors) std::fprintf(stderr, " %s %+.2f %%;", k.c_str(), v);
            std::fprintf(stderr, "%s\n", r.stable ? "" : (" UNSTABLE: " + r.stopReason).c_str());
        }
        // Pass marks: the tolerances of the solver's own tests and of the experiment comparison.
        const std::vector<PassMark> marks = {
            {"still water 2-D", "", "bed pressure", 0.02, 2, "hydrostatic bed pressure within 2 % at 20 rows of depth or more"},
            {"still water 2-D", "", "dp/dz", 0.02, 1, "the column hydrostatic all the way up"},
            {"still water 2-D", "mDBC", "wall row pressure", 0.02, 1, "mDBC's wall rows carry the pressure of their depth"},
            {"still water 2-D", "", "max speed / sqrt(g d)", 0.02, 1, "at rest: spurious speeds under 1 % of the wave speed"},
            {"dam break 2-D", "", "front max", 0.025, 10, "within 10 % of every measured front at 80 rows of column"},
            {"dam break 3-D against DualSPHysics", "", "front at 0.3 s", 0.02, 1, "the same case, the same model: the front within 1 % of DualSPHysics's"},
            {"dam break 3-D against DualSPHysics", "", "kinetic energy at 0.3 s", 0.02, 3, "and the fluid's kinetic energy within 3 %"},
        };
        char mach[128];
        std::snprintf(mach, sizeof mach, "%s", setup.gpu ? "the GPU" : "the CPU");
        ReportInfo info{std::string("bench/validate") + (quick ? " --quick" : "") + (setup.gpu ? " --gpu" : ""),
                        cl.value("commit").value_or(gitHead()), cl.value("machine").value_or(mach), today()};
        writeReport(doc, plots, info, runs, marks);
        const auto missed = missedMarks(runs, marks);
        const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::fprintf(stderr, "validate: %zu runs in %.0f s (and %zu kept from --with), %zu pass mark(s) missed; report %s\n",
                     runs.size() - kept, total, kept, missed.size(), doc.c_str());
        for (const auto& m : missed) std::fprintf(stderr, "  MISSED %s\n", m.c_str());
        return missed.empty() ? 0 : 1;
    } catch (const UsageError& e) {
        std::cerr << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "validate: " << e.what() << "\n";
        return 1;
    }
}
