// The batch commands of the Plasma domain:
//   plasma run STUDY.json [--record FILE.h5]   a simulated or replayed run as fast as possible
//   plasma analyze RECORDING.h5               reopen a recording and analyse it offline
// Both go through the Pipeline the live tab uses.
#pragma once

#include "common/domain.h"
#include "plasma/pipeline.h"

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
};

/// Run the study (simulator or replay) through the pipeline; `recordingPath` non-empty
/// writes the recording there. Throws InputError, Cancelled.
RunResult runStudy(const Study& study, const std::string& studyPath, const std::string& recordingPath, Progress& progress);
/// Analyse a recording offline with the study stored in it (its states are relearnt).
RunResult analyzeRecording(const std::string& path, Progress& progress);
RunOutput makeRunOutput(const RunResult& result, const std::string& title);

Domain domain();

} // namespace verstak::plasma
