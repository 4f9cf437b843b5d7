// The PRS tab: the geometry editor (every field validated, the named field marked), and
// the results of `prs run` — the 3D view of the thread surfaces (helicoid meshes of screw,
// rollers and nut; loaded contacts with normals and contact ellipses; flanks coloured by
// clearance; section planes), the axial section with the contact points, the load per
// thread per roller as heat maps and bars, force–displacement and stiffness, Monte Carlo
// histograms, the equilibrium's convergence, all figures and tables, and the PDF report.
#pragma once

#include "shell/Workspace.h"

#include <QList>

class PrsEditor;
class QCheckBox;
class QComboBox;
class QLabel;
class QTabWidget;
class QToolBar;
class ResultsView;
class VtkView;

namespace verstak {
class HeatMapView;
class PlotView;
}

class PrsWorkspace : public Workspace
{
    Q_OBJECT
public:
    explicit PrsWorkspace(QWidget* parent = nullptr);

    QString tabTitle() const override { return tr("PRS"); }
    verstak::Json newStudy() const override;
    verstak::PlotView* currentPlot() const override;
    bool writeReport(const QString& path, QString* error) override;

    PrsEditor* editor() const { return editor_; }
    VtkView* sceneView() const { return view_; }
    verstak::HeatMapView* screwLoadMap() const { return screwMap_; }
    verstak::HeatMapView* nutLoadMap() const { return nutMap_; }
    ResultsView* results() const { return results_; }
    QTabWidget* tabs() const { return tabs_; }
    verstak::PlotView* plot(const QString& figureId) const;
    /// Section shown in the 3D view: 0 none, 1 the nut opened, 2 the plane of the axes.
    void setSection(int mode);
    /// The 3D scene as shown now (sections and hidden parts applied).
    verstak::Scene3D shownScene() const;

protected:
    void showStudy() override;
    void showOutput(const verstak::RunOutput& output) override;
    QList<QImage> sceneImages() const override;

private:
    QWidget* buildResults();
    void studyEdited(const verstak::Json& study, const QString& description);
    void markValidation();
    void updateScene();

    PrsEditor* editor_;
    QTabWidget* tabs_ = nullptr;
    QToolBar* toolBar_ = nullptr;
    QComboBox* section_ = nullptr;
    QCheckBox* showScrew_ = nullptr;
    QCheckBox* showRollers_ = nullptr;
    QCheckBox* showNut_ = nullptr;
    VtkView* view_ = nullptr;
    QLabel* picked_ = nullptr;
    verstak::HeatMapView* screwMap_ = nullptr;
    verstak::HeatMapView* nutMap_ = nullptr;
    QList<verstak::PlotView*> plots_;
    ResultsView* results_ = nullptr;
    bool keepCamera_ = false;
};
