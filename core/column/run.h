// The batch "column run" command: a closed-loop study's scenario under both control
// schemes, the time series of every tag (decimated to study.record_s), violations,
// accounting, and the comparison figures and tables; an open-loop study goes to
// core/column/openloop.h.
#pragma once

#include "column/simulation.h"
#include "common/domain.h"
#include "common/output.h"
#include "common/progress.h"

#include <vector>

namespace verstak::column {

struct SchemeRun
{
    Scheme scheme = Scheme::Combined;
    std::vector<double> t_s;                       ///< record times
    std::vector<std::vector<double>> series;       ///< [tag][record], same order as tags
    std::vector<Violation> violations;
    Accounting accounting;
    double wall_s = 0.0;                           ///< run time of the simulation
};

struct RunResult
{
    std::vector<TagInfo> tags;
    std::vector<SchemeRun> runs;                   ///< Combined, then Feedback
};

/// Simulate one scheme over the scenario duration, recording every record_s.
SchemeRun runScheme(const Study& study, Scheme scheme, Progress& progress, double progressFrom, double progressTo,
                    std::vector<TagInfo>* tags = nullptr);
/// Both schemes (progress split evenly). Throws Cancelled, NumericError, InputError.
RunResult runStudy(const Study& study, Progress& progress);
RunOutput makeRunOutput(const Study& study, const RunResult& result);
/// "20 kmol/h; MEA 0.6, DEA 0.3, TEA 0.1" for the report's parameters.
std::string feedText(const Study& study);

/// The "column" entry of the domain registry.
Domain domain();

} // namespace verstak::column
