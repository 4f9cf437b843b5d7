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
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMimeData>
#include <QSpinBox>
#include <QTableWidget>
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

/// Shaded rectangles and labels on the plot's photon band layer.
std::pair<int, int> bandItems(verstak::PlotView* plot)
{
    QCPLayer* bands = plot->customPlot()->layer(QStringLiteral("photon_bands"));
    int rects = 0, labels = 0;
    for (int i = 0; bands && i < plot->customPlot()->itemCount(); ++i)
        if (plot->customPlot()->item(i)->layer() == bands)
        {
            rects += qobject_cast<QCPItemRect*>(plot->customPlot()->item(i)) != nullptr;
            labels += qobject_cast<QCPItemText*>(plot->customPlot()->item(i)) != nullptr;
        }
    return {rects, labels};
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

    void articlePhotonViewsAndLampData()
    {
        MainWindow window;
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openStudy(studyPath("article.json"), false));
        auto* lamps = qobject_cast<LampsWorkspace*>(window.currentWorkspace());
        QVERIFY(lamps);
        QTRY_VERIFY_WITH_TIMEOUT(lamps->hasOutput() && !lamps->taskRunner()->isRunning() &&
                                     lamps->results()->plot(QStringLiteral("photon_spectrum")),
                                 60000);
        const verstak::Json original = lamps->study();

        // Absolute and photon spectra of the five lamps (scaled to Table 3), PAR bands shaded
        // behind them, band shares in the legend.
        for (const char* id : {"spectrum", "spectrum_absolute", "photon_spectrum"})
        {
            verstak::PlotView* plot = lamps->results()->plot(QLatin1String(id));
            QVERIFY2(plot, id);
            QCOMPARE(bandItems(plot), std::make_pair(4, 4)); // blue, green, red, far-red
            int lampsShown = 0;
            for (const auto& series : plot->figure().series)
                lampsShown += series.name.find(" · B ") != std::string::npos;
            QCOMPARE(lampsShown, 5);
        }
        // The photon spectrum is Φe,λ·λ/(h c N_A): at a sample of the Osram stand-in.
        const auto& watts = lamps->results()->plot(QStringLiteral("spectrum_absolute"))->figure().series[2];
        const auto& photons = lamps->results()->plot(QStringLiteral("photon_spectrum"))->figure().series[2];
        const std::size_t i = watts.x.size() / 2;
        QCOMPARE(photons.x[i], watts.x[i]);
        QVERIFY(std::abs(photons.y[i] - watts.y[i] * watts.x[i] * 1e-9 / (6.62607015e-34 * 299792458.0) /
                                             6.02214076e23 * 1e6) <= 1e-12 * photons.y[i]);
        QTableWidget* table = lamps->results()->table(QStringLiteral("photosynthetic"));
        QVERIFY(table);
        QCOMPARE(table->rowCount(), 5);
        bool ok = false;
        QVERIFY(table->item(0, 1)->text().toDouble(&ok) > 0.0 && ok);

        // The lamp editor: P, U, I with the power factor, the flux scale; each edit undoable.
        lamps->lampList()->setCurrentRow(2);
        auto* power = lamps->findChild<QLineEdit*>(QStringLiteral("lampPower"));
        auto* factor = lamps->findChild<QLabel*>(QStringLiteral("lampPowerFactor"));
        QVERIFY(power && factor);
        QCOMPARE(power->text(), QStringLiteral("15.37"));
        QVERIFY2(factor->text().contains(QStringLiteral("0.5936")), qPrintable(factor->text()));
        power->setText(QStringLiteral("16,5")); // a decimal comma is read too
        power->setModified(true);
        emit power->editingFinished();
        QCOMPARE(lamps->study()["lamps"][2]["power_W"].get<double>(), 16.5);
        QVERIFY2(factor->text().contains(QStringLiteral("0.6372")), qPrintable(factor->text()));
        QVERIFY(!lamps->setLampNumber(2, QStringLiteral("power_W"), QStringLiteral("-1")));
        QVERIFY2(lamps->validationMessage().contains(QStringLiteral("lamps[2].power_W: expected 0.001…100000, found -1")),
                 qPrintable(lamps->validationMessage()));
        QCOMPARE(lamps->study()["lamps"][2]["power_W"].get<double>(), 16.5);
        QVERIFY(!lamps->setLampNumber(2, QStringLiteral("current_A"), QStringLiteral("abc")));
        QVERIFY(lamps->setLampNumber(2, QStringLiteral("voltage_V"), QString()));
        QVERIFY(!lamps->study()["lamps"][2].contains("voltage_V"));
        QCOMPARE(factor->text(), QStringLiteral("needs P, U and I"));
        QVERIFY(lamps->setLampScale(2, QStringLiteral("scale_to_radiant_W"), QStringLiteral("4.5")));
        QVERIFY(lamps->study()["lamps"][2]["spectrum"]["scale_to_radiant_W"] == 4.5);
        QVERIFY(!lamps->study()["lamps"][2]["spectrum"].contains("scale_to_flux_lm"));
        QVERIFY(!lamps->setLampScale(2, QStringLiteral("scale_to_flux_lm"), QStringLiteral("1e9")));
        QVERIFY2(lamps->validationMessage().contains(QStringLiteral("scale_to_flux_lm: expected 0.001…1e+07")),
                 qPrintable(lamps->validationMessage()));
        QVERIFY(lamps->setLampScale(2, QString(), QString()));
        QVERIFY(!lamps->study()["lamps"][2]["spectrum"].contains("scale_to_radiant_W"));
        // Without a scale the CIE F1 stand-in is relative: it leaves the absolute views.
        QTRY_VERIFY_WITH_TIMEOUT(!lamps->taskRunner()->isRunning() &&
                                     lamps->results()->plot(QStringLiteral("spectrum_absolute"))->figure().series.size() == 4,
                                 60000);
        while (lamps->undoStack()->canUndo())
            lamps->undoStack()->undo();
        QCOMPARE(lamps->study(), original);
        QCOMPARE(power->text(), QStringLiteral("15.37"));
        // The rerun after the undos (edits rerun after a short delay) brings the lamp back.
        QTRY_VERIFY_WITH_TIMEOUT(!lamps->taskRunner()->isRunning() &&
                                     lamps->results()->plot(QStringLiteral("spectrum_absolute"))->figure().series.size() == 5,
                                 60000);
        // Reruns replace the shading; they do not pile it up.
        QCOMPARE(bandItems(lamps->results()->plot(QStringLiteral("photon_spectrum"))), std::make_pair(4, 4));

        if (const QByteArray shot = qgetenv("VERSTAK_SCREENSHOT"); !shot.isEmpty())
        {
            verstak::PlotView* plot = lamps->results()->plot(QStringLiteral("photon_spectrum"));
            for (int tab = 0; tab < lamps->results()->count(); ++tab)
                if (lamps->results()->widget(tab) == plot || lamps->results()->widget(tab)->isAncestorOf(plot))
                    lamps->results()->setCurrentIndex(tab);
            QTest::qWait(300);
            QVERIFY(window.grab().save(QString::fromLocal8Bit(shot)));
        }
        QTemporaryDir dir;
        QString error;
        QVERIFY2(lamps->writeReport(dir.filePath("report.pdf"), &error), qPrintable(error));
        QVERIFY(startsWith(dir.filePath("report.pdf"), "%PDF-"));
    }

    void importOptionsOfAFileLamp()
    {
        QTemporaryDir dir;
        const QString path = writeSpectrumCsv(dir, QStringLiteral("measured.csv"));
        MainWindow window;
        window.show();
        QVERIFY(window.openStudy(studyPath("fseries_vs_model.json"), false));
        auto* lamps = qobject_cast<LampsWorkspace*>(window.currentWorkspace());
        QVERIFY(lamps);
        QVERIFY(lamps->importSpectrumFile(path));
        const int row = lampCount(*lamps) - 1;
        QCOMPARE(lamps->lampList()->currentRow(), row);
        QVERIFY(lamps->findChild<QSpinBox*>(QStringLiteral("importColumn"))->isVisibleTo(lamps));

        // The file has one value column: column 2 is refused with the core's reason.
        QVERIFY(!lamps->setImportOption(row, QStringLiteral("column"), 2));
        QVERIFY2(lamps->validationMessage().contains(QStringLiteral("no value column 2")) ||
                     lamps->validationMessage().contains(QStringLiteral("column")),
                 qPrintable(lamps->validationMessage()));
        QVERIFY(!lamps->study()["lamps"][row]["spectrum"].contains("column"));
        // Read as W/nm, the measured lamp gets a luminous flux and a PPF.
        QVERIFY(lamps->setImportOption(row, QStringLiteral("unit"), QStringLiteral("W/nm")));
        QVERIFY(lamps->study()["lamps"][row]["spectrum"]["unit"] == "W/nm");
        QTRY_VERIFY_WITH_TIMEOUT(!lamps->taskRunner()->isRunning() && lamps->results()->table(QStringLiteral("photosynthetic")) &&
                                     lamps->results()->table(QStringLiteral("photosynthetic"))->rowCount() == row + 1,
                                 60000);
        QTableWidget* table = lamps->results()->table(QStringLiteral("photosynthetic"));
        bool ok = false;
        QVERIFY(table->item(row, 1)->text().toDouble(&ok) > 0.0 && ok);
        QVERIFY(lamps->setImportOption(row, QStringLiteral("wavelength_unit"), QStringLiteral("nm")));
        QVERIFY(lamps->setImportOption(row, QStringLiteral("unit"), QVariant()));
        QVERIFY(!lamps->study()["lamps"][row]["spectrum"].contains("unit"));
        lamps->undoStack()->undo();
        QVERIFY(lamps->study()["lamps"][row]["spectrum"]["unit"] == "W/nm");
        QTRY_VERIFY_WITH_TIMEOUT(!lamps->taskRunner()->isRunning(), 60000);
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
