#include "dock/DockWorkspace.h"

#include "MatrixEditor.h"
#include "ResultsView.h"
#include "SceneRenderer.h"
#include "VtkView.h"
#include "common/error.h"
#include "dock/AngleImportDialog.h"
#include "dock/MeasuredAnglesBox.h"
#include "dock/PointDetailsPanel.h"
#include "dock/study.h"
#include "io/files.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

using verstak::Json;

namespace {

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

/// A cell of a MatrixEditor as text (names typed as "1" come back as numbers).
std::string cellString(const Json& cell)
{
    if (cell.is_string())
        return cell.get<std::string>();
    if (cell.is_number())
        return verstak::formatNumber(cell.get<double>(), 12);
    return {};
}

Json vec3(const Json& row, std::size_t first)
{
    return Json::array({row[first], row[first + 1], row[first + 2]});
}

double numberAt(const Json& object, const char* key, double fallback)
{
    const auto found = object.find(key);
    return found != object.end() && found->is_number() ? found->get<double>() : fallback;
}

double element(const Json& array, std::size_t i, double fallback)
{
    return array.is_array() && i < array.size() && array[i].is_number() ? array[i].get<double>() : fallback;
}

/// Give a MatrixEditor `columns` columns with these headers (setValue([]) leaves none).
void shapeTable(MatrixEditor* editor, const QStringList& headers)
{
    editor->resizeTo(editor->rowCount(), static_cast<int>(headers.size()), QString());
    editor->setColumnLabels(headers);
    editor->verticalHeader()->hide();
}

} // namespace

DockWorkspace::DockWorkspace(QWidget* parent)
    : Workspace("dock", parent), view_(new VtkView(this)), details_(new PointDetailsPanel(this)),
      results_(new ResultsView(this))
{
    setObjectName(QStringLiteral("DockWorkspace"));
    QWidget* editor = buildEditor(); // first, as always (argument order is unspecified)
    setupLayout(editor, 470, buildResults(), {480, 1000});
    showRunFailures();
    // A run takes about a second: every valid edit, undo and redo shows its results.
    runAfterEveryValidEdit();
    connect(view_, &VtkView::pointPicked, details_, [this](const QString& label) { details_->showItem(label); });
}

QDoubleSpinBox* DockWorkspace::numberBox(double min, double max, int decimals, const QString& suffix)
{
    auto* box = new QDoubleSpinBox(this);
    box->setRange(min, max);
    box->setDecimals(decimals);
    box->setSuffix(suffix);
    box->setKeyboardTracking(false); // one edit (and one run) per value, not per keystroke
    box->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    return box;
}

QComboBox* DockWorkspace::distributionBox()
{
    auto* box = new QComboBox(this);
    box->addItem(tr("uniform on ±limit"), QStringLiteral("uniform"));
    box->addItem(tr("normal, σ = limit/3"), QStringLiteral("normal"));
    box->setToolTip(tr("How the error is spread within its passport limit (Monte Carlo and first-order σ)"));
    return box;
}

