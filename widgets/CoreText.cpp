#include "CoreText.h"

#include <QCoreApplication>

namespace verstak {

QString coreText(const std::string& english)
{
    if (english.empty())
        return QString();
    return QCoreApplication::translate("core", english.c_str());
}

} // namespace verstak
