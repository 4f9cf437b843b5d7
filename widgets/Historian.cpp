// SPDX-License-Identifier: GPL-3.0-or-later
#include "Historian.h"

#include "FigureExport.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QHash>
#include <QSaveFile>
#include <QSettings>
#include <QSqlDatabase>
#include <QSqlDriver>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QThread>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <future>
#include <limits>
#include <mutex>
#include <variant>

namespace verstak {

namespace {

constexpr int kSchemaVersion = 1;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using Clock = std::chrono::steady_clock;

std::atomic<int> connectionCounter{0};

QString uniqueConnectionName(const char* role)
{
    return QStringLiteral("verstak-historian-%1-%2").arg(QLatin1String(role)).arg(++connectionCounter);
}

bool isSqlite(const HistorianConfig& config)
{
    return config.driver == QLatin1String("QSQLITE");
}

QString describe(const QSqlError& error)
{
    const QString text = error.text().trimmed();
    return text.isEmpty() ? QStringLiteral("unknown database error") : text;
}

// A NaN end time is an active violation: stored as SQL NULL.
QVariant nullableDouble(double value)
{
    return std::isnan(value) ? QVariant(QMetaType::fromType<double>()) : QVariant(value);
}

// SQLite stores a bound NaN (a bad value) as NULL; both read back as NaN.
double doubleOrNaN(const QVariant& value)
{
    return value.isNull() ? kNaN : value.toDouble();
}

void closeConnection(const QString& name)
{
    {
        QSqlDatabase db = QSqlDatabase::database(name, false);
        if (db.isValid())
            db.close();
    }
    QSqlDatabase::removeDatabase(name);
}

bool exec(QSqlQuery& query, const QString& sql, QString* error)
{
    if (query.exec(sql))
        return true;
    *error = QStringLiteral("%1: %2").arg(sql.simplified(), describe(query.lastError()));
    return false;
}

bool createSchema(QSqlDatabase& db, const HistorianConfig& config, QString* error)
{
    const bool sqlite = isSqlite(config);
    const QString real = sqlite ? QStringLiteral("REAL") : QStringLiteral("DOUBLE PRECISION");
    const QString idColumn = sqlite ? QStringLiteral("id INTEGER PRIMARY KEY AUTOINCREMENT")
                                    : QStringLiteral("id SERIAL PRIMARY KEY");
    // SQLite: the samples themselves are the clustered (tag_id, t) key, no separate rowid tree.
    const QString withoutRowid = sqlite ? QStringLiteral(" WITHOUT ROWID") : QString();
    const QStringList statements = {
        QStringLiteral("CREATE TABLE IF NOT EXISTS meta (key VARCHAR(64) PRIMARY KEY, value TEXT)"),
        QStringLiteral("CREATE TABLE IF NOT EXISTS runs (started_utc VARCHAR(32), start_time_s %1)").arg(real),
        QStringLiteral("CREATE TABLE IF NOT EXISTS tags (%1, tag VARCHAR(128) NOT NULL UNIQUE, unit TEXT, description TEXT)")
            .arg(idColumn),
        QStringLiteral("CREATE TABLE IF NOT EXISTS samples (tag_id INTEGER NOT NULL, t %1 NOT NULL, value %1, "
                       "PRIMARY KEY (tag_id, t))%2")
            .arg(real, withoutRowid),
        QStringLiteral("CREATE TABLE IF NOT EXISTS violations (tag VARCHAR(128) NOT NULL, side VARCHAR(8) NOT NULL, "
                       "start_s %1 NOT NULL, end_s %1, peak %1, limit_value %1, UNIQUE (tag, start_s))")
            .arg(real),
        QStringLiteral("CREATE INDEX IF NOT EXISTS violations_start ON violations (start_s)"),
        QStringLiteral("CREATE TABLE IF NOT EXISTS decisions (time_s %1 NOT NULL, user_name TEXT, action VARCHAR(32), "
                       "tag VARCHAR(128), old_value TEXT, new_value TEXT, comment TEXT)")
            .arg(real),
        QStringLiteral("CREATE INDEX IF NOT EXISTS decisions_time ON decisions (time_s)"),
    };
    if (!db.transaction()) {
        *error = describe(db.lastError());
        return false;
    }
    QSqlQuery query(db);
    for (const QString& sql : statements) {
        if (!exec(query, sql, error)) {
            db.rollback();
            return false;
        }
    }
    // A newer archive than this code understands is refused rather than misread.
    if (!exec(query, QStringLiteral("SELECT value FROM meta WHERE key = 'schema_version'"), error)) {
        db.rollback();
        return false;
    }
    if (query.next()) {
        const int version = query.value(0).toInt();
        if (version != kSchemaVersion) {
            *error = QStringLiteral("the archive %1 has schema version %2; this program reads version %3")
                         .arg(config.database)
                         .arg(version)
                         .arg(kSchemaVersion);
            db.rollback();
            return false;
        }
    } else {
        query.prepare(QStringLiteral("INSERT INTO meta (key, value) VALUES (?, ?)"));
        const QList<std::pair<QString, QString>> rows = {
            {QStringLiteral("schema_version"), QString::number(kSchemaVersion)},
            {QStringLiteral("created_utc"), QDateTime::currentDateTimeUtc().toString(Qt::ISODate)}};
        for (const auto& [key, value] : rows) {
            query.addBindValue(key);
            query.addBindValue(value);
            if (!query.exec()) {
                *error = describe(query.lastError());
                db.rollback();
                return false;
            }
        }
    }
    if (!db.commit()) {
        *error = describe(db.lastError());
        return false;
    }
    return true;
}

QString shortest(double value)
{
    return QString::number(value, 'g', QLocale::FloatingPointShortest);
}

}  // namespace

// QSqlDatabase connections belong to the thread that made them: each thread opens its own.
bool openHistorianConnection(const HistorianConfig& config, const QString& name, QString* error)
{
    QSqlDatabase db = QSqlDatabase::addDatabase(config.driver, name);
    if (!db.isValid()) {
        *error = QStringLiteral("the Qt SQL driver %1 is not available (installed: %2)")
                     .arg(config.driver, QSqlDatabase::drivers().join(QStringLiteral(", ")));
        return false;
    }
    db.setDatabaseName(config.database);
    if (isSqlite(config)) {
        // Wait for the other connection's write transaction instead of failing at once.
        db.setConnectOptions(QStringLiteral("QSQLITE_BUSY_TIMEOUT=10000"));
    } else {
        db.setHostName(config.host);
        if (config.port > 0)
            db.setPort(config.port);
        db.setUserName(config.user);
        db.setPassword(config.password);
    }
    if (!db.open()) {
        *error = QStringLiteral("cannot open the archive %1: %2").arg(config.database, describe(db.lastError()));
        return false;
    }
    if (!isSqlite(config)) {
        // "relation already exists, skipping" on every reopen is not worth printing.
        QSqlQuery(db).exec(QStringLiteral("SET client_min_messages = warning"));
    }
    if (isSqlite(config)) {
        QSqlQuery pragma(db);
        // WAL: readers never block the writer and a killed writer's open transaction is
        // simply not in the log. synchronous=NORMAL keeps every commit across a process
        // crash (only a power loss may lose the last commits, never consistency).
        for (const char* sql : {"PRAGMA journal_mode=WAL", "PRAGMA synchronous=NORMAL"}) {
            if (!pragma.exec(QLatin1String(sql))) {
                *error = QStringLiteral("%1 on %2: %3").arg(QLatin1String(sql), config.database, describe(pragma.lastError()));
                return false;
            }
        }
    }
    return true;
}

// ---- settings -----------------------------------------------------------------------------

HistorianConfig HistorianConfig::fromSettings(QSettings& settings, const HistorianConfig& defaults)
{
    HistorianConfig config = defaults;
    settings.beginGroup(QStringLiteral("historian"));
    config.driver = settings.value(QStringLiteral("driver"), defaults.driver).toString();
    config.database = settings.value(QStringLiteral("database"), defaults.database).toString();
    config.host = settings.value(QStringLiteral("host"), defaults.host).toString();
    config.port = settings.value(QStringLiteral("port"), defaults.port).toInt();
    config.user = settings.value(QStringLiteral("user"), defaults.user).toString();
    settings.endGroup();
    return config;
}

void HistorianConfig::saveToSettings(QSettings& settings) const
{
    settings.beginGroup(QStringLiteral("historian"));
    settings.setValue(QStringLiteral("driver"), driver);
    settings.setValue(QStringLiteral("database"), database);
    settings.setValue(QStringLiteral("host"), host);
    settings.setValue(QStringLiteral("port"), port);
    settings.setValue(QStringLiteral("user"), user);
    settings.endGroup();
}

QString defaultHistorianPath(const QString& name)
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/historian/") + name
           + QStringLiteral(".sqlite");
}

