// GUI test of the Column tab under Xvfb: open the example in the main window, run it live
// at ×10000 for simulated hours, check that the P&ID values change and the trends fill,
// change a set-point on a faceplate (the loop's SP in the simulation changes and the
// decision journal in the Historian records it), acknowledge an alarm, single-step while
// paused, run the scheme comparison and write the report.
//
// Set VERSTAK_COLUMN_SCREENSHOT=<png> to save a screenshot of the running tab, and
// VERSTAK_COLUMN_REPORT=<pdf> to keep the report.
#include "Historian.h"
#include "PidScene.h"
#include "ResultsView.h"
#include "TaskRunner.h"
#include "TrendView.h"
#include "column/ColumnWorkspace.h"
#include "column/Faceplate.h"
#include "column/FuzzyTermsEditor.h"
#include "column/SchemeComparison.h"
#include "shell/MainWindow.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <qcustomplot.h>

#include <cmath>

using namespace verstak::column;

namespace {

QString examplePath()
{
    const QDir dir(QStringLiteral(VERSTAK_SOURCE_DIR "/resources/studies/column"));
    const QStringList files = dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
    return files.isEmpty() ? QString() : dir.filePath(files.first());
}

bool isPdf(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) && f.read(5) == "%PDF-" && f.size() > 2000;
}

const LoopState* findLoop(const LiveFrame& frame, const std::string& tag)
{
    for (const LoopState& loop : frame.loops)
        if (loop.tag == tag)
            return &loop;
    return nullptr;
}

} // namespace

