// sphcore: runs a DualSPHysics case (Case.xml + Case.bi4) and writes DualSPHysics's output files.
#include <cstdio>
#include <filesystem>

#include "../solver/simulation.h"
#include "coast/command_line.h"
#include "coast/error.h"
#include "coast/particle_files.h"

using namespace coast;

namespace {

const char* kHelp =
    "sphcore: weakly compressible SPH solver compatible with DualSPHysics 5.4 files.\n"
    "Usage: sphcore [-cpu|-gpu[:id]] out/Case outdir [options]\n"
    "  out/Case            case written by gencase/GenCase (reads out/Case.xml and out/Case.bi4)\n"
    "  outdir              output folder (Run.out, Run.csv, data/)\n"
    "  -cpu                CPU backend (OpenMP), the default\n"
    "  -gpu[:id]           CUDA backend on device id (default 0)\n"
    "  -dirdataout name    data sub-folder (default data)\n"
    "  -tmax:T             simulated time, overrides TimeMax\n"
    "  -tout:T             output interval, overrides TimeOut\n"
    "  -partbegin:N dir    restart from Part_NNNN.bi4 in dir (or dir/data)\n"
    "  -sv:bi4,csv,vtk     also write data/PartCsv_NNNN.csv and vtks/PartVtk_NNNN.vtk\n"
    "  -cellmode:half|full|third\n"
    "                      neighbour cells of side h, 2h or 2h/3 (default: half on the GPU, full on the CPU)\n"
    "  -cellsplitx:N       cells N times finer along x, the rows' axis (default 1)\n"
    "  -h                  this help\n";

}  // namespace

int main(int argc, char** argv) {
    try {
        CommandLine cl(argc, argv);
        if (cl.has("h") || cl.has("help")) {
            std::fputs(kHelp, stdout);
            return 0;
        }
        cl.checkKnown({"h", "help", "cpu", "gpu", "dirdataout", "tmax", "tout", "partbegin", "sv", "cellmode", "cellsplitx"});
        // -dirdataout and -partbegin take the next word as their value.
        std::vector<std::string> pos;
        sph::RunOptions opt;
        std::string partBeginNum;
        const auto& args = cl.args();
        for (size_t i = 0; i < args.size(); ++i) {
            const CliArg& a = args[i];
            if (!a.isOption) { pos.push_back(a.value); continue; }
            if (a.name == "dirdataout") {
                if (i + 1 >= args.size()) throw UsageError("-dirdataout needs a folder name");
                opt.dataDir = args[++i].raw;
            } else if (a.name == "partbegin") {
                if (!a.hasValue || i + 1 >= args.size()) throw UsageError("-partbegin:N needs a folder after it");
                partBeginNum = a.value;
                std::string dir = args[++i].raw;
                uint32_t n = uint32_t(parseInt(partBeginNum, "-partbegin"));
                std::string f = dir + "/" + partFileName(n);
                if (!std::filesystem::exists(f)) f = dir + "/data/" + partFileName(n);
                if (!std::filesystem::exists(f)) throw UsageError("-partbegin: no " + partFileName(n) + " in " + dir);
                opt.partBegin = f;
            } else if (a.name == "tmax") {
                opt.tmax = parseDouble(a.value, "-tmax");
            } else if (a.name == "tout") {
                opt.tout = parseDouble(a.value, "-tout");
            } else if (a.name == "gpu") {
                opt.gpu = true;
                opt.gpuId = a.hasValue ? int(parseInt(a.value, "-gpu")) : 0;
            } else if (a.name == "cellmode") {
                if (a.value == "half" || a.value == "h") opt.cellReach = 2;
                else if (a.value == "full" || a.value == "2h") opt.cellReach = 1;
                else if (a.value == "third" || a.value == "2h/3") opt.cellReach = 3;
                else throw UsageError("-cellmode: expected half, full or third, not '" + a.value + "'");
            } else if (a.name == "cellsplitx") {
                const long v = parseInt(a.value, "-cellsplitx");
                if (v < 1 || v > 8) throw UsageError("-cellsplitx: expected 1 to 8, not '" + a.value + "'");
                opt.cellSplitX = int(v);
            } else if (a.name == "cpu") {
                opt.gpu = false;
            } else if (a.name == "sv") {
                // A list such as bi4,csv (bi4 is always written: the other tools read it).
                std::string list = a.value + ",";
                for (size_t p = 0, q; (q = list.find(',', p)) != std::string::npos; p = q + 1) {
                    std::string f = list.substr(p, q - p);
                    if (!f.empty() && (f[0] == '+' || f[0] == '-')) f = f.substr(1);
                    if (f == "csv") opt.saveCsv = a.value.find("-csv") == std::string::npos;
                    else if (f == "vtk") opt.saveVtk = a.value.find("-vtk") == std::string::npos;
                    else if (f != "bi4" && f != "none" && !f.empty())
                        throw UsageError("-sv: unknown format '" + f + "' (bi4, csv, vtk)");
                }
            }
        }
        if (pos.size() != 2) throw UsageError("expected the case (out/Case) and the output folder (see -h)");
        opt.casePath = pos[0];
        if (opt.casePath.size() > 4 && opt.casePath.substr(opt.casePath.size() - 4) == ".xml")
            opt.casePath.resize(opt.casePath.size() - 4);
        opt.outDir = pos[1];
        sph::Simulation sim(opt);
        sph::RunSummary s = sim.run();
        return s.unstable ? 2 : 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "sphcore: error: %s\n", e.what());
        return 1;
    }
}
