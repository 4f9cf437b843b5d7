// Runs one core job off the GUI thread with progress, cancel and error reporting.
//
// The job receives a verstak::Progress; the runner polls it on a GUI timer (the core
// never touches Qt), and delivers the RunOutput or the error text back on the GUI
// thread. TaskProgressPanel is the matching progress bar + Cancel button.
#pragma once

#include "common/output.h"
#include "common/progress.h"

#include <QFutureWatcher>
#include <QObject>
#include <QTimer>
#include <QWidget>

#include <functional>
#include <memory>

class QLabel;
class QProgressBar;
class QPushButton;

class TaskRunner : public QObject
{
    Q_OBJECT
public:
    using Job = std::function<verstak::RunOutput(verstak::Progress&)>;

    explicit TaskRunner(QObject* parent = nullptr);
    ~TaskRunner() override;

    /// Start a job; returns false (and does nothing) if one is already running.
    bool start(const QString& title, Job job);
    bool isRunning() const;
    QString title() const { return title_; }
    /// Block until the current job ends (used on shutdown and in tests).
    void waitForFinished();

public slots:
    void cancel();

signals:
    void started(const QString& title);
    void progressChanged(double fraction, const QString& message);
    void succeeded(const verstak::RunOutput& output);
    void failed(const QString& error);
    void cancelled();
    /// Emitted after succeeded/failed/cancelled.
    void finished();

private:
    struct Outcome
    {
        std::shared_ptr<verstak::RunOutput> output;
        QString error;
        bool cancelled = false;
    };
    void pollProgress();
    void onFinished();

    QString title_;
    std::shared_ptr<verstak::Progress> progress_;
    QFutureWatcher<Outcome> watcher_;
    QTimer pollTimer_;
};

/// Progress bar, status text and Cancel button bound to a TaskRunner; shows failures
/// in red until the next run.
class TaskProgressPanel : public QWidget
{
    Q_OBJECT
public:
    explicit TaskProgressPanel(TaskRunner* runner, QWidget* parent = nullptr);

private:
    void showIdle(const QString& text, bool isError);
    QProgressBar* bar_;
    QLabel* status_;
    QPushButton* cancelButton_;
};
