// SPDX-License-Identifier: GPL-3.0-or-later
//
// TrendView on synthetic data: bounded memory, one replot per frame however many samples
// arrive (also from a producer thread), limits drawn where they are, the cursor readout
// equal to the closed-form value, history fetched when the view goes before memory.
#include "TrendView.h"

#include <qcustomplot.h>

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <atomic>
#include <cmath>
#include <thread>

using namespace verstak;

namespace {

TrendPen makePen(const QString& tag, const QString& unit, double low = NAN, double high = NAN)
{
    TrendPen pen;
    pen.tag = tag;
    pen.unit = unit;
    pen.lowLimit = low;
    pen.highLimit = high;
    return pen;
}

} // namespace

class TestTrendView : public QObject
{
    Q_OBJECT

private slots:
    void memoryIsBounded()
    {
        TrendView trend;
        const int pen = trend.addPen(makePen("FT-101", "kmol/h"));
        trend.setCapacity(100);
        for (int i = 0; i < 1000; ++i)
            trend.append(pen, i, 0.5 * i);
        trend.flushPending();
        QCOMPARE(trend.bufferedSamples(pen), 100);
        QCOMPARE(trend.bufferedTimeRange(pen).first, 900.0);
        QCOMPARE(trend.bufferedTimeRange(pen).second, 999.0);
        // Non-finite values and samples older than the latest are dropped, not plotted.
        trend.append(pen, 1000, std::nan(""));
        trend.append(pen, 500, 1.0);
        trend.flushPending();
        QCOMPARE(trend.bufferedSamples(pen), 100);
        QCOMPARE(trend.bufferedTimeRange(pen).second, 999.0);
    }

    void redrawsAreCoalesced()
    {
        TrendView trend;
        trend.resize(700, 400);
        trend.show();
        QVERIFY(QTest::qWaitForWindowExposed(&trend));
        for (int i = 0; i < 3; ++i)
            trend.addPen(makePen(QStringLiteral("T-%1").arg(i), "K"));
        QTest::qWait(100);
        const int before = trend.replotCount();
        // 30 000 samples without the event loop running: one frame moves them all.
        for (int i = 0; i < 10000; ++i)
            trend.appendFrame(i, {double(i), 2.0 * i, 3.0 * i});
        QTest::qWait(150);
        const int afterBurst = trend.replotCount() - before;
        QVERIFY2(afterBurst >= 1 && afterBurst <= 2, qPrintable(QString::number(afterBurst)));
        QCOMPARE(trend.bufferedSamples(2), 10000);

        // A producer thread appending for ~300 ms: at most one replot per 40 ms frame.
        const int beforeThread = trend.replotCount();
        std::atomic<bool> done{false};
        QElapsedTimer clock;
        clock.start();
        std::thread producer([&] {
            for (int i = 10000; i < 13000; ++i) {
                trend.appendFrame(i, {double(i), 2.0 * i, 3.0 * i});
                if (i % 100 == 0)
                    std::this_thread::sleep_for(std::chrono::milliseconds(10));
            }
            done = true;
        });
        QTRY_VERIFY_WITH_TIMEOUT(done.load(), 10000);
        producer.join();
        QTest::qWait(100);
        const double elapsedMs = double(clock.elapsed());
        const int threadReplots = trend.replotCount() - beforeThread;
        qInfo("3 pens × 3000 samples from a thread in %.0f ms: %d replots", elapsedMs, threadReplots);
        QVERIFY(threadReplots >= 1);
        QVERIFY2(threadReplots <= elapsedMs / 40.0 + 2, qPrintable(QString::number(threadReplots)));
        QCOMPARE(trend.bufferedSamples(0), 13000);
        QCOMPARE(trend.valueAt(2, 12345), 3.0 * 12345);
        // Following: the time axis ends at the latest sample.
        QVERIFY(trend.isFollowing());
        QCOMPARE(trend.customPlot()->xAxis->range().upper, 12999.0);
    }

