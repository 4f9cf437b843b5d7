// GUI test of the INS tab under Xvfb: the article's study runs, every plot has data, the
// comparison table has a row per estimator and the report is a valid PDF; the walking-log
// example (from the resources) runs through its outages with its own plots and tables; a
// bad log is refused at import with its line; edits are validated and undoable; a run can
// be cancelled.
#include "PlotView.h"
#include "ResultsView.h"
#include "TaskRunner.h"
#include "ins/InsLogEditor.h"
#include "ins/InsWorkspace.h"
#include "shell/StudyFile.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <qcustomplot.h>

namespace {

QString studyPath(const char* name)
{
    return QStringLiteral(VERSTAK_SOURCE_DIR "/resources/studies/ins/") + QLatin1String(name);
}

void everyPlotHasData(InsWorkspace* ins)
{
    for (const auto& figure : ins->lastOutput().figures)
    {
        verstak::PlotView* plot = ins->results()->plot(QString::fromStdString(figure.id));
        QVERIFY2(plot, figure.id.c_str());
        QVERIFY2(!plot->figure().series.empty(), figure.id.c_str());
        QCOMPARE(plot->customPlot()->plottableCount(), int(plot->figure().series.size()));
        for (const auto& series : plot->figure().series)
            QVERIFY2(!series.x.empty() && series.x.size() == series.y.size(), (figure.id + ": " + series.name).c_str());
    }
}

void reportIsAPdf(InsWorkspace* ins, qint64 minimumSize)
{
    QTemporaryDir dir;
    QString error;
    QVERIFY2(ins->writeReport(dir.filePath("report.pdf"), &error), qPrintable(error));
    QFile report(dir.filePath("report.pdf"));
    QVERIFY(report.open(QIODevice::ReadOnly));
    QCOMPARE(report.read(5), QByteArray("%PDF-"));
    QVERIFY(report.size() > minimumSize);
    if (const QByteArray keep = qgetenv("VERSTAK_INS_REPORT_DIR"); !keep.isEmpty())
        QFile::copy(dir.filePath("report.pdf"),
                    QString::fromLocal8Bit(keep) + QLatin1Char('/') + QString::number(ins->lastOutput().figures.size()) +
                        QStringLiteral(".pdf"));
}

} // namespace

