// SPDX-License-Identifier: GPL-3.0-or-later
//
// PlotView and FigureExport: data validation, interaction (legend, rescale, hover, equal
// aspect) through real mouse events on a shown widget, and the files the exports write.
#include "FigureExport.h"
#include "PlotView.h"

#include <qcustomplot.h>

#include <QElapsedTimer>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

using namespace verstak;

namespace {

// A named series (aggregate init with designators would trip -Wmissing-field-initializers).
Series makeSeries(std::string name, std::vector<double> x = {}, std::vector<double> y = {})
{
    Series series;
    series.name = std::move(name);
    series.x = std::move(x);
    series.y = std::move(y);
    return series;
}

Figure oscillatorFigure(int points = 201)
{
    Figure figure;
    figure.id = "oscillator";
    figure.title = "Oscillator";
    figure.xLabel = "t [s]";
    figure.yLabel = "state";
    Series position = makeSeries("x(t)");
    Series velocity = makeSeries("v(t)");
    velocity.dashed = true;
    for (int i = 0; i < points; ++i) {
        const double t = 10.0 * i / (points - 1);
        position.x.push_back(t);
        position.y.push_back(std::cos(t));
        velocity.x.push_back(t);
        velocity.y.push_back(-2.0 * std::sin(t));
    }
    figure.series = {position, velocity};
    return figure;
}

std::string invalidArgumentMessage(const Figure& figure)
{
    PlotView view;
    try {
        view.setFigure(figure);
    } catch (const std::invalid_argument& invalid) {
        return invalid.what();
    }
    return {};
}

// Minimal RFC 4180 reader (quoted fields, doubled quotes, CRLF records).
std::vector<std::vector<QString>> readCsv(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    const QString text = QString::fromUtf8(file.readAll());
    std::vector<std::vector<QString>> records(1);
    QString field;
    bool inQuotes = false;
    for (qsizetype i = 0; i < text.size(); ++i) {
        const QChar c = text[i];
        if (inQuotes) {
            if (c == QLatin1Char('"') && i + 1 < text.size() && text[i + 1] == QLatin1Char('"')) {
                field += c;
                ++i;
            } else if (c == QLatin1Char('"')) {
                inQuotes = false;
            } else {
                field += c;
            }
        } else if (c == QLatin1Char('"')) {
            inQuotes = true;
        } else if (c == QLatin1Char(',')) {
            records.back().push_back(field);
            field.clear();
        } else if (c == QLatin1Char('\r') && i + 1 < text.size() && text[i + 1] == QLatin1Char('\n')) {
            records.back().push_back(field);
            field.clear();
            records.emplace_back();
            ++i;
        } else {
            field += c;
        }
    }
    if (records.back().empty())
        records.pop_back();
    return records;
}

int countNonWhitePixels(const QImage& image)
{
    const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
    int count = 0;
    for (int y = 0; y < rgb.height(); ++y) {
        const auto* line = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
        for (int x = 0; x < rgb.width(); ++x)
            count += (line[x] & 0xffffff) != 0xffffff;
    }
    return count;
}

bool containsColour(const QImage& image, QColor colour, int tolerance)
{
    const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
    for (int y = 0; y < rgb.height(); ++y) {
        const auto* line = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
        for (int x = 0; x < rgb.width(); ++x) {
            if (std::abs(qRed(line[x]) - colour.red()) <= tolerance &&
                std::abs(qGreen(line[x]) - colour.green()) <= tolerance &&
                std::abs(qBlue(line[x]) - colour.blue()) <= tolerance)
                return true;
        }
    }
    return false;
}

QByteArray fileStart(const QString& path, int bytes)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.read(bytes) : QByteArray();
}

// A button-less mouse move, sent directly: QTest::mouseMove moves the cursor only on
// platforms with one (xcb), not on offscreen.
void hoverAt(QWidget* widget, QPoint position)
{
    QMouseEvent move(QEvent::MouseMove, QPointF(position), QPointF(widget->mapToGlobal(position)), Qt::NoButton,
                     Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(widget, &move);
}

void showAndLayOut(PlotView& view)
{
    view.resize(800, 500);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.customPlot()->replot(); // lay out now: legend and axis rect positions are needed
}

} // namespace

