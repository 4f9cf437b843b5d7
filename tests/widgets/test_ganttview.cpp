// SPDX-License-Identifier: GPL-3.0-or-later
//
// GanttView: utilisation against hand-computed values (overlaps counted once, waits not
// counted, bars clipped at the horizon), the bottleneck row, input checks, time-only
// zoom/pan, hover details, and PNG/SVG/PDF/CSV exports with their contents.
#include "GanttView.h"

#include <QFile>
#include <QImage>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <stdexcept>

using verstak::GanttBar;
using verstak::GanttCategory;
using verstak::GanttChart;
using verstak::GanttView;

namespace {

std::vector<GanttCategory> twoCategories()
{
    return {{QStringLiteral("type A"), QColor(0x1f77b4)}, {QStringLiteral("type B"), QColor(0xd62728)}};
}

// Row "press": busy [0,20] and [10,30] overlap → 30 s; a wait [30,50] does not count.
// Row "oven": busy [40,70] and [90,110], the second clipped at the horizon 100 → 40 s.
// Row "idle": nothing busy. Horizon 100 s: press 30 %, oven 40 %, idle 0 %.
GanttChart handChart(const QString& title)
{
    GanttChart chart;
    chart.title = title;
    chart.rows = {QStringLiteral("press"), QStringLiteral("oven"), QStringLiteral("idle")};
    chart.horizon = 100.0;
    chart.horizonLabel = QStringLiteral("end 100 s");
    chart.bars = {
        {0, 0.0, 20.0, QStringLiteral("J1"), 0, QStringLiteral("job 1 pressed"), true},
        {0, 10.0, 30.0, QStringLiteral("J2"), 1, QStringLiteral("job 2 pressed"), true},
        {0, 30.0, 50.0, QStringLiteral("J2"), 1, QStringLiteral("job 2 waits"), false},
        {1, 40.0, 70.0, QStringLiteral("J1"), 0, QStringLiteral("job 1 baked"), true},
        {1, 90.0, 110.0, QStringLiteral("J2"), 1, QStringLiteral("job 2 baked"), true},
    };
    return chart;
}

QByteArray readAll(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

} // namespace

class TestGanttView : public QObject
{
    Q_OBJECT

private slots:
    void utilisationMatchesHandComputation()
    {
        const GanttChart chart = handChart(QStringLiteral("best"));
        const std::vector<double> shares = verstak::ganttUtilisation(chart);
        QCOMPARE(shares.size(), std::size_t(3));
        QCOMPARE(shares[0], 0.30);
        QCOMPARE(shares[1], 0.40);
        QCOMPARE(shares[2], 0.0);
        QCOMPARE(verstak::ganttBottleneck(chart), 1);

        // Without an explicit horizon the latest bar end (110 s) is the denominator.
        GanttChart open = chart;
        open.horizon = 0.0;
        QCOMPARE(verstak::ganttHorizon(open), 110.0);
        QCOMPARE(verstak::ganttUtilisation(open)[1], 50.0 / 110.0);
    }