QWidget* DockWorkspace::buildEditor()
{
    auto* panel = new QWidget;
    auto* column = new QVBoxLayout(panel);
    column->addWidget(createExamplesBox(panel));
    column->addWidget(createStudyBox(panel));

    // ---- dock ----
    auto* dockBox = new QGroupBox(tr("Dock and pre-dock area (dock frame: x along, y across, z up)"), panel);
    auto* dockGrid = new QGridLayout(dockBox);
    dockLength_ = numberBox(1, 2000, 2, tr(" m"));
    dockWidth_ = numberBox(1, 500, 2, tr(" m"));
    dockDepth_ = numberBox(0.1, 100, 2, tr(" m"));
    dockGrid->addWidget(new QLabel(tr("length"), dockBox), 0, 0);
    dockGrid->addWidget(dockLength_, 0, 1);
    dockGrid->addWidget(new QLabel(tr("width"), dockBox), 0, 2);
    dockGrid->addWidget(dockWidth_, 0, 3);
    dockGrid->addWidget(new QLabel(tr("depth"), dockBox), 0, 4);
    dockGrid->addWidget(dockDepth_, 0, 5);
    static const char* const predockLabels[] = {QT_TR_NOOP("pre-dock x from"), QT_TR_NOOP("to"),
                                                QT_TR_NOOP("y from"), QT_TR_NOOP("to"), QT_TR_NOOP("ground z")};
    for (int i = 0; i < 5; ++i)
    {
        predock_[i] = numberBox(-5000, 5000, 2, tr(" m"));
        const int r = 1 + i / 2;
        const int c = (i % 2) * 2;
        dockGrid->addWidget(new QLabel(tr(predockLabels[i]), dockBox), r, c);
        dockGrid->addWidget(predock_[i], r, c + 1);
    }
    dockBox->setToolTip(tr("The dock floor is at z = −depth; the pre-dock area is where stations may stand "
                           "(and where the placement heat map is drawn)"));
    column->addWidget(dockBox);

    // ---- pose ----
    auto* poseBox = new QGroupBox(tr("Ship pose: origin O1 = (a, b, c), turned ψ → ϑ → γ"), panel);
    auto* poseGrid = new QGridLayout(poseBox);
    static const char* const poseLabels[] = {"a", "b", "c", "ψ", "ϑ", "γ"};
    for (int i = 0; i < 6; ++i)
    {
        pose_[i] = i < 3 ? numberBox(-10000, 10000, 4, tr(" m")) : numberBox(-180, 180, 5, tr(" °"));
        poseGrid->addWidget(new QLabel(QString::fromUtf8(poseLabels[i]), poseBox), i / 3, (i % 3) * 2);
        poseGrid->addWidget(pose_[i], i / 3, (i % 3) * 2 + 1);
    }
    pose_[3]->setToolTip(tr("yaw about z"));
    pose_[4]->setToolTip(tr("pitch about y (within ±89°)"));
    pose_[5]->setToolTip(tr("roll about x"));
    column->addWidget(poseBox);

    // ---- stations, blocks, points ----
    auto addTableButtons = [this](QGroupBox* box, QVBoxLayout* layout, MatrixEditor* editor,
                                  std::function<QStringList(int)> defaults, const QString& what) {
        auto* add = new QPushButton(tr("Add"), box);
        auto* remove = new QPushButton(tr("Remove"), box);
        add->setObjectName(editor->objectName() + QStringLiteral("Add"));
        remove->setObjectName(editor->objectName() + QStringLiteral("Remove"));
        auto* buttons = new QHBoxLayout;
        buttons->addWidget(add);
        buttons->addWidget(remove);
        buttons->addStretch(1);
        layout->addLayout(buttons);
        connect(add, &QPushButton::clicked, this, [this, editor, defaults, what] {
            const int row = editor->rowCount();
            editor->resizeTo(row + 1, editor->columnCount(), QString());
            const QStringList values = defaults(row);
            for (int k = 0; k < values.size() && k < editor->columnCount(); ++k)
                editor->item(row, k)->setText(values[k]);
            editorsChanged(tr("Add %1").arg(what));
        });
        connect(remove, &QPushButton::clicked, this, [this, editor, what] {
            const int row = editor->currentRow();
            if (row < 0)
                return;
            editor->removeRow(row);
            editorsChanged(tr("Remove %1").arg(what));
        });
        connect(editor, &MatrixEditor::edited, this, [this, what] { editorsChanged(tr("Edit %1").arg(what)); });
    };

    auto* stationBox = new QGroupBox(tr("Stations (theodolites)"), panel);
    auto* stationLayout = new QVBoxLayout(stationBox);
    auto* approachRow = new QFormLayout;
    approach_ = new QComboBox(stationBox);
    approach_->setObjectName(QStringLiteral("approach"));
    approach_->addItem(tr("geodetic network (stations on known points)"), QStringLiteral("network"));
    approach_->addItem(tr("isolated bases tied by common points"), QStringLiteral("isolated"));
    approachRow->addRow(tr("Approach"), approach_);
    stationLayout->addLayout(approachRow);
    stations_ = new MatrixEditor(MatrixEditor::Shape::Matrix, stationBox);
    stations_->setObjectName(QStringLiteral("stations"));
    stations_->setToolTip(tr("Station positions in the dock frame, m; isolated approach: the base of each "
                             "(base 0 is tied to the dock)"));
    stationLayout->addWidget(stations_);
    addTableButtons(stationBox, stationLayout, stations_,
                    [](int row) { return QStringList{QStringLiteral("T%1").arg(row + 1), QStringLiteral("0"),
                                                     QStringLiteral("0"), QStringLiteral("1.5"), QStringLiteral("0")}; },
                    tr("station"));
    column->addWidget(stationBox);

    auto* blockBox = new QGroupBox(tr("Blocks (boxes in drawing coordinates, m)"), panel);
    auto* blockLayout = new QVBoxLayout(blockBox);
    blocks_ = new MatrixEditor(MatrixEditor::Shape::Matrix, blockBox);
    blocks_->setObjectName(QStringLiteral("blocks"));
    blockLayout->addWidget(blocks_);
    addTableButtons(blockBox, blockLayout, blocks_,
                    [](int row) { return QStringList{QStringLiteral("block %1").arg(row + 1), QStringLiteral("0"),
                                                     QStringLiteral("0"), QStringLiteral("0"), QStringLiteral("10"),
                                                     QStringLiteral("10"), QStringLiteral("5")}; },
                    tr("block"));
    column->addWidget(blockBox);

    auto* pointBox = new QGroupBox(tr("Characteristic points (drawing coordinates x1, y1, z1, m)"), panel);
    auto* pointLayout = new QVBoxLayout(pointBox);
    points_ = new MatrixEditor(MatrixEditor::Shape::Matrix, pointBox);
    points_->setObjectName(QStringLiteral("points"));
    points_->setToolTip(tr("block: the block the point belongs to (a new name adds a block); stations: who sights "
                           "it, comma-separated (empty = every station of its base)"));
    pointLayout->addWidget(points_);
    addTableButtons(pointBox, pointLayout, points_,
                    [this](int row) {
                        const QString block = blocks_->rowCount() > 0 && blocks_->item(0, 0) ? blocks_->item(0, 0)->text()
                                                                                              : tr("block 1");
                        return QStringList{QStringLiteral("P%1").arg(row + 1), block, QStringLiteral("0"),
                                           QStringLiteral("0"), QStringLiteral("0"), QString(), QStringLiteral("0")};
                    },
                    tr("point"));
    column->addWidget(pointBox);

    commonBox_ = new QGroupBox(tr("Common points (dock frame, m): marks both bases sight"), panel);
    auto* commonLayout = new QVBoxLayout(commonBox_);
    commonPoints_ = new MatrixEditor(MatrixEditor::Shape::Matrix, commonBox_);
    commonPoints_->setObjectName(QStringLiteral("commonPoints"));
    commonLayout->addWidget(commonPoints_);
    addTableButtons(commonBox_, commonLayout, commonPoints_,
                    [](int row) { return QStringList{QStringLiteral("C%1").arg(row + 1), QStringLiteral("0"),
                                                     QStringLiteral("0"), QStringLiteral("0")}; },
                    tr("common point"));
    column->addWidget(commonBox_);

    // ---- passport ----
    auto* passportBox = new QGroupBox(tr("Instrument passport and other error limits"), panel);
    auto* passport = new QGridLayout(passportBox);
    int r = 0;
    deltaT_ = numberBox(0, 3600, 2, tr(" ″"));
    deltaT_->setObjectName(QStringLiteral("deltaT"));
    deltaT_->setToolTip(tr("δT: the theodolite's angle error limit (azimuth and elevation), arc-seconds"));
    deltaTDistribution_ = distributionBox();
    passport->addWidget(new QLabel(tr("angle δT"), passportBox), r, 0);
    passport->addWidget(deltaT_, r, 1);
    passport->addWidget(deltaTDistribution_, r, 2, 1, 2);
    ++r;
    // A group of limits, three to a row, with their distribution below.
    auto limitGroup = [this, passportBox](const QString& title, QDoubleSpinBox** boxes, int count,
                                          const std::function<QDoubleSpinBox*(int)>& create, QComboBox** distribution) {
        auto* group = new QGroupBox(title, passportBox);
        auto* grid = new QGridLayout(group);
        for (int i = 0; i < count; ++i)
        {
            boxes[i] = create(i);
            grid->addWidget(boxes[i], i / 3, i % 3);
        }
        *distribution = distributionBox();
        grid->addWidget(*distribution, (count + 2) / 3, 0, 1, 3);
        return group;
    };
    auto millimetres = [this](int) { return numberBox(0, 1000, 2, tr(" mm")); };
    stationErrorBox_ = limitGroup(tr("Station (network point) errors Δx0, Δy0, Δz0"), stationError_, 3, millimetres,
                                  &stationErrorDistribution_);
    passport->addWidget(stationErrorBox_, r++, 0, 1, 4);
    passport->addWidget(limitGroup(tr("Pose errors Δa, Δb, Δc and Δψ, Δϑ, Δγ"), poseError_, 6,
                                   [this](int i) { return i < 3 ? numberBox(0, 1000, 2, tr(" mm"))
                                                                : numberBox(0, 36000, 2, tr(" ″")); },
                                   &poseErrorDistribution_),
                        r++, 0, 1, 4);
    passport->addWidget(limitGroup(tr("Drawing coordinate errors Δx1, Δy1, Δz1"), drawingError_, 3, millimetres,
                                   &drawingErrorDistribution_),
                        r++, 0, 1, 4);
    column->addWidget(passportBox);

    // ---- measured angles ----
    measured_ = new MeasuredAnglesBox(panel);
    connect(measured_, &MeasuredAnglesBox::importRequested, this, &DockWorkspace::importDialog);
    connect(measured_, &MeasuredAnglesBox::clearRequested, this, &DockWorkspace::clearMeasuredAngles);
    column->addWidget(measured_);

    // ---- solution ----
    auto* solutionBox = new QGroupBox(tr("Solution"), panel);
    auto* solution = new QFormLayout(solutionBox);
    method_ = new QComboBox(solutionBox);
    method_->setObjectName(QStringLiteral("solutionMethod"));
    method_->addItem(tr("least-squares adjustment (angle space)"), QStringLiteral("adjustment"));
    method_->addItem(tr("minimum distance between the lines of sight"), QStringLiteral("min_distance"));
    method_->addItem(tr("plane intersection + trigonometric heights"), QStringLiteral("plane_trig"));
    method_->setToolTip(tr("The answer the deviations, the pose fit and the 3D view use; all three are computed and "
                           "compared in the Solutions table"));
    solution->addRow(tr("Points from"), method_);
    weighting_ = new QComboBox(solutionBox);
    weighting_->addItem(tr("equal"), QStringLiteral("equal"));
    weighting_->addItem(tr("1/d"), QStringLiteral("1/d"));
    weighting_->addItem(tr("1/d² (angle space to first order)"), QStringLiteral("1/d2"));
    weighting_->setToolTip(tr("Weights of the lines of sight in the minimum-distance solution, d the distance to the point"));
    solution->addRow(tr("minimum distance weights"), weighting_);
    refraction_ = new QCheckBox(tr("correct vertical angles for Earth curvature and refraction"), solutionBox);
    refraction_->setObjectName(QStringLiteral("refraction"));
    refractionK_ = numberBox(-1.0, 1.0, 3);
    refractionK_->setToolTip(tr("Refraction coefficient k: tan φ = (Δz − (1 − k) ρ² / 2R) / ρ, R = 6371 km"));
    solution->addRow(refraction_);
    solution->addRow(tr("   refraction coefficient k"), refractionK_);
    alpha_ = numberBox(0.001, 0.5, 3);
    alpha_->setToolTip(tr("Level of the two-sided χ² test of the variance factor σ̂0²"));
    solution->addRow(tr("global test level α"), alpha_);
    column->addWidget(solutionBox);

    // ---- analysis ----
    auto* analysisBox = new QGroupBox(tr("Analysis"), panel);
    auto* analysis = new QFormLayout(analysisBox);
    analysisPoint_ = new QComboBox(analysisBox);
    analysisPoint_->setToolTip(tr("The point of the error-vs-angle and error-vs-common-points figures"));
    analysis->addRow(tr("Figures for point"), analysisPoint_);
    heatMapOn_ = new QCheckBox(tr("Placement heat map"), analysisBox);
    heatMapPoint_ = new QComboBox(analysisBox);
    heatMapStation_ = new QComboBox(analysisBox);
    heatMapNx_ = new QSpinBox(analysisBox);
    heatMapNy_ = new QSpinBox(analysisBox);
    for (QSpinBox* n : {heatMapNx_, heatMapNy_})
    {
        n->setRange(2, 2000);
        n->setKeyboardTracking(false);
    }
    auto* heatRow = new QHBoxLayout;
    heatRow->addWidget(heatMapPoint_);
    heatRow->addWidget(new QLabel(tr("moving"), analysisBox));
    heatRow->addWidget(heatMapStation_);
    auto* gridRow = new QHBoxLayout;
    gridRow->addWidget(heatMapNx_);
    gridRow->addWidget(new QLabel(QStringLiteral("×"), analysisBox));
    gridRow->addWidget(heatMapNy_);
    analysis->addRow(heatMapOn_);
    analysis->addRow(tr("   error of point"), heatRow);
    analysis->addRow(tr("   grid"), gridRow);
    seed_ = new QSpinBox(analysisBox);
    seed_->setRange(0, 2147483647);
    seed_->setKeyboardTracking(false);
    coverage_ = numberBox(0.51, 0.999, 3);
    maxTrials_ = new QSpinBox(analysisBox);
    maxTrials_->setRange(10000, 100000000);
    maxTrials_->setSingleStep(100000);
    maxTrials_->setKeyboardTracking(false);
    analysis->addRow(tr("Monte Carlo seed"), seed_);
    analysis->addRow(tr("coverage probability"), coverage_);
    analysis->addRow(tr("at most trials"), maxTrials_);
    column->addWidget(analysisBox);
    column->addStretch(1);

    auto onValue = [this](QDoubleSpinBox* box, const QString& what) {
        connect(box, &QDoubleSpinBox::valueChanged, this, [this, what] { editorsChanged(what); });
    };
    for (QDoubleSpinBox* box : {dockLength_, dockWidth_, dockDepth_})
        onValue(box, tr("Edit dock"));
    for (QDoubleSpinBox* box : predock_)
        onValue(box, tr("Edit pre-dock area"));
    for (QDoubleSpinBox* box : pose_)
        onValue(box, tr("Edit ship pose"));
    onValue(deltaT_, tr("Edit δT"));
    for (QDoubleSpinBox* box : stationError_)
        onValue(box, tr("Edit station errors"));
    for (QDoubleSpinBox* box : poseError_)
        onValue(box, tr("Edit pose errors"));
    for (QDoubleSpinBox* box : drawingError_)
        onValue(box, tr("Edit drawing errors"));
    onValue(coverage_, tr("Edit coverage"));
    for (QComboBox* box : {deltaTDistribution_, stationErrorDistribution_, poseErrorDistribution_,
                           drawingErrorDistribution_})
        connect(box, &QComboBox::activated, this, [this] { editorsChanged(tr("Change distribution")); });
    connect(approach_, &QComboBox::activated, this, [this] { editorsChanged(tr("Change approach")); });
    for (QComboBox* box : {analysisPoint_, heatMapPoint_, heatMapStation_})
        connect(box, &QComboBox::activated, this, [this] { editorsChanged(tr("Change analysis")); });
    connect(heatMapOn_, &QCheckBox::toggled, this, [this] { editorsChanged(tr("Change analysis")); });
    for (QComboBox* box : {method_, weighting_})
        connect(box, &QComboBox::activated, this, [this] { editorsChanged(tr("Change solution")); });
    connect(refraction_, &QCheckBox::toggled, this, [this] { editorsChanged(tr("Change solution")); });
    for (QDoubleSpinBox* box : {refractionK_, alpha_})
        onValue(box, tr("Change solution"));
    for (QSpinBox* box : {heatMapNx_, heatMapNy_, seed_, maxTrials_})
        connect(box, &QSpinBox::valueChanged, this, [this] { editorsChanged(tr("Change analysis")); });
    return panel;
}

