// SPDX-License-Identifier: GPL-3.0-or-later
// bench_historian: archive inserts per second into the Historian's SQLite schema (WAL,
// synchronous=NORMAL), against the peer "one row per transaction" (autocommit) in the same run.
//
//   bench_historian [--rows N] [--tags K] [--repeats R]
//                   [--pgsql DATABASE [--host H] [--port P] [--user U]]   (also a PostgreSQL server)
//
// Rows: the autocommit peer; one transaction with a prepared single-row exec loop and with
// QSqlQuery::execBatch (bound arrays); then the Historian itself (appendSamples of K-tag steps
// + flush, writer thread) over batch sizes and rows per INSERT statement. Rates are sample
// rows per second, best of R; "x peer" is the ratio to autocommit. The producer column is
// the time appendSamples() takes per step, i.e. what a live simulation pays.
#include "Historian.h"

#include <QCoreApplication>
#include <QDir>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>

using namespace verstak;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Setup
{
    HistorianConfig base;  // driver and server settings; database filled per case for SQLite
    QTemporaryDir dir;
    int tags = 50;
    int counter = 0;
};

// A fresh, empty archive with the Historian's schema and `tags` registered tags (ids 1..K
// in order of registration).
HistorianConfig freshArchive(Setup& setup, QVector<int>* ids)
{
    HistorianConfig config = setup.base;
    if (config.driver == QLatin1String("QSQLITE")) {
        config.database = setup.dir.filePath(QStringLiteral("case%1.sqlite").arg(++setup.counter));
    } else {
        const QString name = QStringLiteral("bench-drop");
        {
            QString error;
            if (!openHistorianConnection(config, name, &error))
                throw std::runtime_error(error.toStdString());
            QSqlQuery query(QSqlDatabase::database(name));
            for (const char* table : {"samples", "tags", "violations", "decisions", "runs", "meta"})
                query.exec(QStringLiteral("DROP TABLE IF EXISTS %1").arg(QLatin1String(table)));
        }
        QSqlDatabase::removeDatabase(name);
    }
    Historian historian;
    QString error;
    if (!historian.open(config, &error))
        throw std::runtime_error(error.toStdString());
    ids->clear();
    for (int k = 0; k < setup.tags; ++k)
        ids->append(historian.registerTag(QStringLiteral("TAG-%1").arg(k), QStringLiteral("u"), QString()));
    return config;
}

// Raw QtSql inserts on the Historian's schema; `body` gets an open connection.
double rawCase(Setup& setup, const std::function<void(QSqlDatabase&, const QVector<int>&)>& body)
{
    QVector<int> ids;
    const HistorianConfig config = freshArchive(setup, &ids);
    const QString name = QStringLiteral("bench-raw");
    double seconds = 0;
    {
        QString error;
        if (!openHistorianConnection(config, name, &error))  // WAL, synchronous=NORMAL as the Historian's
            throw std::runtime_error(error.toStdString());
        QSqlDatabase db = QSqlDatabase::database(name);
        const auto start = Clock::now();
        body(db, ids);
        seconds = secondsSince(start);
    }
    QSqlDatabase::removeDatabase(name);
    return seconds;
}

void check(bool ok, const QSqlQuery& query)
{
    if (!ok)
        throw std::runtime_error(query.lastError().text().toStdString());
}

const QString kInsert = QStringLiteral("INSERT INTO samples (tag_id, t, value) VALUES (?, ?, ?)");

// Prepared single-row INSERTs: each its own transaction (autocommit), or all in one.
double singleRowInserts(Setup& setup, int rows, bool oneTransaction)
{
    return rawCase(setup, [rows, oneTransaction](QSqlDatabase& db, const QVector<int>& ids) {
        if (oneTransaction)
            db.transaction();
        QSqlQuery query(db);
        check(query.prepare(kInsert), query);
        for (int i = 0; i < rows; ++i) {
            query.bindValue(0, ids[i % ids.size()]);
            query.bindValue(1, double(i / ids.size()));
            query.bindValue(2, 0.5 * i);
            check(query.exec(), query);
        }
        if (oneTransaction)
            db.commit();
    });
}

double oneTransactionExecBatch(Setup& setup, int rows)
{
    return rawCase(setup, [rows](QSqlDatabase& db, const QVector<int>& ids) {
        QVariantList tagColumn, timeColumn, valueColumn;
        for (int i = 0; i < rows; ++i) {
            tagColumn.append(ids[i % ids.size()]);
            timeColumn.append(double(i / ids.size()));
            valueColumn.append(0.5 * i);
        }
        db.transaction();
        QSqlQuery query(db);
        check(query.prepare(kInsert), query);
        query.addBindValue(tagColumn);
        query.addBindValue(timeColumn);
        query.addBindValue(valueColumn);
        check(query.execBatch(), query);
        db.commit();
    });
}

struct HistorianTiming
{
    double seconds;           // append all + flush
    double appendPerStepUs;   // producer side
};

