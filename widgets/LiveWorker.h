// SPDX-License-Identifier: GPL-3.0-or-later
//
// The worker of a live tab: a QObject that lives in its own thread (LiveSession moves it
// there) and owns the domain's simulation or acquisition source. The GUI never touches
// what it owns: it posts commands as queued calls and takes published frames (LiveBuffer)
// on its own timer.
//
// This base does the pacing shared by every live tab: the source's time advances in steps
// of period() so that it keeps up with speed × wall time (infinite speed: as fast as
// possible), at most kBudgetMs of work per 10 ms tick so queued commands get in; slower
// than asked, it runs flat out from where it is instead of piling up a backlog. Pause,
// single step (one period) and the achieved speed over a sliding second come with it.
//
// A domain derives and implements open() (build the simulation, open the device), time()
// and advance() (one period; false = nothing available now, e.g. a device that has not
// delivered yet). Exceptions from them stop the run and are reported by failed().
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>

class QTimer;

namespace verstak {

class LiveWorker : public QObject
{
    Q_OBJECT
public:
    /// `period_s`: how far one advance() moves the source's time.
    explicit LiveWorker(double period_s, QObject* parent = nullptr);
    ~LiveWorker() override;

    double period() const { return period_; }

public slots:
    // ---- worker thread (through LiveSession::post or a queued invokeMethod) ----
    /// open(); then the pacing timer starts (paused until setPaused(false)); emits ready()
    /// or failed().
    void initialise();
    /// Simulated (or replayed) seconds per wall second; infinity = as fast as possible.
    void setSpeed(double factor);
    void setPaused(bool paused);
    /// Advance one period (meant while paused).
    void step();
    /// Stop advancing and release the source (close()).
    void stop();

signals:
    void ready();
    void failed(const QString& message);

protected:
    /// Build what the worker owns; throw std::exception with the reason on failure.
    virtual void open() = 0;
    /// The source's time (s) since the run began.
    virtual double time() const = 0;
    /// Advance by one period. False: nothing could be advanced now (try at the next tick).
    virtual bool advance() = 0;
    /// Called after a pause/resume so the domain can publish it.
    virtual void pausedChanged(bool /*paused*/) {}
    /// Called once by stop() on the worker thread.
    virtual void close() {}

    bool isPaused() const { return paused_; }
    bool hasFailed() const { return failed_; }
    double speed() const { return speed_; }
    /// Source seconds per wall second over the last second (0 while paused).
    double achievedSpeed() const { return achievedSpeed_; }
    /// Stop with `message` (emits failed()).
    void fail(const QString& message);

private:
    void tick();
    bool advanceGuarded();
    void restartPacing();

    const double period_;
    QTimer* timer_ = nullptr;
    double speed_ = 1.0;
    bool paused_ = true;
    bool open_ = false;
    bool failed_ = false;
    // Pacing: source time reached = anchor_ + speed · wall time since anchor.
    QElapsedTimer wall_;
    double anchor_ = 0.0;
    QElapsedTimer speedClock_;
    double speedTime0_ = 0.0;
    double achievedSpeed_ = 0.0;
};

} // namespace verstak
