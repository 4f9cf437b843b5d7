// SPDX-License-Identifier: GPL-3.0-or-later
//
// Helper of test_historian's kill test: appends time steps to an archive until it is killed.
//   historian_writer ARCHIVE TAGS      (ARCHIVE: an SQLite file, or pgsql:<conninfo>)
// Registers tags W0..W{TAGS-1}, continues at lastTime() + 1 (0 for a new archive), and appends
// one step per integer second: tag k gets value 1000 t + k. Whenever the committed row count
// grows it prints "committed ROWS" (rows of this run), so the test knows batches are on disk.
// The producer waits while more than a few batches are queued, so nothing is ever dropped
// and every committed step is contiguous in t.
#include "Historian.h"
#include "historian_test_config.h"

#include <QCoreApplication>
#include <QThread>

#include <cmath>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    if (argc != 3) {
        std::fprintf(stderr, "usage: historian_writer ARCHIVE TAGS\n");
        return 2;
    }
    const int tagCount = std::atoi(argv[2]);
    verstak::HistorianConfig config = verstak::test::archiveFromArgument(QString::fromLocal8Bit(argv[1]));
    config.batchRows = 400;
    config.batchIntervalMs = 20;
    verstak::Historian historian;
    QObject::connect(&historian, &verstak::Historian::writeFailed, [](const QString& message) {
        std::fprintf(stderr, "historian_writer: %s\n", qPrintable(message));
        std::exit(3);
    });
    QString error;
    if (!historian.open(config, &error)) {
        std::fprintf(stderr, "historian_writer: %s\n", qPrintable(error));
        return 1;
    }
    QVector<int> ids;
    for (int k = 0; k < tagCount; ++k)
        ids.append(historian.registerTag(QStringLiteral("W%1").arg(k), QStringLiteral("1"), QStringLiteral("writer")));
    const double last = historian.lastTime();
    double t = std::isnan(last) ? 0.0 : last + 1.0;
    qint64 produced = 0;
    qint64 reported = 0;
    QVector<double> values(tagCount);
    for (;;) {
        for (int k = 0; k < tagCount; ++k)
            values[k] = 1000.0 * t + k;
        historian.appendSamples(t, ids, values);
        produced += tagCount;
        t += 1.0;
        const qint64 written = historian.samplesWritten();
        if (written != reported) {
            std::printf("committed %lld\n", static_cast<long long>(written));
            std::fflush(stdout);
            reported = written;
        }
        while (produced - historian.samplesWritten() > 8 * config.batchRows)
            QThread::usleep(200);
    }
}
