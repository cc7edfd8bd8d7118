#include "floating_bodies.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cstring>
#include <map>

#include "case_xml_reader.h"

namespace coast::sph {

using tinyxml2::XMLElement;

std::optional<double> ImposedVelocityTable::at(double t, int k) const {
    if (rows.empty() || t < rows.front().t) return std::nullopt;
    // The last row at or before t (of rows repeated at one time, the later one holds from then on).
    size_t i = 0;
    while (i + 1 < rows.size() && rows[i + 1].t <= t) ++i;
    const Row& a = rows[i];
    if (!a.v[k]) return std::nullopt;  // a none row frees the component until the next row
    if (i + 1 == rows.size() || !rows[i + 1].v[k]) return a.v[k];  // held up to a none row, and after the last
    const Row& b = rows[i + 1];
    const double w = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1;
    return *a.v[k] + w * (*b.v[k] - *a.v[k]);
}

namespace {

// "none" leaves the component free; anything else must be a number.
std::optional<double> noneOrNumber(const CaseXmlReader& rd, const XMLElement* e, const char* a) {
    const char* v = e->Attribute(a);
    if (!v) rd.fail(e, std::string("attribute '") + a + "' is missing (a number, or none for a free component)");
    if (std::strcmp(v, "none") == 0) return std::nullopt;
    return rd.num(e, a, 0, true);
}

ImposedVelocityTable velocityTable(const CaseXmlReader& rd, const XMLElement* e) {
    if (e->Attribute("file"))
        rd.fail(e, "velocities from a file are not supported yet (give them as <vel time x y z> rows)");
    ImposedVelocityTable tab;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        std::string n = c->Name();
        if (n.empty() || n[0] == '_') continue;
        if (n != "vel") rd.fail(c, "unknown element in <" + std::string(e->Name()) + "> (known: vel)");
        ImposedVelocityTable::Row r;
        r.t = rd.num(c, "time", 0, true);
        if (!tab.rows.empty() && r.t < tab.rows.back().t) rd.fail(c, "times must not decrease");
        r.v[0] = noneOrNumber(rd, c, "x");
        r.v[1] = noneOrNumber(rd, c, "y");
        r.v[2] = noneOrNumber(rd, c, "z");
        tab.rows.push_back(r);
    }
    if (tab.rows.empty()) rd.fail(e, "holds no <vel> rows");
    return tab;
}

Mat3 inertiaOf(const CaseXmlReader& rd, const XMLElement* e) {
    Mat3 m;
    if (e->Attribute("x") || e->Attribute("y") || e->Attribute("z")) {  // the diagonal
        m.m[0] = rd.num(e, "x", 0, true), m.m[4] = rd.num(e, "y", 0, true), m.m[8] = rd.num(e, "z", 0, true);
        return m;
    }
    int row = 0;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        std::string n = c->Name();
        if (n.empty() || n[0] == '_') continue;
        if (n != "values" || row >= 3) rd.fail(c, "<inertia> holds x y z attributes or three <values> rows");
        for (int col = 0; col < 3; ++col) {
            const char a[4] = {'v', char('1' + row), char('1' + col), '\0'};  // v11 .. v33
            m.m[3 * row + col] = rd.num(c, a, 0, true);
        }
        ++row;
    }
    if (row != 3) rd.fail(e, "<inertia> holds x y z attributes or three <values> rows");
    return m;
}

Vec3d dofOf(const CaseXmlReader& rd, const XMLElement* e) {
    Vec3d d{rd.num(e, "x", 1), rd.num(e, "y", 1), rd.num(e, "z", 1)};
    for (double v : {d.x, d.y, d.z})
        if (v != 0 && v != 1) rd.fail(e, "a degree of freedom is 1 (free) or 0 (held)");
    return d;
}

}  // namespace

