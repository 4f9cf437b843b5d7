#include "TaskRunner.h"

#include "common/output_check.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QtConcurrent/QtConcurrentRun>

#include <exception>

TaskRunner::TaskRunner(QObject* parent) : QObject(parent)
{
    pollTimer_.setInterval(50);
    connect(&pollTimer_, &QTimer::timeout, this, &TaskRunner::pollProgress);
    connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, &TaskRunner::onFinished);
}

TaskRunner::~TaskRunner()
{
    if (isRunning())
    {
        progress_->cancel();
        watcher_.waitForFinished();
    }
}

bool TaskRunner::isRunning() const
{
    return watcher_.isRunning();
}

bool TaskRunner::start(const QString& title, Job job)
{
    if (isRunning())
        return false;
    title_ = title;
    progress_ = std::make_shared<verstak::Progress>();
    auto progress = progress_;
    // Exceptions are turned into an Outcome on the worker: QFuture must not carry them
    // past the GUI's event loop.
    watcher_.setFuture(QtConcurrent::run([job = std::move(job), progress]() -> Outcome {
        Outcome outcome;
        try
        {
            outcome.output = std::make_shared<verstak::RunOutput>(job(*progress));
            verstak::requireValidOutput(*outcome.output); // no NaN on screen or in a report either
        }
        catch (const verstak::Cancelled&)
        {
            outcome.cancelled = true;
        }
        catch (const std::exception& e)
        {
            outcome.error = QString::fromStdString(e.what());
        }
        catch (...)
        {
            outcome.error = QStringLiteral("unknown error");
        }
        return outcome;
    }));
    pollTimer_.start();
    emit started(title);
    emit progressChanged(0.0, title);
    return true;
}

void TaskRunner::cancel()
{
    if (progress_)
        progress_->cancel();
}

void TaskRunner::waitForFinished()
{
    watcher_.waitForFinished();
}

void TaskRunner::pollProgress()
{
    if (progress_)
        emit progressChanged(progress_->fraction(), QString::fromStdString(progress_->message()));
}

void TaskRunner::onFinished()
{
    pollTimer_.stop();
    const Outcome outcome = watcher_.result();
    if (outcome.cancelled)
        emit cancelled();
    else if (!outcome.error.isEmpty())
        emit failed(outcome.error);
    else
    {
        emit progressChanged(1.0, tr("Done"));
        emit succeeded(*outcome.output);
    }
    emit finished();
}

TaskProgressPanel::TaskProgressPanel(TaskRunner* runner, QWidget* parent)
    : QWidget(parent), bar_(new QProgressBar(this)), status_(new QLabel(this)), cancelButton_(new QPushButton(tr("Cancel"), this))
{
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    bar_->setRange(0, 1000);
    bar_->setTextVisible(false);
    bar_->setMaximumWidth(220);
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(bar_);
    layout->addWidget(status_, 1);
    layout->addWidget(cancelButton_);
    cancelButton_->setEnabled(false);
    showIdle(tr("Ready"), false);

    connect(cancelButton_, &QPushButton::clicked, runner, &TaskRunner::cancel);
    connect(runner, &TaskRunner::started, this, [this](const QString& title) {
        status_->setStyleSheet({});
        status_->setText(title);
        bar_->setValue(0);
        bar_->setVisible(true);
        cancelButton_->setEnabled(true);
    });
    connect(runner, &TaskRunner::progressChanged, this, [this](double fraction, const QString& message) {
        bar_->setValue(static_cast<int>(fraction * 1000));
        if (!message.isEmpty())
            status_->setText(message);
    });
    connect(runner, &TaskRunner::succeeded, this, [this] { showIdle(tr("Finished"), false); });
    connect(runner, &TaskRunner::cancelled, this, [this] { showIdle(tr("Cancelled"), false); });
    connect(runner, &TaskRunner::failed, this, [this](const QString& error) { showIdle(error, true); });
}

void TaskProgressPanel::showIdle(const QString& text, bool isError)
{
    cancelButton_->setEnabled(false);
    bar_->setVisible(false);
    status_->setStyleSheet(isError ? QStringLiteral("color: #b00020; font-weight: bold;") : QString());
    status_->setText(text);
}
