// SPDX-License-Identifier: GPL-3.0-or-later
// Process archive for live tabs: every tag's samples, the regulation-violation journal and
// the operator-decision journal in one SQL store (SQLite by default, PostgreSQL through the
// same code when the settings say so).
//
// Writes never block the producer for long: appendSamples()/recordViolation()/
// recordDecision() only queue; a writer thread that owns its own database connection commits
// the queue in batched transactions (every batchIntervalMs or batchRows rows). One
// appendSamples() call is never split across transactions, so a crash or SIGKILL leaves the
// archive with whole time steps only (SQLite in WAL mode rolls back the open transaction on
// the next open). Reopening an existing archive keeps its rows; lastTime() tells a restarted
// run where to continue.
//
// Threads: open(), registerTag() and the queries use a second connection owned by the thread
// that called open() (normally the GUI thread) and must be called from that thread;
// appendSamples(), recordViolation(), recordDecision(), flush(), samplesWritten(),
// samplesDropped() and lastTime() may be called from any thread.
//
// Schema (version 1):
//   meta(key PRIMARY KEY, value)                  schema_version, created_utc
//   runs(started_utc, start_time_s)               one row per open(): where each run began
//   tags(id, tag UNIQUE, unit, description)
//   samples(tag_id, t, value)  PRIMARY KEY (tag_id, t)   (SQLite: WITHOUT ROWID, clustered)
//   violations(tag, side, start_s, end_s NULL while active, peak, limit_value)  UNIQUE (tag, start_s)
//   decisions(time_s, user_name, action, tag, old_value, new_value, comment)
// A sample appended again at the same (tag, t) replaces the stored value.
#pragma once

#include <QList>
#include <QObject>
#include <QPointF>
#include <QString>
#include <QStringList>
#include <QVector>

#include <memory>

class QSettings;

namespace verstak {

struct HistorianConfig
{
    QString driver = QStringLiteral("QSQLITE");  // or "QPSQL" (same code; settings switch)
    QString database;  // SQLite file path (parent folders are created), or the server's database name
    QString host;      // server only
    int port = 0;      // server only; 0 = driver default
    QString user;      // server only
    QString password;  // server only; empty = libpq's PGPASSWORD / ~/.pgpass
    int batchRows = 5000;                // commit when this many sample rows are queued...
    int batchIntervalMs = 100;           // ...or this long after the first queued item
    qint64 maxQueuedSamples = 2'000'000; // beyond this appendSamples() drops and emits writeFailed
    int rowsPerStatement = 64;           // sample rows per multi-row INSERT (tuning; bench_historian)

    /// The archive settings under group "historian" (driver, database, host, port, user;
    /// the password is never stored). Missing keys keep `defaults`.
    static HistorianConfig fromSettings(QSettings& settings, const HistorianConfig& defaults);
    void saveToSettings(QSettings& settings) const;
};

/// Default SQLite archive file for `name` under the user's application data folder
/// (QStandardPaths::AppDataLocation/historian/<name>.sqlite).
QString defaultHistorianPath(const QString& name);

/// Opens a QtSql connection named `connectionName` in the calling thread to the archive of
/// `config`, set up like the Historian's own (SQLite: WAL, synchronous=NORMAL, a busy
/// timeout), for tools and tests that read or write the archive directly. The connection is
/// added even on failure: remove it with QSqlDatabase::removeDatabase() when done.
bool openHistorianConnection(const HistorianConfig& config, const QString& connectionName, QString* error);

struct HistorianViolation
{
    QString tag, side;  // side: "low" / "high"
    double start_s = 0, end_s = 0 /* NaN while active */, peak = 0, limit = 0;
};

struct HistorianDecision
{
    double time_s = 0;
    QString user, action /* "mode", "setpoint", "ack", "tuning", "note" */, tag, oldValue,
        newValue, comment;
};

class Historian : public QObject
{
    Q_OBJECT
public:
    explicit Historian(QObject* parent = nullptr);
    ~Historian() override;  // flushes and closes

    /// Creates the schema if needed (WAL + synchronous=NORMAL for SQLite), continues an
    /// existing archive and starts the writer thread. False with a message on failure.
    bool open(const HistorianConfig& config, QString* error);
    /// Flushes what is queued, stops the writer and closes both connections.
    void close();
    bool isOpen() const;
    HistorianConfig config() const;

    /// Id of `tag`, inserting it (or updating its unit/description) if needed; -1 on error.
    int registerTag(const QString& tag, const QString& unit, const QString& description);
    /// Id of an already registered tag (also from earlier runs), -1 if unknown.
    int tagId(const QString& tag) const;
    /// Every registered tag (also those from earlier runs), by id.
    QStringList tagNames() const;

    /// One time step: values[i] of tagIds[i] at time_s. Queued; written by the writer thread.
    void appendSamples(double time_s, const QVector<int>& tagIds, const QVector<double>& values);
    /// Insert, or update end/peak of the violation with the same tag and start_s.
    void recordViolation(const HistorianViolation& v);
    void recordDecision(const HistorianDecision& d);
    /// Blocks until everything queued before the call is committed (or failed: a flush does
    /// not wait for an unreachable server, whose batches are otherwise kept and retried).
    void flush();

    qint64 samplesWritten() const;  // sample rows committed since open()
    qint64 samplesDropped() const;  // sample rows refused because the queue was full
    double lastTime() const;        // latest sample time in the archive (NaN if empty)

    // Queries on the opening thread's connection; they see committed rows only (flush() first
    // to include what is still queued).
    /// Samples of `tag` with t in [t0_s, t1_s] in time order. With maxPoints > 0 and more rows
    /// than that, the range is cut into maxPoints/2 equal buckets and each bucket contributes
    /// its minimum and its maximum sample (in time order), so spikes survive decimation.
    QVector<QPointF> samples(const QString& tag, double t0_s, double t1_s, int maxPoints = 0) const;
    /// Violations overlapping [t0_s, t1_s] (active ones have end_s NaN), by start time.
    QList<HistorianViolation> violations(double t0_s, double t1_s) const;
    /// Decisions with time in [t0_s, t1_s], in time order.
    QList<HistorianDecision> decisions(double t0_s, double t1_s) const;
    /// Wide CSV: header "time_s,<tag1>,<tag2>,..."; one line per distinct sample time in
    /// [t0_s, t1_s], empty cell where a tag has no sample at that time. Written atomically.
    bool exportCsv(const QString& path, const QStringList& tags, double t0_s, double t1_s,
                   QString* error) const;

signals:
    /// A batch failed to commit (said once per run of failures), the queue overflowed, or an
    /// entry was refused. Emitted from the writer thread for batch failures (queued to
    /// receivers in other threads), else from the caller's.
    void writeFailed(const QString& message);

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

}  // namespace verstak
