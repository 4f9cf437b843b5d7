// The live run of the Plasma tab: a LiveWorker that owns the core's Pipeline (source →
// recording → decimation → records → features → state detection) and steps it one
// acquisition block (10 ms) at a time at real time (simulator, replay) or as the device
// delivers (sound card). Every analysed record is archived in the Historian; the GUI takes
// the latest frame and the new records from a LiveBuffer.
#pragma once

#include "LiveBuffer.h"
#include "LiveWorker.h"
#include "plasma/pipeline.h"

#include <QString>
#include <QVector>

#include <limits>
#include <memory>

namespace verstak {
class Historian;
}

/// What the readouts and the signal/spectrum plots show now.
struct PlasmaFrame
{
    double time_s = 0.0;               ///< source time of the run
    std::uint64_t samples = 0;
    std::uint64_t dropped = 0;         ///< recording queue overruns + device overruns
    std::uint64_t recorded = 0;        ///< samples flushed to the HDF5 file
    std::uint64_t checksum = 0;        ///< FNV-1a of every count acquired (the recording's must match)
    double current_ma = 0.0;           ///< mean of the newest raw samples
    std::vector<double> raw_ma;        ///< newest raw samples (signal view)
    double rawRate = 0.0;
    std::vector<double> frequency_hz;  ///< last record's spectrum
    std::vector<double> amplitude_ma;
    int state = -1;
    std::vector<double> bandPower_ma2;
    /// The temperature and optical channels of a simulated plant (study "process"): the
    /// thermocouple's last reading and the cloud's last maximum diameter; NaN without them.
    double temperature_c = std::numeric_limits<double>::quiet_NaN();
    double cloud_mm = std::numeric_limits<double>::quiet_NaN();
    double latency_ms = 0.0, maxLatency_ms = 0.0, analysis_ms = 0.0;
    int records = 0;
    double achievedSpeed = 0.0;
    bool paused = true;
    bool finished = false;
};

/// One analysed record, for the trends, the spectrogram and the state timeline.
struct PlasmaRecordRow
{
    verstak::plasma::RecordOutcome outcome;
    std::vector<float> spectrum_db;    ///< amplitude in dB re 1 mA, on the tab's spectrogram bins
    bool event = false;                ///< the state changed with this record
    int from = -1;
    bool alarm = false;
};

class PlasmaLiveRun : public verstak::LiveWorker
{
    Q_OBJECT
public:
    enum class SourceKind { Simulator, Replay, Capture };
    /// `capture` is the device's queue (SourceKind::Capture); `recordingPath` empty = no file.
    PlasmaLiveRun(verstak::plasma::Study study, SourceKind kind, const QString& replayPath,
                  std::shared_ptr<verstak::plasma::PushSource> capture, const QString& recordingPath,
                  verstak::Historian* historian, double timeOffset_s);
    ~PlasmaLiveRun() override;

    // ---- thread-safe ----
    bool take(PlasmaFrame& frame, std::vector<PlasmaRecordRow>& rows) { return buffer_.take(frame, rows); }
    std::vector<std::string> stateNames() const;
    std::vector<bool> alarmStates() const;
    /// Spectrogram bins (Hz) the rows' spectrum_db are on (fixed after ready()).
    std::vector<double> spectrogramBins() const;
    static QStringList archiveTags(const verstak::plasma::Study& study);

public slots:
    void setArchiveIds(const QVector<int>& ids);

protected:
    void open() override;
    double time() const override;
    bool advance() override;
    void pausedChanged(bool paused) override;
    void close() override;

private:
    void publish(std::vector<PlasmaRecordRow> rows);

    verstak::plasma::Study study_;
    SourceKind kind_;
    QString replayPath_;
    std::shared_ptr<verstak::plasma::PushSource> capture_;
    QString recordingPath_;
    verstak::Historian* historian_;
    double timeOffset_;
    std::unique_ptr<verstak::plasma::Pipeline> pipeline_;
    std::size_t blockSamples_ = 0;
    std::size_t published_ = 0;        ///< outcomes already sent as rows
    std::size_t eventsSeen_ = 0;
    QVector<int> archiveIds_;
    double maxLatency_ = 0.0;
    std::vector<double> bins_;
    mutable QMutex infoMutex_;
    std::vector<std::string> stateNames_; ///< guarded
    std::vector<bool> alarms_;            ///< guarded
    verstak::LiveBuffer<PlasmaFrame, PlasmaRecordRow> buffer_;
};
