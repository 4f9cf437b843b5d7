// The Dock tab: editors for the dock, the ship pose, blocks with their characteristic
// points, theodolite stations (network points or isolated bases with common points), the
// instrument passport and the analysis settings; import of measured angles from CSV.
// Results: the 3D view of the dock (points coloured by their error, magnified error
// ellipsoids, lines of sight, the placement heat map on the pre-dock ground; a click on a
// point shows its numbers), the core's figures and tables, and the PDF report.
#pragma once

#include "shell/Workspace.h"

class MatrixEditor;
class MeasuredAnglesBox;
class PointDetailsPanel;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QPushButton;
class QCheckBox;
class QSpinBox;
class QTableWidget;
class QToolBar;
class ResultsView;
class VtkView;

class DockWorkspace : public Workspace
{
    Q_OBJECT
public:
    explicit DockWorkspace(QWidget* parent = nullptr);

    QString tabTitle() const override { return tr("Dock"); }
    verstak::Json newStudy() const override;
    verstak::PlotView* currentPlot() const override;

    ResultsView* results() const { return results_; }
    VtkView* sceneView() const { return view_; }
    PointDetailsPanel* pointDetails() const { return details_; }
    QToolBar* viewToolBar() const { return toolBar_; }

    /// Replace the study's measured angles by those of a CSV file (one undoable edit),
    /// read as `format` says where the file has no header ({"horizontal": "azimuth",
    /// "vertical": "zenith", "horizontal_unit": "gon", …}; empty: the workbench's A, φ in
    /// degrees). Returns false and leaves the study as it is if a row is bad;
    /// measuredMessage() then names the file, the line and the column.
    bool importMeasuredAngles(const QString& path, const verstak::Json& format = verstak::Json::object());
    bool clearMeasuredAngles();
    QString measuredMessage() const;
    /// Draw the error ellipsoids this many times larger (a study edit: the core scales them).
    bool setEllipsoidMagnification(double factor);
    /// Frame the stations and points (the working area) instead of the whole dock.
    void frameWorkingArea();
    /// The plausibility warning shown above the results ("" when the data are plausible).
    QString plausibilityWarning() const;
    /// The adjustment's verdict line: σ̂0², the global test, the suspect observation.
    QString adjustmentSummary() const;

protected:
    bool runsOnLoad() const override { return true; }
    void showStudy() override;
    void showOutput(const verstak::RunOutput& output) override;
    QList<QImage> sceneImages() const override;

private:
    QWidget* buildEditor();
    QWidget* buildResults();
    QDoubleSpinBox* numberBox(double min, double max, int decimals, const QString& suffix = {});
    QComboBox* distributionBox();
    /// Compose the study from the editors and record it as one undoable edit.
    void editorsChanged(const QString& description);
    verstak::Json studyFromEditors() const;
    void updateApproach();
    void updateNameLists();
    void importDialog();
    void showVerdicts(const verstak::Json& result);

    // Dock and pre-dock area
    QDoubleSpinBox* dockLength_;
    QDoubleSpinBox* dockWidth_;
    QDoubleSpinBox* dockDepth_;
    QDoubleSpinBox* predock_[5]; ///< x min, x max, y min, y max, z
    // Ship pose
    QDoubleSpinBox* pose_[6];    ///< a, b, c (m), ψ, ϑ, γ (°)
    // Stations, blocks, points
    QComboBox* approach_;
    MatrixEditor* stations_;
    MatrixEditor* blocks_;
    MatrixEditor* points_;
    QGroupBox* commonBox_;
    MatrixEditor* commonPoints_;
    // Instrument passport
    QDoubleSpinBox* deltaT_;
    QComboBox* deltaTDistribution_;
    QGroupBox* stationErrorBox_;
    QDoubleSpinBox* stationError_[3];
    QComboBox* stationErrorDistribution_;
    QDoubleSpinBox* poseError_[6]; ///< a, b, c (mm), ψ, ϑ, γ (″)
    QComboBox* poseErrorDistribution_;
    QDoubleSpinBox* drawingError_[3];
    QComboBox* drawingErrorDistribution_;
    MeasuredAnglesBox* measured_;
    // Solution
    QComboBox* method_;
    QComboBox* weighting_;
    QCheckBox* refraction_;
    QDoubleSpinBox* refractionK_;
    QDoubleSpinBox* alpha_;
    // Analysis
    QComboBox* analysisPoint_;
    QCheckBox* heatMapOn_;
    QComboBox* heatMapPoint_;
    QComboBox* heatMapStation_;
    QSpinBox* heatMapNx_;
    QSpinBox* heatMapNy_;
    QSpinBox* seed_;
    QDoubleSpinBox* coverage_;
    QSpinBox* maxTrials_;

    QLabel* plausibility_;
    QLabel* adjustmentSummary_;
    QToolBar* toolBar_;
    QDoubleSpinBox* magnification_;
    VtkView* view_;
    PointDetailsPanel* details_;
    ResultsView* results_;
    bool updating_ = false;
    bool keepCamera_ = false; ///< a rerun of the shown study keeps the user's camera
};
