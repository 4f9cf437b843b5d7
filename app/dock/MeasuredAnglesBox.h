// The "Measured angles" group of the Dock tab: the rows of the study's measured angles as
// they were read (their quantity and the convention stated), a status line, Import… and
// Clear. The workspace does the importing (it owns the study); this box shows.
#pragma once

#include "io/json.h"

#include <QGroupBox>

class QLabel;
class QPushButton;
class QTableWidget;

class MeasuredAnglesBox : public QGroupBox
{
    Q_OBJECT
public:
    explicit MeasuredAnglesBox(QWidget* parent = nullptr);

    /// Show the measured angles of `study` (read by the core's parser).
    void showStudy(const verstak::Json& study, const QString& source);
    /// The status line: what was imported, or why not (`error`: in red).
    void setMessage(const QString& text, bool error);
    QString message() const;
    int rowCount() const;

signals:
    void importRequested();
    void clearRequested();

private:
    QLabel* status_;
    QLabel* convention_;
    QTableWidget* table_;
    QPushButton* clear_;
};