QWidget* DockWorkspace::buildResults()
{
    auto* right = new QSplitter(Qt::Vertical);
    auto* sceneArea = new QWidget(right);
    auto* sceneLayout = new QVBoxLayout(sceneArea);
    sceneLayout->setContentsMargins(0, 0, 0, 0);
    sceneLayout->setSpacing(2);

    // Implausible data are said loudly, above everything the run shows.
    plausibility_ = new QLabel(sceneArea);
    plausibility_->setObjectName(QStringLiteral("plausibilityWarning"));
    plausibility_->setWordWrap(true);
    plausibility_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    plausibility_->setStyleSheet(QStringLiteral("QLabel { background: #fdecea; color: #8e0000; border: 2px solid #d32f2f; "
                                                "padding: 6px; font-weight: bold; }"));
    plausibility_->hide();
    sceneLayout->addWidget(plausibility_);
    adjustmentSummary_ = new QLabel(sceneArea);
    adjustmentSummary_->setObjectName(QStringLiteral("adjustmentSummary"));
    adjustmentSummary_->setWordWrap(true);
    adjustmentSummary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    sceneLayout->addWidget(adjustmentSummary_);

    toolBar_ = new QToolBar(tr("3D view"), sceneArea);
    toolBar_->setObjectName(QStringLiteral("dockViewToolBar"));
    toolBar_->setToolButtonStyle(Qt::ToolButtonTextOnly);
    const QList<QAction*> viewActions = view_->viewActions();
    // viewActions(): reset, the seven standard views, parallel projection, screenshot.
    auto* working = new QAction(tr("Working area"), this);
    working->setToolTip(tr("Frame the stations and the measured points instead of the whole dock"));
    connect(working, &QAction::triggered, this, &DockWorkspace::frameWorkingArea);
    toolBar_->addAction(working);
    toolBar_->addAction(viewActions.front());
    auto* viewsButton = new QToolButton(toolBar_);
    viewsButton->setText(tr("Views"));
    viewsButton->setPopupMode(QToolButton::InstantPopup);
    auto* viewsMenu = new QMenu(viewsButton);
    for (int i = 1; i + 2 < viewActions.size(); ++i)
        viewsMenu->addAction(viewActions[i]);
    viewsButton->setMenu(viewsMenu);
    toolBar_->addWidget(viewsButton);
    // The views engineers use most, one click away.
    for (int i = 1; i + 2 < viewActions.size(); ++i)
        if (const QString text = viewActions[i]->text(); text == tr("Isometric") || text == tr("Top") || text == tr("Front"))
            toolBar_->addAction(viewActions[i]);
    toolBar_->addAction(viewActions[viewActions.size() - 2]);
    toolBar_->addSeparator();
    toolBar_->addAction(viewActions.back());
    toolBar_->addSeparator();
    toolBar_->addWidget(new QLabel(tr(" Ellipsoids ×"), toolBar_));
    magnification_ = new QDoubleSpinBox(toolBar_);
    magnification_->setObjectName(QStringLiteral("ellipsoidMagnification"));
    magnification_->setRange(1, 1e6);
    magnification_->setDecimals(0);
    magnification_->setKeyboardTracking(false);
    magnification_->setToolTip(tr("The 95 % error ellipsoids are drawn this many times larger than they are"));
    connect(magnification_, &QDoubleSpinBox::valueChanged, this, [this](double factor) {
        if (!updating_)
            setEllipsoidMagnification(factor);
    });
    toolBar_->addWidget(magnification_);
    toolBar_->addSeparator();
    auto* copyTable = new QAction(tr("Copy table"), this);
    copyTable->setToolTip(tr("Copy the table shown below (tab-separated, with its header)"));
    connect(copyTable, &QAction::triggered, this, [this] { results_->copyTable(results_->currentTableId()); });
    auto* exportTable = new QAction(tr("Export CSV…"), this);
    exportTable->setToolTip(tr("Save the table shown below as CSV"));
    connect(exportTable, &QAction::triggered, this,
            [this] { results_->exportTableInteractively(results_->currentTableId()); });
    toolBar_->addAction(copyTable);
    toolBar_->addAction(exportTable);
    auto updateTableActions = [this, copyTable, exportTable] {
        const bool table = !results_->currentTableId().isEmpty();
        copyTable->setEnabled(table);
        exportTable->setEnabled(table);
    };
    connect(results_, &QTabWidget::currentChanged, this, updateTableActions);
    updateTableActions();
    sceneLayout->addWidget(toolBar_);

    auto* sceneSplitter = new QSplitter(Qt::Horizontal, sceneArea);
    view_->setParent(sceneSplitter);
    view_->setMinimumSize(400, 300);
    sceneSplitter->addWidget(view_);
    sceneSplitter->addWidget(details_);
    sceneSplitter->setStretchFactor(0, 1);
    sceneSplitter->setStretchFactor(1, 0);
    sceneSplitter->setSizes({700, 300});
    sceneLayout->addWidget(sceneSplitter, 1);
    right->addWidget(sceneArea);
    right->addWidget(results_);
    right->setStretchFactor(0, 3);
    right->setStretchFactor(1, 2);
    right->setSizes({560, 380});
    return right;
}

