#include "plasma/study.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace verstak::plasma {
namespace {

std::string formatNumber(double v)
{
    std::ostringstream s;
    s << v;
    return s.str();
}

StateSignature parseState(const JsonField& f)
{
    rejectUnknownFields(f, {"name", "dc_ma", "harmonics", "white_ma", "pink_ma", "burst_rate_hz", "burst_ma",
                            "burst_frequency_hz", "burst_decay_s", "alarm", "heat_gain_c", "cloud_mm", "cloud_ratio",
                            "pulsation_mm", "pulsation_hz", "hardening"});
    StateSignature s;
    s.name = f["name"].string();
    if (s.name.empty() || s.name.size() > 40)
        f["name"].fail("expected a name of 1–40 characters");
    s.dc_ma = f.numberInOr("dc_ma", -100.0, 100.0, 0.0);
    if (auto h = f.optional("harmonics")) {
        if (h->size() > 32)
            h->fail("expected at most 32 harmonics, found " + std::to_string(h->size()));
        for (std::size_t i = 0; i < h->size(); ++i) {
            const JsonField item = (*h)[i];
            rejectUnknownFields(item, {"frequency_hz", "amplitude_ma"});
            s.harmonics.push_back({item["frequency_hz"].numberIn(0.1, 5e6), item["amplitude_ma"].numberIn(0.0, 100.0)});
        }
    }
    s.white_ma = f.numberInOr("white_ma", 0.0, 100.0, 0.0);
    s.pink_ma = f.numberInOr("pink_ma", 0.0, 100.0, 0.0);
    s.burst_rate_hz = f.numberInOr("burst_rate_hz", 0.0, 10000.0, 0.0);
    s.burst_ma = f.numberInOr("burst_ma", 0.0, 100.0, 0.0);
    s.burst_frequency_hz = f.numberInOr("burst_frequency_hz", 1.0, 5e6, 3000.0);
    s.burst_decay_s = f.numberInOr("burst_decay_s", 1e-6, 1.0, 0.002);
    s.alarm = f.booleanOr("alarm", false);
    s.heat_gain_c = f.numberInOr("heat_gain_c", 0.0, 3000.0, 0.0);
    s.cloud_mm = f.numberInOr("cloud_mm", 0.0, 1000.0, 0.0);
    s.cloud_ratio = f.numberInOr("cloud_ratio", 0.05, 1.0, 0.7);
    s.pulsation_mm = f.numberInOr("pulsation_mm", 0.0, 100.0, 0.0);
    s.pulsation_hz = f.numberInOr("pulsation_hz", 0.01, 12.0, 2.0);
    s.hardening = f.numberInOr("hardening", 0.0, 1.0, 1.0);
    return s;
}

Process parseProcess(const JsonField& f)
{
    rejectUnknownFields(f, {"ambient_c", "thermal_tau_s", "sensor_lag_s", "temperature_rate_hz", "temperature_resolution_c",
                            "temperature_noise_c", "frames_per_s", "diameter_noise_mm", "power_scale", "hardness"});
    Process p;
    p.ambient_c = f.numberInOr("ambient_c", -30.0, 100.0, p.ambient_c);
    p.thermal_tau_s = f.numberInOr("thermal_tau_s", 0.1, 1e5, p.thermal_tau_s);
    p.sensor_lag_s = f.numberInOr("sensor_lag_s", 0.0, 1000.0, p.sensor_lag_s);
    p.temperature_rate_hz = f.numberInOr("temperature_rate_hz", 0.1, 100.0, p.temperature_rate_hz);
    p.temperature_resolution_c = f.numberInOr("temperature_resolution_c", 0.0, 10.0, p.temperature_resolution_c);
    p.temperature_noise_c = f.numberInOr("temperature_noise_c", 0.0, 50.0, p.temperature_noise_c);
    p.frames_per_s = f.numberInOr("frames_per_s", 1.0, 1000.0, p.frames_per_s);
    p.diameter_noise_mm = f.numberInOr("diameter_noise_mm", 0.0, 100.0, p.diameter_noise_mm);
    p.power_scale = f.numberInOr("power_scale", 0.0, 10.0, p.power_scale);
    if (auto h = f.optional("hardness")) {
        rejectUnknownFields(*h, {"k", "dose_s", "rate_scale_c_s", "temperature_scale_c"});
        Hardness& d = p.hardness;
        d.k = h->numberInOr("k", 0.0, 1e6, d.k);
        d.dose_s = h->numberInOr("dose_s", 1e-3, 1e6, d.dose_s);
        d.rate_scale_c_s = h->numberInOr("rate_scale_c_s", 1e-3, 1e4, d.rate_scale_c_s);
        d.temperature_scale_c = h->numberInOr("temperature_scale_c", 1e-3, 1e5, d.temperature_scale_c);
    }
    return p;
}

SeriesSource parseSeriesSource(const JsonField& f)
{
    rejectUnknownFields(f, {"file", "csv"});
    SeriesSource s;
    s.file = f.stringOr("file", "");
    s.csv = f.stringOr("csv", "");
    if (s.file.empty() == s.csv.empty())
        f.fail("expected either \"file\" (a CSV file, relative to the study) or \"csv\" (its text)");
    return s;
}

Trial parseTrial(const JsonField& f)
{
    rejectUnknownFields(f, {"name", "temperature", "diameters", "frames", "density_increment"});
    Trial t;
    t.name = f["name"].string();
    if (t.name.empty() || t.name.size() > 60)
        f["name"].fail("expected a name of 1–60 characters");
    if (auto s = f.optional("temperature"))
        t.temperature = parseSeriesSource(*s);
    if (auto s = f.optional("diameters"))
        t.diameters = parseSeriesSource(*s);
    if (auto s = f.optional("frames")) {
        rejectUnknownFields(*s, {"folder", "mm_per_px", "threshold"});
        if (!t.diameters.empty())
            s->fail("give the cloud diameters either as a series (\"diameters\") or as frames, not both");
        t.frames.folder = (*s)["folder"].string();
        if (t.frames.folder.empty())
            (*s)["folder"].fail("expected the folder of the frames");
        t.frames.mm_per_px = s->numberInOr("mm_per_px", 1e-6, 1e4, t.frames.mm_per_px);
        t.frames.threshold = s->numberInOr("threshold", 0.05, 0.95, t.frames.threshold);
    }
    if (t.temperature.empty() && t.diameters.empty() && t.frames.folder.empty())
        f.fail("a trial needs a temperature series, cloud diameters or frames");
    if (auto d = f.optional("density_increment"))
        t.density_increment = d->numberIn(-1e6, 1e6);
    return t;
}

Supervisor parseSupervisor(const JsonField& f, const std::vector<StateSignature>& states)
{
    rejectUnknownFields(f, {"target_rates_c_s", "duration_s", "sample_rate_hz", "rate_window_s", "kp", "ki", "model_gain_c", "power_min",
                            "power_max", "power_start", "base_state", "low_state", "low_power", "high_state", "high_power",
                            "high_onset_s", "backoff", "disturbances"});
    Supervisor s;
    if (auto r = f.optional("target_rates_c_s")) {
        if (r->size() < 1 || r->size() > 20)
            r->fail("expected 1–20 target heating rates, found " + std::to_string(r->size()));
        s.target_rates_c_s.clear();
        for (std::size_t i = 0; i < r->size(); ++i)
            s.target_rates_c_s.push_back((*r)[i].numberIn(0.001, 1000.0));
    }
    s.duration_s = f.numberInOr("duration_s", 5.0, 86400.0, s.duration_s);
    s.sample_rate_hz = f.numberInOr("sample_rate_hz", 25000.0, 50e6, s.sample_rate_hz);
    s.rate_window_s = f.numberInOr("rate_window_s", 2.0, 600.0, s.rate_window_s);
    s.kp = f.numberInOr("kp", 0.0, 100.0, s.kp);
    s.ki = f.numberInOr("ki", 1e-6, 100.0, s.ki);
    s.model_gain_c = f.numberInOr("model_gain_c", 0.0, 1e5, s.model_gain_c);
    s.power_min = f.numberInOr("power_min", 0.0, 10.0, s.power_min);
    s.power_max = f.numberInOr("power_max", 0.01, 10.0, s.power_max);
    if (s.power_max <= s.power_min)
        f["power_max"].fail("must be above power_min (" + formatNumber(s.power_min) + ")");
    s.power_start = f.numberInOr("power_start", s.power_min, s.power_max, std::clamp(s.power_start, s.power_min, s.power_max));
    auto stateField = [&](const char* key) {
        const std::string name = f.stringOr(key, "");
        if (!name.empty() && std::none_of(states.begin(), states.end(), [&](const StateSignature& st) { return st.name == name; }))
            f[key].fail("no state named \"" + name.substr(0, 40) + "\" in states");
        return name;
    };
    s.base_state = stateField("base_state");
    s.low_state = stateField("low_state");
    s.high_state = stateField("high_state");
    s.low_power = f.numberInOr("low_power", 0.0, 10.0, s.low_power);
    s.high_power = f.numberInOr("high_power", 0.0, 1e9, s.high_power);
    s.high_onset_s = f.numberInOr("high_onset_s", 0.0, 600.0, s.high_onset_s);
    s.backoff = f.numberInOr("backoff", 0.1, 1.0, s.backoff);
    if (auto d = f.optional("disturbances")) {
        if (d->size() > 100)
            d->fail("expected at most 100 disturbances, found " + std::to_string(d->size()));
        for (std::size_t i = 0; i < d->size(); ++i) {
            const JsonField item = (*d)[i];
            rejectUnknownFields(item, {"at_s", "heat_factor", "high_power_factor"});
            s.disturbances.push_back({item["at_s"].numberIn(0.0, 86400.0), item.numberInOr("heat_factor", 0.01, 100.0, 1.0),
                                      item.numberInOr("high_power_factor", 0.01, 100.0, 1.0)});
        }
    }
    return s;
}

} // namespace

