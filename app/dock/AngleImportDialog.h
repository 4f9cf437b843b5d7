// The import dialog of measured angles: the file, how its angle columns are to be read
// when it has no header (horizontal: the workbench's A, a surveying azimuth or raw circle
// readings; vertical: elevation or zenith angle; degrees — decimal or D M S — or gon),
// the conventions stated in words, and the first lines of the file to compare against.
#pragma once

#include "io/json.h"

#include <QDialog>

class QComboBox;
class QLineEdit;
class QPlainTextEdit;

class AngleImportDialog : public QDialog
{
    Q_OBJECT
public:
    /// `format` preselects the study's reading ({"horizontal": "A", "vertical": "phi", …}).
    AngleImportDialog(const QString& directory, const verstak::Json& format, QWidget* parent = nullptr);

    QString path() const;
    void setPath(const QString& path);
    /// {"horizontal", "vertical", "horizontal_unit", "vertical_unit"} as the study stores them.
    verstak::Json format() const;
    void setFormat(const verstak::Json& format);

private:
    void browse();
    void showPreview();

    QString directory_;
    QLineEdit* path_;
    QComboBox* horizontal_;
    QComboBox* vertical_;
    QComboBox* horizontalUnit_;
    QComboBox* verticalUnit_;
    QPlainTextEdit* preview_;
};
