// GUI test of the Cluster tab under Xvfb: open the article's four layouts, run all launch
// orders, check the Gantt charts against the study (every operation of every wafer is a
// bar on its module; a module's utilisation is its total operation time over the lot
// time), swap two modules by dragging one onto the other's port and undo it, edit the
// recipe and the lot (bad values rejected), cancel a run, export the Gantt charts and the
// report, and run the layout search (its best layout cannot be worse than the article's
// four, which are among the layouts it searches).
#include "GanttView.h"
#include "ResultsView.h"
#include "TaskRunner.h"
#include "cluster/ClusterWorkspace.h"
#include "cluster/ToolEditor.h"
#include "shell/MainWindow.h"

#include <QFile>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <map>

namespace {

QString studyPath(const char* name)
{
    return QStringLiteral(VERSTAK_SOURCE_DIR "/resources/studies/cluster/") + QLatin1String(name);
}

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

verstak::Json assignment(const Workspace& w, int layout, const char* module)
{
    return w.study()["layouts"][static_cast<std::size_t>(layout)]["assignment"][module];
}

/// A left-button drag in the tool editor from one scene point to another, as a user does it.
void drag(ToolEditor* editor, QPointF fromScene, QPointF toScene)
{
    QWidget* viewport = editor->viewport();
    const QPoint from = editor->mapFromScene(fromScene);
    const QPoint to = editor->mapFromScene(toScene);
    QTest::mousePress(viewport, Qt::LeftButton, Qt::NoModifier, from);
    for (int step = 1; step <= 10; ++step)
    {
        const QPoint at = from + (to - from) * step / 10;
        QMouseEvent move(QEvent::MouseMove, at, viewport->mapToGlobal(at), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(viewport, &move);
    }
    QTest::mouseRelease(viewport, Qt::LeftButton, Qt::NoModifier, to);
}

} // namespace

class TestClusterWorkspace : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName(QStringLiteral("VerstakTest"));
        QCoreApplication::setApplicationName(QStringLiteral("gui-test-cluster"));
        QSettings().clear();
    }

    void articleLayouts()
    {
        MainWindow window;
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openStudy(studyPath("article.json"), false));
        auto* cluster = qobject_cast<ClusterWorkspace*>(window.currentWorkspace());
        QVERIFY(cluster);
        QVERIFY(!cluster->hasOutput()); // a run of all orders waits for Run

        // ---- run, and the Gantt charts against the study ---------------------------------
        QSignalSpy finished(cluster, &Workspace::runFinished);
        QElapsedTimer clock;
        clock.start();
        cluster->runStudy();
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1 && !cluster->taskRunner()->isRunning(), 120000);
        qInfo("a run of article.json (4 layouts x 6435 orders) took %lld ms", static_cast<long long>(clock.elapsed()));

        QTableWidget* summary = cluster->results()->table(QStringLiteral("summary"));
        QVERIFY(summary);
        QCOMPARE(summary->rowCount(), 4);
        QVERIFY(cluster->results()->plot(QStringLiteral("lot_time_histogram")));

        // Operation time of every module over the lot, from the study's recipes.
        std::map<QString, double> moduleWork;
        std::map<QString, int> operationsOfType;
        int wafers = 0;
        for (const auto& recipe : cluster->study()["recipes"])
        {
            const int count = recipe["count"].get<int>();
            wafers += count;
            operationsOfType[QString::fromStdString(recipe["type"].get<std::string>())] =
                static_cast<int>(recipe["route"].size());
            for (const auto& op : recipe["route"])
                moduleWork[QStringLiteral("module ") + QString::fromStdString(op["module"].get<std::string>())] +=
                    count * op["duration_s"].get<double>();
        }
        QCOMPARE(wafers, 15);

        verstak::GanttView* gantt = cluster->gantt();
        for (int layout = 0; layout < 4; ++layout)
        {
            cluster->setGanttLayout(layout);
            QCOMPARE(gantt->charts().size(), std::size_t(2)); // best above worst
            const verstak::Json& entry = cluster->lastOutput().result["layouts"][static_cast<std::size_t>(layout)];
            for (std::size_t c = 0; c < 2; ++c)
            {
                const verstak::GanttChart& chart = gantt->charts()[c];
                QCOMPARE(chart.horizon, entry[c == 0 ? "min_lot_time" : "max_lot_time"].get<double>());
                // Every operation of every wafer is one busy bar on its module row.
                std::map<int, int> operations;
                for (const auto& bar : chart.bars)
                    if (bar.busy && chart.rows[bar.row].startsWith(QStringLiteral("module ")))
                        ++operations[bar.label.toInt()];
                const verstak::Json order = entry[c == 0 ? "best_order" : "worst_order"];
                QCOMPARE(static_cast<int>(order.size()), wafers);
                for (int wafer = 1; wafer <= wafers; ++wafer)
                {
                    const QString type = QString::fromStdString(order[static_cast<std::size_t>(wafer - 1)].get<std::string>());
                    QVERIFY2(operations[wafer] == operationsOfType[type],
                             qPrintable(QStringLiteral("layout %1 chart %2 wafer %3: %4 module bars, route has %5")
                                            .arg(layout).arg(c).arg(wafer).arg(operations[wafer]).arg(operationsOfType[type])));
                }
                // A module's utilisation: its operation time over the lot time.
                const std::vector<double> shares = verstak::ganttUtilisation(chart);
                for (const auto& [row, work] : moduleWork)
                {
                    const int r = static_cast<int>(chart.rows.indexOf(row));
                    QVERIFY2(r >= 0, qPrintable(row));
                    QVERIFY2(std::abs(shares[static_cast<std::size_t>(r)] - work / chart.horizon) < 1e-9, qPrintable(row));
                }
                // The highlighted bottleneck is the most utilised row.
                const int bottleneck = verstak::ganttBottleneck(chart);
                QVERIFY(bottleneck >= 0);
                for (double share : shares)
                    QVERIFY(share <= shares[static_cast<std::size_t>(bottleneck)]);
            }
        }

        // ---- exports of the Gantt charts and the report ----------------------------------
        cluster->setGanttLayout(0);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QString error;
        QVERIFY2(gantt->exportPng(dir.filePath(QStringLiteral("g.png")), {1400, 800}, 1.0, &error), qPrintable(error));
        QCOMPARE(QImage(dir.filePath(QStringLiteral("g.png"))).size(), QSize(1400, 800));
        QVERIFY2(gantt->exportSvg(dir.filePath(QStringLiteral("g.svg")), {1400, 800}, &error), qPrintable(error));
        const QByteArray svg = readAll(dir.filePath(QStringLiteral("g.svg")));
        QVERIFY(svg.contains("module 10") && svg.contains("robot C2 arm B") && svg.contains("best launch order"));
        QVERIFY2(gantt->exportPdf(dir.filePath(QStringLiteral("g.pdf")), {297, 210}, verstak::GanttView::PageUnit::Millimetre,
                                  &error),
                 qPrintable(error));
        QVERIFY(readAll(dir.filePath(QStringLiteral("g.pdf"))).startsWith("%PDF-"));
        QVERIFY2(gantt->exportCsv(dir.filePath(QStringLiteral("g.csv")), &error), qPrintable(error));
        const QStringList csv = QString::fromUtf8(readAll(dir.filePath(QStringLiteral("g.csv"))))
                                    .split(QStringLiteral("\r\n"), Qt::SkipEmptyParts);
        QCOMPARE(csv.size(), 1 + static_cast<int>(gantt->charts()[0].bars.size() + gantt->charts()[1].bars.size()));
        const QString report = dir.filePath(QStringLiteral("report.pdf"));
        QVERIFY2(cluster->writeReport(report, &error), qPrintable(error));
        const QByteArray pdf = readAll(report);
        QVERIFY(pdf.startsWith("%PDF-") && pdf.trimmed().endsWith("%%EOF"));
        QVERIFY(pdf.size() > 50000); // four Gantt images, two figures, the tables

        // Hovering a bar shows its wafer.
        int moduleBar = 0;
        while (!gantt->charts()[0].rows[gantt->charts()[0].bars[static_cast<std::size_t>(moduleBar)].row].startsWith(
            QStringLiteral("module ")))
            ++moduleBar;
        const verstak::GanttBar& hovered = gantt->charts()[0].bars[static_cast<std::size_t>(moduleBar)];
        const QPointF centre = gantt->barCentre(0, moduleBar);
        QCOMPARE(gantt->barAt(centre), std::make_pair(0, moduleBar));
        QMouseEvent hover(QEvent::MouseMove, centre, gantt->mapToGlobal(centre), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(gantt, &hover);
        QVERIFY2(gantt->hoverText().contains(QStringLiteral("wafer %1 ").arg(hovered.label)), qPrintable(gantt->hoverText()));

        // ---- drag module 1 onto module 7's port: a swap, undoable --------------------------
        ToolEditor* editor = cluster->toolEditor();
        QCOMPARE(cluster->editedLayout(), 0);
        const verstak::Json port1 = assignment(*cluster, 0, "1");
        const verstak::Json port7 = assignment(*cluster, 0, "7");
        const verstak::Json before = cluster->study();
        drag(editor, editor->modulePosition(0), editor->modulePosition(6));
        QTRY_COMPARE(assignment(*cluster, 0, "1"), port7);
        QCOMPARE(assignment(*cluster, 0, "7"), port1);
        QCOMPARE(editor->modulePosition(0), editor->portPosition(1, 2)); // redrawn at C2:2
        cluster->undoStack()->undo();
        QCOMPARE(cluster->study(), before);
        cluster->undoStack()->redo();
        QCOMPARE(assignment(*cluster, 0, "1"), port7);
        cluster->undoStack()->undo();
        QCOMPARE(cluster->study(), before);

        // Dropping a module on the input load lock is refused with a reason.
        drag(editor, editor->modulePosition(0), editor->portPosition(0, 0));
        QTest::qWait(50);
        QCOMPARE(cluster->study(), before);
        QVERIFY2(cluster->validationMessage().contains(QStringLiteral("input load lock")),
                 qPrintable(cluster->validationMessage()));

        // ---- recipe and lot edits --------------------------------------------------------
        QTableWidget* recipes = cluster->recipeTable();
        QCOMPARE(recipes->rowCount(), 10 + 6);
        recipes->item(0, 3)->setText(QStringLiteral("abc")); // type 1 step 1 duration
        QTest::qWait(50);
        QCOMPARE(cluster->study(), before);
        QVERIFY(cluster->validationMessage().contains(QStringLiteral("must be a number")));
        QCOMPARE(recipes->item(0, 3)->text(), QStringLiteral("30"));
        recipes->item(0, 3)->setText(QStringLiteral("-5"));
        QTest::qWait(50);
        QCOMPARE(cluster->study(), before);
        QVERIFY2(cluster->validationMessage().contains(QStringLiteral("duration_s")), qPrintable(cluster->validationMessage()));
        recipes->item(0, 3)->setText(QStringLiteral("35,5"));
        QTRY_COMPARE(cluster->study()["recipes"][0]["route"][0]["duration_s"].get<double>(), 35.5);
        cluster->undoStack()->undo();
        QCOMPARE(cluster->study(), before);
        auto* lot = cluster->findChild<QSpinBox*>(QStringLiteral("lotSize1"));
        QVERIFY(lot);
        lot->setValue(3);
        QCOMPARE(cluster->study()["recipes"][1]["count"].get<int>(), 3);
        cluster->undoStack()->undo();
        QCOMPARE(cluster->study(), before);
        QCOMPARE(lot->value(), 7);
        QVERIFY(cluster->addWaferType(1)); // a type "3" with type 2's route
        QCOMPARE(cluster->study()["recipes"].size(), std::size_t(3));
        QCOMPARE(cluster->study()["recipes"][2]["type"].get<std::string>(), std::string("3"));
        QCOMPARE(recipes->rowCount(), 10 + 6 + 6);
        QVERIFY(cluster->findChild<QSpinBox*>(QStringLiteral("lotSize2")));
        QVERIFY(cluster->removeWaferType(0));
        QCOMPARE(cluster->study()["recipes"][0]["type"].get<std::string>(), std::string("2"));
        cluster->undoStack()->undo();
        cluster->undoStack()->undo();
        QCOMPARE(cluster->study(), before);
        QCOMPARE(recipes->rowCount(), 10 + 6);

        // ---- a run can be cancelled -------------------------------------------------------
        QSignalSpy cancelled(cluster->taskRunner(), &TaskRunner::cancelled);
        cluster->runStudy();
        cluster->taskRunner()->cancel();
        QTRY_COMPARE_WITH_TIMEOUT(cancelled.count(), 1, 60000);
        QCOMPARE(finished.count(), 1); // the shown results are still the first run's

        // ---- layout search ----------------------------------------------------------------
        double articleBest = 1e300;
        for (const auto& layout : cluster->lastOutput().result["layouts"])
            articleBest = std::min(articleBest, layout["min_lot_time"].get<double>());
        cluster->searchLayouts();
        QTRY_VERIFY_WITH_TIMEOUT(cluster->hasLayoutSearch(), 300000);
        const verstak::Json& search = cluster->layoutSearchOutput().result;
        QVERIFY(search["found"].get<bool>());
        QCOMPARE(search["layouts_total"].get<int>(), 24); // 4 movable modules: 4! layouts
        QVERIFY(search["best_lot_time"].get<double>() <= articleBest + 1e-9);
        QVERIFY(search["best_lot_time"].get<double>() >= search["lower_bound"].get<double>() - 1e-9);
        QVERIFY(cluster->addBestLayout());
        QCOMPARE(cluster->study()["layouts"].size(), std::size_t(5));
        QCOMPARE(cluster->editedLayout(), 4);
        cluster->undoStack()->undo();
        QCOMPARE(cluster->study(), before);
        QVERIFY2(cluster->writeReport(report, &error), qPrintable(error)); // with the search section

        if (const QByteArray shot = qgetenv("VERSTAK_SCREENSHOT"); !shot.isEmpty())
        {
            // The README's picture: layout 1 in the editor, a fresh run, the search result.
            cluster->setEditedLayout(0);
            cluster->runStudy();
            QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 2, 120000);
            cluster->setGanttLayout(0);
            QTest::qWait(300);
            QVERIFY(window.grab().save(QString::fromLocal8Bit(shot)));
        }
    }

    void moduleToFreePort()
    {
        // small.json: a 4-port ring fully used; give it a 5th port and move module B there.
        MainWindow window;
        window.resize(1200, 800);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openStudy(studyPath("small.json"), false));
        auto* cluster = qobject_cast<ClusterWorkspace*>(window.currentWorkspace());
        QVERIFY(cluster);
        const verstak::Json before = cluster->study();
        QTableWidget* robots = cluster->robotTable();
        robots->item(0, 1)->setText(QStringLiteral("five"));
        QTest::qWait(50);
        QCOMPARE(cluster->study(), before);
        robots->item(0, 1)->setText(QStringLiteral("5"));
        QTRY_COMPARE(cluster->study()["tool"]["clusters"][0]["ports"].get<int>(), 5);
        ToolEditor* editor = cluster->toolEditor();
        drag(editor, editor->modulePosition(1), editor->portPosition(0, 4));
        QTRY_COMPARE(assignment(*cluster, 0, "B")["port"].get<int>(), 4);
        cluster->undoStack()->undo();
        cluster->undoStack()->undo();
        QCOMPARE(cluster->study(), before);
    }
};

QTEST_MAIN(TestClusterWorkspace)
#include "test_cluster_workspace.moc"
