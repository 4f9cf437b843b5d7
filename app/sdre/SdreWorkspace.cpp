#include "sdre/SdreWorkspace.h"

#include "MatrixEditor.h"
#include "ResultsView.h"
#include "shell/StudyFile.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>

namespace {

QStringList indexedNames(const QString& stem, int count)
{
    QStringList names;
    for (int i = 1; i <= count; ++i)
        names << stem + QString::number(i);
    return names;
}

QString controllerKey(int which)
{
    static const char* keys[] = {"sdre", "suboptimal", "lqr"};
    return QString::fromLatin1(keys[which]);
}

} // namespace

SdreWorkspace::SdreWorkspace(QWidget* parent) : Workspace("sdre", parent), results_(new ResultsView(this))
{
    setObjectName(QStringLiteral("SdreWorkspace"));
    setupLayout(buildEditor(), 400, results_, {430, 970});
}

QWidget* SdreWorkspace::buildEditor()
{
    auto* panel = new QWidget;
    auto* column = new QVBoxLayout(panel);

    column->addWidget(createExamplesBox(panel));
    column->addWidget(createStudyBox(panel));

    auto* plantBox = new QGroupBox(tr("Plant  dx/dt = f(x) + B(x)·u,  f(x) = A(x)·x"), panel);
    auto* plantForm = new QFormLayout(plantBox);
    states_ = new QSpinBox(plantBox);
    states_->setRange(1, 20);
    inputs_ = new QSpinBox(plantBox);
    inputs_->setRange(1, 10);
    f_ = new MatrixEditor(MatrixEditor::Shape::Vector, plantBox);
    A_ = new MatrixEditor(MatrixEditor::Shape::Matrix, plantBox);
    B_ = new MatrixEditor(MatrixEditor::Shape::Matrix, plantBox);
    f_->setToolTip(tr("Drift f(x): one expression per state in x1…xn (muparser syntax: sin, cos, sqrt, ^, a ? b : c)"));
    A_->setToolTip(tr("State-dependent coefficients A(x) with A(x)·x = f(x); must keep (A, B) controllable"));
    B_->setToolTip(tr("Input matrix B(x)"));
    plantForm->addRow(tr("States n"), states_);
    plantForm->addRow(tr("Inputs r"), inputs_);
    plantForm->addRow(tr("f(x)"), f_);
    plantForm->addRow(tr("A(x)"), A_);
    plantForm->addRow(tr("B(x)"), B_);
    column->addWidget(plantBox);

    auto* costBox = new QGroupBox(tr("Cost  J = ½∫(xᵀQx + uᵀRu) dt"), panel);
    auto* costForm = new QFormLayout(costBox);
    Q_ = new MatrixEditor(MatrixEditor::Shape::Matrix, costBox);
    R_ = new MatrixEditor(MatrixEditor::Shape::Matrix, costBox);
    costForm->addRow(tr("Q ≥ 0"), Q_);
    costForm->addRow(tr("R > 0"), R_);
    column->addWidget(costBox);

    auto* simBox = new QGroupBox(tr("Simulation"), panel);
    auto* simForm = new QFormLayout(simBox);
    x0_ = new MatrixEditor(MatrixEditor::Shape::Vector, simBox);
    horizon_ = new QDoubleSpinBox(simBox);
    horizon_->setObjectName(QStringLiteral("horizon"));
    horizon_->setRange(1e-3, 1e6);
    horizon_->setDecimals(3);
    horizon_->setSuffix(tr(" s"));
    samples_ = new QSpinBox(simBox);
    samples_->setRange(2, 1000000);
    method_ = new QComboBox(simBox);
    method_->addItem(tr("BDF (stiff)"), QStringLiteral("bdf"));
    method_->addItem(tr("Adams (non-stiff)"), QStringLiteral("adams"));
    rtolExponent_ = new QDoubleSpinBox(simBox);
    rtolExponent_->setRange(-14, -2);
    rtolExponent_->setDecimals(0);
    rtolExponent_->setPrefix(QStringLiteral("1e"));
    simForm->addRow(tr("x(0)"), x0_);
    simForm->addRow(tr("Horizon"), horizon_);
    simForm->addRow(tr("Samples"), samples_);
    simForm->addRow(tr("Integrator"), method_);
    simForm->addRow(tr("Relative tolerance"), rtolExponent_);
    column->addWidget(simBox);

    auto* ctrlBox = new QGroupBox(tr("Controllers"), panel);
    auto* ctrlForm = new QFormLayout(ctrlBox);
    useSdre_ = new QCheckBox(tr("Full SDRE"), ctrlBox);
    useSdre_->setToolTip(tr("The state-dependent Riccati equation is solved at every step"));
    useSuboptimal_ = new QCheckBox(tr("Suboptimal S0 + s(t)"), ctrlBox);
    useSuboptimal_->setToolTip(tr("The article's method: S0 from x(0), s(t) by the gradient law"));
    useLqr_ = new QCheckBox(tr("LQR at x = 0"), ctrlBox);
    useLqr_->setToolTip(tr("Constant-gain LQR on the linearisation at the origin"));
    gamma_ = new QDoubleSpinBox(ctrlBox);
    gamma_->setRange(1e-6, 1e6);
    gamma_->setDecimals(4);
    ctrlForm->addRow(useSdre_);
    ctrlForm->addRow(useSuboptimal_);
    ctrlForm->addRow(tr("   gradient gain γ"), gamma_);
    ctrlForm->addRow(useLqr_);
    column->addWidget(ctrlBox);

    column->addStretch(1);

    // Every editor change becomes one undoable study edit.
    connect(states_, &QSpinBox::valueChanged, this, [this] { dimensionsChanged(); });
    connect(inputs_, &QSpinBox::valueChanged, this, [this] { dimensionsChanged(); });
    for (auto [editor, what] : {std::pair{f_, tr("Edit f(x)")}, {A_, tr("Edit A(x)")}, {B_, tr("Edit B(x)")},
                                {Q_, tr("Edit Q")}, {R_, tr("Edit R")}, {x0_, tr("Edit x(0)")}})
        connect(editor, &MatrixEditor::edited, this, [this, what = what] { editorsChanged(what); });
    connect(horizon_, &QDoubleSpinBox::valueChanged, this, [this] { editorsChanged(tr("Change horizon")); });
    connect(samples_, &QSpinBox::valueChanged, this, [this] { editorsChanged(tr("Change samples")); });
    connect(method_, &QComboBox::currentIndexChanged, this, [this] { editorsChanged(tr("Change integrator")); });
    connect(rtolExponent_, &QDoubleSpinBox::valueChanged, this, [this] { editorsChanged(tr("Change tolerance")); });
    connect(gamma_, &QDoubleSpinBox::valueChanged, this, [this] { editorsChanged(tr("Change γ")); });
    for (QCheckBox* box : {useSdre_, useSuboptimal_, useLqr_})
        connect(box, &QCheckBox::toggled, this, [this] { editorsChanged(tr("Choose controllers")); });
    return panel;
}

