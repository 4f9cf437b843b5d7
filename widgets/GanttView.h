// SPDX-License-Identifier: GPL-3.0-or-later
//
// GanttView: Gantt charts (rows of time bars) stacked one above the other on one shared
// time axis, e.g. the best and the worst schedule of the same resources.
//
//   verstak::GanttView view;
//   view.setCategories({{"type 1", QColor(0x1f77b4)}, {"type 2", QColor(0xd62728)}});
//   verstak::GanttChart best{"best order", {"machine 1", "machine 2"}, {}, 120.0, "end 120 s"};
//   best.bars.push_back({0, 0.0, 30.0, "1", 0, "job 1 on machine 1", true});
//   view.setCharts({best});               // throws std::invalid_argument on bad bars
//   view.exportSvg("gantt.svg", {1200, 700});
//
// Each row's label shows its utilisation: the share of [0, horizon] covered by its busy
// bars (overlaps counted once). The row with the highest utilisation of a chart (its
// bottleneck) is highlighted. Bars that are not busy (waiting, blocked) are drawn as thin
// light bars and do not count.
//
// Interaction: the wheel zooms the time axis around the cursor, dragging pans it (time
// only: rows always fit the height), double-click or "Reset view" shows everything, and
// hovering a bar shows its details. The context menu exports images and the bars as CSV.
// Rendering and export never need the widget to be shown.
#pragma once

#include "PaintExport.h"

#include <QColor>
#include <QImage>
#include <QSize>
#include <QSizeF>
#include <QString>
#include <QStringList>
#include <QWidget>

#include <utility>
#include <vector>

namespace verstak {

struct GanttBar
{
    int row = 0;
    double start = 0.0;  ///< s
    double end = 0.0;    ///< s, ≥ start
    QString label;       ///< drawn inside the bar where it fits
    int category = 0;    ///< index into the view's categories (the bar's colour)
    QString tooltip;     ///< details shown on hover (the label if empty)
    bool busy = true;    ///< counts toward the row's utilisation; false: waiting, drawn thin
};

struct GanttCategory
{
    QString name;
    QColor colour;
};

struct GanttChart
{
    QString title;
    QStringList rows;
    std::vector<GanttBar> bars;
    double horizon = 0.0;  ///< s: end of the schedule, the utilisation's denominator; ≤ 0: latest bar end
    QString horizonLabel;  ///< drawn at the horizon line (e.g. "lot time 1530 s"); empty: no line
};

/// The chart's horizon: GanttChart::horizon, or the latest bar end when that is ≤ 0.
double ganttHorizon(const GanttChart& chart);
/// Per row: the share of [0, horizon] covered by the union of its busy bars, in [0, 1].
std::vector<double> ganttUtilisation(const GanttChart& chart);
/// The row with the highest utilisation (the first of equals), −1 if no row is busy.
int ganttBottleneck(const GanttChart& chart);

class GanttView : public QWidget
{
    Q_OBJECT

public:
    using PageUnit = verstak::PageUnit;

    explicit GanttView(QWidget* parent = nullptr);
    ~GanttView() override;

    void setCategories(std::vector<GanttCategory> categories);
    const std::vector<GanttCategory>& categories() const { return categories_; }
    /// Show `charts` top to bottom. Throws std::invalid_argument, leaving the view as it
    /// was, when a bar is not finite, ends before it starts, or names a row or category
    /// that does not exist ("chart 'best', bar 17: row 40 does not exist (15 rows)").
    void setCharts(std::vector<GanttChart> charts);
    const std::vector<GanttChart>& charts() const { return charts_; }
    void clear();
    /// Title of the time axis (default "time, s").
    void setTimeLabel(const QString& label);
    /// Legend text of the bars that are not busy (default "waiting").
    void setWaitingLabel(const QString& label);
    /// Text shown while there are no charts (e.g. what to do to get some).
    void setPlaceholderText(const QString& text);
    /// The file name stem suggested by the export dialogs.
    void setExportStem(const QString& stem) { exportStem_ = stem; }

    /// The time axis shown, shared by all charts.
    std::pair<double, double> timeRange() const { return {t0_, t1_}; }
    void setTimeRange(double from, double to);
    /// Show all bars and horizons.
    void resetView();

    /// The bar under `position` (widget coordinates) as (chart, bar index), or (−1, −1).
    std::pair<int, int> barAt(QPointF position) const;
    /// Widget coordinates of the centre of bar `bar` of chart `chart` at the current view.
    QPointF barCentre(int chart, int bar) const;
    /// Text of the hover readout, empty while no bar is hovered.
    QString hoverText() const { return hoverText_; }

    // Non-interactive rendering and export (no dialogs; hover marks are never drawn).
    QImage renderImage(QSize layoutSize, double devicePixelRatio = 1.0) const;
    bool exportPng(const QString& path, QSize layoutSize, double scale = 1.0, QString* error = nullptr) const;
    bool exportSvg(const QString& path, QSize layoutSize, QString* error = nullptr) const;
    bool exportPdf(const QString& path, QSizeF size, PageUnit unit = PageUnit::Millimetre,
                   QString* error = nullptr) const;
    /// Every bar: chart, row, start, end, duration, label, category, busy, details (RFC 4180).
    bool exportCsv(const QString& path, QString* error = nullptr) const;
    /// A layout size that gives every row enough height to read (for exports and reports).
    QSize naturalSize(int width) const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

public slots:
    void exportImageInteractively();
    void exportCsvInteractively();
    void copyImageToClipboard();

signals:
    void timeRangeChanged(double from, double to);
    /// The hovered bar changed; (−1, −1) when none is hovered.
    void barHovered(int chart, int bar);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    struct Geometry;
    Geometry geometry(QSizeF size) const;
    void paint(class QPainter& painter, QSizeF size, bool interactive) const;
    /// The charts as exported (not interactive), for PaintExport.
    PaintPicture picture() const;
    QString exportTitle() const;
    void updateHover(QPointF position);
    void setHover(int chart, int bar, QPointF position);

    std::vector<GanttCategory> categories_;
    std::vector<GanttChart> charts_;
    std::vector<std::vector<double>> utilisation_; ///< per chart, per row
    std::vector<int> bottleneck_;                  ///< per chart
    QString timeLabel_;
    QString waitingLabel_;
    QString placeholder_;
    QString exportStem_ = QStringLiteral("gantt");
    double t0_ = 0.0;
    double t1_ = 1.0;
    bool dragging_ = false;
    QPointF dragStart_;
    std::pair<double, double> dragRange_;
    int hoverChart_ = -1;
    int hoverBar_ = -1;
    QPointF hoverPosition_;
    QString hoverText_;
};

} // namespace verstak
