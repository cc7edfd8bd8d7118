#include "simulation.h"

#include <chrono>
#include <ctime>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <omp.h>
#include <sstream>

#include "../physics/time_step.h"
#include "coast/atomic_file.h"
#include "cpu_backend.h"
#include "run_parts_csv.h"
#include "run_summary_csv.h"
#include "gpu_backend_factory.h"
#include "coast/error.h"

namespace coast::sph {

namespace {

const char* kAppName = "CoastSPH sphcore v0.1 (CPU)";

const char* cellModeName(int reach) { return reach == 1 ? "full" : (reach == 2 ? "half" : "third"); }
std::string kernelName(KernelKind k) { return k == KernelKind::CubicSpline ? "CubicSpline" : "Wendland"; }
std::string viscoName(ViscoKind v) {
    return v == ViscoKind::Artificial ? "Artificial" : v == ViscoKind::Laminar ? "Laminar" : "Laminar+SPS";
}
std::string diffusionName(DiffusionKind d) {
    switch (d) {
        case DiffusionKind::None: return "None";
        case DiffusionKind::Molteni: return "Molteni";
        case DiffusionKind::Fourtakas: return "Fourtakas et al 2019 (inner)";
        case DiffusionKind::FourtakasFull: return "Fourtakas et al 2019 (full)";
    }
    return "?";
}

}  // namespace

Simulation::Simulation(RunOptions opt)
    : opt_(std::move(opt)), lc_(loadCase(opt_.casePath, opt_.partBegin)), s_(lc_.state), c_(lc_.config) {
    if (opt_.tmax > 0) c_.timeMax = opt_.tmax;
    if (opt_.tout > 0) c_.timeOut = opt_.tout;
    // Cells of h suit the GPU (fewer candidates per lane), cells of 2h the CPU (fewer rows per particle).
    c_.cellReach = opt_.cellReach > 0 ? opt_.cellReach : (opt_.gpu ? 2 : 1);
    c_.cellSplitX = opt_.cellSplitX > 0 ? opt_.cellSplitX : 1;
    checkTimes();
    if (opt_.ompThreads > 0) omp_set_num_threads(opt_.ompThreads);
    // The backend first: a device that does not work must leave no Run.out or data/ behind.
    if (opt_.gpu) backend_ = makeGpuBackend(c_, s_, opt_.gpuId);
    else backend_ = std::make_unique<CpuBackend>(c_, s_);
    std::filesystem::create_directories(opt_.outDir);
    log_ = std::make_unique<RunLog>(opt_.outDir + "/Run.out");
    std::string dataDir = opt_.dataDir.empty() || opt_.dataDir[0] == '/' ? opt_.dataDir : opt_.outDir + "/" + opt_.dataDir;
    writer_ = std::make_unique<PartWriter>(dataDir, lc_, kAppName);
    writer_->enableCsv(opt_.saveCsv);
    if (!lc_.floating.empty()) {
        const FloatingBody& b0 = lc_.floating.bodies().front();
        floatWriter_ = std::make_unique<FloatingInfoWriter>(opt_.outDir, dataDir, c_.timeOut, b0.mk - b0.mkbound, kAppName);
    }
    if (opt_.saveVtk) writer_->enableVtk(opt_.outDir + "/vtks");
    time_ = lc_.timeStart;
    stepCount_ = lc_.stepStart;
    if (lc_.motion.hasAwas()) lc_.motion.locatePaddles(s_, time_, c_.mapMin[2], c_.mapMax[2]);
    lc_.gauges.resolveTimes(c_.timeOut);
}

std::string Simulation::configurationText() const {
    // DualSPHysics's form: "Case - 3D - DBC - Verlet - (40) - CubicSpline - Visco_Artificial(0.1b1) - DDT2(0.1) - ..."
    char visco[96], ddt[64], rho[64];
    std::snprintf(visco, sizeof visco, "Visco_%s(%gb%g)",
                  c_.visco == ViscoKind::Artificial ? "Artificial" : c_.visco == ViscoKind::Laminar ? "Laminar" : "LaminarSPS",
                  c_.viscoValue, c_.viscoBoundFactor);
    std::snprintf(ddt, sizeof ddt, "DDT%d(%g)", static_cast<int>(c_.diffusion), c_.diffusionValue);
    std::snprintf(rho, sizeof rho, "RhopOut(%g-%g)", c_.rhoOutMin, c_.rhoOutMax);
    std::string t = c_.caseName + (c_.twoD ? " - 2D" : " - 3D") + " - DBC - ";
    t += c_.step == StepKind::Verlet ? "Verlet - (" + std::to_string(c_.verletSteps) + ")" : std::string("Symplectic");
    t += " - " + kernelName(c_.kernel) + " - " + visco;
    if (c_.diffusion != DiffusionKind::None) t += std::string(" - ") + ddt;
    return t + " - " + rho;
}

void Simulation::checkTimes() const {
    const std::string xml = opt_.casePath + ".xml";
    if (!(c_.timeOut > 0) || !std::isfinite(c_.timeOut))
        throw FormatError(xml, "<parameter key=\"TimeOut\">", "TimeOut must be a time in seconds above zero");
    if (!std::isfinite(c_.timeMax) || c_.timeMax <= lc_.timeStart) {
        std::ostringstream m;
        m << "the run would end at t=" << c_.timeMax << " s, not after its start at t=" << lc_.timeStart << " s";
        if (opt_.tmax > 0) throw UsageError("-tmax:" + std::to_string(opt_.tmax) + ": " + m.str());
        throw FormatError(xml, "<parameter key=\"TimeMax\">", "TimeMax: " + m.str());
    }
    if (lc_.motion.hasAwas() && lc_.timeStart > 0) {
        std::ostringstream m;
        m << "a restart (at t=" << lc_.timeStart << " s) of a case with AWAS is not supported: the paddle's absorption "
          << "correction and its gauge's still-water offset are not kept in the Part files; run it from the start";
        throw FormatError(xml, "<awas_zsurf>", m.str());
    }
}

void Simulation::excludeParticles(double time) {
    const ExclusionLimits limits = exclusionLimits(c_);
    // Boundary particles never leave: a boundary out of range means the run is broken.
    for (size_t i = 0; i < s_.nBound; ++i)
        if (exclusionOf(limits, s_.pos[i], s_.rho[i], true) == Exclusion::BrokenBoundary) {
            std::ostringstream m;
            m << "unstable at t=" << time << " s (step " << stepCount_ << "): boundary particle id " << s_.idp[i]
              << " at (" << s_.pos[i].x << ", " << s_.pos[i].y << ", " << s_.pos[i].z << ") has density " << s_.rho[i];
            throw std::runtime_error(m.str());
        }
    size_t w = s_.nBound;
    size_t nan = 0, excludedHere = 0;
    std::ostringstream nanReport, outReport;
    for (size_t i = s_.nBound; i < s_.n; ++i) {
        const Vec3d& p = s_.pos[i];
        const Exclusion e = exclusionOf(limits, p, s_.rho[i], false);
        if (e == Exclusion::NotFinite) {
            if (nan < 5)
                nanReport << "\n  particle id " << s_.idp[i] << " at (" << s_.posPre[i].x << ", " << s_.posPre[i].y << ", "
                          << s_.posPre[i].z << ") before the step, density " << s_.rhoPre[i];
            ++nan;
            continue;
        }
        if (e != Exclusion::Kept) {
            const OutReason why = e == Exclusion::Position ? OutReason::Position : OutReason::Density;
            writer_->queueExcluded(s_.idp[i], p, s_.vel[i], s_.rho[i], why);
            ++excludedTotal_;
            excludedByDensity_ += why == OutReason::Density;
            if (++excludedHere <= 5)
                outReport << "\n  particle id " << s_.idp[i] << " at (" << p.x << ", " << p.y << ", " << p.z
                          << ") density " << s_.rho[i] << (why == OutReason::Position ? ": left the domain" : ": density out of range");
            continue;
        }
        if (w != i) {
            s_.idp[w] = s_.idp[i]; s_.pos[w] = s_.pos[i]; s_.vel[w] = s_.vel[i]; s_.velPre[w] = s_.velPre[i];
            s_.rho[w] = s_.rho[i]; s_.rhoPre[w] = s_.rhoPre[i]; s_.posPre[w] = s_.posPre[i];
        }
        ++w;
    }
    if (nan) {
        std::ostringstream m;
        m << "unstable at t=" << time << " s (step " << stepCount_ << "): " << nan
          << " fluid particle(s) got a non-finite position or density" << nanReport.str();
        throw std::runtime_error(m.str());
    }
    s_.n = w;
    if (excludedHere && log_) {
        // As DualSPHysics's WrnPartsOut: say which particles left, a few per step.
        log_->warning(std::to_string(excludedHere) + " particle(s) excluded at t=" + std::to_string(time) + " s" +
                      outReport.str());
    }
    double fluidLeft = lc_.root.caseNfluid ? double(s_.nFluid()) / double(lc_.root.caseNfluid) : 1;
    if (c_.minFluidStop > 0 && fluidLeft < c_.minFluidStop) {
        std::ostringstream m;
        m << "stopped at t=" << time << " s (step " << stepCount_ << "): fluid fraction " << fluidLeft
          << " below MinFluidStop " << c_.minFluidStop << "; " << excludedHere << " particle(s) excluded in this step"
          << outReport.str();
        throw std::runtime_error(m.str());
    }
}

RunSummary Simulation::run() {
    using clock = std::chrono::steady_clock;
    auto t0 = clock::now();
    RunLog& L = *log_;
    const std::string writerRunCode = "00000000";  // the run code of the Part files we write
    const size_t particlesAtStart = s_.n;
    std::string startDate(32, '\0');
    {
        const std::time_t now = std::time(nullptr);
        std::tm tmNow{};
        localtime_r(&now, &tmNow);
        startDate.resize(std::strftime(startDate.data(), startDate.size(), "%d-%m-%Y %H:%M:%S", &tmNow));
    }
    L.line(kAppName);
    L.printf("Case: %s  (%s)", opt_.casePath.c_str(), c_.twoD ? "2-D" : "3-D");
    L.printf("Particles: %zu (boundary %zu, fluid %zu)", s_.n, s_.nBound, s_.nFluid());
    L.printf("Kernel=%s  Viscosity=%s(%g, bound factor %g)  DensityDiffusion=%s(%g)  Step=%s%s  Shepard=%d",
             kernelName(c_.kernel).c_str(), viscoName(c_.visco).c_str(), c_.viscoValue, c_.viscoBoundFactor,
             diffusionName(c_.diffusion).c_str(), c_.diffusionValue, c_.step == StepKind::Verlet ? "Verlet" : "Symplectic",
             c_.step == StepKind::Verlet ? ("(" + std::to_string(c_.verletSteps) + ")").c_str() : "", c_.shepardSteps);
    L.printf("Dp=%g  H=%.9g  B=%.9g  Cs0=%.9g  DtIni=%.6g  DtMin=%.6g  CFL=%g", c_.dp, c_.h, c_.b, c_.cs0, c_.dtIni,
             c_.dtMin, c_.cfl);
    const std::string splitX = c_.cellSplitX > 1 ? ", " + std::to_string(c_.cellSplitX) + " times finer along x" : "";
    L.printf("Domain: (%g, %g, %g) - (%g, %g, %g)  cell size %s (-cellmode:%s)%s", c_.mapMin[0], c_.mapMin[1],
             c_.mapMin[2], c_.mapMax[0], c_.mapMax[1], c_.mapMax[2],
             c_.cellReach == 1 ? "2h" : (c_.cellReach == 2 ? "h" : "2h/3"), cellModeName(c_.cellReach), splitX.c_str());
    L.printf("Backend: %s  memory per particle %zu bytes, cells %.1f MB", backend_->name(), backend_->bytesPerParticle(),
             double(backend_->bytesForCells()) / 1e6);
    if (!opt_.gpu) {
        const char* wait = std::getenv("OMP_WAIT_POLICY");
        L.printf("OpenMP: %d thread(s)%s, wait policy %s", omp_get_max_threads(),
                 opt_.ompThreads > 0 ? " (-ompthreads)" : "", wait ? wait : "OpenMP's default (spin, then sleep)");
    }
    L.printf("TimeMax=%g  TimeOut=%g", c_.timeMax, c_.timeOut);
    for (const auto& m : lc_.motion.describe()) L.line("Motion: " + m);
    for (const auto& f : lc_.motion.savePaddleMotion(opt_.outDir, c_.timeMax)) L.line("Paddle motion: " + f);
    const BoundaryMotion::ColumnSampler columnSampler = [&](const SurfaceColumn& col, std::vector<double>& sums) {
        backend_->columnKernelSums(col, sums);
    };
    for (const auto& g : lc_.gauges.describe()) L.line("Gauge: " + g);
    for (const auto& f : lc_.floating.describe()) L.line("Floating: " + f);
    for (const auto& d : describeDampingZones(lc_.damping)) L.line("Damping: " + d);
    if (!lc_.gauges.empty()) lc_.gauges.update(time_, *backend_);
    if (lc_.motion.hasAwas()) {
        lc_.motion.calibrateGauges(columnSampler);
        for (const auto& a : lc_.motion.describeAwas()) L.line("Motion: " + a);
    }
    for (const auto& w : c_.warnings) L.warning(w);

    uint32_t part = lc_.partStart;
    writer_->writeHead(part);
    if (opt_.partBegin.empty()) writer_->writePart(part, time_, uint32_t(stepCount_), s_, 0, 0, 0, 0);
    if (floatWriter_) floatWriter_->addPart(part, time_, uint32_t(stepCount_), lc_.floating);
    // -svres: RunPARTs.csv beside Run.csv, a row per part written (the first one too).
    std::unique_ptr<RunPartsCsv> partsCsv;
    RunPartRow pr;
    auto partRow = [&](double partSeconds, double loopSeconds, uint64_t steps, uint64_t clamped, uint32_t nout) {
        pr.part = part, pr.time = time_, pr.partRuntime = partSeconds, pr.simRuntime = loopSeconds;
        pr.steps = steps, pr.dtsClamped = clamped, pr.np = s_.n, pr.nbound = s_.nBound, pr.nfluid = s_.nFluid();
        pr.nout = nout;
        partsCsv->add(pr);
    };
    if (opt_.saveRes) {
        partsCsv = std::make_unique<RunPartsCsv>(opt_.outDir + "/RunPARTs.csv");
        partRow(0, 0, 0, 0, 0);
    }
    size_t outPosBefore = excludedTotal_ - excludedByDensity_, outRhoBefore = excludedByDensity_;
    uint64_t stepsBefore = stepCount_, clampedBefore = 0;
    auto partStartClock = clock::now();
    L.printf("Part_%04u  t=%-10.6f steps %-8llu particles %zu", part, time_, (unsigned long long)stepCount_, s_.n);
    // Output instants are multiples of TimeOut, also after a restart.
    double nextOut = c_.timeOut * (std::floor(time_ / c_.timeOut + 1e-9) + 1);
    double dtSum = 0, dtLo = 1e30, dtHi = 0;
    uint64_t dtCount = 0, dtClamped = 0;
    RunSummary sum;
    TimeStepLimits lim{c_.h, c_.cs0, c_.cfl, c_.dtMin};
    const double simStart = time_;
    auto loopStart = clock::now();
    // Particles out are excluded where they are found; the stresses of laminar+SPS are then formed afresh, so
    // that both backends agree whether the check ran at the end of a step or at the next evaluation.
    const bool floating = !lc_.floating.empty();
    auto takeBodySums = [&] {
        backend_->floatingSums(lc_.floating.centres(), bodySums_);
        lc_.floating.setSums(bodySums_);
    };
    auto exclude = [&] {
        const size_t before = s_.n;
        excludeParticles(time_);
        if (s_.n != before) {
            backend_->fromHost();
            backend_->refreshTurbulence();
        }
        return s_.n != before;
    };
    try {
        while (time_ < c_.timeMax - 1e-12) {
            ForceStats st = backend_->computeForces();
            if (st.exclusionsPending) {
                if (!exclude())
                    throw std::runtime_error("internal error: the backend flagged particles that the exclusion check keeps");
                st = backend_->computeForces();
            }
            if (floating) takeBodySums();
            double vmax = backend_->maxSpeed(c_.dtAllParticles);
            double dt = c_.dtFixed > 0 ? c_.dtFixed : variableTimeStep(lim, st.maxAce, vmax, st.maxViscDt);
            if (dt <= c_.dtMin && c_.dtFixed <= 0) ++dtClamped;
            if (!lc_.motion.empty()) {
                if (lc_.motion.hasAwas()) lc_.motion.absorb(time_, dt, columnSampler);
                lc_.motion.step(time_, dt, motionSteps_);
                backend_->moveBoundaries(motionSteps_);
            }
            if (c_.step == StepKind::Verlet) {
                bool euler = eulerNext_ || ++verletCount_ >= c_.verletSteps || c_.verletSteps == 0;
                if (euler) verletCount_ = 0;
                eulerNext_ = false;
                if (floating) {
                    lc_.floating.verletStep(time_, dt, floatSteps_);
                    backend_->moveBoundaries(floatSteps_);
                }
                backend_->verlet(dt, euler);
            } else {
                backend_->symplecticPredict(dt);
                if (floating) {
                    lc_.floating.symplecticPredict(time_, dt, floatSteps_);
                    backend_->moveBoundaries(floatSteps_);
                }
                backend_->halfStepForces();
                if (floating) {
                    takeBodySums();
                    lc_.floating.symplecticCorrect(time_, dt, floatSteps_);
                    backend_->moveBoundaries(floatSteps_);
                }
                backend_->symplecticCorrect(dt);
            }
            if (!lc_.damping.empty()) backend_->damp(lc_.damping, dt);
            time_ += dt;
            ++stepCount_;
            dtSum += dt;
            ++dtCount;
            dtLo = std::min(dtLo, dt);
            dtHi = std::max(dtHi, dt);
            if (c_.shepardSteps > 0 && stepCount_ % uint64_t(c_.shepardSteps) == 0) backend_->shepard();
            // A Part file must not hold particles out: before an output the check is made now.
            const bool outputDue = time_ >= nextOut - 1e-12 || time_ >= c_.timeMax - 1e-12;
            if (backend_->flagExclusions(!outputDue)) exclude();
            if (!lc_.gauges.empty()) lc_.gauges.update(time_, *backend_);
            if (outputDue) {
                ++part;
                double wall = std::chrono::duration<double>(clock::now() - t0).count();
                uint32_t nout = writer_->excludedSinceLastPart();
                if (lc_.motion.hasAwas()) lc_.motion.saveAwasRows(time_, opt_.outDir, columnSampler);
                if (!lc_.gauges.empty()) lc_.gauges.save(opt_.outDir);
                backend_->toHostForOutput();
                writer_->writePart(part, time_, uint32_t(stepCount_), s_, dtSum / double(dtCount), dtLo, dtHi, wall);
                if (floatWriter_) floatWriter_->addPart(part, time_, uint32_t(stepCount_), lc_.floating);
                double done = (time_ - simStart) / std::max(c_.timeMax - simStart, 1e-30);
                // The last step may pass TimeMax: no time is left then, never a negative one.
                double eta = done > 0 ? std::max(0.0, wall * (1 - done) / done) : 0;
                L.printf("Part_%04u  t=%-10.6f steps %-8llu particles %-9zu out %-6u dt %.3e  wall %.1fs  ETA %.1fs", part,
                         time_, (unsigned long long)stepCount_, s_.n, nout, dtSum / double(dtCount), wall, eta);
                if (partsCsv) {
                    pr.dtMin = dtLo, pr.dtMax = dtHi;
                    pr.noutPos = (excludedTotal_ - excludedByDensity_) - outPosBefore;
                    pr.noutRho = excludedByDensity_ - outRhoBefore;
                    const auto now = clock::now();
                    partRow(std::chrono::duration<double>(now - partStartClock).count(),
                            std::chrono::duration<double>(now - loopStart).count(), stepCount_ - stepsBefore,
                            dtClamped - clampedBefore, nout);
                    partStartClock = now;
                }
                outPosBefore = excludedTotal_ - excludedByDensity_, outRhoBefore = excludedByDensity_;
                stepsBefore = stepCount_, clampedBefore = dtClamped;
                while (nextOut <= time_ + 1e-12) nextOut += c_.timeOut;
                eulerNext_ = true;
                backend_->refreshTurbulence();
                dtSum = 0; dtCount = 0; dtLo = 1e30; dtHi = 0;
            }
        }
    } catch (const std::runtime_error& e) {
        if (dynamic_cast<const FormatError*>(&e) || dynamic_cast<const OutputError*>(&e)) throw;
        sum.unstable = true;
        sum.stopReason = e.what();
        L.line(std::string("*** RUN STOPPED: ") + e.what());
        // Keep the last state for inspection, as a Part file after the last good one.
        backend_->toHost();
        writer_->writePart(++part, time_, uint32_t(stepCount_), s_, 0, 0, 0, 0);
        L.printf("Last state saved as Part_%04u", part);
    }
    writer_->finish();
    if (!lc_.gauges.empty()) lc_.gauges.save(opt_.outDir);  // the rows since the last Part too
    if (partsCsv) partsCsv->finish();
    double loopSeconds = std::chrono::duration<double>(clock::now() - loopStart).count();
    sum.steps = stepCount_ - lc_.stepStart;
    sum.parts = part - lc_.partStart + (opt_.partBegin.empty() ? 1 : 0);
    sum.excluded = excludedTotal_;
    sum.simTime = time_;
    sum.particles = s_.n;
    sum.wallSeconds = std::chrono::duration<double>(clock::now() - t0).count();
    L.line("[Simulation finished]");
    L.printf("Steps of simulation..............: %llu", (unsigned long long)sum.steps);
    L.printf("Simulated time...................: %.6f s", sum.simTime);
    L.printf("Excluded particles...............: %zu", sum.excluded);
    L.printf("DTs adjusted to DtMin............: %llu", (unsigned long long)dtClamped);
    L.printf("Total runtime....................: %.3f s", sum.wallSeconds);
    L.printf("Simulation runtime...............: %.3f s (the time loop, as DualSPHysics reports it)", loopSeconds);
    L.printf("Time per step....................: %.4f ms", sum.steps ? 1e3 * loopSeconds / double(sum.steps) : 0.0);
    L.printf("Particle-steps per second........: %.3e",
             loopSeconds > 0 ? double(lc_.root.caseNp) * double(sum.steps) / loopSeconds : 0.0);
    if (opt_.saveRes) {
        RunCsvRow r;
        r.runName = c_.caseName;
        r.versionInfo = writerRunCode + "-" + kAppName;
        r.dateTime = startDate;
        r.np = lc_.root.caseNp;
        r.tSimul = loopSeconds;
        r.tTotal = sum.wallSeconds;
        r.steps = sum.steps;
        r.physicalTime = sum.simTime;
        r.span = sum.simTime - lc_.timeStart;
        r.partFiles = sum.parts;
        r.partsOut = sum.excluded;
        r.partsOutRho = excludedByDensity_;
        r.maxParticles = particlesAtStart;  // particles only leave during a run
        r.hardware = opt_.gpu ? backend_->name() : "CPU";
        r.runMode = std::string("Cells") + (c_.cellReach == 1 ? "Full" : c_.cellReach == 2 ? "Half" : "Third") +
                    (opt_.gpu ? " - GPU:" + std::to_string(opt_.gpuId)
                              : " - OpenMP(Threads:" + std::to_string(omp_get_max_threads()) + ")");
        r.configuration = configurationText();
        r.nbound = s_.nBound;
        r.nfixed = lc_.root.caseNfixed;
        r.dp = c_.dp;
        r.h = c_.h;
        r.particleStepsPerSecond = loopSeconds > 0 ? double(lc_.root.caseNp) * double(sum.steps) / loopSeconds : 0;
        r.stopped = sum.unstable;
        writeFileAtomic(opt_.outDir + "/Run.csv", runCsvText(r));
    }
    return sum;
}

}  // namespace coast::sph