verstak::Json SdreWorkspace::newStudy() const
{
    return verstak::Json::parse(R"({
      "verstak": 1, "domain": "sdre", "name": "New plant",
      "description": "A stable scalar plant to start from.",
      "plant": {"states": 1, "inputs": 1, "f": ["-x1 + x1^3"], "A": [["-1 + x1^2"]], "B": [["1"]]},
      "Q": [[1]], "R": [[1]], "x0": [0.5], "horizon_s": 10, "samples": 401,
      "controllers": ["sdre", "suboptimal", "lqr"], "suboptimal": {"gamma": 1},
      "integrator": {"method": "bdf", "rtol": 1e-8, "atol": 1e-10}})");
}

verstak::PlotView* SdreWorkspace::currentPlot() const
{
    return results_->currentPlot();
}

QList<QImage> SdreWorkspace::sceneImages() const
{
    return results_->sceneImages();
}

void SdreWorkspace::showStudy()
{
    const verstak::Json& s = study();
    showStudyHeader();
    updating_ = true;
    const verstak::Json plant = s.value("plant", verstak::Json::object());
    states_->setValue(plant.value("states", 1));
    inputs_->setValue(plant.value("inputs", 1));
    f_->setValue(plant.value("f", verstak::Json::array()));
    A_->setValue(plant.value("A", verstak::Json::array()));
    B_->setValue(plant.value("B", verstak::Json::array()));
    Q_->setValue(s.value("Q", verstak::Json::array()));
    R_->setValue(s.value("R", verstak::Json::array()));
    x0_->setValue(s.value("x0", verstak::Json::array()));
    const int n = states_->value();
    const int r = inputs_->value();
    const QStringList xs = indexedNames(QStringLiteral("x"), n);
    const QStringList us = indexedNames(QStringLiteral("u"), r);
    f_->setRowLabels(xs);
    f_->setColumnLabels({tr("dxᵢ/dt drift")});
    A_->setRowLabels(xs);
    A_->setColumnLabels(xs);
    B_->setRowLabels(xs);
    B_->setColumnLabels(us);
    Q_->setRowLabels(xs);
    Q_->setColumnLabels(xs);
    R_->setRowLabels(us);
    R_->setColumnLabels(us);
    x0_->setRowLabels(xs);
    x0_->setColumnLabels({tr("value")});
    horizon_->setValue(s.value("horizon_s", 10.0));
    samples_->setValue(s.value("samples", 401));
    const verstak::Json integrator = s.value("integrator", verstak::Json::object());
    method_->setCurrentIndex(integrator.value("method", std::string("bdf")) == "adams" ? 1 : 0);
    rtolExponent_->setValue(std::round(std::log10(integrator.value("rtol", 1e-8))));
    gamma_->setValue(s.value("suboptimal", verstak::Json::object()).value("gamma", 1.0));
    const verstak::Json controllers = s.value("controllers", verstak::Json::array());
    auto has = [&](const char* key) { return std::find(controllers.begin(), controllers.end(), key) != controllers.end(); };
    useSdre_->setChecked(has("sdre"));
    useSuboptimal_->setChecked(has("suboptimal"));
    useLqr_->setChecked(has("lqr"));
    updating_ = false;
    updateValidation();
}

