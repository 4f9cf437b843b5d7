// GUI test of the Plasma tab under Xvfb: the simulated hardening run acquired live at
// 1 MS/s in real time for 60 s with the tab open and the recording on — no sample dropped,
// every record analysed within 1 s of its end (latency printed), the recording equal to
// what was acquired; the readouts, spectrum, spectrogram and trends fill; every state
// change raises an alarm that is acknowledged (and logged); scrubbing back shows an older
// record; the sound-card source says whether the machine has a device; the report. Then the
// recording opened offline (replayed as fast as possible): the same states record by record,
// and scrubbing through it. The batch run (F5) of the trials and of the hardening run: the
// article's comparison plots, the channels' figures and the supervisory loop's trade-off.
//
// VERSTAK_PLASMA_SCREENSHOT=<png> saves a screenshot of the running tab.
#include "AlarmList.h"
#include "Historian.h"
#include "PlotView.h"
#include "ResultsView.h"
#include "TrendView.h"
#include "plasma/PlasmaWorkspace.h"
#include "plasma/SoundCardCapture.h"
#include "plasma/pipeline.h"
#include "plasma/recording.h"
#include "shell/StudyFile.h"

#include <QLabel>
#include <QSignalSpy>
#include <QSlider>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <limits>

class TestPlasmaWorkspace : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QCoreApplication::setOrganizationName(QStringLiteral("VerstakTest"));
        QCoreApplication::setApplicationName(QStringLiteral("gui-test-plasma"));
        QSettings().clear();
    }

    void liveRunAtOneMegasamplePerSecond()
    {
        QTemporaryDir dir;
        PlasmaWorkspace workspace;
        PlasmaWorkspace* plasma = &workspace;
        QWidget& window = workspace;
        window.resize(1600, 1000);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const QString example = QStringLiteral(VERSTAK_SOURCE_DIR "/resources/studies/plasma/hardening_run.json");
        // 60 s: the schedule's last state is held to the end.
        verstak::Json study = studyfile::read(example);
        study["acquisition"]["duration_s"] = 60;
        study["schedule"].back()["duration_s"] = study["schedule"].back()["duration_s"].get<double>() + 40;
        plasma->loadStudy(study, example);
        // The capture source says plainly whether there is a device.
        QVERIFY(!plasma->sourceStatus()->text().isEmpty());
        if (SoundCardCapture::deviceName().isEmpty())
            QVERIFY(plasma->sourceStatus()->text().contains(QStringLiteral("No audio capture device")));

        plasma->setArchivePath(dir.filePath("archive.sqlite"));
        const QString recording = dir.filePath("live.h5");
        plasma->setRecordingPath(recording);
        plasma->setSpeed(1.0);
        QSignalSpy started(plasma, &LiveWorkspace::liveStarted);
        QSignalSpy finished(plasma, &PlasmaWorkspace::liveFinished);
        plasma->startLive(PlasmaWorkspace::Source::Simulator);
        QTRY_VERIFY_WITH_TIMEOUT(started.count() == 1, 120000);
        QElapsedTimer wall;
        wall.start();
        // Acknowledge each state-change alarm as it comes, like an operator.
        int acknowledged = 0;
        while (finished.count() == 0 && wall.elapsed() < 150000) {
            QTest::qWait(500);
            if (plasma->alarmList()->unacknowledgedCount() > 0) {
                acknowledged += plasma->alarmList()->unacknowledgedCount();
                plasma->acknowledgeAlarms(-1);
            }
            if (wall.elapsed() > 30000 && qEnvironmentVariableIsSet("VERSTAK_PLASMA_SCREENSHOT") && acknowledged > 0 &&
                !QFileInfo::exists(qEnvironmentVariable("VERSTAK_PLASMA_SCREENSHOT")))
                window.grab().save(qEnvironmentVariable("VERSTAK_PLASMA_SCREENSHOT"));
        }
        QCOMPARE(finished.count(), 1);
        const PlasmaFrame& frame = plasma->lastFrame();
        QCOMPARE(frame.samples, std::uint64_t(60'000'000));
        QCOMPARE(frame.dropped, std::uint64_t(0));
        QCOMPARE(int(plasma->recordRows().size()), 60);
        double maxLatency = 0, meanLatency = 0;
        for (const PlasmaRecordRow& row : plasma->recordRows()) {
            maxLatency = std::max(maxLatency, row.outcome.latency_ms);
            meanLatency += row.outcome.latency_ms / 60.0;
            QVERIFY2(row.outcome.latency_ms < 1000.0, qPrintable(QString::number(row.outcome.features.start_s)));
        }
        qInfo("live 1 MS/s for 60 s in %.1f s wall: latency mean %.2f ms, max %.2f ms; GUI %.2f ms per frame (max %.2f) over %d frames",
              wall.elapsed() / 1000.0, meanLatency, maxLatency, plasma->meanFrameMilliseconds(), plasma->maxFrameMilliseconds(),
              plasma->frameCount());
        // Every scripted change (6) came as an alarm, acknowledged and journalled.
        QVERIFY2(acknowledged >= 6, qPrintable(QString::number(acknowledged)));
        plasma->historian()->flush();
        int acks = 0;
        for (const auto& d : plasma->historian()->decisions(-1e300, 1e300))
            acks += d.action == QLatin1String("ack");
        QCOMPARE(acks, acknowledged);
        QVERIFY(plasma->historian()->samples(QStringLiteral("PL-STATE"), -1e300, 1e300).size() == 60);
        // The simulated plant's channels in the readouts: the holder heated from ambient.
        QVERIFY2(plasma->temperatureReadout()->text().contains(QStringLiteral("°C")), qPrintable(plasma->temperatureReadout()->text()));
        QVERIFY2(std::isfinite(frame.temperature_c) && frame.temperature_c > 25.0, qPrintable(QString::number(frame.temperature_c)));
        // The views have data.
        QVERIFY(!plasma->spectrumPlot()->figure().series.empty());
        QVERIFY(plasma->spectrumPlot()->figure().series[0].x.size() > 100);
        plasma->bandTrend()->flushPending();
        plasma->stateTrend()->flushPending();
        QCOMPARE(plasma->bandTrend()->bufferedSamples(0), 60);
        QCOMPARE(plasma->stateTrend()->bufferedSamples(0), 60);
        // Scrub back to the pulsating-cloud state (records 9…13).
        auto* scrub = plasma->findChild<QSlider*>(QStringLiteral("scrub"));
        QVERIFY(scrub && scrub->isEnabled());
        scrub->setValue(11);
        QVERIFY2(plasma->stateReadout()->text().contains(QStringLiteral("pulsating")), qPrintable(plasma->stateReadout()->text()));
        // The recording equals the acquisition.
        plasma->stopLive();
        verstak::plasma::Recording file(recording.toStdString());
        QCOMPARE(file.samples(), std::uint64_t(60'000'000));
        QCOMPARE(int(file.records().size()), 60);
        std::vector<std::int32_t> chunk(1 << 20);
        std::uint64_t hash = 0xcbf29ce484222325ull;
        for (std::uint64_t at = 0; at < file.samples();) {
            const std::size_t n = file.read(at, chunk.size(), chunk.data());
            hash = verstak::plasma::fnv1a(chunk.data(), n, hash);
            at += n;
        }
        QCOMPARE(hash, frame.checksum);
        QString error;
        QVERIFY2(plasma->writeReport(dir.filePath("report.pdf"), &error), qPrintable(error));
        QVERIFY(QFileInfo(dir.filePath("report.pdf")).size() > 2000);

        // Offline: the recording opened again and run through as fast as possible gives the
        // live run's states record by record; the slider scrubs through it.
        std::vector<int> liveStates;
        for (const PlasmaRecordRow& row : plasma->recordRows())
            liveStates.push_back(row.outcome.decision.state);
        plasma->setRecordingPath(QString());
        plasma->setReplayFile(recording);
        plasma->setSpeed(std::numeric_limits<double>::infinity());
        QSignalSpy replayed(plasma, &PlasmaWorkspace::liveFinished);
        plasma->startLive(PlasmaWorkspace::Source::Replay);
        QTRY_VERIFY_WITH_TIMEOUT(replayed.count() == 1, 300000);
        QCOMPARE(plasma->lastFrame().samples, std::uint64_t(60'000'000));
        QCOMPARE(int(plasma->recordRows().size()), 60);
        for (std::size_t i = 0; i < liveStates.size(); ++i)
            QVERIFY2(plasma->recordRows()[i].outcome.decision.state == liveStates[i], qPrintable(QString::number(i)));
        QVERIFY(plasma->temperatureReadout()->text().contains(QStringLiteral("no temperature channel")));
        scrub = plasma->findChild<QSlider*>(QStringLiteral("scrub"));
        scrub->setValue(11);
        QVERIFY2(plasma->stateReadout()->text().contains(QStringLiteral("pulsating")), qPrintable(plasma->stateReadout()->text()));
        scrub->setValue(20);
        QVERIFY2(plasma->stateReadout()->text().contains(QStringLiteral("micro-arcing")), qPrintable(plasma->stateReadout()->text()));
        plasma->stopLive();
    }

    void trialsAndSupervisoryLoopInTheRunResults()
    {
        QTemporaryDir dir;
        PlasmaWorkspace workspace;
        workspace.resize(1600, 1000);
        workspace.show();
        QVERIFY(QTest::qWaitForWindowExposed(&workspace));
        workspace.setArchivePath(dir.filePath("archive.sqlite"));
        // The five trials, as the examples box opens them (from the resources): the tab
        // mirrors the study with its series and frames into real files first. Nothing to
        // acquire live, everything in the batch run.
        const QString trials = QStringLiteral(":/studies/plasma/hardening_trials.json");
        workspace.loadStudy(studyfile::read(trials), trials);
        QTRY_VERIFY_WITH_TIMEOUT(!workspace.studyFile().startsWith(QLatin1Char(':')), 10000);
        QVERIFY2(QFileInfo::exists(QFileInfo(workspace.studyFile()).dir().filePath(QStringLiteral("trials/run_c_frames/frame_000400.jpg"))),
                 qPrintable(workspace.studyFile()));
        QSignalSpy failed(&workspace, &LiveWorkspace::liveFailed);
        workspace.startLive(PlasmaWorkspace::Source::Simulator);
        QCOMPARE(failed.count(), 1);
        QVERIFY(failed.at(0).at(0).toString().contains(QStringLiteral("Run (F5)")));
        QSignalSpy finished(&workspace, &Workspace::runFinished);
        workspace.runStudy();
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1, 120000);
        QVERIFY(workspace.hasOutput());
        for (const char* id : {"density_vs_heating_rate", "density_vs_max_temperature", "cloud_vs_heating_rate", "cloud_vs_max_temperature",
                               "channel_temperature", "channel_diameters", "channel_pulsation_distribution", "optical_spectrum"}) {
            verstak::PlotView* plot = workspace.results()->plot(QLatin1String(id));
            QVERIFY2(plot && !plot->figure().series.empty(), id);
        }
        QVERIFY(workspace.results()->table(QStringLiteral("trials")));
        QCOMPARE(workspace.results()->table(QStringLiteral("trials"))->rowCount(), 5);
        QString error;
        QVERIFY2(workspace.writeReport(dir.filePath("trials.pdf"), &error), qPrintable(error));
        if (qEnvironmentVariableIsSet("VERSTAK_PLASMA_REPORTS"))
            QFile::copy(dir.filePath("trials.pdf"), qEnvironmentVariable("VERSTAK_PLASMA_REPORTS") + QStringLiteral("/trials.pdf"));

        // The hardening run: acquisition, the simulated plant's channels and the loop's sweep.
        const QString run = QStringLiteral(VERSTAK_SOURCE_DIR "/resources/studies/plasma/hardening_run.json");
        workspace.loadStudy(studyfile::read(run), run);
        workspace.runStudy();
        QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 2, 300000);
        for (const char* id : {"states", "state_spectra", "channel_temperature", "loop_heating_rate", "loop_power", "tradeoff_hardness",
                               "tradeoff_unwanted_states"}) {
            verstak::PlotView* plot = workspace.results()->plot(QLatin1String(id));
            QVERIFY2(plot && !plot->figure().series.empty(), id);
        }
        QCOMPARE(workspace.results()->table(QStringLiteral("tradeoff"))->rowCount(), 6);
        QVERIFY2(workspace.writeReport(dir.filePath("run.pdf"), &error), qPrintable(error));
        if (qEnvironmentVariableIsSet("VERSTAK_PLASMA_REPORTS"))
            QFile::copy(dir.filePath("run.pdf"), qEnvironmentVariable("VERSTAK_PLASMA_REPORTS") + QStringLiteral("/run.pdf"));
    }
};

QTEST_MAIN(TestPlasmaWorkspace)
#include "test_plasma_workspace.moc"
