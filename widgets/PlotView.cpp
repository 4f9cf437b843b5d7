// SPDX-License-Identifier: GPL-3.0-or-later
#include "PlotView.h"

#include "CoreText.h"
#include "FigureExport.h"
#include "PaintExport.h"

#include <qcustomplot.h>

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QFile>
#include <QMenu>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <cmath>

namespace verstak {

namespace {

constexpr double kHoverRadiusPx = 40.0;

const QColor kTextColor(0x22, 0x26, 0x2b);
const QColor kAxisColor(0x5f, 0x66, 0x6e);
const QColor kGridColor(0xe4, 0xe7, 0xeb);
const QColor kZeroLineColor(0xc3, 0xc8, 0xce);
const QColor kHiddenSeriesColor(0xa8, 0xad, 0xb3);

// Fills a QCustomPlot container straight from the Figure's vectors: one copy of the data,
// no intermediate QVector (QCPDataContainer has no public bulk-append without a copy).
template <class DataType>
class DirectlyFilledContainer : public QCPDataContainer<DataType>
{
public:
    template <class MakePoint>
    DirectlyFilledContainer(std::size_t count, MakePoint makePoint)
    {
        this->mData.reserve(static_cast<qsizetype>(count));
        for (std::size_t i = 0; i < count; ++i)
            this->mData.append(makePoint(i));
    }
};

QCPRange padded(QCPRange range, bool logarithmic, double fraction)
{
    if (logarithmic) {
        if (range.lower == range.upper)
            return {range.lower / 2.0, range.upper * 2.0};
        const double factor = std::pow(range.upper / range.lower, fraction);
        return {range.lower / factor, range.upper * factor};
    }
    if (range.lower == range.upper) {
        const double half = range.lower == 0.0 ? 0.5 : std::abs(range.lower) * 0.05;
        return {range.lower - half, range.upper + half};
    }
    const double margin = range.size() * fraction;
    return {range.lower - margin, range.upper + margin};
}

void styleAxis(QCPAxis* axis)
{
    const QPen axisPen(kAxisColor, 1);
    axis->setBasePen(axisPen);
    axis->setTickPen(axisPen);
    axis->setSubTickPen(QPen(kAxisColor.lighter(130), 1));
    axis->setTickLengthIn(5);
    axis->setTickLengthOut(0);
    axis->setSubTickLengthIn(3);
    axis->setSubTickLengthOut(0);
    axis->setTickLabelFont(plotFont(12));
    axis->setTickLabelColor(kTextColor);
    axis->setLabelFont(plotFont(13));
    axis->setLabelColor(kTextColor);
    axis->setLabelPadding(6);
    axis->grid()->setPen(QPen(kGridColor, 1, Qt::SolidLine));
    axis->grid()->setZeroLinePen(QPen(kZeroLineColor, 1, Qt::SolidLine));
    axis->grid()->setSubGridVisible(false);
}

// QPainter strokes one long polyline that overlaps itself (a dense zigzag) very slowly
// with pens wider than one pixel; short pieces stay fast. The dash offset carries the dash
// pattern across the pieces and round caps hide the seams.
void drawPolylineInPieces(QCPPainter* painter, const QPointF* points, qsizetype count)
{
    constexpr qsizetype kPiece = 32;
    if (count < 2)
        return;
    QPen pen = painter->pen();
    const bool dashed = pen.style() != Qt::SolidLine;
    const double dashUnit = pen.widthF() > 0 ? pen.widthF() : 1.0;
    double travelled = 0;
    for (qsizetype start = 0; start < count - 1; start += kPiece) {
        const qsizetype pieceCount = std::min(kPiece + 1, count - start);
        if (dashed) {
            pen.setDashOffset(travelled / dashUnit);
            painter->setPen(pen);
            for (qsizetype i = start + 1; i < start + pieceCount; ++i)
                travelled += QLineF(points[i - 1], points[i]).length();
        }
        painter->drawPolyline(points + start, int(pieceCount));
    }
}

// One pixel column of a line graph: its first and last point and its extremes (the "M4"
// reduction, which draws exactly the pixels the full data would).
struct PixelColumn
{
    QPointF first;
    QPointF last;
    QPointF top;    ///< smallest pixel y
    QPointF bottom; ///< largest pixel y
    bool topFirst = true; ///< whether `top` comes before `bottom` in the data
};

// Draws M4 columns: columns whose points swing up and down more than the line moves through
// them (noise, fast oscillation) become filled bars from top to bottom, the rest one
// polyline. The bars carry the same ink as the stroked zigzag, but QPainter fills a
// rectangle in microseconds while a tall antialiased zigzag costs milliseconds per hundred
// points.
void drawPixelColumns(QCPPainter* painter, const std::vector<PixelColumn>& columns, double columnWidth)
{
    const QPen pen = painter->pen();
    const double halfWidth = std::max(pen.widthF(), columnWidth) / 2;
    const double barThreshold = 4 * halfWidth;
    QVector<QRectF> bars;
    QVector<QPointF> run; // the current polyline stretch
    auto append = [&run](QPointF point) {
        if (run.isEmpty() || run.last() != point)
            run.append(point);
    };
    for (const PixelColumn& column : columns) {
        const double swing = column.bottom.y() - column.top.y();
        const double netMove = std::abs(column.last.y() - column.first.y());
        if (swing - netMove > barThreshold) {
            append(column.first);
            drawPolylineInPieces(painter, run.constData(), run.size());
            run.clear();
            const double left = std::min(column.first.x(), column.last.x());
            const double right = std::max(column.first.x(), column.last.x());
            bars.append(QRectF(left - halfWidth, column.top.y() - halfWidth, right - left + 2 * halfWidth,
                               swing + 2 * halfWidth));
            run.append(column.last); // the line continues from the bar's last point
        } else {
            append(column.first);
            append(column.topFirst ? column.top : column.bottom);
            append(column.topFirst ? column.bottom : column.top);
            append(column.last);
        }
    }
    drawPolylineInPieces(painter, run.constData(), run.size());
    if (!bars.isEmpty()) {
        const QBrush brush = painter->brush();
        painter->setPen(Qt::NoPen);
        painter->setBrush(pen.brush());
        painter->drawRects(bars);
        painter->setPen(pen);
        painter->setBrush(brush);
    }
}

// A line graph drawn from per-pixel-column extremes of its visible data, so 10^6 points
// cost one pass over the data and a few thousand drawn points. Markers (scatter style)
// and anything else QCPGraph can do go through QCPGraph::draw.
class FastGraph : public QCPGraph
{
public:
    FastGraph(QCPAxis* keyAxis, QCPAxis* valueAxis) : QCPGraph(keyAxis, valueAxis) {}

protected:
    void draw(QCPPainter* painter) override
    {
        QCPAxis* keys = keyAxis();
        QCPAxis* values = valueAxis();
        if (lineStyle() != lsLine || !scatterStyle().isNone() || brush().style() != Qt::NoBrush || !keys || !values ||
            keys->orientation() != Qt::Horizontal) {
            QCPGraph::draw(painter);
            return;
        }
        if (mDataContainer->isEmpty() || pen().style() == Qt::NoPen || pen().color().alpha() == 0)
            return;
        QCPGraphDataContainer::const_iterator begin;
        QCPGraphDataContainer::const_iterator end;
        getVisibleDataBounds(begin, end, QCPDataRange(0, dataCount()));
        if (end - begin < 1)
            return;

        // Columns one device pixel wide (a scaled painter renders at a finer resolution).
        const double devicePixelsPerUnit = std::max(std::sqrt(std::abs(painter->transform().determinant())), 1e-9);
        const double columnWidth = 1.0 / devicePixelsPerUnit;
        std::vector<PixelColumn> columns;
        columns.reserve(static_cast<std::size_t>(std::min<qsizetype>(end - begin, 16384)));
        double currentColumn = 0;
        for (auto it = begin; it != end; ++it) {
            const QPointF point(keys->coordToPixel(it->key), values->coordToPixel(it->value));
            const double column = std::floor(point.x() * devicePixelsPerUnit);
            if (columns.empty() || column != currentColumn) {
                columns.push_back({point, point, point, point, true});
                currentColumn = column;
                continue;
            }
            PixelColumn& last = columns.back();
            last.last = point;
            if (point.y() < last.top.y()) {
                last.top = point;
                last.topFirst = false; // the new top comes after the current bottom
            } else if (point.y() > last.bottom.y()) {
                last.bottom = point;
                last.topFirst = true;
            }
        }
        painter->setPen(pen());
        painter->setBrush(Qt::NoBrush);
        applyDefaultAntialiasingHint(painter);
        drawPixelColumns(painter, columns, columnWidth);
    }