FloatingBodies::FloatingBodies(const CaseXml& xml, bool twoD, double gx, double gy, double gz)
    : gravity_{gx, gy, gz} {
    CaseXmlReader rd{xml};
    const XMLElement* ex = xml.execution();
    const XMLElement* parts = ex ? ex->FirstChildElement("particles") : nullptr;
    if (!parts) return;
    for (const XMLElement* f = parts->FirstChildElement("floating"); f; f = f->NextSiblingElement("floating")) {
        FloatingBody b;
        b.mkbound = uint32_t(rd.num(f, "mkbound", 0, true));
        b.mk = uint32_t(rd.num(f, "mk", 0, true));
        b.idBegin = uint32_t(rd.num(f, "begin", 0, true));
        b.idEnd = b.idBegin + uint32_t(rd.num(f, "count", 0, true));
        bool haveMass = false, haveMassp = false, haveCentre = false, haveInertia = false;
        for (const XMLElement* c = f->FirstChildElement(); c; c = c->NextSiblingElement()) {
            const std::string n = c->Name();
            if (n.empty() || n[0] == '_') continue;
            if (n == "massbody") b.props.mass = rd.num(c, "value", 0, true), haveMass = true;
            else if (n == "masspart") b.massp = rd.num(c, "value", 0, true), haveMassp = true;
            else if (n == "center") b.state.centre = {rd.num(c, "x", 0, true), rd.num(c, "y", 0, true), rd.num(c, "z", 0, true)}, haveCentre = true;
            else if (n == "inertia") b.props.inertia0 = inertiaOf(rd, c), haveInertia = true;
            else if (n == "translationDOF") b.props.translationDof = dofOf(rd, c);
            else if (n == "rotationDOF") b.props.rotationDof = dofOf(rd, c);
            else if (n == "linearvelini") b.state.linVel = {rd.num(c, "x", 0), rd.num(c, "y", 0), rd.num(c, "z", 0)};
            else if (n == "angularvelini") b.state.angVel = {rd.num(c, "x", 0), rd.num(c, "y", 0), rd.num(c, "z", 0)};
            else if (n == "linearvel") b.linear = velocityTable(rd, c);
            else if (n == "angularvel") b.angular = velocityTable(rd, c);
            else if (n == "linearforce" || n == "angularforce")
                rd.fail(c, "imposed forces on a floating body are not supported yet");
            else
                rd.fail(c, "unknown element in <floating> (known: massbody, masspart, center, inertia, translationDOF, "
                           "rotationDOF, linearvelini, angularvelini, linearvel, angularvel)");
        }
        if (!haveMass || !haveMassp || !haveCentre || !haveInertia)
            rd.fail(f, "a floating body needs <massbody>, <masspart>, <center> and <inertia> (GenCase writes them)");
        if (!(b.props.mass > 0) || !(b.massp > 0)) rd.fail(f, "massbody and masspart must be positive");
        if (twoD) {  // the body moves in the x-z plane and turns about y only, whatever the tables say
            b.props.translationDof.y = 0;
            b.props.rotationDof.x = b.props.rotationDof.z = 0;
            b.state.linVel.y = 0;
            b.state.angVel.x = b.state.angVel.z = 0;
        }
        Mat3 inv;
        if (!inverted(b.props.inertia0, inv)) rd.fail(f, "the inertia tensor of the body is singular");
        b.state.linVel = masked(b.state.linVel, b.props.translationDof);
        b.state.angVel = masked(b.state.angVel, b.props.rotationDof);
        b.start = b.state;
        bodies_.push_back(b);
    }
    if (bodies_.empty()) return;
    const CaseParameter* alg = xml.parameter("RigidAlgorithm");
    if (alg && alg->value != "1") {
        const XMLElement* e = ex;
        throw FormatError(xml.path(), std::string("<") + e->Name() + "><parameters>",
                          "RigidAlgorithm=" + alg->value +
                              " is not supported: sphcore's floating bodies meet the walls and each other through the "
                              "SPH pair terms (RigidAlgorithm=1), not through collision-free, DEM or Chrono contact",
                          -1, alg->line);
    }
    ftPause_ = xml.parameterDouble("FtPause", 0);
}

std::vector<int16_t> FloatingBodies::bodyById(size_t nBound) const {
    if (bodies_.empty()) return {};
    std::vector<int16_t> v(nBound, int16_t(-1));
    for (size_t k = 0; k < bodies_.size(); ++k)
        for (uint32_t id = bodies_[k].idBegin; id < bodies_[k].idEnd && id < nBound; ++id) v[id] = int16_t(k);
    return v;
}

std::vector<Vec3d> FloatingBodies::centres() const {
    std::vector<Vec3d> c;
    for (const auto& b : bodies_) c.push_back(b.state.centre);
    return c;
}

std::vector<double> FloatingBodies::particleMasses() const {
    std::vector<double> m;
    for (const auto& b : bodies_) m.push_back(b.massp);
    return m;
}

std::vector<std::string> FloatingBodies::describe() const {
    std::vector<std::string> out;
    char buf[320];
    for (const auto& b : bodies_) {
        std::snprintf(buf, sizeof buf,
                      "floating mkbound %u: %u particles, mass %g kg (%g kg each in the pair terms), centre (%g, %g, %g)%s",
                      b.mkbound, b.idEnd - b.idBegin, b.props.mass, b.massp, b.state.centre.x, b.state.centre.y,
                      b.state.centre.z, b.linear.empty() && b.angular.empty() ? "" : ", velocities imposed in part");
        out.push_back(buf);
    }
    if (ftPause_ > 0) {
        std::snprintf(buf, sizeof buf, "floating bodies held still until FtPause = %g s", ftPause_);
        out.push_back(buf);
    }
    return out;
}

void FloatingBodies::keepClearOfPeriodicSides(const CellGrid& grid, const ParticleState& s, double margin) {
    if (!grid.periodic()) return;
    periodicGrid_ = grid;
    periodicMargin_ = margin;
    reach_.assign(bodies_.size(), 0.0);
    for (size_t i = 0; i < s.nBound; ++i) {
        const int k = s.bodyById.empty() ? -1 : s.bodyById[s.idp[i]];
        if (k >= 0) reach_[size_t(k)] = std::max(reach_[size_t(k)], std::sqrt(norm2(s.pos[i] - bodies_[size_t(k)].state.centre)));
    }
    checkPeriodicSides(0);
}

