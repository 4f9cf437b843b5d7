// SPDX-License-Identifier: GPL-3.0-or-later
#include "TrendView.h"

#include "FigureExport.h"

#include <qcustomplot.h>

#include <QMutexLocker>
#include <QTimer>

#include <algorithm>
#include <array>

namespace verstak {

namespace {

constexpr int kFrameMs = 40; // 25 frames per second at most, whatever the producer's rate

// Same categorical palette as PlotView (Tableau 10 order), for pens without a colour.
constexpr std::array<QRgb, 10> kPenPalette = {0x1f77b4, 0xd62728, 0x2ca02c, 0xff7f0e, 0x9467bd,
                                              0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf};
const QColor kCursorColor(0x22, 0x26, 0x2b);

QString hms(double seconds)
{
    const bool negative = seconds < 0;
    const qint64 whole = qint64(std::floor(std::abs(seconds)));
    return QStringLiteral("%1%2:%3:%4")
        .arg(negative ? QStringLiteral("-") : QString())
        .arg(whole / 3600)
        .arg((whole / 60) % 60, 2, 10, QLatin1Char('0'))
        .arg(whole % 60, 2, 10, QLatin1Char('0'));
}

// Linear interpolation in a sorted container (or the earlier sample, for a held value);
// NaN outside [first, last] key.
double interpolate(const QCPGraphDataContainer& data, double t, bool held)
{
    if (data.isEmpty() || t < data.constBegin()->key || t > (data.constEnd() - 1)->key)
        return std::numeric_limits<double>::quiet_NaN();
    auto after = data.findBegin(t, false); // first key >= t
    if (after == data.constEnd())
        return std::numeric_limits<double>::quiet_NaN();
    if (after->key == t || after == data.constBegin())
        return after->value;
    auto before = after - 1;
    if (held)
        return before->value;
    const double span = after->key - before->key;
    return span > 0 ? before->value + (after->value - before->value) * (t - before->key) / span : after->value;
}

// Hours and minutes of the time axis, with seconds while the view spans under ten minutes
// (a one-minute plasma run would show no tick otherwise); few ticks, so narrow charts stay
// readable.
void setTimeFormat(QCPAxis* axis)
{
    if (auto ticker = qSharedPointerDynamicCast<QCPAxisTickerTime>(axis->ticker()))
        ticker->setTimeFormat(axis->range().size() < 600 ? QStringLiteral("%h:%m:%s") : QStringLiteral("%h:%m"));
}

void useTimeTicker(QCPAxis* axis)
{
    auto ticker = QSharedPointer<QCPAxisTickerTime>::create();
    ticker->setTickCount(3);
    axis->setTicker(ticker);
    setTimeFormat(axis);
}

} // namespace

TrendView::TrendView(QWidget* parent) : PlotView(parent)
{
    QCustomPlot* plot = customPlot();
    useTimeTicker(plot->xAxis);
    connect(plot->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this,
            [axis = plot->xAxis] { setTimeFormat(axis); });
    plot->xAxis->setLabel(tr("simulated time"));
    // Streaming redraws the data often; cached tick labels and no antialiasing while the
    // user drags keep a frame cheap.
    plot->setNoAntialiasingOnDrag(true);
    plot->legend->setVisible(false); // shown with the first pen

    plot->addLayer(QStringLiteral("cursor"), plot->layer(QStringLiteral("legend")), QCustomPlot::limAbove);
    cursorLayer_ = plot->layer(QStringLiteral("cursor"));
    cursorLayer_->setMode(QCPLayer::lmBuffered); // moving the cursor does not redraw the data
    cursorLine_ = new QCPItemStraightLine(plot);
    cursorLine_->setLayer(cursorLayer_);
    cursorLine_->setPen(QPen(kCursorColor, 1, Qt::DotLine));
    cursorLine_->setVisible(false);
    cursorLabel_ = new QCPItemText(plot);
    cursorLabel_->setLayer(cursorLayer_);
    cursorLabel_->setClipToAxisRect(false);
    cursorLabel_->position->setType(QCPItemPosition::ptAxisRectRatio);
    cursorLabel_->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
    cursorLabel_->setTextAlignment(Qt::AlignLeft);
    cursorLabel_->setPadding(QMargins(6, 4, 6, 4));
    cursorLabel_->setBrush(QColor(255, 255, 255, 235));
    cursorLabel_->setPen(QPen(QColor(0x9a, 0xa1, 0xa9), 1));
    QFont font(QStringLiteral("DejaVu Sans Mono"));
    font.setPixelSize(11);
    cursorLabel_->setFont(font);
    cursorLabel_->setVisible(false);

    // A drag or a wheel zoom means the user looks somewhere else: stop following.
    connect(plot, &QCustomPlot::mousePress, this, [this](QMouseEvent*) { dragging_ = true; });
    connect(plot, &QCustomPlot::mouseRelease, this, [this](QMouseEvent*) { dragging_ = false; });
    connect(plot, &QCustomPlot::mouseWheel, this, [this](QWheelEvent*) { setFollowing(false); });
    connect(plot->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this, [this] {
        if (dragging_)
            setFollowing(false);
        dirty_ = true; // the history cache may need the new span
    });
    connect(plot, &QCustomPlot::mouseMove, this, [this](QMouseEvent* event) {
        QCustomPlot* canvas = customPlot();
        if (event->buttons() != Qt::NoButton || !canvas->axisRect()->rect().contains(event->position().toPoint()))
            return;
        setCursorTime(canvas->xAxis->pixelToCoord(event->position().x()));
    });
    connect(plot, &QCustomPlot::afterReplot, this, [this] { ++replots_; });

    frameTimer_ = new QTimer(this);
    frameTimer_->setInterval(kFrameMs);
    connect(frameTimer_, &QTimer::timeout, this, &TrendView::frame);
    frameTimer_->start();
}

TrendView::~TrendView() = default;

void TrendView::setLabels(const QString& id, const QString& title, const QString& valueLabel, const QString& timeLabel)
{
    // PlotView builds the title and axes from a Figure; it drops the plottables, so the
    // pens' graphs are made again around their (shared) data.
    std::vector<QSharedPointer<QCPGraphDataContainer>> data;
    for (Pen& pen : pens_)
        data.push_back(pen.graph->data());
    Figure labels;
    labels.id = id.toStdString();
    labels.title = title.toStdString();
    labels.xLabel = (timeLabel.isEmpty() ? tr("simulated time") : timeLabel).toStdString();
    labels.yLabel = valueLabel.toStdString();
    setFigure(labels);
    useTimeTicker(customPlot()->xAxis);
    for (std::size_t i = 0; i < pens_.size(); ++i)
        createGraphs(pens_[i], data[i]);
    customPlot()->legend->setVisible(!pens_.empty());
    dirty_ = true;
}

void TrendView::createGraphs(Pen& pen, const QSharedPointer<QCPGraphDataContainer>& data)
{
    QCustomPlot* plot = customPlot();
    QPen line(pen.spec.color, 1.6);
    line.setJoinStyle(Qt::RoundJoin);
    pen.graph = plot->addGraph();
    pen.graph->setData(data);
    pen.graph->setPen(line);
    pen.graph->setAdaptiveSampling(true);
    pen.graph->setSelectable(QCP::stNone);
    // The legend names the tag only (charts are small); the description is for reports.
    pen.graph->setName(pen.spec.tag);
    pen.history = plot->addGraph();
    pen.history->setPen(line);
    pen.history->setAdaptiveSampling(true);
    pen.history->setSelectable(QCP::stNone);
    pen.history->removeFromLegend();
    if (pen.spec.held) {
        pen.graph->setLineStyle(QCPGraph::lsStepLeft);
        pen.history->setLineStyle(QCPGraph::lsStepLeft);
    }
    pen.historyFrom = pen.historyTo = std::numeric_limits<double>::quiet_NaN();
}

int TrendView::addPen(const TrendPen& spec)
{
    Pen pen;
    pen.spec = spec;
    if (!pen.spec.color.isValid())
        pen.spec.color = QColor(kPenPalette[nextColour_++ % kPenPalette.size()]);
    createGraphs(pen, QSharedPointer<QCPGraphDataContainer>::create());
    customPlot()->legend->setVisible(true);
    pens_.push_back(pen);
    updateLimitLine(pens_.back());
    dirty_ = true;
    return int(pens_.size()) - 1;
}

void TrendView::clearPens()
{
    {
        QMutexLocker lock(&pendingMutex_);
        pending_.clear();
    }
    QCustomPlot* plot = customPlot();
    for (Pen& pen : pens_) {
        plot->removeGraph(pen.graph);
        plot->removeGraph(pen.history);
        if (pen.lowLine)
            plot->removeItem(pen.lowLine);
        if (pen.highLine)
            plot->removeItem(pen.highLine);
    }
    pens_.clear();
    plot->legend->setVisible(false);
    nextColour_ = 0;
    hideCursor();
    dirty_ = true;
}

int TrendView::penIndex(const QString& tag) const
{
    for (std::size_t i = 0; i < pens_.size(); ++i)
        if (pens_[i].spec.tag == tag)
            return int(i);
    return -1;
}

void TrendView::setLimits(int index, double low, double high)
{
    Pen& pen = pens_.at(std::size_t(index));
    pen.spec.lowLimit = low;
    pen.spec.highLimit = high;
    updateLimitLine(pen);
    dirty_ = true;
}

void TrendView::updateLimitLine(Pen& pen)
{
    QCustomPlot* plot = customPlot();
    auto place = [&](QCPItemStraightLine*& line, double value) {
        if (!std::isfinite(value)) {
            if (line)
                plot->removeItem(line);
            line = nullptr;
            return;
        }
        if (!line) {
            line = new QCPItemStraightLine(plot);
            QPen dashed(pen.spec.color, 1.2);
            dashed.setDashPattern({6.0, 4.0});
            line->setPen(dashed);
            line->setSelectable(false);
        }
        // Horizontal line through (0, value) and (1, value) in plot coordinates.
        line->point1->setCoords(0, value);
        line->point2->setCoords(1, value);
    };
    place(pen.lowLine, pen.spec.lowLimit);
    place(pen.highLine, pen.spec.highLimit);
}

void TrendView::setCapacity(int samplesPerPen)
{
    capacity_ = std::max(2, samplesPerPen);
    dirty_ = true;
}

void TrendView::setTimeWindow(double seconds)
{
    if (seconds > 0 && std::isfinite(seconds))
        window_ = seconds;
    dirty_ = true;
}

void TrendView::append(int pen, double time, double value)
{
    if (!std::isfinite(time) || !std::isfinite(value) || pen < 0)
        return;
    QMutexLocker lock(&pendingMutex_);
    pending_.push_back({pen, time, value});
}

void TrendView::appendFrame(double time, const QVector<double>& values)
{
    if (!std::isfinite(time))
        return;
    QMutexLocker lock(&pendingMutex_);
    for (int i = 0; i < values.size(); ++i)
        if (std::isfinite(values[i]))
            pending_.push_back({i, time, values[i]});
}

void TrendView::clearData()
{
    {
        QMutexLocker lock(&pendingMutex_);
        pending_.clear();
    }
    for (Pen& pen : pens_) {
        pen.graph->data()->clear();
        pen.history->data()->clear();
        pen.historyFrom = pen.historyTo = std::numeric_limits<double>::quiet_NaN();
    }
    hideCursor();
    dirty_ = true;
}

void TrendView::setHistoryProvider(HistoryProvider provider)
{
    history_ = std::move(provider);
    dirty_ = true;
}

void TrendView::moveAcross()
{
    std::vector<Pending> batch;
    {
        // Only a swap under the lock: the producer never waits for the plot.
        QMutexLocker lock(&pendingMutex_);
        batch.swap(pending_);
    }
    if (batch.empty())
        return;
    for (const Pending& sample : batch) {
        if (sample.pen >= int(pens_.size()))
            continue;
        QCPGraphDataContainer& data = *pens_[std::size_t(sample.pen)].graph->data();
        if (!data.isEmpty() && sample.time < (data.constEnd() - 1)->key)
            continue; // out of order: keep the container sorted by appending only
        data.add(QCPGraphData(sample.time, sample.value));
    }
    for (Pen& pen : pens_) {
        QCPGraphDataContainer& data = *pen.graph->data();
        if (data.size() > capacity_)
            data.removeBefore((data.constBegin() + (data.size() - capacity_))->key);
    }
    dirty_ = true;
}

double TrendView::latestTime() const
{
    double latest = std::numeric_limits<double>::quiet_NaN();
    for (const Pen& pen : pens_) {
        const QCPGraphDataContainer& data = *pen.graph->data();
        if (!data.isEmpty())
            latest = std::isnan(latest) ? (data.constEnd() - 1)->key : std::max(latest, (data.constEnd() - 1)->key);
    }
    return latest;
}

void TrendView::applyFollowRange()
{
    QCustomPlot* plot = customPlot();
    // The last window of data; while there is less than a window, all of it (the axis
    // grows with the run instead of showing mostly empty time).
    const double latest = latestTime();
    double earliest = latest;
    for (const Pen& pen : pens_)
        if (!pen.graph->data()->isEmpty())
            earliest = std::min(earliest, pen.graph->data()->constBegin()->key);
    QCPRange x(0, window_);
    if (!std::isnan(latest))
        x = latest > earliest ? QCPRange(std::max(earliest, latest - window_), latest) : QCPRange(latest - window_, latest);
    bool found = false;
    QCPRange y;
    auto include = [&](double value) {
        if (!std::isfinite(value))
            return;
        if (!found) {
            y = QCPRange(value, value);
            found = true;
        } else {
            y.expand(value);
        }
    };
    for (const Pen& pen : pens_) {
        bool foundRange = false;
        const QCPRange values = pen.graph->getValueRange(foundRange, QCP::sdBoth, x);
        if (foundRange) {
            include(values.lower);
            include(values.upper);
        }
        include(pen.spec.lowLimit);
        include(pen.spec.highLimit);
    }
    if (!found)
        y = QCPRange(0, 1);
    if (y.size() <= 0) {
        const double half = y.lower == 0 ? 0.5 : std::abs(y.lower) * 0.05;
        y = QCPRange(y.lower - half, y.upper + half);
    }
    const double margin = y.size() * 0.06;
    const QSignalBlocker blockX(plot->xAxis); // not a user change: the follow flag stays
    plot->xAxis->setRange(x);
    plot->yAxis->setRange(y.lower - margin, y.upper + margin);
}

void TrendView::fetchHistoryIfNeeded()
{
    if (!history_)
        return;
    QCustomPlot* plot = customPlot();
    const QCPRange view = plot->xAxis->range();
    const int maxPoints = std::max(200, 2 * plot->axisRect()->width());
    for (Pen& pen : pens_) {
        const QCPGraphDataContainer& memory = *pen.graph->data();
        const double memoryStart = memory.isEmpty() ? view.upper : memory.constBegin()->key;
        if (view.lower >= memoryStart) {
            continue; // everything visible is in memory; keep the cache for panning back
        }
        const double to = std::min(view.upper, memoryStart);
        // Cached if the fetched span covers what is visible at about this zoom level.
        const bool covered = !std::isnan(pen.historyFrom) && pen.historyFrom <= view.lower && pen.historyTo >= to &&
                             pen.historySpan <= 3 * view.size() && pen.historySpan >= view.size() / 3;
        if (covered)
            continue;
        // Fetch a bit more than visible so small pans stay in the cache.
        const double from = view.lower - 0.5 * view.size();
        const QVector<QPointF> points = history_(pen.spec.tag, from, to, maxPoints);
        QVector<QCPGraphData> data;
        data.reserve(points.size());
        for (const QPointF& p : points)
            if (std::isfinite(p.x()) && std::isfinite(p.y()) && p.x() < memoryStart)
                data.append(QCPGraphData(p.x(), p.y()));
        pen.history->data()->set(data, false);
        pen.historyFrom = from;
        pen.historyTo = to;
        pen.historySpan = view.size();
    }
}

void TrendView::frame()
{
    moveAcross();
    // A hidden chart (another tab) keeps its data and redraws when it is shown again.
    if (!dirty_ || !isVisible())
        return;
    dirty_ = false;
    if (following_)
        applyFollowRange();
    else
        fetchHistoryIfNeeded();
    updateCursor();
    customPlot()->replot(QCustomPlot::rpQueuedReplot);
}

void TrendView::flushPending()
{
    dirty_ = true;
    frame();
}

void TrendView::setFollowing(bool following)
{
    if (following_ == following)
        return;
    following_ = following;
    dirty_ = true;
    emit followingChanged(following);
}

void TrendView::followLatest() { setFollowing(true); }

void TrendView::showTimeRange(double t0, double t1)
{
    if (!(t1 > t0) || !std::isfinite(t0) || !std::isfinite(t1))
        return;
    setFollowing(false);
    customPlot()->xAxis->setRange(t0, t1);
    dirty_ = true;
    frame();
}

void TrendView::resetView()
{
    setFollowing(true);
    dirty_ = true;
    frame();
}

int TrendView::bufferedSamples(int pen) const { return pens_.at(std::size_t(pen)).graph->data()->size(); }

std::pair<double, double> TrendView::bufferedTimeRange(int pen) const
{
    const QCPGraphDataContainer& data = *pens_.at(std::size_t(pen)).graph->data();
    if (data.isEmpty())
        return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    return {data.constBegin()->key, (data.constEnd() - 1)->key};
}

int TrendView::historySamples(int pen) const { return pens_.at(std::size_t(pen)).history->data()->size(); }

double TrendView::valueAt(int index, double t) const
{
    const Pen& pen = pens_.at(std::size_t(index));
    const double inMemory = interpolate(*pen.graph->data(), t, pen.spec.held);
    return std::isnan(inMemory) ? interpolate(*pen.history->data(), t, pen.spec.held) : inMemory;
}

void TrendView::setCursorTime(double time)
{
    if (!std::isfinite(time))
        return;
    cursorTime_ = time;
    cursorVisible_ = true;
    updateCursor();
    cursorLayer_->replot();
    emit cursorMoved(time);
}

void TrendView::hideCursor()
{
    cursorVisible_ = false;
    readout_.clear();
    cursorLine_->setVisible(false);
    cursorLabel_->setVisible(false);
    cursorLayer_->replot();
}

void TrendView::updateCursor()
{
    if (!cursorVisible_)
        return;
    QStringList lines{QStringLiteral("t = %1").arg(hms(cursorTime_))};
    for (int i = 0; i < penCount(); ++i) {
        const double value = valueAt(i, cursorTime_);
        const QString text = std::isnan(value) ? QStringLiteral("—") : QString::fromStdString(formatNumber(value, 5));
        lines << QStringLiteral("%1  %2 %3").arg(pens_[std::size_t(i)].spec.tag, -10).arg(text, pens_[std::size_t(i)].spec.unit).trimmed();
    }
    readout_ = lines.join(QLatin1Char('\n'));
    cursorLine_->point1->setCoords(cursorTime_, 0);
    cursorLine_->point2->setCoords(cursorTime_, 1);
    cursorLine_->setVisible(true);
    cursorLabel_->setText(readout_);
    // Beside the line, on the side with more room.
    const QCPRange x = customPlot()->xAxis->range();
    const double ratio = x.size() > 0 ? (cursorTime_ - x.lower) / x.size() : 0.5;
    cursorLabel_->setPositionAlignment(ratio < 0.6 ? Qt::AlignLeft | Qt::AlignTop : Qt::AlignRight | Qt::AlignTop);
    cursorLabel_->position->setCoords(ratio < 0.6 ? ratio + 0.01 : ratio - 0.01, 0.02);
    cursorLabel_->setVisible(true);
}

double TrendView::lastReplotMilliseconds() const { return customPlot()->replotTime(false); }

Figure TrendView::snapshot(bool withLimits) const
{
    Figure figure = this->figure();
    figure.series.clear();
    if (figure.id.empty())
        figure.id = "trend";
    figure.xLabel = tr("time, s").toStdString();
    for (const Pen& pen : pens_) {
        Series series;
        QString name = pen.spec.tag;
        if (!pen.spec.description.isEmpty())
            name += QLatin1Char(' ') + pen.spec.description;
        if (!pen.spec.unit.isEmpty())
            name += QStringLiteral(", ") + pen.spec.unit;
        series.name = name.toStdString();
        for (auto it = pen.graph->data()->constBegin(); it != pen.graph->data()->constEnd(); ++it) {
            series.x.push_back(it->key);
            series.y.push_back(it->value);
        }
        figure.series.push_back(std::move(series));
    }
    if (!withLimits)
        return figure;
    double t0 = std::numeric_limits<double>::infinity();
    double t1 = -t0;
    for (const Series& series : figure.series) {
        if (!series.x.empty()) {
            t0 = std::min(t0, series.x.front());
            t1 = std::max(t1, series.x.back());
        }
    }
    if (!(t1 > t0))
        return figure;
    for (const Pen& pen : pens_) {
        for (const auto& [limit, side] : {std::pair{pen.spec.lowLimit, tr("low limit")}, std::pair{pen.spec.highLimit, tr("high limit")}}) {
            if (!std::isfinite(limit))
                continue;
            Series line;
            line.name = QStringLiteral("%1 %2").arg(pen.spec.tag, side).toStdString();
            line.x = {t0, t1};
            line.y = {limit, limit};
            line.color = pen.spec.color.name().toStdString();
            line.dashed = true;
            figure.series.push_back(std::move(line));
        }
    }
    return figure;
}

bool TrendView::exportCsv(const QString& path, QString* error) const { return writeFigureCsv(snapshot(), path, error); }

} // namespace verstak
