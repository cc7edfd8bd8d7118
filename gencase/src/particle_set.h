#pragma once
#include <vector>

#include "big_buffer.h"

#include "bound_types.h"
#include "case_definition.h"
#include "coast/particle_blocks.h"
#include "free_particles.h"
#include "point_grid.h"

namespace coast::gencase {

// The particles of a case in id order, as Case.bi4 stores them.
struct ParticleSet {
    MkBlockList blocks;
    BigVector<double> posd;     // 3·n
    BigVector<float> rhop;      // n
    BigVector<int32_t> depth;   // n: water-column depth in lattice steps (fluid), else −1
    Double3 posMin{}, posMax{};

    size_t size() const { return rhop.size(); }
};

// Builds blocks (fixed, moving, floating, fluid; ascending mk inside a type; empty ones omitted) and
// places each block's points in lattice order (x, then y, then z fastest), with the water depth of each
// fluid particle. Densities are left at rhop0. maxDepthSteps receives the deepest column (for hswl).
// Free particles (settled, in their order) fill the blocks of their labels, which hold no lattice point.
ParticleSet assembleParticles(const PointGrid& g, const MkConfig& mk, const BoundTypes& types,
                              const ConstantsDef& c, int64_t& maxDepthSteps,
                              const std::vector<FreeParticle>& free = {});

// Depth in lattice steps of each fluid point of one lattice column (z upwards), −1 elsewhere.
// rhopgradient 2: walk up through fluid and floating points; a fixed or moving point ends the column at
// its own z. rhopgradient 3: depth below globalTop, the highest fluid index of the case.
// walkable[label] is 1 for fluid and floating labels (see walkableLabels).
void columnDepths(const PointLabel* column, int64_t nz, const uint8_t* walkable, int rhopGradient, int64_t globalTop,
                  int32_t* depth);
std::vector<uint8_t> walkableLabels(const BoundTypes& types);

}  // namespace coast::gencase