    void limitsAreDrawn()
    {
        TrendView trend;
        trend.resize(700, 400);
        const QColor colour(0x20, 0x60, 0xd0);
        TrendPen pen = makePen("AT-102", "mol/mol", 2.0, 8.0);
        pen.color = colour;
        const int index = trend.addPen(pen);
        for (int i = 0; i <= 100; ++i)
            trend.append(index, i, 5.0 + 2.0 * std::sin(i / 10.0));
        trend.show();
        QVERIFY(QTest::qWaitForWindowExposed(&trend));
        trend.flushPending();
        QCustomPlot* plot = trend.customPlot();
        plot->replot();
        // The value axis fits the limits as well as the data (3..7).
        QVERIFY(plot->yAxis->range().lower < 2.0 && plot->yAxis->range().upper > 8.0);
        const QImage image = plot->grab().toImage();
        if (qEnvironmentVariableIsSet("TREND_DEBUG_IMAGE"))
            image.save(qEnvironmentVariable("TREND_DEBUG_IMAGE"));
        for (double limit : {2.0, 8.0}) {
            const int y = qRound(plot->yAxis->coordToPixel(limit));
            int penPixels = 0;
            for (int x = plot->axisRect()->left() + 5; x < plot->axisRect()->right() - 5; ++x) {
                for (int dy = -1; dy <= 1; ++dy) {
                    const QColor c = image.pixelColor(x, y + dy);
                    // The pen's blue (antialiased lighter), not the grey grid or white.
                    if (c.blue() - c.red() > 50) {
                        ++penPixels;
                        break;
                    }
                }
            }
            // Dashed (6 on, 4 off): about 60 % of the row is the line's colour, not all of it
            // (the legend may cover some of the upper line).
            const int width = plot->axisRect()->width() - 10;
            QVERIFY2(penPixels > width * 0.3 && penPixels < width * 0.85,
                     qPrintable(QStringLiteral("limit %1: %2 of %3").arg(limit).arg(penPixels).arg(width)));
        }
        // A report's snapshot has the limits as dashed lines over the data's span.
        const Figure withLimits = trend.snapshot(true);
        QCOMPARE(withLimits.series.size(), std::size_t(3));
        QVERIFY(withLimits.series[2].dashed);
        QCOMPARE(withLimits.series[2].y, (std::vector<double>{8.0, 8.0}));
        QCOMPARE(withLimits.series[2].x, (std::vector<double>{0.0, 100.0}));
        QCOMPARE(trend.snapshot().series.size(), std::size_t(1));
        // Removing the limits removes the lines.
        trend.setLimits(index, NAN, NAN);
        trend.flushPending();
        int lines = 0;
        for (int i = 0; i < plot->itemCount(); ++i)
            if (qobject_cast<QCPItemStraightLine*>(plot->item(i)) && plot->item(i)->visible())
                ++lines;
        QCOMPARE(lines, 0); // the cursor line is hidden
    }

    void cursorReadoutEqualsPenValue()
    {
        TrendView trend;
        const int line = trend.addPen(makePen("FC-103", "kmol/h"));
        const int wave = trend.addPen(makePen("TT-101", "K"));
        for (int i = 0; i <= 200; ++i) {
            trend.append(line, i, 2.0 * i + 1.0);
            trend.append(wave, i, std::sin(0.1 * i));
        }
        trend.flushPending();
        trend.setCursorTime(70.25);
        // Linear pen: interpolation is exact, 2·70.25 + 1.
        QCOMPARE(trend.valueAt(line, 70.25), 141.5);
        QVERIFY(trend.cursorReadout().contains(QStringLiteral("141.5 kmol/h")));
        // At a sample time the readout is the sample itself.
        trend.setCursorTime(70.0);
        QCOMPARE(trend.valueAt(wave, 70.0), std::sin(7.0));
        QVERIFY2(trend.cursorReadout().contains(QString::fromStdString(formatNumber(std::sin(7.0), 5)) + " K"),
                 qPrintable(trend.cursorReadout()));
        QVERIFY(trend.cursorReadout().startsWith(QStringLiteral("t = 0:01:10")));
        QVERIFY(std::isnan(trend.valueAt(line, 500.0)));
    }

    void heldPenIsReadAndDrawnAsSteps()
    {
        TrendView trend;
        TrendPen state = makePen("PL-STATE", "");
        state.held = true;
        const int held = trend.addPen(state);
        const int linear = trend.addPen(makePen("FC-103", "kmol/h"));
        for (int i = 0; i <= 10; ++i) {
            trend.append(held, i, i % 3);
            trend.append(linear, i, i % 3);
        }
        trend.flushPending();
        // Between the samples at 4 (state 1) and 5 (state 2) the held pen stays at 1.
        QCOMPARE(trend.valueAt(held, 4.75), 1.0);
        QCOMPARE(trend.valueAt(linear, 4.75), 1.75);
        QCOMPARE(trend.valueAt(held, 5.0), 2.0);
        QCOMPARE(trend.customPlot()->graph(0)->lineStyle(), QCPGraph::lsStepLeft);
    }

