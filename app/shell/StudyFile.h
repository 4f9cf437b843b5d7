// Study files on disk and in resources: read with file/line errors, save atomically.
#pragma once

#include "io/json.h"

#include <QString>

namespace studyfile {

/// Read and parse a study (also ":/..." resources). Throws verstak::InputError naming
/// the file (and line for syntax errors).
verstak::Json read(const QString& path);
/// The "domain" of a study file, or throws InputError.
QString domainOf(const verstak::Json& study, const QString& path);
/// Write pretty JSON through QSaveFile: the old file stays intact unless the new one is
/// complete. Returns false with `error` set.
bool write(const verstak::Json& study, const QString& path, QString* error);
/// Write any bytes atomically (results, CSV).
bool writeBytes(const QByteArray& bytes, const QString& path, QString* error);

} // namespace studyfile
