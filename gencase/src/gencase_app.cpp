#include "gencase_app.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "tee_stream.h"
#include <optional>
#include <sstream>

#include "case_generator.h"
#include "case_outputs.h"
#include "mk_cells.h"
#include "coast/atomic_file.h"
#include "coast/command_line.h"
#include "coast/error.h"
#include "schema_check.h"

namespace coast::gencase {

namespace fs = std::filesystem;

namespace {

constexpr const char* kAppName = "CoastSPH gencase v0.1.0 (GenCase v5.4 compatible)";

const char* kUsage =
    "Usage: gencase Case_Def[.xml] out/Case [options]\n"
    "  Reads the case definition and writes out/Case.xml and out/Case.bi4.\n"
    "Options:\n"
    "  -save:<list>   files to save: all (the three VTK files and _MkCells.vtk), or +vtkall,+vtkbound,\n"
    "                 +vtkfluid (and -… to drop)\n"
    "  -dp:<value>    distance between particles (replaces the definition's dp)\n"
    "  -evars:N=v:…   values for predefinition variables\n"
    "  -validate[:xsd] check the definition against the schema first (xml_schemas/gencase_def.xsd)\n"
    "  -unsupported:warn  build the case without elements gencase does not support (default: an error)\n"
    "  -h             this help\n";

struct SaveSet {
    bool all = false, bound = false, fluid = false;
    bool mkCells = false;  // _MkCells.vtk: GenCase writes it with -save:all
};

SaveSet parseSave(const std::string& v) {
    SaveSet s;
    std::stringstream ss(v);
    std::string w;
    while (std::getline(ss, w, ',')) {
        bool on = true;
        if (!w.empty() && (w[0] == '+' || w[0] == '-')) { on = w[0] == '+'; w = w.substr(1); }
        if (w == "all") s.all = s.bound = s.fluid = s.mkCells = on;
        else if (w == "vtkall") s.all = on;
        else if (w == "vtkbound") s.bound = on;
        else if (w == "vtkfluid") s.fluid = on;
        else throw UsageError("-save: unknown item '" + w + "' (expected all, vtkall, vtkbound or vtkfluid)");
    }
    return s;
}

std::vector<std::pair<std::string, double>> parseEvars(const std::string& v) {
    std::vector<std::pair<std::string, double>> out;
    std::stringstream ss(v);
    std::string w;
    while (std::getline(ss, w, ':')) {
        size_t eq = w.find('=');
        if (eq == std::string::npos || eq == 0) throw UsageError("-evars: expected Name=value, got '" + w + "'");
        out.emplace_back(w.substr(0, eq), parseDouble(w.substr(eq + 1), "-evars " + w.substr(0, eq)));
    }
    return out;
}

std::string defPath(const std::string& given) {
    if (given.size() >= 4 && given.substr(given.size() - 4) == ".xml") return given;
    if (fs::exists(given + ".xml") || !fs::exists(given)) return given + ".xml";
    return given;
}

std::string nowText() {
    std::time_t t = std::time(nullptr);
    std::tm tm{};
    localtime_r(&t, &tm);
    std::ostringstream s;
    s << std::put_time(&tm, "%d-%m-%Y %H:%M:%S");
    return s.str();
}

// Thousands separators, as GenCase prints counts (17,446).
std::string grouped(uint64_t v) {
    std::string s = std::to_string(v);
    for (int i = static_cast<int>(s.size()) - 3; i > 0; i -= 3) s.insert(static_cast<size_t>(i), ",");
    return s;
}

// mk values as GenCase lists them: 10-11,20.
std::string mkRanges(const std::vector<uint32_t>& mks) {
    std::string out;
    for (size_t i = 0; i < mks.size();) {
        size_t j = i;
        while (j + 1 < mks.size() && mks[j + 1] == mks[j] + 1) ++j;
        out += (out.empty() ? "" : ",") + std::to_string(mks[i]) + (j > i ? "-" + std::to_string(mks[j]) : "");
        i = j + 1;
    }
    return out;
}

// The summary in GenCase's layout: blocks, particles per type with ids and mks, depth, speeds, h.
void printSummary(std::ostream& out, const GeneratedCase& g) {
    const auto& bl = g.particles.blocks;
    out << "\nList of particle blocks:\n";
    for (size_t i = 0; i < bl.blocks().size(); ++i) {
        const auto& b = bl.blocks()[i];
        out << "  block[" << std::setw(3) << i << "] " << std::left << std::setw(8) << particleTypeName(b.type)
            << std::right << " (mk: " << std::setw(3) << b.mk << "): " << std::setw(9) << b.count << "\n";
    }
    out << "\nParticle summary:\n";
    uint64_t nblocks[4] = {};
    for (auto t : {ParticleType::Fixed, ParticleType::Moving, ParticleType::Floating, ParticleType::Fluid}) {
        std::vector<uint32_t> mks;
        uint32_t first = 0;
        for (const auto& b : bl.blocks())
            if (b.type == t) {
                if (mks.empty()) first = b.begin;
                mks.push_back(b.mk);
            }
        nblocks[static_cast<int>(t)] = mks.size();
        std::string name = std::string(particleTypeName(t)) + "..........";
        out << "  " << name.substr(0, 9) << ": " << grouped(bl.count(t));
        if (!mks.empty())
            out << "  id:(" << first << "-" << first + bl.count(t) - 1 << ")   MKs:" << mks.size() << " ("
                << mkRanges(mks) << ")";
        out << "\n";
    }
    const uint64_t nb = bl.total() - bl.count(ParticleType::Fluid);
    out << "\nTotal particles: " << grouped(bl.total()) << " (bound=" << nb << " (fx=" << bl.count(ParticleType::Fixed)
        << " mv=" << bl.count(ParticleType::Moving) << " ft=" << bl.count(ParticleType::Floating)
        << ") fluid=" << bl.count(ParticleType::Fluid) << ")\n";
    out << "Total MK blocks: " << bl.blocks().size() << " (bound=" << nblocks[0] + nblocks[1] + nblocks[2]
        << " (fx=" << nblocks[0] << " mv=" << nblocks[1] << " ft=" << nblocks[2] << ") fluid=" << nblocks[3] << ")\n\n";
    const auto& d = g.derived;
    out << "Maximum depth: " << d.hswl << (d.hswlAuto ? " (automatic)" : "") << "\n";
    out << "Speed of system: " << d.speedSystem << (d.speedSystemAuto ? " (automatic)" : "") << "\n";
    out << "Speed of sound: " << d.cs0 << (d.speedSoundAuto ? " (automatic)" : "") << "\n";
    char coef[96];
    std::snprintf(coef, sizeof coef, "Coefh:%f (hdp:%f)", d.coefh, d.hdp);
    out << coef << "\nh: " << d.h << "  b: " << d.b << "  massbound: " << d.massBound << "  massfluid: " << d.massFluid
        << "\n";
    const auto& mn = g.particles.posMin;
    const auto& mx = g.particles.posMax;
    out << "\nParticle limits:\n";
    for (int a = 0; a < 3; ++a)
        out << "  " << "XYZ"[a] << " range: " << mn[a] << " to " << mx[a] << " [m]\n";
}

int generate(const std::string& defFile, const std::string& outCase, const SaveSet& save, GenerateOptions opt,
             std::ostream& console, std::ostream& err) {
    TeeStream out(console);  // the log, also written to <case>.out as GenCase does
    auto t0 = std::chrono::steady_clock::now();
    const std::string caseName = fs::path(outCase).filename().string();
    if (caseName.empty()) throw UsageError("the output case name is empty: " + outCase);
    opt.appName = kAppName;
    opt.date = nowText();
    auto run = generateCase(defFile, caseName, opt, out);
    const GeneratedCase& g = run->generated;
    for (const auto& w : run->def->reader().warnings()) {
        err << "*** Warning: " << w << "\n";
        out.copy("*** Warning: " + w + "\n");
    }
    printSummary(out, g);

    const std::vector<MkCellQuad> mkCells = save.mkCells ? mkCellQuads(g) : std::vector<MkCellQuad>{};
    // Everything is computed; only now does anything reach the disk.
    fs::path prefix(outCase);
    if (!prefix.parent_path().empty()) fs::create_directories(prefix.parent_path());
    auto outFile = [&](const std::string& suffix) { return outCase + suffix; };
    for (const auto& f : g.shapeFiles) writeShapeVtk((prefix.parent_path() / f.name).string(), f.shapes);
    if (save.mkCells) {
        writeMkCellsVtk(outFile("_MkCells.vtk"), mkCells);
        out << outFile("_MkCells.vtk") << "  (shapes:" << mkCells.size() << ", points:" << 4 * mkCells.size() << ")\n";
    }
    writeCaseBi4(outFile(".bi4"), g);
    if (save.all) writeParticleVtk(outFile("_All.vtk"), g, VtkSelection::All);
    if (save.bound) writeParticleVtk(outFile("_Bound.vtk"), g, VtkSelection::Bound);
    if (save.fluid) writeParticleVtk(outFile("_Fluid.vtk"), g, VtkSelection::Fluid);
    writeFileAtomic(outFile(".xml"), run->caseXmlText);
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out << "Files: " << outFile(".xml") << ", " << outFile(".bi4") << ", " << outFile(".out") << "\n"
        << "Time of execution: " << secs << " s\n";
    out.flush();
    writeFileAtomic(outFile(".out"), out.text());
    return 0;
}

}  // namespace

int runGenCase(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    try {
        CommandLine cl(args);
        if (cl.has("h") || cl.has("help") || cl.has("?")) {
            out << kUsage;
            return 0;
        }
        cl.checkKnown({"save", "dp", "evars", "validate", "unsupported", "h", "help"});
        auto pos = cl.positionals();
        if (pos.size() != 2) throw UsageError("expected the definition file and the output case, got " +
                                              std::to_string(pos.size()) + " name(s)\n" + kUsage);
        SaveSet save;
        if (auto v = cl.value("save")) save = parseSave(*v);
        std::optional<double> dp;
        if (auto v = cl.value("dp")) {
            dp = parseDouble(*v, "-dp");
            if (!(*dp > 0)) throw UsageError("-dp must be positive");
        }
        std::vector<std::pair<std::string, double>> evars;
        if (auto v = cl.value("evars")) evars = parseEvars(*v);
        const std::string def = defPath(pos[0]);
        if (cl.has("validate")) {
            auto xsd = cl.value("validate");
            auto problems = schemaViolations(def, xsd && !xsd->empty() ? *xsd : defaultSchemaPath());
            if (!problems.empty()) {
                for (const auto& p : problems) err << "gencase: schema: " << p << "\n";
                err << "gencase: error: " << def << " does not follow the schema (" << problems.size()
                    << " problem(s))\n";
                return 1;
            }
        }
        GenerateOptions opt;
        opt.dp = dp;
        opt.evars = evars;
        if (auto u = cl.value("unsupported")) {
            if (*u != "warn" && *u != "error") throw UsageError("-unsupported: expected warn or error, got '" + *u + "'");
            opt.unsupportedAsWarnings = *u == "warn";
        }
        return generate(def, pos[1], save, opt, out, err);
    } catch (const UsageError& e) {
        err << "gencase: " << e.what() << "\n";
        return 2;
    } catch (const FormatError& e) {
        err << "gencase: error: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        err << "gencase: error: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace coast::gencase
