// SPDX-License-Identifier: GPL-3.0-or-later
#include "LiveSession.h"

#include <QElapsedTimer>
#include <QThread>
#include <QTimer>

#include <algorithm>

namespace verstak {

LiveSession::LiveSession(QObject* parent) : QObject(parent), frameTimer_(new QTimer(this))
{
    frameTimer_->setInterval(kFrameMs);
    connect(frameTimer_, &QTimer::timeout, this, &LiveSession::pull);
}

LiveSession::~LiveSession() { stop(); }

void LiveSession::start(LiveWorker* worker, const QString& threadName)
{
    stop();
    worker_ = worker;
    thread_ = new QThread(this);
    thread_->setObjectName(threadName);
    worker_->moveToThread(thread_);
    thread_->start();
    QMetaObject::invokeMethod(worker_, &LiveWorker::initialise, Qt::QueuedConnection);
}

void LiveSession::stop()
{
    stopFrames();
    if (!worker_)
        return;
    QMetaObject::invokeMethod(worker_, &LiveWorker::stop, Qt::BlockingQueuedConnection);
    thread_->quit();
    thread_->wait();
    delete worker_;
    worker_ = nullptr;
    delete thread_;
    thread_ = nullptr;
}

void LiveSession::setSpeed(double factor)
{
    if (worker_)
        QMetaObject::invokeMethod(worker_, [w = worker_, factor] { w->setSpeed(factor); }, Qt::QueuedConnection);
}

void LiveSession::setPaused(bool paused)
{
    if (worker_)
        QMetaObject::invokeMethod(worker_, [w = worker_, paused] { w->setPaused(paused); }, Qt::QueuedConnection);
}

void LiveSession::step()
{
    if (worker_)
        QMetaObject::invokeMethod(worker_, &LiveWorker::step, Qt::QueuedConnection);
}

void LiveSession::startFrames()
{
    frames_ = 0;
    frameMsTotal_ = frameMsMax_ = 0.0;
    frameTimer_->start();
}

void LiveSession::stopFrames() { frameTimer_->stop(); }

void LiveSession::pull()
{
    if (!worker_ || !handler_)
        return;
    QElapsedTimer clock;
    clock.start();
    if (!handler_())
        return;
    const double ms = double(clock.nsecsElapsed()) * 1e-6;
    ++frames_;
    frameMsTotal_ += ms;
    frameMsMax_ = std::max(frameMsMax_, ms);
}

} // namespace verstak
