#pragma once
#include <string>

#include "coast/particle_files.h"
#include "boundary_motion.h"
#include "damping_zones.h"
#include "floating_bodies.h"
#include "gauges.h"
#include "particle_state.h"
#include "sim_config.h"

namespace coast::sph {

struct LoadedCase {
    SimConfig config;
    PartRootInfo root;   // of Case.bi4
    MkBlockList blocks;  // from Case.xml
    ParticleState state;
    double timeStart = 0;
    uint32_t partStart = 0;
    uint32_t stepStart = 0;
    BoundaryMotion motion;
    GaugeSet gauges;     // <special><gauges>
    FloatingBodies floating;
    std::vector<DampingZone> damping;  // <special><damping>
};

// Reads <casePath>.xml and <casePath>.bi4 (or a Part file for a restart) and checks them against
// each other as the DualSPHysics solver does (spec §2.4).
LoadedCase loadCase(const std::string& casePath, const std::string& restartPartFile = {});

}  // namespace coast::sph