    void scrollingBackFetchesHistory()
    {
        TrendView trend;
        trend.resize(700, 400);
        const int pen = trend.addPen(makePen("LT-101", "%"));
        trend.setCapacity(100);
        int calls = 0;
        double askedFrom = 0, askedTo = 0;
        // The archive: y = 3t − 7 at every second, decimated to maxPoints as a real one would.
        trend.setHistoryProvider([&](const QString& tag, double t0, double t1, int maxPoints) {
            ++calls;
            askedFrom = t0;
            askedTo = t1;
            QVector<QPointF> points;
            if (tag != QLatin1String("LT-101"))
                return points;
            const double first = std::max(0.0, std::ceil(t0));
            const int count = int(std::floor(t1) - first) + 1;
            const int step = maxPoints > 0 ? std::max(1, count / maxPoints) : 1;
            for (double t = first; t <= t1; t += step)
                points.append({t, 3.0 * t - 7.0});
            return points;
        });
        for (int i = 0; i < 1000; ++i)
            trend.append(pen, i, 3.0 * i - 7.0);
        trend.show();
        QVERIFY(QTest::qWaitForWindowExposed(&trend));
        trend.flushPending();
        QCOMPARE(calls, 0); // following: all visible data is in memory
        trend.showTimeRange(100, 300);
        QVERIFY(!trend.isFollowing());
        QCOMPARE(calls, 1);
        QVERIFY(askedFrom <= 100 && askedTo <= 900.0);
        QVERIFY(trend.historySamples(pen) > 50);
        QCOMPARE(trend.valueAt(pen, 150.5), 3.0 * 150.5 - 7.0);
        // A small pan stays in the cache; zooming out far asks again.
        trend.showTimeRange(90, 290);
        QCOMPARE(calls, 1);
        trend.showTimeRange(0, 950);
        QCOMPARE(calls, 2);
        // Back to following: the latest samples are visible again.
        trend.resetView();
        QVERIFY(trend.isFollowing());
        QCOMPARE(trend.customPlot()->xAxis->range().upper, 999.0);
    }

    void dragWhileStreamingStopsFollowing()
    {
        TrendView trend;
        trend.resize(700, 400);
        trend.setTimeWindow(100);
        const int pen = trend.addPen(makePen("FT-104", "kmol/h"));
        for (int i = 0; i <= 500; ++i)
            trend.append(pen, i, std::sin(0.05 * i));
        trend.show();
        QVERIFY(QTest::qWaitForWindowExposed(&trend));
        trend.flushPending();
        QCustomPlot* plot = trend.customPlot();
        QCOMPARE(plot->xAxis->range().upper, 500.0);
        // Drag the plot to the right: the view moves back in time and stops following.
        const QPoint centre = plot->axisRect()->rect().center();
        QTest::mousePress(plot, Qt::LeftButton, {}, centre);
        for (int dx = 10; dx <= 200; dx += 10) {
            QMouseEvent move(QEvent::MouseMove, QPointF(centre + QPoint(dx, 0)), plot->mapToGlobal(QPointF(centre + QPoint(dx, 0))),
                             Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(plot, &move);
        }
        QTest::mouseRelease(plot, Qt::LeftButton, {}, centre + QPoint(200, 0));
        QVERIFY(!trend.isFollowing());
        const QCPRange panned = plot->xAxis->range();
        QVERIFY(panned.upper < 480.0);
        // New data keeps arriving but the view stays where the user put it.
        for (int i = 501; i <= 600; ++i)
            trend.append(pen, i, std::sin(0.05 * i));
        trend.flushPending();
        QCOMPARE(plot->xAxis->range().upper, panned.upper);
        QCOMPARE(trend.bufferedTimeRange(pen).second, 600.0);
        // Double-click: follow the latest data again.
        QTest::mouseDClick(plot, Qt::LeftButton, {}, centre);
        QVERIFY(trend.isFollowing());
        QCOMPARE(plot->xAxis->range().upper, 600.0);
    }

    void csvHasTheBufferedData()
    {
        TrendView trend;
        trend.setLabels("reflux", "Reflux", "kmol/h");
        const int a = trend.addPen(makePen("FC-103", "kmol/h"));
        const int b = trend.addPen(makePen("FT-103", "kmol/h"));
        for (int i = 0; i < 50; ++i) {
            trend.append(a, i, i);
            trend.append(b, i, 2 * i);
        }
        trend.flushPending();
        QTemporaryDir dir;
        const QString path = dir.filePath("trend.csv");
        QString error;
        QVERIFY2(trend.exportCsv(path, &error), qPrintable(error));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QStringList lines = QString::fromUtf8(file.readAll()).split("\r\n", Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 51);
        QVERIFY(lines[0].contains("FC-103"));
        QCOMPARE(lines[50], QStringLiteral("49,49,98"));
        // setLabels after the pens keeps their data.
        trend.setLabels("reflux", "Reflux flow", "kmol/h");
        QCOMPARE(trend.bufferedSamples(b), 50);
        QVERIFY(trend.exportPng(dir.filePath("trend.png"), {600, 400}));
        QVERIFY(QImage(dir.filePath("trend.png")).width() == 600);
    }
};

QTEST_MAIN(TestTrendView)
#include "test_trendview.moc"
