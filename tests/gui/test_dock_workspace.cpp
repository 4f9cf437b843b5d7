// GUI test of the Dock tab under Xvfb: open the network example in the main window, let
// it run, check the 3D view draws the scene (pixels off the background, two translucent
// ellipsoids per point sized by the core's covariances), the tables carry the core's
// numbers (and the setting-out angles are the spec's azimuth/elevation of the geometry),
// a click on a point shows its numbers, a CSV with a bad row is refused naming the line,
// a good one is imported and undone, and the PDF report is written. The isolated example
// gives the error-vs-common-points curve.
#include "PlotView.h"
#include "ResultsView.h"
#include "TaskRunner.h"
#include "VtkView.h"
#include "common/output.h"
#include "dock/DockWorkspace.h"
#include "dock/PointDetailsPanel.h"
#include "shell/MainWindow.h"

#include <QFile>
#include <QLabel>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <cmath>
#include <numbers>
#include <sstream>

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

QString studyPath(const char* name)
{
    return QStringLiteral(VERSTAK_SOURCE_DIR "/resources/studies/dock/") + QLatin1String(name);
}

QByteArray fileStart(const QString& path, int bytes)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.read(bytes) : QByteArray();
}

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& text)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return {};
    f.write(text);
    return path;
}

const verstak::Json* findPoint(const verstak::Json& result, const std::string& name)
{
    for (const auto& p : result["points"])
        if (p["name"] == name)
            return &p;
    return nullptr;
}

DockWorkspace* openAndRun(MainWindow& window, const char* study)
{
    if (!window.openStudy(studyPath(study), false))
        return nullptr;
    auto* dock = qobject_cast<DockWorkspace*>(window.currentWorkspace());
    if (!dock)
        return nullptr;
    const std::string title = "Dock — " + dock->study().value("name", std::string());
    // Dock runs on load; wait for this study's output.
    if (!QTest::qWaitFor([&] { return dock->hasOutput() && dock->lastOutput().title == title &&
                                      !dock->taskRunner()->isRunning(); },
                         120000))
        return nullptr;
    return dock;
}

} // namespace

