// SPDX-License-Identifier: GPL-3.0-or-later
//
// Historian: every appended sample reaches the database (counted with SQL on a separate
// connection), queries return exactly what was appended, decimation keeps each bucket's
// extremes (checked against a brute-force pass), the journals round-trip, CSV export,
// reopening continues the archive, a full queue is reported, and an archive whose writer
// process is SIGKILLed mid-run stays consistent and holds only whole committed steps.
#include "Historian.h"
#include "historian_test_config.h"

#include <QFile>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <cstdint>
#include <limits>

using namespace verstak;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

HistorianConfig sqliteFile(const QString& path)
{
    HistorianConfig config;
    config.database = path;
    return config;
}

// Runs `sql` on its own connection to the archive and returns the first column of every row.
QVariantList sqlColumn(const HistorianConfig& config, const QString& sql)
{
    QVariantList column;
    const QString name = QStringLiteral("test-raw");
    QString error;
    if (openHistorianConnection(config, name, &error)) {
        QSqlQuery query(QSqlDatabase::database(name));
        if (query.exec(sql))
            while (query.next())
                column.append(query.value(0));
        else
            qWarning() << sql << query.lastError().text();
    } else {
        qWarning() << error;
    }
    QSqlDatabase::removeDatabase(name);
    return column;
}

template <typename Archive>
qint64 sqlCount(const Archive& archive, const QString& sql)
{
    const QVariantList column = sqlColumn(archive, sql);
    return column.isEmpty() ? -1 : column.first().toLongLong();
}

// Deterministic pseudo-random values in [-1, 1) (64-bit LCG, top bits).
struct Lcg
{
    std::uint64_t state = 0x2545F4914F6CDD1DULL;
    double next()
    {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return double(state >> 11) / double(1ULL << 53) * 2.0 - 1.0;
    }
};

// The PostgreSQL server for the "pgsql" rows, from VERSTAK_TEST_PGSQL="host=H port=P user=U
// dbname=D" (libpq style); without it those rows are skipped. Its tables are dropped per test.
HistorianConfig postgresConfig()
{
    return verstak::test::postgresConfig(qEnvironmentVariable("VERSTAK_TEST_PGSQL"));
}

// A new, empty archive on the backend of the current global data row.
HistorianConfig archiveConfig(const QTemporaryDir& dir, const QString& name = QStringLiteral("archive.sqlite"))
{
    QFETCH_GLOBAL(QString, backend);
    if (backend == QLatin1String("sqlite"))
        return sqliteFile(dir.filePath(name));
    const HistorianConfig config = postgresConfig();
    for (const char* table : {"samples", "tags", "violations", "decisions", "runs", "meta"})
        sqlColumn(config, QStringLiteral("DROP TABLE IF EXISTS %1").arg(QLatin1String(table)));
    return config;
}

bool onSqlite()
{
    QFETCH_GLOBAL(QString, backend);
    return backend == QLatin1String("sqlite");
}

}  // namespace

class TestHistorian : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase_data();
    void init();
    void rowsWrittenEqualSamplesProduced();
    void rangeQueryReturnsExactlyTheAppendedValues();
    void decimationKeepsEachBucketsMinimumAndMaximum();
    void repeatedTimeReplacesTheValue();
    void violationIsInsertedThenUpdatedWhenItEnds();
    void decisionsRoundTrip();
    void csvExportHasOneLinePerTimeAndOneColumnPerTag();
    void reopeningContinuesTheArchive();
    void fullQueueIsReportedAndDropsNewSamples();
    void openFailuresNameTheCause();
    void settingsRoundTrip();
    void killedWriterLeavesAConsistentArchive();
};

// Every test runs on SQLite, and also on a PostgreSQL server when VERSTAK_TEST_PGSQL names one.
void TestHistorian::initTestCase_data()
{
    QTest::addColumn<QString>("backend");
    QTest::newRow("sqlite") << QStringLiteral("sqlite");
    QTest::newRow("pgsql") << QStringLiteral("pgsql");
}

void TestHistorian::init()
{
    if (!onSqlite() && qEnvironmentVariableIsEmpty("VERSTAK_TEST_PGSQL"))
        QSKIP("no PostgreSQL server: set VERSTAK_TEST_PGSQL=\"host=… port=… user=… dbname=…\" "
              "(scripts/test starts a throwaway one)");
}

