// SPDX-License-Identifier: GPL-3.0-or-later
//
// The GUI side of a live tab's run: owns the worker's QThread and the worker, forwards
// pause/speed/step as queued calls, and pulls a frame every 50 ms (20 frames per second)
// through the tab's frame handler, measuring how long the GUI spends per frame.
//
//   session->start(new MyWorker(...), "my-simulation");   // initialise() runs there
//   connect(session->worker(), &LiveWorker::ready, ...);    // then session->startFrames()
//   session->setFrameHandler([this] { return pullFrame(); }); // true = a frame was shown
//   session->post([](MyWorker& w) { w.apply(command); });     // any call into the worker
#pragma once

#include "LiveWorker.h"

#include <QObject>

#include <functional>

class QThread;
class QTimer;

namespace verstak {

class LiveSession : public QObject
{
    Q_OBJECT
public:
    static constexpr int kFrameMs = 50;

    explicit LiveSession(QObject* parent = nullptr);
    ~LiveSession() override; ///< stops a running worker

    /// Take `worker` (ownership), move it to a new thread named `threadName` and call its
    /// initialise() there. A running worker is stopped first.
    void start(LiveWorker* worker, const QString& threadName);
    /// Stop the worker (blocking until its stop() returned), end its thread, delete both.
    void stop();
    bool isRunning() const { return worker_ != nullptr; }
    LiveWorker* worker() const { return worker_; }

    /// Queue `call(worker)` into the worker's thread (no-op when nothing runs).
    template <typename Worker, typename Call>
    void post(Call call)
    {
        if (auto* w = qobject_cast<Worker*>(worker_))
            QMetaObject::invokeMethod(w, [w, call] { call(*w); }, Qt::QueuedConnection);
    }
    void setSpeed(double factor);
    void setPaused(bool paused);
    void step();

    /// Called every kFrameMs while frames run; returns true when it took and showed a frame.
    void setFrameHandler(std::function<bool()> handler) { handler_ = std::move(handler); }
    void startFrames();
    void stopFrames();

    /// GUI time per shown frame (ms), since startFrames().
    double meanFrameMilliseconds() const { return frames_ ? frameMsTotal_ / frames_ : 0.0; }
    double maxFrameMilliseconds() const { return frameMsMax_; }
    int frameCount() const { return frames_; }

private:
    void pull();

    QThread* thread_ = nullptr;
    LiveWorker* worker_ = nullptr;
    QTimer* frameTimer_;
    std::function<bool()> handler_;
    int frames_ = 0;
    double frameMsTotal_ = 0.0;
    double frameMsMax_ = 0.0;
};

} // namespace verstak