    void drawLegendIcon(QCPPainter* painter, const QRectF& rect) const override
    {
        // A hidden series keeps a faded legend entry, so it can be clicked back on.
        painter->setOpacity(visible() ? 1.0 : 0.3);
        QCPGraph::drawLegendIcon(painter, rect);
        painter->setOpacity(1.0);
    }
};

// A parametric curve (points in order, x not monotonic). QCustomPlot has no sampling for
// curves, so points closer than half a device pixel to the last drawn one are skipped.
class FastCurve : public QCPCurve
{
public:
    FastCurve(QCPAxis* keyAxis, QCPAxis* valueAxis) : QCPCurve(keyAxis, valueAxis) {}

protected:
    void drawCurveLine(QCPPainter* painter, const QVector<QPointF>& lines) const override
    {
        if (painter->pen().style() == Qt::NoPen || painter->pen().color().alpha() == 0 || lines.size() < 2)
            return;
        applyDefaultAntialiasingHint(painter);
        const double devicePixelsPerUnit = std::sqrt(std::abs(painter->transform().determinant()));
        const double tolerance = 0.5 / std::max(devicePixelsPerUnit, 1e-9);
        const double tolerance2 = tolerance * tolerance;
        QVector<QPointF> kept;
        kept.reserve(std::min<qsizetype>(lines.size(), 65536));
        kept.append(lines.first());
        for (qsizetype i = 1; i < lines.size(); ++i) {
            const QPointF delta = lines[i] - kept.last();
            if (QPointF::dotProduct(delta, delta) >= tolerance2 || i == lines.size() - 1)
                kept.append(lines[i]);
        }
        drawPolylineInPieces(painter, kept.constData(), kept.size());
    }

