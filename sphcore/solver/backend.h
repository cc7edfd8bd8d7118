#pragma once
#include <cstddef>

#include <vector>

#include "../physics/damping_zone.h"
#include "../physics/floating_body.h"
#include "../physics/rigid_motion.h"
#include "../physics/surface_column.h"
#include "cpu_forces.h"

namespace coast::sph {

// How the particle loops run (CPU threads or a GPU); the physics and the run logic stay in one place.
// The host ParticleState is the solver's record: a device backend keeps its own copy and syncs on demand.
class Backend {
public:
    virtual ~Backend() = default;
    virtual const char* name() const = 0;
    // Sorts by cell and evaluates the interactions; accelerations include gravity.
    virtual ForceStats computeForces() = 0;
    virtual double maxSpeed(bool allParticles) = 0;
    virtual void verlet(double dt, bool euler) = 0;
    // Symplectic: the predictor's half step with the step-start forces, then (after the forces of the half step
    // are computed) the corrector. Floating bodies are moved between them (see Simulation).
    virtual void symplecticPredict(double dt) = 0;
    virtual void halfStepForces() = 0;
    virtual void symplecticCorrect(double dt) = 0;
    virtual void shepard() = 0;
    // Passive absorption at the end of a step: the fluid's velocities in the zones reduced over dt.
    virtual void damp(const std::vector<DampingZone>& zones, double dt) = 0;
    // Laminar+SPS: the next force evaluation forms the stresses from the velocities then (see ForceEvaluator).
    virtual void refreshTurbulence() {}
    // Imposed motion of moving boundary blocks over one step (positions and velocities).
    virtual void moveBoundaries(const std::vector<RigidMotionStep>& steps) = 0;
    // True when some particle leaves the domain, leaves the density range or is broken: the host state is
    // then made current so the run can exclude or report it. Where `deferrable`, a backend may leave the check to
    // the next computeForces, which then reports what it found in ForceStats::exclusionsPending (the GPU does:
    // the check rides on the cell sort, with no synchronisation of its own).
    virtual bool flagExclusions(bool deferrable) = 0;
    virtual void toHost() = 0;
    // Makes current on the host what a Part file holds (idp, pos, vel, rho); the rest may stay stale.
    virtual void toHostForOutput() { toHost(); }
    virtual void fromHost() = 0;
    // The fluid's kernel sum Σ (m_j/ρ_j) W at each point of the column (sums is resized to col.n), for gauges
    // sampled during the run (AWAS's free surface).
    virtual void columnKernelSums(const SurfaceColumn& col, std::vector<double>& sums) = 0;
    // The fluid's Σ (m_j/ρ_j) W v_j at each point (sums is resized to points.size()): velocity gauges.
    virtual void pointVelocitySums(const std::vector<Vec3d>& points, std::vector<Vec3d>& sums) = 0;
    // The largest z of a fluid particle in the column, or -FLT_MAX where there is none: maxz gauges.
    virtual double fluidMaxZ(const MaxZColumn& col) = 0;
    // Floating bodies: per body, the force its particles took in the last evaluation (their pair-term mass times
    // their acceleration, gravity left out) and its moment about the body's centre.
    virtual void floatingSums(const std::vector<Vec3d>& centres, std::vector<BodyForceSums>& sums) = 0;
    virtual size_t bytesPerParticle() const = 0;
    // What the cell grid holds whatever the particle count (the cells' first particles).
    virtual size_t bytesForCells() const = 0;
};

}  // namespace coast::sph
