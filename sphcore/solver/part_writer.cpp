#include "part_writer.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "coast/atomic_file.h"
#include "coast/legacy_vtk_writer.h"

namespace coast::sph {

PartWriter::PartWriter(const std::string& dataDir, const LoadedCase& lc, const std::string& appName)
    : dir_(dataDir), lc_(lc) {
    std::filesystem::create_directories(dir_);
    const SimConfig& c = lc.config;
    root_ = lc.root;
    root_.appName = appName;
    root_.runCode = "00000000";
    root_.date = "???";
    root_.mapPosMin = c.mapMin;
    root_.mapPosMax = c.mapMax;
    root_.periMode = periodicMode(c.periodic);
    CellGrid grid = makeSimulationGrid(c);
    root_.periXinc = {grid.tx.x, grid.tx.y, grid.tx.z};
    root_.periYinc = {grid.ty.x, grid.ty.y, grid.ty.z};
    root_.periZinc = {grid.tz.x, grid.tz.y, grid.tz.z};
    root_.axisDiv = 0;
    // The solver stores its constants as float; write what it used.
    root_.h = float(c.h);
    root_.b = float(c.b);
    root_.massBound = float(c.massBound);
    root_.massFluid = float(c.massFluid);
    root_.symmetry = false;
    root_.splitting = false;
    outHead_.appName = appName;
    outHead_.data2d = c.twoD;
    outHead_.mapPosMin = c.mapMin;
    outHead_.mapPosMax = c.mapMax;
    outHead_.rhopMin = float(c.rhoOutMin);
    outHead_.rhopMax = float(c.rhoOutMax);
    outHead_.caseNp = root_.caseNp;
    outHead_.caseNfixed = root_.caseNfixed;
    outHead_.caseNmoving = root_.caseNmoving;
    outHead_.caseNfloat = root_.caseNfloat;
    outHead_.caseNfluid = root_.caseNfluid;
}

void PartWriter::writeHead(uint32_t firstPart) {
    const SimConfig& c = lc_.config;
    PartHead h;
    h.appName = root_.appName;
    h.date = "???";
    h.runCode = "00000000";
    h.caseName = root_.caseName;
    h.data2d = c.twoD;
    h.data2dPosY = c.data2dPosY;
    h.firstPart = firstPart;
    h.casePosMin = root_.casePosMin;
    h.casePosMax = root_.casePosMax;
    h.mapPosMin = c.mapMin;
    h.mapPosMax = c.mapMax;
    h.periMode = root_.periMode;
    h.periXinc = root_.periXinc;
    h.periYinc = root_.periYinc;
    h.periZinc = root_.periZinc;
    h.viscoType = uint32_t(c.visco);
    h.viscoValue = float(c.viscoValue);
    h.viscoBoundFactor = float(c.viscoBoundFactor);
    h.dp = c.dp;
    h.h = float(c.h);
    h.b = float(c.b);
    h.gamma = float(c.gamma);
    h.rhopZero = float(c.rho0);
    h.massBound = float(c.massBound);
    h.massFluid = float(c.massFluid);
    h.gravity = {float(c.gx), float(c.gy), float(c.gz)};
    h.caseNp = root_.caseNp;
    h.caseNfixed = root_.caseNfixed;
    h.caseNmoving = root_.caseNmoving;
    h.caseNfloat = root_.caseNfloat;
    h.caseNfluid = root_.caseNfluid;
    h.blocks = lc_.blocks;
    writePartHead(dir_ + "/Part_Head.ibi4", h);
}

void PartWriter::queueExcluded(uint32_t idp, const Vec3d& p, const Vec3f& v, float rho, OutReason why) {
    pending_.idp.push_back(idp);
    pending_.pos.insert(pending_.pos.end(), {p.x, p.y, p.z});
    pending_.vel.insert(pending_.vel.end(), {v.x, v.y, v.z});
    pending_.rhop.push_back(rho);
    pending_.motive.push_back(uint8_t(why));
}

PartWriter::~PartWriter() {
    if (worker_.joinable()) worker_.join();
}

void PartWriter::finish() {
    if (worker_.joinable()) worker_.join();
    if (error_) {
        std::exception_ptr e = error_;
        error_ = nullptr;
        try {
            std::rethrow_exception(e);
        } catch (const std::exception& x) {
            throw OutputError(std::string("writing the output failed: ") + x.what());
        }
    }
}

void PartWriter::capture(PartJob& job, const ParticleState& s) const {
    const size_t n = s.n;
    job.idp.assign(s.idp.begin(), s.idp.begin() + long(n));
    job.vel.resize(3 * n);
    job.rho.assign(s.rho.begin(), s.rho.begin() + long(n));
    const bool dbl = lc_.config.savePosDouble;
    job.posd.resize(dbl ? 3 * n : 0);
    job.posf.resize(dbl ? 0 : 3 * n);
    Vec3d lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (size_t i = 0; i < n; ++i) {
        const Vec3d& p = s.pos[i];
        if (dbl) { job.posd[3 * i] = p.x; job.posd[3 * i + 1] = p.y; job.posd[3 * i + 2] = p.z; }
        else { job.posf[3 * i] = float(p.x); job.posf[3 * i + 1] = float(p.y); job.posf[3 * i + 2] = float(p.z); }
        job.vel[3 * i] = s.vel[i].x;
        job.vel[3 * i + 1] = s.vel[i].y;
        job.vel[3 * i + 2] = s.vel[i].z;
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    job.st.domainMin = {lo.x, lo.y, lo.z};
    job.st.domainMax = {hi.x, hi.y, hi.z};
}

void PartWriter::writePart(uint32_t cpart, double time, uint32_t step, const ParticleState& s, double dtMean,
                           double dtMin, double dtMax, double wallTime) {
    PartJob& job = spare_;
    capture(job, s);
    job.cpart = cpart;
    PartState& st = job.st;
    st.cpart = cpart;
    st.timeStep = time;
    st.npok = uint32_t(s.n);
    st.nout = excludedSinceLastPart();
    st.step = step;
    st.npTotal = root_.caseNp;
    st.extra.clear();
    auto extraD = [&](const char* name, double v) {
        bi4::Item tmp;
        tmp.set(name, v);
        st.extra.push_back(tmp.values.back());
    };
    extraD("dtmean", dtMean);
    extraD("dtmin", dtMin);
    extraD("dtmax", dtMax);
    job.info = st;
    job.info.runTime = wallTime;
    // The first part creates PartOut_000 (head only when nothing is excluded yet), as the solver does.
    job.touchOut = !pending_.idp.empty() || cpart == lc_.partStart;
    job.out = std::move(pending_);
    job.out.cpart = cpart;
    job.out.timeStep = time;
    pending_ = PartOutRecord{};
    finish();  // the previous part, if still being written
    std::swap(spare_, inFlight_);
    worker_ = std::thread([this] {
        try {
            write(inFlight_);
        } catch (...) {
            error_ = std::current_exception();
        }
    });
}

void PartWriter::write(const PartJob& job) const {
    const bool dbl = lc_.config.savePosDouble;
    writePartDataFile(dir_ + "/" + partFileName(job.cpart), root_, job.st,
                      PartArraysView{job.idp, job.posd, job.posf, job.vel, job.rho}, PageCache::Bypass);
    if (csv_) writeCsv(job);
    if (!vtkDir_.empty()) writeVtk(job);
    PartRootInfo headRoot = root_;
    appendPartInfo(dir_ + "/PartInfo.ibi4", headRoot, job.info);
    if (job.touchOut) {
        std::string path = dir_ + "/" + partOutFileName(0);
        if (!job.out.idp.empty()) appendPartOut(path, outHead_, job.out, dbl);
        else if (!std::filesystem::exists(path)) createPartOut(path, outHead_);
    }
}

void PartWriter::writeVtk(const PartJob& job) const {
    std::filesystem::create_directories(vtkDir_);
    const size_t n = job.idp.size();
    PointCloud cloud;
    cloud.pos.resize(3 * n);
    for (size_t i = 0; i < 3 * n; ++i) cloud.pos[i] = lc_.config.savePosDouble ? float(job.posd[i]) : job.posf[i];
    std::vector<uint8_t> type(n);
    for (size_t i = 0; i < n; ++i) {
        const MkBlock* b = lc_.blocks.findById(job.idp[i]);
        type[i] = uint8_t(b ? b->type : ParticleType::Fluid);
    }
    cloud.fields.push_back({"Idp", "", 1, job.idp});
    cloud.fields.push_back({"Vel", "m/s", 3, job.vel});
    cloud.fields.push_back({"Rho", "kg/m^3", 1, job.rho});
    cloud.fields.push_back({"Type", "", 1, std::move(type)});
    writeLegacyVtk(partSeriesName(vtkDir_ + "/PartVtk", job.cpart, ".vtk"), cloud, PageCache::Bypass);
}

void PartWriter::writeCsv(const PartJob& job) const {
    AtomicFile f(partSeriesName(dir_ + "/PartCsv", job.cpart, ".csv"));
    const bool dbl = lc_.config.savePosDouble;
    f.write("Pos.x [m];Pos.y [m];Pos.z [m];Idp;Vel.x [m/s];Vel.y [m/s];Vel.z [m/s];Rho [kg/m^3];Type;\n");
    char line[256];
    const auto& pd = job.posd;
    const auto& pf = job.posf;
    const auto& v = job.vel;
    for (size_t i = 0; i < job.idp.size(); ++i) {
        const MkBlock* b = lc_.blocks.findById(job.idp[i]);
        unsigned type = b ? unsigned(b->type) : 3u;
        int n = dbl ? std::snprintf(line, sizeof line, "%20.12E;%20.12E;%20.12E;", pd[3 * i], pd[3 * i + 1], pd[3 * i + 2])
                    : std::snprintf(line, sizeof line, "%15.7E;%15.7E;%15.7E;", double(pf[3 * i]), double(pf[3 * i + 1]),
                                    double(pf[3 * i + 2]));
        n += std::snprintf(line + n, sizeof line - size_t(n), "%u;%15.7E;%15.7E;%15.7E;%15.7E;%u;\n", job.idp[i],
                           double(v[3 * i]), double(v[3 * i + 1]), double(v[3 * i + 2]), double(job.rho[i]), type);
        f.write(line, size_t(n));
    }
    f.commit();
}

}  // namespace coast::sph
