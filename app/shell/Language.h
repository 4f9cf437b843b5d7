// UI language: follows the system locale unless the user picked one in Settings.
#pragma once

#include <QString>

class QApplication;

namespace language {

/// "system", "en" or "ru" as stored in QSettings ("ui/language").
QString preference();
void setPreference(const QString& code);
/// Install our and Qt's translators for the preferred language. Returns the code used.
QString install(QApplication& app);

} // namespace language