Json DockWorkspace::newStudy() const
{
    return Json::parse(R"({
      "verstak": 1, "domain": "dock", "name": "New dock measurement",
      "description": "One block on the keel blocks, two theodolites on network points of the pre-dock area.",
      "dock": {"length_m": 200, "width_m": 36, "depth_m": 12,
               "predock": {"x_min_m": 40, "x_max_m": 130, "y_min_m": 19, "y_max_m": 45, "z_m": 0}},
      "pose": {"a_m": 80, "b_m": 0, "c_m": -10.5, "psi_deg": 0, "theta_deg": 0, "gamma_deg": 0},
      "approach": "network",
      "stations": [{"name": "T1", "position_m": [60, -26, 1.5]}, {"name": "T2", "position_m": [70, 26, 1.5]}],
      "blocks": [{"name": "block 1", "corner_m": [0, -8, 0], "size_m": [12, 16, 8],
                  "points": [{"name": "P1", "drawing_m": [0, -8, 8]}, {"name": "P2", "drawing_m": [12, 8, 8]}]}],
      "instrument": {"delta_T_arcsec": 5, "distribution": "uniform"},
      "station_error": {"limit_mm": [5, 5, 3], "distribution": "uniform"},
      "monte_carlo": {"seed": 1, "coverage": 0.95, "max_trials": 1000000},
      "heat_map": {"point": "P2", "moving_station": "T2", "nx": 100, "ny": 100},
      "ellipsoid_magnification": 400})");
}

