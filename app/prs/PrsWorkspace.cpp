#include "prs/PrsWorkspace.h"

#include "CoreText.h"
#include "HeatMapView.h"
#include "PlotView.h"
#include "ReportWriter.h"
#include "ResultsView.h"
#include "SceneRenderer.h"
#include "VtkView.h"
#include "common/error.h"
#include "prs/PrsEditor.h"
#include "prs/geometry.h"
#include "prs/scene.h"
#include "prs/study.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QGroupBox>
#include <QGridLayout>
#include <QLabel>
#include <QScrollArea>
#include <QSplitter>
#include <QTabWidget>
#include <QToolBar>
#include <QVBoxLayout>

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <cmath>
#include <numbers>

using verstak::Json;

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

/// Figure ids shown in the tab's own views (everything is also in "All results").
const char* const kFigureIds[] = {"axial_section", "thread_loads",  "roller_loads", "force_displacement",
                                  "stiffness",     "mc_stiffness",  "mc_backlash",  "mc_peak_load",
                                  "mc_roller_share", "convergence"};

/// Loads of one pair, [roller][turn], left and right flanks added.
verstak::HeatMapView::Data loadMap(const Json& atLoad, const std::string& part, const QString& title)
{
    verstak::HeatMapView::Data d;
    d.title = title;
    d.columnAxis = PrsWorkspace::tr("thread turn from the loaded end");
    d.rowAxis = PrsWorkspace::tr("roller");
    d.unit = PrsWorkspace::tr("N");
    const Json& left = atLoad["thread_loads_N"][part + "_left"];
    const Json& right = atLoad["thread_loads_N"][part + "_right"];
    for (std::size_t i = 0; i < left.size(); ++i)
    {
        d.rows << QString::number(i + 1);
        for (std::size_t j = 0; j < left[i].size(); ++j)
            d.values.push_back(left[i][j].get<double>() + right[i][j].get<double>());
    }
    if (!left.empty())
        for (std::size_t j = 0; j < left[0].size(); ++j)
            d.columns << QString::number(j + 1);
    return d;
}

} // namespace

PrsWorkspace::PrsWorkspace(QWidget* parent) : Workspace("prs", parent), editor_(new PrsEditor(this))
{
    setObjectName(QStringLiteral("PrsWorkspace"));
    auto* panel = new QWidget(this);
    auto* column = new QVBoxLayout(panel);
    column->addWidget(createExamplesBox(panel));
    column->addWidget(createStudyBox(panel));
    column->addWidget(editor_);
    column->addStretch(1);
    QWidget* results = buildResults();
    setupLayout(panel, 430, results, {460, 1100});
    showRunFailures();
    connect(editor_, &PrsEditor::edited, this, &PrsWorkspace::studyEdited);
}