void TestHistorian::rowsWrittenEqualSamplesProduced()
{
    QTemporaryDir dir;
    HistorianConfig config = archiveConfig(dir);
    config.batchRows = 700;  // many batches, and statements that do not fill the 64-row insert
    Historian historian;
    QSignalSpy failures(&historian, &Historian::writeFailed);
    QString error;
    QVERIFY2(historian.open(config, &error), qPrintable(error));
    const QVector<int> ids = {historian.registerTag("FT-101", "kmol/h", "feed"),
                              historian.registerTag("AT-102", "mol/mol", "purity"),
                              historian.registerTag("PT-101", "kPa", "top pressure")};
    QCOMPARE(ids.size(), 3);
    const int steps = 10007;
    for (int i = 0; i < steps; ++i)
        historian.appendSamples(0.5 * i, ids, {double(i), 2.0 * i, -double(i)});
    historian.flush();
    QCOMPARE(failures.count(), 0);
    QCOMPARE(historian.samplesDropped(), 0);
    QCOMPARE(historian.samplesWritten(), qint64(3 * steps));
    QCOMPARE(historian.lastTime(), 0.5 * (steps - 1));
    // Counted by SQL on an independent connection, while the historian is still open.
    QCOMPARE(sqlCount(config, "SELECT COUNT(*) FROM samples"), qint64(3 * steps));
    for (int id : ids)
        QCOMPARE(sqlCount(config, QStringLiteral("SELECT COUNT(*) FROM samples WHERE tag_id = %1").arg(id)),
                 qint64(steps));
    // The sum of FT-101 over all steps: sum of 0..steps-1.
    QCOMPARE(sqlCount(config, QStringLiteral("SELECT CAST(SUM(value) AS INTEGER) FROM samples WHERE tag_id = %1")
                                           .arg(ids[0])),
             qint64(steps) * (steps - 1) / 2);
    if (onSqlite())
        QCOMPARE(sqlColumn(config, "PRAGMA journal_mode").value(0).toString(), QStringLiteral("wal"));
}

void TestHistorian::rangeQueryReturnsExactlyTheAppendedValues()
{
    QTemporaryDir dir;
    Historian historian;
    QString error;
    QVERIFY2(historian.open(archiveConfig(dir), &error), qPrintable(error));
    const int a = historian.registerTag("A", "", "");
    const int b = historian.registerTag("B", "", "");
    QVector<double> expected;
    for (int i = 0; i < 500; ++i) {
        const double value = std::sin(0.1 * i) * 1e3 + 1.0 / 3.0;
        historian.appendSamples(i, {a, b}, {value, -value});
        if (i >= 101 && i <= 200)
            expected.append(value);
    }
    historian.flush();
    const QVector<QPointF> points = historian.samples("A", 100.5, 200.0);
    QCOMPARE(points.size(), expected.size());
    for (int k = 0; k < points.size(); ++k) {
        QCOMPARE(points[k].x(), 101.0 + k);
        QCOMPARE(points[k].y(), expected[k]);  // bit-exact round trip through the database
    }
    QCOMPARE(historian.samples("B", 0, 0).value(0).y(), -(1.0 / 3.0));
    QVERIFY(historian.samples("A", 600, 700).isEmpty());
    QVERIFY(historian.samples("no such tag", 0, 1000).isEmpty());
    QVERIFY(historian.samples("A", 200, 100).isEmpty());
    // maxPoints above the row count returns the raw rows.
    QCOMPARE(historian.samples("A", 0, 499, 1000).size(), 500);
    // A bad (NaN) value is archived as such, not as 0.
    historian.appendSamples(1000, {a}, {kNaN});
    historian.flush();
    const QVector<QPointF> bad = historian.samples("A", 1000, 1000);
    QCOMPARE(bad.size(), 1);
    QVERIFY(std::isnan(bad[0].y()));
}

