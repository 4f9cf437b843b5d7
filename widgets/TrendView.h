// SPDX-License-Identifier: GPL-3.0-or-later
//
// TrendView: a streaming multi-pen chart (a PlotView, so zoom/pan and PNG/SVG/PDF/CSV
// export are PlotView's own).
//
//   verstak::TrendView trend;
//   int flow = trend.addPen({"FT-101", "Feed", "kmol/h", {}, 80.0, 120.0});  // limits dashed
//   trend.append(flow, t, value);     // any thread: queued in a locked buffer
//
// Data path: producers append under a mutex into a pending buffer; a 40 ms timer on the GUI
// thread moves what is pending into the pens and replots once, however many samples came,
// so a fast producer costs at most one replot per frame (none while the chart is hidden).
// Each pen keeps a bounded history in memory (setCapacity); older samples are dropped from
// the front.
//
// View: while "following" the time axis shows the last timeWindow() seconds (all the data
// while there is less) and the value axis fits the visible data and limits. Dragging or wheel-zooming stops following (the user
// looks at the past; zoom/pan keep working while data streams in); double-click or
// followLatest() resumes. When the view reaches before the oldest sample in memory and a
// history provider is set, the missing span is fetched from it (decimated to the plot's
// width) and drawn in the pen's style. The cursor (a vertical line under the mouse, or
// setCursorTime) shows every pen's value at that time, linearly interpolated.
#pragma once

#include "PlotView.h"

#include <QColor>
#include <QMutex>
#include <QPointF>
#include <QSharedPointer>
#include <QVector>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

class QCPGraph;
class QCPGraphData;
template <typename T> // "typename": lupdate misreads "class T" and files the strings under ::TrendView
class QCPDataContainer;
using QCPGraphDataContainer = QCPDataContainer<QCPGraphData>;
class QCPItemStraightLine;
class QCPItemText;
class QCPLayer;
class QTimer;

namespace verstak {

struct TrendPen
{
    QString tag;         ///< key for the history provider, and the readout's name
    QString description; ///< what the tag is (CSV and report series names; optional)
    QString unit;
    QColor color;        ///< invalid = next palette colour
    double lowLimit = std::numeric_limits<double>::quiet_NaN();  ///< dashed line; NaN = none
    double highLimit = std::numeric_limits<double>::quiet_NaN();
    /// A discrete value (a state, a mode) held until the next sample: drawn as steps and
    /// read at the cursor without interpolating between samples.
    bool held = false;
};

class TrendView : public PlotView
{
    Q_OBJECT

public:
    /// Samples of `tag` in [t0, t1], at most `maxPoints` (0 = all), sorted by time.
    using HistoryProvider = std::function<QVector<QPointF>(const QString& tag, double t0, double t1, int maxPoints)>;

    explicit TrendView(QWidget* parent = nullptr);
    ~TrendView() override;

    /// Title, file stem for exports, value-axis label and time-axis label ("simulated time"
    /// if empty). The time axis shows h:mm, with seconds while the view spans under 10 min.
    void setLabels(const QString& id, const QString& title, const QString& valueLabel, const QString& timeLabel = {});
    /// Returns the pen index. Pens are added before data streams in.
    int addPen(const TrendPen& pen);
    void clearPens();
    int penCount() const { return int(pens_.size()); }
    const TrendPen& pen(int index) const { return pens_.at(std::size_t(index)).spec; }
    int penIndex(const QString& tag) const;
    void setLimits(int pen, double low, double high);

    /// Samples kept in memory per pen (older ones are dropped). Default 20000.
    void setCapacity(int samplesPerPen);
    int capacity() const { return capacity_; }
    /// Visible span while following, in seconds of the time axis. Default 600.
    void setTimeWindow(double seconds);
    double timeWindow() const { return window_; }

    /// Thread-safe. Non-finite values are dropped (a gap, never a NaN in the plot); times
    /// must not decrease per pen (older samples than the pen's latest are dropped).
    void append(int pen, double time, double value);
    /// Thread-safe: one value per pen at `time`.
    void appendFrame(double time, const QVector<double>& values);
    /// Drop all data (memory and history cache), e.g. when a run restarts.
    void clearData();

    /// Move pending samples into the pens and replot now (normally the frame timer does it).
    void flushPending();

    void setHistoryProvider(HistoryProvider provider);

    bool isFollowing() const { return following_; }
    void followLatest();
    /// Stop following and show [t0, t1] (history is fetched if it is before memory).
    void showTimeRange(double t0, double t1);

    /// Samples of `pen` held in memory, and the time range they span (NaN when empty).
    int bufferedSamples(int pen) const;
    std::pair<double, double> bufferedTimeRange(int pen) const;
    /// Samples of `pen` taken from the history provider for the current view.
    int historySamples(int pen) const;

    void setCursorTime(double time);
    void hideCursor();
    bool cursorVisible() const { return cursorVisible_; }
    double cursorTime() const { return cursorTime_; }
    /// `pen`'s value at time `t` (memory, else fetched history), linear between samples;
    /// NaN outside the data.
    double valueAt(int pen, double t) const;
    /// The readout text: the cursor time, then "TAG  value unit" per pen.
    QString cursorReadout() const { return readout_; }

    /// Replots done so far (counts frames that actually redrew).
    int replotCount() const { return replots_; }
    /// Time of the last replot in milliseconds (QCustomPlot's own measure).
    double lastReplotMilliseconds() const;

    void resetView() override;
    bool exportCsv(const QString& path, QString* error = nullptr) const override;
    /// The pens' in-memory data as a Figure (what the CSV shows); `withLimits` adds each
    /// pen's limits as dashed two-point series over the data's time span (for reports).
    Figure snapshot(bool withLimits = false) const;

signals:
    void followingChanged(bool following);
    void cursorMoved(double time);

private:
    struct Pen
    {
        TrendPen spec;
        QCPGraph* graph = nullptr;   ///< in-memory samples (bounded)
        QCPGraph* history = nullptr; ///< samples fetched from the provider for the view
        QCPItemStraightLine* lowLine = nullptr;
        QCPItemStraightLine* highLine = nullptr;
        double historyFrom = std::numeric_limits<double>::quiet_NaN();
        double historyTo = std::numeric_limits<double>::quiet_NaN();
        double historySpan = 0;
    };
    struct Pending
    {
        int pen;
        double time;
        double value;
    };

    void createGraphs(Pen& pen, const QSharedPointer<QCPGraphDataContainer>& data);
    void frame();
    void moveAcross();
    void applyFollowRange();
    void fetchHistoryIfNeeded();
    void updateLimitLine(Pen& pen);
    void updateCursor();
    void setFollowing(bool following);
    double latestTime() const;

    std::vector<Pen> pens_;
    int capacity_ = 20000;
    double window_ = 600.0;
    bool following_ = true;
    bool dragging_ = false;
    bool dirty_ = false;
    int replots_ = 0;
    std::size_t nextColour_ = 0;

    mutable QMutex pendingMutex_;
    std::vector<Pending> pending_; ///< guarded by pendingMutex_

    QTimer* frameTimer_ = nullptr;
    HistoryProvider history_;

    QCPLayer* cursorLayer_ = nullptr;
    QCPItemStraightLine* cursorLine_ = nullptr;
    QCPItemText* cursorLabel_ = nullptr;
    bool cursorVisible_ = false;
    double cursorTime_ = std::numeric_limits<double>::quiet_NaN();
    QString readout_;
};

} // namespace verstak
