// The INS tab's editor for a study on recorded logs: the IMU log and the GNSS solution
// (imported at once, so that a bad file is reported with its line before anything runs),
// the alignment, the loosely coupled filter's noise, the estimators and the outages.
#pragma once

#include "ins/NumberFields.h"
#include "io/json.h"

#include <QList>
#include <QWidget>

#include <functional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;

class InsLogEditor : public QWidget
{
    Q_OBJECT
public:
    explicit InsLogEditor(QWidget* parent = nullptr);

    /// Show `study`; `studyPath` is where relative file names start from.
    void show(const verstak::Json& study, const QString& studyPath);
    /// Read the IMU log at `path` in the format the editor shows ("rtklib_raw", "rtklib_sf",
    /// "plain_csv"); on success emit edited() with it, else show the error (file and line).
    bool importImu(const QString& path);
    bool importGnss(const QString& path);
    QLabel* importStatus() const { return status_; }

signals:
    void edited(const verstak::Json& study, const QString& description);

private:
    void addNumber(QFormLayout* form, const QString& label, const QString& pointer, double lo, double hi, int decimals,
                   double fallback, const QString& suffix = {});
    verstak::Json fromEditors() const;
    void changed(const QString& description);
    QString absolute(const QString& file) const;
    /// Run `read` (which parses the file and says what it holds); on success record the
    /// file under log.<key>, else show the parser's error.
    bool importFile(const QString& path, const char* key, const QString& description, const std::function<QString()>& read);

    verstak::Json study_;
    QString studyPath_;
    NumberFields numbers_;
    QLineEdit* imuFile_;
    QLineEdit* gnssFile_;
    QComboBox* imuFormat_;
    QComboBox* gnssFormat_;
    QComboBox* heading_;
    QLineEdit* outageLengths_;
    QList<QCheckBox*> estimators_;
    QLabel* status_;
    bool updating_ = false;
};