// ---- implementation -----------------------------------------------------------------------

struct SampleStep
{
    double time_s;
    QVector<int> tagIds;
    QVector<double> values;
};

using QueuedItem = std::variant<SampleStep, HistorianViolation, HistorianDecision>;

// The writer's statements, prepared once on its connection and reused for every batch
// (preparing a multi-row INSERT costs about as much as executing it).
struct WriterStatements
{
    explicit WriterStatements(const QSqlDatabase& db) : multiRow(db), singleRow(db), violation(db), decision(db) {}
    QSqlQuery multiRow, singleRow, violation, decision;
    int rowsPerStatement = 0;  // 0 = not prepared yet

    bool prepare(int perStatement, QString* error)
    {
        auto sampleInsert = [](int rowCount) {
            QString sql = QStringLiteral("INSERT INTO samples (tag_id, t, value) VALUES ");
            for (int i = 0; i < rowCount; ++i)
                sql += i == 0 ? QStringLiteral("(?, ?, ?)") : QStringLiteral(", (?, ?, ?)");
            return sql + QStringLiteral(" ON CONFLICT (tag_id, t) DO UPDATE SET value = excluded.value");
        };
        const std::pair<QSqlQuery*, QString> statements[] = {
            {&multiRow, sampleInsert(perStatement)},
            {&singleRow, sampleInsert(1)},
            {&violation, QStringLiteral("INSERT INTO violations (tag, side, start_s, end_s, peak, limit_value) "
                                        "VALUES (?, ?, ?, ?, ?, ?) ON CONFLICT (tag, start_s) DO UPDATE SET "
                                        "side = excluded.side, end_s = excluded.end_s, peak = excluded.peak, "
                                        "limit_value = excluded.limit_value")},
            {&decision, QStringLiteral("INSERT INTO decisions (time_s, user_name, action, tag, old_value, new_value, "
                                       "comment) VALUES (?, ?, ?, ?, ?, ?, ?)")},
        };
        for (const auto& [query, sql] : statements) {
            if (!query->prepare(sql)) {
                *error = QStringLiteral("historian: preparing %1 failed: %2").arg(sql.left(40), describe(query->lastError()));
                return false;
            }
        }
        rowsPerStatement = perStatement;
        return true;
    }
};