void FloatingBodies::checkPeriodicSides(double t) const {
    if (!periodicGrid_) return;
    const CellGrid& g = *periodicGrid_;
    for (size_t k = 0; k < bodies_.size(); ++k) {
        const Vec3d c = bodies_[k].state.centre;
        const double r = reach_[k] + periodicMargin_;
        auto side = [&](bool per, double centre, double lo, double len, const char* axis) {
            if (!per || (centre - r >= lo && centre + r <= lo + len)) return;
            char b[400];
            std::snprintf(b, sizeof b,
                          "floating body mkbound %u at t=%.6f s: centre %s = %.6f m with particles up to %.6f m from it "
                          "comes within %.6f m (2h) of the periodic sides %s = %.6f and %.6f m; bodies crossing a "
                          "periodic side are not supported",
                          bodies_[k].mkbound, t, axis, centre, reach_[k], periodicMargin_, axis, lo, lo + len);
            throw std::runtime_error(b);
        };
        side(g.perX, c.x, g.min.x, g.period.x, "x");
        side(g.perY, c.y, g.min.y, g.period.y, "y");
        side(g.perZ, c.z, g.min.z, g.period.z, "z");
    }
}

void FloatingBodies::setSums(const std::vector<BodyForceSums>& sums) {
    for (size_t k = 0; k < bodies_.size(); ++k) {
        FloatingBody& b = bodies_[k];
        b.sums = sums[k];
        b.accel = rigidBodyAcceleration(b.props, b.state, b.sums, gravity_);
    }
}

void FloatingBodies::impose(const FloatingBody& b, double t, Vec3d& lin, Vec3d& ang) const {
    if (t < ftPause_) {
        lin = ang = Vec3d{0, 0, 0};
        return;
    }
    double* l[3] = {&lin.x, &lin.y, &lin.z};
    double* a[3] = {&ang.x, &ang.y, &ang.z};
    for (int k = 0; k < 3; ++k) {
        if (auto v = b.linear.at(t, k)) *l[k] = *v;
        if (auto v = b.angular.at(t, k)) *a[k] = *v;
    }
    lin = masked(lin, b.props.translationDof);
    ang = masked(ang, b.props.rotationDof);
}

RigidMotionStep FloatingBodies::motionStep(const FloatingBody& b, const RigidBodyState& from,
                                           const RigidBodyState& to) const {
    RigidMotionStep m;
    m.idBegin = b.idBegin;
    m.idEnd = b.idEnd;
    const Mat3 r = to.orientation * transposed(from.orientation);
    std::copy(std::begin(r.m), std::end(r.m), m.r);
    m.centre = from.centre;
    m.translation = to.centre - from.centre;
    m.linVel = to.linVel;
    m.angVel = to.angVel;
    return m;
}

// A body's state dt after `s`, where its velocities are then lin and ang: the centre and the orientation move
// with the mean of the old and new velocities (exact for a constant acceleration).
static RigidBodyState advanced(const RigidBodyState& s, double dt, const Vec3d& linImposed, const Vec3d& angImposed) {
    RigidBodyState e = s;
    e.linVel = linImposed;
    e.angVel = angImposed;
    e.centre = s.centre + (0.5 * dt) * (s.linVel + e.linVel);
    e.orientation = rotationOf((0.5 * dt) * (s.angVel + e.angVel)) * s.orientation;
    return e;
}

void FloatingBodies::advanceAll(bool fromStepStart, double t, double dt, std::vector<RigidMotionStep>& out) {
    out.clear();
    for (auto& b : bodies_) {
        const RigidBodyState& base = fromStepStart ? b.start : b.state;
        Vec3d lin = base.linVel + dt * b.accel.linear, ang = base.angVel + dt * b.accel.angular;
        impose(b, t + dt, lin, ang);
        const RigidBodyState e = advanced(base, dt, lin, ang);
        out.push_back(motionStep(b, b.state, e));
        b.state = e;
    }
    checkPeriodicSides(t + dt);
}

void FloatingBodies::verletStep(double t, double dt, std::vector<RigidMotionStep>& out) { advanceAll(false, t, dt, out); }

void FloatingBodies::symplecticPredict(double t, double dt, std::vector<RigidMotionStep>& out) {
    out.clear();
    const double h = 0.5 * dt;
    for (auto& b : bodies_) {
        b.start = b.state;
        RigidBodyState m = b.state;  // half step: positions with the step-start velocities
        m.centre = b.state.centre + h * b.state.linVel;
        m.orientation = rotationOf(h * b.state.angVel) * b.state.orientation;
        Vec3d lin = b.state.linVel + h * b.accel.linear, ang = b.state.angVel + h * b.accel.angular;
        impose(b, t + h, lin, ang);
        m.linVel = lin;
        m.angVel = ang;
        out.push_back(motionStep(b, b.state, m));
        b.state = m;
    }
}

void FloatingBodies::symplecticCorrect(double t, double dt, std::vector<RigidMotionStep>& out) {
    advanceAll(true, t, dt, out);
}

}  // namespace coast::sph