class TestPlotView : public QObject
{
    Q_OBJECT

private slots:
    void millionPointsRender();
    void millionPointCurveRenders();
    void nanIsRejectedNamingTheSeries();
    void otherBadDataIsRejected();
    void rejectedFigureLeavesPlotUntouched();
    void paletteAndExplicitColours();
    void titleFollowsFigure();
    void legendClickTogglesSeries();
    void resetViewCoversData();
    void doubleClickResetsView();
    void wheelZoomsPerAxisOverAnAxis();
    void equalAspectHasEqualScales();
    void logYUsesLogarithmicAxis();
    void hoverShowsNearestPoint();
    void exportPngHasRequestedSize();
    void exportSvgIsValid();
    void exportPdfIsValid();
    void exportCsvSharedXRoundTrips();
    void exportCsvSeparateXPadsRows();
    void tableCsvIsQuoted();
    void exportFigureFilesWritesEveryFormat();
    void exportFigureFilesReportsErrors();
};

void TestPlotView::millionPointsRender()
{
    Figure figure;
    figure.id = "million";
    Series series = makeSeries("signal");
    const int count = 1'000'000;
    series.x.resize(count);
    series.y.resize(count);
    for (int i = 0; i < count; ++i) {
        series.x[std::size_t(i)] = i * 1e-3;
        series.y[std::size_t(i)] = std::sin(i * 1e-3) + 0.1 * std::sin(i * 0.37);
    }
    figure.series = {std::move(series)};

    PlotView view;
    QElapsedTimer timer;
    timer.start();
    view.setFigure(std::move(figure));
    const qint64 setMs = timer.restart();
    const QImage image = view.renderImage(QSize(800, 500));
    const qint64 renderMs = timer.restart();
    QCOMPARE(image.size(), QSize(800, 500));
    QVERIFY(containsColour(image, QColor(0x1f, 0x77, 0xb4), 12)); // first palette colour is drawn

    showAndLayOut(view);
    timer.restart();
    view.customPlot()->replot(QCustomPlot::rpImmediateRefresh);
    const qint64 replotMs = timer.elapsed();
    qInfo("10^6 points: setFigure %lld ms, renderImage %lld ms, replot %lld ms", setMs, renderMs, replotMs);
    QVERIFY2(renderMs < 3000 && replotMs < 3000, "adaptive sampling should keep a 10^6-point replot fast");
}

void TestPlotView::millionPointCurveRenders()
{
    // x not monotonic: drawn as a parametric curve in point order (a phase portrait).
    Figure figure;
    figure.equalAspect = true;
    Series spiral = makeSeries("spiral");
    const int count = 1'000'000;
    spiral.x.resize(count);
    spiral.y.resize(count);
    for (int i = 0; i < count; ++i) {
        const double t = i * 1e-4;
        spiral.x[std::size_t(i)] = std::exp(-0.02 * t) * std::cos(t);
        spiral.y[std::size_t(i)] = std::exp(-0.02 * t) * std::sin(t);
    }
    figure.series = {std::move(spiral)};
    PlotView view;
    view.setFigure(std::move(figure));
    QElapsedTimer timer;
    timer.start();
    const QImage image = view.renderImage(QSize(600, 600));
    qInfo("10^6-point curve: renderImage %lld ms", timer.elapsed());
    QVERIFY(containsColour(image, QColor(0x1f, 0x77, 0xb4), 12));
}

void TestPlotView::nanIsRejectedNamingTheSeries()
{
    Figure figure = oscillatorFigure();
    figure.series[0].name = "x(t)";
    figure.series[0].y[17] = std::numeric_limits<double>::quiet_NaN();
    QCOMPARE(invalidArgumentMessage(figure), std::string("series 'x(t)' point 17 is not finite"));

    PlotView view;
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, view.setFigure(figure));
    QVERIFY(view.customPlot()->plottableCount() == 0); // nothing of it was plotted
}

