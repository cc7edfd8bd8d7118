#include "boundary_motion.h"

#include <tinyxml2.h>

#include <cctype>
#include <cmath>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "coast/error.h"
#include "coast/atomic_file.h"
#include "case_xml_reader.h"
#include "wave_paddle_csv.h"

namespace coast::sph {

namespace {

using tinyxml2::XMLElement;

enum class MovKind { Wait, Null, Rect, RectAce, RectSinu, Rot, RotSinu, Cir, RectFile, RotFile };

struct Movement {
    MovKind kind = MovKind::Wait;
    double duration = 0;
    int next = 0;
    Vec3d vel{0, 0, 0}, ace{0, 0, 0}, freq{0, 0, 0}, ampl{0, 0, 0}, phase{0, 0, 0};
    bool hasVelIni = false;
    bool hasPhase = false;
    Vec3d velIni{0, 0, 0};
    double angVel = 0;  // rad/s
    Vec3d p1{0, 0, 0}, p2{0, 0, 0};
    double angFreq = 0, angAmpl = 0, angPhase = 0;  // mvrotsinu (rad)
    Vec3d ref{0, 0, 0};                              // mvcir: the point that travels on the circle
    std::vector<double> ft;                          // mv*file: times (relative to the first row)
    std::vector<Vec3d> fpos;                         // mvrectfile: displacement from the first row
    std::vector<double> fang;                        // mvrotfile: angle from the first row (rad)
};

// Linear interpolation in a table, held at the ends; also returns the slope there.
template <class T> T tableAt(const std::vector<double>& t, const std::vector<T>& v, double x, T& slope) {
    slope = T{};
    if (x <= t.front()) return v.front();
    if (x >= t.back()) return v.back();
    size_t i = size_t(std::upper_bound(t.begin(), t.end(), x) - t.begin());
    double w = (x - t[i - 1]) / (t[i] - t[i - 1]);
    slope = (1 / (t[i] - t[i - 1])) * (v[i] - v[i - 1]);
    return v[i - 1] + w * (v[i] - v[i - 1]);
}


struct Event {
    int mov = 0;
    double start = 0, finish = 1e300;
};

// A rigid map p -> R p + b.
struct Rigid {
    double r[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    Vec3d b{0, 0, 0};
    Rigid then(const Rigid& o) const {  // apply this, then o
        Rigid c;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                c.r[3 * i + j] = o.r[3 * i] * r[j] + o.r[3 * i + 1] * r[3 + j] + o.r[3 * i + 2] * r[6 + j];
        c.b = Vec3d{o.r[0] * b.x + o.r[1] * b.y + o.r[2] * b.z, o.r[3] * b.x + o.r[4] * b.y + o.r[5] * b.z,
                    o.r[6] * b.x + o.r[7] * b.y + o.r[8] * b.z} +
              o.b;
        return c;
    }
};

Rigid rotationAbout(const Vec3d& p1, const Vec3d& p2, double angle) {
    Vec3d a = p2 - p1;
    double n = std::sqrt(norm2(a));
    a = (1 / n) * a;
    double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
    Rigid m;
    double r[9] = {t * a.x * a.x + c,       t * a.x * a.y - s * a.z, t * a.x * a.z + s * a.y,
                   t * a.x * a.y + s * a.z, t * a.y * a.y + c,       t * a.y * a.z - s * a.x,
                   t * a.x * a.z - s * a.y, t * a.y * a.z + s * a.x, t * a.z * a.z + c};
    for (int i = 0; i < 9; ++i) m.r[i] = r[i];
    Vec3d rp{r[0] * p1.x + r[1] * p1.y + r[2] * p1.z, r[3] * p1.x + r[4] * p1.y + r[5] * p1.z,
             r[6] * p1.x + r[7] * p1.y + r[8] * p1.z};
    m.b = p1 - rp;
    return m;
}

Vec3d sinuOffset(const Movement& m, double tau) {
    auto f = [&](double A, double fr, double ph) { return A * std::sin(ph + 2 * M_PI * fr * tau) - A * std::sin(ph); };
    return {f(m.ampl.x, m.freq.x, m.phase.x), f(m.ampl.y, m.freq.y, m.phase.y), f(m.ampl.z, m.freq.z, m.phase.z)};
}

}  // namespace

struct BoundaryMotion::Object {
    uint32_t idBegin = 0, idEnd = 0;
    std::string label;
    std::vector<Event> events;
    std::map<int, Movement> movs;
    std::vector<PistonSolitary> waves;  // solitary waves one after another; displacements add up
    std::optional<PistonRegular> regular;  // <piston>: regular waves
    PaddleMotionFile saveMotion;            // <piston><savemotion>
    Vec3d pistonDir{1, 0, 0};
    std::optional<AwasPaddle> awas;         // <piston><awas_zsurf>: the only motion with a state
    std::optional<FlapRegular> flap;        // <flap>: regular waves, turning about flapAxis0 -> flapAxis1
    std::optional<IrregularPaddle> irregular;  // <piston_spectrum>, <flap_spectrum>: irregular waves
    double irregularLastT = -1e300, irregularLast = 0;  // the time the last step ended at, and the position then
    Vec3d flapAxis0{0, 0, 0}, flapAxis1{0, 1, 0};

    // Movement active at time t and its local time; nullptr when the object is at rest.
    // What a movement inherits from the ones before it in its chain: mvrectace without velini starts with
    // the final velocity of the previous movement, mvrectsinu without phase continues the previous phase.
    struct Carry {
        Vec3d vel{0, 0, 0};
        Vec3d phase{0, 0, 0};
    };
    static Vec3d startVelocity(const Movement& m, const Carry& c) { return m.hasVelIni ? m.velIni : c.vel; }
    static Vec3d startPhase(const Movement& m, const Carry& c) { return m.hasPhase ? m.phase : c.phase; }
    static Carry after(const Movement& m, const Carry& c, double dur) {
        Carry n = c;
        switch (m.kind) {
            case MovKind::Rect: n.vel = m.vel; break;
            case MovKind::RectAce: n.vel = startVelocity(m, c) + dur * m.ace; break;
            case MovKind::RectSinu: {
                Vec3d ph = startPhase(m, c);
                n.phase = Vec3d{ph.x + 2 * M_PI * m.freq.x * dur, ph.y + 2 * M_PI * m.freq.y * dur,
                                ph.z + 2 * M_PI * m.freq.z * dur};
                n.vel = {m.ampl.x * 2 * M_PI * m.freq.x * std::cos(n.phase.x), m.ampl.y * 2 * M_PI * m.freq.y * std::cos(n.phase.y),
                         m.ampl.z * 2 * M_PI * m.freq.z * std::cos(n.phase.z)};
                break;
            }
            default: n.vel = {0, 0, 0};
        }
        return n;
    }

