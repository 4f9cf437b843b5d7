// Figures, tables and result JSON of the temperature and optical channels, the trials'
// comparison (the article's Fig. 1 and 2) and the supervisory loop's trade-off.
#include "plasma/run.h"

#include "plasma/frames.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace verstak::plasma {
namespace {

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};

std::string colour(std::size_t i) { return kPalette[i % std::size(kPalette)]; }

std::string text(double v, int precision = 4)
{
    if (!std::isfinite(v))
        return "—";
    std::ostringstream s;
    s.precision(precision);
    s << v;
    return s.str();
}

/// A number for result.json: null where there is none (never NaN).
Json value(double v) { return std::isfinite(v) ? Json(v) : Json(); }

Series line(const std::string& name, std::vector<double> x, std::vector<double> y, const std::string& colour, bool dashed = false)
{
    Series s;
    s.name = name;
    s.x = std::move(x);
    s.y = std::move(y);
    s.color = colour;
    s.dashed = dashed;
    return s;
}

Series points(const std::string& name, std::vector<double> x, std::vector<double> y, const std::string& colour)
{
    Series s = line(name, std::move(x), std::move(y), colour);
    s.markers = true;
    return s;
}

/// Histogram as a density step line, and the best fit's density over the same range.
void addDistribution(Figure& f, const std::string& name, const std::vector<double>& values, const std::vector<DistributionFit>& fits,
                     const std::string& c)
{
    if (values.size() < 2)
        return;
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    if (!(*hi > *lo))
        return;
    const int bins = std::clamp(int(std::sqrt(double(values.size()))), 6, 40);
    const double width = (*hi - *lo) / bins;
    std::vector<double> count(std::size_t(bins), 0.0);
    for (double v : values)
        count[std::size_t(std::min(bins - 1, int((v - *lo) / width)))] += 1.0;
    Series h = line(name, {}, {}, c);
    for (int b = 0; b < bins; ++b) {
        const double density = count[std::size_t(b)] / (double(values.size()) * width);
        h.x.insert(h.x.end(), {*lo + b * width, *lo + (b + 1) * width});
        h.y.insert(h.y.end(), {density, density});
    }
    f.series.push_back(h);
    if (fits.empty())
        return;
    const DistributionFit& best = fits.front();
    Series pdf = line(name + ": " + best.law + " fit", {}, {}, c, true);
    for (int i = 0; i <= 200; ++i) {
        const double x = *lo - width + (*hi - *lo + 2 * width) * i / 200.0;
        const double y = best.pdf(x);
        if (std::isfinite(y)) {
            pdf.x.push_back(x);
            pdf.y.push_back(y);
        }
    }
    f.series.push_back(pdf);
}

Json fitsJson(const std::vector<DistributionFit>& fits)
{
    Json a = Json::array();
    for (const DistributionFit& f : fits)
        a.push_back({{"law", f.law}, {"a", value(f.a)}, {"b", value(f.b)}, {"aic", value(f.aic)}, {"ks", value(f.ks)},
                     {"p_value", value(f.pValue)}, {"mode", value(f.mode)}});
    return a;
}

Json pulsationJson(const Pulsations& p)
{
    double mean = 0;
    for (double a : p.amplitudes)
        mean += a / double(p.amplitudes.size());
    return {{"mode_mm", value(p.diameterMode)},     {"accumulated_q05_mm", value(p.q05)}, {"accumulated_q95_mm", value(p.q95)},
            {"range_mm", value(p.range)},           {"mean_amplitude_mm", value(mean)},   {"seconds", p.accumulated.size()},
            {"diameter_fits", fitsJson(p.diameterFits)}, {"accumulated_fits", fitsJson(p.accumulatedFits)}};
}

