// SPDX-License-Identifier: GPL-3.0-or-later
#include "GanttView.h"

#include "FigureExport.h"
#include "PaintExport.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QContextMenuEvent>
#include <QFontMetricsF>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace verstak {

namespace {

const QColor kTextColor(0x22, 0x26, 0x2b);
const QColor kAxisColor(0x5f, 0x66, 0x6e);
const QColor kGridColor(0xe4, 0xe7, 0xeb);
const QColor kStripeColor(0xf5, 0xf6, 0xf8);
const QColor kBottleneckColor(0xff, 0xe9, 0xb0);
const QColor kBottleneckEdge(0xc8, 0x8a, 0x00);

constexpr double kMargin = 8.0;
constexpr double kLegendHeight = 22.0;
constexpr double kTitleHeight = 22.0;
constexpr double kPanelGap = 10.0;
constexpr double kAxisHeight = 40.0;   // tick labels and the axis title
constexpr double kMinRowHeight = 4.0;
constexpr double kMaxRowHeight = 26.0;
constexpr double kReadableRowHeight = 18.0;
constexpr double kHitSlackPx = 3.0;    // thin bars (robot moves) stay hoverable

QColor blend(const QColor& colour, const QColor& with, double amount)
{
    return QColor::fromRgbF(float(colour.redF() * (1 - amount) + with.redF() * amount),
                            float(colour.greenF() * (1 - amount) + with.greenF() * amount),
                            float(colour.blueF() * (1 - amount) + with.blueF() * amount));
}

bool isDark(const QColor& colour)
{
    return 0.299 * colour.redF() + 0.587 * colour.greenF() + 0.114 * colour.blueF() < 0.6;
}

/// The rows' font size: as large as fits the row, at most the labels' 12 px.
int rowFontPixels(double rowHeight) { return static_cast<int>(std::clamp(rowHeight * 0.62, 6.0, 12.0)); }

QString number(double value) { return QString::fromStdString(formatNumber(value, 6)); }

QString percentText(double share) { return QString::number(100.0 * share, 'f', 1) + QStringLiteral(" %"); }

/// A tick step of 1, 2 or 5 × 10^k giving at most `maxTicks` ticks over `span`.
double tickStep(double span, double maxTicks)
{
    const double raw = span / std::max(maxTicks, 1.0);
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    for (const double factor : {1.0, 2.0, 5.0, 10.0})
        if (factor * magnitude >= raw)
            return factor * magnitude;
    return 10.0 * magnitude;
}

} // namespace

double ganttHorizon(const GanttChart& chart)
{
    if (chart.horizon > 0.0)
        return chart.horizon;
    double latest = 0.0;
    for (const GanttBar& bar : chart.bars)
        latest = std::max(latest, bar.end);
    return latest;
}

std::vector<double> ganttUtilisation(const GanttChart& chart)
{
    const double horizon = ganttHorizon(chart);
    std::vector<std::vector<std::pair<double, double>>> intervals(static_cast<std::size_t>(chart.rows.size()));
    for (const GanttBar& bar : chart.bars)
        if (bar.busy && bar.row >= 0 && bar.row < chart.rows.size())
            intervals[static_cast<std::size_t>(bar.row)].emplace_back(std::max(bar.start, 0.0), std::min(bar.end, horizon));
    std::vector<double> shares;
    shares.reserve(intervals.size());
    for (auto& row : intervals)
    {
        std::sort(row.begin(), row.end());
        double covered = 0.0;
        double reach = 0.0; // end of the merged stretch so far
        for (const auto& [start, end] : row)
        {
            const double from = std::max(start, reach);
            if (end > from)
            {
                covered += end - from;
                reach = end;
            }
        }
        shares.push_back(horizon > 0.0 ? covered / horizon : 0.0);
    }
    return shares;
}

int ganttBottleneck(const GanttChart& chart)
{
    const std::vector<double> shares = ganttUtilisation(chart);
    int best = -1;
    for (std::size_t r = 0; r < shares.size(); ++r)
        if (shares[r] > 0.0 && (best < 0 || shares[r] > shares[static_cast<std::size_t>(best)]))
            best = static_cast<int>(r);
    return best;
}

// ---- geometry --------------------------------------------------------------------------