void TestHistorian::decimationKeepsEachBucketsMinimumAndMaximum()
{
    QTemporaryDir dir;
    Historian historian;
    QString error;
    QVERIFY2(historian.open(archiveConfig(dir), &error), qPrintable(error));
    const int id = historian.registerTag("AT-102", "mol/mol", "");
    Lcg lcg;
    QVector<QPointF> all;
    for (int i = 0; i < 20000; ++i) {
        const double t = 0.25 * i;
        double value = lcg.next();
        if (i == 12345)
            value = 50.0;  // a single spike must survive
        all.append(QPointF(t, value));
        historian.appendSamples(t, {id}, {value});
    }
    historian.flush();

    // Brute force over the same buckets: [first, last] of the queried rows in 150 equal parts.
    const double t0 = 1000.0, t1 = 4000.0;
    const int maxPoints = 300, buckets = maxPoints / 2;
    QVector<QPointF> inRange;
    for (const QPointF& p : all)
        if (p.x() >= t0 && p.x() <= t1)
            inRange.append(p);
    const double first = inRange.first().x(), width = (inRange.last().x() - first) / buckets;
    QVector<QPointF> low(buckets, QPointF(0, 1e300)), high(buckets, QPointF(0, -1e300));
    for (const QPointF& p : inRange) {
        const int b = std::min(buckets - 1, int((p.x() - first) / width));
        if (p.y() < low[b].y())
            low[b] = p;
        if (p.y() > high[b].y())
            high[b] = p;
    }
    QVector<QPointF> expected;
    for (int b = 0; b < buckets; ++b) {
        const bool lowFirst = low[b].x() < high[b].x();
        expected.append(lowFirst ? low[b] : high[b]);
        expected.append(lowFirst ? high[b] : low[b]);
    }

    const QVector<QPointF> points = historian.samples("AT-102", t0, t1, maxPoints);
    QCOMPARE(points.size(), expected.size());
    for (int k = 0; k < points.size(); ++k) {
        QCOMPARE(points[k].x(), expected[k].x());
        QCOMPARE(points[k].y(), expected[k].y());
    }
    // The spike at t = 3086.25 is in the range and is the overall maximum.
    const QVector<QPointF> whole = historian.samples("AT-102", 0, 1e9, 400);
    QVERIFY(whole.size() <= 400);
    QVERIFY(whole.contains(QPointF(0.25 * 12345, 50.0)));
}

void TestHistorian::repeatedTimeReplacesTheValue()
{
    QTemporaryDir dir;
    HistorianConfig config = archiveConfig(dir);
    Historian historian;
    QString error;
    QVERIFY2(historian.open(config, &error), qPrintable(error));
    const int id = historian.registerTag("LT-101", "%", "");
    historian.appendSamples(5, {id}, {1.0});
    historian.appendSamples(5, {id}, {2.0});  // same batch: the later value wins
    historian.flush();
    historian.appendSamples(5, {id}, {3.0});  // a later batch replaces it too
    historian.flush();
    QCOMPARE(sqlCount(config, "SELECT COUNT(*) FROM samples"), qint64(1));
    QCOMPARE(historian.samples("LT-101", 0, 10), QVector<QPointF>{QPointF(5, 3.0)});
}

void TestHistorian::violationIsInsertedThenUpdatedWhenItEnds()
{
    QTemporaryDir dir;
    HistorianConfig config = archiveConfig(dir);
    Historian historian;
    QString error;
    QVERIFY2(historian.open(config, &error), qPrintable(error));
    historian.recordViolation({"AT-102", "low", 120.0, kNaN, 0.991, 0.995});
    historian.recordViolation({"PT-101", "high", 500.0, 530.0, 14.2, 13.5});
    historian.flush();
    QList<HistorianViolation> found = historian.violations(0, 1000);
    QCOMPARE(found.size(), 2);
    QCOMPARE(found[0].tag, QStringLiteral("AT-102"));
    QVERIFY(std::isnan(found[0].end_s));  // still active
    QCOMPARE(found[0].peak, 0.991);

    historian.recordViolation({"AT-102", "low", 120.0, 180.0, 0.987, 0.995});  // it ends
    historian.flush();
    QCOMPARE(sqlCount(config, "SELECT COUNT(*) FROM violations"), qint64(2));
    found = historian.violations(150, 160);  // overlaps only the first
    QCOMPARE(found.size(), 1);
    QCOMPARE(found[0].side, QStringLiteral("low"));
    QCOMPARE(found[0].start_s, 120.0);
    QCOMPARE(found[0].end_s, 180.0);
    QCOMPARE(found[0].peak, 0.987);
    QCOMPARE(found[0].limit, 0.995);
    QCOMPARE(historian.violations(181, 499).size(), 0);
    // An entry the schema would refuse is refused at once and does not cost the batch.
    QSignalSpy failures(&historian, &Historian::writeFailed);
    historian.recordViolation({"", "low", 1.0, kNaN, 0, 0});
    historian.recordViolation({"AT-102", "low", kNaN, kNaN, 0, 0});
    QCOMPARE(failures.count(), 2);
    const int id = historian.registerTag("AT-102", "mol/mol", "");
    historian.appendSamples(1.0, {id}, {0.99});
    historian.flush();
    QCOMPARE(historian.samplesWritten(), qint64(1));
    QCOMPARE(failures.count(), 2);
    QCOMPARE(historian.violations(520, 2000).value(0).tag, QStringLiteral("PT-101"));
}