    // Movement active at time t, its local time, the time left in it and what it inherits; nullptr at rest.
    const Movement* active(double t, double& local, double& remaining, Carry& carry) const {
        const Event* ev = nullptr;
        for (const auto& e : events)
            if (e.start <= t && t < e.finish && (!ev || e.start >= ev->start)) ev = &e;
        if (!ev) return nullptr;
        double t0 = ev->start;
        int cur = ev->mov;
        carry = Carry{};
        for (int guard = 0; guard < 10000000 && cur; ++guard) {
            auto it = movs.find(cur);
            if (it == movs.end()) return nullptr;
            const Movement& m = it->second;
            if (m.kind == MovKind::Null) { local = t - t0; remaining = 1e300; return &m; }
            double dur = m.duration > 0 ? m.duration : 0;
            if (t < t0 + dur) {
                local = t - t0;
                remaining = std::min(t0 + dur, ev->finish) - t;
                return &m;
            }
            carry = after(m, carry, dur);
            t0 += dur;
            cur = m.next;
        }
        return nullptr;
    }

    // A flap's step: turned from angle a0 to a1 about its axis, turning at `rate` at the step's end.
    RigidMotionStep flapStep(RigidMotionStep s, double a0, double a1, double rate) const {
        const Rigid r = rotationAbout(flapAxis0, flapAxis1, a1 - a0);
        for (int i = 0; i < 9; ++i) s.r[i] = r.r[i];
        s.centre = flapAxis0;  // p' = R (p - p0) + p0: the same map as r's
        const Vec3d a = flapAxis1 - flapAxis0;
        s.angVel = (rate / std::sqrt(norm2(a))) * a;
        return s;
    }
    // An irregular paddle's position (a piston's displacement or a flap's angle) and its rate at t.
    void irregularState(double t, double& x, double& v) const {
        if (irregular->spec().flap) irregular->flapMotion(t, x, v);
        else irregular->motion(t, x, v);
    }

