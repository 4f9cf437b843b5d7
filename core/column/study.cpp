#include "column/study.h"

#include "column/fuzzy.h"
#include "column/simulation.h"
#include "column/tags.h"
#include "common/output.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>

namespace verstak::column {
namespace {

const char* kindId(Disturbance::Kind kind)
{
    switch (kind) {
    case Disturbance::Kind::Step: return "step";
    case Disturbance::Kind::Ramp: return "ramp";
    case Disturbance::Kind::Sine: return "sine";
    case Disturbance::Kind::Noise: return "noise";
    case Disturbance::Kind::Table: return "table";
    }
    return "step";
}

/// Counter-based random numbers: the noise disturbance is a pure function of time, so
/// that the ODE right-hand side stays deterministic and memory does not grow.
std::uint64_t splitmix(std::uint64_t x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

double gaussianKnot(unsigned seed, std::int64_t k)
{
    const std::uint64_t a = splitmix((static_cast<std::uint64_t>(seed) << 32) ^ static_cast<std::uint64_t>(k));
    const std::uint64_t b = splitmix(a);
    const double u1 = (static_cast<double>(a >> 11) + 0.5) / 9007199254740992.0;
    const double u2 = (static_cast<double>(b >> 11) + 0.5) / 9007199254740992.0;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

double disturbanceValue(const Disturbance& d, double t)
{
    switch (d.kind) {
    case Disturbance::Kind::Step: return t >= d.start_s ? d.amplitude : 0.0;
    case Disturbance::Kind::Ramp:
        if (t <= d.start_s)
            return 0.0;
        return d.amplitude * std::min(1.0, (t - d.start_s) / (d.end_s - d.start_s));
    case Disturbance::Kind::Sine:
        if (t <= d.start_s || (std::isfinite(d.end_s) && t >= d.end_s))
            return 0.0;
        return d.amplitude * std::sin(6.283185307179586 * (t - d.start_s) / d.period_s);
    case Disturbance::Kind::Noise: {
        if (t <= d.start_s || (std::isfinite(d.end_s) && t >= d.end_s))
            return 0.0;
        // Gaussian knots every period_s, linear in between (continuous, band-limited); 0 at start.
        const double s = (t - d.start_s) / d.period_s;
        const auto k = static_cast<std::int64_t>(std::floor(s));
        const double a = k == 0 ? 0.0 : gaussianKnot(d.seed, k);
        const double b = gaussianKnot(d.seed, k + 1);
        return d.amplitude * (a + (s - static_cast<double>(k)) * (b - a));
    }
    case Disturbance::Kind::Table: {
        const auto& tab = d.table;
        if (t <= tab.front().first)
            return tab.front().second;
        if (t >= tab.back().first)
            return tab.back().second;
        const auto upper = std::upper_bound(tab.begin(), tab.end(), t,
                                            [](double v, const std::pair<double, double>& p) { return v < p.first; });
        const auto lower = upper - 1;
        return lower->second + (t - lower->first) / (upper->first - lower->first) * (upper->second - lower->second);
    }
    }
    return 0.0;
}

/// No flow, holdup, time constant, gain or area of this plant comes near 10⁶ in its unit;
/// values beyond (1e308) only overflow the model into NaN (issue 13).
constexpr double kMaxValue = 1e6;
/// The longest scenario (30 days) and the finest controller sample.
constexpr double kMaxDuration_s = 30 * 86400.0;
constexpr double kMinSample_s = 0.01;

double positive(const JsonField& f, double max = kMaxValue)
{
    const double v = f.number();
    if (!(v > 0.0))
        f.fail("must be positive, got " + formatNumber(v));
    if (v > max)
        f.fail("expected at most " + formatNumber(max) + ", got " + formatNumber(v));
    return v;
}

double nonNegative(const JsonField& f, double max = kMaxValue)
{
    const double v = f.number();
    if (v < 0.0)
        f.fail("must not be negative, got " + formatNumber(v));
    if (v > max)
        f.fail("expected at most " + formatNumber(max) + ", got " + formatNumber(v));
    return v;
}

double fraction(const JsonField& f)
{
    const double v = f.number();
    if (!(v > 0.0 && v < 1.0))
        f.fail("must be a mole fraction strictly between 0 and 1, got " + formatNumber(v));
    return v;
}

double optionalPositive(const JsonField& object, const std::string& key, double fallback)
{
    return object.has(key) ? positive(object[key]) : fallback;
}

double optionalNonNegative(const JsonField& object, const std::string& key, double fallback)
{
    return object.has(key) ? nonNegative(object[key]) : fallback;
}

ColumnSpec parseColumn(const JsonField& f, int index)
{
    rejectUnknownFields(f, {"name", "packing_height_m", "hetp_m", "feed_stage", "pressure_kPa", "stage_holdup_kmol",
                            "drum_holdup_kmol", "reboiler_holdup_kmol", "reboiler_ua_kW_K", "steam_header_MPa",
                            "xd_target", "xw_target", "reflux_ratio", "alpha_min", "alpha_max",
                            "distillate_max_kmol_h", "reflux_max_kmol_h", "bottoms_max_kmol_h"});
    ColumnSpec c;
    c.name = f.stringOr("name", index == 0 ? "Stage 1 — MEA overhead" : "Stage 2 — DEA overhead, TEA bottoms");
    c.packingHeight_m = positive(f["packing_height_m"]);
    c.hetp_m = positive(f["hetp_m"]);
    const double stages = std::round(c.packingHeight_m / c.hetp_m);
    if (stages < 2 || stages > 100)
        f["hetp_m"].fail("packing height / HETP gives " + formatNumber(stages) +
                         " equivalent stages; the model needs 2 to 100");
    c.feedStage = f["feed_stage"].integer();
    if (c.feedStage < 1 || c.feedStage > static_cast<int>(stages))
        f["feed_stage"].fail("must be between 1 and the number of stages " + formatNumber(stages));
    c.pressure_kPa = positive(f["pressure_kPa"]);
    if (c.pressure_kPa > 101.325)
        f["pressure_kPa"].fail("the columns run under vacuum; " + formatNumber(c.pressure_kPa) +
                               " kPa is above atmospheric");
    c.stageHoldup_kmol = optionalPositive(f, "stage_holdup_kmol", c.stageHoldup_kmol);
    c.drumHoldup_kmol = optionalPositive(f, "drum_holdup_kmol", c.drumHoldup_kmol);
    c.reboilerHoldup_kmol = optionalPositive(f, "reboiler_holdup_kmol", c.reboilerHoldup_kmol);
    c.reboilerUA_kW_per_K = optionalPositive(f, "reboiler_ua_kW_K", c.reboilerUA_kW_per_K);
    c.steamHeader_MPa = optionalPositive(f, "steam_header_MPa", c.steamHeader_MPa);
    if (c.steamHeader_MPa > 20.0)
        f["steam_header_MPa"].fail("must be below 20 MPa (saturated steam)");
    c.xdTarget = fraction(f["xd_target"]);
    c.xwTarget = fraction(f["xw_target"]);
    if (c.xdTarget <= c.xwTarget)
        f.fail("impossible targets: xd_target " + formatNumber(c.xdTarget) + " must exceed xw_target " +
               formatNumber(c.xwTarget) + " (the light key goes overhead)");
    c.refluxRatio = optionalPositive(f, "reflux_ratio", c.refluxRatio);
    c.alphaMin = optionalPositive(f, "alpha_min", c.alphaMin);
    c.alphaMax = optionalPositive(f, "alpha_max", c.alphaMax);
    if (!(c.alphaMin < c.alphaMax) || c.refluxRatio < c.alphaMin || c.refluxRatio > c.alphaMax)
        f["reflux_ratio"].fail("needs alpha_min < alpha_max and reflux_ratio between them");
    c.distillateMax_kmol_h = optionalPositive(f, "distillate_max_kmol_h", c.distillateMax_kmol_h);
    c.refluxMax_kmol_h = optionalPositive(f, "reflux_max_kmol_h", c.refluxMax_kmol_h);
    c.bottomsMax_kmol_h = optionalPositive(f, "bottoms_max_kmol_h", c.bottomsMax_kmol_h);
    return c;
}

Disturbance parseDisturbance(const JsonField& f)
{
    rejectUnknownFields(f, {"signal", "kind", "start_s", "end_s", "amplitude", "period_s", "seed", "table"});
    Disturbance d;
    d.signal = f["signal"].string();
    if (d.signal != "F" && d.signal != "x_MEA" && d.signal != "x_DEA")
        f["signal"].fail("unknown signal '" + d.signal + "' (use F, x_MEA or x_DEA)");
    const std::string kind = f["kind"].string();
    if (kind == "step")
        d.kind = Disturbance::Kind::Step;
    else if (kind == "ramp")
        d.kind = Disturbance::Kind::Ramp;
    else if (kind == "sine")
        d.kind = Disturbance::Kind::Sine;
    else if (kind == "noise")
        d.kind = Disturbance::Kind::Noise;
    else if (kind == "table")
        d.kind = Disturbance::Kind::Table;
    else
        f["kind"].fail("unknown kind '" + kind + "' (use step, ramp, sine, noise or table)");
    if (d.kind == Disturbance::Kind::Table) {
        const JsonField table = f["table"];
        for (std::size_t i = 0; i < table.size(); ++i) {
            const std::vector<double> row = table[i].numbers();
            if (row.size() != 2)
                table[i].fail("expected [t_s, value]");
            table[i][0].numberIn(0, kMaxDuration_s);
            table[i][1].numberIn(-kMaxValue, kMaxValue);
            if (!d.table.empty() && row[0] <= d.table.back().first)
                table[i].fail("times must increase");
            d.table.emplace_back(row[0], row[1]);
        }
        if (d.table.empty())
            table.fail("needs at least one [t_s, value] row");
        return d;
    }
    d.start_s = f.has("start_s") ? nonNegative(f["start_s"], kMaxDuration_s) : 0.0;
    d.amplitude = f["amplitude"].numberIn(-kMaxValue, kMaxValue);
    if (f.has("end_s")) {
        d.end_s = f["end_s"].numberIn(0, kMaxDuration_s);
        if (!(d.end_s > d.start_s))
            f["end_s"].fail("must be after start_s");
    } else if (d.kind == Disturbance::Kind::Ramp) {
        f["end_s"].fail("a ramp needs its end time");
    }
    if (d.kind == Disturbance::Kind::Sine || d.kind == Disturbance::Kind::Noise)
        d.period_s = positive(f["period_s"]);
    if (d.kind == Disturbance::Kind::Noise) {
        d.amplitude = nonNegative(f["amplitude"]);
        d.seed = static_cast<unsigned>(f.integerOr("seed", 1));
    }
    return d;
}

LoopTuning parseTuning(const JsonField& f)
{
    rejectUnknownFields(f, {"kp", "ti_s", "td_s", "mode"});
    LoopTuning t;
    t.kp = nonNegative(f["kp"]);
    t.ti_s = optionalNonNegative(f, "ti_s", 0.0);
    t.td_s = optionalNonNegative(f, "td_s", 0.0);
    if (f.has("mode")) {
        t.mode = f["mode"].string();
        parseLoopMode(t.mode, f["mode"].path());
    }
    return t;
}

} // namespace

void feedAt(const Scenario& scenario, double t, double& F, double& xMEA, double& xDEA)
{
    F = scenario.feed_kmol_h;
    xMEA = scenario.feedMEA;
    xDEA = scenario.feedDEA;
    for (const Disturbance& d : scenario.disturbances) {
        const double v = disturbanceValue(d, t);
        if (d.signal == "F")
            F += v;
        else if (d.signal == "x_MEA")
            xMEA += v;
        else
            xDEA += v;
    }
}

Study parseStudy(const Json& json, const std::string& source)
{
    checkStudyHeader(json, source, "column");
    const JsonField root = JsonField::root(json, source);
    rejectUnknownFields(root, {"verstak", "domain", "name", "description", "columns", "scenario", "instruments", "fuzzy",
                               "loops", "limits", "sample_s", "record_s", "violation_hold_s", "integrator"});
    Study study;
    study.name = root.stringOr("name", "Column study");
    study.description = root.stringOr("description", "");

    const JsonField columns = root["columns"];
    if (columns.size() != 2)
        columns.fail("expected exactly 2 columns (stage 1: MEA overhead; stage 2: DEA overhead, TEA bottoms)");
    for (std::size_t k = 0; k < 2; ++k)
        study.columns.push_back(parseColumn(columns[k], static_cast<int>(k)));

    const JsonField sc = root["scenario"];
    rejectUnknownFields(sc, {"duration_s", "feed_kmol_h", "x_MEA", "x_DEA", "disturbances"});
    study.scenario.duration_s = positive(sc["duration_s"], kMaxDuration_s);
    study.scenario.feed_kmol_h = positive(sc["feed_kmol_h"]);
    study.scenario.feedMEA = fraction(sc["x_MEA"]);
    study.scenario.feedDEA = fraction(sc["x_DEA"]);
    if (study.scenario.feedMEA + study.scenario.feedDEA >= 1.0)
        sc["x_DEA"].fail("x_MEA + x_DEA must be below 1 (the rest is TEA)");
    if (auto list = sc.optional("disturbances"))
        for (std::size_t i = 0; i < list->size(); ++i)
            study.scenario.disturbances.push_back(parseDisturbance((*list)[i]));

    if (auto f = root.optional("instruments")) {
        rejectUnknownFields(*f, {"seed", "flow_lag_s", "flow_noise", "pressure_lag_s", "pressure_noise", "level_lag_s",
                                 "level_noise", "analyzer_lag_s", "analyzer_noise", "temperature_lag_s"});
        Instruments& in = study.instruments;
        in.seed = static_cast<unsigned>(f->integerOr("seed", static_cast<int>(in.seed)));
        in.flowLag_s = optionalNonNegative(*f, "flow_lag_s", in.flowLag_s);
        in.flowNoise = optionalNonNegative(*f, "flow_noise", in.flowNoise);
        in.pressureLag_s = optionalNonNegative(*f, "pressure_lag_s", in.pressureLag_s);
        in.pressureNoise = optionalNonNegative(*f, "pressure_noise", in.pressureNoise);
        in.levelLag_s = optionalNonNegative(*f, "level_lag_s", in.levelLag_s);
        in.levelNoise = optionalNonNegative(*f, "level_noise", in.levelNoise);
        in.analyzerLag_s = optionalNonNegative(*f, "analyzer_lag_s", in.analyzerLag_s);
        in.analyzerNoise = optionalNonNegative(*f, "analyzer_noise", in.analyzerNoise);
        in.temperatureLag_s = optionalNonNegative(*f, "temperature_lag_s", in.temperatureLag_s);
    }

    study.fuzzy.rules = defaultFuzzyRules();
    if (auto f = root.optional("fuzzy")) {
        rejectUnknownFields(*f, {"rules", "xd_scale", "xw_scale", "gain", "delta_max_kmol_h", "bleed_s"});
        if (f->has("rules"))
            study.fuzzy.rules = (*f)["rules"].strings();
        study.fuzzy.xdScale = optionalPositive(*f, "xd_scale", study.fuzzy.xdScale);
        study.fuzzy.xwScale = optionalPositive(*f, "xw_scale", study.fuzzy.xwScale);
        study.fuzzy.gain = optionalNonNegative(*f, "gain", study.fuzzy.gain);
        study.fuzzy.deltaMax_kmol_h = optionalPositive(*f, "delta_max_kmol_h", study.fuzzy.deltaMax_kmol_h);
        study.fuzzy.bleed_s = optionalNonNegative(*f, "bleed_s", study.fuzzy.bleed_s);
    }
    FuzzyRegulator check(study.fuzzy.rules, (source.empty() ? "" : source + ": ") + "fuzzy.rules");

    std::set<std::string> loopTags;
    for (const LoopDefinition& l : loopCatalogue())
        loopTags.insert(l.tag);
    if (auto f = root.optional("loops")) {
        if (!f->json().is_object())
            f->fail("expected an object {\"PC-101\": {\"kp\": …}, …}");
        for (const auto& [tag, value] : f->json().items()) {
            if (!loopTags.count(tag))
                (*f)[tag].fail("unknown loop (loops are PC-k01, PC-k02, FC-k03, FC-k04, XC-k05, XY-k04, AC-k06, "
                               "LC-k01, LC-k03 with k = 1, 2)");
            study.loops[tag] = parseTuning((*f)[tag]);
        }
    }
    std::set<std::string> tagNames;
    for (const TagInfo& t : tagCatalogue())
        tagNames.insert(t.tag);
    if (auto f = root.optional("limits")) {
        if (!f->json().is_object())
            f->fail("expected an object {\"AT-105\": [low, high], …} (null = open side)");
        for (const auto& [tag, value] : f->json().items()) {
            const JsonField entry = (*f)[tag];
            if (!tagNames.count(tag))
                entry.fail("unknown tag");
            if (!value.is_array() || value.size() != 2)
                entry.fail("expected [low, high] with null for an open side");
            double bounds[2];
            for (std::size_t s = 0; s < 2; ++s)
                bounds[s] = value[s].is_null() ? kNoLimit : entry[s].numberIn(-kMaxValue, kMaxValue);
            if (std::isfinite(bounds[0]) && std::isfinite(bounds[1]) && !(bounds[0] < bounds[1]))
                entry.fail("low limit must be below the high limit");
            study.limits[tag] = {bounds[0], bounds[1]};
        }
    }
    study.sample_s = root.has("sample_s") ? root["sample_s"].numberIn(kMinSample_s, 60.0) : study.sample_s;
    study.record_s = root.has("record_s") ? positive(root["record_s"]) : study.record_s;
    if (study.record_s < study.sample_s)
        root["record_s"].fail("must not be shorter than sample_s");
    study.violationHold_s = optionalNonNegative(root, "violation_hold_s", study.violationHold_s);
    if (auto f = root.optional("integrator")) {
        rejectUnknownFields(*f, {"rtol", "atol"});
        study.relativeTolerance = f->numberInOr("rtol", 1e-14, 0.1, study.relativeTolerance);
        study.absoluteTolerance = f->numberInOr("atol", 1e-20, 1.0, study.absoluteTolerance);
    }

    // The feed must stay physical and separable over the whole scenario (checked every 10 s).
    const ColumnSpec& first = study.columns[0];
    const ColumnSpec& second = study.columns[1];
    const double step = std::max(10.0, study.scenario.duration_s / 100000.0);
    for (double t = 0.0; t <= study.scenario.duration_s + 1e-9; t += step) {
        double F = 0.0, xM = 0.0, xD = 0.0;
        feedAt(study.scenario, t, F, xM, xD);
        const std::string at = "at t = " + formatNumber(t) + " s ";
        if (!(F > 0.0))
            sc.fail(at + "the feed flow is " + formatNumber(F) + " kmol/h; flows must be positive");
        if (xM < 0.0 || xD < 0.0 || xM + xD > 1.0)
            sc.fail(at + "the feed composition MEA " + formatNumber(xM) + ", DEA " + formatNumber(xD) +
                    " is not a mixture (fractions must be ≥ 0 and sum to ≤ 1)");
        if (!(xM > first.xwTarget && xM < first.xdTarget))
            sc.fail(at + "the feed MEA fraction " + formatNumber(xM) + " is outside (xw, xd) of stage 1: (1) gives no "
                    "distillate flow between 0 and F");
        const double heavyDEA = xD / (1.0 - xM);
        if (!(heavyDEA > second.xwTarget && heavyDEA < second.xdTarget))
            sc.fail(at + "the DEA fraction of the stage 2 feed (≈ " + formatNumber(heavyDEA) +
                    ") is outside (xw, xd) of stage 2");
    }
    return study;
}

Json toJson(const Study& study)
{
    Json j;
    j["verstak"] = kStudyFormatVersion;
    j["domain"] = "column";
    j["name"] = study.name;
    j["description"] = study.description;
    j["columns"] = Json::array();
    for (const ColumnSpec& c : study.columns)
        j["columns"].push_back({{"name", c.name},
                                {"packing_height_m", c.packingHeight_m},
                                {"hetp_m", c.hetp_m},
                                {"feed_stage", c.feedStage},
                                {"pressure_kPa", c.pressure_kPa},
                                {"stage_holdup_kmol", c.stageHoldup_kmol},
                                {"drum_holdup_kmol", c.drumHoldup_kmol},
                                {"reboiler_holdup_kmol", c.reboilerHoldup_kmol},
                                {"reboiler_ua_kW_K", c.reboilerUA_kW_per_K},
                                {"steam_header_MPa", c.steamHeader_MPa},
                                {"xd_target", c.xdTarget},
                                {"xw_target", c.xwTarget},
                                {"reflux_ratio", c.refluxRatio},
                                {"alpha_min", c.alphaMin},
                                {"alpha_max", c.alphaMax},
                                {"distillate_max_kmol_h", c.distillateMax_kmol_h},
                                {"reflux_max_kmol_h", c.refluxMax_kmol_h},
                                {"bottoms_max_kmol_h", c.bottomsMax_kmol_h}});
    Json sc = {{"duration_s", study.scenario.duration_s},
               {"feed_kmol_h", study.scenario.feed_kmol_h},
               {"x_MEA", study.scenario.feedMEA},
               {"x_DEA", study.scenario.feedDEA},
               {"disturbances", Json::array()}};
    for (const Disturbance& d : study.scenario.disturbances) {
        Json dj = {{"signal", d.signal}, {"kind", kindId(d.kind)}};
        if (d.kind == Disturbance::Kind::Table) {
            dj["table"] = Json::array();
            for (const auto& [t, v] : d.table)
                dj["table"].push_back({t, v});
        } else {
            dj["start_s"] = d.start_s;
            dj["amplitude"] = d.amplitude;
            if (std::isfinite(d.end_s))
                dj["end_s"] = d.end_s;
            if (d.kind == Disturbance::Kind::Sine || d.kind == Disturbance::Kind::Noise)
                dj["period_s"] = d.period_s;
            if (d.kind == Disturbance::Kind::Noise)
                dj["seed"] = d.seed;
        }
        sc["disturbances"].push_back(dj);
    }
    j["scenario"] = sc;
    const Instruments& in = study.instruments;
    j["instruments"] = {{"seed", in.seed},
                        {"flow_lag_s", in.flowLag_s},
                        {"flow_noise", in.flowNoise},
                        {"pressure_lag_s", in.pressureLag_s},
                        {"pressure_noise", in.pressureNoise},
                        {"level_lag_s", in.levelLag_s},
                        {"level_noise", in.levelNoise},
                        {"analyzer_lag_s", in.analyzerLag_s},
                        {"analyzer_noise", in.analyzerNoise},
                        {"temperature_lag_s", in.temperatureLag_s}};
    j["fuzzy"] = {{"rules", study.fuzzy.rules},
                  {"xd_scale", study.fuzzy.xdScale},
                  {"xw_scale", study.fuzzy.xwScale},
                  {"gain", study.fuzzy.gain},
                  {"delta_max_kmol_h", study.fuzzy.deltaMax_kmol_h},
                  {"bleed_s", study.fuzzy.bleed_s}};
    j["loops"] = Json::object();
    for (const auto& [tag, t] : study.loops) {
        Json lj = {{"kp", t.kp}, {"ti_s", t.ti_s}, {"td_s", t.td_s}};
        if (!t.mode.empty())
            lj["mode"] = t.mode;
        j["loops"][tag] = lj;
    }
    j["limits"] = Json::object();
    for (const auto& [tag, band] : study.limits)
        j["limits"][tag] = {std::isfinite(band.first) ? Json(band.first) : Json(nullptr),
                            std::isfinite(band.second) ? Json(band.second) : Json(nullptr)};
    j["sample_s"] = study.sample_s;
    j["record_s"] = study.record_s;
    j["violation_hold_s"] = study.violationHold_s;
    j["integrator"] = {{"rtol", study.relativeTolerance}, {"atol", study.absoluteTolerance}};
    return j;
}

} // namespace verstak::column
