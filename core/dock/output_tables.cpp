// The tables of a Dock run: setting-out angles, results, the three solutions side by
// side, the residuals of the adjustment, the pose fit, the plausibility findings.
#include "dock/output_parts.h"

#include <cmath>

namespace verstak::dock::output {

namespace {

std::string degrees(double radians, int digits = 9)
{
    return formatNumber(radians / kDegree, digits);
}

Table settingOutTable(const Study& study, const Result& result)
{
    const bool circle = std::any_of(result.orientations.begin(), result.orientations.end(),
                                    [](const auto& w) { return w.has_value(); });
    Table t{"setting_out", "Setting-out angles (each station in its own frame)", {}, {}, true};
    t.columns = {"point", "station", "A, °", "φ, °", "azimuth α (from north)", "zenith z"};
    if (circle)
        t.columns.push_back("Hz to set, °");
    for (const auto& p : result.points)
        for (std::size_t s = 0; s < p.stations.size(); ++s)
        {
            const SightAngles& a = p.settingOut[s];
            std::vector<std::string> row = {p.name,
                                            study.stations[p.stations[s]].name,
                                            degrees(a.azimuth),
                                            degrees(a.elevation),
                                            formatDms(fromAzimuth(a.azimuth, HorizontalKind::SurveyAzimuth)),
                                            formatDms(0.5 * std::numbers::pi - a.elevation)};
            if (circle)
            {
                const auto& w = result.orientations[p.stations[s]];
                row.push_back(w ? degrees(fromAzimuth(a.azimuth, HorizontalKind::Circle, *w)) : "");
            }
            t.rows.push_back(std::move(row));
        }
    return t;
}

Table resultsTable(const Result& result)
{
    Table t{"results", "Measured points (dock frame) and their intersection geometry",
            {"point", "x, m", "y, m", "z, m", "solution", "miss, mm", "γ, °", "γ plan, °", "|d|, mm"}, {}, true};
    for (const auto& p : result.points)
    {
        std::vector<std::string> row = {p.name};
        if (p.measured)
            row.insert(row.end(), {metres(p.intersection.point(0)), metres(p.intersection.point(1)),
                                   metres(p.intersection.point(2)), solutionMethodId(p.method),
                                   mm(p.intersection.miss, 3)});
        else
            row.insert(row.end(), {kNotMeasured, kNotMeasured, kNotMeasured, "", kNotMeasured});
        row.insert(row.end(), {formatNumber(p.intersectionAngle / kDegree, 4), formatNumber(p.horizontalAngle / kDegree, 4),
                               p.measured ? mm(p.deviation.norm(), 3) : kNotMeasured});
        t.rows.push_back(std::move(row));
    }
    return t;
}

/// The three error analyses side by side (a priori, dock frame).
Table errorsTable(const Result& result)
{
    Table t{"errors", "Expected errors (dock frame): worst case of (7), first order, Monte Carlo",
            {"point", "worst x, mm", "worst y, mm", "worst z, mm", "σ x/y/z lin, mm", "σ x/y/z MC, mm", "MC 95% z, mm",
             "trials"},
            {},
            true};
    for (const auto& p : result.points)
    {
        const Vec3 sigma = p.linear.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
        auto range = [&](int a) { return "[" + mm(p.worstCase.min(a), 3) + ", " + mm(p.worstCase.max(a), 3) + "]"; };
        t.rows.push_back({p.name, range(0), range(1), range(2),
                          mm(sigma(0), 3) + " / " + mm(sigma(1), 3) + " / " + mm(sigma(2), 3),
                          mm(p.monteCarlo.std(0), 3) + " / " + mm(p.monteCarlo.std(1), 3) + " / " +
                              mm(p.monteCarlo.std(2), 3),
                          "[" + mm(p.monteCarlo.low(2), 3) + ", " + mm(p.monteCarlo.high(2), 3) + "]",
                          std::to_string(p.monteCarlo.trials)});
    }
    return t;
}

/// The three usual answers on the same data, differences to the adjustment in mm.
Table solutionsTable(const Result& result)
{
    Table t{"solutions",
            "Three answers on the same data: adjustment, minimum distance, plane intersection + trigonometric heights",
            {"point", "adjusted x, m", "adjusted y, m", "adjusted z, m", "σ̂ x/y/z, mm", "min. distance − adj. x/y/z, mm",
             "plane + trig. − adj. x/y/z, mm", "height spread, mm"},
            {},
            true};
    for (const auto& p : result.points)
    {
        if (!p.measured)
        {
            t.rows.push_back({p.name, kNotMeasured, kNotMeasured, kNotMeasured, "", "", "", ""});
            continue;
        }
        std::optional<Vec3> reference;
        std::vector<std::string> row = {p.name};
        if (p.adjusted)
        {
            const Adjustment& a = *result.adjustment;
            reference = a.points[*p.adjusted].position;
            const Vec3 sigma = a.posteriorCovariance(*p.adjusted).diagonal().cwiseMax(0.0).cwiseSqrt();
            row.insert(row.end(), {metres((*reference)(0)), metres((*reference)(1)), metres((*reference)(2)),
                                   mm(sigma(0), 3) + " / " + mm(sigma(1), 3) + " / " + mm(sigma(2), 3)});
        }
        else
            row.insert(row.end(), {"", "", "", ""});
        auto difference = [&](const std::optional<PointSolution>& s) -> std::string {
            if (!s)
                return "parallel";
            if (!reference)
                return metresTriple(s->point);
            const Vec3 d = s->point - *reference;
            return mm(d(0), 3) + " / " + mm(d(1), 3) + " / " + mm(d(2), 3);
        };
        row.push_back(difference(p.minDistance));
        row.push_back(difference(p.planeTrig));
        row.push_back(p.planeTrig ? mm(p.planeTrig->heightSpread, 3) : "");
        t.rows.push_back(std::move(row));
    }
    return t;
}

Table residualsTable(const Study& study, const Result& result)
{
    const Adjustment& a = *result.adjustment;
    Table t{"residuals",
            "Residuals of the adjustment (v = adjusted − observed), redundancy numbers and w-tests (|w| > " +
                formatNumber(a.wCritical, 3) + " rejected)",
            {},
            {},
            true};
    t.columns = {"line", "point", "station", "angle", "v, ″", "lateral, mm", "r", "w", "test"};
    for (std::size_t i = 0; i < a.observations.size(); ++i)
    {
        const AdjustedObservation& o = a.observations[i];
        const bool angle = o.row != kNone;
        std::string verdict;
        if (!o.w)
            verdict = "not checked (r ≈ 0)";
        else if (std::abs(*o.w) > a.wCritical)
            verdict = a.suspect && *a.suspect == i ? "suspect" : "rejected";
        t.rows.push_back({angle ? std::to_string(study.measured[o.row].line) : "",
                          o.backsight ? o.target + " (backsight)" : o.target, study.stations[o.station].name,
                          observationKindId(o.kind),
                          angle ? formatNumber(o.residual / kArcSecond, 3) : "",
                          mm(angle ? o.lateral() : o.residual, 3), formatNumber(o.redundancy, 3),
                          o.w ? formatNumber(*o.w, 3) : "", verdict});
    }
    // Rows kept in the data but outside their point's station subset.
    for (const auto& p : result.points)
        for (const std::size_t r : p.excludedRows)
            t.rows.push_back({std::to_string(study.measured[r].line), p.name, study.measured[r].station, "", "", "",
                              "", "", "not used (station subset)"});
    return t;
}

Table poseFitTable(const Study& study, const Result& result)
{
    const PoseFit& f = *result.poseFit;
    std::string points;
    for (const auto& name : result.poseFitPoints)
        points += (points.empty() ? "" : ", ") + name;
    Table t{"pose_fit", "Ship pose fitted to the measured points (" + points + ")",
            {"parameter", "entered", "fitted", "σ", "fitted − entered"}, {}, true};
    const double entered[6] = {study.pose.offset(0), study.pose.offset(1), study.pose.offset(2),
                               study.pose.yaw, study.pose.pitch, study.pose.roll};
    const double fitted[6] = {f.pose.offset(0), f.pose.offset(1), f.pose.offset(2), f.pose.yaw, f.pose.pitch, f.pose.roll};
    static const char* const names[] = {"a, m", "b, m", "c, m", "ψ, °", "ϑ, °", "γ, °"};
    for (int i = 0; i < 6; ++i)
    {
        const double sigma = std::sqrt(f.covariance(i, i));
        if (i < 3)
            t.rows.push_back({names[i], metres(entered[i]), metres(fitted[i]), mm(sigma, 3) + " mm",
                              mm(fitted[i] - entered[i], 4) + " mm"});
        else
            t.rows.push_back({names[i], formatNumber(entered[i] / kDegree, 9), formatNumber(fitted[i] / kDegree, 9),
                              formatNumber(sigma / kArcSecond, 3) + "″",
                              formatNumber((fitted[i] - entered[i]) / kArcSecond, 4) + "″"});
    }
    return t;
}

Table deviationsTable(const Result& result)
{
    Table t{"deviations", "Deviations from the drawing (ship frame): entered pose and fitted pose",
            {"point", "dx1, mm", "dy1, mm", "dz1, mm", "|d|, mm", "fitted dx1, mm", "fitted dy1, mm", "fitted dz1, mm",
             "fitted |d|, mm"},
            {},
            true};
    for (const auto& p : result.points)
    {
        std::vector<std::string> row = {p.name};
        if (!p.measured)
        {
            row.resize(9, kNotMeasured);
            t.rows.push_back(std::move(row));
            continue;
        }
        row.insert(row.end(), {mm(p.deviation(0), 3), mm(p.deviation(1), 3), mm(p.deviation(2), 3),
                               mm(p.deviation.norm(), 3)});
        if (p.deviationFitted)
            row.insert(row.end(), {mm((*p.deviationFitted)(0), 3), mm((*p.deviationFitted)(1), 3),
                                   mm((*p.deviationFitted)(2), 3), mm(p.deviationFitted->norm(), 3)});
        else
            row.resize(9, "");
        t.rows.push_back(std::move(row));
    }
    return t;
}

} // namespace

std::vector<Table> tables(const Study& study, const Result& result)
{
    std::vector<Table> out;
    if (!result.plausibility.empty())
    {
        Table t{"plausibility", "Implausible measurements", {"point", "problem", "likely cause"}, {}, true};
        for (const auto& issue : result.plausibility)
            t.rows.push_back({issue.subject.empty() ? "all" : issue.subject, issue.problem,
                              issue.cause.empty() ? "none of the usual mistakes explains it" : issue.cause});
        out.push_back(std::move(t));
    }
    out.push_back(settingOutTable(study, result));
    out.push_back(resultsTable(result));
    const bool anyMeasured = std::any_of(result.points.begin(), result.points.end(), [](const auto& p) { return p.measured; });
    if (anyMeasured)
        out.push_back(solutionsTable(result));
    if (result.adjustment)
        out.push_back(residualsTable(study, result));
    if (anyMeasured)
        out.push_back(deviationsTable(result));
    out.push_back(errorsTable(result));
    if (result.poseFit)
        out.push_back(poseFitTable(study, result));
    if (result.heatMap)
    {
        const HeatMap& h = *result.heatMap;
        Table grid{"heat_map", "Placement heat map", {"x, m", "y, m", "error, mm", "γ, °"}, {}, false};
        for (std::size_t iy = 0; iy < h.y.size(); ++iy)
            for (std::size_t ix = 0; ix < h.x.size(); ++ix)
                if (const auto& e = h.error[iy * h.x.size() + ix])
                    grid.rows.push_back({formatNumber(h.x[ix]), formatNumber(h.y[iy]), mm(*e),
                                         formatNumber(h.angle[iy * h.x.size() + ix] / kDegree, 4)});
        out.push_back(std::move(grid));
    }
    return out;
}

} // namespace verstak::dock::output
