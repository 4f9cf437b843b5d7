// The Plasma channel end to end, Qt-free: a source's counts → (recording) → current in
// mA → decimation to the analysis rate → records of length L every period P → spectrum,
// band powers, features → state detection → events (state changes, alarms).
//
// step() moves one block through all of it on the caller's thread (the live tab's worker,
// the CLI, the benchmark); the recording is written by the RecordingWriter's own thread.
// Latency of a record is measured from the moment the block holding its last sample was
// delivered by the source to the end of its analysis, plus how long before the block's end
// that sample was (a device delivers a block when its last sample is in).
#pragma once

#include "plasma/analysis.h"
#include "plasma/process.h"
#include "plasma/recording.h"
#include "plasma/source.h"

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace verstak::plasma {

struct RecordOutcome
{
    RecordFeatures features;
    StateDetector::Decision decision;
    std::string scripted;       ///< the simulator's state at the record's middle ("" otherwise)
    double analysis_ms = 0.0;   ///< decimated record → features and state
    double latency_ms = 0.0;    ///< see the header comment
};

struct StateEvent
{
    double time_s = 0.0;        ///< start of the record that confirmed the change
    int from = -1, to = -1;
    bool alarm = false;         ///< the state entered is an alarm state
};

class Pipeline
{
public:
    /// `references` empty: no state detection. `recordingPath` non-empty: record there.
    Pipeline(const Study& study, std::unique_ptr<AcquisitionSource> source, std::vector<StateReference> references,
             const std::string& recordingPath = {});
    ~Pipeline();

    /// Read up to `maxSamples` from the source and process them; returns how many.
    std::size_t step(std::size_t maxSamples);
    /// Close the recording (writes its last partial chunk).
    void finish();

    double time() const { return double(samples_) / info_.sample_rate_hz; }
    bool finished() const { return source_->finished(); }
    const SignalInfo& info() const { return info_; }
    AcquisitionSource& source() { return *source_; }
    double analysisRate() const { return decimator_.outputRate(); }
    const Decimator& decimator() const { return decimator_; }
    std::size_t recordSamples() const { return recordLength_; }

    const std::vector<RecordOutcome>& outcomes() const { return outcomes_; }
    const std::vector<StateEvent>& events() const { return events_; }
    const std::vector<std::string>& stateNames() const { return stateNames_; }
    /// The last analysed record (mA at the analysis rate) and its spectrum.
    const std::vector<double>& lastRecord() const { return lastRecord_; }
    const WelchSpectrum::Result& lastSpectrum() const { return analyzer_->spectrum(); }
    /// The newest raw samples in mA (at most `rawKeep`, the live signal view).
    const std::vector<double>& recentRaw() const { return recentRaw_; }

    std::uint64_t samples() const { return samples_; }
    /// FNV-1a of every count acquired, in order (compared with the recording's).
    std::uint64_t checksum() const { return checksum_; }
    std::uint64_t droppedSamples() const;
    RecordingWriter* writer() const { return writer_.get(); }

    /// The simulated plant (temperature, cloud) when the source is the simulator and the
    /// study has a process section; nullptr otherwise.
    ProcessModel* process() const { return process_.get(); }
    SimulatorSource* simulator() const { return simulator_; }
    /// The power supply's scale (the simulator's discharge and the plant's heating).
    void setPower(double scale);
    double power() const { return power_; }

private:
    void analyseReadyRecords(std::chrono::steady_clock::time_point delivered, double blockEnd_s);

    Study study_;
    std::unique_ptr<AcquisitionSource> source_;
    SignalInfo info_;
    Decimator decimator_;
    std::unique_ptr<RecordAnalyzer> analyzer_;
    std::unique_ptr<StateDetector> detector_;
    std::unique_ptr<RecordingWriter> writer_;
    SimulatorSource* simulator_ = nullptr;
    std::unique_ptr<ProcessModel> process_;
    std::vector<double> weights_;
    double power_ = 1.0;
    std::vector<std::string> stateNames_;
    std::vector<std::int32_t> block_;
    std::vector<double> decimated_;   ///< from absolute decimated index decimatedBase_
    std::uint64_t decimatedBase_ = 0;
    std::uint64_t nextRecord_ = 0;
    std::size_t recordLength_ = 0;
    std::vector<double> lastRecord_;
    std::vector<double> recentRaw_;
    std::size_t rawKeep_ = 4096;
    std::vector<RecordOutcome> outcomes_;
    std::vector<StateEvent> events_;
    std::uint64_t samples_ = 0;
    std::uint64_t checksum_ = 0xcbf29ce484222325ull;
};

/// FNV-1a over counts, continuing `hash` (the pipeline's and the tests' common checksum).
std::uint64_t fnv1a(const std::int32_t* samples, std::size_t n, std::uint64_t hash = 0xcbf29ce484222325ull);


} // namespace verstak::plasma
