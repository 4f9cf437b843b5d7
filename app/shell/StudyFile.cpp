#include "shell/StudyFile.h"

#include "io/files.h"

#include <QFile>
#include <QSaveFile>

namespace studyfile {

verstak::Json read(const QString& path)
{
    if (!path.startsWith(QLatin1Char(':')))
        return verstak::loadJsonFile(QFile::encodeName(path).toStdString());
    // A compiled-in resource: ours, but held to the same size limit.
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw verstak::InputError(path.toStdString(), "cannot open the file: " + file.errorString().toStdString());
    if (static_cast<std::uint64_t>(file.size()) > verstak::kMaxStudyBytes)
        throw verstak::InputError(path.toStdString(), "the study is larger than " +
                                                           verstak::formatBytes(double(verstak::kMaxStudyBytes)));
    const QByteArray bytes = file.readAll();
    return verstak::parseJson(bytes.toStdString(), path.toStdString());
}

QString domainOf(const verstak::Json& study, const QString& path)
{
    return QString::fromStdString(verstak::checkStudyHeader(study, path.toStdString()));
}

bool writeBytes(const QByteArray& bytes, const QString& path, QString* error)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit())
    {
        if (error)
            *error = QStringLiteral("%1: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

bool write(const verstak::Json& study, const QString& path, QString* error)
{
    return writeBytes(QByteArray::fromStdString(study.dump(2) + "\n"), path, error);
}

} // namespace studyfile
