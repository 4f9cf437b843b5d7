// GUI test of the Lamps tab under Xvfb: open the F-series study in the main window, run
// it, check every figure has data and the colour panel draws swatches, export a plot and
// the report; edit the lamp list (add, rename, move, remove, import, drop) and undo.
#include "PlotView.h"
#include "ResultsView.h"
#include "TaskRunner.h"
#include "lamps/ColourPerceptionPanel.h"
#include "lamps/LampsWorkspace.h"
#include "shell/MainWindow.h"

#include <QFile>
#include <QListWidget>
#include <QMimeData>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QtTest>
#include <qcustomplot.h>

#include <cmath>

namespace {

QString studyPath(const char* name)
{
    return QStringLiteral(VERSTAK_SOURCE_DIR "/resources/studies/lamps/") + QLatin1String(name);
}

bool startsWith(const QString& path, const QByteArray& magic)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) && f.read(magic.size()) == magic && f.size() > 500;
}

/// Summed channel difference of two colours.
int colourDistance(QRgb a, QRgb b)
{
    return std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b));
}

int lampCount(const Workspace& w)
{
    return static_cast<int>(w.study().value("lamps", verstak::Json::array()).size());
}

/// A smooth relative spectrum 360–830 nm (a broad band around 560 nm on a floor).
QString writeSpectrumCsv(const QTemporaryDir& dir, const QString& name)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Text))
        return {};
    f.write("wavelength_nm,relative\n");
    for (int nm = 360; nm <= 830; nm += 5)
    {
        const double value = 0.2 + std::exp(-std::pow((nm - 560.0) / 90.0, 2.0));
        f.write(QByteArray::number(nm) + ',' + QByteArray::number(value, 'f', 6) + '\n');
    }
    return path;
}

} // namespace