    void drawLegendIcon(QCPPainter* painter, const QRectF& rect) const override
    {
        painter->setOpacity(visible() ? 1.0 : 0.3);
        QCPCurve::drawLegendIcon(painter, rect);
        painter->setOpacity(1.0);
    }
};

QString seriesDisplayName(const Series& series, std::size_t index)
{
    return series.name.empty() ? PlotView::tr("series %1").arg(index + 1) : coreText(series.name);
}

// "t = 1.25" when the axis label is short enough to read as a name, else "x = 1.25".
QString readoutLine(const std::string& axisLabel, const QString& fallback, double value)
{
    const QString name = !axisLabel.empty() && axisLabel.size() <= 24 ? coreText(axisLabel) : fallback;
    return QStringLiteral("%1 = %2").arg(name, QString::fromStdString(formatNumber(value, 6)));
}

} // namespace

// ---- PlotCanvas --------------------------------------------------------------------------
// QCustomPlot plus an equal-aspect constraint. The constraint is applied inside
// updateLayout(), which every replot and every export (toPainter) runs, because only then
// is the axis rect's pixel size known; ticks are laid out again after the fit.
class PlotCanvas : public QCustomPlot
{
public:
    // What the equal-aspect fit keeps: the whole view box, or one axis' range (after the
    // user zoomed only that axis) with the other axis derived from it.
    enum class AspectAnchor { ViewBox, XAxis, YAxis };

    explicit PlotCanvas(QWidget* parent) : QCustomPlot(parent) {}

    void setEqualAspect(bool enabled) { equalAspect_ = enabled; }
    bool equalAspect() const { return equalAspect_; }

    void setViewBox(QCPRange x, QCPRange y)
    {
        boxX_ = x;
        boxY_ = y;
        anchor_ = AspectAnchor::ViewBox;
        userChanged_ = {};
    }

    /// Change axis ranges without it counting as a user zoom/pan.
    template <class Change>
    void adjustRanges(Change&& change)
    {
        const bool wasAdjusting = adjusting_;
        adjusting_ = true;
        change();
        adjusting_ = wasAdjusting;
    }

    void noteRangeChange(Qt::Orientation orientation)
    {
        if (!adjusting_)
            userChanged_ |= orientation;
    }

    QCPTextElement* title = nullptr;

protected:
    void updateLayout() override
    {
        if (userChanged_) {
            // The user zoomed or panned: what is visible now is the new box to keep.
            boxX_ = xAxis->range();
            boxY_ = yAxis->range();
            anchor_ = userChanged_ == Qt::Horizontal ? AspectAnchor::XAxis
                      : userChanged_ == Qt::Vertical ? AspectAnchor::YAxis
                                                     : AspectAnchor::ViewBox;
            userChanged_ = {};
        }
        QCustomPlot::updateLayout();
        if (!equalAspect_)
            return;
        // Two rounds: the first fit can change tick label widths and so the axis rect.
        for (int round = 0; round < 2; ++round) {
            fitEqualAspect();
            QCustomPlot::updateLayout();
        }
    }

private:
    void fitEqualAspect()
    {
        const double width = axisRect()->width();
        const double height = axisRect()->height();
        if (width <= 0 || height <= 0 || boxX_.size() <= 0 || boxY_.size() <= 0)
            return;
        double unitsPerPixel = 0;
        switch (anchor_) {
        case AspectAnchor::ViewBox: unitsPerPixel = std::max(boxX_.size() / width, boxY_.size() / height); break;
        case AspectAnchor::XAxis: unitsPerPixel = boxX_.size() / width; break;
        case AspectAnchor::YAxis: unitsPerPixel = boxY_.size() / height; break;
        }
        const double halfWidth = unitsPerPixel * width / 2;
        const double halfHeight = unitsPerPixel * height / 2;
        adjustRanges([&] {
            xAxis->setRange(boxX_.center() - halfWidth, boxX_.center() + halfWidth);
            yAxis->setRange(boxY_.center() - halfHeight, boxY_.center() + halfHeight);
        });
    }

