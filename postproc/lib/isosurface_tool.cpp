#include "isosurface_tool.h"

#include <vtkAppendPolyData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "case_blocks.h"
#include "coast/error.h"
#include "coast/particle_files.h"
#include "free_surface_mesh.h"
#include "kernel_sum_grid.h"
#include "output_set.h"
#include "part_prefetcher.h"
#include "plane_slice.h"
#include "part_series.h"
#include "particle_filter.h"
#include "progress.h"
#include "surface_particle_vars.h"
#include "surface_slice.h"
#include "tool_options.h"
#include "water_elevation.h"
#include "xml_vtk_writer.h"

namespace coast::post {

namespace {

const char* kHelp =
    "isosurface: free-surface mesh of the water per part, from the SPH kernel sum on a grid.\n"
    "Usage: isosurface -dirdata <dir> (-saveiso <file> | -saveslice <file>) [options]\n"
    "  -dirdata <dir>        folder with Part_NNNN.bi4 (and Part_Head.ibi4); -dirin is the same\n"
    "  -filexml <Case.xml>   particle blocks from this Case.xml instead of Part_Head.ibi4\n"
    "  -first:<n> -last:<n>  range of parts (default: all); every part of the range must exist\n"
    "  -saveiso <file>       writes <file>_NNNN.vtk (legacy binary) and <file>_NNNN.vtp with <file>.pvd\n"
    "  -savexml:<0|1>        also write the .vtp files and the .pvd series (default 1)\n"
    "  -isovalue:<x>         kernel sum Σ V_j W at the surface (default 0.5 in 3-D, 0.4 in 2-D, as\n"
    "                        measuretool's -elevation)\n"
    "  -celldp:<k>           grid spacing in dp (default 0.5); or -cell:<m> in metres\n"
    "                        (IsoSurface's -distnode_dp:<k> and -distnode:<m> are the same)\n"
    "  -kernel:<name>        wendland (default) or cubic; h from the Part files\n"
    "  -onlytype:<list>      particles that make the surface (default -all,+fluid); -onlymk:<list>\n"
    "  -onlypos:xmin:ymin:zmin:xmax:ymax:zmax   only particles inside this box\n"
    "  -vars:<list>          what the mesh carries on its vertices: vel, rhop, press, mass, vol interpolated\n"
    "                        (Shepard); idp, type, mk of the vertex's nearest particle (default vel, rhop,\n"
    "                        press)\n"
    "  -saveslice <file>     the lines where the planes cut the surface: <file>_NNNN.vtk (and .vtp,\n"
    "                        <file>.pvd), cell data Slice = the plane's number; in 2-D the surface line itself\n"
    "  -slicevec:px:py:pz:nx:ny:nz    a plane through point p with normal n (several may be given)\n"
    "  -slice3pt:x1:y1:z1:x2:y2:z2:x3:y3:z3   a plane through three points (several may be given)\n"
    "  -slicedata:<mode>     slice vertices' data: interpolate (default, along the cut edge), nearest (the\n"
    "                        edge's nearer end), none\n"
    "  -savefieldslice <file> (ours) the field on each plane, nodes at the grid spacing over the grid's box,\n"
    "                        with KernelSum, Vel, Rhop and Press: <file>_NNNN.vtk (and .vtp, <file>.pvd)\n"
    "  -quiet                no progress lines\n"
    "  -h                    this help\n"
    "Refused by name (exit 2): IsoSurface's -casein, -files, -move, -threads, -onlyposfile, -viscoart, -viscolam,\n"
    "-gravity, -distinter_2h, -distinter, -kclimit, -kcdummy, -kcusedummy, -iso_limits, -isovar, -createdirs,\n"
    "-opt, -ver; -vars' ace, vor.\n";

// IsoSurface options this isosurface does not do: each is an error naming it rather than ignored.
const std::vector<std::string> kUnsupported = {
    "casein", "files", "move", "threads", "onlyposfile", "viscoart", "viscolam", "gravity", "distinter_2h",
    "distinter", "kclimit", "kcdummy", "kcusedummy", "iso_limits", "isovar", "createdirs", "opt", "ver"};

// -vars over IsoSurface's names; ace and vor (derivatives) are refused.
std::vector<std::string> meshVars(const ToolOptions& opt) {
    auto chosen = parseSelection(opt.value("vars").value_or(""),
                                 {"idp", "vel", "rhop", "press", "mass", "vol", "type", "mk", "ace", "vor"},
                                 {"vel", "rhop", "press"}, "-vars");
    for (const auto& v : chosen)
        if (v == "ace" || v == "vor")
            throw UsageError("-vars: " + v + " is not supported by this isosurface (idp, vel, rhop, press, mass, vol, type, mk)");
    return chosen;
}

// Drops the mesh's interpolated arrays that -vars left out.
void keepVars(vtkPolyData* mesh, const std::vector<std::string>& vars) {
    const std::pair<const char*, const char*> arrays[] = {{"vel", "Vel"}, {"rhop", "Rhop"}, {"press", "Press"}};
    for (const auto& [var, name] : arrays)
        if (std::find(vars.begin(), vars.end(), var) == vars.end()) mesh->GetPointData()->RemoveArray(name);
}

// One part of a series of polydata files: <stem>_NNNN.vtk, and .vtp listed for the .pvd.
struct PolySeries {
    std::string stem;
    std::vector<PvdEntry> pvd;
    void write(vtkPolyData* m, uint32_t cpart, double time, bool xml, OutputSet& outputs) {
        const std::string f = partSeriesName(stem, cpart, ".vtk");
        outputs.add(f);
        writePolyDataLegacy(f, m);
        if (!xml) return;
        const std::string x = partSeriesName(stem, cpart, ".vtp");
        outputs.add(x);
        writePolyDataXml(x, m);
        pvd.push_back({time, std::filesystem::path(x).filename().string()});
    }
    void finish(bool xml, OutputSet& outputs) {
        if (stem.empty() || !xml) return;
        outputs.add(stem + ".pvd");
        writePvd(stem + ".pvd", pvd);
    }
};

int run(const ToolOptions& opt) {
    refuseUnsupported(opt, kUnsupported, "isosurface");
    opt.checkKnown({"h", "help", "dirdata", "dirin", "filexml", "first", "last", "saveiso", "savexml", "isovalue",
                    "celldp", "cell", "distnode_dp", "distnode", "kernel", "onlytype", "onlymk", "onlypos", "vars",
                    "saveslice", "slicevec", "slice3pt", "slicedata", "savefieldslice", "quiet"});
    const std::string dirData = opt.has("dirin") ? opt.required("dirin") : opt.required("dirdata");
    PolySeries surface{stripExtension(opt.value("saveiso").value_or(""), ".vtk"), {}};
    PolySeries cuts{stripExtension(opt.value("saveslice").value_or(""), ".vtk"), {}};
    PolySeries fields{stripExtension(opt.value("savefieldslice").value_or(""), ".vtk"), {}};
    if (surface.stem.empty() && cuts.stem.empty() && fields.stem.empty())
        throw UsageError("nothing to do: give -saveiso, -saveslice and/or -savefieldslice");
    const bool xml = opt.value("savexml").value_or("1") != "0";
    const std::optional<std::string> isoText = opt.value("isovalue");
    const double isoGiven = isoText ? parseDouble(*isoText, "-isovalue") : 1;
    if (!(isoGiven > 0)) throw UsageError("-isovalue must be positive");
    const KernelKind kind = parseKernelKind(opt.value("kernel").value_or("wendland"));
    const std::vector<std::string> vars = meshVars(opt);
    ParticleFilter filter;
    filter.setTypes(opt.value("onlytype").value_or("-all,+fluid"));
    if (auto m = opt.value("onlymk")) filter.setMks(parseNumberList(*m, "-onlymk"));
    if (auto b = opt.value("onlypos")) {
        auto v = parseNumbers(*b, 6, "-onlypos");
        filter.setBox({v[0], v[1], v[2]}, {v[3], v[4], v[5]});
    }
    const std::vector<SlicePlane> planes = slicePlanes(opt);
    const SliceData sliceData = parseSliceData(opt.value("slicedata").value_or("interpolate"));
    if (!fields.stem.empty() && planes.empty()) throw UsageError("-savefieldslice needs -slicevec or -slice3pt");
    if (planes.empty() == false && cuts.stem.empty() && fields.stem.empty())
        throw UsageError("-slicevec/-slice3pt define the planes of -saveslice or -savefieldslice: give one");
    if (opt.has("slicedata") && cuts.stem.empty()) throw UsageError("-slicedata is for -saveslice: give it too");
    PartSeries series = PartSeries::scan(dirData);
    std::vector<PartFileRef> parts = series.select(opt.partNumber("first"), opt.partNumber("last"));
    for (const auto& p : parts) PartDataFile::open(p.path);
    PartPrefetcher reader(parts);  // reads part i+1 while part i is written
    const PartSnapshot& first = reader.next();
    const CaseBlocks blocks = CaseBlocks::load(dirData, opt.value("filexml").value_or(""), first.info);
    if ((filter.usesMk() || std::find(vars.begin(), vars.end(), "mk") != vars.end()) && !blocks.hasMk())
        throw UsageError("mk values are unknown: no Part_Head.ibi4 in " + dirData + "; give -filexml Case.xml");
    const bool twoD = first.info.data2d;
    // IsoSurface defines a 2-D run's slice itself (the surface line); 3-D slices need their planes.
    if (!cuts.stem.empty() && !twoD && planes.empty()) throw UsageError("-saveslice needs -slicevec or -slice3pt in 3-D");
    if (!cuts.stem.empty() && twoD && !planes.empty() && fields.stem.empty())
        throw UsageError("in 2-D the slice of -saveslice is the surface line itself: -slicevec/-slice3pt are not used "
                         "by it (leave them out, or give -savefieldslice)");
    const double iso = isoText ? isoGiven : defaultSurfaceKernelSum(twoD);
    double spacing = parseDouble(opt.value("distnode_dp").value_or(opt.value("celldp").value_or("0.5")), "-celldp") *
                     first.info.dp;
    if (auto c = opt.value("distnode")) spacing = parseDouble(*c, "-distnode");
    if (auto c = opt.value("cell")) spacing = parseDouble(*c, "-cell");
    if (!(spacing > 0)) throw UsageError("grid spacing must be positive (is Dp missing from the Part files?)");
    const SphKernel kernel(kind, first.info.h, twoD);
    InterpolationSettings carry;
    carry.kcLimit = 0.05;  // the surface has a kernel sum near 0.5: values there are meaningful
    carry.twoD = twoD;

    for (const PolySeries* s : {&surface, &cuts, &fields})
        if (!s->stem.empty()) createParentDir(s->stem + "_x");
    OutputSet outputs;
    Progress progress("isosurface", parts.size(), opt.has("quiet"));
    std::vector<uint32_t> members;
    std::vector<float> mass;
    for (size_t ip = 0; ip < parts.size(); ++ip) {
        const PartSnapshot& snap = ip == 0 ? first : reader.next();
        filter.select(snap, blocks, members);
        mass.resize(snap.size());
        for (uint32_t i : members)
            mass[i] = static_cast<float>(isBoundary(blocks.typeOf(snap.idp[i])) ? snap.info.massBound : snap.info.massFluid);
        PointInterpolator interp(kernel, carry);
        interp.setParticles(snap, members, mass);
        KernelSumGrid grid = sampleKernelSum(interp, snap.pos, members, spacing, twoD);
        auto mesh = freeSurfaceMesh(grid, iso, interp);
        keepVars(mesh, vars);
        addSurfaceParticleVars(mesh, vars, interp, snap, mass, blocks);
        if (!surface.stem.empty()) surface.write(mesh, snap.cpart, snap.time, xml, outputs);
        if (!cuts.stem.empty()) {
            auto cut = twoD ? sliceOf2DLine(mesh, sliceData) : sliceSurface(mesh, planes, sliceData);
            cuts.write(cut, snap.cpart, snap.time, xml, outputs);
        }
        if (!fields.stem.empty()) {
            std::array<double, 3> hi;
            for (int k = 0; k < 3; ++k) hi[k] = grid.origin[k] + (grid.dims[k] - 1) * grid.spacing;
            vtkNew<vtkAppendPolyData> all;  // one file holds every plane's cut
            for (const SlicePlane& p : planes)
                all->AddInputData(planeSlice(interp, p.point, p.normal, grid.origin, hi, grid.spacing));
            all->Update();
            fields.write(all->GetOutput(), snap.cpart, snap.time, xml, outputs);
        }
        progress.step(ip + 1, partFileName(parts[ip].cpart) + ", " + std::to_string(mesh->GetNumberOfPoints()) +
                                  " surface vertices");
    }
    for (PolySeries* s : {&surface, &cuts, &fields}) s->finish(xml, outputs);
    outputs.keep();
    progress.finish();
    return 0;
}

}  // namespace

int runIsoSurface(const std::vector<std::string>& args) {
    return runTool("isosurface", kHelp, args,
                   {"dirdata", "dirin", "filexml", "saveiso", "saveslice", "savefieldslice"}, run);
}

}  // namespace coast::post