struct Historian::Impl
{
    Historian* owner = nullptr;
    HistorianConfig config;
    QString readConnection;   // owned by the thread that called open()
    QString writeConnection;  // owned by the writer thread
    QThread* writer = nullptr;
    QHash<QString, int> tagIds;  // reader-thread cache

    // Shared between producers, the writer and flush(); all under `mutex`.
    mutable std::mutex mutex;
    std::condition_variable wakeWriter;
    std::condition_variable committed;
    std::deque<QueuedItem> queue;
    qint64 queuedSamples = 0;
    qint64 enqueuedItems = 0;  // items ever queued
    qint64 takenItems = 0;     // items the writer has taken
    qint64 doneItems = 0;      // items committed (or failed) by the writer
    qint64 flushTarget = 0;    // write without waiting until takenItems reaches this
    Clock::time_point oldestQueued;
    bool stopping = false;
    bool writerRunning = false;
    bool overflowReported = false;
    double lastTime = kNaN;
    qint64 written = 0;
    qint64 dropped = 0;

    // Caller holds `mutex`. Wakes the writer when the queue starts (so it times the batch
    // interval) and when a full batch is waiting.
    void enqueue(QueuedItem item, qsizetype sampleRows)
    {
        const bool wasEmpty = queue.empty();
        if (wasEmpty)
            oldestQueued = Clock::now();
        queue.push_back(std::move(item));
        queuedSamples += sampleRows;
        ++enqueuedItems;
        if (wasEmpty || (sampleRows > 0 && queuedSamples >= config.batchRows && queuedSamples - sampleRows < config.batchRows))
            wakeWriter.notify_one();
    }
    bool prepareArchive(QString* error, double* last);
    void runWriter(std::promise<QString>* opened);
    QString writeBatch(QSqlDatabase& db, WriterStatements& statements, std::vector<QueuedItem>& batch,
                       qint64* rowsWritten, double* maxTime);
    QSqlDatabase readDb() const { return QSqlDatabase::database(readConnection, false); }
};

