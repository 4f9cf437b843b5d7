#include "dock/output_parts.h"

#include <cmath>
#include <cstdio>

namespace verstak::dock {

namespace output {

Json vec(const Vec3& v, double scale)
{
    return Json::array({v(0) * scale, v(1) * scale, v(2) * scale});
}

Json mat(const Mat3& m, double scale)
{
    Json rows = Json::array();
    for (int i = 0; i < 3; ++i)
        rows.push_back(Json::array({m(i, 0) * scale, m(i, 1) * scale, m(i, 2) * scale}));
    return rows;
}

std::string mm(double metres, int digits)
{
    return formatNumber(metres * 1e3, digits);
}

std::string metres(double value)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.4f", value);
    return buffer;
}

std::string metresTriple(const Vec3& v)
{
    return metres(v(0)) + ", " + metres(v(1)) + ", " + metres(v(2));
}

std::string observationKindId(ObservationKind kind)
{
    static const char* const ids[] = {"horizontal", "vertical", "station x", "station y", "station z"};
    return ids[static_cast<int>(kind)];
}

std::string observationName(const Study& study, const AdjustedObservation& o)
{
    if (o.row == kNone)
        return "the given " + observationKindId(o.kind).substr(8) + " of station " + study.stations[o.station].name;
    return std::string(o.kind == ObservationKind::Horizontal ? "horizontal" : "vertical") + " angle of " + o.target +
           " from " + study.stations[o.station].name + " (line " + std::to_string(study.measured[o.row].line) + ")";
}

Study effectiveStudy(const Study& study, const Result& result)
{
    Study effective = study;
    if (result.baseFrames.size() == effective.baseFrames.size())
        effective.baseFrames = result.baseFrames;
    return effective;
}

} // namespace output

RunOutput makeRunOutput(const Study& parsed, const Result& result)
{
    using namespace output;
    const Study study = effectiveStudy(parsed, result);
    RunOutput out;
    out.title = "Dock — " + study.name;
    const bool network = study.approach == Approach::Network;
    // Plausibility first: a report whose numbers are not to be trusted says so on top.
    for (const auto& issue : result.plausibility)
        out.parameters.push_back({"IMPLAUSIBLE " + (issue.subject.empty() ? std::string("angles") : issue.subject),
                                  issue.problem + (issue.cause.empty() ? "" : " — likely cause: " + issue.cause)});
    out.parameters.insert(out.parameters.end(), {
        {"approach", network ? "geodetic network" : "isolated bases (Helmert tie)"},
        {"pose a, b, c (m)", metresTriple(study.pose.offset)},
        {"pose ψ, ϑ, γ (°)", formatNumber(study.pose.yaw / kDegree) + ", " + formatNumber(study.pose.pitch / kDegree) +
                                 ", " + formatNumber(study.pose.roll / kDegree)},
        {"δT (″)", formatNumber(study.errors.angle / kArcSecond) + " " + distributionId(study.errors.angleDistribution)},
        {"stations", std::to_string(study.stations.size())},
        {"points", std::to_string(study.points.size())},
        {"solution", solutionMethodId(study.solution.method)},
        {"Monte Carlo seed", std::to_string(study.monteCarlo.seed)},
    });
    if (study.solution.refraction.enabled)
        out.parameters.push_back({"curvature and refraction", "k = " + formatNumber(study.solution.refraction.k) +
                                                                  ", R = " +
                                                                  formatNumber(study.solution.refraction.earthRadius / 1e3) +
                                                                  " km"});
    if (!study.measured.empty())
        out.parameters.push_back(
            {"measured angles", std::to_string(study.measured.size()) + " rows, horizontal " +
                                    horizontalKindId(study.measuredFormat.horizontal) + ", vertical " +
                                    verticalKindId(study.measuredFormat.vertical) + " (unless the header says)"});
    if (network)
        out.parameters.push_back({"station error limits (mm)", mm(study.errors.station(0)) + ", " +
                                                                   mm(study.errors.station(1)) + ", " +
                                                                   mm(study.errors.station(2))});
    else
        out.parameters.push_back({"common points", std::to_string(study.commonPoints.size())});
    if (const auto& a = result.adjustment)
    {
        out.parameters.push_back({"adjustment σ̂0² (r = " + std::to_string(a->redundancy) + ")",
                                  a->redundancy > 0 ? formatNumber(a->sigma0Squared, 4) : "no redundancy"});
        if (a->redundancy > 0)
            out.parameters.push_back(
                {"global test (α = " + formatNumber(a->globalTestAlpha) + ")",
                 std::string(a->globalTestPassed ? "passed" : "FAILED") + ": vᵀPv = " +
                     formatNumber(a->weightedSquares, 4) + " in [" + formatNumber(a->chiSquareLow, 4) + ", " +
                     formatNumber(a->chiSquareHigh, 4) + "]"});
        if (a->suspect)
        {
            const AdjustedObservation& o = a->observations[*a->suspect];
            out.parameters.push_back({"suspect observation (w-test)",
                                      observationName(study, o) + ": w = " + formatNumber(*o.w, 3)});
        }
    }
    out.result = resultJson(study, result);
    out.result["scene_origin_m"] = vec(sceneOrigin(study));
    out.warnings = result.warnings; // the CLI says them on stderr too
    out.figures = figures(study, result);
    out.tables = tables(study, result);
    out.scenes.push_back(scene(study, result));
    return out;
}

} // namespace verstak::dock