verstak::PlotView* DockWorkspace::currentPlot() const
{
    return results_->currentPlot();
}

QList<QImage> DockWorkspace::sceneImages() const
{
    if (lastOutput().scenes.empty())
        return {};
    const QImage image = view_->grabImage();
    return image.isNull() ? QList<QImage>{} : QList<QImage>{image};
}

void DockWorkspace::showStudy()
{
    const Json& s = study();
    if (undoStack()->count() == 0)
        keepCamera_ = false; // a study was loaded: frame it afresh on its first run
    showStudyHeader();
    updating_ = true;

    const Json dock = s.value("dock", Json::object());
    dockLength_->setValue(numberAt(dock, "length_m", 200));
    dockWidth_->setValue(numberAt(dock, "width_m", 36));
    dockDepth_->setValue(numberAt(dock, "depth_m", 12));
    const Json predock = dock.value("predock", Json::object());
    static const char* const predockKeys[] = {"x_min_m", "x_max_m", "y_min_m", "y_max_m", "z_m"};
    for (int i = 0; i < 5; ++i)
        predock_[i]->setValue(numberAt(predock, predockKeys[i], 0));
    const Json pose = s.value("pose", Json::object());
    static const char* const poseKeys[] = {"a_m", "b_m", "c_m", "psi_deg", "theta_deg", "gamma_deg"};
    for (int i = 0; i < 6; ++i)
        pose_[i]->setValue(numberAt(pose, poseKeys[i], 0));
    approach_->setCurrentIndex(s.value("approach", std::string("network")) == "isolated" ? 1 : 0);

    Json stationRows = Json::array();
    for (const auto& st : s.value("stations", Json::array()))
    {
        const Json p = st.value("position_m", Json::array());
        stationRows.push_back({st.value("name", std::string()), element(p, 0, 0), element(p, 1, 0), element(p, 2, 0),
                               st.value("base", 0)});
    }
    stations_->setValue(stationRows);
    shapeTable(stations_, {tr("name"), tr("x, m"), tr("y, m"), tr("z, m"), tr("base")});

    Json blockRows = Json::array();
    Json pointRows = Json::array();
    for (const auto& b : s.value("blocks", Json::array()))
    {
        const Json corner = b.value("corner_m", Json::array());
        const Json size = b.value("size_m", Json::array());
        const std::string blockName = b.value("name", std::string());
        blockRows.push_back({blockName, element(corner, 0, 0), element(corner, 1, 0), element(corner, 2, 0),
                             element(size, 0, 0), element(size, 1, 0), element(size, 2, 0)});
        for (const auto& p : b.value("points", Json::array()))
        {
            const Json d = p.value("drawing_m", Json::array());
            QStringList seen;
            for (const auto& name : p.value("stations", Json::array()))
                seen << QString::fromStdString(cellString(name));
            pointRows.push_back({p.value("name", std::string()), blockName, element(d, 0, 0), element(d, 1, 0),
                                 element(d, 2, 0), seen.join(QStringLiteral(", ")).toStdString(), p.value("base", 0)});
        }
    }
    blocks_->setValue(blockRows);
    shapeTable(blocks_, {tr("name"), tr("corner x1"), tr("y1"), tr("z1"), tr("size x1"), tr("y1"), tr("z1")});
    points_->setValue(pointRows);
    shapeTable(points_, {tr("name"), tr("block"), tr("x1"), tr("y1"), tr("z1"), tr("stations"), tr("base")});

    Json commonRows = Json::array();
    for (const auto& c : s.value("common_points", Json::array()))
    {
        const Json p = c.value("position_m", Json::array());
        commonRows.push_back({c.value("name", std::string()), element(p, 0, 0), element(p, 1, 0), element(p, 2, 0)});
    }
    commonPoints_->setValue(commonRows);
    shapeTable(commonPoints_, {tr("name"), tr("x, m"), tr("y, m"), tr("z, m")});

    auto setDistribution = [](QComboBox* box, const Json& object) {
        box->setCurrentIndex(object.value("distribution", std::string("uniform")) == "normal" ? 1 : 0);
    };
    const Json instrument = s.value("instrument", Json::object());
    deltaT_->setValue(numberAt(instrument, "delta_T_arcsec", 0));
    setDistribution(deltaTDistribution_, instrument);
    const Json stationError = s.value("station_error", Json::object());
    for (int i = 0; i < 3; ++i)
        stationError_[i]->setValue(element(stationError.value("limit_mm", Json::array()), static_cast<std::size_t>(i), 0));
    setDistribution(stationErrorDistribution_, stationError);
    const Json poseError = s.value("pose_error", Json::object());
    static const char* const poseErrorKeys[] = {"a_mm", "b_mm", "c_mm", "psi_arcsec", "theta_arcsec", "gamma_arcsec"};
    for (int i = 0; i < 6; ++i)
        poseError_[i]->setValue(numberAt(poseError, poseErrorKeys[i], 0));
    setDistribution(poseErrorDistribution_, poseError);
    const Json drawingError = s.value("drawing_error", Json::object());
    for (int i = 0; i < 3; ++i)
        drawingError_[i]->setValue(element(drawingError.value("limit_mm", Json::array()), static_cast<std::size_t>(i), 0));
    setDistribution(drawingErrorDistribution_, drawingError);

    updateNameLists();
    const Json heat = s.value("heat_map", Json::object());
    heatMapOn_->setChecked(s.contains("heat_map"));
    heatMapPoint_->setCurrentIndex(std::max(0, heatMapPoint_->findText(QString::fromStdString(heat.value("point", std::string())))));
    heatMapStation_->setCurrentIndex(
        std::max(0, heatMapStation_->findText(QString::fromStdString(heat.value("moving_station", std::string())))));
    heatMapNx_->setValue(heat.value("nx", 200));
    heatMapNy_->setValue(heat.value("ny", 200));
    const QString analysisPoint = QString::fromStdString(s.value("analysis_point", std::string()));
    analysisPoint_->setCurrentIndex(std::max(0, analysisPoint_->findData(analysisPoint)));
    const Json mc = s.value("monte_carlo", Json::object());
    seed_->setValue(static_cast<int>(std::clamp(numberAt(mc, "seed", 1), 0.0, 2147483647.0)));
    coverage_->setValue(numberAt(mc, "coverage", 0.95));
    maxTrials_->setValue(static_cast<int>(std::clamp(numberAt(mc, "max_trials", 2e6), 1e4, 1e8)));
    magnification_->setValue(numberAt(s, "ellipsoid_magnification", 1000));
    const Json solution = s.value("solution", Json::object());
    method_->setCurrentIndex(std::max(0, method_->findData(QString::fromStdString(solution.value("method", std::string("adjustment"))))));
    weighting_->setCurrentIndex(std::max(0, weighting_->findData(QString::fromStdString(solution.value("ray_weighting", std::string("equal"))))));
    const Json refraction = solution.value("refraction", Json::object());
    refraction_->setChecked(!refraction.empty() && refraction.value("enabled", true));
    refractionK_->setValue(numberAt(refraction, "k", 0.13));
    refractionK_->setEnabled(refraction_->isChecked());
    alpha_->setValue(numberAt(solution, "global_test_alpha", 0.05));
    updating_ = false;
    updateApproach();
    measured_->showStudy(study(), source());
    updateValidation();
}