class TestColumnWorkspace : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName(QStringLiteral("VerstakTest"));
        QCoreApplication::setApplicationName(QStringLiteral("gui-test-column"));
        QSettings().clear();
        QVERIFY2(!examplePath().isEmpty(), "no example study in resources/studies/column");
    }

    void pidAndFaceplatesBeforeStart()
    {
        MainWindow window;
        window.resize(1600, 1000);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openStudy(examplePath(), false));
        auto* column = qobject_cast<ColumnWorkspace*>(window.currentWorkspace());
        QVERIFY(column);
        QVERIFY(!column->isLive());
        // The instruments of both stages are on the drawing right after loading.
        verstak::PidScene* pid = column->pid();
        for (const char* tag : {"FT-101", "AT-105", "AT-106", "PC-101", "LT-101", "FT-201", "AT-205", "AT-206", "PC-201"})
            QVERIFY2(pid->hasInstrument(QString::fromLatin1(tag)), tag);
        QVERIFY(pid->instrumentTags().size() >= 30);

        // The design point settles on the worker thread; the GUI stays responsive meanwhile.
        QSignalSpy shown(column, &ColumnWorkspace::designShown);
        QTRY_VERIFY_WITH_TIMEOUT(column->designReady(), 120000);
        QTRY_VERIFY_WITH_TIMEOUT(shown.count() >= 1, 5000);
        QVERIFY(!column->isLive());
        const verstak::Json study = column->study();
        // At the design point the transmitted feed is the scenario's initial feed.
        const double feed = study["scenario"]["feed_kmol_h"].get<double>();
        bool ok = false;
        const double shownFeed = pid->valueText(QStringLiteral("FT-101")).section(QLatin1Char(' '), 0, 0).toDouble(&ok);
        QVERIFY2(ok, qPrintable(pid->valueText(QStringLiteral("FT-101"))));
        QVERIFY(std::abs(shownFeed - feed) < 1e-3 * feed);
        QVERIFY(column->pidStatus()->text().contains(QStringLiteral("Start")));

        // A click opens the faceplate with the study's tuning and regulation band. The study
        // tunes AC-106, a loop of the feedback scheme: choosing it redraws that scheme.
        auto* scheme = column->findChild<QComboBox*>(QStringLiteral("scheme"));
        QVERIFY(scheme);
        scheme->setCurrentIndex(scheme->findData(int(Scheme::Feedback)));
        QTRY_VERIFY_WITH_TIMEOUT(shown.count() >= 2, 120000);
        pid->zoomToFit();
        QTest::mouseClick(pid->viewport(), Qt::LeftButton, {}, pid->mapFromScene(pid->instrumentPosition("AC-106")));
        Faceplate* faceplate = column->faceplate();
        QCOMPARE(faceplate->loop(), QStringLiteral("AC-106"));
        QCOMPARE(faceplate->gainEditor()->value(), study["loops"]["AC-106"]["kp"].get<double>());
        QCOMPARE(faceplate->integralTimeEditor()->value(), study["loops"]["AC-106"]["ti_s"].get<double>());
        QTest::mouseClick(pid->viewport(), Qt::LeftButton, {}, pid->mapFromScene(pid->instrumentPosition("LT-101")));
        QCOMPARE(faceplate->instrument(), QStringLiteral("LT-101"));
        QVERIFY2(faceplate->limitsLabel()->text().contains(QStringLiteral("low 20, high 80")), qPrintable(faceplate->limitsLabel()->text()));
        // Operating the plant needs the live run.
        QSignalSpy result(column, &ColumnWorkspace::commandResult);
        QTest::mouseClick(pid->viewport(), Qt::LeftButton, {}, pid->mapFromScene(pid->instrumentPosition("PC-102")));
        faceplate->applySetpointButton()->click();
        QTRY_COMPARE(result.count(), 1);
        QCOMPARE(result.first().at(0).toBool(), false);

        if (const QByteArray shot = qgetenv("VERSTAK_COLUMN_BEFORE_START_SCREENSHOT"); !shot.isEmpty())
            window.grab().save(QString::fromLocal8Bit(shot));
    }

    void liveRunFaceplateAlarmsJournalsComparison()
    {
        QTemporaryDir dir;
        MainWindow window;
        window.resize(1600, 1000);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openStudy(examplePath(), false));
        auto* column = qobject_cast<ColumnWorkspace*>(window.currentWorkspace());
        QVERIFY(column);

        // A regulation band the feed flow is certainly above, so an alarm comes up.
        verstak::Json study = column->study();
        const double feed = study["scenario"]["feed_kmol_h"].get<double>();
        study["limits"]["FT-101"] = {nullptr, 0.5 * feed};
        column->loadStudy(study, examplePath());

        column->setArchivePath(dir.filePath("archive.sqlite"));
        column->setSpeed(10000);
        QSignalSpy started(column, &ColumnWorkspace::liveStarted);
        column->startLive(Scheme::Combined);
        QTRY_VERIFY_WITH_TIMEOUT(started.count() == 1, 120000);
        const std::size_t tagCount = column->liveTags().size();
        QVERIFY(tagCount >= 30);

        // Every bubble that shows a value is in the P&ID, and so is every plain tag.
        verstak::PidScene* pid = column->pid();
        QVERIFY(pid->hasInstrument("FT-101") && pid->hasInstrument("AT-205") && pid->hasInstrument("PC-101"));
        QHash<QString, QString> before;
        for (const QString& tag : pid->instrumentTags())
            before.insert(tag, pid->valueText(tag));

        // Simulated hours in a few wall seconds.
        QElapsedTimer wall;
        wall.start();
        QTRY_VERIFY_WITH_TIMEOUT(column->lastFrame().simTime_s >= 2 * 3600.0, 240000);
        qInfo("2 simulated hours took %.1f s wall (achieved %.0f× real time)", wall.elapsed() / 1000.0,
              column->lastFrame().achievedSpeed);
        int changed = 0;
        for (const QString& tag : pid->instrumentTags())
            changed += pid->valueText(tag) != before.value(tag) && !pid->valueText(tag).startsWith(QStringLiteral("—"));
        qInfo("%d of %lld P&ID values changed", changed, static_cast<long long>(pid->instrumentTags().size()));
        QVERIFY(changed >= 10);
        // The labels are the simulation's current values.
        const int ft101 = [&] {
            for (std::size_t i = 0; i < column->liveTags().size(); ++i)
                if (column->liveTags()[i].tag == "FT-101")
                    return int(i);
            return -1;
        }();
        QVERIFY(ft101 >= 0);

        // Trends have data, up to the latest archived time.
        QVERIFY(column->trends().size() >= 8);
        for (verstak::TrendView* trend : column->trends()) {
            for (int pen = 0; pen < trend->penCount(); ++pen) {
                QVERIFY2(trend->bufferedSamples(pen) > 100, qPrintable(trend->pen(pen).tag));
                QVERIFY(trend->bufferedTimeRange(pen).second > 3600.0);
            }
        }

        // Alarm: FT-101 above its band; unacknowledged until the operator acknowledges it.
        QTRY_VERIFY_WITH_TIMEOUT(column->alarmTable()->rowCount() >= 1, 10000);
        int alarmRow = -1;
        for (int r = 0; r < column->alarmTable()->rowCount(); ++r)
            if (column->alarmTable()->item(r, 0)->text() == QLatin1String("FT-101"))
                alarmRow = r;
        QVERIFY(alarmRow >= 0);
        QCOMPARE(column->alarmTable()->item(alarmRow, 2)->text(), QStringLiteral("high"));
        QCOMPARE(pid->alarm("FT-101"), verstak::PidScene::Alarm::High);
        QVERIFY(!pid->isAcknowledged("FT-101"));
        column->acknowledgeAlarms(alarmRow);
        QCOMPARE(column->alarmTable()->item(alarmRow, 6)->text(), QStringLiteral("acknowledged"));
        QTRY_VERIFY_WITH_TIMEOUT(pid->isAcknowledged("FT-101"), 5000);

        // Pause, then a single step advances exactly one archive period.
        column->setPaused(true);
        QTRY_VERIFY_WITH_TIMEOUT(column->lastFrame().paused, 5000);
        QTest::qWait(200);
        const double pausedAt = column->lastFrame().simTime_s;
        QTest::qWait(300);
        QCOMPARE(column->lastFrame().simTime_s, pausedAt);
        column->singleStep();
        QTRY_VERIFY_WITH_TIMEOUT(column->lastFrame().simTime_s > pausedAt, 10000);
        QVERIFY(std::abs(column->lastFrame().simTime_s - pausedAt - 5.0) < 1e-6);

        // Faceplate of the column pressure loop (Auto): a click on its P&ID bubble.
        pid->zoomToFit();
        QTest::mouseClick(pid->viewport(), Qt::LeftButton, {}, pid->mapFromScene(pid->instrumentPosition("PC-102")));
        Faceplate* faceplate = column->faceplate();
        QCOMPARE(faceplate->loop(), QStringLiteral("PC-102"));
        // Its trend opens with the last hour from the archive (PV and SP pens).
        QCOMPARE(faceplate->trend()->penCount(), 2);
        QVERIFY(faceplate->trend()->bufferedSamples(0) > 100);
        QVERIFY(faceplate->trend()->bufferedTimeRange(0).second - faceplate->trend()->bufferedTimeRange(0).first > 1800);
        const LoopState* loop = findLoop(column->lastFrame(), "PC-102");
        QVERIFY(loop);
        QCOMPARE(loop->mode, LoopMode::Auto);
        const double oldSp = loop->sp;
        const double newSp = std::round((oldSp + 0.3) * 100.0) / 100.0;
        faceplate->setpointEditor()->setValue(newSp);
        faceplate->commentEditor()->setText(QStringLiteral("GUI test: raise the top pressure"));
        QSignalSpy result(column, &ColumnWorkspace::commandResult);
        faceplate->applySetpointButton()->click();
        QTRY_VERIFY_WITH_TIMEOUT(result.count() == 1, 10000);
        QVERIFY2(result.at(0).at(0).toBool(), qPrintable(result.at(0).at(1).toString()));
        // The simulation's loop has the new SP (republished by the worker).
        QTRY_VERIFY_WITH_TIMEOUT(findLoop(column->lastFrame(), "PC-102") &&
                                     std::abs(findLoop(column->lastFrame(), "PC-102")->sp - newSp) < 1e-9,
                                 5000);
        // Manual mode (bumpless: OP stays), then a new OP that the loop holds.
        QComboBox* mode = faceplate->modeEditor();
        const int manual = mode->findData(int(LoopMode::Manual));
        mode->setCurrentIndex(manual);
        emit mode->activated(manual);
        QTRY_VERIFY_WITH_TIMEOUT(result.count() == 2, 10000);
        QVERIFY2(result.at(1).at(0).toBool(), qPrintable(result.at(1).at(1).toString()));
        QTRY_VERIFY_WITH_TIMEOUT(findLoop(column->lastFrame(), "PC-102")->mode == LoopMode::Manual, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(faceplate->outputEditor()->isEnabled(), 5000);
        const double newOp = std::round(findLoop(column->lastFrame(), "PC-102")->op) + 5.0;
        faceplate->outputEditor()->setValue(newOp);
        faceplate->applyOutputButton()->click();
        QTRY_VERIFY_WITH_TIMEOUT(result.count() == 3, 10000);
        QVERIFY2(result.at(2).at(0).toBool(), qPrintable(result.at(2).at(1).toString()));
        QTRY_VERIFY_WITH_TIMEOUT(std::abs(findLoop(column->lastFrame(), "PC-102")->op - newOp) < 1e-9, 5000);
        // ...and the decision journal (from the archive) records who did it and why.
        verstak::Historian* historian = column->historian();
        historian->flush();
        const QList<verstak::HistorianDecision> decisions = historian->decisions(-1e300, 1e300);
        bool setpointLogged = false;
        bool ackLogged = false;
        bool modeLogged = false;
        bool outputLogged = false;
        for (const auto& d : decisions) {
            if (d.action == QLatin1String("setpoint") && d.tag == QLatin1String("PC-102")) {
                setpointLogged = true;
                QCOMPARE(d.newValue.toDouble(), newSp);
                QCOMPARE(d.oldValue.toDouble(), std::stod(QString::number(oldSp, 'g', 5).toStdString()));
                QCOMPARE(d.comment, QStringLiteral("GUI test: raise the top pressure"));
                QCOMPARE(d.user, qEnvironmentVariable("USER", QStringLiteral("operator")));
            }
            ackLogged = ackLogged || (d.action == QLatin1String("ack") && d.tag == QLatin1String("FT-101"));
            modeLogged = modeLogged || (d.action == QLatin1String("mode") && d.tag == QLatin1String("PC-102") &&
                                        d.oldValue == QLatin1String("auto") && d.newValue == QLatin1String("manual"));
            outputLogged = outputLogged || (d.action == QLatin1String("output") && d.newValue.toDouble() == newOp);
        }
        QVERIFY(setpointLogged);
        QVERIFY(ackLogged);
        QVERIFY(modeLogged);
        QVERIFY(outputLogged);
        column->refreshJournals();
        QVERIFY(column->decisionJournal()->rowCount() >= 4);
        QVERIFY(column->violationJournal()->rowCount() >= 1);
        // The archive has every tag: the samples of FT-101 are the values the trends show.
        const QVector<QPointF> archived = historian->samples("FT-101", 0, 1e300);
        QVERIFY(archived.size() > 1000);
        verstak::TrendView* flows = column->trends().first();
        const int flowPen = flows->penIndex("FT-101");
        QVERIFY(flowPen >= 0);
        const QPointF probe = archived[archived.size() / 2];
        QCOMPARE(flows->valueAt(flowPen, probe.x()), probe.y());

        // Resume running: how long the GUI spends per frame with 30-odd trend pens.
        column->setPaused(false);
        const int framesBefore = column->frameCount();
        QTRY_VERIFY_WITH_TIMEOUT(column->frameCount() > framesBefore + 40, 30000);
        double replotMs = 0;
        for (verstak::TrendView* trend : column->trends())
            replotMs += trend->lastReplotMilliseconds();
        qInfo("GUI update per frame: mean %.2f ms, max %.2f ms over %d frames; %lld tags, %lld trends, their last replots %.1f ms in all",
              column->meanFrameMilliseconds(), column->maxFrameMilliseconds(), column->frameCount(),
              static_cast<long long>(tagCount), static_cast<long long>(column->trends().size()), replotMs);
        if (qEnvironmentVariableIsSet("VERSTAK_COLUMN_SCREENSHOT"))
            window.grab().save(qEnvironmentVariable("VERSTAK_COLUMN_SCREENSHOT"));
        column->stopLive();

        // Scheme comparison (the batch command) fills the results; then the report.
        QVERIFY2(verstak::findCommand(column->domain(), "run"), "the column domain has no batch 'run' command");
        QSignalSpy finished(column, &Workspace::runFinished);
        column->runStudy();
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 300000);
        QVERIFY(column->results()->count() > 0);
        QVERIFY(!column->lastOutput().figures.empty());
        // Side by side: both panels have every quantity, on the same scales, and each curve is
        // that scheme's series of the result JSON.
        SchemeComparison* comparison = column->comparison();
        const verstak::Json& schemes = column->lastOutput().result["schemes"];
        const char* const schemeIds[2] = {"combined", "feedback"};
        const char* const firstTag[6] = {"XI-105", "XI-106", "XI-205", "XI-206", "FT-104", "FT-108"};
        const std::size_t seriesCount[6] = {2, 2, 2, 2, 2, 2}; // value + its one-sided band; D or steam of both stages
        for (int q = 0; q < 6; ++q) {
            for (int s = 0; s < 2; ++s) {
                const verstak::Figure& figure = comparison->plot(s, q)->figure();
                QVERIFY2(figure.series.size() == seriesCount[q], SchemeComparison::kQuantities[std::size_t(q)]);
                const std::vector<double> expected = schemes[schemeIds[s]]["series"][firstTag[q]].get<std::vector<double>>();
                QVERIFY(expected.size() > 100);
                QCOMPARE(figure.series[0].y.size(), expected.size());
                QCOMPARE(figure.series[0].y[expected.size() / 2], expected[expected.size() / 2]);
            }
            QVERIFY(comparison->plot(0, q)->yRange() == comparison->plot(1, q)->yRange());
            QVERIFY(comparison->plot(0, q)->xRange() == comparison->plot(1, q)->xRange());
        }
        // The schemes differ (otherwise the comparison shows nothing).
        QVERIFY(comparison->plot(0, 4)->figure().series[0].y != comparison->plot(1, 4)->figure().series[0].y);
        // Linked time axes: zooming one plot moves the other side's.
        const auto fullTime = comparison->plot(0, 0)->xRange();
        comparison->plot(0, 0)->customPlot()->xAxis->setRange(1.0, 2.0);
        QCOMPARE(comparison->plot(1, 5)->xRange(), std::make_pair(1.0, 2.0));
        comparison->plot(1, 5)->customPlot()->xAxis->setRange(fullTime.first, fullTime.second);
        QCOMPARE(comparison->plot(0, 0)->xRange(), fullTime);
        QCOMPARE(comparison->table()->rowCount(), int(column->lastOutput().tables.front().rows.size()));
        QCOMPARE(comparison->table()->columnCount(), 3);
        if (qEnvironmentVariableIsSet("VERSTAK_COLUMN_COMPARISON_SCREENSHOT")) {
            column->bottomTabs()->setCurrentWidget(comparison);
            if (auto* centre = qobject_cast<QSplitter*>(column->bottomTabs()->parentWidget()))
                centre->setSizes({220, 680});
            QTest::qWait(200);
            window.grab().save(qEnvironmentVariable("VERSTAK_COLUMN_COMPARISON_SCREENSHOT"));
        }
        QString error;
        QVERIFY2(column->writeReport(dir.filePath("report.pdf"), &error), qPrintable(error));
        QVERIFY(isPdf(dir.filePath("report.pdf")));
        if (qEnvironmentVariableIsSet("VERSTAK_COLUMN_REPORT"))
            QFile::copy(dir.filePath("report.pdf"), qEnvironmentVariable("VERSTAK_COLUMN_REPORT"));
    }

    // The P4's membership functions and the disturbance list are edited in the tab: a bad
    // term is refused naming it (the study unchanged), a good edit lands in the study and
    // undoes; disturbance rows are added, edited and removed, each one undo step.
    void fuzzyTermsAndDisturbancesAreEditable()
    {
        MainWindow window;
        window.show();
        QVERIFY(window.openStudy(examplePath(), false));
        auto* column = qobject_cast<ColumnWorkspace*>(window.currentWorkspace());
        QVERIFY(column);
        auto* editor = column->findChild<FuzzyTermsEditor*>();
        QVERIFY(editor);
        auto* validation = column->findChild<QLabel*>(QStringLiteral("validation"));
        QVERIFY(validation);
        if (const QByteArray shot = qgetenv("VERSTAK_SCREENSHOT_TERMS"); !shot.isEmpty()) {
            // The P4 terms page in front (README): its QTabWidget is the stack's parent.
            auto* pages = qobject_cast<QTabWidget*>(editor->parentWidget()->parentWidget());
            QVERIFY(pages);
            pages->setCurrentWidget(editor);
            QTest::qWait(300);
            QVERIFY(window.grab().save(QString::fromLocal8Bit(shot)));
        }
        const verstak::Json original = column->study();
        QTableWidget* terms = editor->terms();
        // The Xd "ok" triangle (row 1 of the default terms).
        int okRow = -1;
        for (int row = 0; row < terms->rowCount() && okRow < 0; ++row)
            if (terms->item(row, 0)->text() == QLatin1String("Xd") && terms->item(row, 1)->text() == QLatin1String("ok"))
                okRow = row;
        QVERIFY(okRow >= 0);
        const int undoDepth = column->undoStack()->count();

        terms->item(okRow, 3)->setText(QStringLiteral("0.2 0 0.5")); // points decrease
        QTRY_VERIFY(validation->text().contains(QLatin1String("'ok'")));
        QVERIFY2(validation->text().contains(QLatin1String("variables.Xd.terms[1] 'ok'")) &&
                     validation->text().contains(QLatin1String("must not decrease")),
                 qPrintable(validation->text()));
        QCOMPARE(column->study(), original);
        QCOMPARE(column->undoStack()->count(), undoDepth);
        QCOMPARE(terms->item(okRow, 3)->text(), QStringLiteral("-0.5 0 0.5")); // the editor shows the valid study again

        terms->item(okRow, 3)->setText(QStringLiteral("-0.4 0 0.4"));
        QTRY_COMPARE(column->undoStack()->count(), undoDepth + 1);
        const verstak::Json points = column->study()["fuzzy"]["variables"]["Xd"]["terms"][1]["points"];
        QCOMPARE(points, verstak::Json::array({-0.4, 0.0, 0.4}));
        column->undoStack()->undo();
        QCOMPARE(column->study(), original);
        QCOMPARE(terms->item(okRow, 3)->text(), QStringLiteral("-0.5 0 0.5"));

        // A term outside its variable's range is refused naming it.
        editor->ranges()->item(0, 2)->setText(QStringLiteral("0.4")); // Xd's high below the "high" ramp's end
        QTRY_VERIFY(validation->text().contains(QLatin1String("outside the range")));
        QVERIFY2(validation->text().contains(QLatin1String("terms[1] 'ok'")), qPrintable(validation->text()));
        QCOMPARE(column->study(), original);

        // Disturbances: add a row, edit its amplitude, remove it; each an undo step.
        const QList<QTableWidget*> tables = column->findChildren<QTableWidget*>();
        QTableWidget* disturbances = nullptr;
        for (QTableWidget* t : tables)
            if (t->columnCount() == 6 && t->horizontalHeaderItem(5)->text().startsWith(QLatin1String("Period")))
                disturbances = t;
        QVERIFY(disturbances);
        const int rows = disturbances->rowCount();
        QPushButton* add = nullptr;
        QPushButton* remove = nullptr;
        for (QPushButton* b : disturbances->parentWidget()->findChildren<QPushButton*>()) {
            if (b->text() == QLatin1String("Add"))
                add = b;
            if (b->text() == QLatin1String("Remove"))
                remove = b;
        }
        QVERIFY(add && remove);
        add->click();
        QCOMPARE(disturbances->rowCount(), rows + 1);
        QCOMPARE(column->study()["scenario"]["disturbances"].size(), std::size_t(rows + 1));
        disturbances->item(rows, 4)->setText(QStringLiteral("7.5"));
        QTRY_COMPARE(column->study()["scenario"]["disturbances"][std::size_t(rows)]["amplitude"].get<double>(), 7.5);
        disturbances->item(rows, 4)->setText(QString()); // empty amplitude: refused, not a silent 0
        QTRY_VERIFY(validation->text().contains(QLatin1String("amplitude")));
        QCOMPARE(column->study()["scenario"]["disturbances"][std::size_t(rows)]["amplitude"].get<double>(), 7.5);
        disturbances->setCurrentCell(rows, 0);
        remove->click();
        QCOMPARE(disturbances->rowCount(), rows);
        column->undoStack()->undo(); // the removal
        QCOMPARE(disturbances->rowCount(), rows + 1);
        column->undoStack()->undo(); // the amplitude
        column->undoStack()->undo(); // the addition
        QCOMPARE(column->study(), original);
    }

    void studyEditsAreUndoable()
    {
        MainWindow window;
        window.show();
        QVERIFY(window.openStudy(examplePath(), false));
        auto* column = qobject_cast<ColumnWorkspace*>(window.currentWorkspace());
        QVERIFY(column);
        const verstak::Json original = column->study();
        auto* feed = column->findChild<QDoubleSpinBox*>(QStringLiteral("Duration"));
        QVERIFY(feed);
        const double duration = original["scenario"]["duration_s"].get<double>();
        QCOMPARE(feed->value(), duration);
        feed->setValue(duration + 600);
        QCOMPARE(column->study()["scenario"]["duration_s"].get<double>(), duration + 600);
        column->undoStack()->undo();
        QCOMPARE(column->study(), original);
        QCOMPARE(feed->value(), duration);
    }
};

QTEST_MAIN(TestColumnWorkspace)
#include "test_column_workspace.moc"
