// The Column tab: the two-stage ethanolamine rectification plant as a live workspace.
//
// Left: the study editor (scenario and disturbances, quality targets, regulation limits,
// the fuzzy rule base and membership functions, loop tuning), each edit an undoable
// commitStudy(); the live-run controls (scheme, speed ×1…×10000, pause, single step, archive); "Compare schemes".
// Centre: the live P&ID above; trends of both stages, the alarm list, the violation and
// decision journals (from the Historian), production accounting and the comparison
// results below. Right: the faceplate of the clicked instrument with its trend.
//
// Threads: a LiveRun worker in its own QThread owns the Simulation; the GUI takes its
// published frame on the LiveWorkspace's 50 ms pull and posts faceplate edits back as
// queued calls. The archive, the alarm list and the journals are LiveWorkspace's.
#pragma once

#include "column/LiveRun.h"
#include "shell/LiveWorkspace.h"

#include <QHash>
#include <QPointer>

#include <functional>

namespace verstak {
class PidScene;
class TrendView;
} // namespace verstak
class Faceplate;
class FuzzyTermsEditor;
class SchemeComparison;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QPlainTextEdit;
class QLabel;
class QPushButton;
class QTabWidget;
class QTableWidget;
class QThread;
class QTimer;
class ResultsView;

class ColumnWorkspace : public LiveWorkspace
{
    Q_OBJECT
public:
    explicit ColumnWorkspace(QWidget* parent = nullptr);
    ~ColumnWorkspace() override;

    QString tabTitle() const override { return tr("Column"); }
    verstak::Json newStudy() const override;
    verstak::PlotView* currentPlot() const override;
    bool writeReport(const QString& path, QString* error) override;

    // ---- live run ----
    /// Start (or restart) the live simulation of the current study with `scheme`.
    void startLive(verstak::column::Scheme scheme);
    bool liveReady() const { return !tags_.empty(); }
    void singleStep();
    const LiveFrame& lastFrame() const { return frame_; }
    const std::vector<verstak::column::TagInfo>& liveTags() const { return tags_; }
    /// The study's design point (tags with the study's limits, loops with its tuning), as a
    /// settled Simulation gives it; built on a worker thread whenever a study is shown.
    bool designReady() const { return !designTags_.empty(); }
    const LiveFrame& designFrame() const { return designFrame_; }
    QLabel* pidStatus() const { return pidStatus_; }
    /// Post a faceplate command to the simulation (as the faceplate does).
    void postCommand(const LoopCommand& command);

    // ---- views, for tests and screenshots ----
    verstak::PidScene* pid() const { return pid_; }
    const QHash<QString, QString>& pidValueTags() const { return pidShows_; }
    QList<verstak::TrendView*> trends() const { return trends_; }
    Faceplate* faceplate() const { return faceplate_; }
    ResultsView* results() const { return results_; }
    SchemeComparison* comparison() const { return comparison_; }
    QTabWidget* bottomTabs() const { return bottomTabs_; }

signals:
    /// The P&ID shows the design point of the current study (before any live run).
    void designShown();
    void commandResult(bool applied, const QString& text);

protected:
    void showStudy() override;
    void showOutput(const verstak::RunOutput& output) override;
    bool pullFrame() override;
    double archiveTime() const override { return frame_.time_s; }

private:
    QWidget* buildEditor();
    QWidget* buildLiveControls();
    /// The running worker (null when not live).
    LiveRun* liveRun() const;
    /// Parse the study (the editors edit the typed form); on failure the message.
    bool currentStudy(verstak::column::Study& study, QString* error) const;
    /// Validate and commit an edited study; false with the reason shown if invalid.
    bool commitEdited(const verstak::column::Study& edited, const QString& description);
    bool commitEditedJson(const verstak::Json& edited, const QString& description);
    /// The Study group's name/description edits are validated like every other edit.
    void commitEdit(const verstak::Json& edited, const QString& description) override;
    void onLiveReady();
    /// Settle the study's design point on a worker thread; the P&ID shows tags at once.
    void startDesignPreview(const verstak::column::Study& study);
    /// Let a running preview finish on its own thread and discard it (never blocks).
    void retireDesignPreview();
    void onDesignReady(LiveRun* run);
    /// Draw the P&ID from `tags`, with the values and loops of `frame` (none: "—").
    void drawPid(const std::vector<verstak::column::TagInfo>& tags, const LiveFrame& frame);
    const std::vector<verstak::column::TagInfo>& pidTags() const { return pidLive_ ? tags_ : designTags_; }
    const LiveFrame& pidFrame() const { return pidLive_ ? frame_ : designFrame_; }
    void updateAlarms();
    void updateAccounting();
    void buildTrends();
    int tagIndex(const QString& tag) const;

    // editor
    QList<std::function<void(const verstak::column::Study&)>> refreshers_;
    QTableWidget* disturbances_ = nullptr;
    QTableWidget* limits_ = nullptr;
    QTableWidget* tuning_ = nullptr;
    QPlainTextEdit* rules_ = nullptr;
    FuzzyTermsEditor* fuzzyTerms_ = nullptr;
    QLabel* validation_ = nullptr;
    bool updating_ = false;

    // live controls
    QComboBox* scheme_ = nullptr;
    QPushButton* start_ = nullptr;
    QPushButton* step_ = nullptr;
    QDoubleSpinBox* archivePeriod_ = nullptr;
    QLabel* liveStatus_ = nullptr;
    QPushButton* compare_ = nullptr;

    // views
    verstak::PidScene* pid_ = nullptr;
    QHash<QString, QString> pidShows_;
    QHash<QString, int> pidIndex_;             ///< bubble → index into the drawn tags
    QLabel* pidStatus_ = nullptr;
    bool pidLive_ = false;                     ///< the P&ID shows the live run (else the design point)
    LiveRun* preview_ = nullptr;               ///< design-point preview being settled
    QThread* previewThread_ = nullptr;
    QTimer* previewDelay_ = nullptr;           ///< one preview per burst of edits (typing)
    QList<QPointer<QThread>> retiredPreviews_; ///< finishing on their own; waited for on exit
    std::vector<verstak::column::TagInfo> designTags_;
    LiveFrame designFrame_;
    QTabWidget* bottomTabs_ = nullptr;
    QList<verstak::TrendView*> trends_;
    QList<QVector<int>> trendTagIndex_;        ///< per trend, per pen: index into tags_
    QStringList trendTitles_;                  ///< per trend, for the report
    Faceplate* faceplate_ = nullptr;
    QTableWidget* accounting_ = nullptr;
    QLabel* balance_ = nullptr;
    ResultsView* results_ = nullptr;
    SchemeComparison* comparison_ = nullptr;

    // live state
    std::vector<verstak::column::TagInfo> tags_;
    LiveFrame frame_;
};
