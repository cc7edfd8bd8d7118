#pragma once
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "case_loader.h"
#include "coast/particle_files.h"

namespace coast::sph {

// A failed write of an output file (disk full, permissions): not an instability of the run.
struct OutputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// One saved part as captured from the state: what its files need, written while the solver runs on.
struct PartJob {
    uint32_t cpart = 0;
    PartState st, info;
    std::vector<uint32_t> idp;
    std::vector<float> posf, vel, rho;
    std::vector<double> posd;
    PartOutRecord out;
    bool touchOut = false;  // append `out` to PartOut (or create PartOut_000 on the first part)
};

// Writes the solver's data/ folder in DualSPHysics's formats: Part_Head.ibi4 once, then per saved
// part Part_NNNN.bi4, a PART item in PartInfo.ibi4, and excluded particles in PartOut_NNN.obi4.
// writePart only copies the state; a background thread writes the files while the run goes on
// (one part in flight; finish() waits for it and reports its errors).
class PartWriter {
public:
    PartWriter(const std::string& dataDir, const LoadedCase& lc, const std::string& appName);
    ~PartWriter();

    void writeHead(uint32_t firstPart);
    // Excluded particles are queued and land in PartOut with the next part.
    void queueExcluded(uint32_t idp, const Vec3d& pos, const Vec3f& vel, float rho, OutReason why);
    void writePart(uint32_t cpart, double time, uint32_t step, const ParticleState& s, double dtMean, double dtMin,
                   double dtMax, double wallTime);
    // Waits until every part handed to writePart is on disk; throws OutputError if a write failed.
    void finish();
    uint32_t excludedSinceLastPart() const { return uint32_t(pending_.idp.size()); }
    // Also write data/PartCsv_NNNN.csv with every part (the solver's -sv:csv, formats spec §5.6).
    void enableCsv(bool on) { csv_ = on; }
    // Also write <vtkDir>/PartVtk_NNNN.vtk (the solver's -sv:vtk): Idp, Vel, Rho, Type.
    void enableVtk(std::string vtkDir) { vtkDir_ = std::move(vtkDir); }

private:
    std::string dir_;
    const LoadedCase& lc_;
    PartRootInfo root_;
    PartOutHead outHead_;
    PartOutRecord pending_;
    PartJob spare_, inFlight_;  // two sets of buffers, reused part after part
    std::thread worker_;
    std::exception_ptr error_;
    bool csv_ = false;
    std::string vtkDir_;
    void capture(PartJob& job, const ParticleState& s) const;
    void write(const PartJob& job) const;
    void writeCsv(const PartJob& job) const;
    void writeVtk(const PartJob& job) const;
};

}  // namespace coast::sph
