// SPDX-License-Identifier: GPL-3.0-or-later
//
// HeatMapView: the cell colours at the two ends of the colour map and the hatched grey of a
// missing value, the cell under a position, input checks, and the PNG/SVG/PDF/CSV exports
// (through PaintExport's picture writers) with their sizes, resolution and contents.
#include "HeatMapView.h"

#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <limits>
#include <stdexcept>

using verstak::HeatMapView;

namespace {

QByteArray readAll(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

/// 2 rollers × 3 turns, 0…4 N, the last cell without a value.
HeatMapView::Data twoByThree()
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {QStringLiteral("Load per turn"), QStringLiteral("turn"), QStringLiteral("roller"),
            {QStringLiteral("1"), QStringLiteral("2"), QStringLiteral("3")},
            {QStringLiteral("A"), QStringLiteral("B")},
            {0.0, 1.0, 2.0, 3.0, 4.0, nan},
            QStringLiteral("N")};
}

bool near(QRgb a, QRgb b)
{
    return std::abs(qRed(a) - qRed(b)) <= 1 && std::abs(qGreen(a) - qGreen(b)) <= 1 && std::abs(qBlue(a) - qBlue(b)) <= 1;
}

// The layout's cell area for a 600 × 300 picture: 86 px left, 92 right, 30 top, 46 bottom.
QPoint cellCentre(int row, int column)
{
    const double w = (600.0 - 86 - 92) / 3, h = (300.0 - 30 - 46) / 2;
    return QPoint(qRound(86 + (column + 0.5) * w), qRound(30 + (row + 0.5) * h));
}

} // namespace

class TestHeatMapView : public QObject
{
    Q_OBJECT

private slots:
    void cellsTakeTheColourOfTheirValue()
    {
        HeatMapView view;
        view.setData(twoByThree());
        const QImage image = view.renderImage({600, 300}, 2.0);
        QCOMPARE(image.size(), QSize(1200, 600));
        QCOMPARE(image.devicePixelRatio(), 2.0);
        auto at = [&](int row, int column) { return image.pixel(cellCentre(row, column) * 2); };
        // Smallest value: the green end of RdYlGn; largest: the red end.
        QVERIFY(near(at(0, 0), qRgb(0x1a, 0x98, 0x50)));
        QVERIFY(near(at(1, 1), qRgb(0xd7, 0x30, 0x27)));
        // The middle value 2 lies half-way between the 3rd and 4th of six stops.
        QVERIFY(near(at(0, 2), qRgb((0xd9 + 0xfe + 1) / 2, (0xef + 0xe0) / 2, (0x8b + 0x8b) / 2)));
        // Reversed map: the smallest value is red.
        HeatMapView::Data reversed = twoByThree();
        reversed.smallIsGreen = false;
        view.setData(reversed);
        QVERIFY(near(view.renderImage({600, 300}).pixel(cellCentre(0, 0)), qRgb(0xd7, 0x30, 0x27)));
        // The missing value is hatched: both white and grey pixels in its cell.
        const QImage plain = view.renderImage({600, 300});
        int white = 0, grey = 0;
        const QPoint c = cellCentre(1, 2);
        for (int y = c.y() - 20; y < c.y() + 20; ++y)
            for (int x = c.x() - 20; x < c.x() + 20; ++x)
            {
                white += plain.pixel(x, y) == qRgb(255, 255, 255);
                grey += plain.pixel(x, y) == qRgb(0xb0, 0xb0, 0xb0);
            }
        QVERIFY(white > 100 && grey > 50);
    }

    void cellUnderThePointerAndInputChecks()
    {
        HeatMapView view;
        view.resize(600, 300);
        view.setData(twoByThree());
        QCOMPARE(view.cellAt(cellCentre(1, 2)), std::make_pair(1, 2));
        QCOMPARE(view.cellAt(cellCentre(0, 0)), std::make_pair(0, 0));
        QCOMPARE(view.cellAt(QPoint(10, 10)), std::make_pair(-1, -1));
        HeatMapView::Data bad = twoByThree();
        bad.values.pop_back();
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, view.setData(bad));
        QCOMPARE(view.data().values.size(), std::size_t(6)); // unchanged
    }

    void pngHasTheScaledSizeAndItsResolution()
    {
        HeatMapView view;
        view.setData(twoByThree());
        QString error;
        const QString png = dir_.filePath(QStringLiteral("m.png"));
        QVERIFY2(view.exportPng(png, {600, 300}, 2.0, &error), qPrintable(error));
        const QImage image(png);
        QCOMPARE(image.size(), QSize(1200, 600));
        QCOMPARE(image.dotsPerMeterX(), qRound(96.0 * 2.0 / 25.4 * 1000.0)); // 192 dpi
        QVERIFY(near(image.pixel(cellCentre(1, 1) * 2), qRgb(0xd7, 0x30, 0x27)));
        // A picture too large to allocate and a folder that does not exist: errors, no file.
        QVERIFY(!view.exportPng(dir_.filePath(QStringLiteral("huge.png")), {100000, 100000}, 4.0, &error));
        QCOMPARE(error, QStringLiteral("Cannot render a 100000×100000 image"));
        QVERIFY(!QFile::exists(dir_.filePath(QStringLiteral("huge.png"))));
        QVERIFY(!view.exportPng(dir_.filePath(QStringLiteral("missing/dir/m.png")), {600, 300}, 1.0, &error));
        QVERIFY(error.contains(QStringLiteral("missing/dir/m.png")));
    }

    void vectorAndCsvExportsHoldTheMap()
    {
        HeatMapView view;
        view.setData(twoByThree());
        QString error;
        const QString svg = dir_.filePath(QStringLiteral("m.svg"));
        QVERIFY2(view.exportSvg(svg, {600, 300}, &error), qPrintable(error));
        const QByteArray svgText = readAll(svg);
        QVERIFY(svgText.contains("width=\"600\" height=\"300\""));
        QVERIFY(svgText.contains("<title>Load per turn</title>"));
        for (const char* label : {"roller", "turn", ">A<", ">B<"})
            QVERIFY2(svgText.contains(label), label);

        const QString pdf = dir_.filePath(QStringLiteral("m.pdf"));
        QVERIFY2(view.exportPdf(pdf, {150, 75}, &error), qPrintable(error));
        QVERIFY(readAll(pdf).startsWith("%PDF-"));
        QVERIFY(QFileInfo(pdf).size() > 1000);

        const QString csv = dir_.filePath(QStringLiteral("m.csv"));
        QVERIFY2(view.exportCsv(csv, &error), qPrintable(error));
        const QStringList lines = QString::fromUtf8(readAll(csv)).split(QStringLiteral("\r\n"), Qt::SkipEmptyParts);
        QCOMPARE(lines, QStringList({QStringLiteral("roller,1,2,3"), QStringLiteral("A,0,1,2"), QStringLiteral("B,3,4,")}));
    }

private:
    QTemporaryDir dir_;
};

QTEST_MAIN(TestHeatMapView)
#include "test_heatmapview.moc"