class TestDockWorkspace : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName(QStringLiteral("VerstakTest"));
        QCoreApplication::setApplicationName(QStringLiteral("gui-test-dock"));
        QSettings().clear();
    }

    void networkExampleRunsAndShows()
    {
        MainWindow window;
        window.resize(1500, 950);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        DockWorkspace* dock = openAndRun(window, "network.json");
        QVERIFY(dock);
        const verstak::Json& result = dock->lastOutput().result;
        QCOMPARE(result["points"].size(), std::size_t(6));

        // ---- 3D view: drawn, and not just background ----
        VtkView* view = dock->sceneView();
        QVERIFY(view->isGraphicsReady());
        QTRY_VERIFY_WITH_TIMEOUT(view->renderedFrameCount() > 0, 20000);
        const QImage image = view->grabImage();
        QVERIFY(!image.isNull());
        int drawn = 0;
        int heat = 0; // strongly coloured pixels: the heat map and the coloured points
        for (int y = 0; y < image.height(); ++y)
        {
            // The background is a vertical gradient from (0.74, 0.80, 0.87) at the top to
            // (0.97, 0.98, 0.99) at the bottom.
            const double t = 1.0 - static_cast<double>(y) / std::max(1, image.height() - 1);
            const QColor background = QColor::fromRgbF(0.97f + static_cast<float>(t) * (0.74f - 0.97f),
                                                        0.98f + static_cast<float>(t) * (0.80f - 0.98f),
                                                        0.99f + static_cast<float>(t) * (0.87f - 0.99f));
            for (int x = 0; x < image.width(); ++x)
            {
                const QColor c = image.pixelColor(x, y);
                const int distance = std::abs(c.red() - background.red()) + std::abs(c.green() - background.green()) +
                                     std::abs(c.blue() - background.blue());
                drawn += distance > 60 ? 1 : 0;
                heat += c.hsvSaturation() > 120 && c.value() > 120 ? 1 : 0;
            }
        }
        const int pixels = image.width() * image.height();
        qInfo("3D view %dx%d: %d pixels off the background, %d strongly coloured", image.width(), image.height(),
              drawn, heat);
        QVERIFY2(drawn > pixels / 10, "the 3D view shows little but background");
        QVERIFY2(heat > pixels / 50, "no heat map or coloured points in the 3D view");

        // ---- ellipsoids: two translucent actors per point (a priori and a posteriori), sized
        // by the core's covariances ----
        // A 95 % ellipsoid xᵀC⁻¹x = k² reaches k·√C_jj along axis j (k = √χ²₃(0.95)), an
        // independent route from the eigen-decomposition the core draws it from.
        const double magnification = dock->study()["ellipsoid_magnification"].get<double>();
        std::vector<vtkActor*> ellipsoids;
        vtkActorCollection* actors = view->renderer()->GetActors();
        actors->InitTraversal();
        while (vtkActor* actor = actors->GetNextActor())
            if (actor->GetProperty()->GetOpacity() < 1.0)
                ellipsoids.push_back(actor);
        QCOMPARE(ellipsoids.size(), std::size_t(12));
        for (const auto& p : result["points"])
        {
            const double centre[3] = {p["intersection"]["x_m"].get<double>(), p["intersection"]["y_m"].get<double>(),
                                      p["intersection"]["z_m"].get<double>()};
            for (const verstak::Json* covariance :
                 {&p["covariance"]["matrix_mm2"], &p["adjustment"]["a_posteriori"]["matrix_mm2"]})
            {
                // The actor at the point whose extent is this covariance's.
                bool found = false;
                QString sizes;
                for (vtkActor* actor : ellipsoids)
                {
                    const double* b = actor->GetBounds();
                    if (std::abs((b[0] + b[1]) / 2 - centre[0]) > 1e-3 || std::abs((b[2] + b[3]) / 2 - centre[1]) > 1e-3)
                        continue;
                    bool matches = true;
                    for (int axis = 0; axis < 3; ++axis)
                    {
                        const double expected = 2.7954834829151074 * magnification *
                                                std::sqrt((*covariance)[axis][axis].get<double>()) * 1e-3;
                        const double half = (b[2 * axis + 1] - b[2 * axis]) / 2;
                        sizes += QStringLiteral(" %1/%2").arg(half).arg(expected);
                        // The tessellated sphere lies inside the true one by at most 1 − cos(π/24).
                        matches = matches && half <= expected * 1.0001 && half >= expected * 0.985;
                    }
                    found = found || matches;
                }
                QVERIFY2(found, qPrintable(QString::fromStdString(p["name"].get<std::string>()) + sizes));
            }
        }

        // ---- tables carry the core's numbers; the angles are the spec's A and φ ----
        QTableWidget* setting = dock->results()->table(QStringLiteral("setting_out"));
        QVERIFY(setting);
        QCOMPARE(setting->rowCount(), 12);
        const verstak::Json stations = dock->study()["stations"];
        for (int row = 0; row < setting->rowCount(); ++row)
        {
            const std::string point = setting->item(row, 0)->text().toStdString();
            const std::string station = setting->item(row, 1)->text().toStdString();
            const verstak::Json* p = findPoint(result, point);
            QVERIFY(p);
            const verstak::Json* T = nullptr;
            for (const auto& s : stations)
                if (s["name"] == station)
                    T = &s["position_m"];
            QVERIFY(T);
            const double dx = (*p)["nominal_dock_m"][0].get<double>() - (*T)[0].get<double>();
            const double dy = (*p)["nominal_dock_m"][1].get<double>() - (*T)[1].get<double>();
            const double dz = (*p)["nominal_dock_m"][2].get<double>() - (*T)[2].get<double>();
            const double A = std::atan2(dy, dx) / kDegree;
            const double phi = std::atan2(dz, std::hypot(dx, dy)) / kDegree;
            QVERIFY2(std::abs(setting->item(row, 2)->text().toDouble() - A) < 1e-6, qPrintable(setting->item(row, 2)->text()));
            QVERIFY2(std::abs(setting->item(row, 3)->text().toDouble() - phi) < 1e-6, qPrintable(setting->item(row, 3)->text()));
        }
        QTableWidget* results = dock->results()->table(QStringLiteral("results"));
        QTableWidget* deviations = dock->results()->table(QStringLiteral("deviations"));
        QVERIFY(results && deviations);
        QCOMPARE(results->rowCount(), 6);
        for (int row = 0; row < results->rowCount(); ++row)
        {
            const verstak::Json* p = findPoint(result, results->item(row, 0)->text().toStdString());
            QVERIFY(p);
            // 0.1 mm kept: four decimals of the metre.
            QCOMPARE(results->item(row, 1)->text(), QString::number((*p)["intersection"]["x_m"].get<double>(), 'f', 4));
            QCOMPARE(deviations->item(row, 1)->text(),
                     QString::fromStdString(verstak::formatNumber((*p)["deviation"]["d_mm"][0].get<double>(), 3)));
        }
        for (const char* id : {"error_vs_angle", "heat_map"})
        {
            verstak::PlotView* plot = dock->results()->plot(QLatin1String(id));
            QVERIFY2(plot && !plot->figure().series.empty(), id);
        }

        // Table export through the tab: the CSV has the header and every row.
        QTemporaryDir dir;
        QString error;
        QVERIFY2(dock->results()->exportTableCsv(QStringLiteral("setting_out"), dir.filePath("setting_out.csv"), &error),
                 qPrintable(error));
        QFile csv(dir.filePath("setting_out.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly | QIODevice::Text));
        QCOMPARE(csv.readAll().count('\n'), 13);

        // ---- picking: a click on P3 shows its numbers ----
        const verstak::Json& p3 = *findPoint(result, "P3");
        const QPointF at = view->widgetPosition({p3["intersection"]["x_m"].get<double>(),
                                                 p3["intersection"]["y_m"].get<double>(),
                                                 p3["intersection"]["z_m"].get<double>()});
        QVERIFY2(view->rect().contains(at.toPoint()), "P3 is outside the working-area view");
        QCOMPARE(view->pickAt(at.toPoint()), QStringLiteral("P3"));
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, at.toPoint());
        QCOMPARE(dock->pointDetails()->currentItem(), QStringLiteral("P3"));
        const QString details = dock->pointDetails()->text();
        auto shown = [&](const verstak::Json& value, int digits) {
            return details.contains(QString::fromStdString(verstak::formatNumber(value.get<double>(), digits)));
        };
        QVERIFY2(details.contains(QStringLiteral("Point P3")), qPrintable(details));
        QVERIFY2(shown(p3["setting_out"][0]["A_deg"], 9), qPrintable(details));
        QVERIFY2(shown(p3["intersection"]["miss_mm"], 3), qPrintable(details));
        QVERIFY2(shown(p3["deviation"]["norm_mm"], 3), qPrintable(details));
        QVERIFY2(shown(p3["worst_case"]["max_mm"][0], 3), qPrintable(details));
        QVERIFY2(shown(p3["covariance"]["std_mm"][1], 3), qPrintable(details));
        QVERIFY2(shown(p3["monte_carlo"]["interval_95_mm"][2][1], 3), qPrintable(details));
        // A click on empty background picks nothing and keeps P3.
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, QPoint(5, view->height() / 2));
        QCOMPARE(dock->pointDetails()->currentItem(), QStringLiteral("P3"));

        if (const QByteArray shot = qgetenv("VERSTAK_SCREENSHOT"); !shot.isEmpty())
            QVERIFY(window.grab().save(QString::fromLocal8Bit(shot)));

        // ---- report ----
        QVERIFY2(dock->writeReport(dir.filePath("report.pdf"), &error), qPrintable(error));
        QCOMPARE(fileStart(dir.filePath("report.pdf"), 5), QByteArray("%PDF-"));
        QFile pdf(dir.filePath("report.pdf"));
        QVERIFY(pdf.open(QIODevice::ReadOnly));
        const QByteArray bytes = pdf.readAll();
        const qsizetype pages = bytes.count("/Type /Page\n") + bytes.count("/Type /Page\r") + bytes.count("/Type /Page>") +
                                bytes.count("/Type /Page ");
        qInfo("report: %lld bytes, %lld pages", static_cast<long long>(bytes.size()), static_cast<long long>(pages));
        QVERIFY(pages >= 2);
    }

    void measuredAnglesImport()
    {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        DockWorkspace* dock = openAndRun(window, "network.json");
        QVERIFY(dock);
        const verstak::Json original = dock->study();
        QTemporaryDir dir;

        // A bad number on line 3 (after the header): refused, naming file, line and column.
        const QString bad = writeFile(dir, QStringLiteral("bad_number.csv"),
                                      "point;station;A_deg;phi_deg\nP1;T1;41,94760301;-8,48139571\nP1;T2;-73,59x;-6,45\n");
        QVERIFY(!dock->importMeasuredAngles(bad));
        QVERIFY2(dock->measuredMessage().contains(QStringLiteral("bad_number.csv:3")), qPrintable(dock->measuredMessage()));
        QVERIFY2(dock->measuredMessage().contains(QStringLiteral("A_deg")), qPrintable(dock->measuredMessage()));
        QCOMPARE(dock->study(), original);

        // Too few columns on line 2.
        const QString shortRow = writeFile(dir, QStringLiteral("short.csv"), "P1,T1,41.9,-8.4\nP1,T2,-73.5\n");
        QVERIFY(!dock->importMeasuredAngles(shortRow));
        QVERIFY2(dock->measuredMessage().contains(QStringLiteral("short.csv:2")), qPrintable(dock->measuredMessage()));
        QVERIFY2(dock->measuredMessage().contains(QStringLiteral("4 columns")), qPrintable(dock->measuredMessage()));

        // Well-formed, but line 2 names a point the study does not have.
        const QString unknown = writeFile(dir, QStringLiteral("unknown.csv"), "P1,T1,41.9,-8.4\nP9,T2,-73.5,-6.4\n");
        QVERIFY(!dock->importMeasuredAngles(unknown));
        QVERIFY2(dock->measuredMessage().contains(QStringLiteral("unknown.csv:2")), qPrintable(dock->measuredMessage()));
        QVERIFY2(dock->measuredMessage().contains(QStringLiteral("P9")), qPrintable(dock->measuredMessage()));
        QCOMPARE(dock->study(), original);

        // A good file (tab-separated, decimal commas): imported into the study, one undo step.
        QByteArray good = "# two stations, point P1 only\npoint\tstation\tA_deg\tphi_deg\n"
                          "P1\tT1\t41,95\t-8,48\nP1\tT2\t-73,60\t-6,46\n";
        const QString goodPath = writeFile(dir, QStringLiteral("good.csv"), good);
        QVERIFY2(dock->importMeasuredAngles(goodPath), qPrintable(dock->measuredMessage()));
        QCOMPARE(QString::fromStdString(dock->study()["measured_angles"]["csv"].get<std::string>()), QString::fromUtf8(good));
        QVERIFY2(dock->measuredMessage().contains(QStringLiteral("2")), qPrintable(dock->measuredMessage()));
        // The rerun uses them: P1 from its measured lines of sight, P2 from the setting-out ones.
        QTRY_VERIFY_WITH_TIMEOUT(!dock->taskRunner()->isRunning() &&
                                     dock->lastOutput().result["points"][1]["intersection"]["from_measured_angles"] == false,
                                 120000);
        QVERIFY(dock->lastOutput().result["points"][0]["intersection"]["from_measured_angles"] == true);
        dock->undoStack()->undo();
        QCOMPARE(dock->study(), original);

        // Editors are study edits too: the pose, then undo.
        QVERIFY(dock->setEllipsoidMagnification(250));
        QCOMPARE(dock->study()["ellipsoid_magnification"].get<double>(), 250.0);
        dock->undoStack()->undo();
        QCOMPARE(dock->study(), original);
        QTRY_VERIFY_WITH_TIMEOUT(!dock->taskRunner()->isRunning(), 120000);
    }

    void adjustmentResidualsAndPlausibility()
    {
        MainWindow window;
        window.resize(1500, 950);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        DockWorkspace* dock = openAndRun(window, "network.json");
        QVERIFY(dock);
        const verstak::Json result = dock->lastOutput().result;

        // The residuals table: one row per angle and per given station coordinate, the
        // core's residuals in arc-seconds and its w-tests.
        QTableWidget* residuals = dock->results()->table(QStringLiteral("residuals"));
        QVERIFY(residuals);
        const verstak::Json& observations = result["adjustment"]["observations"];
        QCOMPARE(residuals->rowCount(), static_cast<int>(observations.size()));
        QCOMPARE(residuals->rowCount(), 12 * 2 + 2 * 3);
        for (int row = 0; row < residuals->rowCount(); ++row)
        {
            const verstak::Json& o = observations[static_cast<std::size_t>(row)];
            if (!o.contains("residual_arcsec"))
                continue;
            QCOMPARE(residuals->item(row, 0)->text().toInt(), o["line"].get<int>());
            QCOMPARE(residuals->item(row, 4)->text(),
                     QString::fromStdString(verstak::formatNumber(o["residual_arcsec"].get<double>(), 3)));
            QCOMPARE(residuals->item(row, 7)->text(),
                     QString::fromStdString(verstak::formatNumber(o["w"].get<double>(), 3)));
        }
        QVERIFY2(dock->adjustmentSummary().contains(QStringLiteral("σ̂0²")), qPrintable(dock->adjustmentSummary()));
        QVERIFY2(dock->adjustmentSummary().contains(QStringLiteral("passed")), qPrintable(dock->adjustmentSummary()));
        QVERIFY(dock->plausibilityWarning().isEmpty());
        QVERIFY(dock->results()->table(QStringLiteral("solutions")));
        QVERIFY(dock->results()->table(QStringLiteral("pose_fit")));
        QVERIFY(dock->results()->plot(QStringLiteral("w_tests")));

        // A deliberately unconverted file: surveying azimuths (α = 90° − A) imported as the
        // workbench's A. The run still shows its numbers, and says loudly they are wrong.
        QTemporaryDir dir;
        QByteArray text = "# angles from the total station, azimuth from north\n";
        // The shipped measurements as a surveyor's azimuths.
        const std::string csv = dock->study()["measured_angles"]["csv"].get<std::string>();
        std::istringstream lines(csv);
        std::string line;
        std::getline(lines, line); // header
        while (std::getline(lines, line))
        {
            const QStringList cells = QString::fromStdString(line).split(QLatin1Char(','));
            const double alpha = std::fmod(90.0 - cells[2].toDouble() + 360.0, 360.0);
            text += (cells[0] + QLatin1Char(',') + cells[1] + QLatin1Char(',') + QString::number(alpha, 'f', 8) +
                     QLatin1Char(',') + cells[3] + QLatin1Char('\n')).toUtf8();
        }
        const QString path = writeFile(dir, QStringLiteral("azimuths.csv"), text);
        QVERIFY2(dock->importMeasuredAngles(path), qPrintable(dock->measuredMessage()));
        QTRY_VERIFY_WITH_TIMEOUT(!dock->taskRunner()->isRunning() && !dock->plausibilityWarning().isEmpty(), 120000);
        const QString warning = dock->plausibilityWarning();
        QVERIFY2(warning.contains(QStringLiteral("surveying azimuths")), qPrintable(warning));
        QVERIFY(dock->findChild<QLabel*>(QStringLiteral("plausibilityWarning"))->isVisible());
        QVERIFY(dock->results()->table(QStringLiteral("plausibility")));
        // Read as what they are, they give the shipped points again and the warning goes.
        QVERIFY2(dock->importMeasuredAngles(path, {{"horizontal", "azimuth"}}), qPrintable(dock->measuredMessage()));
        QTRY_VERIFY_WITH_TIMEOUT(!dock->taskRunner()->isRunning() && dock->plausibilityWarning().isEmpty() &&
                                     dock->lastOutput().result["points"][0]["measured"] == true,
                                 120000);
        const verstak::Json& again = dock->lastOutput().result["points"];
        for (std::size_t i = 0; i < again.size(); ++i)
            QVERIFY(std::abs(again[i]["intersection"]["x_m"].get<double>() -
                             result["points"][i]["intersection"]["x_m"].get<double>()) < 1e-6);
        QTRY_VERIFY_WITH_TIMEOUT(!dock->taskRunner()->isRunning(), 120000);
    }

    void notMeasuredPoints()
    {
        MainWindow window;
        window.resize(1500, 950);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        DockWorkspace* dock = openAndRun(window, "network.json");
        QVERIFY(dock);
        QVERIFY(dock->clearMeasuredAngles());
        QTRY_VERIFY_WITH_TIMEOUT(!dock->taskRunner()->isRunning() &&
                                     dock->lastOutput().result["points"][0]["measured"] == false,
                                 120000);
        const verstak::Json& result = dock->lastOutput().result;
        // Never a deviation of 0 mm: the tables say "not measured".
        QTableWidget* results = dock->results()->table(QStringLiteral("results"));
        QVERIFY(results);
        for (int row = 0; row < results->rowCount(); ++row)
        {
            QCOMPARE(results->item(row, 1)->text(), QStringLiteral("not measured"));
            QCOMPARE(results->item(row, 8)->text(), QStringLiteral("not measured"));
        }
        QVERIFY(!dock->results()->table(QStringLiteral("residuals")));
        // The 3D view draws P3 grey at its drawing position, labelled so; a click shows it
        // as not measured, with no deviation.
        VtkView* view = dock->sceneView();
        QTRY_VERIFY_WITH_TIMEOUT(view->renderedFrameCount() > 0, 20000);
        const verstak::Json* p3 = findPoint(result, "P3");
        QVERIFY(p3);
        const QPointF at = view->widgetPosition({(*p3)["nominal_dock_m"][0].get<double>(),
                                                 (*p3)["nominal_dock_m"][1].get<double>(),
                                                 (*p3)["nominal_dock_m"][2].get<double>()});
        QCOMPARE(view->pickAt(at.toPoint()), QStringLiteral("P3 (not measured)"));
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, at.toPoint());
        QCOMPARE(dock->pointDetails()->currentItem(), QStringLiteral("P3"));
        const QString details = dock->pointDetails()->text();
        QVERIFY2(details.contains(QStringLiteral("Not measured")), qPrintable(details));
        QVERIFY2(!details.contains(QStringLiteral("Deviation")), qPrintable(details));
        QVERIFY2(dock->adjustmentSummary().contains(QStringLiteral("No adjustment")), qPrintable(dock->adjustmentSummary()));
        if (const QByteArray shot = qgetenv("VERSTAK_SCREENSHOT_PLANNING"); !shot.isEmpty())
            QVERIFY(window.grab().save(QString::fromLocal8Bit(shot)));
    }

    void isolatedExampleTiesBases()
    {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        DockWorkspace* dock = openAndRun(window, "isolated.json");
        QVERIFY(dock);
        const verstak::Json& result = dock->lastOutput().result;
        QCOMPARE(result["approach"].get<std::string>(), std::string("isolated"));
        QCOMPARE(result["ties"].size(), std::size_t(1));
        verstak::PlotView* curve = dock->results()->plot(QStringLiteral("error_vs_common_points"));
        QVERIFY(curve);
        QVERIFY(!curve->figure().series.empty());
        // 3 … 8 common points; the first-order error falls as common points are added.
        const auto& linear = curve->figure().series.front();
        QCOMPARE(linear.x.size(), std::size_t(6));
        QVERIFY(linear.y.back() < linear.y.front());
        QCOMPARE(dock->results()->table(QStringLiteral("results"))->rowCount(), 6);
    }
};

QTEST_MAIN(TestDockWorkspace)
#include "test_dock_workspace.moc"