std::vector<Band> defaultBands(double low_hz, double high_hz)
{
    const double edges[] = {1, 10, 45, 55, 200, 1000, 3000, 10000};
    std::vector<Band> bands;
    for (std::size_t i = 0; i + 1 < std::size(edges); ++i) {
        const double lo = std::max(edges[i], low_hz);
        const double hi = std::min(edges[i + 1], high_hz);
        if (hi > lo)
            bands.push_back({lo, hi});
    }
    return bands;
}

Study parseStudy(const Json& json, const std::string& source)
{
    const JsonField root = JsonField::root(json, source);
    checkStudyHeader(json, source, "plasma");
    rejectUnknownFields(root, {"verstak", "domain", "name", "description", "acquisition", "records", "analysis", "states",
                               "schedule", "detection", "record", "process", "trials", "supervisor"});
    Study study;
    study.name = root.stringOr("name", "");
    study.description = root.stringOr("description", "");
    study.record = root.booleanOr("record", false);

    if (auto a = root.optional("acquisition")) {
        rejectUnknownFields(*a, {"source", "sample_rate_hz", "adc_bits", "full_scale_v", "shunt_ohm", "duration_s", "replay_file",
                                 "seed", "mains_hz", "mains_ma", "transition_s", "threads"});
        Acquisition& q = study.acquisition;
        q.source = a->stringOr("source", q.source);
        if (q.source != "simulator" && q.source != "replay" && q.source != "none")
            (*a)["source"].fail("expected \"simulator\", \"replay\" or \"none\", found \"" + q.source.substr(0, 40) + "\"");
        q.sample_rate_hz = a->numberInOr("sample_rate_hz", 100.0, 50e6, q.sample_rate_hz);
        q.adc_bits = int(a->integerInOr("adc_bits", 8, 24, q.adc_bits));
        q.full_scale_v = a->numberInOr("full_scale_v", 1e-3, 1000.0, q.full_scale_v);
        q.shunt_ohm = a->numberInOr("shunt_ohm", 1e-3, 1e9, q.shunt_ohm);
        q.duration_s = a->numberInOr("duration_s", 0.0, 86400.0, q.duration_s);
        q.replay_file = a->stringOr("replay_file", "");
        q.seed = unsigned(a->integerInOr("seed", 0, 4294967295LL, q.seed));
        q.mains_hz = a->numberInOr("mains_hz", 1.0, 1000.0, q.mains_hz);
        if (auto m = a->optional("mains_ma")) {
            q.mains_ma = m->numbers();
            if (q.mains_ma.size() > 20)
                m->fail("expected at most 20 mains harmonics, found " + std::to_string(q.mains_ma.size()));
            for (std::size_t i = 0; i < q.mains_ma.size(); ++i)
                (*m)[i].numberIn(0.0, 100.0);
        }
        q.transition_s = a->numberInOr("transition_s", 0.0, 60.0, q.transition_s);
        q.threads = int(a->integerInOr("threads", 1, 2, q.threads));
        if (q.source == "replay" && q.replay_file.empty())
            (*a)["replay_file"].fail("a replay needs the recording's path");
        if (q.source == "simulator" && q.duration_s <= 0)
            (*a)["duration_s"].fail("a simulated run needs a duration above 0 s");
    }
    if (auto r = root.optional("records")) {
        rejectUnknownFields(*r, {"length_s", "period_s"});
        study.records.length_s = r->numberInOr("length_s", 0.05, 60.0, study.records.length_s);
        study.records.period_s = r->numberInOr("period_s", 0.05, 600.0, study.records.period_s);
        if (study.records.period_s < study.records.length_s)
            (*r)["period_s"].fail("the period (" + formatNumber(study.records.period_s) + " s) is shorter than the record (" +
                                  formatNumber(study.records.length_s) + " s)");
    }
    Analysis& an = study.analysis;
    if (auto a = root.optional("analysis")) {
        rejectUnknownFields(*a, {"low_hz", "high_hz", "segment_s", "overlap", "window", "bands"});
        an.low_hz = a->numberInOr("low_hz", 0.0, 1e6, an.low_hz);
        an.high_hz = a->numberInOr("high_hz", 1.0, 1e6, an.high_hz);
        if (an.high_hz <= an.low_hz)
            (*a)["high_hz"].fail("must be above low_hz (" + formatNumber(an.low_hz) + " Hz)");
        an.segment_s = a->numberInOr("segment_s", 0.001, 10.0, an.segment_s);
        an.overlap = a->numberInOr("overlap", 0.0, 0.9, an.overlap);
        an.window = a->stringOr("window", an.window);
        static const std::set<std::string> windows = {"hann", "hamming", "blackman", "flattop", "rectangular"};
        if (!windows.count(an.window))
            (*a)["window"].fail("expected hann, hamming, blackman, flattop or rectangular, found \"" + an.window.substr(0, 40) + "\"");
        if (auto b = a->optional("bands")) {
            if (b->size() < 1 || b->size() > 64)
                b->fail("expected 1–64 bands, found " + std::to_string(b->size()));
            for (std::size_t i = 0; i < b->size(); ++i) {
                const std::vector<double> edges = (*b)[i].numbers();
                if (edges.size() != 2 || !(edges[1] > edges[0]) || edges[0] < 0)
                    (*b)[i].fail("expected [low_hz, high_hz] with 0 ≤ low < high");
                an.bands.push_back({edges[0], edges[1]});
            }
        }
    }
    if (study.records.length_s < an.segment_s)
        root["analysis"]["segment_s"].fail("the Welch segment is longer than the record (" + formatNumber(study.records.length_s) + " s)");
    if (an.bands.empty())
        an.bands = defaultBands(an.low_hz, an.high_hz);

    if (auto s = root.optional("states")) {
        if (s->size() > 32)
            s->fail("expected at most 32 states, found " + std::to_string(s->size()));
        std::set<std::string> names;
        for (std::size_t i = 0; i < s->size(); ++i) {
            study.states.push_back(parseState((*s)[i]));
            if (!names.insert(study.states.back().name).second)
                (*s)[i]["name"].fail("state \"" + study.states.back().name + "\" is defined twice");
        }
    }
    if (auto s = root.optional("schedule")) {
        if (s->size() > 1000)
            s->fail("expected at most 1000 steps, found " + std::to_string(s->size()));
        std::set<std::string> names;
        for (const auto& st : study.states)
            names.insert(st.name);
        for (std::size_t i = 0; i < s->size(); ++i) {
            const JsonField step = (*s)[i];
            rejectUnknownFields(step, {"state", "duration_s"});
            ScheduleStep st{step["state"].string(), step["duration_s"].numberIn(0.01, 86400.0)};
            if (!names.count(st.state))
                step["state"].fail("no state named \"" + st.state.substr(0, 40) + "\" in states");
            study.schedule.push_back(st);
        }
    }
    if (study.acquisition.source == "simulator" && (study.states.empty() || study.schedule.empty()))
        root.fail("a simulated run needs states and a schedule");
    if (auto p = root.optional("process")) {
        study.process = parseProcess(*p);
        study.hasProcess = true;
        if (study.acquisition.threads > 1)
            root["acquisition"]["threads"].fail("the simulated plant (\"process\") follows the simulator block by block: it runs on one "
                                                "thread (drop \"process\" for two)");
    }
    if (auto t = root.optional("trials")) {
        if (t->size() > 200)
            t->fail("expected at most 200 trials, found " + std::to_string(t->size()));
        std::set<std::string> names;
        for (std::size_t i = 0; i < t->size(); ++i) {
            study.trials.push_back(parseTrial((*t)[i]));
            if (!names.insert(study.trials.back().name).second)
                (*t)[i]["name"].fail("trial \"" + study.trials.back().name + "\" is named twice");
        }
    }
    if (auto s = root.optional("supervisor")) {
        if (study.states.empty() || study.schedule.empty())
            s->fail("the supervisory loop runs the simulator: the study needs states and a schedule");
        study.supervisor = parseSupervisor(*s, study.states);
        study.hasSupervisor = true;
        const std::string base = study.supervisor.base_state.empty() ? study.schedule[std::min<std::size_t>(1, study.schedule.size() - 1)].state
                                                                     : study.supervisor.base_state;
        study.supervisor.base_state = base;
        const auto it = std::find_if(study.states.begin(), study.states.end(), [&](const StateSignature& st) { return st.name == base; });
        if (!study.hasProcess || it == study.states.end() || !(it->heat_gain_c > 0))
            s->fail("the supervisory loop holds a heating rate: it needs the \"process\" section and a base state (\"" + base +
                    "\") with heat_gain_c above 0");
    }
    if (study.acquisition.source == "none" && study.trials.empty() && !study.hasSupervisor)
        root["acquisition"]["source"].fail("\"none\" acquires nothing: the study then needs trials or a supervisor");
    if (auto d = root.optional("detection")) {
        rejectUnknownFields(*d, {"reference_s", "confirm_records", "reject_distance"});
        study.detection.reference_s = d->numberInOr("reference_s", 0.5, 600.0, study.detection.reference_s);
        study.detection.confirm_records = int(d->integerInOr("confirm_records", 1, 10, study.detection.confirm_records));
        study.detection.reject_distance = d->numberInOr("reject_distance", 0.5, 1e6, study.detection.reject_distance);
    }
    return study;
}