class TestLampsWorkspace : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName(QStringLiteral("VerstakTest"));
        QCoreApplication::setApplicationName(QStringLiteral("gui-test-lamps"));
        QSettings().clear();
    }

    void runFseriesAndExport()
    {
        MainWindow window;
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openStudy(studyPath("fseries_vs_model.json"), false));
        auto* lamps = qobject_cast<LampsWorkspace*>(window.currentWorkspace());
        QVERIFY(lamps);

        // Lamps runs on load; the output must be the opened study's, not the first example's.
        const std::string title = "Lamps — " + lamps->study().value("name", std::string());
        QTRY_VERIFY_WITH_TIMEOUT(lamps->hasOutput() && lamps->lastOutput().title == title &&
                                     !lamps->taskRunner()->isRunning(),
                                 60000);
        QCOMPARE(lamps->lampList()->count(), 5);

        for (const char* id : {"spectrum", "chromaticity", "cri_bars", "tm30_cvg"})
        {
            verstak::PlotView* plot = lamps->results()->plot(QLatin1String(id));
            QVERIFY2(plot, id);
            QVERIFY2(!plot->figure().series.empty(), id);
            for (const auto& series : plot->figure().series)
                QVERIFY2(!series.x.empty() && series.x.size() == series.y.size(), series.name.c_str());
            QVERIFY2(plot->customPlot()->plottableCount() > 0, id);
        }
        QVERIFY(lamps->results()->table(QStringLiteral("comparison")));
        QCOMPARE(lamps->results()->table(QStringLiteral("comparison"))->rowCount(), 5);

        // How long a run of this study takes (runsOnLoad() relies on it being short).
        QSignalSpy finished(lamps, &Workspace::runFinished);
        QElapsedTimer clock;
        clock.start();
        lamps->runStudy();
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 60000);
        qInfo("a run of fseries_vs_model.json took %lld ms", static_cast<long long>(clock.elapsed()));

        // Colour panel: 5 lamps × 8 colours, and the swatches are painted.
        ColourPerceptionPanel* panel = lamps->colourPanel();
        QCOMPARE(panel->lampCount(), 5);
        QCOMPARE(panel->colourCount(), 8);
        const QImage image = panel->grab().toImage();
        const QRgb background = panel->palette().color(QPalette::Base).rgb();
        for (int lamp = 0; lamp < panel->lampCount(); ++lamp)
        {
            const QRect swatch = panel->swatchRect(lamp, 0); // red
            QVERIFY(swatch.isValid());
            QVERIFY2(image.rect().contains(swatch), "the swatch lies outside the panel");
            const QPoint referenceHalf(swatch.left() + swatch.width() / 4, swatch.center().y());
            const QPoint lampHalf(swatch.right() - swatch.width() / 4, swatch.center().y());
            QVERIFY2(colourDistance(image.pixel(referenceHalf), background) > 60, "reference half not painted");
            QVERIFY2(colourDistance(image.pixel(lampHalf), background) > 60, "lamp half not painted");
        }

        QTemporaryDir dir;
        verstak::PlotView* spectrum = lamps->results()->plot(QStringLiteral("spectrum"));
        QVERIFY(spectrum->exportPng(dir.filePath("spectrum.png"), QSize(900, 560), 1.0));
        QVERIFY(spectrum->exportSvg(dir.filePath("spectrum.svg"), QSize(900, 560)));
        QVERIFY(spectrum->exportPdf(dir.filePath("spectrum.pdf"), QSizeF(900, 560), verstak::PlotView::PageUnit::Pixel));
        QCOMPARE(QImage(dir.filePath("spectrum.png")).size(), QSize(900, 560));
        QVERIFY(QSvgRenderer(dir.filePath("spectrum.svg")).isValid());
        QVERIFY(startsWith(dir.filePath("spectrum.pdf"), "%PDF-"));

        QString error;
        QVERIFY2(lamps->writeReport(dir.filePath("report.pdf"), &error), qPrintable(error));
        QVERIFY(startsWith(dir.filePath("report.pdf"), "%PDF-"));
    }

    void lampEditsAreUndoable()
    {
        MainWindow window;
        window.show();
        QVERIFY(window.openStudy(studyPath("fseries_vs_model.json"), false));
        auto* lamps = qobject_cast<LampsWorkspace*>(window.currentWorkspace());
        QVERIFY(lamps);
        const verstak::Json original = lamps->study();
        QCOMPARE(lampCount(*lamps), 5);

        QVERIFY(lamps->addCieLamp(QStringLiteral("A")));
        QCOMPARE(lampCount(*lamps), 6);
        QVERIFY(lamps->study()["lamps"][5]["spectrum"]["cie"] == "A");
        QCOMPARE(lamps->lampList()->count(), 6);
        QCOMPARE(lamps->lampList()->item(5)->text(), QStringLiteral("CIE A"));
        // The edit reruns the study: the colour panel gets the sixth lamp.
        QTRY_VERIFY_WITH_TIMEOUT(lamps->colourPanel()->lampCount() == 6 && !lamps->taskRunner()->isRunning(), 60000);
        lamps->undoStack()->undo();
        QCOMPARE(lamps->study(), original);
        QCOMPARE(lamps->lampList()->count(), 5);

        // A second lamp of the same illuminant gets a name of its own.
        QVERIFY(lamps->addCieLamp(QStringLiteral("F2")));
        QVERIFY(lamps->study()["lamps"][5]["name"] == "CIE F2 (2)");
        lamps->undoStack()->undo();

        // Renaming to a name in use is refused and changes nothing.
        QVERIFY(!lamps->renameLamp(0, QStringLiteral("CIE F7")));
        QCOMPARE(lamps->study(), original);
        QVERIFY(lamps->renameLamp(0, QStringLiteral("cool white")));
        QVERIFY(lamps->study()["lamps"][0]["name"] == "cool white");
        QVERIFY(lamps->moveLamp(0, 2));
        QVERIFY(lamps->study()["lamps"][2]["name"] == "cool white");
        QVERIFY(lamps->removeLamp(1));
        QCOMPARE(lampCount(*lamps), 4);
        QVERIFY(lamps->setWhitePoint(QStringLiteral("D65")));
        QVERIFY(lamps->study()["white_point"] == "D65");
        while (lamps->undoStack()->canUndo())
            lamps->undoStack()->undo();
        QCOMPARE(lamps->study(), original);
        QTRY_VERIFY_WITH_TIMEOUT(!lamps->taskRunner()->isRunning(), 60000);
    }

    void importAndDropSpectrumFiles()
    {
        QTemporaryDir dir;
        const QString imported = writeSpectrumCsv(dir, QStringLiteral("measured lamp.csv"));
        const QString dropped = writeSpectrumCsv(dir, QStringLiteral("dropped.csv"));
        QVERIFY(!imported.isEmpty() && !dropped.isEmpty());

        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openStudy(studyPath("fseries_vs_model.json"), false));
        auto* lamps = qobject_cast<LampsWorkspace*>(window.currentWorkspace());
        QVERIFY(lamps);

        QVERIFY(lamps->importSpectrumFile(imported));
        const verstak::Json lamp = lamps->study()["lamps"][5];
        QVERIFY(lamp["name"] == "measured lamp");
        // Stored relative to the study's folder, where the core resolves it.
        const QString stored = QString::fromStdString(lamp["spectrum"]["file"].get<std::string>());
        QVERIFY2(QFileInfo(stored).isRelative(), qPrintable(stored));
        QCOMPARE(QFileInfo(QFileInfo(studyPath("fseries_vs_model.json")).absoluteDir().filePath(stored)).canonicalFilePath(),
                 QFileInfo(imported).canonicalFilePath());

        // Drop a file on the lamp list.
        QWidget* viewport = lamps->lampList()->viewport();
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(dropped)});
        QDragEnterEvent enter(viewport->rect().center(), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(viewport, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(viewport->rect().center()), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(viewport, &drop);
        QCOMPARE(lampCount(*lamps), 7);
        QVERIFY(lamps->study()["lamps"][6]["name"] == "dropped");

        // The run of the edited study reads both files.
        QTRY_VERIFY_WITH_TIMEOUT(lamps->colourPanel()->lampCount() == 7 && !lamps->taskRunner()->isRunning(), 60000);
        QVERIFY(lamps->results()->table(QStringLiteral("comparison")));
        QCOMPARE(lamps->results()->table(QStringLiteral("comparison"))->rowCount(), 7);

        // A file that is not there is refused with the core's reason.
        QVERIFY(!lamps->importSpectrumFile(dir.filePath("missing.csv")));
        QCOMPARE(lampCount(*lamps), 7);
    }
};

QTEST_MAIN(TestLampsWorkspace)
#include "test_lamps_workspace.moc"
