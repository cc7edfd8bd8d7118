#include "particle_fields.h"

#include <algorithm>

#include "large_buffer.h"

namespace coast::post {

const std::vector<std::string>& particleVarNames() {
    static const std::vector<std::string> v{"idp", "vel", "rhop", "mass", "press", "vol", "type", "mk"};
    return v;
}

const std::vector<std::string>& defaultParticleVars() {
    static const std::vector<std::string> v{"idp", "vel", "rhop", "press", "type"};
    return v;
}

namespace {

// The field's array as a vector of T sized n, reusing the storage the field had (a cloud rebuilt for
// every part then allocates, and the kernel zero-fills, nothing after the first part).
// sized = false: the array is left as it is (its content is exchanged with the snapshot's afterwards, and
// keeping its size spares the next read of that buffer a zero-fill).
template <class T> std::vector<T>& fieldArray(PointField& f, const char* name, const char* units, int components, size_t n,
                                              bool sized = true) {
    f.name = name;
    f.units = units;
    f.components = components;
    if (!std::holds_alternative<std::vector<T>>(f.data)) f.data = std::vector<T>();
    auto& d = std::get<std::vector<T>>(f.data);
    if (sized) resizeLarge(d, n * components);
    return d;
}

}  // namespace

namespace {

// take: Idp, Vel and Rhop are left for the caller to exchange (their fields are only named here).
void build(const PartSnapshot& s, const CaseBlocks& blocks, const std::vector<uint32_t>& keep,
           const std::vector<std::string>& vars, PointCloud& out, bool take) {
    const size_t n = keep.size();
    const uint32_t* kp = keep.data();
    const bool all = n == s.size();  // keep is increasing, so then keep[j] == j: read in order, no gather
    resizeLarge(out.pos, 3 * n);
    if (all)
        for (size_t k = 0; k < 3 * n; ++k) out.pos[k] = static_cast<float>(s.pos[k]);
    else
        for (size_t j = 0; j < n; ++j)
            for (int k = 0; k < 3; ++k) out.pos[3 * j + k] = static_cast<float>(s.pos[3 * size_t(kp[j]) + k]);
    out.fields.resize(vars.size());
    const EquationOfState eos = EquationOfState::of(s.info);
    BlockLookup lookup(blocks);
    auto massOf = [&](uint32_t i) {
        return static_cast<float>(isBoundary(lookup.typeOf(s.idp[i])) ? s.info.massBound : s.info.massFluid);
    };
    for (size_t iv = 0; iv < vars.size(); ++iv) {
        const std::string& v = vars[iv];
        PointField& f = out.fields[iv];
        if (v == "idp") {
            auto& d = fieldArray<uint32_t>(f, "Idp", "", 1, n, !take);
            if (!take)
                for (size_t j = 0; j < n; ++j) d[j] = s.idp[kp[j]];
        } else if (v == "vel") {
            auto& d = fieldArray<float>(f, "Vel", "m/s", 3, n, !take);
            if (!take)
                for (size_t j = 0; j < n; ++j)
                    for (int k = 0; k < 3; ++k) d[3 * j + k] = s.vel[3 * size_t(kp[j]) + k];
        } else if (v == "rhop") {
            auto& d = fieldArray<float>(f, "Rhop", "kg/m^3", 1, n, !take);
            if (!take)
                for (size_t j = 0; j < n; ++j) d[j] = s.rhop[kp[j]];
        } else if (v == "mass") {
            auto& d = fieldArray<float>(f, "Mass", "kg", 1, n);
            for (size_t j = 0; j < n; ++j) d[j] = massOf(kp[j]);
        } else if (v == "press") {
            auto& d = fieldArray<float>(f, "Press", "Pa", 1, n);
            if (all) {
                eos.pressures(s.rhop.data(), n, d.data());
                continue;
            }
            constexpr size_t kBlock = 256;  // densities gathered a block at a time for the batch form
            float rho[kBlock];
            for (size_t j0 = 0; j0 < n; j0 += kBlock) {
                const size_t m = std::min(kBlock, n - j0);
                for (size_t j = 0; j < m; ++j) rho[j] = s.rhop[kp[j0 + j]];
                eos.pressures(rho, m, d.data() + j0);
            }
        } else if (v == "vol") {
            auto& d = fieldArray<float>(f, "Vol", "m^3", 1, n);
            for (size_t j = 0; j < n; ++j) d[j] = massOf(kp[j]) / s.rhop[kp[j]];
        } else if (v == "type") {
            auto& d = fieldArray<uint8_t>(f, "Type", "", 1, n);
            // By runs of ids of one block (a Part file lists them in order): one lookup a run.
            uint32_t first = 0, count = 0;
            uint8_t type = 0;
            for (size_t j = 0; j < n; ++j) {
                const uint32_t id = s.idp[kp[j]];
                if (!(id - first < count)) {
                    lookup.runOf(id, first, count);
                    type = static_cast<uint8_t>(lookup.typeOf(id));
                }
                d[j] = type;
            }
        } else if (v == "mk") {
            auto& d = fieldArray<uint16_t>(f, "Mk", "", 1, n);
            for (size_t j = 0; j < n; ++j) d[j] = static_cast<uint16_t>(lookup.mkOf(s.idp[kp[j]]));
        }
    }
}

}  // namespace

void buildParticleCloud(const PartSnapshot& s, const CaseBlocks& blocks, const std::vector<uint32_t>& keep,
                        const std::vector<std::string>& vars, PointCloud& out) {
    build(s, blocks, keep, vars, out, false);
}

void buildParticleCloudTaking(PartSnapshot& s, const CaseBlocks& blocks, const std::vector<uint32_t>& keep,
                              const std::vector<std::string>& vars, PointCloud& out) {
    const bool all = keep.size() == s.size();  // keep is increasing, so then keep[j] == j
    build(s, blocks, keep, vars, out, all);
    if (!all) return;
    for (PointField& f : out.fields) {  // resize() above kept each array's capacity: nothing is freed
        if (f.name == "Idp") std::get<std::vector<uint32_t>>(f.data).swap(s.idp);
        else if (f.name == "Vel") std::get<std::vector<float>>(f.data).swap(s.vel);
        else if (f.name == "Rhop") std::get<std::vector<float>>(f.data).swap(s.rhop);
    }
}

}  // namespace coast::post