struct GanttView::Geometry
{
    struct Panel
    {
        QRectF title;
        QRectF plot;       ///< the bars' area
        double rowHeight = 0.0;
        double labelLeft = 0.0;
    };
    QRectF legend;
    std::vector<Panel> panels;
    double axisTop = 0.0;
    double plotLeft = 0.0;
    double plotWidth = 1.0;
    double t0 = 0.0;
    double t1 = 1.0;
    double x(double t) const { return plotLeft + (t - t0) / (t1 - t0) * plotWidth; }
    double time(double px) const { return t0 + (px - plotLeft) / plotWidth * (t1 - t0); }
};

GanttView::Geometry GanttView::geometry(QSizeF size) const
{
    Geometry g;
    g.t0 = t0_;
    g.t1 = t1_;
    const double panels = static_cast<double>(std::max<std::size_t>(charts_.size(), 1));
    double rows = 0.0;
    for (const GanttChart& chart : charts_)
        rows += std::max<qsizetype>(chart.rows.size(), 1);
    const double available = size.height() - 2 * kMargin - kLegendHeight - kAxisHeight - panels * kTitleHeight -
                             (panels - 1) * kPanelGap;
    const double rowHeight = std::clamp(available / std::max(rows, 1.0), kMinRowHeight, kMaxRowHeight);
    // The label column fits the longest row label and a utilisation in the rows' font.
    const QFontMetricsF labels(plotFont(rowFontPixels(rowHeight)));
    const QFontMetricsF bold(plotFont(rowFontPixels(rowHeight), QFont::DemiBold));
    double labelWidth = 40.0;
    for (const GanttChart& chart : charts_)
        for (const QString& row : chart.rows)
            labelWidth = std::max(labelWidth, bold.horizontalAdvance(row));
    labelWidth += labels.horizontalAdvance(QStringLiteral("100.0 %")) + 24.0;

    g.legend = QRectF(kMargin, kMargin, size.width() - 2 * kMargin, kLegendHeight);
    g.plotLeft = kMargin + labelWidth;
    g.plotWidth = std::max(size.width() - g.plotLeft - kMargin - 4.0, 10.0);
    double top = g.legend.bottom();
    for (const GanttChart& chart : charts_)
    {
        Geometry::Panel panel;
        panel.title = QRectF(kMargin, top, size.width() - 2 * kMargin, kTitleHeight);
        panel.rowHeight = rowHeight;
        panel.labelLeft = kMargin;
        panel.plot = QRectF(g.plotLeft, panel.title.bottom(), g.plotWidth,
                            rowHeight * static_cast<double>(std::max<qsizetype>(chart.rows.size(), 1)));
        g.panels.push_back(panel);
        top = panel.plot.bottom() + kPanelGap;
    }
    g.axisTop = g.panels.empty() ? top : g.panels.back().plot.bottom();
    return g;
}

QSize GanttView::naturalSize(int width) const
{
    int rows = 0;
    for (const GanttChart& chart : charts_)
        rows += std::max<int>(static_cast<int>(chart.rows.size()), 1);
    const double panels = static_cast<double>(std::max<std::size_t>(charts_.size(), 1));
    const double height = 2 * kMargin + kLegendHeight + kAxisHeight + panels * kTitleHeight +
                          (panels - 1) * kPanelGap + rows * kReadableRowHeight;
    return {width, static_cast<int>(std::ceil(height))};
}

QSize GanttView::sizeHint() const { return naturalSize(900); }

QSize GanttView::minimumSizeHint() const { return {360, 200}; }

// ---- data ------------------------------------------------------------------------------

