#pragma once
#include <functional>
#include <string>
#include <vector>

#include "run_result.h"

namespace coast::study {

// summary.csv: one row per run (formation, N, R, spacings, dp, particles, R and X with the wet criterion and
// its sensitivity, reductions against the reference run of the same dp in %, peak gauge speeds, steps, wall
// time, penetration counts, warnings, card, commit); written atomically.
void writeSummaryCsv(const std::string& path, const std::vector<RunResult>& runs);

// The reduction (ref − v)/ref in %, NaN without a reference.
double reductionPercent(double ref, double v);

// The PNGs of results/: reduction against trees per row (one curve per formation type and row count),
// the seven gauges for the reference and one forest run, run-up and front position against time.
// runFolder gives a run's folder (its post/ holds the time series).
void writeStudyPlots(const std::string& outDir, const std::vector<RunResult>& runs,
                     const std::function<std::string(const RunResult&)>& runFolder);

// resolution.csv: for each formation done at several dp, per dp: R, X, the reduction, their change against the
// finest dp, the solver wall time, steps and particle-steps per second. Written only when some formation has
// two dp or more (returns whether it was).
bool writeResolutionCsv(const std::string& path, const std::vector<RunResult>& runs);

// resolution.png: R and the solver wall time against dp, one curve per formation done at several dp.
void writeResolutionPlot(const std::string& path, const std::vector<RunResult>& runs);

}  // namespace coast::study
