#include "column/LiveRun.h"

#include "Historian.h"

#include <QMutexLocker>
#include <QTimer>

#include <cmath>

using namespace verstak;
using namespace verstak::column;

namespace {
constexpr int kTickMs = 10;       // pacing granularity of the worker loop
constexpr int kBudgetMs = 30;     // at most this much simulation per tick, then let events in
constexpr std::size_t kMaxQueuedRows = 200000; // the GUI stopped taking: keep memory bounded
} // namespace

LiveRun::LiveRun(Study study, Scheme scheme, Historian* historian, double archivePeriod_s, double timeOffset_s)
    : study_(std::move(study)), scheme_(scheme), historian_(historian), archivePeriod_(archivePeriod_s),
      timeOffset_(timeOffset_s)
{
}

LiveRun::~LiveRun() = default;

std::vector<TagInfo> LiveRun::tags() const
{
    QMutexLocker lock(&mutex_);
    return tags_;
}

bool LiveRun::take(LiveFrame& frame, std::vector<LiveSampleRow>& rows)
{
    QMutexLocker lock(&mutex_);
    if (!fresh_)
        return false;
    frame = frame_;
    rows.swap(rows_);
    rows_.clear();
    fresh_ = false;
    return true;
}

void LiveRun::initialise()
{
    try {
        simulation_ = std::make_unique<Simulation>(study_, scheme_);
    } catch (const std::exception& e) {
        failed_ = true;
        emit failed(QString::fromStdString(e.what()));
        return;
    }
    {
        QMutexLocker lock(&mutex_);
        tags_ = simulation_->tags();
    }
    timer_ = new QTimer(this);
    timer_->setInterval(kTickMs);
    connect(timer_, &QTimer::timeout, this, &LiveRun::tick);
    timer_->start();
    archiveAndPublish(); // the initial state, so the P&ID shows values before the first step
    emit ready();
}

void LiveRun::setArchiveIds(const QVector<int>& ids)
{
    archiveIds_ = ids;
    if (simulation_ && historian_ && archiveIds_.size() == int(simulation_->values().size()))
        historian_->appendSamples(timeOffset_ + simulation_->time(), archiveIds_, QVector<double>(simulation_->values().begin(), simulation_->values().end()));
}

void LiveRun::setSpeed(double factor)
{
    if (!(factor > 0))
        return;
    speed_ = factor;
    wall_.start();
    if (simulation_)
        anchorSim_ = simulation_->time();
}

void LiveRun::setPaused(bool paused)
{
    paused_ = paused;
    wall_.start();
    speedClock_.start();
    if (simulation_) {
        anchorSim_ = simulation_->time();
        speedSim0_ = anchorSim_;
    }
    achievedSpeed_ = 0.0;
    QMutexLocker lock(&mutex_);
    frame_.paused = paused;
    frame_.achievedSpeed = 0.0;
    fresh_ = true;
}

void LiveRun::step()
{
    if (!simulation_ || failed_)
        return;
    advanceOnePeriod();
    anchorSim_ = simulation_->time();
    wall_.start();
}

void LiveRun::stop()
{
    if (timer_)
        timer_->stop();
    paused_ = true;
}

void LiveRun::tick()
{
    if (paused_ || !simulation_ || failed_)
        return;
    QElapsedTimer budget;
    budget.start();
    const double target = anchorSim_ + speed_ * double(wall_.nsecsElapsed()) * 1e-9;
    while (simulation_->time() + 0.5 * archivePeriod_ < target && !failed_) {
        advanceOnePeriod();
        if (budget.elapsed() >= kBudgetMs) {
            // Slower than asked: run flat out from here instead of piling up a backlog.
            anchorSim_ = simulation_->time();
            wall_.start();
            break;
        }
    }
    if (speedClock_.elapsed() >= 1000) {
        achievedSpeed_ = (simulation_->time() - speedSim0_) / (double(speedClock_.nsecsElapsed()) * 1e-9);
        speedSim0_ = simulation_->time();
        speedClock_.start();
    }
}