GanttView::GanttView(QWidget* parent)
    : QWidget(parent), timeLabel_(tr("time, s")), waitingLabel_(tr("waiting"))
{
    setMouseTracking(true);
    setFocusPolicy(Qt::WheelFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    auto* copy = new QAction(tr("Copy image to clipboard"), this);
    copy->setShortcut(QKeySequence::Copy);
    copy->setShortcutContext(Qt::WidgetShortcut);
    connect(copy, &QAction::triggered, this, &GanttView::copyImageToClipboard);
    addAction(copy);
}

GanttView::~GanttView() = default;

void GanttView::setCategories(std::vector<GanttCategory> categories)
{
    categories_ = std::move(categories);
    update();
}

void GanttView::setCharts(std::vector<GanttChart> charts)
{
    for (const GanttChart& chart : charts)
    {
        if (!std::isfinite(chart.horizon))
            throw std::invalid_argument("chart '" + chart.title.toStdString() + "': the horizon is not finite");
        for (std::size_t i = 0; i < chart.bars.size(); ++i)
        {
            const GanttBar& bar = chart.bars[i];
            auto fail = [&](const std::string& why) {
                throw std::invalid_argument("chart '" + chart.title.toStdString() + "', bar " + std::to_string(i) +
                                            ": " + why);
            };
            if (!std::isfinite(bar.start) || !std::isfinite(bar.end))
                fail("start or end is not finite");
            if (bar.end < bar.start)
                fail("ends (" + formatNumber(bar.end) + ") before it starts (" + formatNumber(bar.start) + ")");
            if (bar.row < 0 || bar.row >= chart.rows.size())
                fail("row " + std::to_string(bar.row) + " does not exist (" + std::to_string(chart.rows.size()) +
                     " rows)");
            if (bar.category < 0 || bar.category >= static_cast<int>(categories_.size()))
                fail("category " + std::to_string(bar.category) + " does not exist (" +
                     std::to_string(categories_.size()) + " categories)");
        }
    }
    charts_ = std::move(charts);
    utilisation_.clear();
    bottleneck_.clear();
    for (const GanttChart& chart : charts_)
    {
        utilisation_.push_back(ganttUtilisation(chart));
        bottleneck_.push_back(ganttBottleneck(chart));
    }
    setHover(-1, -1, {});
    resetView();
    updateGeometry();
}

void GanttView::clear()
{
    setCharts({});
}

void GanttView::setTimeLabel(const QString& label)
{
    timeLabel_ = label;
    update();
}

void GanttView::setWaitingLabel(const QString& label)
{
    waitingLabel_ = label;
    update();
}

void GanttView::setPlaceholderText(const QString& text)
{
    placeholder_ = text;
    update();
}

void GanttView::setTimeRange(double from, double to)
{
    if (!std::isfinite(from) || !std::isfinite(to) || !(to > from))
        return;
    if (from == t0_ && to == t1_)
        return;
    t0_ = from;
    t1_ = to;
    update();
    emit timeRangeChanged(t0_, t1_);
}

void GanttView::resetView()
{
    double from = 0.0;
    double to = 0.0;
    for (const GanttChart& chart : charts_)
    {
        to = std::max(to, ganttHorizon(chart));
        for (const GanttBar& bar : chart.bars)
        {
            from = std::min(from, bar.start);
            to = std::max(to, bar.end);
        }
    }
    if (!(to > from))
        to = from + 1.0;
    setTimeRange(from, to + 0.01 * (to - from)); // the last bar and the horizon line stay inside the frame
}

// ---- hit testing and hover ---------------------------------------------------------------

std::pair<int, int> GanttView::barAt(QPointF position) const
{
    const Geometry g = geometry(size());
    for (std::size_t c = 0; c < charts_.size(); ++c)
    {
        const Geometry::Panel& panel = g.panels[c];
        if (position.y() < panel.plot.top() || position.y() >= panel.plot.bottom() ||
            position.x() < panel.plot.left() - kHitSlackPx || position.x() > panel.plot.right() + kHitSlackPx)
            continue;
        const int row = static_cast<int>((position.y() - panel.plot.top()) / panel.rowHeight);
        int found = -1;
        double foundDistance = kHitSlackPx;
        bool foundBusy = false;
        const auto& bars = charts_[c].bars;
        for (std::size_t i = 0; i < bars.size(); ++i)
        {
            if (bars[i].row != row)
                continue;
            const double left = g.x(bars[i].start);
            const double right = g.x(bars[i].end);
            const double distance = position.x() < left ? left - position.x() : position.x() > right ? position.x() - right : 0.0;
            // Busy bars win over waits drawn under them; then the nearest.
            const bool better = found < 0 || (bars[i].busy && !foundBusy) ||
                                (bars[i].busy == foundBusy && distance < foundDistance);
            if (distance <= kHitSlackPx && better)
            {
                found = static_cast<int>(i);
                foundDistance = distance;
                foundBusy = bars[i].busy;
            }
        }
        return found >= 0 ? std::pair{static_cast<int>(c), found} : std::pair{-1, -1};
    }
    return {-1, -1};
}

QPointF GanttView::barCentre(int chart, int bar) const
{
    if (chart < 0 || chart >= static_cast<int>(charts_.size()) || bar < 0 ||
        bar >= static_cast<int>(charts_[static_cast<std::size_t>(chart)].bars.size()))
        return {};
    const Geometry g = geometry(size());
    const GanttBar& b = charts_[static_cast<std::size_t>(chart)].bars[static_cast<std::size_t>(bar)];
    const Geometry::Panel& panel = g.panels[static_cast<std::size_t>(chart)];
    return {(g.x(b.start) + g.x(b.end)) / 2.0, panel.plot.top() + (b.row + 0.5) * panel.rowHeight};
}

void GanttView::setHover(int chart, int bar, QPointF position)
{
    hoverPosition_ = position;
    if (chart == hoverChart_ && bar == hoverBar_)
    {
        if (chart >= 0)
            update();
        return;
    }
    hoverChart_ = chart;
    hoverBar_ = bar;
    hoverText_.clear();
    if (chart >= 0)
    {
        const GanttChart& c = charts_[static_cast<std::size_t>(chart)];
        const GanttBar& b = c.bars[static_cast<std::size_t>(bar)];
        hoverText_ = (b.tooltip.isEmpty() ? b.label : b.tooltip) + QLatin1Char('\n') +
                     c.rows[b.row] + QStringLiteral(" — ") + c.title + QLatin1Char('\n') +
                     tr("%1 … %2 s (%3 s)").arg(number(b.start), number(b.end), number(b.end - b.start));
    }
    update();
    emit barHovered(chart, bar);
}

void GanttView::updateHover(QPointF position)
{
    const auto [chart, bar] = barAt(position);
    setHover(chart, bar, position);
}

// ---- painting --------------------------------------------------------------------------

void GanttView::paint(QPainter& painter, QSizeF size, bool interactive) const
{
    painter.fillRect(QRectF(QPointF(0, 0), size), Qt::white);
    painter.setRenderHint(QPainter::Antialiasing, false);
    if (charts_.empty())
    {
        painter.setFont(plotFont(13));
        painter.setPen(kAxisColor);
        painter.drawText(QRectF(QPointF(0, 0), size), Qt::AlignCenter | Qt::TextWordWrap, placeholder_);
        return;
    }
    const Geometry g = geometry(size);
    const QFont labelFont = plotFont(12);
    const QFont boldFont = plotFont(12, QFont::DemiBold);
    const QFont titleFont = plotFont(13, QFont::DemiBold);
    const QFont smallFont = plotFont(11);

    // Legend: categories, waiting bars, the bottleneck row.
    {
        painter.setFont(labelFont);
        const QFontMetricsF metrics(labelFont);
        double x = g.legend.left();
        const double y = g.legend.center().y();
        auto entry = [&](const QString& text, auto&& drawSwatch) {
            drawSwatch(QRectF(x, y - 5, 16, 10));
            x += 21;
            painter.setPen(kTextColor);
            painter.drawText(QRectF(x, g.legend.top(), metrics.horizontalAdvance(text) + 2, g.legend.height()),
                             Qt::AlignLeft | Qt::AlignVCenter, text);
            x += metrics.horizontalAdvance(text) + 16;
        };
        for (const GanttCategory& category : categories_)
            entry(category.name, [&](QRectF r) {
                painter.setPen(QPen(category.colour.darker(130), 1));
                painter.setBrush(category.colour);
                painter.drawRect(r);
            });
        entry(waitingLabel_, [&](QRectF r) {
            painter.setPen(QPen(kAxisColor, 1));
            painter.setBrush(blend(kAxisColor, Qt::white, 0.65));
            painter.drawRect(r.adjusted(0, 3, 0, -3));
        });
        entry(tr("bottleneck (highest utilisation)"), [&](QRectF r) {
            painter.setPen(QPen(kBottleneckEdge, 1));
            painter.setBrush(kBottleneckColor);
            painter.drawRect(r);
        });
    }

    const double span = g.t1 - g.t0;
    const double step = tickStep(span, g.plotWidth / 90.0);
    const double firstTick = std::ceil(g.t0 / step) * step;

    for (std::size_t c = 0; c < charts_.size(); ++c)
    {
        const GanttChart& chart = charts_[c];
        const Geometry::Panel& panel = g.panels[c];
        const std::vector<double>& shares = utilisation_[c];
        const int bottleneck = bottleneck_[c];

        painter.setFont(titleFont);
        painter.setPen(kTextColor);
        QString title = chart.title;
        if (bottleneck >= 0)
            title += tr(" — bottleneck: %1 (%2)").arg(chart.rows[bottleneck], percentText(shares[static_cast<std::size_t>(bottleneck)]));
        const QRectF titleRect = panel.title.adjusted(0, 0, 0, -3);
        painter.drawText(titleRect, Qt::AlignLeft | Qt::AlignBottom,
                         QFontMetricsF(titleFont).elidedText(title, Qt::ElideRight, titleRect.width()));

        // Row backgrounds, labels and utilisation.
        const int rowFontPx = rowFontPixels(panel.rowHeight);
        const QFont rowFont = plotFont(rowFontPx);
        const QFont rowBold = plotFont(rowFontPx, QFont::DemiBold);
        for (int r = 0; r < chart.rows.size(); ++r)
        {
            const QRectF rowRect(panel.labelLeft, panel.plot.top() + r * panel.rowHeight,
                                 panel.plot.right() - panel.labelLeft, panel.rowHeight);
            if (r == bottleneck)
                painter.fillRect(rowRect, kBottleneckColor);
            else if (r % 2 == 1)
                painter.fillRect(rowRect, kStripeColor);
            const QRectF labelRect(panel.labelLeft + 4, rowRect.top(), panel.plot.left() - panel.labelLeft - 10,
                                   rowRect.height());
            painter.setPen(kTextColor);
            painter.setFont(r == bottleneck ? rowBold : rowFont);
            painter.drawText(labelRect, Qt::AlignLeft | Qt::AlignVCenter, chart.rows[r]);
            painter.setPen(r == bottleneck ? kBottleneckEdge.darker(140) : kAxisColor);
            painter.drawText(labelRect, Qt::AlignRight | Qt::AlignVCenter, percentText(shares[static_cast<std::size_t>(r)]));
        }

        // Grid at the time ticks.
        painter.setPen(QPen(kGridColor, 1));
        for (double t = firstTick; t <= g.t1 + 1e-9 * span; t += step)
            painter.drawLine(QPointF(g.x(t), panel.plot.top()), QPointF(g.x(t), panel.plot.bottom()));

        // Bars: waits first (thin, light), busy bars over them.
        painter.save();
        painter.setClipRect(panel.plot);
        const QFontMetricsF barMetrics(rowFont);
        for (const bool busyPass : {false, true})
            for (std::size_t i = 0; i < chart.bars.size(); ++i)
            {
                const GanttBar& bar = chart.bars[i];
                if (bar.busy != busyPass)
                    continue;
                const double left = g.x(bar.start);
                const double right = g.x(bar.end);
                if (right < panel.plot.left() || left > panel.plot.right())
                    continue;
                const QColor colour = categories_[static_cast<std::size_t>(bar.category)].colour;
                const double rowTop = panel.plot.top() + bar.row * panel.rowHeight;
                const double inset = bar.busy ? 0.14 : 0.36;
                const QRectF rect(left, rowTop + inset * panel.rowHeight, std::max(right - left, 1.0),
                                  (1 - 2 * inset) * panel.rowHeight);
                painter.setPen(rect.width() > 3 ? QPen(colour.darker(bar.busy ? 140 : 110), 1) : Qt::NoPen);
                painter.setBrush(bar.busy ? colour : blend(colour, Qt::white, 0.6));
                painter.drawRect(rect);
                if (bar.busy && !bar.label.isEmpty() && barMetrics.horizontalAdvance(bar.label) + 4 < rect.width() &&
                    rowFontPx >= 7)
                {
                    painter.setFont(rowFont);
                    painter.setPen(isDark(colour) ? Qt::white : kTextColor);
                    painter.drawText(rect, Qt::AlignCenter, bar.label);
                }
                if (interactive && static_cast<int>(c) == hoverChart_ && static_cast<int>(i) == hoverBar_)
                {
                    painter.setPen(QPen(kTextColor, 2));
                    painter.setBrush(Qt::NoBrush);
                    painter.drawRect(rect.adjusted(-1, -1, 1, 1));
                }
            }

        // The horizon (end of the schedule).
        const double horizon = ganttHorizon(chart);
        if (!chart.horizonLabel.isEmpty() && horizon >= g.t0 && horizon <= g.t1)
        {
            QPen pen(kTextColor, 1.2, Qt::DashLine);
            painter.setPen(pen);
            painter.drawLine(QPointF(g.x(horizon), panel.plot.top()), QPointF(g.x(horizon), panel.plot.bottom()));
        }
        painter.restore();
        if (!chart.horizonLabel.isEmpty() && horizon >= g.t0 && horizon <= g.t1)
        {
            // Inside the frame, just left of the line at its top, on a white ground.
            painter.setFont(smallFont);
            const QFontMetricsF m(smallFont);
            const double w = m.horizontalAdvance(chart.horizonLabel) + 8;
            const double x = std::max(g.x(horizon) - w - 2, panel.plot.left() + 1);
            const QRectF box(x, panel.plot.top() + 1, w, m.height() + 2);
            painter.fillRect(box, QColor(255, 255, 255, 225));
            painter.setPen(kTextColor);
            painter.drawText(box, Qt::AlignCenter, chart.horizonLabel);
        }

        painter.setPen(QPen(kAxisColor, 1));
        painter.setBrush(Qt::NoBrush);
        painter.drawRect(panel.plot);
    }

    // Time axis under the last chart.
    painter.setFont(smallFont);
    const QFontMetricsF tickMetrics(smallFont);
    for (double t = firstTick; t <= g.t1 + 1e-9 * span; t += step)
    {
        const double x = g.x(t);
        painter.setPen(QPen(kAxisColor, 1));
        painter.drawLine(QPointF(x, g.axisTop), QPointF(x, g.axisTop + 4));
        const QString text = number(std::abs(t) < 1e-9 * span ? 0.0 : t);
        const double w = tickMetrics.horizontalAdvance(text) + 4;
        painter.setPen(kTextColor);
        painter.drawText(QRectF(x - w / 2, g.axisTop + 4, w, 16), Qt::AlignCenter, text);
    }
    painter.setFont(labelFont);
    painter.drawText(QRectF(g.plotLeft, g.axisTop + 20, g.plotWidth, 18), Qt::AlignCenter, timeLabel_);

    // Hover readout (on screen only).
    if (interactive && hoverChart_ >= 0 && !hoverText_.isEmpty())
    {
        painter.setFont(labelFont);
        const QFontMetricsF m(labelFont);
        const QRectF textRect = m.boundingRect(QRectF(0, 0, 1000, 1000), Qt::AlignLeft, hoverText_);
        QRectF box(hoverPosition_ + QPointF(14, 14), textRect.size() + QSizeF(12, 8));
        if (box.right() > size.width() - 2)
            box.moveRight(hoverPosition_.x() - 14);
        if (box.bottom() > size.height() - 2)
            box.moveBottom(hoverPosition_.y() - 14);
        painter.setPen(QPen(QColor(0x9a, 0xa1, 0xa9), 1));
        painter.setBrush(QColor(255, 255, 255, 240));
        painter.drawRect(box);
        painter.setPen(kTextColor);
        painter.drawText(box.adjusted(6, 4, -6, -4), Qt::AlignLeft | Qt::AlignTop, hoverText_);
    }
}

void GanttView::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    paint(painter, size(), true);
}

