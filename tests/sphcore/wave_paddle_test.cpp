// Regular-wave piston: against linear theory's limits and against the real solver's run of DualSPHysics's
// main_10 piston flume (its WavePaddle CSV and the piston particles in its Part files).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "coast/case_xml.h"
#include "coast/error.h"
#include "coast/particle_files.h"
#include "physics/flap_regular.h"
#include "physics/irregular_paddle.h"
#include "physics/wave_spectrum.h"
#include "physics/piston_regular.h"
#include "solver/boundary_motion.h"
#include "test_support.h"

using namespace coast;
using namespace coast::sph;

namespace {

const char* kCase = "main_10_CasePistonWallAWAS_REG";

std::filesystem::path caseXml() { return test::referenceDir() / "gencase_examples" / kCase / (std::string(kCase) + ".xml"); }
std::filesystem::path solverRun() { return test::referenceDir() / "solver_examples" / kCase; }

std::vector<std::string> lines(const std::filesystem::path& p) {
    std::ifstream f(p);
    std::vector<std::string> v;
    for (std::string l; std::getline(f, l);) v.push_back(l);
    return v;
}

std::vector<double> numbers(const std::string& line) {
    std::vector<double> v;
    std::stringstream in(line);
    for (std::string c; std::getline(in, c, ';');) v.push_back(std::stod(c));
    return v;
}

RegularWaveSpec main10Spec() {  // H 0.15 m, T 2 s, d 0.66 m, second order, one period of ramp
    RegularWaveSpec s;
    s.order = 2, s.depth = 0.66, s.height = 0.15, s.period = 2, s.rampPeriods = 1;
    return s;
}

}  // namespace

TEST(PistonRegular, LinearWavemakerTheoryLimits) {
    // The dispersion relation holds, and the piston's H/S0 tends to kd in shallow water and to 2 in deep water.
    for (double T : {0.8, 2.0, 12.0}) {
        RegularWaveSpec s = main10Spec();
        s.period = T, s.order = 1, s.rampPeriods = 0;
        PistonRegular p(s);
        const double w = 2 * M_PI / T, k = p.waveNumber();
        EXPECT_NEAR(w * w, 9.81 * k * std::tanh(k * 0.66), 1e-12 * w * w) << T;
        const double m1 = s.height / p.stroke(), kd = k * 0.66;
        if (kd < 0.1) {
            EXPECT_NEAR(m1 / kd, 1, 0.01) << T;
        }
        if (kd > 3) {
            EXPECT_NEAR(m1, 2, 0.02) << T;
        }
        EXPECT_EQ(p.secondOrderAmplitude(), 0);
    }
}

TEST(PistonRegular, RampStartsAtRestAndJoinsTheWaveSmoothly) {
    PistonRegular p(main10Spec());
    EXPECT_EQ(p.displacement(0), 0);
    EXPECT_EQ(p.velocity(0), 0);
    EXPECT_EQ(p.displacement(-1), 0);
    for (double t = 0.013; t < 7; t += 0.0731) {  // the velocity is the displacement's derivative, ramp included
        const double e = 1e-6;
        EXPECT_NEAR((p.displacement(t + e) - p.displacement(t - e)) / (2 * e), p.velocity(t), 1e-7) << t;
    }
    const double T = 2;  // after the ramp the motion repeats every period
    EXPECT_NEAR(p.displacement(2.3), p.displacement(2.3 + 3 * T), 1e-12);
    EXPECT_NEAR(p.velocity(T - 1e-9), p.velocity(T + 1e-9), 1e-6);  // no kink where the ramp ends
}

TEST(PistonRegular, DurationHoldsThePaddle) {
    RegularWaveSpec s = main10Spec();
    s.start = 1, s.duration = 3.3;
    PistonRegular p(s);
    EXPECT_EQ(p.displacement(0.9), 0);
    EXPECT_EQ(p.velocity(4.5), 0);
    EXPECT_EQ(p.displacement(4.5), p.displacement(4.3));
    EXPECT_NE(p.displacement(4.3), 0);
}