    void rejectsBadBars()
    {
        GanttView view;
        view.setCategories(twoCategories());
        view.setCharts({handChart(QStringLiteral("ok"))});
        QCOMPARE(view.charts().size(), std::size_t(1));

        GanttChart backwards = handChart(QStringLiteral("backwards"));
        backwards.bars[2].end = 25.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, view.setCharts({backwards}));
        GanttChart badRow = handChart(QStringLiteral("bad row"));
        badRow.bars[0].row = 3;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, view.setCharts({badRow}));
        GanttChart badCategory = handChart(QStringLiteral("bad category"));
        badCategory.bars[0].category = 2;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, view.setCharts({badCategory}));
        GanttChart notFinite = handChart(QStringLiteral("nan"));
        notFinite.bars[1].start = std::nan("");
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, view.setCharts({notFinite}));
        // A rejected chart leaves the view as it was.
        QCOMPARE(view.charts().front().title, QStringLiteral("ok"));
    }

    void zoomPanHoverOnTimeOnly()
    {
        GanttView view;
        view.setCategories(twoCategories());
        view.setCharts({handChart(QStringLiteral("best")), handChart(QStringLiteral("worst"))});
        view.resize(900, 400);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));

        // Reset view: from 0 to the latest end (110 s) plus 1 %.
        auto [from, to] = view.timeRange();
        QCOMPARE(from, 0.0);
        QVERIFY(std::abs(to - 111.1) < 1e-9);

        // Hover the centre of bar 3 of the second chart (oven, 40–70 s).
        const QPointF centre = view.barCentre(1, 3);
        QCOMPARE(view.barAt(centre), std::make_pair(1, 3));
        QSignalSpy hovered(&view, &GanttView::barHovered);
        QTest::mouseMove(&view, centre.toPoint());
        QTRY_VERIFY(!view.hoverText().isEmpty());
        QVERIFY(view.hoverText().contains(QStringLiteral("job 1 baked")));
        QVERIFY(view.hoverText().contains(QStringLiteral("oven")));
        QVERIFY(view.hoverText().contains(QStringLiteral("40")));
        QVERIFY(!hovered.isEmpty());
        QCOMPARE(hovered.last().at(0).toInt(), 1);
        QCOMPARE(hovered.last().at(1).toInt(), 3);

        // The wheel zooms the time axis around the cursor: the time under it stays put.
        const auto [a0, a1] = view.timeRange();
        QWheelEvent wheel(centre, view.mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        QApplication::sendEvent(&view, &wheel);
        const auto [b0, b1] = view.timeRange();
        QVERIFY(b1 - b0 < a1 - a0);
        QVERIFY(std::abs((b1 - b0) - 0.85 * (a1 - a0)) < 1e-9);
        QCOMPARE(view.barAt(centre), std::make_pair(1, 3)); // still the same bar under the cursor

        // Dragging pans time only.
        const QPointF start = centre;
        const QPointF end = centre + QPointF(100, 40);
        QMouseEvent press(QEvent::MouseButtonPress, start, view.mapToGlobal(start), Qt::LeftButton, Qt::LeftButton,
                          Qt::NoModifier);
        QApplication::sendEvent(&view, &press);
        QMouseEvent move(QEvent::MouseMove, end, view.mapToGlobal(end), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&view, &move);
        QMouseEvent release(QEvent::MouseButtonRelease, end, view.mapToGlobal(end), Qt::LeftButton, Qt::NoButton,
                            Qt::NoModifier);
        QApplication::sendEvent(&view, &release);
        const auto [c0, c1] = view.timeRange();
        QVERIFY(c0 < b0);
        QVERIFY(std::abs((c1 - c0) - (b1 - b0)) < 1e-9);

        view.resetView();
        QCOMPARE(view.timeRange().first, 0.0);
    }

    void exportsContainTheChart()
    {
        GanttView view;
        view.setCategories(twoCategories());
        view.setCharts({handChart(QStringLiteral("best schedule")), handChart(QStringLiteral("worst schedule"))});
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QString error;

        const QString png = dir.filePath(QStringLiteral("g.png"));
        QVERIFY2(view.exportPng(png, {800, 400}, 2.0, &error), qPrintable(error));
        const QImage image(png);
        QCOMPARE(image.size(), QSize(1600, 800));
        // The busy bars' colour is in the picture.
        int blue = 0;
        for (int y = 0; y < image.height(); y += 2)
            for (int x = 0; x < image.width(); x += 2)
                blue += image.pixel(x, y) == QColor(0x1f77b4).rgb();
        QVERIFY(blue > 100);

        const QString svg = dir.filePath(QStringLiteral("g.svg"));
        QVERIFY2(view.exportSvg(svg, {800, 400}, &error), qPrintable(error));
        const QByteArray svgText = readAll(svg);
        QVERIFY(svgText.contains("width=\"800\" height=\"400\""));
        for (const char* label : {"press", "oven", "idle", "best schedule", "worst schedule", "30.0 %", "40.0 %", "J1"})
            QVERIFY2(svgText.contains(label), label);

        const QString pdf = dir.filePath(QStringLiteral("g.pdf"));
        QVERIFY2(view.exportPdf(pdf, {297, 150}, GanttView::PageUnit::Millimetre, &error), qPrintable(error));
        const QByteArray pdfBytes = readAll(pdf);
        QVERIFY(pdfBytes.startsWith("%PDF-"));
        QVERIFY(pdfBytes.size() > 1000);

        const QString csv = dir.filePath(QStringLiteral("g.csv"));
        QVERIFY2(view.exportCsv(csv, &error), qPrintable(error));
        const QStringList lines = QString::fromUtf8(readAll(csv)).split(QStringLiteral("\r\n"), Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 1 + 2 * 5); // header + every bar of both charts
        QVERIFY(lines[0].startsWith(QStringLiteral("chart,row,start_s,end_s")));
        QVERIFY(lines.contains(QStringLiteral("best schedule,oven,90,110,20,J2,type B,1,job 2 baked")));
        QVERIFY(lines.contains(QStringLiteral("worst schedule,press,30,50,20,J2,type B,0,job 2 waits")));

        QVERIFY(!view.exportPng(dir.filePath(QStringLiteral("missing/dir/g.png")), {800, 400}, 1.0, &error));
        QVERIFY(!error.isEmpty());
    }
};

QTEST_MAIN(TestGanttView)
#include "test_ganttview.moc"