void TestPlotView::otherBadDataIsRejected()
{
    Figure infinite = oscillatorFigure();
    infinite.series[1].x[3] = std::numeric_limits<double>::infinity();
    QCOMPARE(invalidArgumentMessage(infinite), std::string("series 'v(t)' point 3 is not finite"));

    Figure mismatched = oscillatorFigure();
    mismatched.series[1].y.pop_back();
    QCOMPARE(invalidArgumentMessage(mismatched), std::string("series 'v(t)' has 201 x values but 200 y values"));

    Figure logarithmic = oscillatorFigure();
    logarithmic.logY = true;
    for (Series& series : logarithmic.series)
        for (double& y : series.y)
            y = 2.0 + y;
    logarithmic.series[0].y[5] = 0.0;
    QCOMPARE(invalidArgumentMessage(logarithmic),
             std::string("series 'x(t)' point 5 has y = 0, which a logarithmic axis cannot show"));

    Figure badColour = oscillatorFigure();
    badColour.series[0].color = "red";
    QCOMPARE(invalidArgumentMessage(badColour), std::string("series 'x(t)' has colour 'red', expected #rrggbb"));
}

void TestPlotView::rejectedFigureLeavesPlotUntouched()
{
    PlotView view;
    view.setFigure(oscillatorFigure());
    Figure bad = oscillatorFigure();
    bad.title = "bad";
    bad.series[0].x[0] = std::nan("");
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, view.setFigure(bad));
    QCOMPARE(view.figure().title, std::string("Oscillator"));
    QCOMPARE(view.customPlot()->plottableCount(), 2);
}

void TestPlotView::paletteAndExplicitColours()
{
    Figure figure = oscillatorFigure();
    figure.series[0].color = "#123456";
    PlotView view;
    view.setFigure(figure);
    QCOMPARE(view.customPlot()->plottable(0)->pen().color(), QColor(0x12, 0x34, 0x56));
    // The first series without a colour takes the palette's first colour.
    QCOMPARE(view.customPlot()->plottable(1)->pen().color(), QColor(0x1f, 0x77, 0xb4));
    QCOMPARE(view.customPlot()->plottable(1)->pen().style(), Qt::CustomDashLine);
}

void TestPlotView::titleFollowsFigure()
{
    PlotView view;
    QCustomPlot* plot = view.customPlot();
    view.setFigure(oscillatorFigure());
    QCOMPARE(plot->plotLayout()->rowCount(), 2); // title row + axis rect
    Figure untitled = oscillatorFigure();
    untitled.title.clear();
    view.setFigure(untitled);
    QCOMPARE(plot->plotLayout()->rowCount(), 1);
    view.setFigure(oscillatorFigure());
    QCOMPARE(plot->plotLayout()->rowCount(), 2);
    view.clear();
    QCOMPARE(plot->plottableCount(), 0);
    QVERIFY(view.figure().series.empty());
    QVERIFY(!view.renderImage(QSize(300, 200)).isNull()); // an empty plot still renders
}

void TestPlotView::legendClickTogglesSeries()
{
    PlotView view;
    view.setFigure(oscillatorFigure());
    showAndLayOut(view);
    QCustomPlot* plot = view.customPlot();
    QVERIFY(plot->legend->visible());
    QCOMPARE(plot->legend->itemCount(), 2);
    QSignalSpy spy(&view, &PlotView::seriesVisibilityChanged);

    const QPoint entry = plot->legend->item(1)->outerRect().center();
    QTest::mouseClick(plot, Qt::LeftButton, {}, entry);
    QVERIFY(!view.isSeriesVisible(1));
    QVERIFY(!plot->plottable(1)->visible());
    QVERIFY(view.isSeriesVisible(0));
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.at(0).at(0).toInt(), 1);
    QCOMPARE(spy.at(0).at(1).toBool(), false);
    // The hidden series is not in an exported image either.
    QVERIFY(!containsColour(view.renderImage(QSize(800, 500)), QColor(0xd6, 0x27, 0x28), 10));

    QTest::qWait(QApplication::doubleClickInterval() + 50); // a second click, not a double-click
    QTest::mouseClick(plot, Qt::LeftButton, {}, entry);
    QVERIFY(view.isSeriesVisible(1));
    QCOMPARE(spy.count(), 2);
}

