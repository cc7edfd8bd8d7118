#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "../physics/flap_regular.h"
#include "../physics/irregular_paddle.h"
#include "../physics/piston_regular.h"
#include "../physics/piston_solitary.h"
#include "../physics/rigid_motion.h"
#include "../physics/surface_column.h"
#include "awas_paddle.h"
#include "particle_state.h"
#include "coast/case_xml.h"

namespace coast::sph {

// Imposed motion of the moving boundary blocks, from <execution><motion> (mvrect, mvrectace, mvrectsinu,
// mvrot, wait, mvnull with begin/next sequencing) and <special><wavepaddles>: <piston> (regular waves) and
// <piston_solitary>.
class BoundaryMotion {
public:
    BoundaryMotion();
    BoundaryMotion(const CaseXml& xml, std::vector<std::string>& warnings);
    ~BoundaryMotion();
    BoundaryMotion(BoundaryMotion&&) noexcept;
    BoundaryMotion& operator=(BoundaryMotion&&) noexcept;

    bool empty() const { return objects_.empty(); }
    // Rigid steps that take each moving block from its position at t to the one at t + dt.
    // Fills `out` (its capacity is kept, so no step allocates).
    // AWAS paddles move their correction on: call it once per time step.
    void step(double t, double dt, std::vector<RigidMotionStep>& out);
    std::vector<std::string> describe() const;
    // Writes WavePaddle_mkbNNNN.csv for each paddle with <savemotion> into outDir (tmax ends the theory columns
    // of paddles that run to the end); returns the files written.
    std::vector<std::string> savePaddleMotion(const std::string& outDir, double tmax) const;
    // Active wave absorption (<awas_zsurf>): the paddles measure the free surface in front of them.
    using ColumnSampler = std::function<void(const SurfaceColumn&, std::vector<double>&)>;
    bool hasAwas() const;
    double awasStart() const;  // the earliest start; 1e300 without AWAS
    // Finds each absorbing paddle's front from the particles at time t, and the domain's heights.
    void locatePaddles(const ParticleState& s, double t, double domainZmin, double domainZmax);
    // At the run's start (still water): each gauge's offset between its kernel-sum level and the surface.
    void calibrateGauges(const ColumnSampler& sample);
    std::vector<std::string> describeAwas() const;
    // Before the step of dt from t: each active paddle measures the surface and sets its correction.
    void absorb(double t, double dt, const ColumnSampler& sample);
    // At a Part written at t: a row of each AWASFreeSurf_mkbound_N.csv (savedata 1); returns the files written.
    std::vector<std::string> saveAwasRows(double t, const std::string& outDir, const ColumnSampler& sample);

    struct Object;

private:
    std::vector<std::unique_ptr<Object>> objects_;
    std::vector<double> columnSums_;
};

// mDBC: turns the normals (by particle id) of the blocks the steps rotate; translations leave them alone.
void rotateNormals(const std::vector<RigidMotionStep>& steps, std::vector<Vec3f>& normalById);

}  // namespace coast::sph