void TestHistorian::decisionsRoundTrip()
{
    QTemporaryDir dir;
    Historian historian;
    QString error;
    QVERIFY2(historian.open(archiveConfig(dir), &error), qPrintable(error));
    const QList<HistorianDecision> written = {
        {10.0, "operator", "mode", "PC-101", "Auto", "Manual", "valve check"},
        {20.5, "Иванов", "setpoint", "PC-101", "2.5", "2.7", "вакуум, «по заданию»"},
        {30.0, "operator", "ack", "AT-102", "", "", ""},
    };
    for (const HistorianDecision& d : written)
        historian.recordDecision(d);
    historian.flush();
    const QList<HistorianDecision> read = historian.decisions(15, 30);
    QCOMPARE(read.size(), 2);
    for (int k = 0; k < 2; ++k) {
        const HistorianDecision& w = written[k + 1];
        QCOMPARE(read[k].time_s, w.time_s);
        QCOMPARE(read[k].user, w.user);
        QCOMPARE(read[k].action, w.action);
        QCOMPARE(read[k].tag, w.tag);
        QCOMPARE(read[k].oldValue, w.oldValue);
        QCOMPARE(read[k].newValue, w.newValue);
        QCOMPARE(read[k].comment, w.comment);
    }
    QCOMPARE(historian.decisions(0, 100).size(), 3);
}

void TestHistorian::csvExportHasOneLinePerTimeAndOneColumnPerTag()
{
    QTemporaryDir dir;
    Historian historian;
    QString error;
    QVERIFY2(historian.open(archiveConfig(dir), &error), qPrintable(error));
    const int feed = historian.registerTag("FT-101", "kmol/h", "");
    const int purity = historian.registerTag("AT-102", "mol/mol", "");
    historian.appendSamples(0.0, {feed, purity}, {12.5, 0.998});
    historian.appendSamples(0.5, {feed}, {12.75});
    historian.appendSamples(1.0, {purity, feed}, {0.1 + 0.2, -3e-7});
    historian.appendSamples(9.0, {feed}, {1.0});  // outside the exported range
    historian.flush();
    const QString path = dir.filePath("trend.csv");
    QVERIFY2(historian.exportCsv(path, {"AT-102", "FT-101"}, 0.0, 2.0, &error), qPrintable(error));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QCOMPARE(QString::fromUtf8(file.readAll()), QStringLiteral("time_s,AT-102,FT-101\n"
                                                               "0,0.998,12.5\n"
                                                               "0.5,,12.75\n"
                                                               "1,0.30000000000000004,-3e-07\n"));
    QVERIFY(!historian.exportCsv(path, {"XX-999"}, 0, 1, &error));
    QVERIFY(error.contains("XX-999"));
    QVERIFY(!historian.exportCsv(dir.filePath("missing/folder/x.csv"), {"FT-101"}, 0, 1, &error));
    QVERIFY(error.contains("x.csv"));
}

