// SPDX-License-Identifier: GPL-3.0-or-later
//
// The archive a Historian test uses, shared by test_historian and its historian_writer
// helper: an SQLite file, or the PostgreSQL server named by VERSTAK_TEST_PGSQL
// ("host=H port=P user=U dbname=D", libpq style; scripts/test starts a throwaway one).
#pragma once

#include "Historian.h"

#include <QStringList>

namespace verstak::test {

inline HistorianConfig postgresConfig(const QString& conninfo)
{
    HistorianConfig config;
    config.driver = QStringLiteral("QPSQL");
    for (const QString& pair : conninfo.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
        const QString key = pair.section(QLatin1Char('='), 0, 0);
        const QString value = pair.section(QLatin1Char('='), 1);
        if (key == QLatin1String("host"))
            config.host = value;
        else if (key == QLatin1String("port"))
            config.port = value.toInt();
        else if (key == QLatin1String("user"))
            config.user = value;
        else if (key == QLatin1String("dbname"))
            config.database = value;
    }
    return config;
}

/// "pgsql:<conninfo>" names the server, anything else is an SQLite file.
inline HistorianConfig archiveFromArgument(const QString& argument)
{
    if (argument.startsWith(QLatin1String("pgsql:")))
        return postgresConfig(argument.mid(6));
    HistorianConfig config;
    config.database = argument;
    return config;
}

} // namespace verstak::test