QWidget* PrsWorkspace::buildResults()
{
    tabs_ = new QTabWidget(this);
    auto plot = [this](const char* id) {
        auto* view = new verstak::PlotView(this);
        view->setObjectName(QString::fromLatin1(id));
        plots_ << view;
        return view;
    };

    auto* threeD = new QWidget(tabs_);
    auto* threeDLayout = new QVBoxLayout(threeD);
    toolBar_ = new QToolBar(threeD);
    section_ = new QComboBox(toolBar_);
    section_->addItem(tr("No section"));
    section_->addItem(tr("Nut cut open"));
    section_->addItem(tr("Section in the plane of the axes"));
    section_->setCurrentIndex(1);
    section_->setToolTip(tr("Section planes cut the thread surfaces to show the contacts inside"));
    toolBar_->addWidget(section_);
    showScrew_ = new QCheckBox(tr("Screw"), toolBar_);
    showRollers_ = new QCheckBox(tr("Rollers"), toolBar_);
    showNut_ = new QCheckBox(tr("Nut"), toolBar_);
    for (QCheckBox* box : {showScrew_, showRollers_, showNut_})
    {
        box->setChecked(true);
        toolBar_->addWidget(box);
        connect(box, &QCheckBox::toggled, this, [this] {
            keepCamera_ = true;
            updateScene();
        });
    }
    connect(section_, &QComboBox::currentIndexChanged, this, [this] {
        keepCamera_ = true;
        updateScene();
    });
    view_ = new VtkView(threeD);
    view_->setMinimumSize(500, 380);
    toolBar_->addSeparator();
    toolBar_->addActions(view_->viewActions());
    picked_ = new QLabel(tr("Click a contact point to see its load and pressure."), threeD);
    picked_->setObjectName(QStringLiteral("prsPicked"));
    connect(view_, &VtkView::pointPicked, picked_, [this](const QString& label) { picked_->setText(label); });
    threeDLayout->addWidget(toolBar_);
    threeDLayout->addWidget(view_, 1);
    threeDLayout->addWidget(picked_);
    tabs_->addTab(threeD, tr("3D threads"));

    tabs_->addTab(plot("axial_section"), tr("Axial section"));

    auto* loads = new QSplitter(Qt::Vertical, tabs_);
    screwMap_ = new verstak::HeatMapView(loads);
    screwMap_->setObjectName(QStringLiteral("screwLoadMap"));
    nutMap_ = new verstak::HeatMapView(loads);
    nutMap_->setObjectName(QStringLiteral("nutLoadMap"));
    auto* loadPlots = new QSplitter(Qt::Horizontal, loads);
    loadPlots->addWidget(plot("thread_loads"));
    loadPlots->addWidget(plot("roller_loads"));
    loads->addWidget(screwMap_);
    loads->addWidget(nutMap_);
    loads->addWidget(loadPlots);
    // Five rows of a heat map read well in a fifth of the page each; the plots below (one
    // line per roller and side, with their legend) get the rest, and any extra height. The
    // sizes are proportions: QSplitter scales them to the page when it is first laid out.
    loads->setChildrenCollapsible(false);
    loads->setSizes({240, 240, 520});
    loads->setStretchFactor(0, 0);
    loads->setStretchFactor(1, 0);
    loads->setStretchFactor(2, 1);
    loadPlots->setChildrenCollapsible(false);
    loadPlots->setSizes({1, 1}); // halves: both titles fit at the tab's usual width
    loadPlots->setStretchFactor(0, 1);
    loadPlots->setStretchFactor(1, 1);
    tabs_->addTab(loads, tr("Loads"));

    auto* stiffness = new QSplitter(Qt::Horizontal, tabs_);
    stiffness->addWidget(plot("force_displacement"));
    stiffness->addWidget(plot("stiffness"));
    tabs_->addTab(stiffness, tr("Stiffness"));

    auto* mc = new QWidget(tabs_);
    auto* grid = new QGridLayout(mc);
    grid->addWidget(plot("mc_stiffness"), 0, 0);
    grid->addWidget(plot("mc_backlash"), 0, 1);
    grid->addWidget(plot("mc_peak_load"), 1, 0);
    grid->addWidget(plot("mc_roller_share"), 1, 1);
    tabs_->addTab(mc, tr("Monte Carlo"));

    tabs_->addTab(plot("convergence"), tr("Convergence"));
    results_ = new ResultsView(tabs_);
    tabs_->addTab(results_, tr("All results"));
    return tabs_;
}

Json PrsWorkspace::newStudy() const
{
    QFile file(QStringLiteral(":/studies/prs/standard_published.json"));
    if (!file.open(QIODevice::ReadOnly))
        return Json::object();
    Json study = Json::parse(file.readAll().toStdString());
    study["name"] = "New roller screw";
    return study;
}

verstak::PlotView* PrsWorkspace::plot(const QString& figureId) const
{
    for (verstak::PlotView* view : plots_)
        if (view->objectName() == figureId)
            return view;
    return nullptr;
}

verstak::PlotView* PrsWorkspace::currentPlot() const
{
    QWidget* page = tabs_->currentWidget();
    if (page == results_)
        return results_->currentPlot();
    for (verstak::PlotView* view : plots_)
        if (page && (view == page || page->isAncestorOf(view)) && (view->hasFocus() || view->isAncestorOf(focusWidget())))
            return view;
    for (verstak::PlotView* view : plots_)
        if (page && (view == page || page->isAncestorOf(view)))
            return view;
    return nullptr;
}

void PrsWorkspace::showStudy()
{
    showStudyHeader();
    editor_->showStudy(study());
    updateValidation();
    markValidation();
}

void PrsWorkspace::studyEdited(const Json& edited, const QString& description)
{
    commitStudy(edited, description);
    updateValidation();
    markValidation();
}

void PrsWorkspace::markValidation()
{
    try
    {
        const verstak::prs::Study s = verstak::prs::parseStudy(study(), source().toStdString());
        editor_->markInvalid({}, {});
        using namespace verstak::prs;
        editor_->setDerived(
            tr("Centre distance %1 mm; lead angles screw %2°, roller %3°, nut %4°; nut travel %5 mm per screw turn; "
               "%6 turns per roller and side.")
                .arg(centreDistance(s), 0, 'g', 6)
                .arg(leadAngle(s.screw, s.pitch) / kDegree, 0, 'f', 3)
                .arg(leadAngle(s.rollers, s.pitch) / kDegree, 0, 'f', 3)
                .arg(leadAngle(s.nut, s.pitch) / kDegree, 0, 'f', 3)
                .arg(kinematicLead(s), 0, 'g', 6)
                .arg(engagedTurns(s)));
    }
    catch (const verstak::InputError& e)
    {
        // where() is "source: field.path" or "field.path".
        std::string where = e.where();
        const std::string prefix = source().toStdString() + ": ";
        if (!source().isEmpty() && where.rfind(prefix, 0) == 0)
            where = where.substr(prefix.size());
        editor_->markInvalid(where, QString::fromStdString(e.problem()));
        editor_->setDerived(tr("Invalid: %1").arg(QString::fromStdString(e.what())));
    }
    catch (const std::exception& e)
    {
        editor_->setDerived(tr("Invalid: %1").arg(QString::fromStdString(e.what())));
    }
}

