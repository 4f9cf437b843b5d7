// The simulated plant and the supervisory loop against closed forms: the holder's and the
// thermocouple's open-loop response to a power step (first- and second-order lags), the
// loop's steady-state error while heating at a constant rate (with and without the
// feed-forward, e = c·V*/(1 + c), c = (1/G − 1/Ĝ)/ki), the detector-driven back-off on
// micro-arcing, and the Hardness model's monotony.
#include "plasma/process.h"
#include "plasma/supervisor.h"
#include "plasma/study.h"

#include "common/progress.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace verstak;
using namespace verstak::plasma;

namespace {

Study example()
{
    return parseStudy(loadJsonFile(VERSTAK_SOURCE_DIR "/resources/studies/plasma/hardening_run.json"), "hardening_run.json");
}

int stateOf(const Study& s, const std::string& name)
{
    for (std::size_t i = 0; i < s.states.size(); ++i)
        if (s.states[i].name == name)
            return int(i);
    return -1;
}

/// The example's loop made exact: no thermocouple noise or quantisation, one state only.
Study quietLoop(double duration_s)
{
    Study s = example();
    s.process.temperature_noise_c = 0;
    s.process.temperature_resolution_c = 0;
    s.supervisor.low_state.clear();
    s.supervisor.high_state.clear();
    s.supervisor.disturbances.clear();
    s.supervisor.duration_s = duration_s;
    s.supervisor.sample_rate_hz = 25000;
    return s;
}

} // namespace

TEST(PlasmaProcess, OpenLoopHeatingIsTheFirstOrderStepResponse)
{
    Study s = example();
    s.process.temperature_noise_c = 0;
    s.process.temperature_resolution_c = 0;
    const int glow = stateOf(s, "stable glow");
    std::vector<double> w(s.states.size(), 0.0);
    w[std::size_t(glow)] = 1.0;
    const double G = s.states[std::size_t(glow)].heat_gain_c, tau = s.process.thermal_tau_s, Ta = s.process.ambient_c, p = 0.7;
    for (double lag : {0.0, 2.0, s.process.thermal_tau_s}) {
        s.process.sensor_lag_s = lag;
        ProcessModel model(s, 1);
        // Uneven steps, as the pipeline's blocks come: the exact integration does not care.
        for (double t = 0; t < 120.0;) {
            t = std::min(120.0, t + 0.0137 + 0.01 * std::sin(t));
            model.advanceTo(t, w, p);
        }
        const TemperatureSeries& T = model.temperature();
        ASSERT_EQ(T.t_s.size(), 121u);
        for (std::size_t k = 0; k < T.t_s.size(); ++k) {
            const double t = T.t_s[k], rise = G * p;
            double expected;
            if (lag == 0)
                expected = Ta + rise * (1 - std::exp(-t / tau));
            else if (lag == tau)
                expected = Ta + rise * (1 - (1 + t / tau) * std::exp(-t / tau));
            else
                expected = Ta + rise * (1 - (tau * std::exp(-t / tau) - lag * std::exp(-t / lag)) / (tau - lag));
            EXPECT_NEAR(T.temperature_c[k], expected, 1e-9 * rise) << "lag " << lag << " t " << t;
        }
        // The dose of a fully hardening state at power p is p·t.
        EXPECT_NEAR(model.dose(), p * 120.0, 1e-9);
        // 25 frames per second, the cloud's mode √p · cloud_mm.
        EXPECT_EQ(model.diameters().t_s.size(), 3001u);
    }
}

