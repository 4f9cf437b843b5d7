// The SDRE tab: plant editor (f, A, B as expressions), cost and simulation settings,
// controller choice; results as plots x(t), u(t), J(t), H(t), s(t), phase portrait
// (3D for n = 3) and the comparison table.
#pragma once

#include "shell/Workspace.h"

class MatrixEditor;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;
class ResultsView;

class SdreWorkspace : public Workspace
{
    Q_OBJECT
public:
    explicit SdreWorkspace(QWidget* parent = nullptr);

    QString tabTitle() const override { return tr("SDRE"); }
    verstak::Json newStudy() const override;
    verstak::PlotView* currentPlot() const override;
    ResultsView* results() const { return results_; }

protected:
    bool runsOnLoad() const override { return true; }
    void showStudy() override;
    void showOutput(const verstak::RunOutput& output) override;
    QList<QImage> sceneImages() const override;

private:
    QWidget* buildEditor();
    /// Compose the study from the editors and record it as one undoable edit.
    void editorsChanged(const QString& description);
    void dimensionsChanged();
    verstak::Json studyFromEditors() const;

    QSpinBox* states_;
    QSpinBox* inputs_;
    MatrixEditor* f_;
    MatrixEditor* A_;
    MatrixEditor* B_;
    MatrixEditor* Q_;
    MatrixEditor* R_;
    MatrixEditor* x0_;
    QDoubleSpinBox* horizon_;
    QSpinBox* samples_;
    QComboBox* method_;
    QDoubleSpinBox* rtolExponent_;
    QCheckBox* useSdre_;
    QCheckBox* useSuboptimal_;
    QCheckBox* useLqr_;
    QDoubleSpinBox* gamma_;
    ResultsView* results_;
    bool updating_ = false;
};