Json trialJson(const TrialResult& t)
{
    Json j = {{"name", t.name}, {"origin", t.origin}, {"density_increment", value(t.densityIncrement)}, {"density_modelled", t.modelledDensity}};
    if (t.heating)
        j["heating"] = {{"rate_c_s", value(t.heating->rate_c_s)}, {"t_max_c", value(t.heating->tmax_c)}, {"t0_c", value(t.heating->t0_c)},
                        {"fit_from_s", value(t.heating->from_s)}, {"fit_to_s", value(t.heating->to_s)}};
    if (t.maxStats) {
        j["frames_per_s"] = t.framesPerSecond;
        j["frames"] = t.diameters->max_mm.size();
        j["max_diameter"] = pulsationJson(*t.maxStats);
    }
    if (t.minStats)
        j["min_diameter"] = pulsationJson(*t.minStats);
    if (!t.frameNote.empty())
        j["frames_note"] = t.frameNote;
    return j;
}

std::string bestLaw(const std::vector<DistributionFit>& fits)
{
    return fits.empty() ? "—" : fits.front().law + " (p " + text(fits.front().pValue, 2) + ")";
}

void fitRows(Table& table, const std::string& trial, const std::string& series, const std::vector<DistributionFit>& fits)
{
    for (const DistributionFit& f : fits)
        table.rows.push_back({trial, series, f.law, text(f.a, 5), text(f.b, 5), text(f.aic, 5), text(f.ks, 3), text(f.pValue, 3)});
}

Json lineJson(const LineFit& f)
{
    return f.valid ? Json{{"intercept", f.intercept}, {"slope", f.slope}, {"r2", f.r2}, {"points", f.points}} : Json();
}

/// One comparison plot: the trials' points, their least-squares line, and this run.
Figure comparisonFigure(const std::string& id, const std::string& title, const std::string& xLabel, const std::string& yLabel,
                        const std::vector<double>& x, const std::vector<std::pair<std::string, const std::vector<double>*>>& ys,
                        const std::vector<LineFit>& fits, const std::optional<std::pair<double, std::vector<double>>>& run)
{
    Figure f{id, title, xLabel, yLabel, {}};
    for (std::size_t k = 0; k < ys.size(); ++k) {
        Series p = points(ys[k].first + " (trials)", {}, {}, colour(k));
        for (std::size_t i = 0; i < x.size(); ++i)
            if (std::isfinite(x[i]) && std::isfinite((*ys[k].second)[i])) {
                p.x.push_back(x[i]);
                p.y.push_back((*ys[k].second)[i]);
            }
        if (p.x.empty())
            continue;
        const auto [lo, hi] = std::minmax_element(p.x.begin(), p.x.end());
        f.series.push_back(p);
        if (k < fits.size() && fits[k].valid && *hi > *lo)
            f.series.push_back(line(ys[k].first + ": least squares, R² " + text(fits[k].r2, 3), {*lo, *hi},
                                    {fits[k].intercept + fits[k].slope * *lo, fits[k].intercept + fits[k].slope * *hi}, colour(k), true));
        if (run && k < run->second.size() && std::isfinite(run->first) && std::isfinite(run->second[k])) {
            Series r = points(ys[k].first + " (this run, simulated)", {run->first}, {run->second[k]}, "#000000");
            f.series.push_back(r);
        }
    }
    return f;
}

} // namespace

