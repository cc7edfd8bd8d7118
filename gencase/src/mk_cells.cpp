#include "mk_cells.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <unordered_map>

#include "coast/legacy_polydata.h"

namespace coast::gencase {

namespace {

struct Face {
    int64_t v, u;  // row and place in the row, in cells
    uint16_t mk;
    uint8_t type;
};

struct Rect {
    int64_t u0, u1, v0, v1;  // cells [u0, u1) x [v0, v1)
    uint16_t mk;
    uint8_t type;
};

// Rectangles of one plane's faces: runs of one mk along u, joined across rows while a row repeats the run.
std::vector<Rect> mergeFaces(std::vector<Face>& faces) {
    std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.v != b.v ? a.v < b.v : a.u < b.u; });
    std::vector<Rect> done, open, next;
    size_t i = 0;
    while (i < faces.size()) {
        const int64_t v = faces[i].v;
        next.clear();
        size_t j = 0;  // open is in run order, as each row's runs are: one pass pairs them
        while (i < faces.size() && faces[i].v == v) {
            Rect r{faces[i].u, faces[i].u + 1, v, v + 1, faces[i].mk, faces[i].type};
            for (++i; i < faces.size() && faces[i].v == v && faces[i].u == r.u1 && faces[i].mk == r.mk; ++i) ++r.u1;
            for (; j < open.size() && open[j].u0 < r.u0; ++j) done.push_back(open[j]);
            if (j < open.size() && open[j].v1 == v && open[j].u0 == r.u0 && open[j].u1 == r.u1 && open[j].mk == r.mk)
                r.v0 = open[j++].v0;  // the run goes on the rectangle above
            next.push_back(r);
        }
        for (; j < open.size(); ++j) done.push_back(open[j]);
        open.swap(next);
    }
    for (const Rect& o : open) done.push_back(o);
    std::sort(done.begin(), done.end(), [](const Rect& a, const Rect& b) { return a.v0 != b.v0 ? a.v0 < b.v0 : a.u0 < b.u0; });
    return done;
}

}  // namespace

std::vector<MkCellQuad> mkCellQuads(const GeneratedCase& c) {
    const ParticleSet& ps = c.particles;
    const double dp = c.def->geometry.dp;
    const size_t n = ps.size();
    std::vector<MkCellQuad> out;
    if (n == 0) return out;
    // Cell of each particle, from the lowest particle position (every particle lies on the lattice).
    std::vector<std::array<int64_t, 3>> cell(n);
    std::vector<uint16_t> mk(n);
    std::vector<uint8_t> type(n);
    for (const MkBlock& b : ps.blocks.blocks())
        for (uint32_t i = b.begin; i < b.begin + b.count; ++i) mk[i] = static_cast<uint16_t>(b.mk), type[i] = static_cast<uint8_t>(b.type);
    std::unordered_map<uint64_t, uint32_t> at;
    at.reserve(n * 2);
    auto key = [](int64_t x, int64_t y, int64_t z) { return (uint64_t(z) << 42) | (uint64_t(y) << 21) | uint64_t(x); };
    for (size_t i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) {
            cell[i][k] = std::llround((ps.posd[3 * i + k] - ps.posMin[k]) / dp);
            if (cell[i][k] >= (int64_t(1) << 21))  // the key below holds 21 bits an axis
                throw std::runtime_error("_MkCells.vtk: the case spans more than 2,097,151 dp along " +
                                         std::string(1, "xyz"[k]) + ", more cells than it can index");
        }
        at[key(cell[i][0], cell[i][1], cell[i][2])] = uint32_t(i);
    }
    auto mkAt = [&](std::array<int64_t, 3> q) -> int {
        for (int k = 0; k < 3; ++k)
            if (q[k] < 0) return -1;
        auto it = at.find(key(q[0], q[1], q[2]));
        return it == at.end() ? -1 : mk[it->second];
    };
    const double inset = dp / 1000;
    const bool twoD = c.def->lattice.data2d;
    for (int a = 0; a < 3; ++a) {
        if (twoD && a != 1) continue;  // 2-D: the cells are squares of the x-z plane, drawn once each
        const int ua = a == 0 ? 1 : 0, va = a == 2 ? 1 : 2;  // the plane's run and row axes
        // Faces by (plane, side): side 0 = the +a face of the cells below the plane (inset to -a), drawn before
        // side 1 = the -a face of the cells above it (inset to +a).
        std::map<std::pair<int64_t, int>, std::vector<Face>> planes;
        for (size_t i = 0; i < n; ++i)
            for (int side = twoD ? 1 : 0; side < 2; ++side) {
                std::array<int64_t, 3> q = cell[i];
                q[a] += side == 0 ? 1 : -1;
                if (mkAt(q) == mk[i]) continue;
                planes[{cell[i][a] + (side == 0 ? 1 : 0), side}].push_back({cell[i][va], cell[i][ua], mk[i], type[i]});
            }
        for (auto& [plane, faces] : planes) {
            const double at_a = twoD ? ps.posMin[1]
                                     : ps.posMin[a] - dp / 2 + double(plane.first) * dp + (plane.second == 0 ? -inset : inset);
            for (const Rect& r : mergeFaces(faces)) {
                auto corner = [&](int64_t u, int64_t v) {
                    std::array<double, 3> p{};
                    p[a] = at_a;
                    p[ua] = ps.posMin[ua] - dp / 2 + double(u) * dp;
                    p[va] = ps.posMin[va] - dp / 2 + double(v) * dp;
                    return p;
                };
                MkCellQuad q{{}, r.mk, r.type};
                // Wound so the normal points into the cells that own the face.
                const bool forward = (plane.second == 1) == (a != 1);
                if (forward) q.corners = {corner(r.u0, r.v0), corner(r.u1, r.v0), corner(r.u1, r.v1), corner(r.u0, r.v1)};
                else q.corners = {corner(r.u0, r.v0), corner(r.u0, r.v1), corner(r.u1, r.v1), corner(r.u1, r.v0)};
                out.push_back(q);
            }
        }
    }
    return out;
}

void writeMkCellsVtk(const std::string& path, const std::vector<MkCellQuad>& quads) {
    PolyData d;
    std::vector<int32_t> mk, type;
    for (const auto& q : quads) {
        const int first = static_cast<int>(d.points.size());
        d.points.insert(d.points.end(), q.corners.begin(), q.corners.end());
        d.polygons.push_back({first, first + 1, first + 2, first + 3});
        mk.push_back(q.mk), type.push_back(q.type);
    }
    d.cellInts = {{"Mk", std::move(mk)}, {"Type", std::move(type)}};
    d.cellIntTypes = {"unsigned_short", "unsigned_char"};
    writeLegacyPolyData(path, d);
}

}  // namespace coast::gencase