// ---- interaction -----------------------------------------------------------------------

void GanttView::mousePressEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton)
    {
        dragging_ = true;
        dragStart_ = event->position();
        dragRange_ = {t0_, t1_};
        setHover(-1, -1, {});
        setCursor(Qt::ClosedHandCursor);
    }
    QWidget::mousePressEvent(event);
}

void GanttView::mouseMoveEvent(QMouseEvent* event)
{
    if (dragging_ && (event->buttons() & Qt::LeftButton))
    {
        const Geometry g = geometry(size());
        const double shift = (event->position().x() - dragStart_.x()) / g.plotWidth * (dragRange_.second - dragRange_.first);
        setTimeRange(dragRange_.first - shift, dragRange_.second - shift);
        return;
    }
    updateHover(event->position());
}

void GanttView::mouseReleaseEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton && dragging_)
    {
        dragging_ = false;
        unsetCursor();
        updateHover(event->position());
    }
    QWidget::mouseReleaseEvent(event);
}

void GanttView::mouseDoubleClickEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton)
        resetView();
}

void GanttView::wheelEvent(QWheelEvent* event)
{
    const Geometry g = geometry(size());
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0.0)
        return;
    const double factor = std::pow(0.85, steps);
    const double anchor = g.time(std::clamp(event->position().x(), g.plotLeft, g.plotLeft + g.plotWidth));
    double from = anchor - (anchor - t0_) * factor;
    double to = anchor + (t1_ - anchor) * factor;
    if (to - from < 1e-6)
        return; // deeper than any schedule needs
    setTimeRange(from, to);
    updateHover(event->position());
    event->accept();
}