// The real solver's WavePaddle_mkb0010.csv of main_10: the paddle position and the first- and second-order
// elevation and orbital velocity at (6 m, -0.26 m), 401 rows. Ours from the same Case.xml, for the same 5 s run.
TEST(PistonRegular, WritesTheRealSolversPaddleFile) {
    COAST_REQUIRE_REFERENCE();
    CaseXml xml = CaseXml::load(caseXml().string());
    std::vector<std::string> warnings;
    BoundaryMotion m(xml, warnings);
    auto dir = test::scratchDir("paddle_csv");
    auto files = m.savePaddleMotion(dir.string(), 5.0);
    ASSERT_EQ(files.size(), 1u);
    EXPECT_EQ(std::filesystem::path(files[0]).filename(), "WavePaddle_mkb0010.csv");
    auto ours = lines(files[0]), ref = lines(solverRun() / "WavePaddle_mkb0010.csv");
    ASSERT_EQ(ours.size(), ref.size());
    ASSERT_EQ(ref.size(), 18u + 401u);
    for (size_t i = 0; i < 18; ++i) EXPECT_EQ(ours[i], ref[i]) << "header line " << i + 1;
    double worst = 0;
    for (size_t i = 18; i < ref.size(); ++i) {
        auto a = numbers(ours[i]), b = numbers(ref[i]);
        ASSERT_EQ(a.size(), 8u);
        ASSERT_EQ(b.size(), 8u);
        for (size_t j = 0; j < 8; ++j) worst = std::max(worst, std::fabs(a[j] - b[j]));
    }
    EXPECT_LE(worst, 1.0000001e-6);  // the last printed digit (both are rounded to 6 decimals)
}

// The piston particles of the real solver's Part files every 0.5 s up to 5 s: their displacement from Part 0
// against ours at the Part's time, and their velocity.
TEST(PistonRegular, MovesThePistonAsTheRealSolverDid) {
    COAST_REQUIRE_REFERENCE();
    CaseXml xml = CaseXml::load(caseXml().string());
    std::vector<std::string> warnings;
    BoundaryMotion m(xml, warnings);
    const auto data = solverRun() / "data";
    auto read = [](const std::filesystem::path& f, std::vector<uint32_t>& idp, std::vector<double>& pos,
                   std::vector<float>& vel) {
        PartDataFile pf = PartDataFile::open(f.string());
        idp.resize(pf.count()), pos.resize(3 * pf.count()), vel.resize(3 * pf.count());
        pf.readIdp(idp);
        pf.readPos(std::span<double>(pos));
        pf.readVel(vel);
        return pf.state().timeStep;
    };
    std::vector<uint32_t> id0, idk;
    std::vector<double> p0, pk;
    std::vector<float> v0, vk;
    read(data / "Part_0000.bi4", id0, p0, v0);
    std::map<uint32_t, double> x0;
    for (size_t i = 0; i < id0.size(); ++i)
        if (id0[i] >= 526 && id0[i] < 676) x0[id0[i]] = p0[3 * i];  // mkbound 10: ids 526-675
    ASSERT_EQ(x0.size(), 150u);
    std::vector<RigidMotionStep> steps;
    double worstX = 0, worstV = 0;
    for (int k = 10; k <= 100; k += 10) {
        char name[32];
        std::snprintf(name, sizeof name, "Part_%04d.bi4", k);
        const double t = read(data / name, idk, pk, vk);
        m.step(0, t, steps);  // from rest to the Part's time in one rigid step
        ASSERT_EQ(steps.size(), 1u);
        for (size_t i = 0; i < idk.size(); ++i) {
            auto it = x0.find(idk[i]);
            if (it == x0.end()) continue;
            worstX = std::max(worstX, std::fabs(pk[3 * i] - it->second - steps[0].translation.x));
            worstV = std::max(worstV, std::fabs(vk[3 * i] - steps[0].linVel.x));
        }
    }
    // The real solver moves the piston by its velocity step by step; its path drifts from the closed form by
    // about 1e-5 m, against a 0.166 m stroke. Its velocity is the step's mean, so it differs from the value at
    // the Part's instant by up to half a step of the peak acceleration (0.82 m/s² x 0.7e-4 s = 6e-5 m/s).
    EXPECT_LT(worstX, 3e-5);
    EXPECT_LT(worstV, 1e-4);
    EXPECT_GT(worstV, 0);
}

