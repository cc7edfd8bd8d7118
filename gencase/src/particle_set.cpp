#include "particle_set.h"

#include <algorithm>
#include <array>
#include <limits>

namespace coast::gencase {

std::vector<uint8_t> walkableLabels(const BoundTypes& types) {
    // Fluid and floating points let the column walk through; fixed and moving ones stop it.
    std::vector<uint8_t> w(65536, 0);
    for (uint32_t v = 1; v < 65536; ++v) {
        PointLabel l = static_cast<PointLabel>(v);
        w[v] = isFluid(l) || types.typeOf(mkTypeOf(l)) == ParticleType::Floating;
    }
    return w;
}

void columnDepths(const PointLabel* column, int64_t nz, const uint8_t* walkable, int rhopGradient, int64_t globalTop,
                  int32_t* depth) {
    int64_t top = -1;  // z index of the current column top
    for (int64_t k = nz - 1; k >= 0; --k) {
        depth[k] = -1;
        PointLabel v = column[k];
        if (!walkable[v]) continue;
        PointLabel above = k + 1 < nz ? column[k + 1] : kVoid;
        if (!walkable[above]) top = isBound(above) ? k + 1 : k;
        if (isFluid(v)) depth[k] = static_cast<int32_t>(rhopGradient == 3 ? globalTop - k : top - k);
    }
}

ParticleSet assembleParticles(const PointGrid& g, const MkConfig& mk, const BoundTypes& types, const ConstantsDef& c,
                              int64_t& maxDepthSteps, const std::vector<FreeParticle>& free) {
    const Lattice& l = g.lattice();
    const auto& labels = g.labels();
    // The lattice is cut into slabs of x planes, counted and then filled in parallel: each slab's
    // points of a label go to that label's block after the points of the slabs before it, so the
    // order is the sequential one (x, then y, then z fastest).
    const int64_t nx = l.n[0], perPlane = l.n[1] * l.n[2];
    const int64_t slabs = std::min<int64_t>(nx, 16);
    auto slabBegin = [&](int64_t s) { return nx * s / slabs; };
    std::vector<std::vector<uint64_t>> slabCount(static_cast<size_t>(slabs));
    int64_t globalTop = -1;
#pragma omp parallel for schedule(static, 1) reduction(max : globalTop)
    for (int64_t sl = 0; sl < slabs; ++sl) {
        auto& cnt = slabCount[sl];
        cnt.assign(65536, 0);
        const uint64_t a = static_cast<uint64_t>(slabBegin(sl) * perPlane), b = static_cast<uint64_t>(slabBegin(sl + 1) * perPlane);
        for (uint64_t i = a; i < b; ++i) cnt[labels[i]]++;
        if (c.rhopGradient == 3)
            for (uint64_t i = a; i < b; ++i)
                if (isFluid(labels[i])) globalTop = std::max<int64_t>(globalTop, static_cast<int64_t>(i % l.n[2]));
    }
    std::vector<uint64_t> perLabel(65536, 0);
    for (const auto& cnt : slabCount)
        for (uint32_t v = 0; v < 65536; ++v) perLabel[v] += cnt[v];
    std::vector<uint64_t> freeOf(65536, 0);  // a label's free particles; settleFreeParticles kept them off the lattice
    for (const auto& f : free) freeOf[f.label]++;

    struct Pending { MkBlock block; PointLabel label; int copies; };
    std::vector<Pending> pend;
    for (uint32_t v = 1; v < 65536; ++v) {
        if (!perLabel[v] && !freeOf[v]) continue;
        PointLabel lab = static_cast<PointLabel>(v);
        MkBlock b;
        b.mkType = mkTypeOf(lab);
        b.type = isFluid(lab) ? ParticleType::Fluid : types.typeOf(b.mkType);
        b.mk = b.mkType + (isFluid(lab) ? mk.mkFluidFirst() : mk.mkBoundFirst());
        int copies = (isFluid(lab) ? c.latticeFluid : c.latticeBound) == 2 && !freeOf[v] ? 2 : 1;
        b.count = static_cast<uint32_t>(perLabel[v] * copies + freeOf[v]);
        pend.push_back({b, lab, copies});
    }
    std::sort(pend.begin(), pend.end(), [](const Pending& a, const Pending& b) {
        if (a.block.type != b.block.type) return a.block.type < b.block.type;
        return a.block.mk < b.block.mk;
    });
    std::vector<uint64_t> next(65536, 0);
    std::vector<int> copiesOf(65536, 1);
    std::vector<MkBlock> blocks;
    uint64_t total = 0;
    for (auto& p : pend) {
        p.block.begin = static_cast<uint32_t>(total);
        next[p.label] = total;
        copiesOf[p.label] = p.copies;
        total += p.block.count;
        blocks.push_back(p.block);
    }
    // Each slab's first slot per label: the label's block start plus the points of the slabs before.
    std::vector<std::vector<uint64_t>>& slabNext = slabCount;  // reused in place: counts become offsets
    for (const auto& p : pend) {
        uint64_t at = next[p.label];
        for (auto& cnt : slabNext) {
            const uint64_t n = cnt[p.label];
            cnt[p.label] = at;
            at += n * p.copies;
        }
    }
    ParticleSet s;
    s.blocks = MkBlockList(blocks);
    s.posd.resize(total * 3);
    s.rhop.resize(total);
    s.depth.resize(total);
    const float rhop0 = static_cast<float>(c.rhop0);
    const double q = l.dp / 4;
    const double big = std::numeric_limits<double>::max();
    std::vector<Double3> slabMin(static_cast<size_t>(slabs), Double3{big, big, big});
    std::vector<Double3> slabMax(static_cast<size_t>(slabs), Double3{-big, -big, -big});
    const std::vector<uint8_t> walk = walkableLabels(types);
    int64_t maxSteps = 0;
#pragma omp parallel reduction(max : maxSteps)
    {
        std::vector<int32_t> depth(l.n[2]);
#pragma omp for schedule(static, 1)
        for (int64_t sl = 0; sl < slabs; ++sl) {
            auto& nxt = slabNext[sl];
            Double3 mn = slabMin[sl], mx = slabMax[sl];
            uint64_t idx = static_cast<uint64_t>(slabBegin(sl) * perPlane);
            for (int64_t i = slabBegin(sl); i < slabBegin(sl + 1); ++i)
                for (int64_t j = 0; j < l.n[1]; ++j) {
                    columnDepths(&labels[idx], l.n[2], walk.data(), c.rhopGradient, globalTop, depth.data());
                    for (int64_t k = 0; k < l.n[2]; ++k, ++idx) {
                        PointLabel v = labels[idx];
                        if (v == kVoid) continue;
                        Double3 p{l.coord(0, i), l.coord(1, j), l.coord(2, k)};
                        for (int cpy = 0; cpy < copiesOf[v]; ++cpy) {
                            Double3 r = p;
                            // Body-centred lattice: two particles per point at −dp/4 and, dp/2 further, +dp/4 (no y
                            // shift in 2-D); the second is computed from the first, as GenCase's last bits show.
                            if (copiesOf[v] == 2)
                                for (int a = 0; a < 3; ++a)
                                    if (!(a == 1 && l.data2d)) r[a] = cpy ? (r[a] - q) + l.dp / 2 : r[a] - q;
                            uint64_t at = nxt[v]++;
                            s.depth[at] = depth[k];
                            s.rhop[at] = rhop0;
                            maxSteps = std::max<int64_t>(maxSteps, depth[k]);
                            for (int a = 0; a < 3; ++a) {
                                s.posd[at * 3 + a] = r[a];
                                mn[a] = std::min(mn[a], r[a]);
                                mx[a] = std::max(mx[a], r[a]);
                            }
                        }
                    }
                }
            slabMin[sl] = mn;
            slabMax[sl] = mx;
        }
    }
    maxDepthSteps = maxSteps;
    Double3 freeMin{big, big, big}, freeMax{-big, -big, -big};
    for (const auto& f : free) {  // their blocks hold nothing else: they follow each other from its start
        const uint64_t at = next[f.label]++;
        s.depth[at] = -1;
        s.rhop[at] = rhop0;
        for (int a = 0; a < 3; ++a) {
            s.posd[at * 3 + a] = f.pos[a];
            freeMin[a] = std::min(freeMin[a], f.pos[a]);
            freeMax[a] = std::max(freeMax[a], f.pos[a]);
        }
    }
    // Slab extremes folded in slab order, as the sequential walk meets them.
    s.posMin = {big, big, big};
    s.posMax = {-big, -big, -big};
    for (int64_t sl = 0; sl < slabs; ++sl)
        for (int a = 0; a < 3; ++a) {
            s.posMin[a] = std::min(s.posMin[a], slabMin[sl][a]);
            s.posMax[a] = std::max(s.posMax[a], slabMax[sl][a]);
        }
    for (int a = 0; a < 3; ++a) s.posMin[a] = std::min(s.posMin[a], freeMin[a]), s.posMax[a] = std::max(s.posMax[a], freeMax[a]);
    if (total == 0) s.posMin = s.posMax = Double3{};
    return s;
}

}  // namespace coast::gencase
