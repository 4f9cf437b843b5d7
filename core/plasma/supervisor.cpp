#include "plasma/supervisor.h"

#include "common/error.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace verstak::plasma {
namespace {

int stateIndex(const Study& study, const std::string& name)
{
    for (std::size_t i = 0; i < study.states.size(); ++i)
        if (study.states[i].name == name)
            return int(i);
    return -1;
}

/// Least-squares slope of (t, T) pairs.
double slope(const std::deque<std::pair<double, double>>& points)
{
    double mt = 0, mT = 0;
    for (const auto& [t, T] : points) {
        mt += t;
        mT += T;
    }
    mt /= double(points.size());
    mT /= double(points.size());
    double num = 0, den = 0;
    for (const auto& [t, T] : points) {
        num += (t - mt) * (T - mT);
        den += (t - mt) * (t - mt);
    }
    return den > 0 ? num / den : std::nan("");
}

} // namespace

HeatingRateController::HeatingRateController(const Supervisor& settings, double ambient_c, double thermalTau_s, double target_c_s)
    : s_(settings), ambient_(ambient_c), tau_(thermalTau_s), target_(target_c_s), rate_(std::nan("")),
      power_(std::clamp(settings.power_start, settings.power_min, settings.power_max)), floor_(settings.power_min),
      ceiling_(settings.power_max)
{
    // With a plant model, start at its power for the target from ambient: no step in the
    // discharge when the first rate estimate arrives (a step inside a record blurs its
    // spectrum, and the detector may take it for another state).
    if (s_.model_gain_c > 0) {
        lastTemperature_ = ambient_;
        power_ = std::clamp(feedForward(), floor_, ceiling_);
    }
}

double HeatingRateController::feedForward() const
{
    return s_.model_gain_c > 0 ? (lastTemperature_ - ambient_ + tau_ * target_) / s_.model_gain_c : 0.0;
}

void HeatingRateController::holdAt(double power)
{
    power_ = power;
    if (started_)
        integral_ = power_ - feedForward() - s_.kp * (target_ - rate_);
}

double HeatingRateController::onReading(double t, double temperature)
{
    window_.emplace_back(t, temperature);
    while (window_.size() > 3 && t - window_.front().first > s_.rate_window_s + 1e-9)
        window_.pop_front();
    const double dt = started_ ? t - lastT_ : 0.0;
    lastT_ = t;
    lastTemperature_ = temperature;
    if (window_.size() < 3)
        return power_; // not enough readings for a rate yet: hold the starting power
    rate_ = slope(window_);
    const double error = target_ - rate_;
    const double ff = feedForward();
    if (!started_) {
        // With a plant model its power is the better start; without, bumpless from power_start.
        started_ = true;
        integral_ = s_.model_gain_c > 0 ? 0.0 : power_ - ff - s_.kp * error;
    } else {
        const double candidate = integral_ + s_.ki * error * dt;
        const double u = ff + s_.kp * error + candidate;
        // Anti-windup: no integration further into a limit.
        if (!((u > ceiling_ && error > 0) || (u < floor_ && error < 0)))
            integral_ = candidate;
    }
    power_ = std::clamp(ff + s_.kp * error + integral_, floor_, ceiling_);
    return power_;
}

double HeatingRateController::onDetectedState(bool alarmState, bool lowState)
{
    if (alarmState) {
        const double cut = power_ * s_.backoff;
        ceiling_ = std::max(floor_, std::min(ceiling_, cut));
        holdAt(std::min(cut, ceiling_));
    } else if (lowState) {
        floor_ = std::min(ceiling_, std::max(floor_, power_ / s_.backoff));
        holdAt(std::max(power_, floor_));
    }
    return power_;
}

Study loopStudy(const Study& study)
{
    Study loop = study;
    const Supervisor& s = study.supervisor;
    loop.acquisition.source = "simulator";
    loop.acquisition.sample_rate_hz = s.sample_rate_hz;
    loop.acquisition.duration_s = s.duration_s;
    loop.schedule = {{s.base_state, s.duration_s}};
    loop.record = false;
    loop.trials.clear();
    loop.detection.reference_s = std::max(study.detection.reference_s, 8.0);
    return loop;
}

std::vector<std::pair<double, double>> loopPowerRanges(const Study& study)
{
    const Supervisor& s = study.supervisor;
    std::vector<std::pair<double, double>> ranges;
    auto clampRange = [&](double lo, double hi) {
        lo = std::clamp(lo, s.power_min, s.power_max);
        hi = std::clamp(hi, s.power_min, s.power_max);
        return std::make_pair(std::min(lo, hi), std::max(lo, hi));
    };
    for (const StateSignature& st : study.states) {
        if (st.name == s.low_state)
            ranges.push_back(clampRange(s.power_min, s.low_power));
        else if (st.name == s.high_state)
            ranges.push_back(clampRange(s.high_power, s.power_max));
        else if (st.name == s.base_state)
            ranges.push_back(clampRange(s.low_state.empty() ? s.power_min : s.low_power, s.high_state.empty() ? s.power_max : s.high_power));
        else // not met in the loop (ignition, extinction): as the operator's run has them
            ranges.push_back({study.process.power_scale, study.process.power_scale});
    }
    return ranges;
}

