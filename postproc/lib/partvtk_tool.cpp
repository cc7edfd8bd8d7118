#include "partvtk_tool.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <future>

#include "coast/error.h"
#include "coast/legacy_vtk_writer.h"
#include "coast/particle_files.h"
#include "output_set.h"
#include "part_prefetcher.h"
#include "part_series.h"
#include "particle_csv_writer.h"
#include "particle_fields.h"
#include "particle_filter.h"
#include "progress.h"
#include "tool_options.h"
#include "xml_vtk_writer.h"

namespace coast::post {

namespace {

const char* kHelp =
    "partvtk: particle data of a DualSPHysics-format data folder to VTK (legacy .vtk, .vtp + .pvd) and CSV.\n"
    "Usage: partvtk -dirdata <dir> -savevtk <file> [options]\n"
    "  -dirdata <dir>       folder with Part_NNNN.bi4 (and Part_Head.ibi4)\n"
    "  -filexml <Case.xml>  take particle blocks (type, mk) from this Case.xml instead of Part_Head.ibi4\n"
    "  -first:<n> -last:<n> range of parts (default: all); every part of the range must exist\n"
    "  -savevtk <file>      writes <file>_NNNN.vtk (legacy binary, as DualSPHysics's PartVTK), and\n"
    "                       <file>_NNNN.vtp with <file>.pvd (real times) unless -savexml:0\n"
    "  -savecsv <file>      writes <file>_NNNN.csv (one row per particle)\n"
    "  -savexml:<0|1>       also write .vtp files and the .pvd series (default 1)\n"
    "  -onlytype:<list>     e.g. -all,+fluid; names bound, fixed, moving, floating, fluid (default all)\n"
    "  -onlymk:<list>       only these mk values, e.g. 1,10-12\n"
    "  -onlypos:xmin:ymin:zmin:xmax:ymax:zmax   only particles inside this box\n"
    "  -vars:<list>         e.g. -all,+vel,+press; names idp, vel, rhop, mass, press, vol, type, mk\n"
    "                       (default idp, vel, rhop, press, type)\n"
    "  -quiet               no progress lines\n"
    "  -h                   this help\n";

struct PartVtkJob {
    PartSeries series;
    std::vector<PartFileRef> parts;
    std::string dirData, fileXml, vtkStem, csvStem;
    bool xml = true, quiet = false;
    ParticleFilter filter;
    std::vector<std::string> vars;
};

int run(const ToolOptions& opt) {
    opt.checkKnown({"h", "help", "dirdata", "filexml", "first", "last", "savevtk", "savecsv", "savexml", "onlytype",
                    "onlymk", "onlypos", "vars", "quiet"});
    // Everything is checked before anything is written.
    const std::string dirData = opt.required("dirdata");
    const std::string fileXml = opt.value("filexml").value_or("");
    const std::string vtkPath = opt.value("savevtk").value_or(""), csvPath = opt.value("savecsv").value_or("");
    if (vtkPath.empty() && csvPath.empty()) throw UsageError("nothing to do: give -savevtk and/or -savecsv");
    const bool xml = opt.value("savexml").value_or("1") != "0";
    std::vector<std::string> vars = parseSelection(opt.value("vars").value_or(""), particleVarNames(),
                                                   defaultParticleVars(), "-vars");
    ParticleFilter filter;
    if (auto t = opt.value("onlytype")) filter.setTypes(*t);
    if (auto m = opt.value("onlymk")) filter.setMks(parseNumberList(*m, "-onlymk"));
    if (auto b = opt.value("onlypos")) {
        auto v = parseNumbers(*b, 6, "-onlypos");
        filter.setBox({v[0], v[1], v[2]}, {v[3], v[4], v[5]});
    }
    PartSeries series = PartSeries::scan(dirData);
    std::vector<PartFileRef> parts = series.select(opt.partNumber("first"), opt.partNumber("last"));
    for (const auto& p : parts) PartDataFile::open(p.path);  // headers of every part readable
    PartPrefetcher reader(parts);  // reads part i+1 while part i is written
    PartSnapshot& first = reader.next();
    CaseBlocks blocks = CaseBlocks::load(dirData, fileXml, first.info);
    bool wantsMk = std::find(vars.begin(), vars.end(), "mk") != vars.end();
    if ((filter.usesMk() || wantsMk) && !blocks.hasMk())
        throw UsageError("mk values are unknown: no Part_Head.ibi4 in " + dirData + "; give -filexml Case.xml");

    const std::string vtkStem = stripExtension(vtkPath, ".vtk"), csvStem = stripExtension(csvPath, ".csv");
    if (!vtkPath.empty()) createParentDir(vtkPath);
    if (!csvPath.empty()) createParentDir(csvPath);
    OutputSet outputs;
    std::vector<PvdEntry> pvd;
    Progress progress("partvtk", parts.size(), opt.has("quiet"));
    std::vector<uint32_t> keep;
    // The stages overlap: the prefetcher reads part i+1, this thread selects and converts part i, and two
    // writer tasks write part i-1 (.vtk and .csv in one, the .vtp, whose LZ4 compression is the biggest
    // cost, in the other). Two clouds: one being filled while the writers have the other.
    PointCloud clouds[2];
    std::vector<char> swapBuffer;  // the legacy writer's
    VtpCache vtpCache;
    std::future<void> writing;
    std::shared_future<void> writingVtp;  // shared: the other writer task waits on its own copy  // after `outputs`: a failed run waits for them before removing files
    for (size_t i = 0; i < parts.size(); ++i) {
        PartSnapshot& snap = i == 0 ? first : reader.next();
        filter.select(snap, blocks, keep);
        PointCloud& cloud = clouds[i % 2];  // its previous writer finished before part i-1 was handed over
        buildParticleCloudTaking(snap, blocks, keep, vars, cloud);  // snap's arrays are not this part's after
        const double time = snap.time;
        std::vector<std::string> files;  // this part's, in the order written
        std::string vtk, vtp, csv;
        if (!vtkPath.empty()) {
            vtk = partSeriesName(vtkStem, parts[i].cpart, ".vtk");
            files.push_back(vtk);
            if (xml) {
                vtp = partSeriesName(vtkStem, parts[i].cpart, ".vtp");
                files.push_back(vtp);
                pvd.push_back({time, std::filesystem::path(vtp).filename().string()});
            }
        }
        if (!csvPath.empty()) {
            csv = partSeriesName(csvStem, parts[i].cpart, ".csv");
            files.push_back(csv);
        }
        if (writingVtp.valid()) writingVtp.get();  // part i-1 written (its errors surface here)
        if (writing.valid()) writing.get();
        for (const auto& f : files) outputs.add(f);  // removed if the run fails, even half-written ones
        const std::string done = partFileName(parts[i].cpart) + ", " + std::to_string(keep.size()) + " particles";
        writingVtp = {};
        if (!vtp.empty())
            writingVtp = std::async(std::launch::async, [&, vtp, c = &cloud] { writeVtp(vtp, *c, vtpCache); }).share();
        writing = std::async(std::launch::async, [&, vtk, csv, done, i, c = &cloud, vtpDone = writingVtp] {
            if (!vtk.empty()) writeLegacyVtk(vtk, *c, PageCache::Bypass, &swapBuffer);
            if (!csv.empty()) writeParticleCsv(csv, *c);
            if (vtpDone.valid()) vtpDone.wait();  // the part is done when its .vtp is
            progress.step(i + 1, done);
        });
    }
    if (writingVtp.valid()) writingVtp.get();
    if (writing.valid()) writing.get();
    if (!vtkPath.empty() && xml) {
        writePvd(vtkStem + ".pvd", pvd);
        outputs.add(vtkStem + ".pvd");
    }
    outputs.keep();
    progress.finish();
    return 0;
}

}  // namespace

int runPartVtk(const std::vector<std::string>& args) {
    return runTool("partvtk", kHelp, args, {"dirdata", "filexml", "savevtk", "savecsv"}, run);
}

}  // namespace coast::post
