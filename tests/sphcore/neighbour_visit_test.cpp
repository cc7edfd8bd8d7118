// The cell traversal finds exactly the particles within the support, once each, for cells of 2h, h and
// 2h/3, with and without periodic axes, against an all-pairs search with minimum-image distances.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <tuple>

#include "solver/cell_list.h"
#include "solver/neighbour_visit.h"

using namespace coast::sph;

namespace {

struct Setup {
    const char* name;
    int reach;
    bool twoD;
    PeriodicAxes per;
    int xSplit = 1;
};

// (particle, image shift in micrometres per axis) pairs found for particle a.
using Found = std::set<std::tuple<uint32_t, long long, long long, long long>>;
std::tuple<uint32_t, long long, long long, long long> key(uint32_t b, const Vec3d& t) {
    return {b, std::llround(t.x * 1e6), std::llround(t.y * 1e6), std::llround(t.z * 1e6)};
}

void checkTraversal(const Setup& su) {
    const Vec3d lo{0, 0, 0}, hi{1.0, su.twoD ? 0.0 : 0.8, 0.6};
    const double support = 0.13;
    CellGrid g = makeCellGrid(lo, hi, support, su.reach, su.twoD, su.per, su.xSplit);
    ASSERT_EQ(g.reachX, su.reach * su.xSplit);
    if (!su.per.x) {
        ASSERT_NEAR(g.side.x * g.reachX, support, 1e-12);
    }
    ParticleState s;
    const size_t n = 3000, nb = 900;
    s.resize(n);
    s.nBound = nb;
    std::mt19937 rng(7 + su.reach);
    std::uniform_real_distribution<double> u(0, 1);
    for (size_t i = 0; i < n; ++i) {
        s.idp[i] = uint32_t(i);
        // A few particles sit just outside the domain (clamped into the edge cells) on non-periodic axes.
        auto coord = [&](double a, double b, bool periodic) {
            double t = u(rng);
            return periodic ? a + t * (b - a) : a - 0.02 + t * (b - a + 0.04);
        };
        s.pos[i] = {coord(lo.x, hi.x, su.per.x), su.twoD ? 0.0 : coord(lo.y, hi.y, su.per.y), coord(lo.z, hi.z, su.per.z)};
    }
    CellList cells;
    cells.configure(g);
    cells.sortParticles(s);
    size_t checked = 0, pairs = 0;
    for (uint32_t a = 0; a < n; a += 7) {
        Found got;
        bool duplicate = false;
        visitNeighbourRows(
            g, s.pos[a], true, [&](int c) { return cells.boundBegin(c); }, [&](int c) { return cells.fluidBegin(c); },
            [&](uint32_t b0, uint32_t b1, bool bound, Vec3d shift) {
                if (b0 < b1) {
                    EXPECT_EQ(bound, b1 <= nb) << "a range mixes boundary and fluid particles";
                }
                for (uint32_t b = b0; b < b1; ++b) {
                    Vec3d d = s.pos[a] - (s.pos[b] + shift);
                    const bool self = b == a && shift.x == 0 && shift.y == 0 && shift.z == 0;
                    if (d.x * d.x + d.y * d.y + d.z * d.z >= support * support || self) continue;
                    duplicate |= !got.insert(key(b, shift)).second;
                }
            });
        Found want;
        for (uint32_t b = 0; b < n; ++b) {
            for (int ix = -1; ix <= 1; ++ix)
                for (int iy = -1; iy <= 1; ++iy)
                    for (int iz = -1; iz <= 1; ++iz) {
                        if ((ix && !su.per.x) || (iy && (!su.per.y || su.twoD)) || (iz && !su.per.z)) continue;
                        const Vec3d t = double(ix) * g.tx + double(iy) * g.ty + double(iz) * g.tz;
                        Vec3d d = s.pos[a] - (s.pos[b] + t);
                        if ((b != a || ix || iy || iz) && d.x * d.x + d.y * d.y + d.z * d.z < support * support)
                            want.insert(key(b, t));
                    }
        }
        EXPECT_FALSE(duplicate) << su.name << ": particle " << a << " visited a neighbour twice";
        ASSERT_EQ(got, want) << su.name << ": particle " << a << " at (" << s.pos[a].x << ", " << s.pos[a].y << ", "
                             << s.pos[a].z << ")";
        ++checked;
        pairs += want.size();
    }
    EXPECT_GT(pairs, 10 * checked) << "the test case should give every particle many neighbours";
}

}  // namespace