LoopRun runClosedLoop(const Study& study, double target, const std::vector<StateReference>& references, Progress& progress,
                      double from, double to)
{
    const Supervisor& s = study.supervisor;
    const Study loop = loopStudy(study);
    const int base = stateIndex(study, s.base_state), low = stateIndex(study, s.low_state), high = stateIndex(study, s.high_state);
    Pipeline pipeline(loop, std::make_unique<SimulatorSource>(loop, -1, unsigned(std::lround(target * 1000))), references);
    SimulatorSource& sim = *pipeline.simulator();
    ProcessModel& plant = *pipeline.process();
    HeatingRateController controller(s, study.process.ambient_c, study.process.thermal_tau_s, target);
    pipeline.setPower(controller.power());

    LoopRun run;
    run.target_c_s = target;
    const double fs = loop.acquisition.sample_rate_hz;
    const std::size_t block = std::size_t(std::max(64.0, std::round(fs * 0.01)));
    int state = base;
    double above = 0.0, powerSum = 0.0, lastReport = 0.0;
    std::size_t readings = 0, records = 0, agree = 0;
    std::size_t nextDisturbance = 0;
    std::vector<Supervisor::Disturbance> disturbances = s.disturbances;
    std::sort(disturbances.begin(), disturbances.end(), [](const auto& a, const auto& b) { return a.at_s < b.at_s; });
    double heatFactor = 1.0, highFactor = 1.0;
    while (!pipeline.finished()) {
        const double t0 = pipeline.time();
        const std::size_t n = pipeline.step(block);
        if (n == 0)
            break;
        const double t = pipeline.time(), dt = t - t0;
        // The plant: disturbances, then the process state the power leads to.
        for (; nextDisturbance < disturbances.size() && disturbances[nextDisturbance].at_s <= t; ++nextDisturbance) {
            heatFactor *= disturbances[nextDisturbance].heat_factor;
            highFactor *= disturbances[nextDisturbance].high_power_factor;
            plant.setHeatFactor(heatFactor);
        }
        const double p = pipeline.power();
        above = p > s.high_power * highFactor ? above + dt : 0.0;
        int wanted = base;
        if (low >= 0 && p < s.low_power)
            wanted = low;
        if (high >= 0 && above >= s.high_onset_s)
            wanted = high;
        if (wanted != state) {
            sim.enterState(wanted);
            state = wanted;
        }
        run.lowSeconds += state == low ? dt : 0.0;
        run.highSeconds += state == high ? dt : 0.0;
        powerSum += p * dt;
        // The supervisor: every new thermocouple reading, then every newly analysed record.
        const TemperatureSeries& temperature = plant.temperature();
        for (; readings < temperature.t_s.size(); ++readings) {
            pipeline.setPower(controller.onReading(temperature.t_s[readings], temperature.temperature_c[readings]));
            run.samples.push_back({temperature.t_s[readings], temperature.temperature_c[readings], controller.rate(), controller.power(),
                                   controller.floor(), controller.ceiling(), state});
        }
        const auto& outcomes = pipeline.outcomes();
        for (; records < outcomes.size(); ++records) {
            const RecordOutcome& o = outcomes[records];
            const int detected = o.decision.state;
            const int truth = stateIndex(study, o.scripted);
            run.recordTime_s.push_back(o.features.start_s);
            run.detected.push_back(detected);
            run.truth.push_back(truth);
            agree += detected == truth;
            const bool alarm = detected >= 0 && references[std::size_t(detected)].alarm;
            pipeline.setPower(controller.onDetectedState(alarm, detected >= 0 && detected == low));
        }
        if (t - lastReport >= 1.0) {
            lastReport = t;
            progress.report(from + (to - from) * t / s.duration_s, "closed loop at " + std::to_string(target).substr(0, 4) + " °C/s");
        }
    }
    pipeline.finish();
    run.events = pipeline.events();
    for (const StateEvent& e : run.events)
        run.alarms += e.alarm;
    run.detectionAgreement = records ? double(agree) / double(records) : 0.0;
    run.meanPower = powerSum / std::max(pipeline.time(), 1e-9);
    run.dose_s = plant.dose();
    // Steady state: the last third of the run.
    double sum = 0, sum2 = 0;
    int count = 0;
    for (const LoopSample& x : run.samples)
        if (x.t_s >= s.duration_s * 2.0 / 3.0 && std::isfinite(x.rate_c_s)) {
            sum += target - x.rate_c_s;
            sum2 += (target - x.rate_c_s) * (target - x.rate_c_s);
            ++count;
        }
    run.steadyError_c_s = count ? sum / count : std::nan("");
    run.rateSpread_c_s = count > 1 ? std::sqrt(std::max(0.0, sum2 / count - run.steadyError_c_s * run.steadyError_c_s)) : 0.0;
    char name[64];
    std::snprintf(name, sizeof name, "target %.3g °C/s", target);
    run.channels = analyseSimulated(name, "closed loop", plant, study.process.hardness);
    return run;
}

SupervisorResult runSupervisor(const Study& study, Progress& progress)
{
    SupervisorResult result;
    for (const StateSignature& st : study.states)
        result.stateNames.push_back(st.name);
    result.baseState = stateIndex(study, study.supervisor.base_state);
    result.lowState = stateIndex(study, study.supervisor.low_state);
    result.highState = stateIndex(study, study.supervisor.high_state);
    progress.report(0.0, "learning the states' signatures over the loop's power range");
    const std::vector<StateReference> refs = learnReferences(loopStudy(study), loopPowerRanges(study));
    const std::vector<double>& targets = study.supervisor.target_rates_c_s;
    for (std::size_t i = 0; i < targets.size(); ++i)
        result.runs.push_back(runClosedLoop(study, targets[i], refs, progress, double(i) / double(targets.size()),
                                            double(i + 1) / double(targets.size())));
    return result;
}

} // namespace verstak::plasma