void TestHistorian::reopeningContinuesTheArchive()
{
    QTemporaryDir dir;
    const HistorianConfig config = archiveConfig(dir, "sub/folder/archive.sqlite");  // folders are created
    QString error;
    int feedId = -1;
    {
        Historian first;
        QVERIFY2(first.open(config, &error), qPrintable(error));
        QVERIFY(std::isnan(first.lastTime()));
        feedId = first.registerTag("FT-101", "kmol/h", "feed");
        for (int i = 0; i < 100; ++i)
            first.appendSamples(i, {feedId}, {double(i)});
        first.recordDecision({50, "operator", "note", "", "", "", "first run"});
        // No flush: the destructor flushes.
    }
    Historian second;
    QVERIFY2(second.open(config, &error), qPrintable(error));
    QCOMPARE(second.lastTime(), 99.0);
    QCOMPARE(second.tagNames(), QStringList{"FT-101"});
    QCOMPARE(second.tagId("FT-101"), feedId);
    QCOMPARE(second.registerTag("FT-101", "t/h", "feed, new unit"), feedId);  // idempotent
    const int other = second.registerTag("FT-102", "t/h", "");
    QVERIFY(other != feedId);
    for (int i = 100; i < 150; ++i)
        second.appendSamples(i, {feedId, other}, {double(i), 1.0});
    second.flush();
    QCOMPARE(second.samplesWritten(), qint64(100));
    QCOMPARE(second.lastTime(), 149.0);
    const QVector<QPointF> feed = second.samples("FT-101", 0, 1000);
    QCOMPARE(feed.size(), 150);
    QCOMPARE(feed.first(), QPointF(0, 0));
    QCOMPARE(feed.last(), QPointF(149, 149));
    QCOMPARE(second.decisions(0, 100).value(0).comment, QStringLiteral("first run"));
    second.close();
    QVERIFY(!second.isOpen());
    QCOMPARE(sqlCount(config, "SELECT COUNT(*) FROM runs"), qint64(2));
    QCOMPARE(sqlColumn(config, "SELECT unit FROM tags WHERE tag = 'FT-101'").value(0).toString(),
             QStringLiteral("t/h"));
}

void TestHistorian::fullQueueIsReportedAndDropsNewSamples()
{
    QTemporaryDir dir;
    HistorianConfig config = archiveConfig(dir);
    config.maxQueuedSamples = 10;
    config.batchRows = 1000;
    config.batchIntervalMs = 600000;  // the writer waits: the queue can only fill up
    Historian historian;
    QSignalSpy failures(&historian, &Historian::writeFailed);
    QString error;
    QVERIFY2(historian.open(config, &error), qPrintable(error));
    const int id = historian.registerTag("FT-101", "", "");
    for (int i = 0; i < 25; ++i)
        historian.appendSamples(i, {id}, {double(i)});
    QCOMPARE(historian.samplesDropped(), qint64(15));
    QCOMPARE(failures.count(), 1);  // said once, not once per dropped step
    QVERIFY(failures.first().first().toString().contains("cannot keep up"));
    historian.flush();  // a flush does not wait for the interval
    QCOMPARE(historian.samplesWritten(), qint64(10));
    QCOMPARE(historian.samples("FT-101", 0, 100).last(), QPointF(9, 9));
    historian.appendSamples(100, {id, id}, {1.0});  // mismatched sizes are refused and said
    QCOMPARE(failures.count(), 2);
}

