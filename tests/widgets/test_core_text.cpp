// SPDX-License-Identifier: GPL-3.0-or-later
// coreText(): the core's English figure/table text shown in Russian once the app's
// translator is installed, while exports (figure and table CSV) keep the English.
#include "CoreText.h"
#include "PlotView.h"
#include "ResultsView.h"

#include <qcustomplot.h>

#include <QFile>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTranslator>
#include <QtTest>

using verstak::Figure;
using verstak::PlotView;

class TestCoreText : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void plotShowsRussianCoreText();
    void textWithDigitsPassesThrough();
    void figureCsvKeepsEnglish();
    void tableHeaderRussianCsvEnglish();

private:
    QTranslator translator_;
};

namespace {

// Strings of the catalogue (widgets/CoreStrings.cpp) and their Russian in verstak_ru.ts.
const std::string kTitle = "Horizontal intersection error vs intersection angle γ in plan";
const QString kTitleRu = QStringLiteral("Горизонтальная погрешность засечки в зависимости от угла засечки γ в плане");
const std::string kXLabel = "wavelength λ, nm";
const QString kXLabelRu = QStringLiteral("длина волны λ, нм");
const std::string kSeries = "best position";
const QString kSeriesRu = QStringLiteral("лучшее положение");
// Composed with a number: not in the catalogue, shown as it is.
const std::string kWithDigits = "S1 = S2 = 37.78 m (propagation)";

Figure coreFigure()
{
    Figure figure;
    figure.id = "core_text";
    figure.title = kTitle;
    figure.xLabel = kXLabel;
    figure.yLabel = kWithDigits;
    figure.series.push_back({kSeries, {0.0, 1.0, 2.0}, {1.0, 0.5, 0.25}, "", false, false});
    return figure;
}

QString firstLine(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return QString();
    return QString::fromUtf8(file.readLine()).trimmed();
}

} // namespace

void TestCoreText::initTestCase()
{
    // The .qm the app compiles in as :/i18n/verstak_ru.qm, taken from the build tree.
    QVERIFY2(translator_.load(QStringLiteral(VERSTAK_RU_QM)), VERSTAK_RU_QM);
    QVERIFY(QCoreApplication::installTranslator(&translator_));
}

void TestCoreText::plotShowsRussianCoreText()
{
    PlotView view;
    view.setFigure(coreFigure());
    QCustomPlot* plot = view.customPlot();
    auto* title = qobject_cast<QCPTextElement*>(plot->plotLayout()->element(0, 0));
    QVERIFY(title);
    QCOMPARE(title->text(), kTitleRu);
    QCOMPARE(plot->xAxis->label(), kXLabelRu);
    QCOMPARE(plot->plottableCount(), 1);
    QCOMPARE(plot->plottable(0)->name(), kSeriesRu);
    // The figure itself (what gets exported) is untouched.
    QCOMPARE(view.figure().title, kTitle);
}

void TestCoreText::textWithDigitsPassesThrough()
{
    QCOMPARE(verstak::coreText(kWithDigits), QString::fromStdString(kWithDigits));
    QCOMPARE(verstak::coreText("not a core string"), QStringLiteral("not a core string"));
    QVERIFY(verstak::coreText("").isEmpty());
    PlotView view;
    view.setFigure(coreFigure());
    QCOMPARE(view.customPlot()->yAxis->label(), QString::fromStdString(kWithDigits));
}

void TestCoreText::figureCsvKeepsEnglish()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    PlotView view;
    view.setFigure(coreFigure());
    const QString path = dir.filePath(QStringLiteral("core_text.csv"));
    QString error;
    QVERIFY2(view.exportCsv(path, &error), qPrintable(error));
    const QString header = firstLine(path);
    QVERIFY2(header.contains(QString::fromStdString(kSeries)), qPrintable(header));
    QVERIFY2(!header.contains(kSeriesRu), qPrintable(header));
}

void TestCoreText::tableHeaderRussianCsvEnglish()
{
    verstak::RunOutput output;
    verstak::Table table;
    table.id = "violations";
    table.title = "Regulation violations";
    table.columns = {"scheme", "duration, min"};
    table.rows = {{"feedback", "12.5"}};
    output.tables.push_back(table);
    ResultsView results;
    results.setOutput(output);
    QTableWidget* view = results.table(QStringLiteral("violations"));
    QVERIFY(view);
    QCOMPARE(view->horizontalHeaderItem(0)->text(), QStringLiteral("схема"));
    QCOMPARE(view->horizontalHeaderItem(1)->text(), QStringLiteral("длительность, мин"));
    QCOMPARE(results.tabToolTip(results.indexOf(view)), QStringLiteral("Нарушения регулирования")); // tab text is elided

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("violations.csv"));
    QString error;
    QVERIFY2(results.exportTableCsv(QStringLiteral("violations"), path, &error), qPrintable(error));
    QCOMPARE(firstLine(path), QStringLiteral("scheme,\"duration, min\""));
}

QTEST_MAIN(TestCoreText)
#include "test_core_text.moc"
