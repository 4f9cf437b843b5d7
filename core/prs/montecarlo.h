// Monte Carlo over manufacturing errors: pitch and diameter errors of every thread turn of
// screw, rollers and nut, Gaussian with σ = tolerance / k (k = 3 unless set), cut to the
// tolerance field (parts outside it are rejected, i.e. redrawn) unless told otherwise.
//
// Sample s draws from its own generator, seeded from (study seed, s) only, so a sample's
// errors — and its result — do not depend on which thread or process computes it, nor on
// how the samples are split: runPart computes a contiguous range, mergeParts concatenates
// the ranges in order and summarises, which is byte-for-byte what one process gives.
#pragma once

#include "common/progress.h"
#include "io/json.h"
#include "prs/load.h"

#include <cstdint>
#include <string>
#include <vector>

namespace verstak::prs {

struct SampleResult
{
    double stiffness = 0;       ///< K_X at the study load, N/mm
    double backlash = 0;        ///< free axial play, mm (negative: preloaded)
    double smallLoadDisplacement = 0; ///< X_v0, mm
    double lostMotion = 0;      ///< X_vK, mm
    double peakLoad = 0;        ///< largest axial load of one thread contact, N
    double peakPressure = 0;    ///< largest Hertz peak pressure, N/mm²
    double rollerShare = 0;     ///< most loaded roller's load / (F / n)
};

ThreadErrors sampleErrors(const Study& study, const LoadModel& model, std::uint64_t sample);
SampleResult evaluateSample(const Study& study, const LoadModel& model, const ThreadErrors& errors);

/// Samples [first, end) on `threads` threads; progress mapped into [from, to].
std::vector<SampleResult> runSamples(const Study& study, const LoadModel& model, std::uint64_t first,
                                     std::uint64_t end, int threads, Progress& progress, double from, double to);

Json samplesJson(const std::vector<SampleResult>& samples);
std::vector<SampleResult> samplesFromJson(const Json& json);

struct Distribution
{
    std::string quantity;       ///< "stiffness_N_per_mm", ...
    double mean = 0, sd = 0, min = 0, max = 0, p05 = 0, p50 = 0, p95 = 0;
    std::vector<double> edges;  ///< histogram bin edges (bins + 1)
    std::vector<int> counts;
};
/// The distributions of stiffness, backlash, peak load, peak pressure and roller share.
std::vector<Distribution> summarise(const std::vector<SampleResult>& samples, int bins);

} // namespace verstak::prs