    bool equalAspect_ = false;
    bool adjusting_ = false;
    Qt::Orientations userChanged_;
    AspectAnchor anchor_ = AspectAnchor::ViewBox;
    QCPRange boxX_{0, 1};
    QCPRange boxY_{0, 1};
};

// ---- PlotView ----------------------------------------------------------------------------

struct PlotView::SeriesPlot
{
    QCPAbstractPlottable* plottable = nullptr;
    QCPGraph* graph = nullptr; ///< x sorted (or markers): data kept sorted, adaptive sampling
    QCPCurve* curve = nullptr; ///< x not monotonic: a parametric curve keeps the point order
};

struct PlotView::Hover
{
    QCPLayer* layer = nullptr; ///< own paint buffer: moving the readout does not redraw data
    QCPItemTracer* tracer = nullptr;
    QCPItemText* label = nullptr;
    QPointF mousePos;
    int seriesIndex = -1;
    QString text;
};

PlotView::PlotView(QWidget* parent) : QWidget(parent), hover_(std::make_unique<Hover>())
{
    canvas_ = new PlotCanvas(this);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(canvas_);
    setFocusProxy(canvas_);

    canvas_->setMouseTracking(true); // hover readout without a pressed button
    canvas_->setBackground(Qt::white);
    canvas_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    canvas_->setPlottingHint(QCP::phCacheLabels, true);
    canvas_->axisRect()->setupFullAxesBox(true);
    // Room on the right for the last x tick label when the range ends at the frame.
    canvas_->axisRect()->setMinimumMargins(QMargins(12, 10, 20, 10));
    canvas_->axisRect()->setRangeZoomFactor(0.85);
    for (QCPAxis* axis : canvas_->axisRect()->axes())
        styleAxis(axis);
    for (QCPAxis* axis : {canvas_->xAxis2, canvas_->yAxis2})
        axis->grid()->setVisible(false);
    for (QCPAxis* axis : {canvas_->xAxis, canvas_->yAxis}) {
        connect(axis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this,
                [this, axis] { canvas_->noteRangeChange(axis->orientation()); });
    }

    // Legend inside the top-right corner, translucent so data behind it stays visible.
    QCPLegend* legend = canvas_->legend;
    legend->setFont(plotFont(12));
    legend->setTextColor(kTextColor);
    legend->setBrush(QColor(255, 255, 255, 215));
    legend->setBorderPen(QPen(QColor(0xc8, 0xcc, 0xd2), 1));
    legend->setIconSize(24, 12);
    legend->setMargins(QMargins(8, 5, 8, 5));
    legend->setRowSpacing(2);
    legend->setSelectableParts(QCPLegend::spItems);
    canvas_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
    canvas_->axisRect()->insetLayout()->setMargins(QMargins(10, 10, 10, 10));

    canvas_->addLayer(QStringLiteral("hover"), canvas_->layer(QStringLiteral("legend")), QCustomPlot::limAbove);
    hover_->layer = canvas_->layer(QStringLiteral("hover"));
    hover_->layer->setMode(QCPLayer::lmBuffered);
    hover_->tracer = new QCPItemTracer(canvas_);
    hover_->tracer->setLayer(hover_->layer);
    hover_->tracer->setStyle(QCPItemTracer::tsCircle);
    hover_->tracer->setSize(10);
    hover_->tracer->setPen(QPen(kTextColor, 1.5));
    hover_->tracer->setVisible(false);
    hover_->label = new QCPItemText(canvas_);
    hover_->label->setLayer(hover_->layer);
    hover_->label->setClipToAxisRect(false);
    hover_->label->position->setType(QCPItemPosition::ptAbsolute);
    hover_->label->setTextAlignment(Qt::AlignLeft);
    hover_->label->setFont(plotFont(12));
    hover_->label->setColor(kTextColor);
    hover_->label->setPadding(QMargins(6, 4, 6, 4));
    hover_->label->setBrush(QColor(255, 255, 255, 235));
    hover_->label->setPen(QPen(QColor(0x9a, 0xa1, 0xa9), 1));
    hover_->label->setVisible(false);

    connect(canvas_, &QCustomPlot::legendClick, this, [this](QCPLegend*, QCPAbstractLegendItem* item, QMouseEvent*) {
        auto* plottableItem = qobject_cast<QCPPlottableLegendItem*>(item);
        if (!plottableItem)
            return;
        for (std::size_t i = 0; i < series_.size(); ++i) {
            if (series_[i].plottable == plottableItem->plottable())
                setSeriesVisible(static_cast<int>(i), !series_[i].plottable->visible());
        }
    });
    connect(canvas_, &QCustomPlot::mouseDoubleClick, this, [this](QMouseEvent* event) {
        // A double-click on the legend is two visibility toggles, not a request to rescale.
        if (canvas_->legend->visible() && canvas_->legend->outerRect().contains(event->position().toPoint()))
            return;
        resetView();
    });
    connect(canvas_, &QCustomPlot::mouseMove, this, [this](QMouseEvent* event) {
        if (event->buttons() != Qt::NoButton)
            hideHover();
        else
            updateHover(event->position());
    });
    connect(canvas_, &QCustomPlot::afterReplot, this, [this] {
        // Zooming or panning moved the data under the cursor: refresh the readout.
        if (hover_->seriesIndex >= 0)
            updateHover(hover_->mousePos);
    });
    canvas_->installEventFilter(this);

    canvas_->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(canvas_, &QWidget::customContextMenuRequested, this, &PlotView::showContextMenu);
    resetViewAction_ = new QAction(tr("Reset view"), this);
    resetViewAction_->setToolTip(tr("Rescale the axes to show all visible data (double-click)"));
    connect(resetViewAction_, &QAction::triggered, this, &PlotView::resetView);
    exportImageAction_ = new QAction(tr("Export image…"), this);
    connect(exportImageAction_, &QAction::triggered, this, &PlotView::exportImageInteractively);
    exportCsvAction_ = new QAction(tr("Export data as CSV…"), this);
    connect(exportCsvAction_, &QAction::triggered, this, &PlotView::exportCsvInteractively);
    copyImageAction_ = new QAction(tr("Copy image to clipboard"), this);
    copyImageAction_->setShortcut(QKeySequence::Copy);
    copyImageAction_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(copyImageAction_, &QAction::triggered, this, &PlotView::copyImageToClipboard);
    addAction(copyImageAction_);

    setMinimumSize(240, 160);
    buildPlot();
}

PlotView::~PlotView() = default;

void PlotView::setFigure(const Figure& figure)
{
    validateFigure(figure); // before touching anything: a rejected figure leaves the plot as it was
    figure_ = figure;
    buildPlot();
}

void PlotView::setFigure(Figure&& figure)
{
    validateFigure(figure);
    figure_ = std::move(figure);
    buildPlot();
}

void PlotView::clear()
{
    figure_ = Figure{};
    buildPlot();
}

QCustomPlot* PlotView::customPlot() const { return canvas_; }

void PlotView::buildPlot()
{
    hideHover();
    canvas_->clearPlottables();
    series_.clear();

    // Title: a text element in its own layout row, present only when there is a title.
    const QString title = coreText(figure_.title);
    if (!title.isEmpty() && !canvas_->title) {
        canvas_->plotLayout()->insertRow(0);
        canvas_->title = new QCPTextElement(canvas_, title, plotFont(15, QFont::DemiBold));
        canvas_->title->setTextColor(kTextColor);
        canvas_->title->setMargins(QMargins(8, 8, 8, 0));
        canvas_->plotLayout()->addElement(0, 0, canvas_->title);
    } else if (title.isEmpty() && canvas_->title) {
        canvas_->plotLayout()->remove(canvas_->title);
        canvas_->plotLayout()->simplify();
        canvas_->title = nullptr;
    } else if (canvas_->title) {
        canvas_->title->setText(title);
    }

    canvas_->xAxis->setLabel(coreText(figure_.xLabel));
    canvas_->yAxis->setLabel(coreText(figure_.yLabel));
    for (QCPAxis* axis : {canvas_->yAxis, canvas_->yAxis2}) {
        if (figure_.logY) {
            axis->setScaleType(QCPAxis::stLogarithmic);
            auto ticker = QSharedPointer<QCPAxisTickerLog>::create();
            ticker->setSubTickCount(8);
            axis->setTicker(ticker);
            axis->setNumberFormat(QStringLiteral("eb")); // 10ⁿ labels
            axis->setNumberPrecision(0);
        } else {
            axis->setScaleType(QCPAxis::stLinear);
            axis->setTicker(QSharedPointer<QCPAxisTicker>::create());
            axis->setNumberFormat(QStringLiteral("gb"));
            axis->setNumberPrecision(6);
        }
    }
    canvas_->setEqualAspect(figure_.equalAspect && !figure_.logY);

    std::size_t nextPaletteColour = 0;
    std::size_t totalPoints = 0;
    int namedSeries = 0;
    series_.reserve(figure_.series.size());
    for (std::size_t index = 0; index < figure_.series.size(); ++index) {
        const Series& series = figure_.series[index];
        const QColor colour = series.color.empty() ? QColor(kPlotPalette[nextPaletteColour++ % kPlotPalette.size()])
                                                   : QColor(QString::fromStdString(series.color));
        QPen pen(colour, 1.6);
        pen.setCapStyle(Qt::RoundCap);
        pen.setJoinStyle(Qt::RoundJoin);
        if (series.dashed)
            pen.setDashPattern({5.0, 3.0});

        SeriesPlot plot;
        const std::size_t count = series.x.size();
        totalPoints += count;
        const bool sortedX = std::is_sorted(series.x.begin(), series.x.end());
        if (series.markers || sortedX) {
            auto data = QSharedPointer<DirectlyFilledContainer<QCPGraphData>>::create(
                count, [&series](std::size_t i) { return QCPGraphData(series.x[i], series.y[i]); });
            if (!sortedX)
                data->sort(); // markers only: the order of scattered points does not matter
            plot.graph = new FastGraph(canvas_->xAxis, canvas_->yAxis);
            plot.graph->setData(data);
            plot.graph->setAdaptiveSampling(true);
            if (series.markers) {
                plot.graph->setLineStyle(QCPGraph::lsNone);
                plot.graph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, colour, colour, 5));
            } else {
                plot.graph->setLineStyle(QCPGraph::lsLine);
            }
            plot.plottable = plot.graph;
        } else {
            auto data = QSharedPointer<DirectlyFilledContainer<QCPCurveData>>::create(
                count, [&series](std::size_t i) { return QCPCurveData(double(i), series.x[i], series.y[i]); });
            plot.curve = new FastCurve(canvas_->xAxis, canvas_->yAxis);
            plot.curve->setData(data);
            plot.plottable = plot.curve;
        }
        plot.plottable->setName(seriesDisplayName(series, index));
        plot.plottable->setPen(pen);
        plot.plottable->setAntialiased(true);
        plot.plottable->setSelectable(QCP::stNone);
        if (series.name.empty())
            plot.plottable->removeFromLegend();
        else
            ++namedSeries;
        series_.push_back(plot);
        updateLegendItem(static_cast<int>(index));
    }
    canvas_->legend->setVisible(namedSeries > 0 && figure_.series.size() >= 2);
    // Dragging a million antialiased points is sluggish; draw them aliased while dragging.
    canvas_->setNoAntialiasingOnDrag(totalPoints > 200000);
    resetView();
}

