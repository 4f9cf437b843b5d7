// SPDX-License-Identifier: GPL-3.0-or-later
#include "LiveWorker.h"

#include <QTimer>

#include <cmath>
#include <exception>

namespace verstak {

namespace {
constexpr int kTickMs = 10;   // pacing granularity of the worker loop
constexpr int kBudgetMs = 30; // at most this much work per tick, then let queued calls in
} // namespace

LiveWorker::LiveWorker(double period_s, QObject* parent) : QObject(parent), period_(period_s) {}

LiveWorker::~LiveWorker() = default;

void LiveWorker::initialise()
{
    try {
        open();
    } catch (const std::exception& e) {
        failed_ = true;
        emit failed(QString::fromStdString(e.what()));
        return;
    }
    open_ = true;
    timer_ = new QTimer(this);
    timer_->setInterval(kTickMs);
    connect(timer_, &QTimer::timeout, this, &LiveWorker::tick);
    timer_->start();
    emit ready();
}

void LiveWorker::restartPacing()
{
    wall_.start();
    if (open_)
        anchor_ = time();
}

void LiveWorker::setSpeed(double factor)
{
    if (!(factor > 0))
        return;
    speed_ = factor;
    restartPacing();
}

void LiveWorker::setPaused(bool paused)
{
    paused_ = paused;
    restartPacing();
    speedClock_.start();
    speedTime0_ = anchor_;
    achievedSpeed_ = 0.0;
    pausedChanged(paused);
}

void LiveWorker::step()
{
    if (!open_ || failed_)
        return;
    advanceGuarded();
    restartPacing();
}

void LiveWorker::stop()
{
    if (timer_)
        timer_->stop();
    paused_ = true;
    if (open_) {
        open_ = false;
        close();
    }
}

void LiveWorker::fail(const QString& message)
{
    failed_ = true;
    paused_ = true;
    emit failed(message);
}

bool LiveWorker::advanceGuarded()
{
    try {
        return advance();
    } catch (const std::exception& e) {
        fail(QString::fromStdString(e.what()));
        return false;
    }
}

void LiveWorker::tick()
{
    if (paused_ || !open_ || failed_)
        return;
    QElapsedTimer budget;
    budget.start();
    const double target = std::isinf(speed_) ? speed_ : anchor_ + speed_ * double(wall_.nsecsElapsed()) * 1e-9;
    while (time() + 0.5 * period_ < target && !failed_ && !paused_) {
        if (!advanceGuarded())
            break;
        if (budget.elapsed() >= kBudgetMs) {
            // Slower than asked: run flat out from here instead of piling up a backlog.
            restartPacing();
            break;
        }
    }
    if (speedClock_.elapsed() >= 1000 && open_) {
        achievedSpeed_ = (time() - speedTime0_) / (double(speedClock_.nsecsElapsed()) * 1e-9);
        speedTime0_ = time();
        speedClock_.start();
    }
}

} // namespace verstak
