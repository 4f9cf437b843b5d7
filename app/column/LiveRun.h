// The live run of the Column tab: a LiveWorker (own QThread, paced by the base) that owns
// the verstak::column::Simulation, advances it one archive period at a time, archives every
// tag in the Historian and publishes what the GUI shows into a LiveBuffer. The GUI never
// touches the Simulation: it posts commands (queued calls into the worker thread) and takes
// the published frame on its own timer.
#pragma once

#include "LiveBuffer.h"
#include "LiveWorker.h"
#include "column/simulation.h"

#include <QMutex>
#include <QString>
#include <QVector>

#include <memory>
#include <optional>
#include <vector>

namespace verstak {
class Historian;
}

/// What the GUI shows, as of the latest archived instant.
struct LiveFrame
{
    double time_s = 0.0;                       ///< archive time (continues earlier runs)
    double simTime_s = 0.0;                    ///< simulated seconds since this run began
    std::vector<double> values;                ///< same order as LiveRun::tags()
    std::vector<verstak::column::LoopState> loops;
    std::vector<verstak::column::Violation> activeViolations;
    verstak::column::Accounting accounting;
    double achievedSpeed = 0.0;                ///< simulated / wall seconds over the last second
    bool paused = true;
};

/// One archived instant for the trends.
struct LiveSampleRow
{
    double time_s;
    std::vector<double> values;
};

/// An operator action on a loop, with what the decision journal records.
struct LoopCommand
{
    enum class Kind { Mode, Setpoint, Output, Tuning };
    Kind kind = Kind::Setpoint;
    std::string loop;
    verstak::column::LoopMode mode = verstak::column::LoopMode::Auto;
    double value = 0.0;                        ///< SP or OP
    double kp = 0.0, ti_s = 0.0, td_s = 0.0;
    QString user;
    QString comment;
    QString oldValue;                          ///< as shown on the faceplate when issued
    QString newValue;
};

class LiveRun : public verstak::LiveWorker
{
    Q_OBJECT
public:
    /// `historian` (may be null) must outlive the run; only its thread-safe writers are used.
    LiveRun(verstak::column::Study study, verstak::column::Scheme scheme, verstak::Historian* historian,
            double archivePeriod_s, double timeOffset_s);
    ~LiveRun() override;

    // ---- thread-safe ----
    /// Tag list, valid after ready() (fixed for the run).
    std::vector<verstak::column::TagInfo> tags() const;
    /// The latest frame and every archived row since the last call; false if nothing new.
    bool take(LiveFrame& frame, std::vector<LiveSampleRow>& rows) { return buffer_.take(frame, rows); }
    double archivePeriod() const { return period(); }
    verstak::column::Scheme scheme() const { return scheme_; } ///< fixed for the run

public slots:
    // ---- worker thread (call through QMetaObject::invokeMethod, queued) ----
    /// Historian ids of tags() (same order); samples are archived from now on.
    void setArchiveIds(const QVector<int>& ids);
    void apply(const LoopCommand& command);

signals:
    void commandApplied(const QString& description);
    void commandRejected(const QString& message);

protected:
    /// Build the Simulation (settles the design steady state) and publish its first frame.
    void open() override;
    double time() const override;
    bool advance() override;
    void pausedChanged(bool paused) override;

private:
    void archiveAndPublish();
    void recordViolations();

    verstak::column::Study study_;
    verstak::column::Scheme scheme_;
    verstak::Historian* historian_;
    const double timeOffset_;
    std::unique_ptr<verstak::column::Simulation> simulation_;
    QVector<int> archiveIds_;
    std::size_t violationsRecorded_ = 0;
    std::vector<std::size_t> activeViolations_;

    mutable QMutex tagsMutex_;
    std::vector<verstak::column::TagInfo> tags_; ///< guarded by tagsMutex_
    verstak::LiveBuffer<LiveFrame, LiveSampleRow> buffer_;
};

Q_DECLARE_METATYPE(LoopCommand)
