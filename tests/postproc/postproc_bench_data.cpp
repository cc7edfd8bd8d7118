// Data and read timings for bench/postproc_bench.sh (not a test).
//   coast_postproc_bench_data gen <dir> <nparts> <nparticles>   writes <dir>/Part_NNNN.bi4 + Part_Head.ibi4
//   coast_postproc_bench_data read <dir>                        reads every part with the typed reader
//                                                               (postproc's readSnapshot) and prints the times
//   coast_postproc_bench_data scatter <dir> [rounds]             ScatterInterpolator on one thread over the
//                                                               first part at the 5,000 points of the links bench
//                                                               (Wendland, fluid only): ms per measure, pairs
// The parts are a fluid lattice (one bottom layer of fixed boundary) with velocity and density that vary
// in space and from part to part, so pressures and interpolated values are not constant.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "case_blocks.h"
#include "part_series.h"
#include "part_snapshot.h"
#include "particle_filter.h"
#include "scatter_interpolator.h"
#include "synthetic_data.h"

using namespace coast;
namespace fs = std::filesystem;

namespace {

int gen(const fs::path& dir, int nparts, long nparticles) {
    const int side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(nparticles))));
    const double dp = 0.01;
    for (int part = 0; part < nparts; ++part) {
        test::SyntheticParticles p;
        p.pos.reserve(3 * nparticles);
        p.vel.reserve(3 * nparticles);
        p.rhop.reserve(nparticles);
        const double phase = 0.1 * part;
        long n = 0;
        for (int k = 0; k < side && n < nparticles; ++k)
            for (int j = 0; j < side && n < nparticles; ++j)
                for (int i = 0; i < side && n < nparticles; ++i, ++n) {
                    const double x = i * dp, y = j * dp, z = k * dp;
                    const float vx = static_cast<float>(std::sin(3 * x + phase)), vy = static_cast<float>(0.5 * std::cos(2 * y));
                    const float vz = static_cast<float>(0.1 * z - phase);
                    const float rho = static_cast<float>(1000 + 5 * std::sin(7 * x + 5 * y + phase) + 2 * (1 - z));
                    p.add(x + 1e-4 * std::sin(13.0 * n), y, z, vx, vy, vz, rho);
                }
        p.nbound = static_cast<uint32_t>(static_cast<long>(side) * side);  // the bottom layer
        test::writeSyntheticPart(dir, static_cast<uint32_t>(part), 0.05 * part, dp, false, p, part == 0);
        std::fprintf(stderr, "gen: part %d of %d (%ld particles)\n", part + 1, nparts, n);
    }
    return 0;
}

int read(const fs::path& dir) {
    post::PartSeries series = post::PartSeries::scan(dir.string());
    post::PartSnapshot s;
    double total = 0;
    uintmax_t bytes = 0;
    for (const auto& ref : series.parts()) {
        auto t0 = std::chrono::steady_clock::now();
        post::readSnapshot(ref.path, s);
        double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        total += dt;
        bytes += fs::file_size(ref.path);
        std::fprintf(stderr, "read: %s %.3f s\n", ref.path.c_str(), dt);
    }
    // One line for the script: parts, particles of the last part, seconds, bytes.
    std::printf("%zu %zu %.6f %ju\n", series.parts().size(), s.size(), total, bytes);
    return 0;
}

// The points of bench/postproc_links_bench.sh: 25 × 20 × 10 over the middle 80% of a lattice of n particles.
std::vector<std::array<double, 3>> benchPoints(size_t n) {
    const double L = std::cbrt(static_cast<double>(n)) * 0.01;
    std::vector<std::array<double, 3>> pts;
    for (int k = 0; k < 10; ++k)
        for (int j = 0; j < 20; ++j)
            for (int i = 0; i < 25; ++i)
                pts.push_back({0.1 * L + i * 0.8 * L / 25, 0.1 * L + j * 0.8 * L / 20, 0.1 * L + k * 0.8 * L / 10});
    return pts;
}

int scatter(const fs::path& dir, int rounds) {
    post::PartSeries series = post::PartSeries::scan(dir.string());
    if (series.parts().empty()) { std::fprintf(stderr, "scatter: no parts in %s\n", dir.c_str()); return 1; }
    post::PartSnapshot s;
    post::readSnapshot(series.parts().front().path, s);
    const post::CaseBlocks blocks = post::CaseBlocks::load(dir.string(), "", s.info);
    post::ParticleFilter filter;
    filter.setTypes("-all,+fluid");
    const post::SphKernel kernel(post::KernelKind::Wendland, s.info.h, false);
    post::ScatterInterpolator scatterer(kernel, post::InterpolationSettings{});
    scatterer.setThreads(1);
    scatterer.setPoints(benchPoints(s.size()));
    std::vector<post::PointValues> values;
    double best = 1e30, total = 0;
    for (int r = 0; r < rounds; ++r) {
        auto t0 = std::chrono::steady_clock::now();
        scatterer.measure(s, filter, blocks, values);
        const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        best = std::min(best, dt);
        total += dt;
    }
    size_t pairs = 0;
    double kernelSum = 0;
    for (const auto& q : scatterer.sums()) pairs += q.neighbours, kernelSum += q.kernelSum;
    std::printf("scatter: %zu particles, %zu points, %zu particles used, %zu pairs, sum of kernel sums %.9g, "
                "best %.2f ms, mean %.2f ms (one thread, %d rounds)\n",
                s.size(), scatterer.sums().size(), scatterer.particlesUsed(), pairs, kernelSum, 1e3 * best,
                1e3 * total / rounds, rounds);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "gen" && argc == 5) return gen(argv[2], std::atoi(argv[3]), std::atol(argv[4]));
    if (mode == "read" && argc == 3) return read(argv[2]);
    if (mode == "scatter" && (argc == 3 || argc == 4)) return scatter(argv[2], argc == 4 ? std::atoi(argv[3]) : 10);
    std::fprintf(stderr, "usage: %s gen <dir> <nparts> <nparticles> | read <dir> | scatter <dir> [rounds]\n", argv[0]);
    return 2;
}