void DockWorkspace::updateNameLists()
{
    const Json& s = study();
    analysisPoint_->clear();
    heatMapPoint_->clear();
    heatMapStation_->clear();
    analysisPoint_->addItem(tr("(heat map point or the first)"), QString());
    for (const auto& b : s.value("blocks", Json::array()))
        for (const auto& p : b.value("points", Json::array()))
        {
            const QString name = QString::fromStdString(p.value("name", std::string()));
            analysisPoint_->addItem(name, name);
            heatMapPoint_->addItem(name);
        }
    for (const auto& st : s.value("stations", Json::array()))
        heatMapStation_->addItem(QString::fromStdString(st.value("name", std::string())));
}

void DockWorkspace::updateApproach()
{
    const bool isolated = approach_->currentData().toString() == QLatin1String("isolated");
    stations_->setColumnHidden(4, !isolated);
    points_->setColumnHidden(6, !isolated);
    commonBox_->setVisible(isolated);
    stationErrorBox_->setVisible(!isolated);
}

Json DockWorkspace::studyFromEditors() const
{
    Json s = study(); // keep the fields this editor does not show (and the Study group's)
    s["dock"]["length_m"] = dockLength_->value();
    s["dock"]["width_m"] = dockWidth_->value();
    s["dock"]["depth_m"] = dockDepth_->value();
    static const char* const predockKeys[] = {"x_min_m", "x_max_m", "y_min_m", "y_max_m", "z_m"};
    for (int i = 0; i < 5; ++i)
        s["dock"]["predock"][predockKeys[i]] = predock_[i]->value();
    static const char* const poseKeys[] = {"a_m", "b_m", "c_m", "psi_deg", "theta_deg", "gamma_deg"};
    for (int i = 0; i < 6; ++i)
        s["pose"][poseKeys[i]] = pose_[i]->value();
    const bool isolated = approach_->currentData().toString() == QLatin1String("isolated");
    s["approach"] = isolated ? "isolated" : "network";

    Json stations = Json::array();
    for (const auto& row : stations_->value())
    {
        Json st = {{"name", cellString(row[0])}, {"position_m", vec3(row, 1)}};
        if (isolated)
            st["base"] = row[4];
        stations.push_back(std::move(st));
    }
    s["stations"] = stations;

    // Points are grouped under their blocks; a block name not in the blocks table adds a block.
    Json blocks = Json::array();
    for (const auto& row : blocks_->value())
        blocks.push_back({{"name", cellString(row[0])}, {"corner_m", vec3(row, 1)}, {"size_m", vec3(row, 4)},
                          {"points", Json::array()}});
    for (const auto& row : points_->value())
    {
        Json point = {{"name", cellString(row[0])}, {"drawing_m", vec3(row, 2)}};
        const QStringList seen = QString::fromStdString(cellString(row[5]))
                                     .split(QRegularExpression(QStringLiteral("[,;\\s]+")), Qt::SkipEmptyParts);
        if (!seen.isEmpty())
        {
            Json names = Json::array();
            for (const QString& name : seen)
                names.push_back(name.toStdString());
            point["stations"] = names;
        }
        if (isolated)
            point["base"] = row[6];
        const std::string blockName = cellString(row[1]);
        auto block = std::find_if(blocks.begin(), blocks.end(), [&](const Json& b) { return b["name"] == blockName; });
        if (block == blocks.end())
        {
            blocks.push_back({{"name", blockName}, {"corner_m", {0, 0, 0}}, {"size_m", {0, 0, 0}}, {"points", Json::array()}});
            block = blocks.end() - 1;
        }
        (*block)["points"].push_back(std::move(point));
    }
    s["blocks"] = blocks;

    Json common = Json::array();
    for (const auto& row : commonPoints_->value())
        common.push_back({{"name", cellString(row[0])}, {"position_m", vec3(row, 1)}});
    if (common.empty())
        s.erase("common_points");
    else
        s["common_points"] = common;

    s["instrument"] = {{"delta_T_arcsec", deltaT_->value()},
                       {"distribution", deltaTDistribution_->currentData().toString().toStdString()}};
    if (isolated)
        s.erase("station_error"); // isolated bases stand on no network
    else
        s["station_error"] = {{"limit_mm", {stationError_[0]->value(), stationError_[1]->value(), stationError_[2]->value()}},
                              {"distribution", stationErrorDistribution_->currentData().toString().toStdString()}};
    static const char* const poseErrorKeys[] = {"a_mm", "b_mm", "c_mm", "psi_arcsec", "theta_arcsec", "gamma_arcsec"};
    Json poseError = {{"distribution", poseErrorDistribution_->currentData().toString().toStdString()}};
    for (int i = 0; i < 6; ++i)
        poseError[poseErrorKeys[i]] = poseError_[i]->value();
    s["pose_error"] = poseError;
    s["drawing_error"] = {{"limit_mm", {drawingError_[0]->value(), drawingError_[1]->value(), drawingError_[2]->value()}},
                          {"distribution", drawingErrorDistribution_->currentData().toString().toStdString()}};

    if (heatMapOn_->isChecked() && heatMapPoint_->count() > 0 && heatMapStation_->count() > 0)
        s["heat_map"] = {{"point", heatMapPoint_->currentText().toStdString()},
                         {"moving_station", heatMapStation_->currentText().toStdString()},
                         {"nx", heatMapNx_->value()},
                         {"ny", heatMapNy_->value()}};
    else
        s.erase("heat_map");
    if (const QString point = analysisPoint_->currentData().toString(); !point.isEmpty())
        s["analysis_point"] = point.toStdString();
    else
        s.erase("analysis_point");
    s["monte_carlo"]["seed"] = seed_->value();
    s["monte_carlo"]["coverage"] = coverage_->value();
    s["monte_carlo"]["max_trials"] = maxTrials_->value();
    s["ellipsoid_magnification"] = magnification_->value();
    Json solution = s.value("solution", Json::object());
    solution["method"] = method_->currentData().toString().toStdString();
    solution["ray_weighting"] = weighting_->currentData().toString().toStdString();
    solution["global_test_alpha"] = alpha_->value();
    if (refraction_->isChecked())
        solution["refraction"] = {{"enabled", true}, {"k", refractionK_->value()}};
    else
        solution.erase("refraction");
    s["solution"] = solution;
    return s;
}