void PlotView::resetView()
{
    const bool logarithmic = figure_.logY;
    auto dataRanges = [&](bool onlyVisible, QCPRange& x, QCPRange& y) {
        bool foundAny = false;
        for (const SeriesPlot& plot : series_) {
            if (onlyVisible && !plot.plottable->visible())
                continue;
            bool foundKeys = false;
            bool foundValues = false;
            const QCPRange keys = plot.plottable->getKeyRange(foundKeys, QCP::sdBoth);
            const QCPRange values =
                plot.plottable->getValueRange(foundValues, logarithmic ? QCP::sdPositive : QCP::sdBoth);
            if (!foundKeys || !foundValues)
                continue;
            if (foundAny) {
                x.expand(keys);
                y.expand(values);
            } else {
                x = keys;
                y = values;
                foundAny = true;
            }
        }
        return foundAny;
    };
    QCPRange x(0, 1);
    QCPRange y = logarithmic ? QCPRange(1, 10) : QCPRange(0, 1);
    if (dataRanges(true, x, y) || dataRanges(false, x, y)) {
        // Time series start and end at the frame; curves and scatter get some air.
        const bool onlyLines = std::all_of(series_.begin(), series_.end(), [](const SeriesPlot& plot) {
            return plot.graph && plot.graph->lineStyle() == QCPGraph::lsLine;
        });
        x = padded(x, false, onlyLines && !figure_.equalAspect ? 0.0 : 0.04);
        y = padded(y, logarithmic, 0.05);
    }
    canvas_->adjustRanges([&] {
        canvas_->xAxis->setRange(x);
        canvas_->yAxis->setRange(y);
    });
    canvas_->setViewBox(x, y);
    canvas_->replot(QCustomPlot::rpQueuedReplot);
}