verstak::Scene3D PrsWorkspace::shownScene() const
{
    if (!hasOutput() || lastOutput().scenes.empty())
        return {};
    verstak::Scene3D scene = lastOutput().scenes.front();
    if (scene.meshes.size() < 3)
        return scene;
    // Meshes: screw, the rollers, nut (core/prs/scene.h); the first two sections of every
    // mesh are its flat ends, the nut's third its opening.
    verstak::Mesh3D& nut = scene.meshes.back();
    nut.sections.resize(std::min<std::size_t>(nut.sections.size(), 2));
    const int mode = section_->currentIndex();
    if (mode == 1)
        nut.sections.push_back(verstak::prs::nutOpeningSection());
    if (mode == 2)
        for (auto& mesh : scene.meshes)
            mesh.sections.push_back(verstak::prs::axesPlaneSection());
    std::vector<verstak::Mesh3D> kept;
    for (std::size_t k = 0; k < scene.meshes.size(); ++k)
    {
        const bool isScrew = k == 0, isNut = k + 1 == scene.meshes.size();
        if ((isScrew && showScrew_->isChecked()) || (isNut && showNut_->isChecked()) ||
            (!isScrew && !isNut && showRollers_->isChecked()))
            kept.push_back(scene.meshes[k]);
    }
    // The colour bar rides on the first mesh; keep it if that one is hidden.
    if (!kept.empty() && kept.front().valueTitle.empty())
        kept.front().valueTitle = scene.meshes.front().valueTitle;
    scene.meshes = std::move(kept);
    return scene;
}

void PrsWorkspace::setSection(int mode)
{
    section_->setCurrentIndex(mode);
}

void PrsWorkspace::updateScene()
{
    if (!hasOutput())
        return;
    vtkNew<vtkCamera> saved;
    saved->DeepCopy(view_->renderer()->GetActiveCamera());
    view_->setScene(shownScene());
    if (keepCamera_)
        view_->renderer()->GetActiveCamera()->DeepCopy(saved);
    keepCamera_ = false;
    view_->requestRender();
}

void PrsWorkspace::showOutput(const verstak::RunOutput& output)
{
    for (verstak::PlotView* view : plots_)
    {
        const std::string id = view->objectName().toStdString();
        bool shown = false;
        for (const auto& figure : output.figures)
            if (figure.id == id)
            {
                view->setFigure(figure);
                shown = true;
            }
        if (!shown)
            view->clear();
    }
    const Json& atLoad = output.result["at_load"];
    screwMap_->setData(loadMap(atLoad, "screw", tr("Axial load per thread contact, screw–roller")));
    nutMap_->setData(loadMap(atLoad, "nut", tr("Axial load per thread contact, nut–roller")));
    picked_->setText(tr("Click a contact point to see its load and pressure."));
    keepCamera_ = false;
    updateScene();
    verstak::RunOutput rest = output;
    rest.scenes.clear(); // the 3D view has its own tab
    results_->setOutput(rest);
}

QList<QImage> PrsWorkspace::sceneImages() const
{
    QString error;
    const QImage image = renderSceneToImage(shownScene(), QSize(1000, 760), &error, 2.0);
    return image.isNull() ? QList<QImage>() : QList<QImage>{image};
}

bool PrsWorkspace::writeReport(const QString& path, QString* error)
{
    if (!hasOutput())
    {
        if (error)
            *error = tr("Run the study first: the report shows the results of the last run.");
        return false;
    }
    const verstak::RunOutput& run = lastOutput();
    verstak::ReportWriter report;
    report.setTitle(QString::fromStdString(run.title));
    report.addParameters(run.parameters);
    report.addSection(tr("Figures"));
    for (const QImage& image : sceneImages())
        report.addImage(image, verstak::coreText(run.scenes.front().title));
    report.addImage(screwMap_->renderImage({900, 300}, 2.0), screwMap_->data().title);
    report.addImage(nutMap_->renderImage({900, 300}, 2.0), nutMap_->data().title);
    for (const auto& figure : run.figures)
        report.addFigure(figure);
    report.addSection(tr("Results"));
    for (const auto& table : run.tables)
        if (table.inReport)
            report.addTable(table);
    return report.write(path, error);
}
