#include "plasma/study.h"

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

/// A finite number in [lo, hi]; the error names the field, the range and what was found.
double numberIn(const JsonField& field, double lo, double hi)
{
    const double v = field.number();
    if (v < lo || v > hi)
        field.fail("expected " + formatNumber(lo) + "…" + formatNumber(hi) + ", found " + formatNumber(v));
    return v;
}

double optionalIn(const JsonField& object, const std::string& key, double fallback, double lo, double hi)
{
    if (auto f = object.optional(key))
        return numberIn(*f, lo, hi);
    return fallback;
}

StateSignature parseState(const JsonField& f)
{
    rejectUnknownFields(f, {"name", "dc_ma", "harmonics", "white_ma", "pink_ma", "burst_rate_hz", "burst_ma",
                            "burst_frequency_hz", "burst_decay_s", "alarm"});
    StateSignature s;
    s.name = f["name"].string();
    if (s.name.empty() || s.name.size() > 40)
        f["name"].fail("expected a name of 1–40 characters");
    s.dc_ma = optionalIn(f, "dc_ma", 0.0, -100.0, 100.0);
    if (auto h = f.optional("harmonics")) {
        if (h->size() > 32)
            h->fail("expected at most 32 harmonics, found " + std::to_string(h->size()));
        for (std::size_t i = 0; i < h->size(); ++i) {
            const JsonField item = (*h)[i];
            rejectUnknownFields(item, {"frequency_hz", "amplitude_ma"});
            s.harmonics.push_back({numberIn(item["frequency_hz"], 0.1, 5e6), numberIn(item["amplitude_ma"], 0.0, 100.0)});
        }
    }
    s.white_ma = optionalIn(f, "white_ma", 0.0, 0.0, 100.0);
    s.pink_ma = optionalIn(f, "pink_ma", 0.0, 0.0, 100.0);
    s.burst_rate_hz = optionalIn(f, "burst_rate_hz", 0.0, 0.0, 10000.0);
    s.burst_ma = optionalIn(f, "burst_ma", 0.0, 0.0, 100.0);
    s.burst_frequency_hz = optionalIn(f, "burst_frequency_hz", 3000.0, 1.0, 5e6);
    s.burst_decay_s = optionalIn(f, "burst_decay_s", 0.002, 1e-6, 1.0);
    s.alarm = f.booleanOr("alarm", false);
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
                               "schedule", "detection", "record"});
    Study study;
    study.name = root.stringOr("name", "");
    study.description = root.stringOr("description", "");
    study.record = root.booleanOr("record", false);

    if (auto a = root.optional("acquisition")) {
        rejectUnknownFields(*a, {"source", "sample_rate_hz", "adc_bits", "full_scale_v", "shunt_ohm", "duration_s", "replay_file",
                                 "seed", "mains_hz", "mains_ma", "transition_s"});
        Acquisition& q = study.acquisition;
        q.source = a->stringOr("source", q.source);
        if (q.source != "simulator" && q.source != "replay")
            (*a)["source"].fail("expected \"simulator\" or \"replay\", found \"" + q.source.substr(0, 40) + "\"");
        q.sample_rate_hz = optionalIn(*a, "sample_rate_hz", q.sample_rate_hz, 100.0, 50e6);
        q.adc_bits = int(optionalIn(*a, "adc_bits", q.adc_bits, 8, 24));
        q.full_scale_v = optionalIn(*a, "full_scale_v", q.full_scale_v, 1e-3, 1000.0);
        q.shunt_ohm = optionalIn(*a, "shunt_ohm", q.shunt_ohm, 1e-3, 1e9);
        q.duration_s = optionalIn(*a, "duration_s", q.duration_s, 0.0, 86400.0);
        q.replay_file = a->stringOr("replay_file", "");
        q.seed = unsigned(optionalIn(*a, "seed", q.seed, 0, 4294967295.0));
        q.mains_hz = optionalIn(*a, "mains_hz", q.mains_hz, 1.0, 1000.0);
        if (auto m = a->optional("mains_ma")) {
            q.mains_ma = m->numbers();
            if (q.mains_ma.size() > 20)
                m->fail("expected at most 20 mains harmonics, found " + std::to_string(q.mains_ma.size()));
            for (std::size_t i = 0; i < q.mains_ma.size(); ++i)
                numberIn((*m)[i], 0.0, 100.0);
        }
        q.transition_s = optionalIn(*a, "transition_s", q.transition_s, 0.0, 60.0);
        if (q.source == "replay" && q.replay_file.empty())
            (*a)["replay_file"].fail("a replay needs the recording's path");
        if (q.source == "simulator" && q.duration_s <= 0)
            (*a)["duration_s"].fail("a simulated run needs a duration above 0 s");
    }
    if (auto r = root.optional("records")) {
        rejectUnknownFields(*r, {"length_s", "period_s"});
        study.records.length_s = optionalIn(*r, "length_s", study.records.length_s, 0.05, 60.0);
        study.records.period_s = optionalIn(*r, "period_s", study.records.period_s, 0.05, 600.0);
        if (study.records.period_s < study.records.length_s)
            (*r)["period_s"].fail("the period (" + formatNumber(study.records.period_s) + " s) is shorter than the record (" +
                                  formatNumber(study.records.length_s) + " s)");
    }
    Analysis& an = study.analysis;
    if (auto a = root.optional("analysis")) {
        rejectUnknownFields(*a, {"low_hz", "high_hz", "segment_s", "overlap", "window", "bands"});
        an.low_hz = optionalIn(*a, "low_hz", an.low_hz, 0.0, 1e6);
        an.high_hz = optionalIn(*a, "high_hz", an.high_hz, 1.0, 1e6);
        if (an.high_hz <= an.low_hz)
            (*a)["high_hz"].fail("must be above low_hz (" + formatNumber(an.low_hz) + " Hz)");
        an.segment_s = optionalIn(*a, "segment_s", an.segment_s, 0.001, 10.0);
        an.overlap = optionalIn(*a, "overlap", an.overlap, 0.0, 0.9);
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
            ScheduleStep st{step["state"].string(), numberIn(step["duration_s"], 0.01, 86400.0)};
            if (!names.count(st.state))
                step["state"].fail("no state named \"" + st.state.substr(0, 40) + "\" in states");
            study.schedule.push_back(st);
        }
    }
    if (study.acquisition.source == "simulator" && (study.states.empty() || study.schedule.empty()))
        root.fail("a simulated run needs states and a schedule");
    if (auto d = root.optional("detection")) {
        rejectUnknownFields(*d, {"reference_s", "confirm_records", "reject_distance"});
        study.detection.reference_s = optionalIn(*d, "reference_s", study.detection.reference_s, 0.5, 600.0);
        study.detection.confirm_records = int(optionalIn(*d, "confirm_records", study.detection.confirm_records, 1, 10));
        study.detection.reject_distance = optionalIn(*d, "reject_distance", study.detection.reject_distance, 0.5, 1e6);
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
                        {"transition_s", a.transition_s}};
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
                          {"burst_decay_s", st.burst_decay_s}, {"alarm", st.alarm}});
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
    return j;
}

} // namespace verstak::plasma
