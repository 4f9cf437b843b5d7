// GUI test of the SDRE tab under Xvfb: open the article study in the main window, run
// it, check every plot has data, export it, undo an edit, render the 3D phase portrait.
#include "PlotView.h"
#include "ResultsView.h"
#include "TaskRunner.h"
#include "VtkView.h"
#include "sdre/SdreWorkspace.h"
#include "shell/MainWindow.h"
#include "shell/StudyFile.h"

#include <QApplication>
#include <QFile>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QtTest>
#include <qcustomplot.h>

namespace {

QString studyPath(const char* name)
{
    return QStringLiteral(VERSTAK_SOURCE_DIR "/resources/studies/sdre/") + QLatin1String(name);
}

bool startsWith(const QString& path, const QByteArray& magic)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) && f.read(magic.size()) == magic && f.size() > 500;
}

/// Fraction of pixels that differ clearly from the most common (background) colour.
double foregroundFraction(const QImage& image)
{
    QHash<QRgb, int> counts;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2)
            ++counts[image.pixel(x, y)];
    QRgb background = 0;
    int best = 0;
    for (auto it = counts.begin(); it != counts.end(); ++it)
        if (it.value() > best)
        {
            best = it.value();
            background = it.key();
        }
    int total = 0, different = 0;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2)
        {
            const QRgb p = image.pixel(x, y);
            ++total;
            if (std::abs(qRed(p) - qRed(background)) + std::abs(qGreen(p) - qGreen(background)) +
                    std::abs(qBlue(p) - qBlue(background)) > 60)
                ++different;
        }
    return total ? double(different) / total : 0.0;
}

} // namespace

class TestSdreWorkspace : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName(QStringLiteral("VerstakTest"));
        QCoreApplication::setApplicationName(QStringLiteral("gui-test"));
        QSettings().clear();
    }

    void runArticleAndExport()
    {
        MainWindow window;
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openStudy(studyPath("article.json"), false));
        auto* sdre = qobject_cast<SdreWorkspace*>(window.currentWorkspace());
        QVERIFY(sdre);

        QSignalSpy finished(sdre, &Workspace::runFinished);
        sdre->runStudy();
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 120000);
        QVERIFY(sdre->hasOutput());

        // Every figure of the article (x, u, J, H, s) is shown and has data in every series.
        for (const char* id : {"x_t", "u_t", "J_t", "H_t", "s_t"})
        {
            verstak::PlotView* plot = sdre->results()->plot(QLatin1String(id));
            QVERIFY2(plot, id);
            QVERIFY2(!plot->figure().series.empty(), id);
            for (const auto& series : plot->figure().series)
                QVERIFY2(series.x.size() > 10 && series.x.size() == series.y.size(), series.name.c_str());
            QVERIFY2(plot->customPlot()->plottableCount() == int(plot->figure().series.size()), id);
        }
        QVERIFY(sdre->results()->table(QStringLiteral("comparison")));
        QCOMPARE(sdre->results()->table(QStringLiteral("comparison"))->rowCount(), 3);

        QTemporaryDir dir;
        verstak::PlotView* x = sdre->results()->plot(QStringLiteral("x_t"));
        QVERIFY(x->exportPng(dir.filePath("x.png"), QSize(800, 500), 1.0));
        QVERIFY(x->exportSvg(dir.filePath("x.svg"), QSize(800, 500)));
        QVERIFY(x->exportPdf(dir.filePath("x.pdf"), QSizeF(800, 500), verstak::PlotView::PageUnit::Pixel));
        QVERIFY(x->exportCsv(dir.filePath("x.csv")));
        QImage png(dir.filePath("x.png"));
        QCOMPARE(png.size(), QSize(800, 500));
        QVERIFY(foregroundFraction(png) > 0.01);
        QSvgRenderer svg(dir.filePath("x.svg"));
        QVERIFY(svg.isValid());
        QVERIFY(startsWith(dir.filePath("x.pdf"), "%PDF-"));
        QFile csv(dir.filePath("x.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        QVERIFY(csv.readAll().count('\n') > 10);

        QString error;
        QVERIFY2(sdre->writeReport(dir.filePath("report.pdf"), &error), qPrintable(error));
        QVERIFY(startsWith(dir.filePath("report.pdf"), "%PDF-"));

        // Loading a study starts a fresh undo history.
        sdre->loadStudy(sdre->study(), QStringLiteral("article.json"));
        QCOMPARE(sdre->undoStack()->count(), 0);
    }

    void phasePortrait3d()
    {
        MainWindow window;
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openStudy(studyPath("attitude3.json"), false));
        auto* sdre = qobject_cast<SdreWorkspace*>(window.currentWorkspace());
        QSignalSpy finished(sdre, &Workspace::runFinished);
        sdre->runStudy();
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 300000);
        VtkView* view = sdre->results()->scene(QStringLiteral("phase3d"));
        QVERIFY(view);
        sdre->results()->setCurrentWidget(view);
        QImage image;
        QTRY_VERIFY_WITH_TIMEOUT((image = view->grabImage(), !image.isNull() && foregroundFraction(image) > 0.005), 20000);
    }

    void editsAreUndoable()
    {
        MainWindow window;
        window.show();
        QVERIFY(window.openStudy(studyPath("article.json"), false));
        auto* sdre = qobject_cast<SdreWorkspace*>(window.currentWorkspace());
        const verstak::Json original = sdre->study();
        auto* horizon = sdre->findChild<QDoubleSpinBox*>(QStringLiteral("horizon"));
        QVERIFY(horizon);
        horizon->setValue(horizon->value() + 1.0);
        QVERIFY(sdre->undoStack()->count() >= 1);
        QVERIFY(sdre->study() != original);
        while (sdre->undoStack()->canUndo())
            sdre->undoStack()->undo();
        QCOMPARE(sdre->study(), original);
        sdre->undoStack()->redo();
        QVERIFY(sdre->study() != original);
    }
};

QTEST_MAIN(TestSdreWorkspace)
#include "test_sdre_workspace.moc"
