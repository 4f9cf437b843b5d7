// The supervisory loop of the article's conclusion, closed in simulation: the channel
// integrated into the plant's control keeps the heating rate at its minimum while the
// plasma and the surface change.
//
// Plant: the simulator's discharge and the process model (process.h) at a power scale p
// the supervisor sets; the process state follows the power (below low_power the
// discharge degrades into low_state, above high_power for high_onset_s it arcs,
// high_state), and disturbances change the heating and the arcing threshold mid-run.
// Controller (HeatingRateController): every thermocouple reading, the heating rate is the
// least-squares slope of the readings over rate_window_s; a PI law with optional
// feed-forward from the nominal plant sets p within [floor, ceiling]. The state detector
// watches the current: a detected alarm state cuts p and the ceiling by `backoff`, the
// detected low state raises the floor above the present power (bumpless: the integrator
// is reset to the new output).
//
// In steady heating at a constant rate V the loop's error has a closed form: the power
// must rise at V/G (G the heat gain at p = 1), which the integrator supplies with
// ki · e (feed-forward supplies V/Ĝ), so e = c · V*/(1 + c), c = (1/G − 1/Ĝ)/ki (Ĝ = ∞
// without feed-forward). The tests check it.
#pragma once

#include "common/progress.h"
#include "plasma/pipeline.h"
#include "plasma/trials.h"

#include <deque>
#include <string>
#include <vector>

namespace verstak::plasma {

class HeatingRateController
{
public:
    HeatingRateController(const Supervisor& settings, double ambient_c, double thermalTau_s, double target_c_s);
    /// A thermocouple reading at time t; returns the power to apply from now on.
    double onReading(double t_s, double temperature_c);
    /// The detector's state of a record: an alarm state backs off, the low state lifts the
    /// floor. Returns the power to apply from now on.
    double onDetectedState(bool alarmState, bool lowState);

    double power() const { return power_; }
    double ceiling() const { return ceiling_; }
    double floor() const { return floor_; }
    double rate() const { return rate_; }   ///< estimated heating rate (NaN before the window fills)
    double target() const { return target_; }

private:
    double feedForward() const;
    void holdAt(double power);

    Supervisor s_;
    double ambient_, tau_, target_;
    std::deque<std::pair<double, double>> window_;
    double rate_;
    double integral_ = 0.0;
    double lastT_ = 0.0, lastTemperature_ = 0.0;
    bool started_ = false;
    double power_, floor_, ceiling_;
};

struct LoopSample
{
    double t_s = 0, temperature_c = 0, rate_c_s = 0, power = 0, floor = 0, ceiling = 0;
    int state = -1;          ///< the process's state (the truth)
};

struct LoopRun
{
    double target_c_s = 0;
    std::vector<LoopSample> samples;        ///< one per thermocouple reading
    std::vector<double> recordTime_s;       ///< per analysed record: its start, the detected and the true state
    std::vector<int> detected, truth;
    std::vector<StateEvent> events;
    TrialResult channels;                   ///< temperature, diameters, Δρ_Σ of the run (modelled)
    double steadyError_c_s = 0;             ///< mean target − estimated rate over the last third
    double rateSpread_c_s = 0;              ///< its standard deviation there
    double lowSeconds = 0, highSeconds = 0; ///< time the process spent in the low / high state
    int alarms = 0;                         ///< detected entries into an alarm state
    double detectionAgreement = 0;          ///< share of records whose detected state is the true one
    double meanPower = 0;
    double dose_s = 0;
};

struct SupervisorResult
{
    std::vector<std::string> stateNames;
    int baseState = -1, lowState = -1, highState = -1;
    std::vector<LoopRun> runs;              ///< one per target heating rate
};

/// The closed loop for one target heating rate (references learnt once for all targets).
/// Progress is reported in [progressFrom, progressTo].
LoopRun runClosedLoop(const Study& study, double target_c_s, const std::vector<StateReference>& references, Progress& progress,
                      double progressFrom = 0.0, double progressTo = 1.0);
/// The study's sweep of target heating rates. Throws InputError, Cancelled.
SupervisorResult runSupervisor(const Study& study, Progress& progress);
/// The study the loop runs on: the simulator at the supervisor's rate and duration,
/// starting in the base state.
Study loopStudy(const Study& study);
/// Power ranges the detector learns each state over in the loop (learnReferences).
std::vector<std::pair<double, double>> loopPowerRanges(const Study& study);

} // namespace verstak::plasma
