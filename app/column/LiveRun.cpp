#include "column/LiveRun.h"

#include "Historian.h"

#include <QMutexLocker>

#include <cmath>

using namespace verstak;
using namespace verstak::column;

namespace {
constexpr std::size_t kMaxQueuedRows = 200000; // the GUI stopped taking: keep memory bounded
} // namespace

LiveRun::LiveRun(Study study, Scheme scheme, Historian* historian, double archivePeriod_s, double timeOffset_s)
    : verstak::LiveWorker(archivePeriod_s), study_(std::move(study)), scheme_(scheme), historian_(historian),
      timeOffset_(timeOffset_s), buffer_(kMaxQueuedRows)
{
}

LiveRun::~LiveRun() = default;

std::vector<TagInfo> LiveRun::tags() const
{
    QMutexLocker lock(&tagsMutex_);
    return tags_;
}

void LiveRun::open()
{
    simulation_ = std::make_unique<Simulation>(study_, scheme_);
    {
        QMutexLocker lock(&tagsMutex_);
        tags_ = simulation_->tags();
    }
    archiveAndPublish(); // the initial state, so the P&ID shows values before the first step
}

void LiveRun::setArchiveIds(const QVector<int>& ids)
{
    archiveIds_ = ids;
    if (simulation_ && historian_ && archiveIds_.size() == int(simulation_->values().size()))
        historian_->appendSamples(timeOffset_ + simulation_->time(), archiveIds_, QVector<double>(simulation_->values().begin(), simulation_->values().end()));
}

double LiveRun::time() const { return simulation_->time(); }

void LiveRun::pausedChanged(bool paused)
{
    buffer_.modify([paused](LiveFrame& frame) {
        frame.paused = paused;
        frame.achievedSpeed = 0.0;
    });
}

bool LiveRun::advance()
{
    simulation_->advance(period());
    archiveAndPublish();
    return true;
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
    frame.achievedSpeed = achievedSpeed();
    frame.paused = isPaused();
    buffer_.publish(std::move(frame), LiveSampleRow{time, values});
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
    buffer_.modify([loops = simulation_->loops()](LiveFrame& frame) { frame.loops = loops; });
    emit commandApplied(tr("%1 %2: %3 → %4").arg(QString::fromStdString(command.loop), action, command.oldValue, command.newValue));
}
