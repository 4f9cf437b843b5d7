#include "ins/run.h"

#include "ins/earth.h"
#include "ins/engine.h"
#include "ins/figures.h"

#include <algorithm>

namespace verstak::ins {

Json runStudy(const Study& study, Progress& progress)
{
    if (study.log)
    {
        Json part = runLogCases(*study.log, 0, logCaseCount(*study.log), progress);
        progress.report(1.0, "done");
        return mergeLogCases(*study.log, {part});
    }
    Json part = runRange(study, 0, study.monteCarloRuns, progress);
    progress.report(1.0, "done");
    return mergeRuns(study, {part});
}

namespace {

/// Runs of part `part` of `parts`: a contiguous range, the first parts one longer.
std::pair<int, int> partRange(int runs, int part, int parts)
{
    const int base = runs / parts, extra = runs % parts;
    const int first = part * base + std::min(part, extra);
    return {first, base + (part < extra ? 1 : 0)};
}

} // namespace

Domain domain()
{
    Command run;
    run.name = "run";
    run.usage = "STUDY.json";
    run.summary = "simulate INS errors and GNSS aiding and run KF, AKF, NKF, NAKF and the GMDH-modified NKF side by "
                  "side: estimates with ±3σ, innovations, NEES/NIS, divergence events, model switches, cost per step; "
                  "or, on recorded IMU/GNSS logs, the loosely coupled filter with GNSS outages";
    run.inputIsStudy = true;
    run.run = [](const CommandInput& in, Progress& progress) {
        const Study study = parseStudy(in.study, in.path);
        return makeRunOutput(study, runStudy(study, progress));
    };
    run.runPart = [](const CommandInput& in, int part, int parts, Progress& progress) {
        const Study study = parseStudy(in.study, in.path);
        if (study.log)
        {
            const auto [first, count] = partRange(logCaseCount(*study.log), part, parts);
            return runLogCases(*study.log, first, count, progress);
        }
        const auto [first, count] = partRange(study.monteCarloRuns, part, parts);
        return runRange(study, first, count, progress);
    };
    run.mergeParts = [](const CommandInput& in, const std::vector<Json>& parts) {
        const Study study = parseStudy(in.study, in.path);
        return makeRunOutput(study, study.log ? mergeLogCases(*study.log, parts) : mergeRuns(study, parts));
    };
    Domain ins;
    ins.id = "ins";
    ins.title = "INS — inertial error models, the Kalman family and GMDH";
    ins.commands = {run};
    ins.validate = [](const Json& study, const std::string& source) { parseStudy(study, source); };
    return ins;
}

} // namespace verstak::ins