void TestHistorian::openFailuresNameTheCause()
{
    if (!onSqlite())
        QSKIP("SQLite only");
    QTemporaryDir dir;
    Historian historian;
    QString error;
    HistorianConfig config = archiveConfig(dir);
    config.driver = "QNOSUCHDRIVER";
    QVERIFY(!historian.open(config, &error));
    QVERIFY2(error.contains("QNOSUCHDRIVER"), qPrintable(error));
    QFile blocker(dir.filePath("plain-file"));
    QVERIFY(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    config = archiveConfig(dir, "plain-file/archive.sqlite");
    QVERIFY(!historian.open(config, &error));
    QVERIFY2(error.contains("plain-file"), qPrintable(error));
    QVERIFY(!historian.isOpen());
    QCOMPARE(historian.registerTag("X", "", ""), -1);
    historian.appendSamples(0, {1}, {1.0});  // closed: ignored, no crash
    historian.flush();
    // A newer schema is refused rather than misread.
    config = archiveConfig(dir);
    QVERIFY(historian.open(config, &error));
    historian.close();
    sqlColumn(config, "UPDATE meta SET value = '99' WHERE key = 'schema_version'");
    QVERIFY(!historian.open(config, &error));
    QVERIFY2(error.contains("schema version 99"), qPrintable(error));
}

void TestHistorian::settingsRoundTrip()
{
    if (!onSqlite())
        QSKIP("SQLite only");
    QTemporaryDir dir;
    QSettings settings(dir.filePath("verstak.ini"), QSettings::IniFormat);
    HistorianConfig defaults;
    defaults.database = "/tmp/default.sqlite";
    QCOMPARE(HistorianConfig::fromSettings(settings, defaults).driver, QStringLiteral("QSQLITE"));
    HistorianConfig server;
    server.driver = "QPSQL";
    server.database = "plant";
    server.host = "historian.local";
    server.port = 5433;
    server.user = "verstak";
    server.password = "secret";
    server.saveToSettings(settings);
    const HistorianConfig read = HistorianConfig::fromSettings(settings, defaults);
    QCOMPARE(read.driver, server.driver);
    QCOMPARE(read.database, server.database);
    QCOMPARE(read.host, server.host);
    QCOMPARE(read.port, server.port);
    QCOMPARE(read.user, server.user);
    QVERIFY(read.password.isEmpty());  // never stored
    QVERIFY(defaultHistorianPath("column").endsWith("/historian/column.sqlite"));
}

void TestHistorian::killedWriterLeavesAConsistentArchive()
{
    QTemporaryDir dir;
    const HistorianConfig archive = archiveConfig(dir, QStringLiteral("killed.sqlite"));
    const bool sqlite = onSqlite();
    const QString argument =
        sqlite ? archive.database : QStringLiteral("pgsql:") + qEnvironmentVariable("VERSTAK_TEST_PGSQL");
    const int tags = 4;
    qint64 committedSoFar = 0;  // rows the writers reported committed, over all runs
    qint64 stepsBefore = 0;
    for (int run = 0; run < 2; ++run) {
        QProcess writer;
        writer.setProgram(QStringLiteral(HISTORIAN_WRITER));
        writer.setArguments({argument, QString::number(tags)});
        writer.start();
        QVERIFY2(writer.waitForStarted(), qPrintable(writer.errorString()));
        qint64 reported = 0;
        QByteArray pending;
        QElapsedTimer clock;
        clock.start();
        // Wait until this run has committed a good number of 400-row batches.
        while (reported < 6000 && clock.elapsed() < 30000) {
            if (!writer.waitForReadyRead(1000) && writer.state() != QProcess::Running)
                break;
            pending += writer.readAllStandardOutput();
            qsizetype newline;
            while ((newline = pending.indexOf('\n')) >= 0) {
                const QByteArray line = pending.left(newline);
                pending.remove(0, newline + 1);
                if (line.startsWith("committed "))
                    reported = line.mid(10).toLongLong();
            }
        }
        QVERIFY2(writer.state() == QProcess::Running, writer.readAllStandardError().constData());
        QVERIFY2(reported >= 6000, "the writer did not commit in time");
        writer.kill();  // SIGKILL while it keeps appending
        QVERIFY(writer.waitForFinished(10000));
        QCOMPARE(writer.exitStatus(), QProcess::CrashExit);
        committedSoFar += reported;
        if (sqlite) {
            QVERIFY(QFile::exists(archive.database + "-wal"));  // the killed writer's log was left behind
            QCOMPARE(sqlColumn(archive, "PRAGMA integrity_check"), QVariantList{QStringLiteral("ok")});
        }
        const qint64 rows = sqlCount(archive, "SELECT COUNT(*) FROM samples");
        QVERIFY2(rows >= committedSoFar, qPrintable(QStringLiteral("%1 rows, %2 reported").arg(rows).arg(committedSoFar)));
        QCOMPARE(rows % tags, 0);  // whole steps only
        const qint64 steps = rows / tags;
        QVERIFY(steps > stepsBefore);
        for (int k = 0; k < tags; ++k) {
            const QString per = QStringLiteral("FROM samples s JOIN tags g ON g.id = s.tag_id WHERE g.tag = 'W%1'").arg(k);
            QCOMPARE(sqlCount(archive, "SELECT COUNT(*) " + per), steps);
            QCOMPARE(sqlCount(archive, "SELECT CAST(MIN(s.t) AS INTEGER) " + per), qint64(0));
            QCOMPARE(sqlCount(archive, "SELECT CAST(MAX(s.t) AS INTEGER) " + per), steps - 1);  // contiguous
            QCOMPARE(sqlCount(archive, QStringLiteral("SELECT COUNT(*) %1 AND s.value <> 1000 * s.t + %2").arg(per).arg(k)),
                     qint64(0));
        }
        stepsBefore = steps;
    }
    // The historian itself continues the recovered archive.
    Historian historian;
    QString error;
    QVERIFY2(historian.open(archive, &error), qPrintable(error));
    QCOMPARE(historian.lastTime(), double(stepsBefore - 1));
    QCOMPARE(historian.tagNames().size(), tags);
}

QTEST_GUILESS_MAIN(TestHistorian)
#include "test_historian.moc"
