#include "ins/study.h"

#include "common/error.h"
#include "common/output.h"
#include "ins/earth.h"

#include <cmath>
#include <set>

namespace verstak::ins {

namespace {

constexpr double kMilliG = 1e-3 * kStandardGravity;
constexpr double kDegPerHour = kDegree / 3600.0;
constexpr double kArcMinute = kDegree / 60.0;
constexpr double kMaxWork = 2e8; // filter steps; about a minute of work on one core

/// A number in [lo, hi]; the error names the field and the range.
double numberIn(const JsonField& f, double lo, double hi)
{
    const double v = f.number();
    if (v < lo || v > hi)
        f.fail("expected " + formatNumber(lo, 6) + "…" + formatNumber(hi, 6) + ", found " + formatNumber(v, 6));
    return v;
}

double optionalIn(const JsonField& parent, const std::string& key, double fallback, double lo, double hi)
{
    auto f = parent.optional(key);
    return f ? numberIn(*f, lo, hi) : fallback;
}

int integerIn(const JsonField& f, int lo, int hi)
{
    const int v = f.integer();
    if (v < lo || v > hi)
        f.fail("expected " + std::to_string(lo) + "…" + std::to_string(hi) + ", found " + std::to_string(v));
    return v;
}

SensorGrade parseSensors(const JsonField& f)
{
    rejectUnknownFields(f, {"accel_bias_mg", "accel_vrw_mps_rthr", "gyro_bias_dph", "gyro_arw_dprh",
                            "gyro_markov_sigma_dph", "gyro_markov_tau_s"});
    SensorGrade g;
    g.accelBias = optionalIn(f, "accel_bias_mg", 0.0, -100.0, 100.0) * kMilliG;
    g.accelNoise = optionalIn(f, "accel_vrw_mps_rthr", 0.0, 0.0, 100.0) / 60.0;
    g.gyroBias = optionalIn(f, "gyro_bias_dph", 0.0, -36000.0, 36000.0) * kDegPerHour;
    g.gyroNoise = optionalIn(f, "gyro_arw_dprh", 0.0, 0.0, 100.0) * kDegree / 60.0;
    g.markovSigma = optionalIn(f, "gyro_markov_sigma_dph", 0.0, 0.0, 36000.0) * kDegPerHour;
    g.markovTau = optionalIn(f, "gyro_markov_tau_s", 3600.0, 1.0, 1e7);
    return g;
}

InitialErrors parseInitial(const JsonField& f)
{
    rejectUnknownFields(f, {"velocity_mps", "tilt_arcmin", "azimuth_arcmin"});
    InitialErrors e;
    e.velocity = optionalIn(f, "velocity_mps", 0.0, -1000.0, 1000.0);
    e.tilt = optionalIn(f, "tilt_arcmin", 0.0, -600.0, 600.0) * kArcMinute;
    e.azimuth = optionalIn(f, "azimuth_arcmin", 0.0, -3600.0, 3600.0) * kArcMinute;
    return e;
}

TrajectorySpec parseTrajectory(const JsonField& f)
{
    rejectUnknownFields(f, {"latitude_deg", "speed_mps", "heading_deg", "segments"});
    TrajectorySpec t;
    t.latitude = optionalIn(f, "latitude_deg", 55.75, -85.0, 85.0) * kDegree;
    t.speed = optionalIn(f, "speed_mps", 0.0, 0.0, 3000.0);
    t.heading = optionalIn(f, "heading_deg", 0.0, -360.0, 360.0) * kDegree;
    if (auto segments = f.optional("segments"))
    {
        if (segments->size() > 1000)
            segments->fail("at most 1000 segments, found " + std::to_string(segments->size()));
        for (std::size_t i = 0; i < segments->size(); ++i)
        {
            const JsonField s = (*segments)[i];
            rejectUnknownFields(s, {"duration_s", "accel_mps2", "turn_rate_dps"});
            MotionSegment m;
            m.duration = numberIn(s["duration_s"], 0.0, 1e6);
            m.accel = optionalIn(s, "accel_mps2", 0.0, -100.0, 100.0);
            m.turnRate = optionalIn(s, "turn_rate_dps", 0.0, -90.0, 90.0) * kDegree;
            t.segments.push_back(m);
        }
    }
    return t;
}

GnssSpec parseGnss(const JsonField& f)
{
    rejectUnknownFields(f, {"period_s", "velocity_sigma_mps", "outages"});
    GnssSpec g;
    g.period = optionalIn(f, "period_s", 1.0, 0.0, 3600.0);
    g.velocityNoise = optionalIn(f, "velocity_sigma_mps", 0.1, 1e-4, 100.0);
    if (auto outages = f.optional("outages"))
    {
        if (outages->size() > 1000)
            outages->fail("at most 1000 outages, found " + std::to_string(outages->size()));
        for (std::size_t i = 0; i < outages->size(); ++i)
        {
            const JsonField o = (*outages)[i];
            if (o.size() != 2)
                o.fail("expected [start_s, end_s]");
            const double start = numberIn(o[0], 0.0, 1e7), end = numberIn(o[1], 0.0, 1e7);
            if (end <= start)
                o.fail("the outage ends (" + formatNumber(end) + " s) before it starts (" + formatNumber(start) + " s)");
            g.outages.emplace_back(start, end);
        }
    }
    return g;
}

} // namespace

double studyWork(const Study& study)
{
    return static_cast<double>(stepCount(study.simulation) + 1) * static_cast<double>(study.estimators.size() + 1) *
           study.monteCarloRuns;
}

Study parseStudy(const Json& json, const std::string& source)
{
    const JsonField root = JsonField::root(json, source);
    checkStudyHeader(json, source, "ins");
    rejectUnknownFields(root, {"verstak", "domain", "name", "description", "model", "duration_s", "step_s", "seed",
                               "monte_carlo_runs", "output_rate_hz", "truth", "initial_errors", "trajectory", "gnss",
                               "filter", "estimators", "adaptive", "indicator", "gmdh"});
    Study s;
    s.name = root.stringOr("name", "");
    s.description = root.stringOr("description", "");
    const std::string model = root.stringOr("model", "platform");
    if (model == "channel")
        s.model = ModelKind::Channel;
    else if (model == "platform")
        s.model = ModelKind::Platform;
    else
        root["model"].fail("expected \"channel\" or \"platform\", found \"" + model + "\"");

    SimulationSpec& sim = s.simulation;
    sim.duration = numberIn(root["duration_s"], 1.0, 1e6);
    sim.step = optionalIn(root, "step_s", 0.01, 1e-4, 10.0);
    if (sim.step > sim.duration)
        root["step_s"].fail("the step is longer than the run (" + formatNumber(sim.duration) + " s)");
    if (auto seed = root.optional("seed"))
        sim.seed = static_cast<std::uint64_t>(integerIn(*seed, 0, 2000000000));
    s.monteCarloRuns = root.has("monte_carlo_runs") ? integerIn(root["monte_carlo_runs"], 1, 10000) : 1;
    s.outputRate = optionalIn(root, "output_rate_hz", 10.0, 0.001, 1000.0);

    if (auto truth = root.optional("truth"))
    {
        rejectUnknownFields(*truth, {"model", "sensors"});
        const std::string kind = truth->stringOr("model", "nonlinear");
        if (kind == "linear")
            sim.truthModel = TruthModel::Linear;
        else if (kind != "nonlinear")
            (*truth)["model"].fail("expected \"nonlinear\" or \"linear\", found \"" + kind + "\"");
        if (auto sensors = truth->optional("sensors"))
            sim.truth = parseSensors(*sensors);
    }
    if (auto initial = root.optional("initial_errors"))
    {
        if (initial->json().is_string())
        {
            if (initial->string() != "random")
                initial->fail("expected an object or \"random\" (drawn from the filters' initial covariance)");
            s.drawInitialErrors = true;
        }
        else
            s.initialErrors = parseInitial(*initial);
    }
    if (auto trajectory = root.optional("trajectory"))
        sim.trajectory = parseTrajectory(*trajectory);
    if (auto gnss = root.optional("gnss"))
        sim.gnss = parseGnss(*gnss);

    s.filterGrade = sim.truth;
    s.filterVelocityNoise = sim.gnss.velocityNoise;
    s.filterSigma = {0.1, 1.0 * kArcMinute, 10.0 * kArcMinute};
    if (auto filter = root.optional("filter"))
    {
        rejectUnknownFields(*filter, {"discretisation", "sensors", "initial_sigma", "gnss_velocity_sigma_mps"});
        const std::string how = filter->stringOr("discretisation", "euler");
        if (how == "exact")
            s.discretisation = Discretisation::Exact;
        else if (how != "euler")
            (*filter)["discretisation"].fail("expected \"exact\" or \"euler\", found \"" + how + "\"");
        if (auto sensors = filter->optional("sensors"))
            s.filterGrade = parseSensors(*sensors);
        if (auto sigma = filter->optional("initial_sigma"))
        {
            s.filterSigma = parseInitial(*sigma);
            if (s.filterSigma.velocity <= 0.0 || s.filterSigma.tilt <= 0.0 ||
                (s.model == ModelKind::Platform && s.filterSigma.azimuth <= 0.0))
                sigma->fail("the initial 1σ must be positive");
        }
        s.filterVelocityNoise = optionalIn(*filter, "gnss_velocity_sigma_mps", s.filterVelocityNoise, 1e-4, 100.0);
    }
    // Filter sensor biases are 1σ values.
    s.filterGrade.accelBias = std::abs(s.filterGrade.accelBias);
    s.filterGrade.gyroBias = std::abs(s.filterGrade.gyroBias);

    AdaptiveSpec adaptive;
    if (auto a = root.optional("adaptive"))
    {
        rejectUnknownFields(*a, {"window", "adapt"});
        adaptive.window = a->has("window") ? integerIn((*a)["window"], 0, 100000) : 0;
        const std::string what = a->stringOr("adapt", "Q");
        if (what == "R")
            adaptive.adaptR = true;
        else if (what != "Q")
            (*a)["adapt"].fail("expected \"Q\" (eq. 17) or \"R\", found \"" + what + "\"");
    }
    IndicatorSpec indicator;
    if (auto d = root.optional("indicator"))
    {
        rejectUnknownFields(*d, {"window", "false_alarm"});
        indicator.window = d->has("window") ? integerIn((*d)["window"], 1, 10000) : indicator.window;
        indicator.falseAlarm = optionalIn(*d, "false_alarm", indicator.falseAlarm, 1e-12, 0.5);
    }
    GmdhSpec gmdh;
    if (auto g = root.optional("gmdh"))
    {
        rejectUnknownFields(*g, {"sample_s", "renewal_s", "horizon_s", "layers", "keep", "min_gain"});
        gmdh.sample = optionalIn(*g, "sample_s", gmdh.sample, 1.0, 3600.0);
        gmdh.renewal = optionalIn(*g, "renewal_s", gmdh.renewal, 0.01, 3600.0);
        gmdh.horizon = optionalIn(*g, "horizon_s", gmdh.horizon, 0.0, 3600.0);
        gmdh.options.maxLayers = g->has("layers") ? integerIn((*g)["layers"], 1, 4) : gmdh.options.maxLayers;
        gmdh.options.keep = g->has("keep") ? integerIn((*g)["keep"], 1, 12) : gmdh.options.keep;
        gmdh.minGain = optionalIn(*g, "min_gain", gmdh.minGain, 0.0, 0.99);
    }
    std::vector<std::string> ids = {"kf", "akf", "nkf", "nakf", "gmdh_nkf"};
    if (auto list = root.optional("estimators"))
        ids = list->strings();
    std::set<std::string> seen;
    for (std::size_t i = 0; i < ids.size(); ++i)
    {
        EstimatorSpec e;
        if (!parseEstimatorKind(ids[i], e.kind))
            root["estimators"][i].fail("unknown estimator \"" + ids[i] + "\" (known: kf, akf, nkf, nakf, gmdh_nkf)");
        if (!seen.insert(ids[i]).second)
            root["estimators"][i].fail("\"" + ids[i] + "\" is listed twice");
        e.adaptive = adaptive;
        e.indicator = indicator;
        e.gmdh = gmdh;
        s.estimators.push_back(e);
    }
    for (const auto& [start, end] : sim.gnss.outages)
        if (start >= sim.duration)
            root["gnss"]["outages"].fail("an outage starts at " + formatNumber(start) + " s, after the run ends (" +
                                         formatNumber(sim.duration) + " s)");
    if (studyWork(s) > kMaxWork)
        root["duration_s"].fail("the run needs about " + formatNumber(studyWork(s), 3) +
                                " filter steps (steps × estimators × Monte Carlo runs), more than the limit " +
                                formatNumber(kMaxWork, 3) + "; lengthen step_s or shorten the run");
    return s;
}

} // namespace verstak::ins
