// SPDX-License-Identifier: GPL-3.0-or-later
//
// ReportWriter: the PDF is written, is a real PDF, paginates, and failures name the cause.
// Set VERSTAK_KEEP_TEST_OUTPUT=<dir> to keep the written reports for a look.
#include "ReportWriter.h"

#include <QDir>
#include <QFileInfo>
#include <QLinearGradient>
#include <QPainter>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <limits>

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

Figure responseFigure()
{
    Figure figure;
    figure.id = "response";
    figure.title = "Closed-loop response";
    figure.xLabel = "t [s]";
    figure.yLabel = "state";
    Series x1 = makeSeries("x₁");
    Series x2 = makeSeries("x₂");
    x2.dashed = true;
    for (int i = 0; i <= 400; ++i) {
        const double t = 8.0 * i / 400;
        x1.x.push_back(t);
        x1.y.push_back(std::exp(-0.6 * t) * std::cos(1.5 * t));
        x2.x.push_back(t);
        x2.y.push_back(std::exp(-0.6 * t) * (-0.6 * std::cos(1.5 * t) - 1.5 * std::sin(1.5 * t)));
    }
    figure.series = {x1, x2};
    return figure;
}

Table resultTable(int rows)
{
    Table table;
    table.id = "summary";
    table.title = "Closed-loop summary";
    table.columns = {"quantity", "value", "unit"};
    for (int i = 0; i < rows; ++i)
        table.rows.push_back({"quantity " + std::to_string(i + 1), formatNumber(std::sqrt(i + 2.0) * 1e3), "s"});
    return table;
}

QImage sceneImage()
{
    QImage image(800, 500, QImage::Format_RGB32);
    QPainter painter(&image);
    QLinearGradient gradient(0, 0, 0, 500);
    gradient.setColorAt(0, QColor(0x2b, 0x3a, 0x55));
    gradient.setColorAt(1, QColor(0x9a, 0xb0, 0xc8));
    painter.fillRect(image.rect(), gradient);
    painter.setPen(QPen(QColor(0xff, 0xc0, 0x40), 6));
    painter.drawEllipse(QPoint(400, 250), 220, 140);
    painter.end();
    return image;
}

QByteArray fileStart(const QString& path, int bytes)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.read(bytes) : QByteArray();
}

// pdfinfo's output, or an empty string when poppler is not installed.
QString pdfInfo(const QString& path)
{
    const QString pdfinfo = QStandardPaths::findExecutable(QStringLiteral("pdfinfo"));
    if (pdfinfo.isEmpty())
        return {};
    QProcess process;
    process.start(pdfinfo, {path});
    process.waitForFinished(20000);
    return QString::fromUtf8(process.readAllStandardOutput());
}

/// The PDF's text as pdftotext reads it ("" if pdftotext is not installed).
QString pdfText(const QString& path)
{
    const QString pdftotext = QStandardPaths::findExecutable(QStringLiteral("pdftotext"));
    if (pdftotext.isEmpty())
        return {};
    QProcess process;
    process.start(pdftotext, {path, QStringLiteral("-")});
    process.waitForFinished(20000);
    return QString::fromUtf8(process.readAllStandardOutput());
}

int pageCount(const QString& info)
{
    const QRegularExpressionMatch match = QRegularExpression(QStringLiteral("Pages:\\s+(\\d+)")).match(info);
    return match.hasMatch() ? match.captured(1).toInt() : -1;
}

void keepForInspection(const QString& path)
{
    const QString keep = qEnvironmentVariable("VERSTAK_KEEP_TEST_OUTPUT");
    if (keep.isEmpty())
        return;
    QDir().mkpath(keep);
    const QString target = QDir(keep).filePath(QFileInfo(path).fileName());
    QFile::remove(target);
    QFile::copy(path, target);
}

} // namespace

class TestReport : public QObject
{
    Q_OBJECT

private slots:
    void reportWithTableAndFigure();
    void longTableSpansPages();
    void wideTableKeepsWordsWhole();
    void runReport();
    void unwritablePathFails();
    void figureWithNanFails();
};

void TestReport::reportWithTableAndFigure()
{
    QTemporaryDir directory;
    const QString path = directory.filePath(QStringLiteral("report.pdf"));
    ReportWriter report;
    report.setTitle(QStringLiteral("SDRE regulator: article case"));
    report.setTimestamp(QDateTime(QDate(2024, 5, 17), QTime(14, 30)));
    report.addParameters({{"horizon", "8 s"}, {"Q", "diag(1, 1)"}, {"R", "1"}, {"x₀", "[1, 0]"}});
    report.addFigure(responseFigure());
    report.addTable(resultTable(6));
    report.addText(QStringLiteral("Notes"), QStringLiteral("The state converges to the origin.\n\nSecond paragraph."));
    QString error;
    QVERIFY2(report.write(path, &error), qPrintable(error));
    keepForInspection(path);

    QCOMPARE(fileStart(path, 5), QByteArray("%PDF-"));
    QVERIFY(QFileInfo(path).size() > 1024);
    const QString info = pdfInfo(path);
    if (!info.isEmpty()) {
        QVERIFY2(pageCount(info) >= 1, qPrintable(info));
        QVERIFY2(info.contains(QStringLiteral("SDRE regulator: article case")), qPrintable(info));
        QVERIFY2(info.contains(QRegularExpression(QStringLiteral("Page size:\\s+595(\\.\\d+)? x 84[12](\\.\\d+)? pts"))),
                 qPrintable(info)); // A4
    }
}

