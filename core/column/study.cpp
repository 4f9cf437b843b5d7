#include "column/study.h"

#include "column/fuzzy.h"
#include "column/study_fields.h"
#include "column/study_plant.h"
#include "column/tags.h"
#include "common/output.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>

namespace verstak::column {
using namespace fields;

namespace {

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

/// The second tap k of a maximal-length shift register x^n + x^k + 1 (0: no such trinomial).
int prbsTap(int order)
{
    static const int taps[] = {0, 0, 0, 2, 3, 3, 5, 6, 0, 5, 7, 9};
    return order >= 0 && order < 12 ? taps[order] : 0;
}

/// "F" → −1, "x_<component>" → its index (the last component is not a signal: it is the rest).
int feedSignal(const std::string& signal, const std::vector<ComponentSpec>& components)
{
    if (signal == "F")
        return -1;
    for (std::size_t i = 0; i + 1 < components.size(); ++i)
        if (signal == "x_" + components[i].name)
            return static_cast<int>(i);
    return -2;
}

std::string feedSignalNames(const std::vector<ComponentSpec>& components)
{
    std::string names = "F";
    for (std::size_t i = 0; i + 1 < components.size(); ++i)
        names += ", x_" + components[i].name;
    return names;
}

Disturbance parseDisturbance(const JsonField& f, const std::vector<ComponentSpec>& components)
{
    rejectUnknownFields(f, {"signal", "kind", "start_s", "end_s", "amplitude", "period_s", "seed", "table"});
    Disturbance d;
    d.signal = f["signal"].string();
    if (feedSignal(d.signal, components) < -1)
        f["signal"].fail("unknown signal '" + d.signal + "' (use " + feedSignalNames(components) + ")");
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

Experiment parseExperiment(const JsonField& f, const Study& study)
{
    rejectUnknownFields(f, {"input", "column", "signal", "amplitude", "start_s", "width_s", "bit_s", "order", "seed"});
    Experiment e;
    e.input = f["input"].string();
    const bool columnInput = e.input == "L" || e.input == "V" || e.input == "D" || e.input == "B";
    if (!columnInput && e.input != "z_F" && feedSignal(e.input, study.components) < -1)
        f["input"].fail("unknown input '" + e.input + "' (use L, V, D, B of a column, z_F or " +
                        feedSignalNames(study.components) + ")");
    if (f.has("column")) {
        if (!columnInput)
            f["column"].fail("the feed inputs belong to the first column; leave column out");
        e.column = f["column"].integer() - 1;
        if (e.column < 0 || e.column >= static_cast<int>(study.columns.size()))
            f["column"].fail("expected 1 … " + std::to_string(study.columns.size()) + ", found " +
                             std::to_string(e.column + 1));
    }
    if ((e.input == "D" || e.input == "B") &&
        study.columns[static_cast<std::size_t>(e.column)].levelControl == LevelControl::Ideal)
        f["input"].fail("with ideal level control " + e.input + " follows the level (D = V − L, B = L − V); "
                        "use level_control \"p\" to move it");
    const std::string signal = f["signal"].string();
    e.amplitude = f["amplitude"].numberIn(-kMaxValue, kMaxValue);
    if (e.amplitude == 0.0)
        f["amplitude"].fail("must not be zero");
    e.start_s = f.has("start_s") ? nonNegative(f["start_s"], kMaxDuration_s) : 0.0;
    if (!(e.start_s < study.scenario.duration_s))
        f["start_s"].fail("must be before the end of the scenario (" + formatNumber(study.scenario.duration_s) + " s)");
    if (signal == "step") {
        e.signal = Experiment::Signal::Step;
    } else if (signal == "pulse") {
        e.signal = Experiment::Signal::Pulse;
        e.width_s = positive(f["width_s"]);
    } else if (signal == "prbs") {
        e.signal = Experiment::Signal::Prbs;
        e.bit_s = positive(f["bit_s"]);
        e.order = f.integerOr("order", e.order);
        if (prbsTap(e.order) == 0)
            f["order"].fail("expected a maximal-length shift register of 3, 4, 5, 6, 7, 9, 10 or 11 bits, found " +
                            std::to_string(e.order));
        e.seed = static_cast<unsigned>(f.integerOr("seed", 1));
        if (e.seed == 0 || e.seed >= (1u << e.order))
            f["seed"].fail("the register start must be 1 … 2^order − 1");
    } else {
        f["signal"].fail("unknown signal '" + signal + "' (use step, pulse or prbs)");
    }
    return e;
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

void parseScenario(const JsonField& root, Study& study)
{
    const JsonField sc = root["scenario"];
    std::set<std::string> known = {"kind", "duration_s", "feed_kmol_h", "disturbances"};
    for (std::size_t i = 0; i + 1 < study.components.size(); ++i)
        known.insert("x_" + study.components[i].name);
    rejectUnknownFields(sc, known);
    Scenario& s = study.scenario;
    const std::string kind = sc.stringOr("kind", "closed_loop");
    if (kind == "closed_loop")
        s.kind = ScenarioKind::ClosedLoop;
    else if (kind == "open_loop")
        s.kind = ScenarioKind::OpenLoop;
    else
        sc["kind"].fail("unknown kind '" + kind + "' (use closed_loop or open_loop)");
    s.duration_s = positive(sc["duration_s"], kMaxDuration_s);
    s.feed_kmol_h = positive(sc["feed_kmol_h"]);
    s.feed.clear();
    double rest = 1.0;
    for (std::size_t i = 0; i + 1 < study.components.size(); ++i) {
        s.feed.push_back(fraction(sc["x_" + study.components[i].name]));
        rest -= s.feed.back();
    }
    if (!(rest > 0.0))
        sc["x_" + study.components[study.components.size() - 2].name].fail(
            "the fractions must sum to below 1 (the rest is " + study.components.back().name + ")");
    s.feed.push_back(rest);
    s.disturbances.clear();
    if (auto list = sc.optional("disturbances"))
        for (std::size_t i = 0; i < list->size(); ++i)
            s.disturbances.push_back(parseDisturbance((*list)[i], study.components));
}

void parseOpenLoop(const JsonField& root, Study& study)
{
    const bool open = study.scenario.kind == ScenarioKind::OpenLoop;
    for (const char* key : {"experiments", "identification"})
        if (root.has(key) && !open)
            root[key].fail("belongs to an open-loop scenario (scenario.kind \"open_loop\")");
    if (!open)
        return;
    if (auto list = root.optional("experiments"))
        for (std::size_t i = 0; i < list->size(); ++i)
            study.experiments.push_back(parseExperiment((*list)[i], study));
    if (auto f = root.optional("identification")) {
        rejectUnknownFields(*f, {"enabled", "relative_step"});
        study.identification.enabled = f->booleanOr("enabled", true);
        study.identification.relativeStep = optionalPositive(*f, "relative_step", study.identification.relativeStep);
        if (study.identification.relativeStep > 0.1)
            (*f)["relative_step"].fail("steps for a steady-state gain must be small: at most 0.1 of the flow");
    }
    if (study.experiments.empty() && !study.identification.enabled)
        root["experiments"].fail("an open-loop scenario needs an experiment or the identification");
}

void parseInstruments(const JsonField& root, Instruments& in)
{
    auto f = root.optional("instruments");
    if (!f)
        return;
    rejectUnknownFields(*f, {"seed", "flow_lag_s", "flow_noise", "pressure_lag_s", "pressure_noise", "level_lag_s",
                             "level_noise", "analyzer_lag_s", "analyzer_noise", "temperature_lag_s"});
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

void parseLoopsAndLimits(const JsonField& root, Study& study)
{
    std::set<std::string> loopTags;
    std::string loopList;
    for (const LoopDefinition& l : loopCatalogue(study)) {
        loopTags.insert(l.tag);
        if (l.column == 0)
            loopList += (loopList.empty() ? "" : ", ") + l.tag;
    }
    if (auto f = root.optional("loops")) {
        if (!f->json().is_object())
            f->fail("expected an object {\"PC-101\": {\"kp\": …}, …}");
        for (const auto& [tag, value] : f->json().items()) {
            if (!loopTags.count(tag))
                (*f)[tag].fail("unknown loop (this plant's loops are " + loopList + ", the same for column k = 1 … " +
                               std::to_string(study.columns.size()) + ")");
            study.loops[tag] = parseTuning((*f)[tag]);
        }
    }
    std::set<std::string> tagNames;
    for (const TagInfo& t : tagCatalogue(study))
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
}

/// The feed must stay physical and separable over the whole scenario (checked every 10 s):
/// each column's light key in its feed (ideal upstream splits) between its targets, so
/// that (1) gives a distillate flow between 0 and the feed.
void checkFeedOverScenario(const JsonField& root, const Study& study)
{
    const JsonField sc = root["scenario"];
    const FeedSchedule schedule(study);
    std::vector<double> x;
    const double step = std::max(10.0, study.scenario.duration_s / 100000.0);
    for (double t = 0.0; t <= study.scenario.duration_s + 1e-9; t += step) {
        double F = 0.0;
        schedule.at(t, F, x);
        const std::string at = "at t = " + formatNumber(t) + " s ";
        if (!(F > 0.0))
            sc.fail(at + "the feed flow is " + formatNumber(F) + " kmol/h; flows must be positive");
        double sum = 0.0;
        bool negative = false;
        for (std::size_t i = 0; i + 1 < x.size(); ++i) {
            negative = negative || x[i] < 0.0;
            sum += x[i];
        }
        if (negative || sum > 1.0) {
            std::string text;
            for (std::size_t i = 0; i + 1 < x.size(); ++i)
                text += (i ? ", " : "") + study.components[i].name + " " + formatNumber(x[i]);
            sc.fail(at + "the feed composition " + text + " is not a mixture (fractions must be ≥ 0 and sum to ≤ 1)");
        }
        double remaining = 1.0;
        for (std::size_t k = 0; k < study.columns.size(); ++k) {
            const ColumnSpec& col = study.columns[k];
            const double lk = remaining > 0.0 ? x[k] / remaining : 0.0;
            remaining -= x[k];
            if (!(lk > col.xwTarget && lk < col.xdTarget))
                sc.fail(at + "the " + study.components[k].name + " fraction of the feed of column " +
                        std::to_string(k + 1) + " (≈ " + formatNumber(lk) + ") is outside (xw, xd) = (" +
                        formatNumber(col.xwTarget) + ", " + formatNumber(col.xdTarget) +
                        "): (1) gives no distillate flow between 0 and its feed");
        }
    }
}

} // namespace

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
        if (tab.empty())
            return 0.0;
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

double experimentValue(const Experiment& e, double t)
{
    if (t < e.start_s)
        return 0.0;
    switch (e.signal) {
    case Experiment::Signal::Step: return e.amplitude;
    case Experiment::Signal::Pulse: return t < e.start_s + e.width_s ? e.amplitude : 0.0;
    case Experiment::Signal::Prbs: {
        // Bit k of the maximal-length sequence from the register start `seed` (period 2^n − 1).
        const auto k = static_cast<std::uint64_t>(std::floor((t - e.start_s) / e.bit_s));
        const std::uint64_t period = (1u << e.order) - 1u;
        std::uint32_t reg = e.seed;
        const int tap = prbsTap(e.order);
        for (std::uint64_t i = 0; i < k % period; ++i) {
            const std::uint32_t bit = ((reg >> (e.order - 1)) ^ (reg >> (tap - 1))) & 1u;
            reg = ((reg << 1) | bit) & static_cast<std::uint32_t>(period);
        }
        return (reg >> (e.order - 1)) & 1u ? e.amplitude : -e.amplitude;
    }
    }
    return 0.0;
}

FeedSchedule::FeedSchedule(const Study& study) : scenario_(&study.scenario)
{
    for (const Disturbance& d : study.scenario.disturbances)
        targets_.push_back(feedSignal(d.signal, study.components));
}

void FeedSchedule::at(double t, double& F, std::vector<double>& x) const
{
    F = scenario_->feed_kmol_h;
    x = scenario_->feed;
    for (std::size_t k = 0; k < targets_.size(); ++k) {
        const double v = disturbanceValue(scenario_->disturbances[k], t);
        if (targets_[k] == -1)
            F += v;
        else if (targets_[k] >= 0)
            x[static_cast<std::size_t>(targets_[k])] += v;
    }
    double rest = 1.0;
    for (std::size_t i = 0; i + 1 < x.size(); ++i)
        rest -= x[i];
    x.back() = rest;
}

Study parseStudy(const Json& json, const std::string& source)
{
    checkStudyHeader(json, source, "column");
    const JsonField root = JsonField::root(json, source);
    rejectUnknownFields(root, {"verstak", "domain", "name", "description", "vle", "components", "columns", "scenario",
                               "experiments", "identification", "instruments", "fuzzy", "loops", "limits", "sample_s",
                               "record_s", "violation_hold_s", "integrator"});
    Study study;
    study.name = root.stringOr("name", "Column study");
    study.description = root.stringOr("description", "");
    const std::string vle = root.stringOr("vle", "raoult");
    if (vle == "raoult")
        study.vle = VleModel::Raoult;
    else if (vle == "constant_alpha")
        study.vle = VleModel::ConstantAlpha;
    else
        root["vle"].fail("unknown VLE model '" + vle + "' (use raoult or constant_alpha)");
    study.components = parseComponents(root, study.vle);

    const JsonField columns = root["columns"];
    const std::size_t most = std::min<std::size_t>(kMaxColumns, study.components.size() - 1);
    if (columns.size() < 1 || columns.size() > most)
        columns.fail("expected 1 to " + std::to_string(most) + " columns in series for " +
                     std::to_string(study.components.size()) + " components (column k takes component k overhead), "
                     "found " + std::to_string(columns.size()));
    for (std::size_t k = 0; k < columns.size(); ++k)
        study.columns.push_back(parseColumn(columns[k], static_cast<int>(k), study.components, study.vle));

    parseScenario(root, study);
    parseOpenLoop(root, study);
    parseInstruments(root, study.instruments);
    study.fuzzy = parseFuzzy(root, source);
    parseLoopsAndLimits(root, study);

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
    checkFeedOverScenario(root, study);
    return study;
}

Json toJson(const Study& study)
{
    Json j;
    j["verstak"] = kStudyFormatVersion;
    j["domain"] = "column";
    j["name"] = study.name;
    j["description"] = study.description;
    j["vle"] = study.vle == VleModel::ConstantAlpha ? "constant_alpha" : "raoult";
    j["components"] = Json::array();
    for (const ComponentSpec& c : study.components)
        j["components"].push_back(componentJson(c, study.vle));
    j["columns"] = Json::array();
    for (const ColumnSpec& c : study.columns)
        j["columns"].push_back(columnJson(c, study.vle));
    const Scenario& s = study.scenario;
    Json sc = {{"kind", s.kind == ScenarioKind::OpenLoop ? "open_loop" : "closed_loop"},
               {"duration_s", s.duration_s},
               {"feed_kmol_h", s.feed_kmol_h},
               {"disturbances", Json::array()}};
    for (std::size_t i = 0; i + 1 < study.components.size() && i < s.feed.size(); ++i)
        sc["x_" + study.components[i].name] = s.feed[i];
    for (const Disturbance& d : s.disturbances)
        sc["disturbances"].push_back(disturbanceJson(d));
    j["scenario"] = sc;
    if (s.kind == ScenarioKind::OpenLoop) {
        j["experiments"] = Json::array();
        for (const Experiment& e : study.experiments)
            j["experiments"].push_back(experimentJson(e));
        j["identification"] = {{"enabled", study.identification.enabled},
                               {"relative_step", study.identification.relativeStep}};
    }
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
    j["fuzzy"] = fuzzyJson(study.fuzzy);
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

Json disturbanceJson(const Disturbance& d)
{
    static const char* kinds[] = {"step", "ramp", "sine", "noise", "table"};
    Json dj = {{"signal", d.signal}, {"kind", kinds[static_cast<int>(d.kind)]}};
    if (d.kind == Disturbance::Kind::Table) {
        dj["table"] = Json::array();
        for (const auto& [t, v] : d.table)
            dj["table"].push_back({t, v});
        return dj;
    }
    dj["start_s"] = d.start_s;
    dj["amplitude"] = d.amplitude;
    if (std::isfinite(d.end_s))
        dj["end_s"] = d.end_s;
    if (d.kind == Disturbance::Kind::Sine || d.kind == Disturbance::Kind::Noise)
        dj["period_s"] = d.period_s;
    if (d.kind == Disturbance::Kind::Noise)
        dj["seed"] = d.seed;
    return dj;
}

Json experimentJson(const Experiment& e)
{
    static const char* signals[] = {"step", "pulse", "prbs"};
    Json j = {{"input", e.input}, {"signal", signals[static_cast<int>(e.signal)]}, {"amplitude", e.amplitude},
              {"start_s", e.start_s}};
    if (e.input == "L" || e.input == "V" || e.input == "D" || e.input == "B")
        j["column"] = e.column + 1;
    if (e.signal == Experiment::Signal::Pulse)
        j["width_s"] = e.width_s;
    if (e.signal == Experiment::Signal::Prbs) {
        j["bit_s"] = e.bit_s;
        j["order"] = e.order;
        j["seed"] = e.seed;
    }
    return j;
}

} // namespace verstak::column