void DockWorkspace::editorsChanged(const QString& description)
{
    if (updating_)
        return;
    commitStudy(studyFromEditors(), description);
}

bool DockWorkspace::setEllipsoidMagnification(double factor)
{
    if (!(factor > 0))
        return false;
    Json edited = study();
    edited["ellipsoid_magnification"] = factor;
    commitStudy(edited, tr("Ellipsoids ×%1").arg(factor));
    return true;
}

void DockWorkspace::importDialog()
{
    QSettings settings;
    const QString studyDir = source().startsWith(QLatin1Char(':')) ? QDir::homePath() : QFileInfo(source()).absolutePath();
    const QString dir = settings.value(QStringLiteral("files/measuredAnglesDir"), studyDir).toString();
    AngleImportDialog dialog(dir, study().value("measured_angles", Json::object()), this);
    if (dialog.exec() != QDialog::Accepted || dialog.path().isEmpty())
        return;
    settings.setValue(QStringLiteral("files/measuredAnglesDir"), QFileInfo(dialog.path()).absolutePath());
    importMeasuredAngles(dialog.path(), dialog.format());
}

bool DockWorkspace::importMeasuredAngles(const QString& path, const Json& format)
{
    auto refuse = [this](const QString& why) {
        measured_->setMessage(tr("Not imported: %1").arg(why), true);
        return false;
    };
    const QString fileName = QFileInfo(path).fileName();
    std::string text;
    try
    {
        text = verstak::readInputFile(QFile::encodeName(path).toStdString(), verstak::kMaxStudyBytes, "measured angles file");
    }
    catch (const std::exception& e)
    {
        return refuse(QString::fromStdString(e.what()));
    }
    Json reading = {{"csv", text}};
    for (const char* key : {"horizontal", "vertical", "horizontal_unit", "vertical_unit"})
        if (format.contains(key))
            reading[key] = format[key];
    try
    {
        // The rows against the study (known points, stations, backsights), with the file's
        // own lines in the messages.
        Json check = study();
        check["measured_angles"] = reading;
        check["measured_angles"].erase("csv");
        check["measured_angles"]["csv_file"] = QFileInfo(path).absoluteFilePath().toStdString();
        validateStudy(check, source());
        if (verstak::dock::parseStudy(check, source().toStdString()).measured.empty())
            return refuse(tr("%1 has no measured angles").arg(fileName));
    }
    catch (const std::exception& e)
    {
        return refuse(QString::fromStdString(e.what()));
    }
    // The study keeps the text itself, so it stays complete when the file moves.
    Json edited = study();
    edited["measured_angles"] = reading;
    commitStudy(edited, tr("Import measured angles from %1").arg(fileName));
    measured_->setMessage(tr("Imported %n measured angle(s) from %1.", nullptr, measured_->rowCount()).arg(fileName), false);
    return true;
}