TEST(PlasmaSupervisor, SteadyStateErrorOfTheLoopMatchesTheClosedForm)
{
    // Heating at a constant rate V the power must rise at V/G; the integrator supplies
    // ki·e of it and the feed-forward V/Ĝ, so e = c·V*/(1 + c) with c = (1/G − 1/Ĝ)/ki.
    Progress progress;
    for (double modelGain : {0.0, 240.0, 380.0}) {
        Study s = quietLoop(240.0);
        s.supervisor.model_gain_c = modelGain;
        const double target = 1.5;
        const double G = s.states[std::size_t(stateOf(s, s.supervisor.base_state))].heat_gain_c;
        const double c = (1.0 / G - (modelGain > 0 ? 1.0 / modelGain : 0.0)) / s.supervisor.ki;
        const double expected = c * target / (1.0 + c);
        const LoopRun run = runClosedLoop(s, target, learnReferences(loopStudy(s), loopPowerRanges(s)), progress);
        // The estimate settles: its spread over the last third is small against the error.
        EXPECT_LT(run.rateSpread_c_s, 0.01) << "Ĝ " << modelGain;
        EXPECT_NEAR(run.steadyError_c_s, expected, 0.02 * std::abs(expected) + 0.003) << "Ĝ " << modelGain;
        // The power stayed inside its limits, so the closed form applies.
        for (const LoopSample& x : run.samples) {
            EXPECT_GT(x.power, s.supervisor.power_min);
            EXPECT_LT(x.power, s.supervisor.power_max);
        }
        EXPECT_DOUBLE_EQ(run.highSeconds, 0.0);
        EXPECT_DOUBLE_EQ(run.lowSeconds, 0.0);
        // The discharge stays in its base state at every power the loop sets, and the
        // detector says so for every record (no false alarm cuts the power).
        EXPECT_DOUBLE_EQ(run.detectionAgreement, 1.0) << "Ĝ " << modelGain;
        EXPECT_EQ(run.alarms, 0);
    }
}

TEST(PlasmaSupervisor, DetectedMicroArcingCutsThePowerAndItsCeiling)
{
    Study s = example();
    s.supervisor.duration_s = 60.0;
    s.supervisor.disturbances.clear();
    s.supervisor.high_power = 1.0; // the target needs more: the discharge arcs
    Progress progress;
    const std::vector<StateReference> refs = learnReferences(loopStudy(s), loopPowerRanges(s));
    const LoopRun run = runClosedLoop(s, 4.0, refs, progress);
    const int arc = stateOf(s, "micro-arcing");
    ASSERT_GE(run.alarms, 1);
    // Every record of true arcing is detected as arcing, at most one record late.
    int arcing = 0, detected = 0;
    for (std::size_t i = 0; i < run.truth.size(); ++i)
        if (run.truth[i] == arc) {
            ++arcing;
            const bool seen = run.detected[i] == arc || (i + 1 < run.detected.size() && run.detected[i + 1] == arc);
            detected += seen;
        }
    EXPECT_GE(arcing, 1);
    EXPECT_EQ(detected, arcing);
    // The supervisor backed off under the threshold: arcing lasts seconds, not the run.
    EXPECT_LT(run.highSeconds, 6.0);
    EXPECT_LT(run.samples.back().ceiling, s.supervisor.high_power);
    EXPECT_LT(run.samples.back().power, s.supervisor.high_power);
}

TEST(PlasmaSupervisor, ControllerLimitsFollowTheDetector)
{
    Study s = example();
    HeatingRateController c(s.supervisor, 20.0, 60.0, 2.0);
    const double p0 = c.power();
    EXPECT_DOUBLE_EQ(c.onDetectedState(true, false), p0 * s.supervisor.backoff);
    EXPECT_DOUBLE_EQ(c.ceiling(), p0 * s.supervisor.backoff);
    const double p1 = c.power();
    EXPECT_DOUBLE_EQ(c.onDetectedState(false, true), std::min(c.ceiling(), p1 / s.supervisor.backoff));
    EXPECT_GE(c.floor(), s.supervisor.power_min);
    EXPECT_LE(c.floor(), c.ceiling());
}

TEST(PlasmaProcess, HardnessModelFallsWithHeatingRateAndTemperature)
{
    const Hardness h;
    EXPECT_GT(densityIncrement(h, 100, 1.0, 200, 20), densityIncrement(h, 100, 2.0, 200, 20));
    EXPECT_GT(densityIncrement(h, 100, 1.0, 200, 20), densityIncrement(h, 100, 1.0, 300, 20));
    EXPECT_GT(densityIncrement(h, 100, 1.0, 200, 20), densityIncrement(h, 10, 1.0, 200, 20));
    // The closed form at one point.
    EXPECT_NEAR(densityIncrement(h, h.dose_s, h.rate_scale_c_s, 20 + h.temperature_scale_c, 20), h.k * (1 - std::exp(-1.0)) / 3.0, 1e-15);
}
