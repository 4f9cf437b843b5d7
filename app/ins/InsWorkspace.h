// The INS tab: the scenario (error model, run length, trajectory segments, the true
// sensor grade, GNSS with its outages), what the filters assume (sensor grade,
// discretisation, initial σ), the estimators and their settings. Results: the core's
// figures (every error state true and estimated, estimate errors with ±3σ, innovations
// with ±3√S, ANEES with its bounds, the divergence/model-switch timeline, the track with
// the outages) and tables (the article's comparison regenerated, switches, GMDH models).
#pragma once

#include "ins/NumberFields.h"
#include "shell/Workspace.h"

#include <QList>
#include <QString>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QSpinBox;
class QStackedWidget;
class QTableWidget;
class InsLogEditor;
class ResultsView;

class InsWorkspace : public Workspace
{
    Q_OBJECT
public:
    explicit InsWorkspace(QWidget* parent = nullptr);

    QString tabTitle() const override { return tr("INS"); }
    verstak::Json newStudy() const override;
    verstak::PlotView* currentPlot() const override;
    ResultsView* results() const { return results_; }
    InsLogEditor* logEditor() const { return logEditor_; }

protected:
    void showStudy() override;
    void showOutput(const verstak::RunOutput& output) override;
    void commitEdit(const verstak::Json& edited, const QString& description) override;

private:
    QWidget* buildEditor();
    QWidget* buildSimulationEditor(QWidget* parent);
    void addNumber(QFormLayout* form, const QString& label, const QString& pointer, double lo, double hi, int decimals,
                   double fallback, const QString& suffix = {});
    /// A log example from the resources: copy it with its log files to the temporary
    /// folder (the core reads real files) and load the copy. False if nothing to do.
    bool mirrorResourceExample();
    QTableWidget* addTable(QWidget* parent, const QStringList& headers, const QString& addText);
    void editorsChanged(const QString& description);
    verstak::Json studyFromEditors() const;

    NumberFields numbers_;
    QComboBox* kind_;
    QStackedWidget* editors_;
    InsLogEditor* logEditor_;
    QComboBox* model_;
    QComboBox* truthModel_;
    QComboBox* discretisation_;
    QComboBox* adapt_;
    QTableWidget* segments_;
    QTableWidget* outages_;
    QList<QCheckBox*> estimators_;
    ResultsView* results_;
    bool updating_ = false;
};