void PlotView::setSeriesVisible(int index, bool visible)
{
    if (index < 0 || index >= static_cast<int>(series_.size()))
        return;
    SeriesPlot& plot = series_[static_cast<std::size_t>(index)];
    if (plot.plottable->visible() == visible)
        return;
    plot.plottable->setVisible(visible);
    updateLegendItem(index);
    if (hover_->seriesIndex == index)
        hideHover();
    canvas_->replot(QCustomPlot::rpQueuedReplot);
    emit seriesVisibilityChanged(index, visible);
}

bool PlotView::isSeriesVisible(int index) const
{
    return index >= 0 && index < static_cast<int>(series_.size()) &&
           series_[static_cast<std::size_t>(index)].plottable->visible();
}

void PlotView::updateLegendItem(int index)
{
    const SeriesPlot& plot = series_[static_cast<std::size_t>(index)];
    if (QCPPlottableLegendItem* item = canvas_->legend->itemWithPlottable(plot.plottable)) {
        QFont font = plotFont(12);
        font.setItalic(!plot.plottable->visible());
        item->setFont(font);
        item->setTextColor(plot.plottable->visible() ? kTextColor : kHiddenSeriesColor);
    }
}

std::pair<double, double> PlotView::xRange() const
{
    return {canvas_->xAxis->range().lower, canvas_->xAxis->range().upper};
}

std::pair<double, double> PlotView::yRange() const
{
    return {canvas_->yAxis->range().lower, canvas_->yAxis->range().upper};
}

QString PlotView::hoverReadout() const { return hover_->text; }

// ---- hover readout ---------------------------------------------------------------------

