#pragma once
#include <memory>

#include "backend.h"
#include "cell_list.h"
#include "force_evaluator.h"
#include "sim_config.h"

namespace coast::sph {

// OpenMP loops over the host ParticleState: the reference backend CI runs.
class CpuBackend : public Backend {
public:
    CpuBackend(const SimConfig& c, ParticleState& s);
    const char* name() const override { return "CPU (OpenMP)"; }
    ForceStats computeForces() override;
    double maxSpeed(bool allParticles) override;
    void verlet(double dt, bool euler) override;
    void symplecticPredict(double dt) override;
    void halfStepForces() override { computeForces(); }
    void symplecticCorrect(double dt) override;
    void shepard() override;
    void damp(const std::vector<DampingZone>& zones, double dt) override;
    double fluidMaxZ(const MaxZColumn& col) override;
    void refreshTurbulence() override { eval_->refreshTurbulence(); }
    void moveBoundaries(const std::vector<RigidMotionStep>& steps) override;
    bool flagExclusions(bool) override { return true; }  // the host check is cheap: never deferred
    void toHost() override {}
    void fromHost() override {}
    void columnKernelSums(const SurfaceColumn& col, std::vector<double>& sums) override;
    void pointVelocitySums(const std::vector<Vec3d>& points, std::vector<Vec3d>& sums) override;
    void floatingSums(const std::vector<Vec3d>& centres, std::vector<BodyForceSums>& sums) override;
    size_t bytesPerParticle() const override;
    size_t bytesForCells() const override;
    const CellList& cells() const { return cells_; }

private:
    const SimConfig& c_;
    ParticleState& s_;
    CellList cells_;
    ForceArrays f_;
    std::unique_ptr<ForceEvaluator> eval_;
};

}  // namespace coast::sph
