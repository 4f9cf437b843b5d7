// The acquisition interface of the Plasma channel and its sources.
//
// A source delivers ADC counts of one channel (the voltage over the shunt) with the
// scaling to current in SignalInfo. Three kinds implement it: the process simulator
// (SimulatorSource, produces on demand at any rate), the replay of a recording
// (ReplaySource, recording.h) and PushSource, a thread-safe queue that a device driver
// fills from its own thread (the sound-card capture of the Plasma tab does; a DAQ driver
// would do the same: convert the device's frames to counts, push(), and say the rate and
// the scale in SignalInfo).
#pragma once

#include "plasma/study.h"

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

namespace verstak::plasma {

struct SignalInfo
{
    double sample_rate_hz = 1e6;
    int adc_bits = 16;
    double volts_per_count = 10.0 / 32768.0;
    double shunt_ohm = 10000.0;
    std::string source;       ///< "simulator", "replay: file.h5", "capture: device name"
    /// Current in mA per count.
    double maPerCount() const { return volts_per_count / shunt_ohm * 1000.0; }
};

class AcquisitionSource
{
public:
    virtual ~AcquisitionSource() = default;
    virtual const SignalInfo& info() const = 0;
    /// Up to `max` samples into `out`; returns how many. 0 and finished(): no more data;
    /// 0 and not finished(): nothing available yet (a device).
    virtual std::size_t read(std::int32_t* out, std::size_t max) = 0;
    virtual bool finished() const = 0;
    /// Samples delivered so far.
    virtual std::uint64_t position() const = 0;
    /// The scripted state at sample `index` (simulator: the truth tests compare with), or "".
    virtual std::string scriptedState(std::uint64_t /*index*/) const { return {}; }
};

/// The simulated discharge current: the scheduled states' signatures (DC, harmonics,
/// white and 1/f noise, Poisson bursts of damped ringing), blended over the transition
/// time, plus mains pickup; quantised by the ADC. Deterministic for a seed whatever the
/// read sizes (generated in fixed 1024-sample blocks on an absolute time grid).
class SimulatorSource : public AcquisitionSource
{
public:
    /// `onlyState` ≥ 0: that state for the whole run (reference records for detection).
    explicit SimulatorSource(const Study& study, int onlyState = -1, unsigned seedOffset = 0);
    ~SimulatorSource() override;
    const SignalInfo& info() const override { return info_; }
    std::size_t read(std::int32_t* out, std::size_t max) override;
    bool finished() const override { return position_ >= total_; }
    std::uint64_t position() const override { return position_; }
    std::string scriptedState(std::uint64_t index) const override;
    std::uint64_t totalSamples() const { return total_; }
    /// Times (s) at which the schedule enters a new state, and the state entered.
    std::vector<std::pair<double, std::string>> scriptedChanges() const;
    /// Power scale of the discharge (the supervisory loop's actuator): multiplies the
    /// states' DC, harmonic and noise amplitudes from the next block on.
    void setPowerScale(double scale) { powerScale_ = scale; }
    double powerScale() const { return powerScale_; }
    /// Blend weights of the states at time t (one per state of the study).
    void stateWeights(double t, std::vector<double>& weights) const;
    /// The closed loop decides the state: enter `state` (an index of the study's states)
    /// from the next generated block on, blended over the transition time.
    void enterState(int state);
    /// The state the schedule (or enterState) has at time t.
    int stateAt(double t) const;

private:
    struct Component;
    struct Burst;
    void generateBlock();

    Study study_;
    SignalInfo info_;
    int onlyState_;
    std::uint64_t total_ = 0;
    std::uint64_t position_ = 0;
    std::vector<double> stepStart_; ///< schedule step start times
    std::vector<int> stepState_;
    std::vector<Component> components_;
    std::vector<Burst> bursts_;
    std::vector<double> pinkRows_;
    double pinkSum_ = 0.0;
    std::uint64_t pinkCounter_ = 0;
    std::uint64_t rng_;
    std::mt19937_64 eventRng_;
    std::vector<std::int32_t> block_;
    std::size_t blockUsed_ = 0;
    std::uint64_t blockIndex_ = 0;
    std::vector<double> weights_;
    double powerScale_ = 1.0;
    double maxCount_;
};

/// A queue of counts filled by a device driver's thread and read by the pipeline. Bounded:
/// what does not fit is dropped and counted (an overrun, as a DAQ card reports it).
class PushSource : public AcquisitionSource
{
public:
    PushSource(SignalInfo info, std::size_t capacity);
    const SignalInfo& info() const override { return info_; }
    std::size_t read(std::int32_t* out, std::size_t max) override;
    bool finished() const override;
    std::uint64_t position() const override { return position_; }
    /// Driver thread: append samples; false if some were dropped.
    bool push(const std::int32_t* samples, std::size_t n);
    /// Driver thread: no more data will come (device closed); `error` says why, if it failed.
    void finish(const std::string& error = {});
    std::uint64_t dropped() const;
    std::string error() const;

private:
    SignalInfo info_;
    std::size_t capacity_;
    mutable std::mutex mutex_;
    std::deque<std::int32_t> queue_;
    std::uint64_t position_ = 0;
    std::uint64_t dropped_ = 0;
    bool finished_ = false;
    std::string error_;
};

} // namespace verstak::plasma
