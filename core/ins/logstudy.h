// An INS study on recorded logs: an IMU log and a GNSS solution, the alignment, the
// estimators of the loosely coupled filter and the GNSS outages cut out of the log. Every
// estimator runs aided throughout and once per outage; the runs are independent cases, so
// the work splits over them (runPart/mergeParts).
//
// Estimators on logs: "kf" and "akf" run open loop (the INS free, the filter estimating its
// errors on the linear model; "akf" adapts to the innovation statistics), "nkf" and
// "nakf" closed loop (the estimated errors fed back: the extended KF on the nonlinear
// mechanisation, and its adaptive version).
#pragma once

#include "common/progress.h"
#include "io/json.h"
#include "ins/loose.h"

#include <string>
#include <vector>

namespace verstak::ins {

struct LogEstimator
{
    EstimatorKind kind = EstimatorKind::Nkf;
    LooseFilterSpec filter;
};

struct LogStudy
{
    std::string imuFile, gnssFile; ///< resolved against the study's folder
    ImuFormat imuFormat = ImuFormat::RawWithTag;
    GnssFormat gnssFormat = GnssFormat::Pos;
    AlignmentSpec alignment;
    std::vector<LogEstimator> estimators;
    std::vector<double> outageLengths; ///< s
    double outageStart = 40.0;         ///< s after the start of the run
    double outputRate = 10.0;          ///< Hz of the stored series
};

/// Parse the "log" study (the root has a "log" member); file names relative to `source`'s folder.
LogStudy parseLogStudy(const JsonField& root, const std::string& source);

/// Cases: estimator e with outage o (o = 0 aided throughout, o ≥ 1 the o-th outage length).
int logCaseCount(const LogStudy& study);
Json runLogCases(const LogStudy& study, int first, int count, Progress& progress);
Json mergeLogCases(const LogStudy& study, const std::vector<Json>& parts);

} // namespace verstak::ins