verstak::Json SdreWorkspace::studyFromEditors() const
{
    verstak::Json s = study(); // keep fields this editor does not show (and the Study group's)
    s["plant"]["states"] = states_->value();
    s["plant"]["inputs"] = inputs_->value();
    s["plant"]["f"] = f_->value();
    s["plant"]["A"] = A_->value();
    s["plant"]["B"] = B_->value();
    s["Q"] = Q_->value();
    s["R"] = R_->value();
    s["x0"] = x0_->value();
    s["horizon_s"] = horizon_->value();
    s["samples"] = samples_->value();
    s["integrator"]["method"] = method_->currentData().toString().toStdString();
    s["integrator"]["rtol"] = std::pow(10.0, rtolExponent_->value());
    if (!s["integrator"].contains("atol"))
        s["integrator"]["atol"] = 1e-10;
    s["suboptimal"]["gamma"] = gamma_->value();
    verstak::Json controllers = verstak::Json::array();
    const QCheckBox* boxes[] = {useSdre_, useSuboptimal_, useLqr_};
    for (int i = 0; i < 3; ++i)
        if (boxes[i]->isChecked())
            controllers.push_back(controllerKey(i).toStdString());
    s["controllers"] = controllers;
    return s;
}

void SdreWorkspace::editorsChanged(const QString& description)
{
    if (updating_)
        return;
    commitStudy(studyFromEditors(), description);
}

void SdreWorkspace::dimensionsChanged()
{
    if (updating_)
        return;
    const int n = states_->value();
    const int r = inputs_->value();
    const int oldN = Q_->rowCount();
    updating_ = true;
    f_->resizeTo(n, 1);
    A_->resizeTo(n, n);
    B_->resizeTo(n, r);
    Q_->resizeTo(n, n);
    R_->resizeTo(r, r);
    x0_->resizeTo(n, 1);
    // New states and inputs get unit weights so the cost stays well posed.
    for (int i = oldN; i < n; ++i)
        Q_->item(i, i)->setText(QStringLiteral("1"));
    for (int i = 0; i < r; ++i)
        if (R_->item(i, i)->text() == QLatin1String("0"))
            R_->item(i, i)->setText(QStringLiteral("1"));
    updating_ = false;
    commitStudy(studyFromEditors(), tr("Change dimensions"));
}

void SdreWorkspace::showOutput(const verstak::RunOutput& output)
{
    results_->setOutput(output);
}
