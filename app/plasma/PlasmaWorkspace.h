// The Plasma tab: the monitoring channel of low-temperature plasma hardening, live and
// offline.
//
// Left: the study (acquisition, records, analysis band and window), the Run button (the
// batch "plasma run": every figure and the PDF report), and the live controls: source
// (simulator, replay of a recording, sound-card capture), Start/Stop, Pause, speed,
// recording to HDF5, the archive. Right: the digital readouts (current, state, band powers,
// latency), the signal, its spectrum, the spectrogram over the run, feature trends and the
// state timeline (zoom and pan while streaming; the record slider scrubs back through the
// run), the alarm list (a state change is an alarm to acknowledge), the journals and the
// batch results.
//
// Threads: a PlasmaLiveRun worker (LiveWorkspace's session) owns the pipeline; the GUI
// takes its frame every 50 ms.
#pragma once

#include "plasma/PlasmaLiveRun.h"
#include "shell/LiveWorkspace.h"

namespace verstak {
class PlotView;
class TrendView;
} // namespace verstak
class QCheckBox;
class QComboBox;
class QCPColorMap;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSlider;
class QTabWidget;
class ResultsView;
class SoundCardCapture;

class PlasmaWorkspace : public LiveWorkspace
{
    Q_OBJECT
public:
    explicit PlasmaWorkspace(QWidget* parent = nullptr);
    ~PlasmaWorkspace() override;

    QString tabTitle() const override { return tr("Plasma"); }
    verstak::Json newStudy() const override;
    verstak::PlotView* currentPlot() const override;
    bool writeReport(const QString& path, QString* error) override;

    enum class Source { Simulator = 0, Replay = 1, Capture = 2 };
    /// Start acquiring from `source` (replay: the file in the replay field).
    void startLive(Source source);
    void setReplayFile(const QString& path);
    /// Record the live run into `path` (empty: no recording).
    void setRecordingPath(const QString& path);
    const PlasmaFrame& lastFrame() const { return frame_; }
    const std::vector<PlasmaRecordRow>& recordRows() const { return rows_; }
    const std::vector<std::string>& stateNames() const { return states_; }
    /// The study's file (for an example with files, its mirrored copy in the temporary folder).
    QString studyFile() const { return source(); }
    /// Show record `index` of the run in the readouts, the spectrum and the trends' cursor.
    void scrubTo(int index);

    // views, for tests and screenshots
    verstak::PlotView* signalPlot() const { return signal_; }
    verstak::PlotView* spectrumPlot() const { return spectrum_; }
    verstak::PlotView* spectrogramPlot() const { return spectrogram_; }
    verstak::TrendView* bandTrend() const { return bands_; }
    verstak::TrendView* stateTrend() const { return stateTrend_; }
    QLabel* stateReadout() const { return stateLabel_; }
    QLabel* temperatureReadout() const { return temperatureLabel_; }
    QLabel* sourceStatus() const { return sourceStatus_; }
    QTabWidget* viewTabs() const { return tabs_; }
    ResultsView* results() const { return results_; }

signals:
    void liveFinished();

protected:
    void showStudy() override;
    void showOutput(const verstak::RunOutput& output) override;
    bool pullFrame() override;
    double archiveTime() const override { return timeOffset_ + frame_.time_s; }

private:
    QWidget* buildEditor();
    QWidget* buildLiveControls();
    QWidget* buildLiveViews();
    bool currentStudy(verstak::plasma::Study& study, QString* error) const;
    void editStudy(const std::function<void(verstak::Json&)>& edit, const QString& description);
    PlasmaLiveRun* liveRun() const;
    void onLiveReady();
    void showSpectrum(const std::vector<double>& f, const std::vector<double>& a, const QString& title);
    void appendSpectrogram(const PlasmaRecordRow& row);
    QString stateText(int index) const;

    // editor
    QList<std::function<void(const verstak::Json&)>> refreshers_;
    bool updating_ = false;
    // live controls
    QComboBox* source_ = nullptr;
    QLineEdit* replay_ = nullptr;
    QPushButton* start_ = nullptr;
    QPushButton* stop_ = nullptr;
    QCheckBox* record_ = nullptr;
    QLineEdit* recordPath_ = nullptr;
    QLabel* liveStatus_ = nullptr;
    QLabel* sourceStatus_ = nullptr;
    // views
    QTabWidget* tabs_ = nullptr;
    QLabel* currentLabel_ = nullptr;
    QLabel* stateLabel_ = nullptr;
    QLabel* temperatureLabel_ = nullptr;
    QLabel* bandLabel_ = nullptr;
    QLabel* latencyLabel_ = nullptr;
    verstak::PlotView* signal_ = nullptr;
    verstak::PlotView* spectrum_ = nullptr;
    verstak::PlotView* spectrogram_ = nullptr;
    QCPColorMap* colorMap_ = nullptr;
    verstak::TrendView* bands_ = nullptr;
    verstak::TrendView* features_ = nullptr;
    verstak::TrendView* stateTrend_ = nullptr;
    QSlider* scrub_ = nullptr;
    ResultsView* results_ = nullptr;
    // live state
    SoundCardCapture* capture_ = nullptr;
    PlasmaFrame frame_;
    std::vector<PlasmaRecordRow> rows_;
    std::vector<std::string> states_;
    std::vector<bool> alarmStates_;
    std::vector<double> bins_;
    double timeOffset_ = 0.0;
    bool following_ = true;
};