    RigidMotionStep step(double t, double dt) {
        RigidMotionStep s;
        s.idBegin = idBegin;
        s.idEnd = idEnd;
        if (regular) {
            double d = regular->displacement(t + dt) - regular->displacement(t);
            double v = regular->velocity(t + dt);
            if (awas) {
                d += awas->correctionVelocity() * dt;
                v += awas->correctionVelocity();
                awas->advance(dt, v);
            }
            s.translation = d * pistonDir;
            s.linVel = v * pistonDir;
            return s;
        }
        if (irregular) {
            // The paddle's state at t is the one the last step ended with: one pass over the components a step.
            double x0 = irregularLast, x1, v1;
            if (irregularLastT != t) {
                double v0;
                irregularState(t, x0, v0);
            }
            irregularState(t + dt, x1, v1);
            irregularLastT = t + dt, irregularLast = x1;
            if (irregular->spec().flap) return flapStep(s, x0, x1, v1);
            s.translation = (x1 - x0) * pistonDir;
            s.linVel = v1 * pistonDir;
            return s;
        }
        if (flap) return flapStep(s, flap->angle(t), flap->angle(t + dt), flap->angularVelocity(t + dt));
        if (!waves.empty()) {
            double d = 0, v = 0;
            for (const auto& w : waves) {
                d += w.displacement(t + dt) - w.displacement(t);
                v += w.velocity(t + dt);
            }
            s.translation = d * pistonDir;
            s.linVel = v * pistonDir;
            return s;
        }
        Rigid total;
        double tau = t, end = t + dt;
        Vec3d vlin{0, 0, 0}, w{0, 0, 0}, wc{0, 0, 0};
        for (int guard = 0; tau < end - 1e-15 && guard < 1000; ++guard) {
            double local = 0, remaining = 0;
            Carry carry;
            const Movement* m = active(tau, local, remaining, carry);
            double seg = end - tau;
            if (m) {
                seg = std::min(seg, remaining);
            } else {
                // At rest until the next event starts, possibly inside this step.
                for (const auto& e : events)
                    if (e.start > tau && e.start < tau + seg) seg = e.start - tau;
            }
            if (seg <= 0) seg = end - tau;
            Rigid piece;
            vlin = {0, 0, 0};
            w = {0, 0, 0};
            if (m) switch (m->kind) {
                    case MovKind::Rect:
                        piece.b = seg * m->vel;
                        vlin = m->vel;
                        break;
                    case MovKind::RectAce: {
                        Vec3d v0 = startVelocity(*m, carry);
                        double a0 = local, a1 = local + seg;
                        piece.b = Vec3d{v0.x * seg + 0.5 * m->ace.x * (a1 * a1 - a0 * a0),
                                        v0.y * seg + 0.5 * m->ace.y * (a1 * a1 - a0 * a0),
                                        v0.z * seg + 0.5 * m->ace.z * (a1 * a1 - a0 * a0)};
                        vlin = v0 + a1 * m->ace;
                        break;
                    }
                    case MovKind::RectSinu: {
                        Movement ms = *m;
                        ms.phase = startPhase(*m, carry);
                        piece.b = sinuOffset(ms, local + seg) - sinuOffset(ms, local);
                        double e = 1e-6;
                        vlin = (1 / (2 * e)) * (sinuOffset(ms, local + seg + e) - sinuOffset(ms, local + seg - e));
                        break;
                    }
                    case MovKind::RotSinu: {
                        auto th = [&](double tau) {
                            return m->angAmpl * std::sin(m->angPhase + 2 * M_PI * m->angFreq * tau) -
                                   m->angAmpl * std::sin(m->angPhase);
                        };
                        piece = rotationAbout(m->p1, m->p2, th(local + seg) - th(local));
                        double rate = m->angAmpl * 2 * M_PI * m->angFreq *
                                      std::cos(m->angPhase + 2 * M_PI * m->angFreq * (local + seg));
                        Vec3d a = m->p2 - m->p1;
                        w = (rate / std::sqrt(norm2(a))) * a;
                        wc = m->p1;
                        break;
                    }
                    case MovKind::Cir: {
                        // The body translates with the reference point, which circles the axis at angVel.
                        auto refAt = [&](double tau) {
                            Rigid r = rotationAbout(m->p1, m->p2, m->angVel * tau);
                            const Vec3d& q = m->ref;
                            return Vec3d{r.r[0] * q.x + r.r[1] * q.y + r.r[2] * q.z + r.b.x,
                                         r.r[3] * q.x + r.r[4] * q.y + r.r[5] * q.z + r.b.y,
                                         r.r[6] * q.x + r.r[7] * q.y + r.r[8] * q.z + r.b.z};
                        };
                        Vec3d r1 = refAt(local + seg);
                        piece.b = r1 - refAt(local);
                        Vec3d a = m->p2 - m->p1;
                        Vec3d om = (m->angVel / std::sqrt(norm2(a))) * a, d = r1 - m->p1;
                        vlin = {om.y * d.z - om.z * d.y, om.z * d.x - om.x * d.z, om.x * d.y - om.y * d.x};
                        break;
                    }
                    case MovKind::RectFile: {
                        Vec3d s0, s1;
                        Vec3d p0 = tableAt(m->ft, m->fpos, local, s0), p1 = tableAt(m->ft, m->fpos, local + seg, s1);
                        piece.b = p1 - p0;
                        vlin = s1;
                        break;
                    }
                    case MovKind::RotFile: {
                        double s0, s1;
                        double a0 = tableAt(m->ft, m->fang, local, s0), a1 = tableAt(m->ft, m->fang, local + seg, s1);
                        piece = rotationAbout(m->p1, m->p2, a1 - a0);
                        Vec3d a = m->p2 - m->p1;
                        w = (s1 / std::sqrt(norm2(a))) * a;
                        wc = m->p1;
                        break;
                    }
                    case MovKind::Rot: {
                        piece = rotationAbout(m->p1, m->p2, m->angVel * seg);
                        Vec3d a = m->p2 - m->p1;
                        w = (m->angVel / std::sqrt(norm2(a))) * a;
                        wc = m->p1;
                        break;
                    }
                    default: break;
                }
            total = total.then(piece);
            tau += seg;
        }
        for (int i = 0; i < 9; ++i) s.r[i] = total.r[i];
        s.centre = {0, 0, 0};
        s.translation = total.b;
        // Velocity field v(p) = vlin + w x (p - wc), written about the origin.
        Vec3d wxc{w.y * wc.z - w.z * wc.y, w.z * wc.x - w.x * wc.z, w.x * wc.y - w.y * wc.x};
        s.linVel = vlin - wxc;
        s.angVel = w;
        return s;
    }
};

namespace {

// Rows of numbers from a motion data file ('#' comments; whitespace, ';' or ',' separated), with line numbers.
std::vector<std::pair<size_t, std::vector<double>>> readMotionTable(const std::string& path, const XMLElement* e) {
    std::ifstream f(path);
    if (!f)
        throw FormatError(path, std::string("motion file of <") + e->Name() + "> (line " +
                                    std::to_string(e->GetLineNum()) + ")", "cannot open the file");
    std::vector<std::pair<size_t, std::vector<double>>> rows;
    std::string line;
    for (size_t ln = 1; std::getline(f, line); ++ln) {
        auto hash = line.find('#');
        if (hash != std::string::npos) line.resize(hash);
        for (char& c : line)
            if (c == ';' || c == ',' || c == '\t' || c == '\r') c = ' ';
        std::istringstream in(line);
        std::vector<double> row;
        std::string word;
        while (in >> word) {
            char* end = nullptr;
            double v = std::strtod(word.c_str(), &end);
            if (end == word.c_str() || *end) throw FormatError(path, "", "'" + word + "' is not a number", -1, int(ln));
            row.push_back(v);
        }
        if (!row.empty()) rows.emplace_back(ln, std::move(row));
    }
    return rows;
}

}  // namespace

// <awas_zsurf>: active wave absorption of a regular-wave piston; every child is read or refused.
static AwasSpec awasSpec(const CaseXmlReader& rd, const XMLElement* aw, uint32_t mkbound, const RegularWaveSpec& w) {
    static const char* known[] = {"startawas", "swl", "elevation", "gaugex", "gaugey", "gaugezmin", "gaugezmax",
                                  "gaugedp", "coefmasslimit", "savedata", "limitace"};
    for (const XMLElement* c = aw->FirstChildElement(); c; c = c->NextSiblingElement()) {
        std::string n = c->Name();
        if (n.empty() || n[0] == '_') continue;
        if (n == "correction")
            rd.fail(c, "AWAS drift correction is not supported yet (comment it out as _correction, as the examples do)");
        if (std::find_if(std::begin(known), std::end(known), [&](const char* k) { return n == k; }) == std::end(known))
            rd.fail(c, "unknown element in <awas_zsurf> (known: startawas, swl, elevation, gaugex, gaugey, gaugezmin, "
                       "gaugezmax, gaugedp, coefmasslimit, savedata, limitace)");
    }
    const CaseConstants& k = rd.xml.constants();
    auto val = [&](const char* name, double def, bool req = false) {
        const XMLElement* e = aw->FirstChildElement(name);
        if (!e) {
            if (req) rd.fail(aw, std::string("missing <") + name + " value=...>");
            return def;
        }
        if (e->Attribute("valueh")) return rd.num(e, "valueh", 0, true) * k.h;  // in units of h
        return rd.num(e, "value", def, true);
    };
    AwasSpec a;
    a.mkbound = mkbound;
    a.start = val("startawas", w.start + w.rampPeriods * w.period);
    a.swl = val("swl", 0, true);
    a.elevationOrder = int(val("elevation", 2));
    if (a.elevationOrder != 1 && a.elevationOrder != 2) rd.fail(aw->FirstChildElement("elevation"), "elevation must be 1 or 2");
    a.gaugeX = val("gaugex", 5 * k.dp);
    a.gaugeY = val("gaugey", k.data2d ? k.data2dPosY : 0);
    a.hasZmin = aw->FirstChildElement("gaugezmin") != nullptr;
    a.hasZmax = aw->FirstChildElement("gaugezmax") != nullptr;
    a.zmin = val("gaugezmin", 0);
    a.zmax = val("gaugezmax", 0);
    if (a.hasZmin && a.hasZmax && !(a.zmax > a.zmin)) rd.fail(aw, "gaugezmax must be above gaugezmin");
    a.dz = val("gaugedp", 0.1) * k.dp;
    if (!(a.dz > 0)) rd.fail(aw->FirstChildElement("gaugedp"), "gaugedp must be positive");
    a.coefMassLimit = val("coefmasslimit", k.data2d ? 0.4 : 0.5);
    a.saveData = int(val("savedata", 0));
    if (a.saveData < 0 || a.saveData > 1)
        rd.fail(aw->FirstChildElement("savedata"), "savedata 0 (none) or 1 (a row per Part) is supported, not " +
                                                       std::to_string(a.saveData));
    a.limitAce = val("limitace", 2);
    if (a.limitAce < 0) rd.fail(aw->FirstChildElement("limitace"), "limitace must be 0 (no limit) or positive");
    return a;
}

// A wave paddle's children: each must be in `known` (or commented out with a leading '_').
static void refuseUnknownChildren(const CaseXmlReader& rd, const XMLElement* p, const std::vector<std::string>& known) {
    for (const XMLElement* c = p->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string n = c->Name();
        if (n.empty() || n[0] == '_' || std::find(known.begin(), known.end(), n) != known.end()) continue;
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        rd.fail(c, "unknown element in <" + std::string(p->Name()) + "> (known: " + list + ")");
    }
}

// A flap's hinge: its axis from flapaxis0 to flapaxis1 (two distinct points) into obj; returns variabledraft, the
// hinge's depth below the bed, which must leave it below the still water level.
static double readFlapHinge(const CaseXmlReader& rd, const XMLElement* p, double depth, BoundaryMotion::Object& obj) {
    const double draft = rd.childValue(p, "variabledraft", 0);
    if (!(depth + draft > 0))
        rd.fail(p->FirstChildElement("variabledraft"), "the hinge must lie below the still water level (depth + variabledraft > 0)");
    obj.flapAxis0 = rd.vec(p, "flapaxis0", {0, 0, 0}, true);
    obj.flapAxis1 = rd.vec(p, "flapaxis1", {0, 0, 0}, true);
    if (norm2(obj.flapAxis1 - obj.flapAxis0) == 0)
        rd.fail(p->FirstChildElement("flapaxis1"), "flapaxis0 and flapaxis1 must differ");
    return draft;
}

// What <piston> and <flap> share: the regular wave asked for and the paddle's timing.
static RegularWaveSpec regularWaveSpec(const CaseXmlReader& rd, const XMLElement* p, double gravity) {
    auto val = [&](const char* name, double def, bool req = false) { return rd.childValue(p, name, def, req); };
    RegularWaveSpec w;
    w.order = int(val("waveorder", 1));
    if (w.order != 1 && w.order != 2) rd.fail(p->FirstChildElement("waveorder"), "waveorder must be 1 or 2");
    w.depth = val("depth", 0, true);
    w.height = val("waveheight", 0, true);
    w.period = val("waveperiod", 0, true);
    if (w.depth <= 0 || w.height <= 0 || w.period <= 0) rd.fail(p, "depth, waveheight and waveperiod must be positive");
    w.start = val("start", 0);
    w.duration = val("duration", 0);
    if (w.duration < 0) rd.fail(p->FirstChildElement("duration"), "duration must be 0 (to the end) or positive");
    w.phase = val("phase", 0) * M_PI;
    w.rampPeriods = val("ramp", 0);
    if (w.rampPeriods < 0) rd.fail(p->FirstChildElement("ramp"), "ramp must be 0 or a positive number of periods");
    w.gainStroke = val("gainstroke", 1);
    w.g = gravity;
    return w;
}

// <piston>: regular waves of first or second order; every child is read or refused.
static std::unique_ptr<BoundaryMotion::Object> regularPiston(const CaseXmlReader& rd, const XMLElement* p, const MkBlock& b,
                                                             double gravity) {
    refuseUnknownChildren(rd, p, {"mkbound", "waveorder", "start", "duration", "depth", "pistondir", "waveheight",
                                  "waveperiod", "gainstroke", "phase", "ramp", "savemotion", "awas_zsurf"});
    const RegularWaveSpec w = regularWaveSpec(rd, p, gravity);
    auto obj = std::make_unique<BoundaryMotion::Object>();
    obj->idBegin = b.begin;
    obj->idEnd = b.begin + b.count;
    obj->regular.emplace(w);
    Vec3d dir = rd.vec(p, "pistondir", {1, 0, 0});
    if (norm2(dir) == 0) rd.fail(p->FirstChildElement("pistondir"), "pistondir must not be zero");
    obj->pistonDir = (1 / std::sqrt(norm2(dir))) * dir;
    char lbl[400];
    std::snprintf(lbl, sizeof lbl,
                  "piston mkbound %u: regular waves of order %d, H %g m, T %g s, depth %g m, wave length %.5f m, "
                  "stroke %.6f m, second-order amplitude %.6f m, ramp %g periods",
                  b.mkType, w.order, w.height, w.period, w.depth, obj->regular->wavelength(), obj->regular->stroke(),
                  obj->regular->secondOrderAmplitude(), w.rampPeriods);
    obj->label = lbl;
    if (const XMLElement* sm = p->FirstChildElement("savemotion")) {
        PaddleMotionFile& f = obj->saveMotion;
        f.on = true;
        f.mkbound = b.mkType;
        // Without periods and periodsteps (mdbc_06 gives neither) 24 periods of 20 samples, DesignSPHysics's defaults.
        f.time = sm->Attribute("time") ? rd.num(sm, "time", 0) : rd.num(sm, "periods", 24) * w.period;
        f.dt = sm->Attribute("timedt") ? rd.num(sm, "timedt", 0) : w.period / rd.num(sm, "periodsteps", 20);
        if (!(f.time > 0) || !(f.dt > 0)) rd.fail(sm, "the saved time span and its step must be positive");
        f.hasX = sm->Attribute("xpos") != nullptr;
        f.hasZ = sm->Attribute("zpos") != nullptr;
        f.x = rd.num(sm, "xpos", 0);
        f.z = rd.num(sm, "zpos", 0);
        if (f.hasZ && !f.hasX) rd.fail(sm, "zpos needs xpos");
    }
    if (const XMLElement* aw = p->FirstChildElement("awas_zsurf")) obj->awas.emplace(awasSpec(rd, aw, b.mkType, w), *obj->regular, obj->pistonDir);
    return obj;
}

// <flap>: regular waves of first order from a flap turning about an axis; every child is read or refused.
static std::unique_ptr<BoundaryMotion::Object> regularFlap(const CaseXmlReader& rd, const XMLElement* p, const MkBlock& b,
                                                            double gravity) {
    if (const XMLElement* c = p->FirstChildElement("savemotion"))
        rd.fail(c, "a flap's motion file is not written by sphcore yet: comment it out as <_savemotion>");
    if (const XMLElement* c = p->FirstChildElement("awas_zsurf"))
        rd.fail(c, "active absorption (AWAS) is for pistons only, as in DualSPHysics");
    refuseUnknownChildren(rd, p, {"mkbound", "waveorder", "start", "duration", "depth", "variabledraft", "flapaxis0",
                                  "flapaxis1", "waveheight", "waveperiod", "gainstroke", "phase", "ramp"});
    const RegularWaveSpec w = regularWaveSpec(rd, p, gravity);
    if (w.order == 2)
        rd.fail(p->FirstChildElement("waveorder"), "second-order waves from a flap are not generated by sphcore yet: "
                                                   "set waveorder to 1 (pistons generate both orders)");
    auto obj = std::make_unique<BoundaryMotion::Object>();
    obj->idBegin = b.begin;
    obj->idEnd = b.begin + b.count;
    const double draft = readFlapHinge(rd, p, w.depth, *obj);
    obj->flap.emplace(w, draft);
    char lbl[400];
    std::snprintf(lbl, sizeof lbl,
                  "flap mkbound %u: regular waves of order 1, H %g m, T %g s, depth %g m, hinge %g m below the bed, "
                  "wave length %.5f m, stroke at the still water level %.6f m (H/S %.5f), largest angle %.4f deg, "
                  "ramp %g periods",
                  b.mkType, w.height, w.period, w.depth, draft, obj->flap->surfaceMotion().wavelength(), obj->flap->stroke(),
                  obj->flap->heightToStroke(), std::atan(0.5 * obj->flap->stroke() / (w.depth + draft)) * 180 / M_PI,
                  w.rampPeriods);
    obj->label = lbl;
    return obj;
}

// <piston_spectrum>: irregular waves of first order from a spectrum; every child is read or refused.
// <flap_spectrum>: the same about a flap's axis (variabledraft, flapaxis0, flapaxis1 instead of pistondir).
static std::unique_ptr<BoundaryMotion::Object> irregularPaddle(const CaseXmlReader& rd, const XMLElement* p,
                                                                const MkBlock& b, double gravity) {
    const bool flap = std::string(p->Name()) == "flap_spectrum";
    const std::string tag = p->Name();
    std::vector<std::string> known = {"mkbound", "waveorder", "start", "duration", "depth", "spectrum",
                                      "discretization", "waveheight", "waveperiod", "peakcoef", "waves", "randomseed",
                                      "serieini", "ramptime"};
    for (const char* k : flap ? std::vector<const char*>{"variabledraft", "flapaxis0", "flapaxis1"}
                              : std::vector<const char*>{"pistondir"})
        known.push_back(k);
    for (const XMLElement* c = p->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string n = c->Name();
        if (n == "savemotion" || n == "saveserie" || n == "saveseriewaves" || n == "calcserielength")
            rd.fail(c, "the irregular paddle's files are not written by sphcore yet: comment it out as <_" + n + ">");
        if (n == "awas_zsurf") rd.fail(c, "AWAS for irregular waves is not supported by sphcore yet");
    }
    refuseUnknownChildren(rd, p, known);
    auto val = [&](const char* name, double def, bool req = false) { return rd.childValue(p, name, def, req); };
    auto word = [&](const char* name, const char* def) {
        const XMLElement* e = p->FirstChildElement(name);
        if (!e) return std::string(def);
        const char* v = e->Attribute("value");
        if (!v) rd.fail(e, "attribute 'value' is missing");
        std::string w = v;
        std::transform(w.begin(), w.end(), w.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
        return w;
    };
    const int order = int(val("waveorder", 1));
    if (order == 2)
        rd.fail(p->FirstChildElement("waveorder"), "second-order irregular waves (the bound long waves) are not "
                                                   "generated by sphcore yet: set waveorder to 1");
    if (order != 1) rd.fail(p->FirstChildElement("waveorder"), "waveorder must be 1 or 2");
    IrregularWaveSpec w;
    const std::string sp = word("spectrum", "jonswap");
    if (sp == "jonswap") w.spectrum.kind = SpectrumKind::Jonswap;
    else if (sp == "pierson-moskowitz") w.spectrum.kind = SpectrumKind::PiersonMoskowitz;
    else rd.fail(p->FirstChildElement("spectrum"), "spectrum '" + sp + "': expected jonswap or pierson-moskowitz");
    const std::string split = word("discretization", "stretched");
    if (split == "regular") w.split = SpectrumSplit::Regular;
    else if (split == "random") w.split = SpectrumSplit::Random;
    else if (split == "stretched" || split == "cosstretched")
        rd.fail(p->FirstChildElement("discretization") ? p->FirstChildElement("discretization") : p,
                "discretization '" + split + "' (DualSPHysics's default is stretched) is not supported by sphcore yet: "
                "set <discretization value=\"regular\"> or \"random\"");
    else rd.fail(p->FirstChildElement("discretization"), "discretization '" + split + "': expected regular, random, "
                                                         "stretched or cosstretched");
    w.depth = val("depth", 0, true);
    w.spectrum.hs = val("waveheight", 0, true);
    w.spectrum.tp = val("waveperiod", 0, true);
    if (w.depth <= 0 || w.spectrum.hs <= 0 || w.spectrum.tp <= 0)
        rd.fail(p, "depth, waveheight and waveperiod must be positive");
    w.spectrum.gamma = val("peakcoef", 3.3);
    if (!(w.spectrum.gamma >= 1)) rd.fail(p->FirstChildElement("peakcoef"), "peakcoef must be at least 1");
    const double waves = val("waves", 50);
    if (waves < 1 || waves != std::floor(waves)) rd.fail(p->FirstChildElement("waves"), "waves must be a whole number, at least 1");
    w.waves = int(waves);
    const double seed = val("randomseed", 0);
    if (seed < 0 || seed != std::floor(seed) || seed > 4294967295.0)
        rd.fail(p->FirstChildElement("randomseed"), "randomseed must be a whole number from 0 to 2^32 - 1");
    w.seed = uint32_t(seed);
    w.start = val("start", 0);
    w.duration = val("duration", 0);
    if (w.duration < 0) rd.fail(p->FirstChildElement("duration"), "duration must be 0 (to the end) or positive");
    w.rampTime = val("ramptime", 0);
    if (w.rampTime < 0) rd.fail(p->FirstChildElement("ramptime"), "ramptime must be 0 or positive");
    w.serieStart = val("serieini", 0);
    w.g = gravity;
    bool autofit = false;
    if (const XMLElement* si = p->FirstChildElement("serieini"); si && si->Attribute("autofit")) {
        const std::string a = si->Attribute("autofit");
        if (a != "true" && a != "false") rd.fail(si, "autofit must be true or false");
        autofit = a == "true";
    }
    auto obj = std::make_unique<BoundaryMotion::Object>();
    obj->idBegin = b.begin;
    obj->idEnd = b.begin + b.count;
    if (flap) {
        w.flap = true;
        w.hingeBelowBed = readFlapHinge(rd, p, w.depth, *obj);
    }
    obj->irregular.emplace(w);
    if (autofit) obj->irregular->setSerieStart(obj->irregular->quietStart(w.serieStart));
    if (!flap) {
        Vec3d dir = rd.vec(p, "pistondir", {1, 0, 0});
        if (norm2(dir) == 0) rd.fail(p->FirstChildElement("pistondir"), "pistondir must not be zero");
        obj->pistonDir = (1 / std::sqrt(norm2(dir))) * dir;
    }
    char lbl[400];
    std::snprintf(lbl, sizeof lbl,
                  "%s mkbound %u: irregular waves of order 1, %s Hs %g m, Tp %g s%s, depth %g m, %d waves "
                  "(%s) over %.4f-%.4f Hz, seed %u, series from %.4f s%s, ramp %g s",
                  tag.c_str(), b.mkType, w.spectrum.kind == SpectrumKind::Jonswap ? "JONSWAP" : "Pierson-Moskowitz", w.spectrum.hs,
                  w.spectrum.tp,
                  w.spectrum.kind == SpectrumKind::Jonswap ? (", gamma " + std::to_string(w.spectrum.gamma).substr(0, 5)).c_str() : "",
                  w.depth, w.waves, split.c_str(), obj->irregular->bandMin(), obj->irregular->bandMax(), w.seed,
                  obj->irregular->spec().serieStart, autofit ? " (autofit)" : "", w.rampTime);
    obj->label = lbl;
    return obj;
}

BoundaryMotion::BoundaryMotion(const CaseXml& xml, std::vector<std::string>& warnings) {
    CaseXmlReader rd{xml};
    std::vector<const MkBlock*> moving;
    for (const auto& b : xml.particles().blocks.blocks())
        if (b.type == ParticleType::Moving) moving.push_back(&b);
    XMLElement* ex = xml.execution();
    std::map<uint32_t, const MkBlock*> byMkbound;
    for (auto* b : moving) byMkbound[b->mkType] = b;

    // Piston wavemakers drive their block instead of an mvnull motion.
    std::map<uint32_t, XMLElement*> pistons;
    if (XMLElement* sp = ex->FirstChildElement("special"))
        if (XMLElement* wp = sp->FirstChildElement("wavepaddles"))
            for (XMLElement* p = wp->FirstChildElement(); p; p = p->NextSiblingElement()) {
                std::string n = p->Name();
                if (n.empty() || n[0] == '_') continue;
                if (n != "piston_solitary" && n != "piston" && n != "flap" && n != "piston_spectrum" &&
                    n != "flap_spectrum")
                    rd.fail(p, "wave paddle <" + n + "> is not supported yet (sphcore generates <piston> and <flap> "
                               "regular waves, <piston_spectrum> and <flap_spectrum> irregular waves and "
                               "<piston_solitary>)");
                const XMLElement* mk = p->FirstChildElement("mkbound");
                if (!mk) rd.fail(p, "missing <mkbound value=...>");
                uint32_t mkb = uint32_t(rd.num(mk, "value", 0, true));
                if (!byMkbound.count(mkb)) rd.fail(mk, "mkbound " + std::to_string(mkb) + " is not a moving block");
                if (pistons.count(mkb)) rd.fail(mk, "mkbound " + std::to_string(mkb) + " already has a wave paddle");
                pistons[mkb] = p;
            }
    const double gravity = std::sqrt(xml.constants().gravity[0] * xml.constants().gravity[0] +
                                     xml.constants().gravity[1] * xml.constants().gravity[1] +
                                     xml.constants().gravity[2] * xml.constants().gravity[2]);
    for (auto [mkb, p] : pistons) {
        if (std::string(p->Name()) == "piston") {
            objects_.push_back(regularPiston(rd, p, *byMkbound[mkb], gravity));
            continue;
        }
        if (std::string(p->Name()) == "piston_spectrum" || std::string(p->Name()) == "flap_spectrum") {
            objects_.push_back(irregularPaddle(rd, p, *byMkbound[mkb], gravity));
            continue;
        }
        if (std::string(p->Name()) == "flap") {
            objects_.push_back(regularFlap(rd, p, *byMkbound[mkb], gravity));
            continue;
        }
        auto obj = std::make_unique<Object>();
        const MkBlock* b = byMkbound[mkb];
        obj->idBegin = b->begin;
        obj->idEnd = b->begin + b->count;
        auto val = [&](const char* name, double def, bool req = false) { return rd.childValue(p, name, def, req); };
        int theory = int(val("theory", 2));
        if (theory < 1 || theory > 3) rd.fail(p, "theory must be 1 (Rayleigh), 2 (Boussinesq) or 3 (KdV)");
        int nwaves = int(val("waves", 1));
        if (nwaves < 1) rd.fail(p, "waves must be at least 1");
        double depth = val("depth", 0, true), height = val("waveheight", 0, true);
        const double g = gravity;
        double start = val("start", 0), dcoef = val("durationcoef", 1.1);
        obj->waves.emplace_back(SolitaryTheory(theory), depth, height, start, dcoef, g);
        for (int k = 2; k <= nwaves; ++k) {
            // Wave k starts startcoefK periods (durations) of wave k-1 after that wave's start.
            std::string n = std::to_string(k);
            double startCoef = val(("startcoef" + n).c_str(), 1);
            dcoef = val(("durationcoef" + n).c_str(), dcoef);
            height = val(("waveheight" + n).c_str(), height);
            start += startCoef * obj->waves.back().duration();
            obj->waves.emplace_back(SolitaryTheory(theory), depth, height, start, dcoef, g);
        }
        Vec3d dir = rd.vec(p, "pistondir", {1, 0, 0});
        obj->pistonDir = (1 / std::sqrt(norm2(dir))) * dir;
        obj->label = "piston_solitary mkbound " + std::to_string(mkb);
        if (obj->waves.front().breaking())
            warnings.push_back("piston_solitary: H/d = " + std::to_string(height / depth) +
                               " is above the breaking limit 0.78: the wave breaks at once (the run goes on)");
        objects_.push_back(std::move(obj));
    }

    XMLElement* mo = ex->FirstChildElement("motion");
    if (!mo) return;
    for (XMLElement* o = mo->FirstChildElement(); o; o = o->NextSiblingElement()) {
        std::string on = o->Name();
        if (on.empty() || on[0] == '_') continue;
        if (on != "objreal") {
            warnings.push_back("<" + on + "> (line " + std::to_string(o->GetLineNum()) +
                               ") in <motion> is not supported yet: virtual objects are ignored");
            continue;
        }
        uint32_t ref = uint32_t(rd.num(o, "ref", 0, true));
        if (ref >= moving.size()) rd.fail(o, "ref " + std::to_string(ref) + " but only " + std::to_string(moving.size()) + " moving blocks");
        if (pistons.count(moving[ref]->mkType)) continue;  // driven by its wave paddle
        auto obj = std::make_unique<Object>();
        obj->idBegin = moving[ref]->begin;
        obj->idEnd = moving[ref]->begin + moving[ref]->count;
        obj->label = "objreal ref " + std::to_string(ref);
        for (XMLElement* m = o->FirstChildElement(); m; m = m->NextSiblingElement()) {
            std::string n = m->Name();
            if (n.empty() || n[0] == '_') continue;
            if (n == "begin") {
                Event e;
                e.mov = int(rd.num(m, "mov", 0, true));
                e.start = rd.num(m, "start", 0);
                e.finish = rd.num(m, "finish", 1e300);
                obj->events.push_back(e);
                continue;
            }
            Movement mv;
            bool degrees = !m->Attribute("anglesunits") || std::string(m->Attribute("anglesunits")) != "radians";
            if (n == "wait") mv.kind = MovKind::Wait;
            else if (n == "mvnull") mv.kind = MovKind::Null;
            else if (n == "mvrect") { mv.kind = MovKind::Rect; mv.vel = rd.vec(m, "vel", {}, true); }
            else if (n == "mvrectace") {
                mv.kind = MovKind::RectAce;
                mv.ace = rd.vec(m, "ace", {}, true);
                mv.hasVelIni = m->FirstChildElement("velini") != nullptr;
                mv.velIni = rd.vec(m, "velini", {});
            } else if (n == "mvrectsinu") {
                mv.kind = MovKind::RectSinu;
                mv.freq = rd.vec(m, "freq", {}, true);
                mv.ampl = rd.vec(m, "ampl", {}, true);
                mv.hasPhase = m->FirstChildElement("phase") != nullptr;
                mv.phase = rd.vec(m, "phase", {});
            } else if (n == "mvrot") {
                mv.kind = MovKind::Rot;
                const XMLElement* v = m->FirstChildElement("vel");
                if (!v) rd.fail(m, "missing <vel ang=...>");
                mv.angVel = rd.num(v, "ang", 0, true) * (degrees ? M_PI / 180 : 1);
                mv.p1 = rd.vec(m, "axisp1", {}, true);
                mv.p2 = rd.vec(m, "axisp2", {}, true);
                if (norm2(mv.p2 - mv.p1) == 0) rd.fail(m, "axisp1 and axisp2 must differ");
            } else if (n == "mvrotsinu") {
                mv.kind = MovKind::RotSinu;
                double k = degrees ? M_PI / 180 : 1;
                const XMLElement* f = m->FirstChildElement("freq");
                const XMLElement* a = m->FirstChildElement("ampl");
                if (!f || !a) rd.fail(m, "missing <freq v=...> or <ampl v=...>");
                mv.angFreq = rd.num(f, "v", 0, true);
                mv.angAmpl = rd.num(a, "v", 0, true) * k;
                if (const XMLElement* ph = m->FirstChildElement("phase")) mv.angPhase = rd.num(ph, "v", 0, true) * k;
                mv.p1 = rd.vec(m, "axisp1", {}, true);
                mv.p2 = rd.vec(m, "axisp2", {}, true);
                if (norm2(mv.p2 - mv.p1) == 0) rd.fail(m, "axisp1 and axisp2 must differ");
            } else if (n == "mvcir") {
                mv.kind = MovKind::Cir;
                const XMLElement* v = m->FirstChildElement("vel");
                if (!v) rd.fail(m, "missing <vel ang=...>");
                mv.angVel = rd.num(v, "ang", 0, true) * (degrees ? M_PI / 180 : 1);
                mv.ref = rd.vec(m, "ref", {}, true);
                mv.p1 = rd.vec(m, "axisp1", {}, true);
                mv.p2 = rd.vec(m, "axisp2", {}, true);
                if (norm2(mv.p2 - mv.p1) == 0) rd.fail(m, "axisp1 and axisp2 must differ");
            } else if (n == "mvrectfile" || n == "mvfile" || n == "mvrotfile") {
                bool rot = n == "mvrotfile";
                mv.kind = rot ? MovKind::RotFile : MovKind::RectFile;
                const XMLElement* f = m->FirstChildElement("file");
                if (!f || !f->Attribute("name")) rd.fail(m, "missing <file name=...>");
                std::string name = f->Attribute("name");
                std::string dir = std::filesystem::path(xml.path()).parent_path().string();
                std::string path = (name.find('/') == std::string::npos && !dir.empty()) ? dir + "/" + name : name;
                int ftime = int(rd.num(f, "fieldtime", 0));
                int fx = int(rd.num(f, "fieldx", -1)), fy = int(rd.num(f, "fieldy", -1)), fz = int(rd.num(f, "fieldz", -1));
                auto rows = readMotionTable(path, m);
                if (rows.size() < 2) rd.fail(m, "motion file " + path + " needs at least two rows");
                double k = degrees ? M_PI / 180 : 1;
                auto col = [&](const std::vector<double>& r, int c, size_t line) {
                    if (c < 0) return 0.0;
                    if (size_t(c) >= r.size())
                        rd.fail(m, path + ":" + std::to_string(line) + ": no column " + std::to_string(c));
                    return r[size_t(c)];
                };
                for (size_t i = 0; i < rows.size(); ++i) {
                    const auto& r = rows[i].second;
                    mv.ft.push_back(col(r, ftime, rows[i].first) - col(rows[0].second, ftime, rows[0].first));
                    if (i && mv.ft[i] <= mv.ft[i - 1]) rd.fail(m, path + ":" + std::to_string(rows[i].first) + ": times must increase");
                    if (rot) {
                        mv.fang.push_back((col(r, 1, rows[i].first) - col(rows[0].second, 1, rows[0].first)) * k);
                    } else {
                        const auto& r0 = rows[0].second;
                        mv.fpos.push_back({col(r, fx, rows[i].first) - col(r0, fx, rows[0].first),
                                           col(r, fy, rows[i].first) - col(r0, fy, rows[0].first),
                                           col(r, fz, rows[i].first) - col(r0, fz, rows[0].first)});
                    }
                }
                if (rot) {
                    mv.p1 = rd.vec(m, "axisp1", {}, true);
                    mv.p2 = rd.vec(m, "axisp2", {}, true);
                    if (norm2(mv.p2 - mv.p1) == 0) rd.fail(m, "axisp1 and axisp2 must differ");
                }
            } else {
                warnings.push_back("motion <" + n + "> (line " + std::to_string(m->GetLineNum()) +
                                   ") is not supported yet: that object keeps still during it");
            }
            int id = int(rd.num(m, "id", 0, true));
            mv.duration = mv.kind == MovKind::Null ? 0 : rd.num(m, "duration", 0, mv.kind != MovKind::Null);
            mv.next = int(rd.num(m, "next", 0));
            obj->movs[id] = mv;
        }
        objects_.push_back(std::move(obj));
    }
}

BoundaryMotion::BoundaryMotion() = default;
BoundaryMotion::~BoundaryMotion() = default;
BoundaryMotion::BoundaryMotion(BoundaryMotion&&) noexcept = default;
BoundaryMotion& BoundaryMotion::operator=(BoundaryMotion&&) noexcept = default;

void rotateNormals(const std::vector<RigidMotionStep>& steps, std::vector<Vec3f>& normalById) {
    for (const auto& m : steps) {
        const bool turns = m.r[0] != 1 || m.r[4] != 1 || m.r[8] != 1 || m.r[1] != 0 || m.r[2] != 0 || m.r[3] != 0 ||
                           m.r[5] != 0 || m.r[6] != 0 || m.r[7] != 0;
        if (!turns) continue;
        for (uint32_t id = m.idBegin; id < m.idEnd && id < normalById.size(); ++id)
            normalById[id] = rotateByStep(m, normalById[id]);
    }
}

void BoundaryMotion::step(double t, double dt, std::vector<RigidMotionStep>& out) {
    out.clear();
    for (const auto& o : objects_) out.push_back(o->step(t, dt));
}

bool BoundaryMotion::hasAwas() const {
    for (const auto& o : objects_)
        if (o->awas) return true;
    return false;
}

double BoundaryMotion::awasStart() const {
    double t = 1e300;
    for (const auto& o : objects_)
        if (o->awas) t = std::min(t, o->awas->spec().start);
    return t;
}

void BoundaryMotion::locatePaddles(const ParticleState& s, double t, double domainZmin, double domainZmax) {
    for (auto& o : objects_) {
        if (!o->awas) continue;
        double front = -1e300;
        for (size_t i = 0; i < s.nBound; ++i)
            if (s.idp[i] >= o->idBegin && s.idp[i] < o->idEnd)
                front = std::max(front, s.pos[i].x * o->pistonDir.x + s.pos[i].y * o->pistonDir.y +
                                            s.pos[i].z * o->pistonDir.z);
        o->awas->locate(front - o->regular->displacement(t), domainZmin, domainZmax);
    }
}

void BoundaryMotion::calibrateGauges(const ColumnSampler& sample) {
    for (auto& o : objects_) {
        if (!o->awas) continue;
        sample(o->awas->column(0), columnSums_);
        o->awas->calibrate(columnSums_);
    }
}

std::vector<std::string> BoundaryMotion::describeAwas() const {
    std::vector<std::string> d;
    for (const auto& o : objects_) {
        if (!o->awas) continue;
        const AwasSpec& a = o->awas->spec();
        char b[400];
        std::snprintf(b, sizeof b,
                      "AWAS of piston mkbound %u from t=%g s: gauge %g m in front of the paddle, z %g to %g step %g, "
                      "kernel sum %g, still-water offset of the gauge %.5f m, acceleration limit %g",
                      a.mkbound, a.start, a.gaugeX, a.zmin, a.zmax, a.dz, a.coefMassLimit, o->awas->stillWaterOffset(),
                      a.limitAce);
        d.push_back(b);
    }
    return d;
}

void BoundaryMotion::absorb(double t, double dt, const ColumnSampler& sample) {
    for (auto& o : objects_) {
        if (!o->awas || !o->awas->active(t)) continue;
        sample(o->awas->column(t), columnSums_);
        o->awas->measure(t, dt, columnSums_);
    }
}

std::vector<std::string> BoundaryMotion::saveAwasRows(double t, const std::string& outDir, const ColumnSampler& sample) {
    std::vector<std::string> files;
    for (auto& o : objects_) {
        if (!o->awas || o->awas->spec().saveData < 1) continue;
        sample(o->awas->column(t), columnSums_);
        o->awas->measure(t, 0, columnSums_);  // dt 0: the correction stays as the step set it
        o->awas->addRow(t);
        files.push_back(outDir + "/" + o->awas->fileName());
        writeFileAtomic(files.back(), o->awas->csv());
    }
    return files;
}

std::vector<std::string> BoundaryMotion::savePaddleMotion(const std::string& outDir, double tmax) const {
    std::vector<std::string> files;
    for (const auto& o : objects_) {
        if (!o->regular || !o->saveMotion.on) continue;
        files.push_back(outDir + "/" + paddleMotionFileName(o->saveMotion.mkbound));
        writePaddleMotionCsv(files.back(), *o->regular, o->pistonDir, o->saveMotion, tmax);
    }
    return files;
}

std::vector<std::string> BoundaryMotion::describe() const {
    std::vector<std::string> d;
    for (const auto& o : objects_) {
        std::string s = o->label + ": ids " + std::to_string(o->idBegin) + "-" + std::to_string(o->idEnd - 1);
        for (size_t k = 0; k < o->waves.size(); ++k) {
            const auto& w = o->waves[k];
            char b[240];
            std::snprintf(b, sizeof b, "; wave %zu: wave length %.4f m, celerity %.5f m/s, generation time %.5f s, stroke %.5f m",
                          k + 1, w.wavelength(), w.celerity(), w.duration(), w.stroke());
            s += b;
        }
        d.push_back(s);
    }
    return d;
}

}  // namespace coast::sph