class TestInsWorkspace : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName(QStringLiteral("VerstakTest"));
        QCoreApplication::setApplicationName(QStringLiteral("gui-test-ins"));
        QSettings().clear();
    }

    void articleRunsAndReports()
    {
        InsWorkspace workspace;
        InsWorkspace* ins = &workspace;
        ins->resize(1600, 1000);
        ins->show();
        QVERIFY(QTest::qWaitForWindowExposed(ins));
        ins->loadStudy(studyfile::read(studyPath("article.json")), studyPath("article.json"));
        QSignalSpy finished(ins, &Workspace::runFinished);
        ins->runStudy();
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 300000);
        QVERIFY(ins->hasOutput());
        QVERIFY(ins->lastOutput().figures.size() >= 15);
        everyPlotHasData(ins);
        // The article's figure: the true δV_E and five estimates over 350 s at 10 Hz.
        const auto& velocity = ins->results()->plot(QStringLiteral("state_dVE"))->figure();
        QCOMPARE(int(velocity.series.size()), 6);
        QCOMPARE(int(velocity.series[0].x.size()), 3501);
        // ±3σ with the error, innovations with ±3√S, the model-switch timeline, the track.
        QCOMPARE(int(ins->results()->plot(QStringLiteral("error_akf"))->figure().series.size()), 3);
        QCOMPARE(int(ins->results()->plot(QStringLiteral("innovations_gmdh_nkf"))->figure().series.size()), 3);
        QVERIFY(ins->results()->plot(QStringLiteral("switches")));
        QVERIFY(ins->results()->plot(QStringLiteral("track"))->figure().equalAspect);
        QTableWidget* comparison = ins->results()->table(QStringLiteral("comparison"));
        QVERIFY(comparison);
        QCOMPARE(comparison->rowCount(), 5);
        reportIsAPdf(ins, 50000);

        if (const QByteArray shot = qgetenv("VERSTAK_SCREENSHOT"); !shot.isEmpty())
        {
            ins->results()->setCurrentWidget(ins->results()->plot(QStringLiteral("state_dVE")));
            QTest::qWait(300);
            QVERIFY(ins->grab().save(QString::fromLocal8Bit(shot)));
        }

        // A run can be cancelled; the shown results stay the last complete run's.
        QSignalSpy cancelled(ins->taskRunner(), &TaskRunner::cancelled);
        ins->runStudy();
        ins->taskRunner()->cancel();
        QTRY_COMPARE_WITH_TIMEOUT(cancelled.count(), 1, 60000);
        QCOMPARE(finished.count(), 1);
        QCOMPARE(comparison->rowCount(), 5);
    }

    void walkingLogExampleRunsWithOutages()
    {
        InsWorkspace workspace;
        InsWorkspace* ins = &workspace;
        ins->resize(1600, 1000);
        ins->show();
        QVERIFY(QTest::qWaitForWindowExposed(ins));
        // From the resources, as the Examples list loads it: the tab copies it with its logs
        // to real files and loads the copy.
        const QString example = QStringLiteral(":/studies/ins/walk.json");
        QVERIFY(ins->exampleStudies().contains(example));
        ins->loadStudy(studyfile::read(example), example);
        auto* kind = ins->findChild<QComboBox*>(QStringLiteral("studyKind"));
        QVERIFY(kind);
        QCOMPARE(kind->currentIndex(), 1);
        auto* imuFile = ins->logEditor()->findChild<QLineEdit*>(QStringLiteral("imu_file"));
        QTRY_VERIFY(!imuFile->text().isEmpty());
        QSignalSpy finished(ins, &Workspace::runFinished);
        ins->runStudy();
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 300000);
        QVERIFY2(ins->hasOutput(), qPrintable(ins->validationMessage()));
        everyPlotHasData(ins);
        for (const char* id : {"log_track", "log_outage_10s", "log_outage_30s", "log_outage_60s", "log_innovations_nkf",
                               "log_sigma", "log_nis", "log_heading"})
            QVERIFY2(ins->results()->plot(QString::fromLatin1(id)), id);
        // The track: GNSS, the aided solution, one dashed track per outage, the GNSS cut out.
        QCOMPARE(int(ins->results()->plot(QStringLiteral("log_track"))->figure().series.size()), 6);
        QCOMPARE(ins->results()->table(QStringLiteral("log_outages"))->rowCount(), 12);
        QCOMPARE(ins->results()->table(QStringLiteral("log_aided"))->rowCount(), 4);
        reportIsAPdf(ins, 50000);
        if (const QByteArray shot = qgetenv("VERSTAK_SCREENSHOT_WALK"); !shot.isEmpty())
        {
            ins->results()->setCurrentWidget(ins->results()->plot(QStringLiteral("log_track")));
            QTest::qWait(300);
            QVERIFY(ins->grab().save(QString::fromLocal8Bit(shot)));
        }
    }

    void badLogsAreRefusedAtImportWithTheirLine()
    {
        InsWorkspace workspace;
        InsWorkspace* ins = &workspace;
        ins->loadStudy(studyfile::read(studyPath("walk.json")), studyPath("walk.json"));
        const verstak::Json original = ins->study();
        QTemporaryDir dir;
        QFile good(QStringLiteral(VERSTAK_SOURCE_DIR "/resources/recordings/ins/walk-0827/gnss_1730_sf.pos"));
        QVERIFY(good.open(QIODevice::ReadOnly));
        QList<QByteArray> lines = good.readAll().split('\n');
        lines[200] = lines[200].left(60); // cut line 201
        QFile bad(dir.filePath("cut.pos"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write(lines.join('\n'));
        bad.close();
        QVERIFY(!ins->logEditor()->importGnss(dir.filePath("cut.pos")));
        QVERIFY2(ins->logEditor()->importStatus()->text().contains(QStringLiteral("cut.pos: line 201: expected 24 columns")),
                 qPrintable(ins->logEditor()->importStatus()->text()));
        QCOMPARE(ins->study(), original);
        // A good file is taken, undoably.
        QVERIFY(ins->logEditor()->importGnss(good.fileName()));
        QVERIFY(ins->logEditor()->importStatus()->text().contains(QStringLiteral("536 fixes")));
        QCOMPARE(ins->study()["log"]["gnss_file"].get<std::string>(), good.fileName().toStdString());
        QCOMPARE(ins->undoStack()->count(), 1);
        ins->undoStack()->undo();
        QCOMPARE(ins->study(), original);
        // The outages as the study has them.
        auto* lengths = ins->logEditor()->findChild<QLineEdit*>(QStringLiteral("outage_lengths"));
        QVERIFY(lengths);
        QCOMPARE(lengths->text(), QStringLiteral("10, 30, 60"));
    }

    void editsAreValidatedAndUndoable()
    {
        InsWorkspace workspace;
        InsWorkspace* ins = &workspace;
        ins->loadStudy(studyfile::read(studyPath("schuler.json")), studyPath("schuler.json"));
        const verstak::Json original = ins->study();
        auto* duration = ins->findChild<QDoubleSpinBox*>(QStringLiteral("/duration_s"));
        QVERIFY(duration);
        duration->setValue(5400);
        QCOMPARE(ins->study().at("duration_s").get<double>(), 5400.0);
        QCOMPARE(ins->undoStack()->count(), 1);
        ins->undoStack()->undo();
        QCOMPARE(ins->study(), original);
        QCOMPARE(duration->value(), 10800.0);
        // An edit the core refuses (an outage starting after the run) is not applied and says why.
        duration->setValue(500);
        QCOMPARE(ins->study(), original);
        QVERIFY2(ins->validationMessage().contains(QStringLiteral("outage")), qPrintable(ins->validationMessage()));
    }
};

QTEST_MAIN(TestInsWorkspace)
#include "test_ins_workspace.moc"