void PlotView::updateHover(QPointF mousePos)
{
    hover_->mousePos = mousePos;
    QCPAxis* xAxis = canvas_->xAxis;
    QCPAxis* yAxis = canvas_->yAxis;
    if (!canvas_->axisRect()->rect().contains(mousePos.toPoint())) {
        hideHover();
        return;
    }

    // Only points within the hover radius count, so a sorted graph needs just the keys
    // within ±radius pixels of the cursor (binary search); a curve is scanned fully.
    int bestSeries = -1;
    double bestDistance2 = kHoverRadiusPx * kHoverRadiusPx;
    double bestX = 0;
    double bestY = 0;
    auto consider = [&](int seriesIndex, double key, double value) {
        const double dx = xAxis->coordToPixel(key) - mousePos.x();
        const double dy = yAxis->coordToPixel(value) - mousePos.y();
        const double distance2 = dx * dx + dy * dy;
        if (distance2 < bestDistance2) {
            bestDistance2 = distance2;
            bestSeries = seriesIndex;
            bestX = key;
            bestY = value;
        }
    };
    for (std::size_t i = 0; i < series_.size(); ++i) {
        const SeriesPlot& plot = series_[i];
        if (!plot.plottable->visible())
            continue;
        if (plot.graph) {
            double from = xAxis->pixelToCoord(mousePos.x() - kHoverRadiusPx);
            double to = xAxis->pixelToCoord(mousePos.x() + kHoverRadiusPx);
            if (from > to)
                std::swap(from, to);
            const QSharedPointer<QCPGraphDataContainer> data = plot.graph->data();
            const auto end = data->findEnd(to, false);
            for (auto it = data->findBegin(from, false); it != end; ++it)
                consider(static_cast<int>(i), it->key, it->value);
        } else {
            const QSharedPointer<QCPCurveDataContainer> data = plot.curve->data();
            for (auto it = data->constBegin(); it != data->constEnd(); ++it)
                consider(static_cast<int>(i), it->key, it->value);
        }
    }
    if (bestSeries < 0) {
        hideHover();
        return;
    }

    const QString text = seriesDisplayName(figure_.series[static_cast<std::size_t>(bestSeries)],
                                           static_cast<std::size_t>(bestSeries)) +
                         QLatin1Char('\n') + readoutLine(figure_.xLabel, QStringLiteral("x"), bestX) +
                         QLatin1Char('\n') + readoutLine(figure_.yLabel, QStringLiteral("y"), bestY);
    const bool changed = bestSeries != hover_->seriesIndex || text != hover_->text;
    hover_->seriesIndex = bestSeries;
    hover_->text = text;

    const QColor colour = series_[static_cast<std::size_t>(bestSeries)].plottable->pen().color();
    hover_->tracer->position->setCoords(bestX, bestY);
    hover_->tracer->setPen(QPen(colour.darker(120), 1.8));
    hover_->tracer->setBrush(QColor(colour.red(), colour.green(), colour.blue(), 60));
    hover_->tracer->setVisible(true);

    // The label sits up-right of the point, flipped to stay inside the axis rect.
    const QRect area = canvas_->axisRect()->rect();
    const QPointF point(xAxis->coordToPixel(bestX), yAxis->coordToPixel(bestY));
    const QFontMetrics metrics(hover_->label->font());
    const QSize textSize = metrics.boundingRect(QRect(0, 0, 1000, 1000), Qt::AlignLeft, text).size() + QSize(12, 8);
    const bool toLeft = point.x() + 12 + textSize.width() > area.right();
    const bool below = point.y() - 12 - textSize.height() < area.top();
    hover_->label->setPositionAlignment((toLeft ? Qt::AlignRight : Qt::AlignLeft) | (below ? Qt::AlignTop : Qt::AlignBottom));
    hover_->label->position->setCoords(point.x() + (toLeft ? -12 : 12), point.y() + (below ? 12 : -12));
    hover_->label->setText(text);
    hover_->label->setVisible(true);
    hover_->layer->replot();
    if (changed)
        emit pointHovered(bestSeries, bestX, bestY);
}

void PlotView::hideHover()
{
    if (hover_->seriesIndex < 0)
        return;
    hover_->seriesIndex = -1;
    hover_->text.clear();
    hover_->tracer->setVisible(false);
    hover_->label->setVisible(false);
    hover_->layer->replot();
    emit pointHovered(-1, 0, 0);
}

bool PlotView::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == canvas_ && event->type() == QEvent::Leave)
        hideHover();
    return QWidget::eventFilter(watched, event);
}

// ---- rendering and export --------------------------------------------------------------

// Runs `paint(layoutSize)`, which draws the plot through QCustomPlot::toPainter at that size,
// without the hover marks, and then lays the widget out again for its own size.
template <class Paint>
bool PlotView::paintOffscreen(QSize layoutSize, Paint&& paint)
{
    if (layoutSize.width() <= 0 || layoutSize.height() <= 0)
        return false;
    const QRect widgetViewport = canvas_->viewport();
    const bool hoverWasVisible = hover_->layer->visible();
    hover_->layer->setVisible(false);
    const bool painted = paint(layoutSize);
    hover_->layer->setVisible(hoverWasVisible);
    canvas_->setViewport(widgetViewport);
    if (canvas_->isVisible())
        canvas_->replot(QCustomPlot::rpQueuedRefresh);
    return painted;
}