void TestPlotView::resetViewCoversData()
{
    Figure figure = oscillatorFigure();
    figure.series[1].y[50] = 7.5; // a spike the view must include
    PlotView view;
    view.setFigure(figure);
    view.customPlot()->xAxis->setRange(3, 4);
    view.customPlot()->yAxis->setRange(0.1, 0.2);
    view.resetView();
    auto [xLow, xHigh] = view.xRange();
    auto [yLow, yHigh] = view.yRange();
    QVERIFY(xLow <= 0.0 && xHigh >= 10.0);
    QVERIFY(yLow <= -2.0 && yHigh >= 7.5);
    QVERIFY(yHigh - yLow < 1.3 * 9.5); // a margin, not a wild range

    // Hidden series are left out of the rescale.
    view.setSeriesVisible(1, false);
    view.resetView();
    std::tie(yLow, yHigh) = view.yRange();
    QVERIFY(yLow <= -1.0 && yHigh >= 1.0);
    QVERIFY(yHigh < 2.0);
}

void TestPlotView::doubleClickResetsView()
{
    PlotView view;
    view.setFigure(oscillatorFigure());
    showAndLayOut(view);
    QCustomPlot* plot = view.customPlot();
    plot->xAxis->setRange(4, 5);
    plot->yAxis->setRange(-0.1, 0.1);
    plot->replot();
    // Away from the legend (top right), inside the axis rect.
    const QRect area = plot->axisRect()->rect();
    QTest::mouseDClick(plot, Qt::LeftButton, {}, QPoint(area.left() + 30, area.bottom() - 30));
    auto [xLow, xHigh] = view.xRange();
    auto [yLow, yHigh] = view.yRange();
    QVERIFY(xLow <= 0.0 && xHigh >= 10.0);
    QVERIFY(yLow <= -2.0 && yHigh >= 2.0);
}

