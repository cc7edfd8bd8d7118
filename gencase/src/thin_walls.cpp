#include "thin_walls.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace coast::gencase {

ThinWalls findThinWalls(const PointGrid& g, double supportInDp) {
    const Lattice& l = g.lattice();
    ThinWalls out;
    // The farthest fluid point the kernel reaches along an axis: k dp with k < 2h/dp.
    const int reach = static_cast<int>(std::ceil(supportInDp - 1e-9)) - 1;
    out.thinnest = reach;
    if (reach < 2) return out;  // no wall fits between two fluid points the kernel joins
    // One result per x plane, in parallel, folded in plane order so that `at` is the first in lattice order.
    std::vector<ThinWalls> planes(static_cast<size_t>(l.n[0]));
#pragma omp parallel for schedule(dynamic, 4)
    for (int64_t i = 0; i < l.n[0]; ++i) {
        ThinWalls& plane = planes[size_t(i)];
        plane.thinnest = reach;
        for (int64_t j = 0; j < l.n[1]; ++j)
            for (int64_t k = 0; k < l.n[2]; ++k) {
                if (!isFluid(g.at(i, j, k))) continue;
                int fewest = reach;
                PointLabel wall = 0;
                for (int a = 0; a < 3; ++a) {
                    if (l.n[a] == 1) continue;  // the 2-D case's y
                    for (int sgn = -1; sgn <= 1; sgn += 2) {
                        int64_t q[3] = {i, j, k};
                        int count = 0;
                        PointLabel first = 0;
                        bool fluidBeyond = false;
                        for (int step = 1; step <= reach; ++step) {
                            q[a] += sgn;
                            if (!l.inside(q[0], q[1], q[2])) break;
                            const PointLabel v = g.at(q[0], q[1], q[2]);
                            if (isBound(v)) {
                                if (count == 0) first = v;
                                ++count;
                                continue;
                            }
                            fluidBeyond = isFluid(v) && count > 0;
                            break;
                        }
                        if (fluidBeyond && (wall == 0 || count < fewest)) fewest = count, wall = first;
                    }
                }
                if (wall == 0) continue;
                if (plane.fluidPoints == 0) plane.at = {l.coord(0, i), l.coord(1, j), l.coord(2, k)}, plane.wall = wall;
                ++plane.fluidPoints;
                plane.thinnest = std::min(plane.thinnest, fewest);
            }
    }
    for (const ThinWalls& p : planes) {
        if (p.fluidPoints == 0) continue;
        if (out.fluidPoints == 0) out.at = p.at, out.wall = p.wall;
        out.fluidPoints += p.fluidPoints;
        out.thinnest = std::min(out.thinnest, p.thinnest);
    }
    return out;
}

}  // namespace coast::gencase
