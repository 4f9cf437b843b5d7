// Running a study: simulate the scenario, run every estimator over it, measure what each
// costs per step, and record the series and metrics as JSON. Monte Carlo runs are
// independent (seed + run index), so the work splits into contiguous ranges of runs
// (runPart/mergeParts) and the merged result equals the single-process one.
#pragma once

#include "common/progress.h"
#include "ins/study.h"
#include "io/json.h"

namespace verstak::ins {

/// Runs [first, first + count) of the study. The run with index 0, if in the range, is
/// recorded in full ("record"): series, innovations, switches, GMDH rebuilds.
Json runRange(const Study& study, int first, int count, Progress& progress);

/// Merge the parts (in order) into the result: the full record of run 0 plus the Monte
/// Carlo statistics over all runs.
Json mergeRuns(const Study& study, const std::vector<Json>& parts);

/// Nanoseconds one steady_clock reading pair costs here (subtracted from timed calls).
double clockOverheadNs();

} // namespace verstak::ins