QImage PlotView::renderImage(QSize layoutSize, double devicePixelRatio)
{
    if (!(devicePixelRatio > 0))
        devicePixelRatio = 1.0;
    QImage image(qRound(layoutSize.width() * devicePixelRatio), qRound(layoutSize.height() * devicePixelRatio),
                 QImage::Format_RGB32);
    if (image.isNull())
        return {};
    image.fill(Qt::white);
    paintOffscreen(layoutSize, [&](QSize size) {
        QCPPainter painter(&image);
        if (devicePixelRatio != 1.0) {
            // As QCustomPlot::toPixmap does: scaled cosmetic pens would stay one pixel thin.
            painter.setMode(QCPPainter::pmNonCosmetic);
            painter.scale(devicePixelRatio, devicePixelRatio);
        }
        canvas_->toPainter(&painter, size.width(), size.height());
        return true;
    });
    image.setDevicePixelRatio(devicePixelRatio);
    return image;
}

bool PlotView::exportPng(const QString& path, QSize layoutSize, double scale, QString* error)
{
    QImage image = renderImage(layoutSize, scale);
    if (image.isNull()) {
        if (error)
            *error = tr("Cannot render a %1×%2 image").arg(layoutSize.width()).arg(layoutSize.height());
        return false;
    }
    return writePngFile(std::move(image), scale, path, error);
}

bool PlotView::exportSvg(const QString& path, QSize layoutSize, QString* error)
{
    return writeSvgFile(path, layoutSize, QString::fromStdString(figure_.title), [&](QPaintDevice* generator) {
        return paintOffscreen(layoutSize, [&](QSize size) {
            QCPPainter painter;
            if (!painter.begin(generator))
                return false;
            painter.setMode(QCPPainter::pmVectorized);
            painter.setMode(QCPPainter::pmNoCaching);
            canvas_->toPainter(&painter, size.width(), size.height());
            return painter.end();
        });
    }, error);
}

bool PlotView::exportPdf(const QString& path, QSizeF size, PageUnit unit, QString* error)
{
    return writePdfFile(path, pageSizeMm(size, unit), QString::fromStdString(figure_.title), [&](QPaintDevice* writer, QSize layoutSize) {
        return paintOffscreen(layoutSize, [&](QSize layout) {
            QCPPainter painter;
            if (!painter.begin(writer))
                return false;
            painter.setMode(QCPPainter::pmVectorized);
            painter.setMode(QCPPainter::pmNoCaching);
            painter.setMode(QCPPainter::pmNonCosmetic); // hairlines would vanish when zooming in a viewer
            canvas_->toPainter(&painter, layout.width(), layout.height());
            return painter.end();
        });
    }, error);
}

bool PlotView::exportCsv(const QString& path, QString* error) const { return writeFigureCsv(figure_, path, error); }

// ---- interactive export ----------------------------------------------------------------

void PlotView::exportImageInteractively()
{
    const QString stem = figure_.id.empty() ? QStringLiteral("figure") : QString::fromStdString(figure_.id);
    exportImageWithDialog(this, canvas_->size(), stem,
                          {[this](const QString& path, QSize size, double scale, QString* error) {
                               return exportPng(path, size, scale, error);
                           },
                           [this](const QString& path, QSize size, QString* error) { return exportSvg(path, size, error); },
                           [this](const QString& path, QSizeF size, PageUnit unit, QString* error) {
                               return exportPdf(path, size, unit, error);
                           }});
}

void PlotView::exportCsvInteractively()
{
    const QString stem = figure_.id.empty() ? QStringLiteral("figure") : QString::fromStdString(figure_.id);
    exportCsvWithDialog(this, tr("Export data as CSV"), stem,
                        [this](const QString& path, QString* error) { return exportCsv(path, error); });
}

void PlotView::copyImageToClipboard()
{
    const QSize size = canvas_->width() > 0 && canvas_->height() > 0 && isVisible() ? canvas_->size() : QSize(1000, 650);
    QApplication::clipboard()->setImage(renderImage(size, devicePixelRatioF()));
}

void PlotView::showContextMenu(QPoint pos)
{
    hideHover();
    QMenu menu(this);
    menu.addAction(resetViewAction_);
    bool anyHidden = false;
    for (std::size_t i = 0; i < series_.size(); ++i)
        anyHidden = anyHidden || !series_[i].plottable->visible();
    if (anyHidden) {
        menu.addAction(tr("Show all series"), this, [this] {
            for (std::size_t i = 0; i < series_.size(); ++i)
                setSeriesVisible(static_cast<int>(i), true);
        });
    }
    menu.addSeparator();
    menu.addAction(exportImageAction_);
    menu.addAction(exportCsvAction_);
    menu.addAction(copyImageAction_);
    if (canvas_->legend->itemCount() > 0) {
        menu.addSeparator();
        QAction* legendAction = menu.addAction(tr("Show legend"));
        legendAction->setCheckable(true);
        legendAction->setChecked(canvas_->legend->visible());
        connect(legendAction, &QAction::toggled, this, [this](bool on) {
            canvas_->legend->setVisible(on);
            canvas_->replot(QCustomPlot::rpQueuedReplot);
        });
    }
    menu.exec(canvas_->mapToGlobal(pos));
}

} // namespace verstak