void Historian::Impl::runWriter(std::promise<QString>* opened)
{
    {
        QString error;
        if (!openHistorianConnection(config, writeConnection, &error)) {
            {
                std::lock_guard lock(mutex);
                writerRunning = false;
            }
            closeConnection(writeConnection);
            opened->set_value(error);
            return;
        }
        opened->set_value(QString());
        QSqlDatabase db = QSqlDatabase::database(writeConnection, false);
        WriterStatements statements(db);
        bool failing = false;  // the last batch failed
        int attempts = 0;       // failed tries of the current batch on a live server connection

        std::unique_lock lock(mutex);
        for (;;) {
            if (queue.empty()) {
                if (stopping)
                    break;
                wakeWriter.wait(lock);
                continue;
            }
            const auto due = oldestQueued + std::chrono::milliseconds(config.batchIntervalMs);
            if (!stopping && queuedSamples < config.batchRows && flushTarget <= takenItems && Clock::now() < due) {
                wakeWriter.wait_until(lock, due);
                continue;
            }
            // One batch: whole items until batchRows sample rows (an item is never split).
            std::vector<QueuedItem> batch;
            qint64 rows = 0;
            while (!queue.empty() && (batch.empty() || rows < config.batchRows)) {
                if (const auto* step = std::get_if<SampleStep>(&queue.front()))
                    rows += step->values.size();
                batch.push_back(std::move(queue.front()));
                queue.pop_front();
            }
            queuedSamples -= rows;
            takenItems += qint64(batch.size());
            if (queuedSamples < config.maxQueuedSamples / 2)
                overflowReported = false;
            lock.unlock();

            qint64 rowsWritten = 0;
            double maxTime = kNaN;
            const QString failure = writeBatch(db, statements, batch, &rowsWritten, &maxTime);

            bool keepBatch = false;
            if (failure.isEmpty()) {
                attempts = 0;
            } else {
                statements = WriterStatements(db);  // prepared again next time
                if (!isSqlite(config)) {
                    // A server that went away: reconnect. While it cannot be reached the batch is
                    // kept and tried again every second (new samples queue up to
                    // maxQueuedSamples); a batch that fails on a live connection is tried twice more.
                    db.close();
                    keepBatch = !db.open() || ++attempts <= 2;
                }
            }

            lock.lock();
            // Said once per run of failing batches, not every time while a server is down.
            const bool report = !failure.isEmpty() && !failing;
            failing = !failure.isEmpty();
            if (report) {
                lock.unlock();
                emit owner->writeFailed(failure);
                lock.lock();
            }
            // A flush or close waiting for this batch gets "failed" now instead of a retry.
            if (keepBatch && !stopping && flushTarget <= doneItems) {
                for (auto it = batch.rbegin(); it != batch.rend(); ++it)
                    queue.push_front(std::move(*it));
                queuedSamples += rows;
                takenItems -= qint64(batch.size());
                wakeWriter.wait_for(lock, std::chrono::seconds(1), [this] { return stopping || flushTarget > doneItems; });
                continue;
            }
            attempts = 0;
            doneItems += qint64(batch.size());
            if (failure.isEmpty()) {
                written += rowsWritten;
                if (!std::isnan(maxTime) && !(maxTime <= lastTime))
                    lastTime = maxTime;
            } else {
                dropped += rows;
            }
            committed.notify_all();
        }
        writerRunning = false;
        committed.notify_all();
    }
    closeConnection(writeConnection);
}

