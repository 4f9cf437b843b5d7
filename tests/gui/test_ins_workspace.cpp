// GUI test of the INS tab under Xvfb: open the article's study, run it, check that every
// plot has data and the comparison table has a row per estimator, write the report (a
// valid PDF), and check that an edit is validated and undoable.
#include "PlotView.h"
#include "ResultsView.h"
#include "ins/InsWorkspace.h"
#include "shell/MainWindow.h"

#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <qcustomplot.h>

namespace {

QString studyPath(const char* name)
{
    return QStringLiteral(VERSTAK_SOURCE_DIR "/resources/studies/ins/") + QLatin1String(name);
}

} // namespace

class TestInsWorkspace : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName(QStringLiteral("VerstakTest"));
        QCoreApplication::setApplicationName(QStringLiteral("gui-test"));
        QSettings().clear();
    }

    void articleRunsAndReports()
    {
        MainWindow window;
        window.resize(1600, 1000);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openStudy(studyPath("article.json"), false));
        auto* ins = qobject_cast<InsWorkspace*>(window.currentWorkspace());
        QVERIFY(ins);
        QSignalSpy finished(ins, &Workspace::runFinished);
        ins->runStudy();
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 300000);
        QVERIFY(ins->hasOutput());

        const verstak::RunOutput& output = ins->lastOutput();
        QVERIFY(output.figures.size() >= 15);
        for (const auto& figure : output.figures)
        {
            verstak::PlotView* plot = ins->results()->plot(QString::fromStdString(figure.id));
            QVERIFY2(plot, figure.id.c_str());
            QVERIFY2(!plot->figure().series.empty(), figure.id.c_str());
            QCOMPARE(plot->customPlot()->plottableCount(), int(plot->figure().series.size()));
            for (const auto& series : plot->figure().series)
                QVERIFY2(!series.x.empty() && series.x.size() == series.y.size(),
                         (figure.id + ": " + series.name).c_str());
        }
        // The article's figure: the true δV_E and five estimates over 350 s at 10 Hz.
        const auto& velocity = ins->results()->plot(QStringLiteral("state_dVE"))->figure();
        QCOMPARE(int(velocity.series.size()), 6);
        QCOMPARE(int(velocity.series[0].x.size()), 3501);
        QTableWidget* comparison = ins->results()->table(QStringLiteral("comparison"));
        QVERIFY(comparison);
        QCOMPARE(comparison->rowCount(), 5);

        QTemporaryDir dir;
        QString error;
        QVERIFY2(ins->writeReport(dir.filePath("report.pdf"), &error), qPrintable(error));
        QFile report(dir.filePath("report.pdf"));
        QVERIFY(report.open(QIODevice::ReadOnly));
        QCOMPARE(report.read(5), QByteArray("%PDF-"));
        QVERIFY(report.size() > 50000);

        if (const QByteArray shot = qgetenv("VERSTAK_SCREENSHOT"); !shot.isEmpty())
        {
            ins->results()->setCurrentWidget(ins->results()->plot(QStringLiteral("state_dVE")));
            QTest::qWait(300);
            QVERIFY(window.grab().save(QString::fromLocal8Bit(shot)));
        }
    }

    void editsAreValidatedAndUndoable()
    {
        MainWindow window;
        window.show();
        QVERIFY(window.openStudy(studyPath("schuler.json"), false));
        auto* ins = qobject_cast<InsWorkspace*>(window.currentWorkspace());
        QVERIFY(ins);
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
        auto* step = ins->findChild<QDoubleSpinBox*>(QStringLiteral("/duration_s"));
        step->setValue(500);
        QCOMPARE(ins->study(), original);
        QVERIFY2(ins->validationMessage().contains(QStringLiteral("outage")), qPrintable(ins->validationMessage()));
    }
};

QTEST_MAIN(TestInsWorkspace)
#include "test_ins_workspace.moc"