TEST(PistonRegular, RefusesWhatItDoesNotModel) {
    COAST_REQUIRE_REFERENCE();
    std::string text;
    {
        std::ifstream f(caseXml());
        std::stringstream ss;
        ss << f.rdbuf();
        text = ss.str();
    }
    auto load = [&](const std::string& from, const std::string& to) {
        std::string t = text;
        EXPECT_NE(t.find(from), std::string::npos) << from;
        for (auto at = t.find(from); at != std::string::npos; at = t.find(from, at + to.size())) t.replace(at, from.size(), to);
        auto p = test::scratchDir("paddle_refuse") / "case.xml";
        std::ofstream(p) << t;
        CaseXml xml = CaseXml::load(p.string());
        std::vector<std::string> warnings;
        return BoundaryMotion(xml, warnings);
    };
    auto message = [&](const std::string& from, const std::string& to) {
        try {
            load(from, to);
        } catch (const FormatError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_NE(message("piston>", "flap_solitary>").find("wave paddle <flap_solitary> is not supported yet"),
              std::string::npos)
        << message("piston>", "flap_solitary>");
    EXPECT_NE(message("<waveorder value=\"2\"", "<waveorder value=\"3\"").find("waveorder must be 1 or 2"),
              std::string::npos);
    EXPECT_NE(message("<pistondir", "<wavedir value=\"1\" /><pistondir").find("unknown element in <piston>"),
              std::string::npos);
    EXPECT_NE(message("<_correction", "<correction").find("AWAS drift correction is not supported yet"),
              std::string::npos);
    EXPECT_NE(message("<savedata value=\"1\"", "<savedata value=\"2\"").find("savedata 0 (none) or 1"),
              std::string::npos);
    EXPECT_NE(message("<swl value=\"0.66\"", "<_swl value=\"0.66\"").find("missing <swl value=...>"),
              std::string::npos);
    BoundaryMotion m = load("<startawas value=\"6\"", "<startawas value=\"2.5\"");
    EXPECT_TRUE(m.hasAwas());
    EXPECT_DOUBLE_EQ(m.awasStart(), 2.5);
}

namespace {

// What BoundaryMotion makes of a Case.xml's text: its first motion's description, or the error it stops with.
std::string motionMessage(const std::string& text, const std::string& scratch) {
    auto p = test::scratchDir(scratch) / "case.xml";
    std::ofstream(p) << text;
    try {
        CaseXml xml = CaseXml::load(p.string());
        std::vector<std::string> warnings;
        BoundaryMotion m(xml, warnings);
        return m.describe().empty() ? std::string("no motion") : m.describe().front();
    } catch (const FormatError& e) {
        return std::string(e.what());
    }
}

}  // namespace

// The flap's transfer function against the integral it comes from (Simpson's rule over the depth), for a hinge
// on the bed, below it and above it, and its limits: a flap in shallow water makes H/S = kd/2, half a piston's kd;
// a hinge far below the bed is a piston.
TEST(FlapRegular, TransferFunctionIsItsIntegral) {
    const double d = 0.66, k = 2.3;
    for (double l : {0.0, 0.3, -0.1}) {
        const int n = 2000;
        const double lo = std::fmax(0.0, -l);  // s = z + d from the bed (or the hinge) to the surface
        double sum = 0;
        for (int i = 0; i <= n; ++i) {
            const double sv = lo + (d - lo) * i / n;
            const double f = (sv + l) / (d + l) * std::cosh(k * sv);
            sum += f * (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2));
        }
        const double integral = sum * (d - lo) / (3 * n);
        const double expected = 4 * k * std::sinh(k * d) * integral / (std::sinh(2 * k * d) + 2 * k * d);
        EXPECT_NEAR(flapHeightToStroke(k, d, l), expected, 1e-10) << "hinge " << l << " m below the bed";
    }
    const double kd = 1.5;
    EXPECT_NEAR(flapHeightToStroke(kd / 0.66, 0.66, 0),
                4 * std::sinh(kd) * (kd * std::sinh(kd) - std::cosh(kd) + 1) / (kd * (std::sinh(2 * kd) + 2 * kd)), 1e-12);
    EXPECT_NEAR(flapHeightToStroke(0.001 / 0.66, 0.66, 0) / 0.001, 0.5, 1e-3);
    EXPECT_NEAR(pistonHeightToStroke(0.001) / 0.001, 1.0, 1e-3);
    EXPECT_NEAR(flapHeightToStroke(k, d, 1e5), pistonHeightToStroke(k * d), 1e-4);
    EXPECT_NEAR(flapHeightToStroke(20 / d, d, 0), 2 * (1 - 1 / 20.0), 1e-6);  // deep water: 2 (1 - 1/kd)
}

// main_08's flap (H 0.15 m, T 2 s, d 0.66 m, hinge on the bed) taken at first order: the stroke at the still water
// level is H over the transfer function and the angle is atan(X / d) of that level's displacement.
TEST(FlapRegular, StrokeAndAngle) {
    RegularWaveSpec s{1, 0.66, 0.15, 2.0, 0, 0, 0, 1, 1, 9.81};
    FlapRegular f(s, 0);
    const double k = linearWaveNumber(M_PI, 0.66, 9.81);
    EXPECT_NEAR(f.stroke(), 0.15 / flapHeightToStroke(k, 0.66, 0), 1e-12);
    EXPECT_GT(f.stroke(), PistonRegular(s).stroke());  // a flap moves the bed's water less
    const double t = 3.3;  // after the ramp
    const double x = 0.5 * f.stroke() * std::sin(M_PI * t);
    EXPECT_NEAR(f.surfaceMotion().displacement(t), x, 1e-12);
    EXPECT_NEAR(f.angle(t), std::atan(x / 0.66), 1e-12);
    const double e = 1e-6;
    EXPECT_NEAR(f.angularVelocity(t), (f.angle(t + e) - f.angle(t - e)) / (2 * e), 1e-7);
    EXPECT_EQ(f.angle(-1), 0);
    FlapRegular low(s, 0.2);  // a hinge 0.2 m below the bed: a longer arm, a smaller angle for a smaller stroke
    EXPECT_LT(low.stroke(), f.stroke());
    EXPECT_NEAR(low.angle(t), std::atan(0.5 * low.stroke() * std::sin(M_PI * t) / 0.86), 1e-12);
}

// DualSPHysics's main_08 flap beach as the real GenCase wrote it: refused for what sphcore does not generate
// (second order, the motion file), read once first order and no motion file are asked for.
TEST(FlapRegular, ReadsMain08AndRefusesWhatItDoesNotModel) {
    COAST_REQUIRE_REFERENCE();
    const std::string text = test::referenceCaseXml("main_08_CaseFlapBeach_REG");
    auto edit = test::replacedOnce;
    auto message = [](const std::string& t) { return motionMessage(t, "flap_read"); };
    std::string e = message(text);
    EXPECT_NE(e.find(":82: <savemotion>: a flap's motion file is not written by sphcore yet"), std::string::npos) << e;
    const std::string noFile = edit(text, "<savemotion", "<_savemotion");
    e = message(noFile);
    EXPECT_NE(e.find(":71: <waveorder>: second-order waves from a flap are not generated by sphcore yet"),
              std::string::npos) << e;
    const std::string ok = edit(noFile, "<waveorder value=\"2\"", "<waveorder value=\"1\"");
    e = message(ok);
    EXPECT_NE(e.find("flap mkbound 10: regular waves of order 1, H 0.15 m, T 2 s, depth 0.66 m"), std::string::npos) << e;
    e = message(edit(ok, "<flapaxis1 x=\"0\" y=\"1\"", "<flapaxis1 x=\"0\" y=\"-1\""));
    EXPECT_NE(e.find("flapaxis0 and flapaxis1 must differ"), std::string::npos) << e;
    e = message(edit(ok, "<variabledraft value=\"0.0\"", "<variabledraft value=\"-0.7\""));
    EXPECT_NE(e.find("the hinge must lie below the still water level"), std::string::npos) << e;
    e = message(edit(ok, "<phase value=\"0\"", "<pistondir x=\"1\" /><phase value=\"0\""));
    EXPECT_NE(e.find("unknown element in <flap>"), std::string::npos) << e;
}

// The spectra against their definitions: Pierson-Moskowitz's area is Hs²/16 exactly, JONSWAP's (with
// 1 - 0.287 ln γ) within 2 % of it, JONSWAP's peak at fp is A(γ) γ times Pierson-Moskowitz's, and the band ends
// where the density falls to 1 % of the peak.
TEST(WaveSpectrum, AreasPeaksAndBand) {
    for (SpectrumKind kind : {SpectrumKind::PiersonMoskowitz, SpectrumKind::Jonswap}) {
        SpectrumSpec s{kind, 0.15, 2.0, 3.3};
        double area = 0;
        const double fp = 0.5, df = 1e-5;
        for (double f = df / 2; f < 20 * fp; f += df) area += spectrumDensity(s, f) * df;
        const double expected = 0.15 * 0.15 / 16;
        // Pierson-Moskowitz's tail beyond 20 fp holds 5/(4·20⁴) = 7.8e-6 of its area.
        if (kind == SpectrumKind::PiersonMoskowitz) EXPECT_NEAR(area / expected, 1.0 - 7.8125e-6, 1e-7);
        else EXPECT_NEAR(area / expected, 1.0, 0.02);
        double fmin, fmax;
        spectrumBand(s, 0.01, fmin, fmax);
        EXPECT_NEAR(spectrumDensity(s, fmin) / spectrumDensity(s, fp), 0.01, 1e-9);
        EXPECT_NEAR(spectrumDensity(s, fmax) / spectrumDensity(s, fp), 0.01, 1e-9);
        EXPECT_LT(fmin, fp);
        EXPECT_GT(fmax, fp);
    }
    const SpectrumSpec j{SpectrumKind::Jonswap, 0.15, 2.0, 3.3};
    EXPECT_NEAR(spectrumDensity(j, 0.5) / piersonMoskowitz(0.5, 0.15, 0.5), (1 - 0.287 * std::log(3.3)) * 3.3, 1e-12);
}

// main_09's sea state (JONSWAP Hs 0.15 m, Tp 2 s, γ 3.3, 0.66 m of water) in 1024 parts: the set's Hm0 is Hs, each
// part's frequency where its split puts it, each stroke Biesel's, the series the same for a seed and another for
// another seed, and the paddle's velocity the derivative of its displacement.
TEST(PistonIrregular, ComponentsFollowTheSpectrumAndTheTransferFunction) {
    IrregularWaveSpec w;
    w.spectrum = {SpectrumKind::Jonswap, 0.15, 2.0, 3.3};
    w.waves = 1024;
    w.seed = 1234;
    w.depth = 0.66;
    w.split = SpectrumSplit::Regular;
    const IrregularPaddle reg(w);
    ASSERT_EQ(reg.components().size(), 1024u);
    EXPECT_NEAR(reg.hm0(), 0.15, 1e-12);
    const double df = (reg.bandMax() - reg.bandMin()) / 1024;
    for (size_t i = 0; i < 1024; i += 97) {
        const auto& c = reg.components()[i];
        EXPECT_NEAR(c.f, reg.bandMin() + (double(i) + 0.5) * df, 1e-12);
        EXPECT_NEAR(c.stroke * pistonHeightToStroke(c.k * 0.66), c.a, 1e-12);
        EXPECT_NEAR(std::pow(2 * M_PI * c.f, 2), 9.81 * c.k * std::tanh(c.k * 0.66), 1e-9);
        EXPECT_GE(c.phase, 0);
        EXPECT_LT(c.phase, 2 * M_PI);
    }
    w.split = SpectrumSplit::Random;
    const IrregularPaddle a(w), b(w);
    w.seed = 4321;
    const IrregularPaddle other(w);
    for (size_t i = 0; i < 1024; ++i) {
        const double lo = a.bandMin() + double(i) * df;
        EXPECT_GE(a.components()[i].f, lo - 1e-12);
        EXPECT_LE(a.components()[i].f, lo + df + 1e-12);
    }
    EXPECT_NEAR(a.hm0(), 0.15, 1e-12);
    EXPECT_EQ(a.displacement(12.3), b.displacement(12.3));
    EXPECT_NE(a.displacement(12.3), other.displacement(12.3));
    const double e = 1e-6;
    for (double t : {3.1, 47.9})
        EXPECT_NEAR(a.velocity(t), (a.displacement(t + e) - a.displacement(t - e)) / (2 * e), 1e-6);
    // Over a long record the elevation's variance is the set's m0 = (Hs/4)² (to the record's sampling).
    double sum = 0, sum2 = 0;
    int n = 0;
    for (double t = 0.05; t < 4000; t += 0.1) {
        const double eta = a.elevation(0, t);
        sum += eta, sum2 += eta * eta, ++n;
    }
    const double var = sum2 / n - (sum / n) * (sum / n);
    EXPECT_NEAR(4 * std::sqrt(var), 0.15, 0.15 * 0.03);
    // Before the start the paddle is at rest; a ramp starts it from rest.
    w.start = 1, w.rampTime = 4;
    const IrregularPaddle ramped(w);
    EXPECT_EQ(ramped.displacement(0.5), 0);
    EXPECT_NEAR(ramped.displacement(1.001), 0, 1e-7);
    // autofit's quiet moment: the unramped paddle is nearer rest there than on average.
    const double tau = ramped.quietStart(560);
    EXPECT_GE(tau, 560);
    EXPECT_LE(tau, 570);
}

// DualSPHysics's main_09 piston (JONSWAP, second order, stretched, with its motion and series files) as the real
// GenCase wrote it: each of what sphcore does not generate is refused with its line, and it loads once first order,
// a regular or random split and no files are asked for.
TEST(PistonIrregular, ReadsMain09AndRefusesWhatItDoesNotModel) {
    COAST_REQUIRE_REFERENCE();
    const std::string text = test::referenceCaseXml("main_09_CasePistonDamping_IRREG");
    auto edit = test::replacedOnce;
    auto message = [](const std::string& t) { return motionMessage(t, "irregular_read"); };
    std::string e = message(text);
    EXPECT_NE(e.find(":91: <savemotion>: the irregular paddle's files are not written by sphcore yet"), std::string::npos) << e;
    std::string t = edit(edit(text, "<savemotion", "<_savemotion"), "<saveserie ", "<_saveserie ");
    e = message(t);
    EXPECT_NE(e.find(":77: <waveorder>: second-order irregular waves"), std::string::npos) << e;
    t = edit(t, "<waveorder value=\"2\"", "<waveorder value=\"1\"");
    e = message(t);
    EXPECT_NE(e.find(":83: <discretization>: discretization 'stretched'"), std::string::npos) << e;
    e = message(edit(t, "value=\"stretched\"", "value=\"spiral\""));
    EXPECT_NE(e.find("expected regular, random, stretched or cosstretched"), std::string::npos) << e;
    t = edit(t, "value=\"stretched\"", "value=\"random\"");
    e = message(t);
    EXPECT_NE(e.find("piston_spectrum mkbound 10: irregular waves of order 1, JONSWAP Hs 0.15 m, Tp 2 s, gamma 3.300, "
                     "depth 0.66 m, 1024 waves (random)"), std::string::npos) << e;
    EXPECT_NE(e.find("seed 1234, series from 56"), std::string::npos) << e;  // autofit from 560 s
    EXPECT_NE(e.find("(autofit)"), std::string::npos) << e;
    e = message(edit(t, "value=\"jonswap\"", "value=\"bretschneider\""));
    EXPECT_NE(e.find("expected jonswap or pierson-moskowitz"), std::string::npos) << e;
    e = message(edit(t, "<randomseed value=\"1234\"", "<randomseed value=\"-3\""));
    EXPECT_NE(e.find("randomseed must be a whole number"), std::string::npos) << e;
}

// The same sea from a flap hinged 0.1 m below the bed: each stroke (at the still water level) is the flap's
// transfer function's, larger than the piston's, and the flap turns by atan(X / (d + l)).
TEST(PistonIrregular, AFlapUsesItsOwnTransferFunction) {
    IrregularWaveSpec w;
    w.spectrum = {SpectrumKind::PiersonMoskowitz, 0.1, 1.5, 1};
    w.waves = 64, w.seed = 3, w.depth = 0.5;
    const IrregularPaddle piston(w);
    w.flap = true, w.hingeBelowBed = 0.1;
    const IrregularPaddle flap(w);
    ASSERT_EQ(flap.components().size(), 64u);
    for (size_t i = 0; i < 64; i += 9) {
        const auto &f = flap.components()[i], &p = piston.components()[i];
        EXPECT_EQ(f.f, p.f);
        EXPECT_EQ(f.phase, p.phase);
        EXPECT_NEAR(f.stroke * flapHeightToStroke(f.k, 0.5, 0.1), f.a, 1e-12);
        EXPECT_GT(f.stroke, p.stroke);
    }
    const double t = 7.7;
    EXPECT_NEAR(flap.angle(t), std::atan(flap.displacement(t) / 0.6), 1e-12);
    const double e = 1e-6;
    EXPECT_NEAR(flap.angularVelocity(t), (flap.angle(t + e) - flap.angle(t - e)) / (2 * e), 1e-6);
}