TEST(NeighbourVisit, CellsOf2hFindExactlyTheNeighbours) { checkTraversal({"3-D, cells of 2h", 1, false, {}}); }
TEST(NeighbourVisit, CellsOfHFindExactlyTheNeighbours) { checkTraversal({"3-D, cells of h", 2, false, {}}); }
TEST(NeighbourVisit, CellsOfTwoThirdsHFindExactlyTheNeighbours) { checkTraversal({"3-D, cells of 2h/3", 3, false, {}}); }
TEST(NeighbourVisit, CellsFinerAlongXFindExactlyTheNeighbours) {
    checkTraversal({"3-D, cells of h, x split in 2", 2, false, {}, 2});
    checkTraversal({"3-D, cells of 2h/3, x split in 2", 3, false, {}, 2});
    checkTraversal({"3-D, cells of 2h, x split in 3", 1, false, {}, 3});
    checkTraversal({"2-D, cells of h, x split in 2", 2, true, {}, 2});
    checkTraversal({"periodic x and y, cells of h, x split in 2", 2, false, {true, true, false}, 2});
    PeriodicAxes xOnly{true, false, false};
    xOnly.incX = {0, 0.17, -0.05};
    checkTraversal({"periodic x with increments, cells of h, x split in 2", 2, false, xOnly, 2});
}
TEST(NeighbourVisit, TwoDimensionalCells) {
    checkTraversal({"2-D, cells of 2h", 1, true, {}});
    checkTraversal({"2-D, cells of h", 2, true, {}});
}
TEST(NeighbourVisit, PeriodicAxesWrapOnce) {
    checkTraversal({"periodic x, cells of 2h", 1, false, {true, false, false}});
    checkTraversal({"periodic x and y, cells of h", 2, false, {true, true, false}});
    checkTraversal({"periodic x, y and z, cells of h", 2, false, {true, true, true}});
    checkTraversal({"2-D periodic x, cells of h", 2, true, {true, false, false}});
}
TEST(NeighbourVisit, PeriodicCopiesShiftedByIncrements) {
    PeriodicAxes xOnly{true, false, false};
    xOnly.incX = {0, 0.17, -0.05};  // XPeriodicIncY, XPeriodicIncZ
    checkTraversal({"periodic x with y and z increments, cells of h", 2, false, xOnly});
    PeriodicAxes xy{true, true, false};
    xy.incX = {0, 0.23, 0};
    xy.incY = {-0.11, 0, 0.02};
    checkTraversal({"periodic x and y with increments, cells of 2h", 1, false, xy});
    PeriodicAxes twoD{true, false, false};
    twoD.incX = {0, 0, 0.07};
    checkTraversal({"2-D periodic x with a z increment, cells of h", 2, true, twoD});
}

TEST(NeighbourVisit, WrapAppliesTheIncrements) {
    PeriodicAxes per{true, false, false};
    per.incX = {0, 0.2, -0.1};
    CellGrid g = makeCellGrid({0, 0, 0}, {1, 1, 1}, 0.1, 2, false, per);
    Vec3d p{1.03, 0.5, 0.5};
    g.wrap(p);  // left through x max: back at x min, carried by -(incY, incZ)
    EXPECT_NEAR(p.x, 0.03, 1e-12);
    EXPECT_NEAR(p.y, 0.3, 1e-12);
    EXPECT_NEAR(p.z, 0.6, 1e-12);
    Vec3d q{-0.02, 0.5, 0.5};
    g.wrap(q);
    EXPECT_NEAR(q.x, 0.98, 1e-12);
    EXPECT_NEAR(q.y, 0.7, 1e-12);
    EXPECT_NEAR(q.z, 0.4, 1e-12);
}

TEST(NeighbourVisit, CellsOfHVisitFewerCandidates) {
    // Only cells that the support reaches are searched, and cells of h waste half as much volume as cells of 2h.
    const Vec3d lo{0, 0, 0}, hi{1, 1, 1};
    const double support = 0.1;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.2, 0.8);
    double volume[3] = {0, 0, 0};
    for (int reach : {1, 2}) {
        CellGrid g = makeCellGrid(lo, hi, support, reach, false);
        for (int k = 0; k < 2000; ++k) {
            Vec3d p{u(rng), u(rng), u(rng)};
            // Each visited range is a row of cells: count the cells through fake starts of one particle per cell.
            visitNeighbourRows(g, p, false, [](int c) { return uint32_t(c); }, [](int c) { return uint32_t(c); },
                               [&](uint32_t b0, uint32_t b1, bool, Vec3d) { volume[reach] += double(b1 - b0); });
        }
        volume[reach] *= std::pow(support / reach, 3) / 2000;  // mean searched volume
    }
    const double ball = 4.0 / 3.0 * M_PI * std::pow(support, 3);
    // The cells touching the ball: on average the volume of a cell grown by the support (Steiner's formula
    // s^3 + 6 s^2 R + 3 pi s R^2 + 4/3 pi R^3): 20.6 s^3 = 4.92 balls for cells of 2h (27 whole cells would be
    // 6.45), 84.2 s^3 = 2.51 balls for cells of h.
    auto steiner = [&](double s) {
        const double R = support;
        return (s * s * s + 6 * s * s * R + 3 * M_PI * s * R * R + ball) / ball;
    };
    EXPECT_NEAR(volume[1] / ball, steiner(support), 0.05);
    EXPECT_NEAR(volume[2] / ball, steiner(support / 2), 0.03);
    EXPECT_LT(volume[2], 0.55 * volume[1]);
}
