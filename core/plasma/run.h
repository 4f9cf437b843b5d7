// The batch commands of the Plasma domain:
//   plasma run STUDY.json [--record FILE.h5] [--frames DIR]
//        a simulated or replayed run as fast as possible, its temperature and optical
//        channels (simulator), the study's trials and their comparison, the supervisory loop
//   plasma analyze RECORDING.h5      reopen a recording and analyse it offline
//   plasma channels STUDY.json       only the trials (imported series, frames) and their comparison
//   plasma supervise STUDY.json      only the supervisory loop's sweep of target heating rates
// The acquisition goes through the Pipeline the live tab uses.
#pragma once

#include "common/domain.h"
#include "plasma/pipeline.h"
#include "plasma/supervisor.h"
#include "plasma/trials.h"

#include <optional>

namespace verstak::plasma {

struct RunResult
{
    Study study;
    SignalInfo signal;
    double analysisRate = 0.0;
    int decimation = 1;
    std::size_t segment = 0;
    double resolution_hz = 0.0;
    std::vector<std::string> stateNames;
    std::vector<StateReference> references;
    std::vector<RecordOutcome> records;
    std::vector<StateEvent> events;
    std::vector<std::pair<double, std::string>> scriptedChanges; ///< simulator runs
    std::uint64_t samples = 0;
    std::uint64_t checksum = 0;
    std::uint64_t dropped = 0;
    double wall_s = 0.0;
    std::string recordingPath;
    std::uint64_t samplesRecorded = 0;
    /// Spectrum (amplitude, mA) of the last record of each detected state, by state index.
    std::vector<std::pair<std::vector<double>, std::vector<double>>> stateSpectra;
    bool acquired = false;                  ///< the acquisition ran (source not "none")
    std::optional<TrialResult> runChannels; ///< the simulated run's temperature and cloud
    std::string framesFolder;               ///< where --frames wrote the run's cloud frames
    std::size_t framesWritten = 0;
    std::vector<TrialResult> trials;        ///< the study's trials
    std::optional<Comparison> comparison;
    std::optional<SupervisorResult> supervisor;
};

struct RunOptions
{
    bool acquisition = true, trials = true, supervisor = true;
    std::string recordingPath;              ///< non-empty: record the acquisition there
    std::string framesFolder;               ///< non-empty: the simulated cloud's frames as PNG there
    bool allowLarge = false;                ///< lift the work limits (--allow-large)
};

/// Run what the study has (acquisition by simulator or replay through the pipeline, the
/// trials, the supervisory loop), as `options` selects. Throws InputError, Cancelled.
RunResult runStudy(const Study& study, const std::string& studyPath, const RunOptions& options, Progress& progress);
/// Analyse a recording offline with the study stored in it (its states are relearnt).
RunResult analyzeRecording(const std::string& path, Progress& progress);
RunOutput makeRunOutput(const RunResult& result, const std::string& title);
/// The figures and tables of the temperature and optical channels, the trials' comparison
/// and the supervisory loop (figures.cpp).
void addChannelOutput(RunOutput& out, const RunResult& result);
void addSupervisorOutput(RunOutput& out, const SupervisorResult& supervisor, const Study& study);

Domain domain();

} // namespace verstak::plasma