void addChannelOutput(RunOutput& out, const RunResult& r)
{
    std::vector<const TrialResult*> all;
    for (const TrialResult& t : r.trials)
        all.push_back(&t);
    if (r.runChannels)
        all.push_back(&*r.runChannels);
    if (all.empty())
        return;
    Json channels = Json::object();
    if (r.runChannels) {
        channels["run"] = trialJson(*r.runChannels);
        if (r.framesWritten)
            channels["run"]["frames_written"] = {{"folder", r.framesFolder}, {"count", r.framesWritten}, {"mm_per_px", kSyntheticCameraMmPerPx}};
    }
    Json trials = Json::array();
    for (const TrialResult& t : r.trials)
        trials.push_back(trialJson(t));
    channels["trials"] = trials;

    // Each trial's series, one colour per trial (its fit dashed in the same colour).
    Figure temperature{"channel_temperature", "Temperature of the holder and the heating-rate fit", "time, s", "temperature, °C", {}};
    Figure diameters{"channel_diameters", "Maximum and minimum diameter of the plasma cloud", "time, s", "diameter, mm", {}};
    Figure pulsations{"channel_pulsations", "Pulsations of the cloud accumulated over each second", "time, s", "accumulated pulsation, mm", {}};
    Figure diameterLaw{"channel_diameter_distribution", "Distribution of the maximum diameter and its best fit", "diameter, mm",
                       "probability density, 1/mm", {}};
    Figure pulsationLaw{"channel_pulsation_distribution", "Distribution of the accumulated pulsations and its best fit",
                        "accumulated pulsation, mm", "probability density, 1/mm", {}};
    Figure optical{"optical_spectrum", "Spectrum of the optical signal (maximum diameter)", "frequency, Hz", "amplitude, mm", {}};
    optical.logY = true;
    for (std::size_t i = 0; i < all.size(); ++i) {
        const TrialResult& t = *all[i];
        const std::string c = colour(i);
        if (t.temperature) {
            temperature.series.push_back(line(t.name, t.temperature->t_s, t.temperature->temperature_c, c));
            const Heating& h = *t.heating;
            // The fitted slope drawn over its interval, through the mean of the points there.
            double n = 0, mt = 0, mT = 0;
            for (std::size_t k = 0; k < t.temperature->t_s.size(); ++k)
                if (t.temperature->t_s[k] >= h.from_s && t.temperature->t_s[k] <= h.to_s) {
                    mt += t.temperature->t_s[k];
                    mT += t.temperature->temperature_c[k];
                    ++n;
                }
            if (n > 0)
                temperature.series.push_back(line(t.name + ": V_heat " + text(h.rate_c_s, 3) + " °C/s", {h.from_s, h.to_s},
                                                  {mT / n + h.rate_c_s * (h.from_s - mt / n), mT / n + h.rate_c_s * (h.to_s - mt / n)}, c, true));
        }
        if (t.maxStats) {
            diameters.series.push_back(line(t.name + ": d_max", t.diameters->t_s, t.diameters->max_mm, c));
            if (!t.diameters->min_mm.empty())
                diameters.series.push_back(line(t.name + ": d_min", t.diameters->t_s, t.diameters->min_mm, c, true));
            std::vector<double> seconds;
            for (std::size_t k = 0; k < t.maxStats->accumulated.size(); ++k)
                seconds.push_back(t.diameters->t_s.front() + double(k) + 1.0);
            pulsations.series.push_back(line(t.name, seconds, t.maxStats->accumulated, c));
            addDistribution(diameterLaw, t.name, t.diameters->max_mm, t.maxStats->diameterFits, c);
            addDistribution(pulsationLaw, t.name, t.maxStats->accumulated, t.maxStats->accumulatedFits, c);
            if (!t.opticalFrequency_hz.empty())
                optical.series.push_back(line(t.name, t.opticalFrequency_hz, t.opticalAmplitude_mm, c));
        }
    }
    for (Figure* f : {&temperature, &diameters, &pulsations, &diameterLaw, &pulsationLaw, &optical})
        if (!f->series.empty())
            out.figures.push_back(*f);

    Table summary{"trials", "Temperature and optical channels per trial",
                  {"trial", "origin", "V_heat, °C/s", "T_max, °C", "M_d, mm", "R_pl, mm", "diameter law", "pulsation law", "Δρ_Σ"},
                  {}};
    Table fits{"distribution_fits", "Distribution laws fitted (maximum likelihood, best AIC first) with the Kolmogorov–Smirnov test",
               {"trial", "series", "law", "parameter a", "parameter b", "AIC", "KS D", "p"},
               {}};
    for (const TrialResult* t : all) {
        summary.rows.push_back({t->name, t->origin, t->heating ? text(t->heating->rate_c_s, 4) : "—",
                                t->heating ? text(t->heating->tmax_c, 4) : "—", t->maxStats ? text(t->maxStats->diameterMode, 4) : "—",
                                t->maxStats ? text(t->maxStats->range, 4) : "—", t->maxStats ? bestLaw(t->maxStats->diameterFits) : "—",
                                t->maxStats ? bestLaw(t->maxStats->accumulatedFits) : "—",
                                text(t->densityIncrement, 4) + (t->modelledDensity && std::isfinite(t->densityIncrement) ? " (model)" : "")});
        if (t->maxStats) {
            fitRows(fits, t->name, "d_max", t->maxStats->diameterFits);
            fitRows(fits, t->name, "accumulated pulsations", t->maxStats->accumulatedFits);
        }
        if (t->minStats)
            fitRows(fits, t->name, "d_min", t->minStats->diameterFits);
    }
    out.tables.push_back(summary);
    if (!fits.rows.empty())
        out.tables.push_back(fits);

    // The article's comparison across trials.
    if (r.comparison && r.trials.size() >= 2) {
        const Comparison& c = *r.comparison;
        std::optional<std::pair<double, std::vector<double>>> runAtRate, runAtTmax;
        if (r.runChannels && r.runChannels->heating) {
            const TrialResult& t = *r.runChannels;
            const double mode = t.maxStats ? t.maxStats->diameterMode : std::nan(""), range = t.maxStats ? t.maxStats->range : std::nan("");
            runAtRate = std::make_pair(t.heating->rate_c_s, std::vector<double>{t.densityIncrement, mode, range});
            runAtTmax = std::make_pair(t.heating->tmax_c, std::vector<double>{t.densityIncrement, mode, range});
        }
        auto subset = [](const std::optional<std::pair<double, std::vector<double>>>& run, std::size_t from) {
            std::optional<std::pair<double, std::vector<double>>> s;
            if (run)
                s = std::make_pair(run->first, std::vector<double>(run->second.begin() + std::ptrdiff_t(from), run->second.end()));
            return s;
        };
        out.figures.push_back(comparisonFigure("density_vs_heating_rate", "Density increment against the heating rate", "V_heat, °C/s",
                                               "Δρ_Σ", c.rate, {{"Δρ_Σ", &c.density}}, {c.densityOnRate}, runAtRate));
        out.figures.push_back(comparisonFigure("density_vs_max_temperature", "Density increment against the maximum temperature",
                                               "T_max, °C", "Δρ_Σ", c.tmax, {{"Δρ_Σ", &c.density}}, {c.densityOnTmax}, runAtTmax));
        out.figures.push_back(comparisonFigure("cloud_vs_heating_rate", "Mode of the diameter and range of the pulsations against the heating rate",
                                               "V_heat, °C/s", "mm", c.rate, {{"M_d", &c.mode}, {"R_pl", &c.range}},
                                               {c.modeOnRate, c.rangeOnRate}, subset(runAtRate, 1)));
        out.figures.push_back(comparisonFigure("cloud_vs_max_temperature",
                                               "Mode of the diameter and range of the pulsations against the maximum temperature", "T_max, °C", "mm",
                                               c.tmax, {{"M_d", &c.mode}, {"R_pl", &c.range}}, {c.modeOnTmax, c.rangeOnTmax},
                                               subset(runAtTmax, 1)));
        Table relations{"comparison", "Relations across the trials (least squares)", {"relation", "points", "slope", "intercept", "R²"}, {}};
        auto relation = [&](const std::string& name, const LineFit& f) {
            relations.rows.push_back({name, std::to_string(f.points), f.valid ? text(f.slope, 4) : "—", f.valid ? text(f.intercept, 4) : "—",
                                      f.valid ? text(f.r2, 3) : "—"});
        };
        relation("Δρ_Σ on V_heat", c.densityOnRate);
        relation("Δρ_Σ on T_max", c.densityOnTmax);
        relation("M_d on V_heat", c.modeOnRate);
        relation("M_d on T_max", c.modeOnTmax);
        relation("R_pl on V_heat", c.rangeOnRate);
        relation("R_pl on T_max", c.rangeOnTmax);
        Json comparison = {{"density_on_rate", lineJson(c.densityOnRate)}, {"density_on_tmax", lineJson(c.densityOnTmax)},
                           {"mode_on_rate", lineJson(c.modeOnRate)},       {"mode_on_tmax", lineJson(c.modeOnTmax)},
                           {"range_on_rate", lineJson(c.rangeOnRate)},     {"range_on_tmax", lineJson(c.rangeOnTmax)}};
        if (c.densityRegression) {
            const Regression& g = *c.densityRegression;
            const char* names[] = {"b0 (intercept)", "b1 (V_heat, per °C/s)", "b2 (T_max, per °C)"};
            for (std::size_t k = 0; k < g.coefficients.size(); ++k)
                relations.rows.push_back({std::string("Δρ_Σ = b0 + b1 V_heat + b2 T_max: ") + names[k], std::to_string(c.names.size()),
                                          text(g.coefficients[k], 5) + " ± " + text(g.standardErrors[k], 2), "", k == 0 ? text(g.r2, 3) : ""});
            comparison["regression"] = {{"coefficients", g.coefficients}, {"standard_errors", g.standardErrors}, {"r2", g.r2},
                                        {"residual_sd", g.residualSd}};
        } else
            comparison["regression_note"] = c.regressionNote;
        out.tables.push_back(relations);
        channels["comparison"] = comparison;
    }
    out.result["channels"] = channels;

    // The simulated run's series as CSV (the importer reads them back).
    if (r.runChannels) {
        const TrialResult& t = *r.runChannels;
        Table series{"temperature", "Simulated thermocouple readings", {"time_s", "temperature_c"}, {}};
        series.inReport = false;
        for (std::size_t k = 0; k < t.temperature->t_s.size(); ++k)
            series.rows.push_back({text(t.temperature->t_s[k], 8), text(t.temperature->temperature_c[k], 8)});
        out.tables.push_back(series);
        Table frames{"diameters", "Simulated cloud diameters per frame", {"time_s", "d_max_mm", "d_min_mm"}, {}};
        frames.inReport = false;
        for (std::size_t k = 0; k < t.diameters->t_s.size(); ++k)
            frames.rows.push_back({text(t.diameters->t_s[k], 8), text(t.diameters->max_mm[k], 8), text(t.diameters->min_mm[k], 8)});
        out.tables.push_back(frames);
    }
}