Json toJson(const Study& s)
{
    Json j;
    j["verstak"] = kStudyFormatVersion;
    j["domain"] = "plasma";
    j["name"] = s.name;
    j["description"] = s.description;
    const Acquisition& a = s.acquisition;
    j["acquisition"] = {{"source", a.source},         {"sample_rate_hz", a.sample_rate_hz}, {"adc_bits", a.adc_bits},
                        {"full_scale_v", a.full_scale_v}, {"shunt_ohm", a.shunt_ohm},       {"duration_s", a.duration_s},
                        {"seed", a.seed},             {"mains_hz", a.mains_hz},             {"mains_ma", a.mains_ma},
                        {"transition_s", a.transition_s},
                        {"threads", a.threads}};
    if (!a.replay_file.empty())
        j["acquisition"]["replay_file"] = a.replay_file;
    j["records"] = {{"length_s", s.records.length_s}, {"period_s", s.records.period_s}};
    Json bands = Json::array();
    for (const Band& b : s.analysis.bands)
        bands.push_back({b.low_hz, b.high_hz});
    j["analysis"] = {{"low_hz", s.analysis.low_hz},   {"high_hz", s.analysis.high_hz}, {"segment_s", s.analysis.segment_s},
                     {"overlap", s.analysis.overlap}, {"window", s.analysis.window},   {"bands", bands}};
    Json states = Json::array();
    for (const StateSignature& st : s.states) {
        Json h = Json::array();
        for (const Harmonic& x : st.harmonics)
            h.push_back({{"frequency_hz", x.frequency_hz}, {"amplitude_ma", x.amplitude_ma}});
        states.push_back({{"name", st.name},           {"dc_ma", st.dc_ma},
                          {"harmonics", h},            {"white_ma", st.white_ma},
                          {"pink_ma", st.pink_ma},     {"burst_rate_hz", st.burst_rate_hz},
                          {"burst_ma", st.burst_ma},   {"burst_frequency_hz", st.burst_frequency_hz},
                          {"burst_decay_s", st.burst_decay_s}, {"alarm", st.alarm},
                          {"heat_gain_c", st.heat_gain_c}, {"cloud_mm", st.cloud_mm},
                          {"cloud_ratio", st.cloud_ratio}, {"pulsation_mm", st.pulsation_mm},
                          {"pulsation_hz", st.pulsation_hz}, {"hardening", st.hardening}});
    }
    j["states"] = states;
    Json schedule = Json::array();
    for (const ScheduleStep& st : s.schedule)
        schedule.push_back({{"state", st.state}, {"duration_s", st.duration_s}});
    j["schedule"] = schedule;
    j["detection"] = {{"reference_s", s.detection.reference_s},
                      {"confirm_records", s.detection.confirm_records},
                      {"reject_distance", s.detection.reject_distance}};
    j["record"] = s.record;
    // The acquisition's side of the study (what a recording keeps); trials and the
    // supervisory loop refer to files and runs of their own.
    if (s.hasProcess) {
        const Process& p = s.process;
        j["process"] = {{"ambient_c", p.ambient_c},
                        {"thermal_tau_s", p.thermal_tau_s},
                        {"sensor_lag_s", p.sensor_lag_s},
                        {"temperature_rate_hz", p.temperature_rate_hz},
                        {"temperature_resolution_c", p.temperature_resolution_c},
                        {"temperature_noise_c", p.temperature_noise_c},
                        {"frames_per_s", p.frames_per_s},
                        {"diameter_noise_mm", p.diameter_noise_mm},
                        {"power_scale", p.power_scale},
                        {"hardness",
                         {{"k", p.hardness.k},
                          {"dose_s", p.hardness.dose_s},
                          {"rate_scale_c_s", p.hardness.rate_scale_c_s},
                          {"temperature_scale_c", p.hardness.temperature_scale_c}}}};
    }
    return j;
}

} // namespace verstak::plasma
