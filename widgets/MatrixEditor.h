// A small grid editor for matrices and vectors whose cells are numbers or expressions
// (e.g. A(x) = [["0", "1"], ["-sin(x1)/x1", "-0.1"]]). It edits JSON directly so the
// workspace can hand the result to the core's validator unchanged.
#pragma once

#include "io/json.h"

#include <QTableWidget>

class MatrixEditor : public QTableWidget
{
    Q_OBJECT
public:
    enum class Shape { Matrix, Vector };

    explicit MatrixEditor(Shape shape = Shape::Matrix, QWidget* parent = nullptr);

    /// Show a JSON matrix (array of rows), vector (array) or scalar; cells keep the text.
    void setValue(const verstak::Json& value);
    /// Cells as JSON: a cell that reads as a number becomes a number, otherwise a string.
    verstak::Json value() const;
    /// Resize keeping existing cells; new cells are filled with `fill`.
    void resizeTo(int rows, int columns, const QString& fill = QStringLiteral("0"));
    /// Header labels such as x1..xn.
    void setRowLabels(const QStringList& labels);
    void setColumnLabels(const QStringList& labels);

signals:
    /// The user changed a cell (not emitted by setValue/resizeTo).
    void edited();

private:
    static QString cellText(const verstak::Json& cell);
    void fitHeight();
    Shape shape_;
    bool updating_ = false;
};