void addSupervisorOutput(RunOutput& out, const SupervisorResult& sup, const Study& study)
{
    const Supervisor& s = study.supervisor;
    auto stateName = [&](int i) { return i >= 0 && std::size_t(i) < sup.stateNames.size() ? sup.stateNames[std::size_t(i)] : std::string("—"); };
    Figure rate{"loop_heating_rate", "Heating rate held by the supervisory loop (targets dashed)", "time, s", "heating rate, °C/s", {}};
    Figure power{"loop_power", "Power supply set by the supervisor (ceiling dashed)", "time, s", "power scale", {}};
    Figure temperature{"loop_temperature", "Temperature of the holder in the closed loop", "time, s", "temperature, °C", {}};
    Figure hardness{"tradeoff_hardness", "Trade-off: density increment gained against the target heating rate", "target heating rate, °C/s",
                    "Δρ_Σ (model)", {}};
    Figure achieved{"tradeoff_heating_rate", "Heating rate achieved against the target", "target heating rate, °C/s", "V_heat, °C/s", {}};
    Figure unwanted{"tradeoff_unwanted_states", "Trade-off: time in unwanted states against the target heating rate",
                    "target heating rate, °C/s", "time, s", {}};
    Series rho = points("Δρ_Σ", {}, {}, colour(0)), v = points("V_heat achieved", {}, {}, colour(0)),
           ideal = line("target", {}, {}, "#7f7f7f", true), low = points(stateName(sup.lowState), {}, {}, colour(3)),
           high = points(stateName(sup.highState), {}, {}, colour(1));
    Table table{"tradeoff", "Supervisory loop: heating rate against hardness gained and time in unwanted states",
                {"target, °C/s", "V_heat, °C/s", "steady error, °C/s", "T_max, °C", "Δρ_Σ (model)", "time " + stateName(sup.lowState) + ", s",
                 "time " + stateName(sup.highState) + ", s", "alarms", "detector agrees, %", "mean power"},
                {}};
    Json runs = Json::array();
    for (std::size_t i = 0; i < sup.runs.size(); ++i) {
        const LoopRun& run = sup.runs[i];
        const std::string c = colour(i), name = text(run.target_c_s, 3) + " °C/s";
        Series r = line(name, {}, {}, c), p = line(name, {}, {}, c), ceiling = line(name + " ceiling", {}, {}, c, true),
               T = line(name, {}, {}, c);
        for (const LoopSample& x : run.samples) {
            if (std::isfinite(x.rate_c_s)) {
                r.x.push_back(x.t_s);
                r.y.push_back(x.rate_c_s);
            }
            p.x.push_back(x.t_s);
            p.y.push_back(x.power);
            ceiling.x.push_back(x.t_s);
            ceiling.y.push_back(x.ceiling);
            T.x.push_back(x.t_s);
            T.y.push_back(x.temperature_c);
        }
        rate.series.push_back(r);
        rate.series.push_back(line(name + " target", {0.0, s.duration_s}, {run.target_c_s, run.target_c_s}, c, true));
        power.series.push_back(p);
        if (std::any_of(ceiling.y.begin(), ceiling.y.end(), [&](double y) { return y < s.power_max; }))
            power.series.push_back(ceiling);
        temperature.series.push_back(T);
        const TrialResult& ch = run.channels;
        const double V = ch.heating ? ch.heating->rate_c_s : std::nan(""), Tmax = ch.heating ? ch.heating->tmax_c : std::nan("");
        rho.x.push_back(run.target_c_s);
        rho.y.push_back(ch.densityIncrement);
        v.x.push_back(run.target_c_s);
        v.y.push_back(V);
        ideal.x.push_back(run.target_c_s);
        ideal.y.push_back(run.target_c_s);
        low.x.push_back(run.target_c_s);
        low.y.push_back(run.lowSeconds);
        high.x.push_back(run.target_c_s);
        high.y.push_back(run.highSeconds);
        table.rows.push_back({text(run.target_c_s, 3), text(V, 3), text(run.steadyError_c_s, 3) + " ± " + text(run.rateSpread_c_s, 2),
                              text(Tmax, 4), text(ch.densityIncrement, 3), text(run.lowSeconds, 3), text(run.highSeconds, 3),
                              std::to_string(run.alarms), text(100.0 * run.detectionAgreement, 3), text(run.meanPower, 3)});
        runs.push_back({{"target_c_s", run.target_c_s},
                        {"heating_rate_c_s", value(V)},
                        {"t_max_c", value(Tmax)},
                        {"steady_error_c_s", value(run.steadyError_c_s)},
                        {"rate_spread_c_s", value(run.rateSpread_c_s)},
                        {"density_increment", value(ch.densityIncrement)},
                        {"dose_s", value(run.dose_s)},
                        {"low_state_s", run.lowSeconds},
                        {"high_state_s", run.highSeconds},
                        {"alarms", run.alarms},
                        {"detection_agreement", run.detectionAgreement},
                        {"mean_power", value(run.meanPower)},
                        {"final_floor", value(run.samples.empty() ? std::nan("") : run.samples.back().floor)},
                        {"final_ceiling", value(run.samples.empty() ? std::nan("") : run.samples.back().ceiling)},
                        {"max_diameter", ch.maxStats ? pulsationJson(*ch.maxStats) : Json()}});
    }
    hardness.series = {rho};
    achieved.series = {v, ideal};
    unwanted.series.clear();
    if (sup.lowState >= 0)
        unwanted.series.push_back(low);
    if (sup.highState >= 0)
        unwanted.series.push_back(high);
    for (Figure* f : {&hardness, &unwanted, &achieved, &rate, &power, &temperature})
        if (!f->series.empty())
            out.figures.push_back(*f);
    out.tables.push_back(table);
    out.result["supervisor"] = {{"base_state", stateName(sup.baseState)},
                                {"low_state", sup.lowState >= 0 ? Json(stateName(sup.lowState)) : Json()},
                                {"high_state", sup.highState >= 0 ? Json(stateName(sup.highState)) : Json()},
                                {"runs", runs}};
    out.parameters.push_back({"supervisory loop", "PI on the heating rate (kp " + text(s.kp, 3) + ", ki " + text(s.ki, 3) + " per s" +
                                                      (s.model_gain_c > 0 ? ", feed-forward on a " + text(s.model_gain_c, 4) + " °C plant" : "") +
                                                      "), rate over " + text(s.rate_window_s, 3) + " s, power " + text(s.power_min, 3) + "…" +
                                                      text(s.power_max, 3) + ", " + text(s.duration_s, 4) + " s per target"});
}

} // namespace verstak::plasma
