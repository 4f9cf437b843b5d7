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

SensorGrade parseSensors(const JsonField& f)
{
    rejectUnknownFields(f, {"accel_bias_mg", "accel_vrw_mps_rthr", "gyro_bias_dph", "gyro_arw_dprh",
                            "gyro_markov_sigma_dph", "gyro_markov_tau_s"});
    SensorGrade g;
    g.accelBias = f.numberInOr("accel_bias_mg", -100.0, 100.0, 0.0) * kMilliG;
    g.accelNoise = f.numberInOr("accel_vrw_mps_rthr", 0.0, 100.0, 0.0) / 60.0;
    g.gyroBias = f.numberInOr("gyro_bias_dph", -36000.0, 36000.0, 0.0) * kDegPerHour;
    g.gyroNoise = f.numberInOr("gyro_arw_dprh", 0.0, 100.0, 0.0) * kDegree / 60.0;
    g.markovSigma = f.numberInOr("gyro_markov_sigma_dph", 0.0, 36000.0, 0.0) * kDegPerHour;
    g.markovTau = f.numberInOr("gyro_markov_tau_s", 1.0, 1e7, 3600.0);
    return g;
}

InitialErrors parseInitial(const JsonField& f)
{
    rejectUnknownFields(f, {"velocity_mps", "tilt_arcmin", "azimuth_arcmin"});
    InitialErrors e;
    e.velocity = f.numberInOr("velocity_mps", -1000.0, 1000.0, 0.0);
    e.tilt = f.numberInOr("tilt_arcmin", -600.0, 600.0, 0.0) * kArcMinute;
    e.azimuth = f.numberInOr("azimuth_arcmin", -3600.0, 3600.0, 0.0) * kArcMinute;
    return e;
}

TrajectorySpec parseTrajectory(const JsonField& f)
{
    rejectUnknownFields(f, {"latitude_deg", "speed_mps", "heading_deg", "segments"});
    TrajectorySpec t;
    t.latitude = f.numberInOr("latitude_deg", -85.0, 85.0, 55.75) * kDegree;
    t.speed = f.numberInOr("speed_mps", 0.0, 3000.0, 0.0);
    t.heading = f.numberInOr("heading_deg", -360.0, 360.0, 0.0) * kDegree;
    if (auto segments = f.optional("segments"))
    {
        if (segments->size() > 1000)
            segments->fail("at most 1000 segments, found " + std::to_string(segments->size()));
        for (std::size_t i = 0; i < segments->size(); ++i)
        {
            const JsonField s = (*segments)[i];
            rejectUnknownFields(s, {"duration_s", "accel_mps2", "turn_rate_dps"});
            MotionSegment m;
            m.duration = s["duration_s"].numberIn(0.0, 1e6);
            m.accel = s.numberInOr("accel_mps2", -100.0, 100.0, 0.0);
            m.turnRate = s.numberInOr("turn_rate_dps", -90.0, 90.0, 0.0) * kDegree;
            t.segments.push_back(m);
        }
    }
    return t;
}

GnssSpec parseGnss(const JsonField& f)
{
    rejectUnknownFields(f, {"period_s", "velocity_sigma_mps", "outages"});
    GnssSpec g;
    g.period = f.numberInOr("period_s", 0.0, 3600.0, 1.0);
    g.velocityNoise = f.numberInOr("velocity_sigma_mps", 1e-4, 100.0, 0.1);
    if (auto outages = f.optional("outages"))
    {
        if (outages->size() > 1000)
            outages->fail("at most 1000 outages, found " + std::to_string(outages->size()));
        for (std::size_t i = 0; i < outages->size(); ++i)
        {
            const JsonField o = (*outages)[i];
            if (o.size() != 2)
                o.fail("expected [start_s, end_s]");
            const double start = o[0].numberIn(0.0, 1e7), end = o[1].numberIn(0.0, 1e7);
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
    if (root.has("log"))
    {
        Study s;
        s.name = root.stringOr("name", "");
        s.description = root.stringOr("description", "");
        s.log = parseLogStudy(root, source);
        return s;
    }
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
    sim.duration = root["duration_s"].numberIn(1.0, 1e6);
    sim.step = root.numberInOr("step_s", 1e-4, 10.0, 0.01);
    if (sim.step > sim.duration)
        root["step_s"].fail("the step is longer than the run (" + formatNumber(sim.duration) + " s)");
    if (auto seed = root.optional("seed"))
        sim.seed = static_cast<std::uint64_t>(seed->integerIn(0, 2000000000));
    s.monteCarloRuns = root.has("monte_carlo_runs") ? static_cast<int>(root["monte_carlo_runs"].integerIn(1, 10000)) : 1;
    s.outputRate = root.numberInOr("output_rate_hz", 0.001, 1000.0, 10.0);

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
        s.filterVelocityNoise = filter->numberInOr("gnss_velocity_sigma_mps", 1e-4, 100.0, s.filterVelocityNoise);
    }
    // Filter sensor biases are 1σ values.
    s.filterGrade.accelBias = std::abs(s.filterGrade.accelBias);
    s.filterGrade.gyroBias = std::abs(s.filterGrade.gyroBias);

    AdaptiveSpec adaptive;
    if (auto a = root.optional("adaptive"))
    {
        rejectUnknownFields(*a, {"window", "adapt"});
        adaptive.window = a->has("window") ? static_cast<int>((*a)["window"].integerIn(0, 100000)) : 0;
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
        indicator.window = d->has("window") ? static_cast<int>((*d)["window"].integerIn(1, 10000)) : indicator.window;
        indicator.falseAlarm = d->numberInOr("false_alarm", 1e-12, 0.5, indicator.falseAlarm);
    }
    GmdhSpec gmdh;
    if (auto g = root.optional("gmdh"))
    {
        rejectUnknownFields(*g, {"sample_s", "renewal_s", "horizon_s", "layers", "keep", "min_gain"});
        gmdh.sample = g->numberInOr("sample_s", 1.0, 3600.0, gmdh.sample);
        gmdh.renewal = g->numberInOr("renewal_s", 0.01, 3600.0, gmdh.renewal);
        gmdh.horizon = g->numberInOr("horizon_s", 0.0, 3600.0, gmdh.horizon);
        gmdh.options.maxLayers = g->has("layers") ? static_cast<int>((*g)["layers"].integerIn(1, 4)) : gmdh.options.maxLayers;
        gmdh.options.keep = g->has("keep") ? static_cast<int>((*g)["keep"].integerIn(1, 12)) : gmdh.options.keep;
        gmdh.minGain = g->numberInOr("min_gain", 0.0, 0.99, gmdh.minGain);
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
