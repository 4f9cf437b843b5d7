// Shows a RunOutput the same way for every domain: one tab per figure (PlotView), per
// 3D scene (VtkView) and per report table. Views are reused by id across runs so that
// the tab the user is looking at stays in front.
#pragma once

#include "common/output.h"

#include <QImage>
#include <QMap>
#include <QTabWidget>

namespace verstak {
class PlotView;
}
class QTableWidget;
class VtkView;

class ResultsView : public QTabWidget
{
    Q_OBJECT
public:
    explicit ResultsView(QWidget* parent = nullptr);

    void setOutput(const verstak::RunOutput& output);
    void clearOutput();

    verstak::PlotView* plot(const QString& figureId) const { return plots_.value(figureId); }
    VtkView* scene(const QString& sceneId) const { return scenes_.value(sceneId); }
    QTableWidget* table(const QString& tableId) const { return tables_.value(tableId); }
    /// The plot in the current tab, or nullptr.
    verstak::PlotView* currentPlot() const;
    /// Screenshots of the 3D views in output order (for the report).
    QList<QImage> sceneImages() const;

    /// Id of the table in the current tab, or empty.
    QString currentTableId() const;
    /// A shown table: its cells as displayed, its header in the core's English (CSV stays machine-readable).
    verstak::Table tableContents(const QString& tableId) const;
    /// Put the table on the clipboard, tab-separated with its header (pastes into spreadsheets).
    void copyTable(const QString& tableId) const;
    bool exportTableCsv(const QString& tableId, const QString& path, QString* error) const;
    /// Ask for a file name and export the table there as CSV.
    void exportTableInteractively(const QString& tableId);

private:
    QWidget* tabFor(const QString& key, const QString& title, QWidget* (ResultsView::*create)());
    static void fillTable(QTableWidget* view, const verstak::Table& table);

    QMap<QString, verstak::PlotView*> plots_;
    QMap<QString, VtkView*> scenes_;
    QMap<QString, QTableWidget*> tables_;
    QStringList sceneOrder_;
};