HistorianTiming historianCase(Setup& setup, int rows, int batchRows, int rowsPerStatement)
{
    QVector<int> ids;
    HistorianConfig config = freshArchive(setup, &ids);
    config.batchRows = batchRows;
    config.rowsPerStatement = rowsPerStatement;
    config.maxQueuedSamples = qint64(rows) + 1;
    Historian historian;
    QString error;
    if (!historian.open(config, &error))
        throw std::runtime_error(error.toStdString());
    const int steps = rows / int(ids.size());
    QVector<double> values(ids.size());
    double appendSeconds = 0;
    const auto start = Clock::now();
    for (int s = 0; s < steps; ++s) {
        for (int k = 0; k < values.size(); ++k)
            values[k] = 0.5 * (s * values.size() + k);
        const auto before = Clock::now();
        historian.appendSamples(double(s), ids, values);
        appendSeconds += secondsSince(before);
    }
    historian.flush();
    const double seconds = secondsSince(start);
    if (historian.samplesWritten() != qint64(steps) * ids.size())
        throw std::runtime_error("the historian wrote " + std::to_string(historian.samplesWritten()) + " rows instead of "
                                 + std::to_string(qint64(steps) * ids.size()));
    return {seconds, 1e6 * appendSeconds / steps};
}

template <typename F>
auto bestOf(int repeats, F f)
{
    auto best = f();
    for (int r = 1; r < repeats; ++r) {
        auto next = f();
        if constexpr (std::is_same_v<decltype(best), double>)
            best = std::min(best, next);
        else if (next.seconds < best.seconds)
            best = next;
    }
    return best;
}

}  // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    Setup setup;
    int rows = 200000;
    int repeats = 3;
    for (int i = 1; i + 1 < argc; i += 2) {
        const char* key = argv[i];
        const char* value = argv[i + 1];
        if (std::strcmp(key, "--rows") == 0)
            rows = std::max(1000, std::atoi(value));
        else if (std::strcmp(key, "--tags") == 0)
            setup.tags = std::max(1, std::atoi(value));
        else if (std::strcmp(key, "--repeats") == 0)
            repeats = std::max(1, std::atoi(value));
        else if (std::strcmp(key, "--pgsql") == 0) {
            setup.base.driver = QStringLiteral("QPSQL");
            setup.base.database = QString::fromLocal8Bit(value);
        } else if (std::strcmp(key, "--host") == 0)
            setup.base.host = QString::fromLocal8Bit(value);
        else if (std::strcmp(key, "--port") == 0)
            setup.base.port = std::atoi(value);
        else if (std::strcmp(key, "--user") == 0)
            setup.base.user = QString::fromLocal8Bit(value);
        else {
            std::fprintf(stderr, "bench_historian: unknown option %s\n", key);
            return 2;
        }
    }
    rows -= rows % setup.tags;
    try {
        const bool sqlite = setup.base.driver == QLatin1String("QSQLITE");
        std::printf("# %s, %d tags per step, %d rows per case (autocommit: %d), best of %d\n",
                    sqlite ? "SQLite WAL synchronous=NORMAL" : "PostgreSQL", setup.tags, rows, rows / 10, repeats);
        std::printf("# case, rows/s, x peer, producer us/step\n");
        const int peerRows = rows / 10;  // autocommit is slow; a tenth of the rows is plenty
        const double peerRate = peerRows / bestOf(repeats, [&] { return singleRowInserts(setup, peerRows, false); });
        std::printf("peer: one row per transaction (autocommit), %.0f, 1.00, -\n", peerRate);
        const double loopRate = rows / bestOf(repeats, [&] { return singleRowInserts(setup, rows, true); });
        std::printf("raw: one transaction, prepared exec loop, %.0f, %.2f, -\n", loopRate, loopRate / peerRate);
        const double batchRate = rows / bestOf(repeats, [&] { return oneTransactionExecBatch(setup, rows); });
        std::printf("raw: one transaction, execBatch bound arrays, %.0f, %.2f, -\n", batchRate, batchRate / peerRate);
        auto historianRow = [&](int batchRows, int perStatement) {
            const HistorianTiming timing = bestOf(repeats, [&] { return historianCase(setup, rows, batchRows, perStatement); });
            const double rate = rows / timing.seconds;
            std::printf("historian: batch %d rows, %d rows per INSERT, %.0f, %.2f, %.2f\n", batchRows, perStatement, rate,
                        rate / peerRate, timing.appendPerStepUs);
        };
        const HistorianConfig defaults;
        for (int batchRows : {setup.tags, 500, 2000, defaults.batchRows, 20000})
            historianRow(batchRows, defaults.rowsPerStatement);
        for (int perStatement : {1, 16, 256})
            historianRow(defaults.batchRows, perStatement);
    } catch (const std::exception& error) {
        std::fprintf(stderr, "bench_historian: %s\n", error.what());
        return 1;
    }
    return 0;
}