QString Historian::Impl::writeBatch(QSqlDatabase& db, WriterStatements& statements, std::vector<QueuedItem>& batch,
                                    qint64* rowsWritten, double* maxTime)
{
    // Sample rows of the batch sorted by (tag, time): inserts walk the clustered key in
    // order, and a repeated (tag, t) keeps its last value (one statement may not upsert the
    // same key twice on PostgreSQL).
    struct Row
    {
        int tag;
        double t;
        double value;
        qint64 order;
    };
    std::vector<Row> rows;
    qint64 order = 0;
    for (const QueuedItem& item : batch)
        if (const auto* step = std::get_if<SampleStep>(&item))
            for (qsizetype i = 0; i < step->values.size(); ++i)
                rows.push_back({step->tagIds[i], step->time_s, step->values[i], order++});
    std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
        return a.tag != b.tag ? a.tag < b.tag : a.t != b.t ? a.t < b.t : a.order < b.order;
    });
    {
        std::vector<Row> unique;
        unique.reserve(rows.size());
        for (const Row& row : rows) {
            if (!unique.empty() && unique.back().tag == row.tag && unique.back().t == row.t)
                unique.back() = row;
            else
                unique.push_back(row);
        }
        rows.swap(unique);
    }

    if (!db.isOpen())
        return QStringLiteral("historian: not connected to the archive database %1").arg(config.database);
    QString error;
    if (statements.rowsPerStatement == 0 && !statements.prepare(std::max(1, config.rowsPerStatement), &error))
        return error;
    if (!db.transaction())
        return QStringLiteral("historian: cannot begin a transaction: %1").arg(describe(db.lastError()));
    auto fail = [&db](const QSqlQuery& query, const char* what) {
        const QString message = QStringLiteral("historian: %1 failed: %2").arg(QLatin1String(what), describe(query.lastError()));
        db.rollback();
        return message;
    };

    // Full multi-row statements, then the remainder one row per statement.
    const size_t perStatement = size_t(statements.rowsPerStatement);
    size_t next = 0;
    auto bindRows = [&rows, &next](QSqlQuery& query, size_t count) {
        for (size_t i = 0; i < count; ++i) {
            const Row& row = rows[next + i];
            query.bindValue(int(3 * i), row.tag);
            query.bindValue(int(3 * i + 1), row.t);
            query.bindValue(int(3 * i + 2), row.value);
        }
        next += count;
        return query.exec();
    };
    while (rows.size() - next >= perStatement)
        if (!bindRows(statements.multiRow, perStatement))
            return fail(statements.multiRow, "inserting samples");
    while (next < rows.size())
        if (!bindRows(statements.singleRow, 1))
            return fail(statements.singleRow, "inserting samples");

    for (const QueuedItem& item : batch) {
        if (const auto* v = std::get_if<HistorianViolation>(&item)) {
            QSqlQuery& query = statements.violation;
            query.bindValue(0, v->tag);
            query.bindValue(1, v->side);
            query.bindValue(2, v->start_s);
            query.bindValue(3, nullableDouble(v->end_s));
            query.bindValue(4, nullableDouble(v->peak));
            query.bindValue(5, nullableDouble(v->limit));
            if (!query.exec())
                return fail(query, "recording a violation");
        } else if (const auto* dec = std::get_if<HistorianDecision>(&item)) {
            QSqlQuery& query = statements.decision;
            query.bindValue(0, dec->time_s);
            query.bindValue(1, dec->user);
            query.bindValue(2, dec->action);
            query.bindValue(3, dec->tag);
            query.bindValue(4, dec->oldValue);
            query.bindValue(5, dec->newValue);
            query.bindValue(6, dec->comment);
            if (!query.exec())
                return fail(query, "recording a decision");
        }
    }
    if (!db.commit()) {
        const QString message = QStringLiteral("historian: commit failed: %1").arg(describe(db.lastError()));
        db.rollback();
        return message;
    }
    *rowsWritten = qint64(rows.size());
    for (const Row& row : rows)
        if (!(row.t <= *maxTime))
            *maxTime = row.t;
    return QString();
}

