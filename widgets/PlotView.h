// SPDX-License-Identifier: GPL-3.0-or-later
//
// PlotView: the 2D plot widget every tab uses to show a verstak::Figure.
//
//   verstak::PlotView view;
//   view.setFigure(figure);                       // throws std::invalid_argument on NaN/inf
//   view.exportPng("x_t.png", {1000, 650}, 2.0);  // 2000×1300 pixels, same look as 1000×650
//
// Interaction: drag pans, the wheel zooms (over an axis: that axis only), double-click or
// "Reset view" rescales to the data, clicking a legend entry hides/shows its series, and
// hovering shows the nearest data point. The context menu exports images and data.
//
// Sizes: a "layout size" is in logical pixels of 1/96 inch; fonts are pixel-sized, so a
// figure looks the same on screen, in a PNG, an SVG or a PDF of the same layout size.
// Rendering and export never need the widget to be shown (the CLI uses them off-screen,
// but a QApplication must exist because QCustomPlot is a QWidget).
#pragma once

#include "PaintExport.h"
#include "common/output.h"

#include <QImage>
#include <QSize>
#include <QSizeF>
#include <QString>
#include <QWidget>

#include <memory>
#include <utility>
#include <vector>

class QAction;
class QCustomPlot;

namespace verstak {

class PlotCanvas;

class PlotView : public QWidget
{
    Q_OBJECT

public:
    using PageUnit = verstak::PageUnit;

    explicit PlotView(QWidget* parent = nullptr);
    ~PlotView() override;

    /// Show `figure`. Throws std::invalid_argument, leaving the current plot untouched, if
    /// validateFigure() rejects it (NaN/inf: "series 'x(t)' point 17 is not finite").
    void setFigure(const Figure& figure);
    void setFigure(Figure&& figure);
    const Figure& figure() const { return figure_; }
    void clear();

    /// Rescale both axes to the visible series (with a small margin; equal aspect kept).
    /// Virtual: a live plot (TrendView) draws its own data and rescales to that.
    virtual void resetView();
    void setSeriesVisible(int index, bool visible);
    bool isSeriesVisible(int index) const;
    /// Current axis ranges (lower, upper).
    std::pair<double, double> xRange() const;
    std::pair<double, double> yRange() const;
    /// Text of the hover readout, empty while nothing is hovered.
    QString hoverReadout() const;
    /// The underlying QCustomPlot, for callers that need more than a Figure (live plots).
    QCustomPlot* customPlot() const;

    // Non-interactive rendering and export (used by the CLI and reports; no dialogs).
    // Hover marks are never drawn; hidden series stay hidden.

    /// An image of `layoutSize` × `devicePixelRatio` pixels, tagged with that pixel ratio.
    QImage renderImage(QSize layoutSize, double devicePixelRatio = 1.0);
    /// PNG of `layoutSize` × `scale` pixels (scale 2 = same figure at twice the resolution).
    bool exportPng(const QString& path, QSize layoutSize, double scale = 1.0, QString* error = nullptr);
    bool exportSvg(const QString& path, QSize layoutSize, QString* error = nullptr);
    /// Vector PDF, one page of exactly `size` (millimetres, or layout pixels of 1/96 inch).
    bool exportPdf(const QString& path, QSizeF size, PageUnit unit = PageUnit::Millimetre, QString* error = nullptr);
    /// All series' data (hidden ones too), see writeFigureCsv() in FigureExport.h.
    /// Virtual: a live plot writes the data it shows, which is not a Figure.
    virtual bool exportCsv(const QString& path, QString* error = nullptr) const;

public slots:
    void exportImageInteractively();
    void exportCsvInteractively();
    void copyImageToClipboard();

signals:
    void seriesVisibilityChanged(int index, bool visible);
    /// The hovered data point changed; `seriesIndex` is -1 when nothing is hovered.
    void pointHovered(int seriesIndex, double x, double y);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void buildPlot();
    void updateLegendItem(int index);
    void updateHover(QPointF mousePos);
    void hideHover();
    void showContextMenu(QPoint pos);
    template <class Paint> bool paintOffscreen(QSize layoutSize, Paint&& paint);

    Figure figure_;
    PlotCanvas* canvas_ = nullptr;
    QAction* resetViewAction_ = nullptr;
    QAction* exportImageAction_ = nullptr;
    QAction* exportCsvAction_ = nullptr;
    QAction* copyImageAction_ = nullptr;
    struct SeriesPlot;
    std::vector<SeriesPlot> series_;
    struct Hover;
    std::unique_ptr<Hover> hover_;
};

} // namespace verstak