void TestPlotView::wheelZoomsPerAxisOverAnAxis()
{
    PlotView view;
    view.setFigure(oscillatorFigure());
    showAndLayOut(view);
    QCustomPlot* plot = view.customPlot();
    auto wheelAt = [plot](QPoint position) {
        QWheelEvent wheel(QPointF(position), QPointF(plot->mapToGlobal(position)), QPoint(), QPoint(0, 120),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(plot, &wheel);
    };
    const QRect area = plot->axisRect()->rect();
    const auto x0 = view.xRange();
    const auto y0 = view.yRange();

    // Over the x tick labels: only x zooms in.
    wheelAt(QPoint(area.center().x(), area.bottom() + 10));
    QVERIFY(view.xRange().second - view.xRange().first < 0.95 * (x0.second - x0.first));
    QCOMPARE(view.yRange(), y0);

    // Over the y tick labels: only y.
    const auto x1 = view.xRange();
    wheelAt(QPoint(area.left() - 12, area.center().y()));
    QVERIFY(view.yRange().second - view.yRange().first < 0.95 * (y0.second - y0.first));
    QCOMPARE(view.xRange(), x1);

    // Inside the axis rect: both.
    const auto y2 = view.yRange();
    wheelAt(QPoint(area.center().x() - 100, area.center().y() + 50));
    QVERIFY(view.xRange().second - view.xRange().first < x1.second - x1.first);
    QVERIFY(view.yRange().second - view.yRange().first < y2.second - y2.first);
}

void TestPlotView::equalAspectHasEqualScales()
{
    Figure figure;
    figure.equalAspect = true;
    Series circle = makeSeries("circle");
    for (int i = 0; i <= 360; ++i) {
        circle.x.push_back(std::cos(i * M_PI / 180));
        circle.y.push_back(0.5 * std::sin(i * M_PI / 180));
    }
    figure.series = {circle};
    PlotView view;
    view.setFigure(figure);
    auto unitsPerPixel = [&view](Qt::Orientation orientation) {
        QCPAxisRect* rect = view.customPlot()->axisRect();
        return orientation == Qt::Horizontal ? view.customPlot()->xAxis->range().size() / rect->width()
                                             : view.customPlot()->yAxis->range().size() / rect->height();
    };
    showAndLayOut(view);
    QVERIFY(std::abs(unitsPerPixel(Qt::Horizontal) / unitsPerPixel(Qt::Vertical) - 1.0) < 0.01);
    auto [xLow, xHigh] = view.xRange();
    auto [yLow, yHigh] = view.yRange();
    QVERIFY(xLow <= -1.0 && xHigh >= 1.0 && yLow <= -0.5 && yHigh >= 0.5);

    // A tall export keeps equal scales at its own size...
    QImage tall = view.renderImage(QSize(300, 700));
    QVERIFY(!tall.isNull());
    // ...and the widget is laid out for its own size again afterwards.
    view.customPlot()->replot();
    QVERIFY(std::abs(unitsPerPixel(Qt::Horizontal) / unitsPerPixel(Qt::Vertical) - 1.0) < 0.01);
    // Resizing keeps the scales equal.
    view.resize(500, 600);
    QTest::qWait(50);
    view.customPlot()->replot();
    QVERIFY(std::abs(unitsPerPixel(Qt::Horizontal) / unitsPerPixel(Qt::Vertical) - 1.0) < 0.01);
}

void TestPlotView::logYUsesLogarithmicAxis()
{
    Figure figure;
    figure.logY = true;
    Series decay = makeSeries("residual");
    for (int k = 0; k <= 20; ++k) {
        decay.x.push_back(k);
        decay.y.push_back(std::pow(10.0, -k * 0.5));
    }
    figure.series = {decay};
    PlotView view;
    view.setFigure(figure);
    QCOMPARE(view.customPlot()->yAxis->scaleType(), QCPAxis::stLogarithmic);
    auto [yLow, yHigh] = view.yRange();
    QVERIFY(yLow > 0 && yLow <= 1e-10 && yHigh >= 1.0 && yHigh < 10.0);
    QVERIFY(countNonWhitePixels(view.renderImage(QSize(500, 350))) > 1000);

    figure.logY = false;
    view.setFigure(figure);
    QCOMPARE(view.customPlot()->yAxis->scaleType(), QCPAxis::stLinear);
}

void TestPlotView::hoverShowsNearestPoint()
{
    PlotView view;
    view.setFigure(oscillatorFigure());
    showAndLayOut(view);
    QCustomPlot* plot = view.customPlot();
    QSignalSpy spy(&view, &PlotView::pointHovered);

    // Point 20 of x(t): t = 1, cos(1). Aim a few pixels off it.
    const QPoint onPoint(qRound(plot->xAxis->coordToPixel(1.0)) + 2, qRound(plot->yAxis->coordToPixel(std::cos(1.0))) - 2);
    hoverAt(plot, onPoint);
    QVERIFY(!view.hoverReadout().isEmpty());
    QVERIFY2(view.hoverReadout().contains(QStringLiteral("x(t)")), qPrintable(view.hoverReadout()));
    QVERIFY2(view.hoverReadout().contains(QStringLiteral("t [s] = 1")), qPrintable(view.hoverReadout()));
    QVERIFY2(view.hoverReadout().contains(QStringLiteral("state = 0.540302")), qPrintable(view.hoverReadout()));
    QVERIFY(!spy.isEmpty());
    QCOMPARE(spy.last().at(0).toInt(), 0);

    // Hidden series are not hovered: hide x(t) and the nearest point is on v(t) or none.
    view.setSeriesVisible(0, false);
    hoverAt(plot, onPoint + QPoint(1, 0));
    QVERIFY(!view.hoverReadout().contains(QStringLiteral("x(t)")));
    view.setSeriesVisible(0, true);

    // Far from every point (bottom left: x(t) ≈ 1 and v(t) ≈ -0.6 there): no readout.
    const QRect area = plot->axisRect()->rect();
    const QPoint empty(qRound(plot->xAxis->coordToPixel(0.3)), area.bottom() - 3);
    hoverAt(plot, empty);
    QVERIFY(view.hoverReadout().isEmpty());
    QCOMPARE(spy.last().at(0).toInt(), -1);
}

void TestPlotView::exportPngHasRequestedSize()
{
    QTemporaryDir directory;
    PlotView view;
    view.setFigure(oscillatorFigure());
    const QString path = directory.filePath(QStringLiteral("plot.png"));
    QString error;
    QVERIFY2(view.exportPng(path, QSize(640, 400), 1.0, &error), qPrintable(error));
    const QImage image(path);
    QCOMPARE(image.size(), QSize(640, 400));
    QVERIFY(countNonWhitePixels(image) > 2000);

    const QString doubled = directory.filePath(QStringLiteral("plot@2x.png"));
    QVERIFY2(view.exportPng(doubled, QSize(640, 400), 2.0, &error), qPrintable(error));
    QCOMPARE(QImage(doubled).size(), QSize(1280, 800));

    QVERIFY(!view.exportPng(QStringLiteral("/nonexistent-dir/plot.png"), QSize(640, 400), 1.0, &error));
    QVERIFY2(error.contains(QStringLiteral("/nonexistent-dir/plot.png")), qPrintable(error));
}

void TestPlotView::exportSvgIsValid()
{
    QTemporaryDir directory;
    PlotView view;
    view.setFigure(oscillatorFigure());
    const QString path = directory.filePath(QStringLiteral("plot.svg"));
    QString error;
    QVERIFY2(view.exportSvg(path, QSize(640, 400), &error), qPrintable(error));
    QVERIFY(fileStart(path, 200).contains("<svg") || fileStart(path, 400).contains("<svg"));
    QSvgRenderer renderer(path);
    QVERIFY(renderer.isValid());
    QCOMPARE(renderer.defaultSize(), QSize(640, 400));
    QImage drawn(640, 400, QImage::Format_RGB32);
    drawn.fill(Qt::white);
    QPainter painter(&drawn);
    renderer.render(&painter);
    painter.end();
    QVERIFY(countNonWhitePixels(drawn) > 2000);
    QVERIFY(containsColour(drawn, QColor(0x1f, 0x77, 0xb4), 12));
}

void TestPlotView::exportPdfIsValid()
{
    QTemporaryDir directory;
    PlotView view;
    view.setFigure(oscillatorFigure());
    const QString path = directory.filePath(QStringLiteral("plot.pdf"));
    QString error;
    QVERIFY2(view.exportPdf(path, QSizeF(160, 100), PlotView::PageUnit::Millimetre, &error), qPrintable(error));
    QVERIFY(fileStart(path, 5) == "%PDF-");
    QVERIFY(QFileInfo(path).size() > 2000);

    const QString pdfinfo = QStandardPaths::findExecutable(QStringLiteral("pdfinfo"));
    if (pdfinfo.isEmpty())
        return;
    QProcess process;
    process.start(pdfinfo, {path});
    QVERIFY(process.waitForFinished(20000));
    const QString info = QString::fromUtf8(process.readAllStandardOutput());
    QVERIFY2(info.contains(QRegularExpression(QStringLiteral("Pages:\\s+1\\b"))), qPrintable(info));
    // 160 × 100 mm = 453.5 × 283.5 pt, landscape.
    const QRegularExpressionMatch size =
        QRegularExpression(QStringLiteral("Page size:\\s+([0-9.]+) x ([0-9.]+) pts")).match(info);
    QVERIFY2(size.hasMatch(), qPrintable(info));
    QVERIFY(std::abs(size.captured(1).toDouble() - 453.5) < 1.5);
    QVERIFY(std::abs(size.captured(2).toDouble() - 283.5) < 1.5);
}

void TestPlotView::exportCsvSharedXRoundTrips()
{
    Figure figure;
    figure.xLabel = "t [s]";
    const std::vector<double> x = {0.0, 0.1, 1.0 / 3.0, 1e-300, -2.5e10};
    figure.series = {makeSeries("a, first", x, {1.0, -0.0, 2.0 / 3.0, 6.02214076e23, 5e-324}),
                     makeSeries("b \"quoted\"", x, {3.0, 4.0, M_PI, -M_E, 1e308})};
    QTemporaryDir directory;
    const QString path = directory.filePath(QStringLiteral("data.csv"));
    PlotView view;
    view.setFigure(figure);
    QString error;
    QVERIFY2(view.exportCsv(path, &error), qPrintable(error));
    const auto records = readCsv(path);
    QCOMPARE(records.size(), std::size_t(6));
    QCOMPARE(records[0], (std::vector<QString>{QStringLiteral("t [s]"), QStringLiteral("a, first"),
                                               QStringLiteral("b \"quoted\"")}));
    for (std::size_t row = 0; row < x.size(); ++row) {
        QCOMPARE(records[row + 1].size(), std::size_t(3));
        // strtod, not stod: stod rejects the subnormal 5e-324 with out_of_range.
        for (std::size_t column = 0; column < 3; ++column) {
            const double expected = column == 0 ? x[row] : figure.series[column - 1].y[row];
            const std::string text = records[row + 1][column].toStdString();
            QCOMPARE(std::strtod(text.c_str(), nullptr), expected);
        }
    }
}

void TestPlotView::exportCsvSeparateXPadsRows()
{
    Figure figure;
    figure.series = {makeSeries("short", {1, 2, 3}, {10, 20, 30}),
                     makeSeries("long", {0.5, 1.5, 2.5, 3.5, 4.5}, {-1, -2, -3, -4, -5})};
    QTemporaryDir directory;
    const QString path = directory.filePath(QStringLiteral("data.csv"));
    QString error;
    QVERIFY2(writeFigureCsv(figure, path, &error), qPrintable(error));
    const auto records = readCsv(path);
    QCOMPARE(records.size(), std::size_t(6));
    QCOMPARE(records[0], (std::vector<QString>{QStringLiteral("short x"), QStringLiteral("short y"),
                                               QStringLiteral("long x"), QStringLiteral("long y")}));
    QCOMPARE(records[1], (std::vector<QString>{QStringLiteral("1"), QStringLiteral("10"), QStringLiteral("0.5"),
                                               QStringLiteral("-1")}));
    QCOMPARE(records[5], (std::vector<QString>{QString(), QString(), QStringLiteral("4.5"), QStringLiteral("-5")}));
    QVERIFY(fileStart(path, 100).contains("short x,short y,long x,long y\r\n"));
}

void TestPlotView::tableCsvIsQuoted()
{
    Table table;
    table.columns = {"name", "value"};
    table.rows = {{"plain", "1.5"}, {"say \"hi\", then", "line\nbreak"}, {"short row"}};
    QTemporaryDir directory;
    const QString path = directory.filePath(QStringLiteral("table.csv"));
    QString error;
    QVERIFY2(writeTableCsv(table, path, &error), qPrintable(error));
    QCOMPARE(fileStart(path, 1000),
             QByteArray("name,value\r\nplain,1.5\r\n\"say \"\"hi\"\", then\",\"line\nbreak\"\r\nshort row,\r\n"));
}

void TestPlotView::exportFigureFilesWritesEveryFormat()
{
    QTemporaryDir directory;
    const QString target = directory.filePath(QStringLiteral("run/figures")); // created on demand
    QString error;
    const QStringList written =
        exportFigureFiles(oscillatorFigure(), target, {QStringLiteral("png"), QStringLiteral("svg"),
                                                       QStringLiteral("PDF"), QStringLiteral("csv")},
                          QSize(900, 560), &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QCOMPARE(written.size(), 4);
    for (const char* extension : {"png", "svg", "pdf", "csv"})
        QVERIFY(written.contains(QDir(target).filePath(QStringLiteral("oscillator.") + QLatin1String(extension))));
    QCOMPARE(QImage(QDir(target).filePath(QStringLiteral("oscillator.png"))).size(), QSize(900, 560));
    QVERIFY(QSvgRenderer(QDir(target).filePath(QStringLiteral("oscillator.svg"))).isValid());
    QVERIFY(fileStart(QDir(target).filePath(QStringLiteral("oscillator.pdf")), 5) == "%PDF-");
    QCOMPARE(readCsv(QDir(target).filePath(QStringLiteral("oscillator.csv"))).size(), std::size_t(202));
}

void TestPlotView::exportFigureFilesReportsErrors()
{
    QTemporaryDir directory;
    QString error;
    QVERIFY(exportFigureFiles(oscillatorFigure(), directory.path(), {QStringLiteral("bmp")}, {}, &error).isEmpty());
    QVERIFY2(error.contains(QStringLiteral("bmp")), qPrintable(error));

    Figure bad = oscillatorFigure();
    bad.series[0].y[3] = std::numeric_limits<double>::quiet_NaN();
    error.clear();
    QVERIFY(exportFigureFiles(bad, directory.path(), {QStringLiteral("csv")}, {}, &error).isEmpty());
    QVERIFY2(error.contains(QStringLiteral("series 'x(t)' point 3 is not finite")), qPrintable(error));
    QVERIFY(!QFileInfo::exists(directory.filePath(QStringLiteral("oscillator.csv"))));
}

QTEST_MAIN(TestPlotView)
#include "test_plotview.moc"
