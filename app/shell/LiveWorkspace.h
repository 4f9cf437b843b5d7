// Base of a live tab (Column, Plasma): a Workspace whose domain runs on a worker thread.
//
// What every live tab shares lives here, so a new live tab adds only its domain:
//  * the run: a LiveSession owns the worker (a verstak::LiveWorker) and its thread and calls
//    pullFrame() every 50 ms; pause, speed and single step are forwarded to the worker;
//  * the archive: a Historian (SQLite file next to the study, in the application data
//    folder, or the server the settings name), the archive-path row of the live controls,
//    tag registration and the history provider the trends scroll back with;
//  * the alarm list with acknowledge (logged in the decision journal) and the journals page;
//  * the pacing controls: the speed box and the pause button, kept across runs.
// The domain builds its views around these, starts its worker with startWorker(), and in
// pullFrame() takes its worker's LiveBuffer frame and updates its views.
#pragma once

#include "TrendView.h"
#include "shell/Workspace.h"

#include <QVector>

namespace verstak {
class AlarmList;
class Historian;
class HistorianJournals;
class LiveSession;
class LiveWorker;
} // namespace verstak
class QComboBox;
class QLineEdit;
class QPushButton;
class QTableWidget;

class LiveWorkspace : public Workspace
{
    Q_OBJECT
public:
    LiveWorkspace(const std::string& domainId, QWidget* parent = nullptr);
    ~LiveWorkspace() override;

    /// Stop the live run (if any) and flush the archive.
    void stopLive();
    bool isLive() const;
    /// Archive database (SQLite file); empty = next to the study, or the app data folder.
    void setArchivePath(const QString& path);
    QString archivePath() const;
    verstak::Historian* historian() const { return historian_; }
    /// Acknowledge the alarm in row `row` of the alarm list (all when -1); logged.
    void acknowledgeAlarms(int row = -1);
    /// Query the journals from the archive again.
    void refreshJournals();
    /// Pace the live run at `factor` × real time (infinity: as fast as possible); kept for
    /// the next run, shown in the speed box.
    void setSpeed(double factor);
    /// Pause or resume the live run; kept for the next run, shown on the pause button.
    void setPaused(bool paused);
    bool isPaused() const { return paused_; }

    verstak::AlarmList* alarmList() const { return alarms_; }
    QTableWidget* alarmTable() const;
    QTableWidget* violationJournal() const;
    QTableWidget* decisionJournal() const;
    verstak::HistorianJournals* journals() const { return journals_; }
    /// GUI time spent per frame taking the worker's data and updating every view (ms).
    double meanFrameMilliseconds() const;
    double maxFrameMilliseconds() const;
    int frameCount() const;

signals:
    void liveStarted();
    void liveFailed(const QString& message);

protected:
    /// Take the worker's latest frame and update the views; false when nothing was new.
    virtual bool pullFrame() = 0;
    /// The archive's time now (written with alarm acknowledgements).
    virtual double archiveTime() const = 0;

    verstak::LiveSession* session() const { return session_; }
    /// Start `worker` on its own thread (a running one is stopped first).
    void startWorker(verstak::LiveWorker* worker, const QString& threadName);
    /// Pull frames from now on (after the worker is ready).
    void startFrames();
    /// The live controls' speed box (label and factor per choice, `initial` selected) and
    /// pause button, connected to setSpeed() and setPaused(); the tab lays them out.
    QComboBox* createSpeedBox(QWidget* parent, const QList<QPair<QString, double>>& choices, double initial);
    QPushButton* createPauseButton(QWidget* parent);
    /// Hand the kept speed and pause to the worker just started.
    void applyPacing();
    /// The archive-path editor with its browse button, for the tab's live controls.
    QWidget* createArchiveRow(QWidget* parent);
    /// Open the archive this tab names (or the configured server); false with the reason.
    bool openHistorian(QString* error);
    struct TagSpec
    {
        QString tag, unit, description;
    };
    /// Register (idempotent) and return the archive ids, in the same order.
    QVector<int> registerTags(const QList<TagSpec>& tags);
    /// Trends scroll back into the archive through this.
    verstak::TrendView::HistoryProvider historyProvider() const;

private:
    verstak::Historian* historian_;
    verstak::LiveSession* session_;
    verstak::AlarmList* alarms_;
    verstak::HistorianJournals* journals_;
    QLineEdit* archive_ = nullptr;
    QComboBox* speed_ = nullptr;
    QPushButton* pause_ = nullptr;
    double speedFactor_ = 1.0;
    bool paused_ = false;
};