bool DockWorkspace::clearMeasuredAngles()
{
    if (!study().contains("measured_angles"))
        return false;
    Json edited = study();
    edited.erase("measured_angles");
    commitStudy(edited, tr("Clear measured angles"));
    return true;
}

QString DockWorkspace::measuredMessage() const
{
    return measured_->message();
}

void DockWorkspace::frameWorkingArea()
{
    const verstak::RunOutput& output = lastOutput();
    if (output.scenes.empty())
        return;
    const verstak::Scene3D& scene = output.scenes.front();
    double bounds[6] = {1, -1, 1, -1, 1, -1};
    bool any = false;
    auto add = [&](const std::array<double, 3>& p) {
        for (int a = 0; a < 3; ++a)
        {
            bounds[2 * a] = any ? std::min(bounds[2 * a], p[static_cast<std::size_t>(a)]) : p[static_cast<std::size_t>(a)];
            bounds[2 * a + 1] = any ? std::max(bounds[2 * a + 1], p[static_cast<std::size_t>(a)]) : p[static_cast<std::size_t>(a)];
        }
        any = true;
    };
    for (const auto& glyph : scene.glyphs)
        add(glyph.position);
    for (const auto& set : scene.scalarPoints)
        for (const auto& p : set.points)
            add(p);
    if (!any)
        return;
    vtkRenderer* renderer = view_->renderer();
    renderer->ResetCamera(bounds);
    renderer->GetActiveCamera()->Zoom(0.85); // room for the title, legend and colour bars, as frameCamera()
    renderer->ResetCameraClippingRange();
    view_->update();
}

void DockWorkspace::showOutput(const verstak::RunOutput& output)
{
    // The scene goes to the tab's own 3D view (with picking and the toolbar); the figures
    // and tables to the results below it.
    verstak::RunOutput below = output;
    below.scenes.clear();
    results_->setOutput(below);
    if (!output.scenes.empty())
    {
        vtkNew<vtkCamera> camera;
        camera->DeepCopy(view_->renderer()->GetActiveCamera());
        view_->setScene(output.scenes.front());
        if (keepCamera_)
        {
            view_->renderer()->GetActiveCamera()->DeepCopy(camera);
            view_->renderer()->ResetCameraClippingRange();
            view_->update();
        }
        else
            frameWorkingArea();
        keepCamera_ = true;
    }
    details_->setResult(output.result);
    showVerdicts(output.result);
}

void DockWorkspace::showVerdicts(const Json& result)
{
    QStringList issues;
    for (const auto& issue : result.value("plausibility", Json::array()))
    {
        const QString subject = QString::fromStdString(issue.value("subject", std::string()));
        const QString cause = QString::fromStdString(issue.value("likely_cause", std::string()));
        issues << (subject.isEmpty() ? tr("Measured angles") : subject) + QStringLiteral(": ") +
                      QString::fromStdString(issue.value("problem", std::string())) +
                      (cause.isEmpty() ? QString() : QStringLiteral("\n    ") + tr("Likely cause: %1").arg(cause));
    }
    plausibility_->setVisible(!issues.isEmpty());
    plausibility_->setText(issues.isEmpty() ? QString()
                                            : tr("⚠ Implausible measurements — do not trust these points:\n%1")
                                                  .arg(issues.join(QLatin1Char('\n'))));
    const Json adjustment = result.value("adjustment", Json::object());
    if (adjustment.empty())
    {
        adjustmentSummary_->setText(result.value("points", Json::array()).empty() ? QString()
                                                                                 : tr("No adjustment: no point is measured "
                                                                                      "from two stations."));
        adjustmentSummary_->setStyleSheet(QString());
        return;
    }
    const Json test = adjustment.value("global_test", Json::object());
    const int redundancy = adjustment.value("redundancy", 0);
    QString text;
    if (redundancy <= 0 || !test.value("applicable", false))
        text = tr("Adjustment: no redundancy, nothing is checked.");
    else
        text = tr("Adjustment: σ̂0² = %1 (r = %2); global test %3 at α = %4 (χ² in [%5, %6]).")
                   .arg(QString::number(adjustment.value("sigma0_squared", 0.0), 'g', 3))
                   .arg(redundancy)
                   .arg(test.value("passed", false) ? tr("passed") : tr("FAILED"))
                   .arg(test.value("alpha", 0.05))
                   .arg(QString::number(test.value("chi2_low", 0.0), 'g', 4),
                        QString::number(test.value("chi2_high", 0.0), 'g', 4));
    const Json suspect = adjustment.value("suspect", Json());
    text += suspect.is_string() ? QStringLiteral(" ") + tr("Suspect (w-test): %1.").arg(QString::fromStdString(suspect.get<std::string>()))
                                : QStringLiteral(" ") + tr("No suspect observation (w-test).");
    const bool bad = suspect.is_string() || !test.value("passed", true);
    adjustmentSummary_->setStyleSheet(bad ? QStringLiteral("color: #b35c00; font-weight: bold;") : QString());
    adjustmentSummary_->setText(text);
}

QString DockWorkspace::plausibilityWarning() const
{
    return plausibility_->isVisible() ? plausibility_->text() : QString();
}

QString DockWorkspace::adjustmentSummary() const
{
    return adjustmentSummary_->text();
}