// On the freshly opened read connection: schema, then what continuing the archive needs
// (the latest sample time, the known tags) and a row for this run.
bool Historian::Impl::prepareArchive(QString* error, double* last)
{
    QSqlDatabase db = readDb();
    if (!createSchema(db, config, error))
        return false;
    QSqlQuery query(db);
    if (!exec(query, QStringLiteral("SELECT MAX(t) FROM samples"), error))
        return false;
    *last = query.next() ? doubleOrNaN(query.value(0)) : kNaN;
    tagIds.clear();
    if (!exec(query, QStringLiteral("SELECT id, tag FROM tags"), error))
        return false;
    while (query.next())
        tagIds.insert(query.value(1).toString(), query.value(0).toInt());
    query.prepare(QStringLiteral("INSERT INTO runs (started_utc, start_time_s) VALUES (?, ?)"));
    query.addBindValue(QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
    query.addBindValue(nullableDouble(*last));
    if (!query.exec()) {
        *error = describe(query.lastError());
        return false;
    }
    return true;
}

// ---- public API ---------------------------------------------------------------------------

Historian::Historian(QObject* parent) : QObject(parent), d_(std::make_unique<Impl>())
{
    d_->owner = this;
}

Historian::~Historian()
{
    close();
}

bool Historian::isOpen() const
{
    return d_->writer != nullptr;
}

HistorianConfig Historian::config() const
{
    return d_->config;
}

bool Historian::open(const HistorianConfig& config, QString* error)
{
    QString message;
    if (!error)
        error = &message;
    close();
    if (config.database.isEmpty()) {
        *error = QStringLiteral("no archive database given");
        return false;
    }
    if (config.batchRows < 1 || config.batchIntervalMs < 0 || config.maxQueuedSamples < 1) {
        *error = QStringLiteral("historian: batchRows and maxQueuedSamples must be positive, batchIntervalMs not negative");
        return false;
    }
    d_->config = config;
    if (isSqlite(config)) {
        const QFileInfo file(config.database);
        if (!QDir().mkpath(file.absolutePath())) {
            *error = QStringLiteral("cannot create the folder %1 for the archive").arg(file.absolutePath());
            return false;
        }
    }
    d_->readConnection = uniqueConnectionName("read");
    d_->writeConnection = uniqueConnectionName("write");
    double last = kNaN;
    if (!openHistorianConnection(config, d_->readConnection, error) || !d_->prepareArchive(error, &last)) {
        closeConnection(d_->readConnection);
        d_->readConnection.clear();
        return false;
    }

    {
        std::lock_guard lock(d_->mutex);
        d_->queue.clear();
        d_->queuedSamples = d_->enqueuedItems = d_->takenItems = d_->doneItems = d_->flushTarget = 0;
        d_->stopping = false;
        d_->overflowReported = false;
        d_->writerRunning = true;
        d_->lastTime = last;
        d_->written = d_->dropped = 0;
    }
    std::promise<QString> opened;
    std::future<QString> openedResult = opened.get_future();
    d_->writer = QThread::create([this, &opened] { d_->runWriter(&opened); });
    d_->writer->setObjectName(QStringLiteral("historian writer"));
    d_->writer->start();
    const QString writerError = openedResult.get();
    if (!writerError.isEmpty()) {
        d_->writer->wait();
        delete d_->writer;
        d_->writer = nullptr;
        *error = writerError;
        closeConnection(d_->readConnection);
        d_->readConnection.clear();
        return false;
    }
    return true;
}

void Historian::close()
{
    if (!d_->writer)
        return;
    {
        std::lock_guard lock(d_->mutex);
        d_->stopping = true;
    }
    d_->wakeWriter.notify_all();
    d_->writer->wait();
    delete d_->writer;
    d_->writer = nullptr;
    closeConnection(d_->readConnection);
    d_->readConnection.clear();
    d_->tagIds.clear();
}

int Historian::registerTag(const QString& tag, const QString& unit, const QString& description)
{
    if (!isOpen() || tag.isEmpty())
        return -1;
    QSqlDatabase db = d_->readDb();
    QSqlQuery query(db);
    query.prepare(QStringLiteral("INSERT INTO tags (tag, unit, description) VALUES (?, ?, ?) "
                                 "ON CONFLICT (tag) DO UPDATE SET unit = excluded.unit, description = excluded.description"));
    query.addBindValue(tag);
    query.addBindValue(unit);
    query.addBindValue(description);
    if (!query.exec()) {
        emit writeFailed(QStringLiteral("historian: registering tag %1 failed: %2").arg(tag, describe(query.lastError())));
        return -1;
    }
    query.prepare(QStringLiteral("SELECT id FROM tags WHERE tag = ?"));
    query.addBindValue(tag);
    if (!query.exec() || !query.next())
        return -1;
    const int id = query.value(0).toInt();
    d_->tagIds.insert(tag, id);
    return id;
}

int Historian::tagId(const QString& tag) const
{
    return d_->tagIds.value(tag, -1);
}

QStringList Historian::tagNames() const
{
    QList<std::pair<int, QString>> byId;
    for (auto it = d_->tagIds.cbegin(); it != d_->tagIds.cend(); ++it)
        byId.append({it.value(), it.key()});
    std::sort(byId.begin(), byId.end());
    QStringList names;
    for (const auto& entry : byId)
        names.append(entry.second);
    return names;
}

void Historian::appendSamples(double time_s, const QVector<int>& tagIds, const QVector<double>& values)
{
    if (tagIds.size() != values.size()) {
        emit writeFailed(QStringLiteral("historian: %1 tag ids for %2 values at t = %3 s; the step is not archived")
                             .arg(tagIds.size())
                             .arg(values.size())
                             .arg(time_s));
        return;
    }
    if (values.isEmpty() || !std::isfinite(time_s))
        return;
    bool reportOverflow = false;
    {
        std::lock_guard lock(d_->mutex);
        if (!d_->writerRunning)
            return;
        if (d_->queuedSamples + values.size() > d_->config.maxQueuedSamples) {
            d_->dropped += values.size();
            reportOverflow = !d_->overflowReported;
            d_->overflowReported = true;
        } else {
            d_->enqueue(SampleStep{time_s, tagIds, values}, values.size());
        }
    }
    if (reportOverflow)
        emit writeFailed(QStringLiteral("historian: the database cannot keep up; more than %1 samples are waiting, "
                                        "new samples are dropped until it catches up")
                             .arg(d_->config.maxQueuedSamples));
}

// Journal entries the schema would refuse are refused here, so that they cannot fail (and
// lose) the batch of samples they would be committed with.
void Historian::recordViolation(const HistorianViolation& v)
{
    if (v.tag.isEmpty() || v.side.isEmpty() || !std::isfinite(v.start_s)) {
        emit writeFailed(QStringLiteral("historian: a violation needs a tag, a side and a finite start time; not recorded"));
        return;
    }
    std::lock_guard lock(d_->mutex);
    if (d_->writerRunning)
        d_->enqueue(v, 0);
}

void Historian::recordDecision(const HistorianDecision& decision)
{
    if (!std::isfinite(decision.time_s)) {
        emit writeFailed(QStringLiteral("historian: a decision needs a finite time; not recorded"));
        return;
    }
    std::lock_guard lock(d_->mutex);
    if (d_->writerRunning)
        d_->enqueue(decision, 0);
}

void Historian::flush()
{
    std::unique_lock lock(d_->mutex);
    const qint64 target = d_->enqueuedItems;
    d_->flushTarget = std::max(d_->flushTarget, target);
    d_->wakeWriter.notify_one();
    d_->committed.wait(lock, [&] { return d_->doneItems >= target || !d_->writerRunning; });
}

qint64 Historian::samplesWritten() const
{
    std::lock_guard lock(d_->mutex);
    return d_->written;
}

qint64 Historian::samplesDropped() const
{
    std::lock_guard lock(d_->mutex);
    return d_->dropped;
}

double Historian::lastTime() const
{
    std::lock_guard lock(d_->mutex);
    return d_->lastTime;
}

// ---- queries ------------------------------------------------------------------------------

QVector<QPointF> Historian::samples(const QString& tag, double t0_s, double t1_s, int maxPoints) const
{
    QVector<QPointF> points;
    const int id = tagId(tag);
    if (id < 0 || !isOpen() || !(t0_s <= t1_s))
        return points;
    QSqlDatabase db = d_->readDb();
    QSqlQuery query(db);
    query.setForwardOnly(true);
    double first = t0_s;
    double last = t1_s;
    qint64 count = 0;
    if (maxPoints > 0) {
        query.prepare(QStringLiteral("SELECT COUNT(*), MIN(t), MAX(t) FROM samples WHERE tag_id = ? AND t >= ? AND t <= ?"));
        query.addBindValue(id);
        query.addBindValue(t0_s);
        query.addBindValue(t1_s);
        if (!query.exec() || !query.next())
            return points;
        count = query.value(0).toLongLong();
        first = query.value(1).toDouble();
        last = query.value(2).toDouble();
        query.finish();
    }
    query.prepare(QStringLiteral("SELECT t, value FROM samples WHERE tag_id = ? AND t >= ? AND t <= ? ORDER BY t"));
    query.addBindValue(id);
    query.addBindValue(t0_s);
    query.addBindValue(t1_s);
    if (!query.exec())
        return points;
    if (maxPoints <= 0 || count <= maxPoints) {
        points.reserve(int(count));
        while (query.next())
            points.append(QPointF(query.value(0).toDouble(), doubleOrNaN(query.value(1))));
        return points;
    }

    // Min/max per bucket over the data's own time span.
    const int buckets = std::max(1, maxPoints / 2);
    const double width = (last - first) / buckets;
    points.reserve(2 * buckets);
    int bucket = -1;
    QPointF low, high;
    auto emitBucket = [&] {
        if (bucket < 0)
            return;
        if (low == high) {
            points.append(low);
        } else if (low.x() < high.x()) {
            points.append(low);
            points.append(high);
        } else {
            points.append(high);
            points.append(low);
        }
    };
    while (query.next()) {
        const QPointF p(query.value(0).toDouble(), doubleOrNaN(query.value(1)));
        const int b = width > 0 ? std::min(buckets - 1, int((p.x() - first) / width)) : 0;
        if (b != bucket) {
            emitBucket();
            bucket = b;
            low = high = p;
        } else if (std::isnan(low.y())) {  // a NaN (bad value) is kept only if the bucket has nothing else
            low = high = p;
        } else if (!std::isnan(p.y())) {
            if (p.y() < low.y())
                low = p;
            if (p.y() > high.y())
                high = p;
        }
    }
    emitBucket();
    return points;
}

QList<HistorianViolation> Historian::violations(double t0_s, double t1_s) const
{
    QList<HistorianViolation> result;
    if (!isOpen())
        return result;
    QSqlDatabase db = d_->readDb();
    QSqlQuery query(db);
    query.setForwardOnly(true);
    query.prepare(QStringLiteral("SELECT tag, side, start_s, end_s, peak, limit_value FROM violations "
                                 "WHERE start_s <= ? AND (end_s IS NULL OR end_s >= ?) ORDER BY start_s, tag"));
    query.addBindValue(t1_s);
    query.addBindValue(t0_s);
    if (!query.exec())
        return result;
    while (query.next()) {
        HistorianViolation v;
        v.tag = query.value(0).toString();
        v.side = query.value(1).toString();
        v.start_s = query.value(2).toDouble();
        v.end_s = doubleOrNaN(query.value(3));
        v.peak = doubleOrNaN(query.value(4));
        v.limit = doubleOrNaN(query.value(5));
        result.append(v);
    }
    return result;
}

QList<HistorianDecision> Historian::decisions(double t0_s, double t1_s) const
{
    QList<HistorianDecision> result;
    if (!isOpen())
        return result;
    QSqlDatabase db = d_->readDb();
    QSqlQuery query(db);
    query.setForwardOnly(true);
    query.prepare(QStringLiteral("SELECT time_s, user_name, action, tag, old_value, new_value, comment FROM decisions "
                                 "WHERE time_s >= ? AND time_s <= ? ORDER BY time_s"));
    query.addBindValue(t0_s);
    query.addBindValue(t1_s);
    if (!query.exec())
        return result;
    while (query.next()) {
        HistorianDecision dec;
        dec.time_s = query.value(0).toDouble();
        dec.user = query.value(1).toString();
        dec.action = query.value(2).toString();
        dec.tag = query.value(3).toString();
        dec.oldValue = query.value(4).toString();
        dec.newValue = query.value(5).toString();
        dec.comment = query.value(6).toString();
        result.append(dec);
    }
    return result;
}

bool Historian::exportCsv(const QString& path, const QStringList& tags, double t0_s, double t1_s, QString* error) const
{
    QString message;
    if (!error)
        error = &message;
    if (!isOpen()) {
        *error = QStringLiteral("the archive is not open");
        return false;
    }
    if (tags.isEmpty()) {
        *error = QStringLiteral("no tags chosen for the CSV export");
        return false;
    }
    QHash<int, int> columnOf;  // tag id -> column index
    QStringList idList;
    for (const QString& tag : tags) {
        const int id = tagId(tag);
        if (id < 0) {
            *error = QStringLiteral("the archive has no tag %1").arg(tag);
            return false;
        }
        if (!columnOf.contains(id)) {
            columnOf.insert(id, int(columnOf.size()));
            idList.append(QString::number(id));
        }
    }
    QSqlDatabase db = d_->readDb();
    QSqlQuery query(db);
    query.setForwardOnly(true);
    // Ids are integers from our own table, so listing them inline is safe.
    query.prepare(QStringLiteral("SELECT t, tag_id, value FROM samples WHERE tag_id IN (%1) AND t >= ? AND t <= ? "
                                 "ORDER BY t, tag_id")
                      .arg(idList.join(QLatin1Char(','))));
    query.addBindValue(t0_s);
    query.addBindValue(t1_s);
    if (!query.exec()) {
        *error = QStringLiteral("reading the archive for %1: %2").arg(path, describe(query.lastError()));
        return false;
    }

    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text)) {
        *error = QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
        return false;
    }
    QStringList names(columnOf.size());
    for (const QString& tag : tags)
        names[columnOf.value(tagId(tag))] = tag;
    QByteArray header("time_s");
    for (const QString& name : names) {
        header.append(',');
        appendCsvField(header, name.toStdString());
    }
    file.write(header + '\n');

    QStringList cells(columnOf.size());
    double rowTime = kNaN;
    auto writeRow = [&] {
        if (std::isnan(rowTime))
            return;
        file.write((shortest(rowTime) + QLatin1Char(',') + cells.join(QLatin1Char(',')) + QLatin1Char('\n')).toUtf8());
        cells.fill(QString());
    };
    while (query.next()) {
        const double t = query.value(0).toDouble();
        if (t != rowTime) {
            writeRow();
            rowTime = t;
        }
        cells[columnOf.value(query.value(1).toInt())] = shortest(doubleOrNaN(query.value(2)));
    }
    writeRow();
    if (!file.commit()) {
        *error = QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

}  // namespace verstak