void GanttView::leaveEvent(QEvent* event)
{
    setHover(-1, -1, {});
    QWidget::leaveEvent(event);
}

void GanttView::contextMenuEvent(QContextMenuEvent* event)
{
    setHover(-1, -1, {});
    QMenu menu(this);
    menu.addAction(tr("Reset view"), this, &GanttView::resetView);
    menu.addSeparator();
    menu.addAction(tr("Export image…"), this, &GanttView::exportImageInteractively);
    menu.addAction(tr("Export bars as CSV…"), this, &GanttView::exportCsvInteractively);
    menu.addAction(tr("Copy image to clipboard"), this, &GanttView::copyImageToClipboard);
    menu.exec(event->globalPos());
}

// ---- export ----------------------------------------------------------------------------

PaintPicture GanttView::picture() const
{
    return [this](QPainter& painter, QSize layoutSize) { paint(painter, layoutSize, false); };
}

QImage GanttView::renderImage(QSize layoutSize, double devicePixelRatio) const
{
    return renderPicture(layoutSize, devicePixelRatio, picture());
}

bool GanttView::exportPng(const QString& path, QSize layoutSize, double scale, QString* error) const
{
    return writePicturePng(path, layoutSize, scale, picture(), error);
}

QString GanttView::exportTitle() const
{
    return charts_.empty() ? QString() : charts_.front().title;
}