void TestReport::longTableSpansPages()
{
    QTemporaryDir directory;
    const QString path = directory.filePath(QStringLiteral("long.pdf"));
    ReportWriter report;
    report.setTitle(QStringLiteral("Long table"));
    report.addTable(resultTable(150));
    QString error;
    QVERIFY2(report.write(path, &error), qPrintable(error));
    keepForInspection(path);
    const QString info = pdfInfo(path);
    if (info.isEmpty())
        QSKIP("pdfinfo is not installed");
    QVERIFY2(pageCount(info) >= 3, qPrintable(info));
}

void TestReport::wideTableKeepsWordsWhole()
{
    // The Dock's expected-errors table: eight columns whose intervals and σ triples wrap at
    // their spaces. Qt's default wrapping ("anywhere") had squeezed the trials column and
    // printed 130000 as "13000" over "0".
    Table table;
    table.id = "errors";
    table.title = "Expected errors";
    table.columns = {"point", "worst x, mm", "worst y, mm", "worst z, mm", "σ x/y/z lin, mm", "σ x/y/z MC, mm",
                     "MC 95% z, mm", "trials"};
    const std::vector<std::string> trials = {"130000", "140000", "110000", "170000", "140000", "110000"};
    for (std::size_t i = 0; i < trials.size(); ++i)
        table.rows.push_back({"P" + std::to_string(i + 1), "[-12.5, 12.5]", "[-17.7, 17.7]", "[-8.29, 8.29]",
                              "2.89 / 3.89 / 1.85", "2.88 / 3.9 / 1.85", "[-3.59, 3.57]", trials[i]});
    QTemporaryDir directory;
    const QString path = directory.filePath(QStringLiteral("wide.pdf"));
    ReportWriter report;
    report.setTitle(QStringLiteral("Wide table"));
    report.addTable(table);
    QString error;
    QVERIFY2(report.write(path, &error), qPrintable(error));
    keepForInspection(path);
    const QString text = pdfText(path);
    if (text.isEmpty())
        QSKIP("pdftotext is not installed");
    for (const QString& word : {QStringLiteral("130000"), QStringLiteral("170000"), QStringLiteral("[-12.5,"),
                               QStringLiteral("trials"), QStringLiteral("point")})
        QVERIFY2(text.contains(word), qPrintable(QStringLiteral("'%1' is broken in:\n%2").arg(word, text)));
}

void TestReport::runReport()
{
    RunOutput run;
    run.title = "SDRE study";
    run.parameters = {{"method", "SDRE"}, {"horizon", "8 s"}};
    run.figures = {responseFigure()};
    Figure phase = responseFigure();
    phase.id = "phase";
    phase.title = "Phase portrait";
    phase.equalAspect = true;
    phase.series = {makeSeries("trajectory", phase.series[0].y, phase.series[1].y)};
    run.figures.push_back(phase);
    Scene3D orbit;
    orbit.id = "orbit";
    orbit.title = "Trajectory in 3D";
    run.scenes = {orbit};
    Table bulk = resultTable(500);
    bulk.inReport = false; // CSV only: must not blow up the report
    run.tables = {resultTable(5), bulk};

    QTemporaryDir directory;
    const QString path = directory.filePath(QStringLiteral("run.pdf"));
    QString error;
    QVERIFY2(writeRunReport(run, {sceneImage()}, path, &error), qPrintable(error));
    keepForInspection(path);
    QCOMPARE(fileStart(path, 5), QByteArray("%PDF-"));
    const QString info = pdfInfo(path);
    if (!info.isEmpty()) {
        const int pages = pageCount(info);
        QVERIFY2(pages >= 2 && pages <= 4, qPrintable(info)); // the 500-row table is not in it
    }
}

void TestReport::unwritablePathFails()
{
    ReportWriter report;
    report.addText(QStringLiteral("Text"), QStringLiteral("body"));
    QString error;
    QVERIFY(!report.write(QStringLiteral("/nonexistent-dir/report.pdf"), &error));
    QVERIFY2(error.contains(QStringLiteral("/nonexistent-dir/report.pdf")), qPrintable(error));
}

void TestReport::figureWithNanFails()
{
    Figure figure = responseFigure();
    figure.series[1].y[42] = std::numeric_limits<double>::quiet_NaN();
    ReportWriter report;
    report.addFigure(figure);
    QTemporaryDir directory;
    QString error;
    QVERIFY(!report.write(directory.filePath(QStringLiteral("nan.pdf")), &error));
    QVERIFY2(error.contains(QStringLiteral("series 'x₂' point 42 is not finite")), qPrintable(error));
    QVERIFY2(error.contains(QStringLiteral("response")), qPrintable(error));
}

QTEST_MAIN(TestReport)
#include "test_report.moc"
