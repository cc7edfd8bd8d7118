#pragma once
#include <optional>
#include <string>
#include <vector>

#include "../physics/floating_body.h"
#include "../physics/rigid_motion.h"
#include "cell_grid.h"
#include "particle_state.h"
#include "coast/case_xml.h"

namespace coast::sph {

// A velocity component imposed over time (<linearvel>/<angularvel>): free before the first row and from a "none"
// row to the next row; linear between two rows with values; a value before a "none" row, or in the last row, holds
// until then, or from then on.
struct ImposedVelocityTable {
    struct Row {
        double t;
        std::optional<double> v[3];
    };
    std::vector<Row> rows;
    // The imposed value of component k at time t, or none where the body is free along it.
    std::optional<double> at(double t, int k) const;
    bool empty() const { return rows.empty(); }
};

struct FloatingBody {
    uint32_t mkbound = 0, mk = 0, idBegin = 0, idEnd = 0;
    double massp = 0;  // the mass of each particle in the pair terms (Case.xml's masspart)
    RigidBodyProps props;
    RigidBodyState state, start;  // now, and at the start of the step being taken (Symplectic)
    ImposedVelocityTable linear, angular;
    BodyForceSums sums;    // the last force evaluation's
    RigidBodyAccel accel;  // from those sums
};

// The rigid floating bodies of a case (<execution><particles><floating>): they read what GenCase wrote for each
// (massbody, masspart, center, inertia, translationDOF/rotationDOF, linearvelini/angularvelini and the
// linearvel/angularvel tables), take the force the fluid and the walls put on their particles, and move as rigid
// bodies with the time integrator of the fluid.
class FloatingBodies {
public:
    FloatingBodies() = default;
    FloatingBodies(const CaseXml& xml, bool twoD, double gravityX, double gravityY, double gravityZ);

    bool empty() const { return bodies_.empty(); }
    const std::vector<FloatingBody>& bodies() const { return bodies_; }
    // For each particle id, the index of its body, or -1 (nBound ids; empty without bodies).
    std::vector<int16_t> bodyById(size_t nBound) const;
    std::vector<Vec3d> centres() const;
    std::vector<double> particleMasses() const;
    std::vector<std::string> describe() const;

    // Periodic domains: the bodies' particles are moved, not wrapped, so each body must keep `margin` clear of the
    // periodic sides; its reach (the farthest of its particles from its centre, from s) is fixed here, and a step
    // that takes it nearer stops the run with a runtime_error naming the body, the time and the side.
    void keepClearOfPeriodicSides(const CellGrid& grid, const ParticleState& s, double margin);

    // The sums of the force evaluation just made (the accelerations follow from them).
    void setSums(const std::vector<BodyForceSums>& sums);
    // Verlet: the whole step from t with the accelerations of the step start.
    void verletStep(double t, double dt, std::vector<RigidMotionStep>& out);
    // Symplectic: to the half step with the step-start accelerations, then from the half step's to the step end.
    void symplecticPredict(double t, double dt, std::vector<RigidMotionStep>& out);
    void symplecticCorrect(double t, double dt, std::vector<RigidMotionStep>& out);

private:
    // Velocities at time t where the tables impose them, and none at all before FtPause.
    void impose(const FloatingBody& b, double t, Vec3d& lin, Vec3d& ang) const;
    // Each body dt on from its state now (Verlet) or at the step start (Symplectic's corrector), with the last
    // accelerations.
    void advanceAll(bool fromStepStart, double t, double dt, std::vector<RigidMotionStep>& out);
    // The particles' step from one state of the body to another.
    RigidMotionStep motionStep(const FloatingBody& b, const RigidBodyState& from, const RigidBodyState& to) const;

    void checkPeriodicSides(double t) const;

    std::vector<FloatingBody> bodies_;
    std::optional<CellGrid> periodicGrid_;
    std::vector<double> reach_;
    double periodicMargin_ = 0;
    Vec3d gravity_{0, 0, 0};
    double ftPause_ = 0;
};

}  // namespace coast::sph
