#include "cell_list.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace coast::sph {

CellGrid makeCellGrid(const Vec3d& dmin, const Vec3d& dmax, double support, int reach, bool twoD, PeriodicAxes per,
                      int xSplit) {
    if (reach < 1) throw std::runtime_error("cell grid: reach must be at least 1");
    if (xSplit < 1) throw std::runtime_error("cell grid: xSplit must be at least 1");
    CellGrid g;
    g.min = dmin;
    g.twoD = twoD;
    g.reach = reach;
    g.reachX = reach * xSplit;
    g.support = support;
    auto axis = [&](double lo, double hi, bool periodic, int& n, double& inv, double& side, double& period,
                    int axisReach) {
        const double cellSize = support / axisReach;
        double len = hi - lo;
        if (periodic) {
            n = int(std::floor(len / cellSize));
            if (n < 2 * axisReach + 1)
                throw std::runtime_error("periodic axis of length " + std::to_string(len) +
                                         " m is shorter than " + std::to_string(2 * axisReach + 1) + " cells of " +
                                         std::to_string(cellSize) + " m");
            inv = n / len;
            side = len / n;
            period = len;
        } else {
            n = std::max(1, int(std::ceil(len / cellSize)));
            inv = 1.0 / cellSize;
            side = cellSize;
        }
    };
    axis(dmin.x, dmax.x, per.x, g.nx, g.inv.x, g.side.x, g.period.x, g.reachX);
    axis(dmin.z, dmax.z, per.z, g.nz, g.inv.z, g.side.z, g.period.z, reach);
    if (twoD) { g.ny = 1; g.inv.y = reach / support; g.side.y = support / reach; }
    else axis(dmin.y, dmax.y, per.y, g.ny, g.inv.y, g.side.y, g.period.y, reach);
    g.perX = per.x;
    g.perY = per.y && !twoD;
    g.perZ = per.z;
    if (g.perX) g.tx = Vec3d{g.period.x, 0, 0} + per.incX;
    if (g.perY) g.ty = Vec3d{0, g.period.y, 0} + per.incY;
    if (g.perZ) g.tz = Vec3d{0, 0, g.period.z} + per.incZ;
    auto nonzero = [](const Vec3d& v) { return v.x != 0 || v.y != 0 || v.z != 0; };
    g.skewed = (g.perX && nonzero(per.incX)) || (g.perY && nonzero(per.incY)) || (g.perZ && nonzero(per.incZ));
    return g;
}

void CellList::configure(const CellGrid& g) {
    g_ = g;
    boundStart_.assign(cellCount() + 1, 0);
    fluidStart_.assign(cellCount() + 1, 0);
    counts_.assign(cellCount() + 1, 0);
}

void CellList::sortRange(ParticleState& s, size_t begin, size_t end, std::vector<uint32_t>& start) {
    size_t nc = cellCount();
    std::fill(counts_.begin(), counts_.end(), 0);
    for (size_t i = begin; i < end; ++i) {
        int cx, cy, cz;
        cellCoords(s.pos[i], cx, cy, cz);
        uint32_t c = uint32_t(cellIndex(cx, cy, cz));
        cellOf_[i] = c;
        counts_[c]++;
    }
    start[0] = uint32_t(begin);
    for (size_t c = 0; c < nc; ++c) {
        start[c + 1] = start[c] + counts_[c];
        cellsUsed_ += counts_[c] ? 1 : 0;
    }
    std::copy(start.begin(), start.end() - 1, counts_.begin());  // next free slot per cell
    for (size_t i = begin; i < end; ++i) order_[counts_[cellOf_[i]]++] = uint32_t(i);
    // Gather every array into the cell order (swapped in by sortParticles).
    for (size_t k = begin; k < end; ++k) {
        uint32_t i = order_[k];
        scratch_.idp[k] = s.idp[i];
        scratch_.pos[k] = s.pos[i];
        scratch_.vel[k] = s.vel[i];
        scratch_.velPre[k] = s.velPre[i];
        scratch_.rho[k] = s.rho[i];
        scratch_.rhoPre[k] = s.rhoPre[i];
        scratch_.posPre[k] = s.posPre[i];
    }
}

void CellList::sortParticles(ParticleState& s) {
    if (scratch_.idp.size() != s.idp.size()) scratch_.resize(s.idp.size());  // first call only: sizes are fixed per run
    if (cellOf_.size() < s.n) {
        cellOf_.resize(s.idp.capacity());
        order_.resize(s.idp.capacity());
    }
    cellsUsed_ = 0;
    sortRange(s, 0, s.nBound, boundStart_);
    sortRange(s, s.nBound, s.n, fluidStart_);
    // Both ranges are gathered into the scratch arrays: swapping them in moves nothing a second time.
    std::swap(s.idp, scratch_.idp);
    std::swap(s.pos, scratch_.pos);
    std::swap(s.vel, scratch_.vel);
    std::swap(s.velPre, scratch_.velPre);
    std::swap(s.rho, scratch_.rho);
    std::swap(s.rhoPre, scratch_.rhoPre);
    std::swap(s.posPre, scratch_.posPre);
}

}  // namespace coast::sph
