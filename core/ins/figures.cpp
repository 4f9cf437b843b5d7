#include "ins/figures.h"

#include "ins/earth.h"
#include "ins/run.h"

#include <cmath>

namespace verstak::ins {

namespace {

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

} // namespace

std::vector<double> numbers(const Json& array, double factor)
{
    std::vector<double> v;
    v.reserve(array.size());
    for (const auto& x : array)
        v.push_back(x.get<double>() * factor);
    return v;
}

std::string colour(std::size_t i)
{
    return kPalette[i % (sizeof kPalette / sizeof kPalette[0])];
}

DisplayUnit displayUnit(const std::string& id)
{
    if (id.rfind("tilt", 0) == 0 || id == "azimuth")
        return {"arcmin", 60.0 / kDegree};
    if (id.rfind("drift", 0) == 0)
        return {"°/h", 3600.0 / kDegree};
    if (id == "accel_bias")
        return {"mg", 1.0 / (1e-3 * kStandardGravity)};
    return {"m/s", 1.0};
}

std::string stateTitle(const std::string& id)
{
    static const std::map<std::string, std::string> titles = {
        {"dV", "velocity error δV"},        {"tilt", "platform tilt Φ"},        {"drift", "gyro drift ε"},
        {"accel_bias", "accelerometer bias B"}, {"dVE", "east velocity error δV_E"}, {"dVN", "north velocity error δV_N"},
        {"tiltE", "tilt Φ_E"},              {"tiltN", "tilt Φ_N"},              {"azimuth", "azimuth error Φ_H"},
        {"driftE", "gyro drift ε_E"},       {"driftN", "gyro drift ε_N"},       {"driftH", "gyro drift ε_H"}};
    const auto it = titles.find(id);
    return it == titles.end() ? id : it->second;
}

RunOutput makeRunOutput(const Study& study, const Json& result)
{
    if (study.log)
        return makeLogRunOutput(study, result);
    RunOutput out;
    out.title = study.name.empty() ? "INS study" : study.name;
    out.result = result;
    const auto& sim = study.simulation;
    out.parameters = {
        {"error model", result.at("model").get<std::string>() + ", " + result.at("discretisation").get<std::string>() +
                            " discretisation"},
        {"duration, step", formatNumber(sim.duration) + " s, " + formatNumber(sim.step) + " s"},
        {"GNSS", sim.gnss.period > 0 ? "velocity every " + formatNumber(sim.gnss.period) + " s, σ " +
                                           formatNumber(sim.gnss.velocityNoise) + " m/s"
                                     : "none"},
        {"GNSS outages", std::to_string(sim.gnss.outages.size())},
        {"true gyro drift", formatNumber(sim.truth.gyroBias * 3600 / kDegree, 4) + " °/h + Markov σ " +
                                formatNumber(sim.truth.markovSigma * 3600 / kDegree, 4) + " °/h, τ " +
                                formatNumber(sim.truth.markovTau) + " s"},
        {"filter's gyro model", "Markov σ " + formatNumber(study.filterGrade.markovSigma * 3600 / kDegree, 4) +
                                    " °/h, τ " + formatNumber(study.filterGrade.markovTau) + " s"},
        {"true accelerometer bias", formatNumber(sim.truth.accelBias / (1e-3 * kStandardGravity), 4) + " mg"},
        {"Monte Carlo runs", std::to_string(study.monteCarloRuns)},
        {"seed", std::to_string(sim.seed)}};

    const std::vector<double> time = numbers(result.at("time_s"));
    const Json& estimators = result.at("estimators");
    const std::string first = result.at("measured")[0];

    // Each state: the true error and every estimate (the article's figure for δV).
    for (const auto& idJson : result.at("state_ids"))
    {
        const std::string id = idJson;
        const DisplayUnit u = displayUnit(id);
        Figure f{"state_" + id, stateTitle(id) + ": true and estimated", "t, s", id + ", " + u.unit, {}, false, false};
        f.series.push_back({"true error", time, numbers(result.at("truth").at(id), u.factor), "#000000", false, false});
        for (std::size_t e = 0; e < estimators.size(); ++e)
            f.series.push_back({estimators[e].at("label").get<std::string>(), time,
                                numbers(estimators[e].at("estimate").at(id), u.factor), colour(e), false, false});
        out.figures.push_back(std::move(f));
    }
    // Estimate error with the filter's ±3σ, and the innovations with ±3√S, per estimator.
    const DisplayUnit vu = displayUnit(first);
    for (std::size_t e = 0; e < estimators.size(); ++e)
    {
        const Json& est = estimators[e];
        const std::string label = est.at("label");
        const std::string id = est.at("id");
        const std::vector<double> truth = numbers(result.at("truth").at(first)),
                                  estimate = numbers(est.at("estimate").at(first)),
                                  sigma = numbers(est.at("sigma").at(first));
        std::vector<double> error(truth.size()), upper(truth.size()), lower(truth.size());
        for (std::size_t i = 0; i < truth.size(); ++i)
        {
            error[i] = truth[i] - estimate[i];
            upper[i] = 3.0 * sigma[i];
            lower[i] = -3.0 * sigma[i];
        }
        Figure f{"error_" + id, label + ": estimate error of " + first + " with ±3σ", "t, s", "error, " + vu.unit,
                 {}, false, false};
        f.series.push_back({"true − estimate", time, error, colour(e), false, false});
        f.series.push_back({"+3σ", time, upper, "#555555", true, false});
        f.series.push_back({"−3σ", time, lower, "#555555", true, false});
        out.figures.push_back(std::move(f));

        const Json& innovations = est.at("innovations");
        const std::vector<double> te = numbers(innovations.at("time_s"));
        const std::vector<double> u = numbers(innovations.at("value").at(first));
        const std::vector<double> b = numbers(innovations.at("bound3").at(first));
        std::vector<double> nb(b.size());
        for (std::size_t i = 0; i < b.size(); ++i)
            nb[i] = -b[i];
        Figure g{"innovations_" + id, label + ": innovations of " + first + " with ±3√S", "t, s",
                 "innovation, " + vu.unit, {}, false, false};
        g.series.push_back({"innovation", te, u, colour(e), false, true});
        g.series.push_back({"+3√S", te, b, "#555555", true, false});
        g.series.push_back({"−3√S", te, nb, "#555555", true, false});
        out.figures.push_back(std::move(g));
    }
    // Filter consistency: average NEES per epoch over the Monte Carlo runs with its bounds.
    const Json& mc = result.at("monte_carlo");
    const std::vector<double> epochs = numbers(mc.at("epoch_time_s"));
    if (!epochs.empty() && mc.at("anees_bounds_95").size() == 2)
    {
        Figure f{"nees", "Average NEES over " + std::to_string(mc.at("runs").get<int>()) + " runs (dof " +
                             std::to_string(mc.at("nees_dof").get<int>()) + ") with the 95 % bounds",
                 "t, s", "ANEES", {}, false, true};
        for (std::size_t e = 0; e < estimators.size(); ++e)
            f.series.push_back({estimators[e].at("label").get<std::string>(), epochs,
                                numbers(mc.at("anees").at(estimators[e].at("id").get<std::string>())), colour(e),
                                false, false});
        for (int side = 0; side < 2; ++side)
            f.series.push_back({side == 0 ? "lower 95 % bound" : "upper 95 % bound", {epochs.front(), epochs.back()},
                                std::vector<double>(2, mc.at("anees_bounds_95")[side].get<double>()), "#000000", true,
                                false});
        out.figures.push_back(std::move(f));
    }
    // The model-switch timeline: the GMDH-NKF's model and every estimator's divergence events.
    {
        Figure f{"switches", "Divergence events (row per estimator) and the GMDH-NKF's model (1 = GMDH-corrected)",
                 "t, s", "estimator / model", {}, false, false};
        for (std::size_t e = 0; e < estimators.size(); ++e)
        {
            const Json& est = estimators[e];
            if (est.at("id") == "gmdh_nkf")
                f.series.push_back({"GMDH-NKF model", time, numbers(est.at("mode")), "#000000", false, false});
            const std::vector<double> events = numbers(est.at("divergence_events_s"));
            if (!events.empty())
                f.series.push_back({est.at("label").get<std::string>() + " divergence", events,
                                    std::vector<double>(events.size(), 1.5 + static_cast<double>(e)), colour(e), false,
                                    true});
        }
        out.figures.push_back(std::move(f));
    }
    // The track, outage segments marked.
    {
        const std::vector<double> east = numbers(result.at("track").at("east_m"), 1e-3),
                                  north = numbers(result.at("track").at("north_m"), 1e-3);
        Figure f{"track", "Trajectory (GNSS outages in red)", "east, km", "north, km", {}, true, false};
        f.series.push_back({"track", east, north, "#1f77b4", false, false});
        int n = 0;
        for (const auto& [start, end] : sim.gnss.outages)
        {
            Series s{n == 0 ? "GNSS outage" : "GNSS outage " + std::to_string(n + 1), {}, {}, "#d62728", false, false};
            for (std::size_t i = 0; i < time.size(); ++i)
                if (time[i] >= start && time[i] < end)
                {
                    s.x.push_back(east[i]);
                    s.y.push_back(north[i]);
                }
            if (!s.x.empty())
                f.series.push_back(std::move(s));
            ++n;
        }
        out.figures.push_back(std::move(f));
    }

    // The article's comparison table, regenerated from this run.
    Table t{"comparison", "Estimators compared (run 1; the cost is measured by this program)",
            {"estimator", "correction accuracy, %", "RMS " + first + " error, m/s", "divergence events", "ANEES",
             "ANIS", "ns / prediction", "ns / update", "ns / model rebuild", "model rebuilds"},
            {}, true};
    for (const auto& est : estimators)
    {
        const Json& m = est.at("metrics");
        t.rows.push_back({est.at("label").get<std::string>(), formatNumber(m.at("correction_accuracy_pct").get<double>(), 4),
                          formatNumber(m.at("rms_velocity_error_mps").get<double>(), 4),
                          std::to_string(m.at("divergence_events").get<int>()), formatNumber(m.at("anees").get<double>(), 4),
                          formatNumber(m.at("anis").get<double>(), 4), formatNumber(m.at("ns_per_prediction").get<double>(), 4),
                          formatNumber(m.at("ns_per_update").get<double>(), 4), formatNumber(m.at("ns_per_model_rebuild").get<double>(), 4),
                          std::to_string(m.at("model_rebuilds").get<int>())});
    }
    out.tables.push_back(std::move(t));
    if (mc.at("runs").get<int>() > 1)
    {
        Table m{"monte_carlo", "Means over " + std::to_string(mc.at("runs").get<int>()) + " Monte Carlo runs",
                {"estimator", "correction accuracy, %", "RMS velocity error, m/s", "divergence events"}, {}, true};
        for (const auto& est : estimators)
        {
            const Json& s = est.at("monte_carlo");
            m.rows.push_back({est.at("label").get<std::string>(), formatNumber(s.at("mean_correction_accuracy_pct").get<double>(), 4),
                              formatNumber(s.at("mean_rms_velocity_error_mps").get<double>(), 4),
                              formatNumber(s.at("mean_divergence_events").get<double>(), 3)});
        }
        out.tables.push_back(std::move(m));
    }
    Table switches{"switches", "Model switches of the GMDH-NKF", {"t, s", "model", "reason"}, {}, true};
    Table models{"gmdh_models", "GMDH models built (every renewal)", {"t, s", "component", "terms", "criterion", "model"},
                 {}, false};
    for (const auto& est : estimators)
    {
        for (const auto& s : est.at("switches"))
            switches.rows.push_back({formatNumber(s.at("time_s").get<double>(), 6), s.at("mode").get<int>() ? "GMDH-corrected" : "own",
                                     s.at("reason").get<std::string>()});
        for (const auto& r : est.at("gmdh_rebuilds"))
            for (std::size_t j = 0; j < r.at("models").size(); ++j)
                models.rows.push_back({formatNumber(r.at("time_s").get<double>(), 6), result.at("measured")[j].get<std::string>(),
                                       std::to_string(r.at("terms")[j].get<int>()),
                                       formatNumber(r.at("criterion")[j].get<double>(), 4), r.at("models")[j].get<std::string>()});
    }
    out.tables.push_back(std::move(switches));
    out.tables.push_back(std::move(models));
    // Bulk series for CSV.
    Table series{"series", "Time series", {"t_s"}, {}, false};
    for (const auto& id : result.at("state_ids"))
        series.columns.push_back("true_" + id.get<std::string>());
    for (const auto& est : estimators)
        for (const auto& id : result.at("measured"))
            series.columns.push_back(est.at("id").get<std::string>() + "_" + id.get<std::string>());
    for (std::size_t i = 0; i < time.size(); ++i)
    {
        std::vector<std::string> row = {formatNumber(time[i], 8)};
        for (const auto& id : result.at("state_ids"))
            row.push_back(formatNumber(result.at("truth").at(id.get<std::string>())[i].get<double>(), 8));
        for (const auto& est : estimators)
            for (const auto& id : result.at("measured"))
                row.push_back(formatNumber(est.at("estimate").at(id.get<std::string>())[i].get<double>(), 8));
        series.rows.push_back(std::move(row));
    }
    out.tables.push_back(std::move(series));
    return out;
}

} // namespace verstak::ins