void LiveRun::advanceOnePeriod()
{
    try {
        simulation_->advance(archivePeriod_);
    } catch (const std::exception& e) {
        failed_ = true;
        paused_ = true;
        emit failed(QString::fromStdString(e.what()));
        return;
    }
    archiveAndPublish();
}

void LiveRun::recordViolations()
{
    const std::vector<Violation>& all = simulation_->violations();
    auto toHistorian = [](const Violation& v) {
        HistorianViolation h;
        h.tag = QString::fromStdString(v.tag);
        h.side = QString::fromStdString(v.side);
        h.start_s = v.start_s;
        h.end_s = v.end_s;
        h.peak = v.peak;
        h.limit = v.limit;
        return h;
    };
    // Ended since last time: update their rows (same tag + start). New ones: insert.
    std::vector<std::size_t> stillActive;
    for (std::size_t index : activeViolations_) {
        if (index >= all.size())
            continue;
        if (historian_) {
            HistorianViolation h = toHistorian(all[index]);
            h.start_s += timeOffset_;
            h.end_s += timeOffset_;
            historian_->recordViolation(h);
        }
        if (std::isnan(all[index].end_s))
            stillActive.push_back(index);
    }
    for (std::size_t index = violationsRecorded_; index < all.size(); ++index) {
        if (historian_) {
            HistorianViolation h = toHistorian(all[index]);
            h.start_s += timeOffset_;
            h.end_s += timeOffset_;
            historian_->recordViolation(h);
        }
        if (std::isnan(all[index].end_s))
            stillActive.push_back(index);
    }
    violationsRecorded_ = all.size();
    activeViolations_.swap(stillActive);
}

void LiveRun::archiveAndPublish()
{
    const double time = timeOffset_ + simulation_->time();
    const std::vector<double>& values = simulation_->values();
    if (historian_ && archiveIds_.size() == int(values.size()))
        historian_->appendSamples(time, archiveIds_, QVector<double>(values.begin(), values.end()));
    recordViolations();
    LiveFrame frame;
    frame.time_s = time;
    frame.simTime_s = simulation_->time();
    frame.values = values;
    frame.loops = simulation_->loops();
    for (std::size_t index : activeViolations_)
        frame.activeViolations.push_back(simulation_->violations()[index]);
    frame.accounting = simulation_->accounting();
    frame.achievedSpeed = achievedSpeed_;
    frame.paused = paused_;
    QMutexLocker lock(&mutex_);
    frame_ = std::move(frame);
    if (rows_.size() < kMaxQueuedRows)
        rows_.push_back({time, values});
    fresh_ = true;
}

void LiveRun::apply(const LoopCommand& command)
{
    if (!simulation_) {
        emit commandRejected(tr("The simulation is not running."));
        return;
    }
    QString action;
    try {
        switch (command.kind) {
        case LoopCommand::Kind::Mode:
            simulation_->setMode(command.loop, command.mode);
            action = QStringLiteral("mode");
            break;
        case LoopCommand::Kind::Setpoint:
            simulation_->setSetpoint(command.loop, command.value);
            action = QStringLiteral("setpoint");
            break;
        case LoopCommand::Kind::Output:
            simulation_->setOutput(command.loop, command.value);
            action = QStringLiteral("output");
            break;
        case LoopCommand::Kind::Tuning:
            simulation_->setTuning(command.loop, command.kp, command.ti_s, command.td_s);
            action = QStringLiteral("tuning");
            break;
        }
    } catch (const std::exception& e) {
        emit commandRejected(QString::fromStdString(e.what()));
        return;
    }
    const double time = timeOffset_ + simulation_->time();
    if (historian_) {
        HistorianDecision decision;
        decision.time_s = time;
        decision.user = command.user;
        decision.action = action;
        decision.tag = QString::fromStdString(command.loop);
        decision.oldValue = command.oldValue;
        decision.newValue = command.newValue;
        decision.comment = command.comment;
        historian_->recordDecision(decision);
    }
    // Publish right away so the faceplate shows the change even while paused.
    {
        QMutexLocker lock(&mutex_);
        frame_.loops = simulation_->loops();
        fresh_ = true;
    }
    emit commandApplied(tr("%1 %2: %3 → %4").arg(QString::fromStdString(command.loop), action, command.oldValue, command.newValue));
}
