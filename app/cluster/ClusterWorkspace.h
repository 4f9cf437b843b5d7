// The Cluster tab: a multicluster tool editor (rings of ports around robots; drag a module
// onto another port to move or swap it), the layouts, the recipes (routes with durations),
// the lot sizes and the robots; a run searches every launch order of every layout (with
// progress and Cancel) and shows the Table 2-like summary, the histogram of lot times and
// the Gantt charts of the best and the worst order of a layout; the layout search runs
// the core's "search-layout" the same way.
#pragma once

#include "shell/Workspace.h"

namespace verstak {
class GanttView;
struct GanttChart;
}
class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QFormLayout;
class QGroupBox;
class ResultsView;
class TaskRunner;
class ToolEditor;

class ClusterWorkspace : public Workspace
{
    Q_OBJECT
public:
    explicit ClusterWorkspace(QWidget* parent = nullptr);

    QString tabTitle() const override { return tr("Cluster"); }
    verstak::Json newStudy() const override;
    verstak::PlotView* currentPlot() const override;
    bool writeReport(const QString& path, QString* error) override;

    ToolEditor* toolEditor() const { return tool_; }
    verstak::GanttView* gantt() const { return gantt_; }
    ResultsView* results() const { return results_; }
    QTableWidget* recipeTable() const { return recipes_; }
    QTableWidget* robotTable() const { return robots_; }
    TaskRunner* layoutSearchRunner() const { return searchRunner_; }
    /// The layout shown in the tool editor (index into the study's layouts).
    int editedLayout() const;
    void setEditedLayout(int layout);
    /// The layout whose Gantt charts are shown (index into the last run's layouts).
    int ganttLayout() const;
    void setGanttLayout(int layout);
    /// The best and the worst order's Gantt charts of layout `layout` of the last run.
    std::vector<verstak::GanttChart> ganttCharts(int layout) const;
    /// The last layout search's output, if one finished.
    bool hasLayoutSearch() const { return hasLayoutSearch_; }
    const verstak::RunOutput& layoutSearchOutput() const { return layoutSearch_; }

    /// Study edits, each one undoable step; they return false with the reason shown in
    /// the validation line when the edit would make the study invalid.
    /// Put `module` (index) at port `port` of cluster `cluster` in the edited layout; a
    /// module standing there moves to the module's old port.
    bool moveModule(int module, int cluster, int port);
    bool setLotSize(int recipe, int count);
    bool setOperation(int recipe, int step, const QString& module, double duration);
    bool addOperation(int recipe);
    bool removeOperation(int recipe, int step);
    /// A new wafer type (next free number, 1 wafer) with the route of `recipe`.
    bool addWaferType(int recipe);
    bool removeWaferType(int recipe);
    bool duplicateLayout(int layout);
    bool removeLayout(int layout);
    /// Add the last layout search's best layout to the study's layouts.
    bool addBestLayout();

public slots:
    void searchLayouts();

protected:
    void showStudy() override;
    void showOutput(const verstak::RunOutput& output) override;
    void commitEdit(const verstak::Json& edited, const QString& description) override;

private:
    QWidget* buildEditor();
    QWidget* buildResults();
    void fillRecipeTable();
    void fillRobotTable();
    void fillLotSizes();
    void onRecipeCellChanged(int row, int column);
    void onRobotCellChanged(int row, int column);
    void showGantt();
    void showLayoutSearch();
    static QString waitingText();

    QComboBox* layouts_;
    QPushButton* duplicateLayout_;
    QPushButton* removeLayout_;
    ToolEditor* tool_;
    QTableWidget* robots_;
    QGroupBox* lotBox_;
    QFormLayout* lotForm_;
    std::vector<QSpinBox*> lotSizes_;
    std::vector<QLabel*> lotLabels_;
    QTableWidget* recipes_;
    QPushButton* addOperation_;
    QPushButton* removeOperation_;
    QPushButton* searchButton_;
    QPushButton* addBestLayout_;
    QLabel* searchSummary_;
    TaskRunner* searchRunner_;
    ResultsView* results_;
    QComboBox* ganttLayouts_;
    verstak::GanttView* gantt_;
    QLabel* staleNote_;
    verstak::Json outputStudy_; ///< the study as it was when the shown output arrived
    verstak::RunOutput layoutSearch_;
    bool hasLayoutSearch_ = false;
    int editedLayout_ = 0;
    bool updating_ = false;
};
