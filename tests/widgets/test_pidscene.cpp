// SPDX-License-Identifier: GPL-3.0-or-later
//
// PidScene: instruments show values with units, clicks name the instrument, alarm colours
// (blinking until acknowledged), and the exported files.
#include "PidScene.h"

#include <QFile>
#include <QSignalSpy>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace verstak;

namespace {

void buildPlant(PidScene& pid)
{
    pid.addColumn({0, 0, 60, 320}, "K-1");
    pid.addCondenser({160, -40}, "T-1");
    pid.addDrum({230, 20, 80, 34}, "E-1");
    pid.addReboiler({100, 380}, "T-2");
    pid.addPump({260, 100}, "H-1");
    pid.addValve({330, 100}, "FV-103");
    pid.addPipe({{30, 0}, {30, -40}, {120, -40}}, PidScene::Line::Process);
    pid.addPipe({{200, -40}, {270, -40}, {270, 20}}, PidScene::Line::Process);
    pid.addPipe({{330, 60}, {330, 85}}, PidScene::Line::Signal);
    pid.addInstrument("FT-101", {-60, 150}, PidScene::Mounting::Field, "kmol/h", "Feed flow");
    pid.addInstrument("FC-103", {330, 40}, PidScene::Mounting::Panel, "kmol/h");
    pid.addInstrument("AT-102", {120, 250}, PidScene::Mounting::Field, "mol/mol");
}

} // namespace

class TestPidScene : public QObject
{
    Q_OBJECT

private slots:
    void valuesAndClicks()
    {
        PidScene pid;
        buildPlant(pid);
        QCOMPARE(pid.instrumentTags(), (QStringList{"AT-102", "FC-103", "FT-101"}));
        QCOMPARE(pid.valueText("FT-101"), QString());
        pid.setValue("FT-101", 98.6449);
        QCOMPARE(pid.valueText("FT-101"), QStringLiteral("98.64 kmol/h"));
        pid.setValue("AT-102", 0.99871, 3);
        QCOMPARE(pid.valueText("AT-102"), QStringLiteral("0.999 mol/mol"));
        pid.setValue("AT-102", std::nan(""));
        QCOMPARE(pid.valueText("AT-102"), QStringLiteral("— mol/mol"));
        pid.setValue("XX-999", 1.0); // unknown tags are ignored
        QVERIFY(!pid.hasInstrument("XX-999"));

        pid.resize(640, 480);
        pid.show();
        QVERIFY(QTest::qWaitForWindowExposed(&pid));
        pid.zoomToFit();
        QSignalSpy clicks(&pid, &PidScene::clicked);
        const QPoint onBubble = pid.mapFromScene(pid.instrumentPosition("FC-103"));
        QTest::mouseClick(pid.viewport(), Qt::LeftButton, {}, onBubble);
        QCOMPARE(clicks.count(), 1);
        QCOMPARE(clicks.at(0).at(0).toString(), QStringLiteral("FC-103"));
        // Empty space: no instrument.
        QTest::mouseClick(pid.viewport(), Qt::LeftButton, {}, pid.mapFromScene(QPointF(-60, -60)));
        QCOMPARE(clicks.count(), 1);
    }

    void alarmColoursBlinkUntilAcknowledged()
    {
        PidScene pid;
        buildPlant(pid);
        const QColor normal = pid.instrumentColor("FT-101");
        pid.setAlarm("FT-101", PidScene::Alarm::High, false);
        QCOMPARE(pid.alarm("FT-101"), PidScene::Alarm::High);
        QVERIFY(!pid.isAcknowledged("FT-101"));
        // Unacknowledged: the outline alternates between the alarm colour and the normal one.
        QSet<QRgb> seen;
        for (int i = 0; i < 6; ++i) {
            seen.insert(pid.instrumentColor("FT-101").rgb());
            QTest::qWait(260);
        }
        QCOMPARE(seen.size(), 2);
        QVERIFY(seen.contains(normal.rgb()));
        pid.setAlarm("FT-101", PidScene::Alarm::High, true);
        const QColor acknowledged = pid.instrumentColor("FT-101");
        QVERIFY(acknowledged != normal);
        QVERIFY(acknowledged.red() > 2 * acknowledged.green()); // red for high
        QTest::qWait(600);
        QCOMPARE(pid.instrumentColor("FT-101"), acknowledged); // steady
        pid.setAlarm("AT-102", PidScene::Alarm::Low, true);
        QVERIFY(pid.instrumentColor("AT-102") != acknowledged); // low is not high's colour
        pid.setAlarm("FT-101", PidScene::Alarm::Normal, false);
        QCOMPARE(pid.instrumentColor("FT-101"), normal);
        QVERIFY(pid.isAcknowledged("FT-101"));
    }

    void exports()
    {
        PidScene pid;
        buildPlant(pid);
        pid.setValue("FT-101", 100.0);
        QTemporaryDir dir;
        QString error;
        QVERIFY2(pid.exportImage(dir.filePath("pid.png"), &error), qPrintable(error));
        const QImage png(dir.filePath("pid.png"));
        QVERIFY(!png.isNull());
        // Something is drawn: not all white.
        int dark = 0;
        for (int y = 0; y < png.height(); y += 3)
            for (int x = 0; x < png.width(); x += 3)
                dark += qGray(png.pixel(x, y)) < 128;
        QVERIFY(dark > 100);
        QVERIFY2(pid.exportImage(dir.filePath("pid.svg"), &error), qPrintable(error));
        QVERIFY(QSvgRenderer(dir.filePath("pid.svg")).isValid());
        QVERIFY2(pid.exportImage(dir.filePath("pid.pdf"), &error), qPrintable(error));
        QFile pdf(dir.filePath("pid.pdf"));
        QVERIFY(pdf.open(QIODevice::ReadOnly));
        QVERIFY(pdf.read(5) == "%PDF-");
        QVERIFY(!pid.exportImage(dir.filePath("pid.bmpx"), &error));
        QVERIFY(error.contains("bmpx"));
    }
};

QTEST_MAIN(TestPidScene)
#include "test_pidscene.moc"