bool GanttView::exportSvg(const QString& path, QSize layoutSize, QString* error) const
{
    return writePictureSvg(path, layoutSize, exportTitle(), picture(), error);
}

bool GanttView::exportPdf(const QString& path, QSizeF size, PageUnit unit, QString* error) const
{
    return writePicturePdf(path, pageSizeMm(size, unit), exportTitle(), picture(), error);
}

bool GanttView::exportCsv(const QString& path, QString* error) const
{
    Table table{exportStem_.toStdString(), "Gantt bars",
                {"chart", "row", "start_s", "end_s", "duration_s", "label", "category", "busy", "details"}, {}, false};
    for (const GanttChart& chart : charts_)
        for (const GanttBar& bar : chart.bars)
            table.rows.push_back({chart.title.toStdString(), chart.rows[bar.row].toStdString(), formatNumber(bar.start, 12),
                                  formatNumber(bar.end, 12), formatNumber(bar.end - bar.start, 12),
                                  bar.label.toStdString(),
                                  categories_[static_cast<std::size_t>(bar.category)].name.toStdString(),
                                  bar.busy ? "1" : "0", bar.tooltip.toStdString()});
    return writeTableCsv(table, path, error);
}

void GanttView::exportImageInteractively()
{
    const QSize current = isVisible() && !size().isEmpty() ? size() : naturalSize(1200);
    exportPictureWithDialog(this, current, exportStem_, exportTitle(), picture());
}

void GanttView::exportCsvInteractively()
{
    exportCsvWithDialog(this, tr("Export bars as CSV"), exportStem_,
                        [this](const QString& path, QString* error) { return exportCsv(path, error); });
}

void GanttView::copyImageToClipboard()
{
    const QSize layout = isVisible() && !size().isEmpty() ? size() : naturalSize(1200);
    QApplication::clipboard()->setImage(renderImage(layout, devicePixelRatioF()));
}

} // namespace verstak
