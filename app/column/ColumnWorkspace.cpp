#include "column/ColumnWorkspace.h"

#include "AlarmList.h"
#include "FigureExport.h"
#include "Historian.h"
#include "HistorianJournals.h"
#include "LiveSession.h"
#include "PidScene.h"
#include "ReportWriter.h"
#include "ResultsView.h"
#include "TableWidgets.h"
#include "TaskRunner.h"
#include "TrendView.h"
#include "column/ColumnPid.h"
#include "column/Faceplate.h"
#include "column/FuzzyTermsEditor.h"
#include "column/SchemeComparison.h"
#include "column/tags.h"
#include "shell/StudyFile.h"

#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

using namespace verstak::column;

namespace {

using verstak::archiveClock;
using verstak::cellNumber;
using verstak::cellText;
using verstak::makeTable;
using verstak::setRow;
using verstak::tableOf;

QString number(double value, int digits = 5) { return verstak::shortNumber(value, digits); }

const char* kindName(Disturbance::Kind kind)
{
    switch (kind) {
    case Disturbance::Kind::Step: return "step";
    case Disturbance::Kind::Ramp: return "ramp";
    case Disturbance::Kind::Sine: return "sine";
    case Disturbance::Kind::Noise: return "noise";
    case Disturbance::Kind::Table: return "table";
    }
    return "step";
}

// The trend charts of one stage: title and the tags of its pens ("#" = stage number).
struct TrendGroup
{
    const char* title;
    const char* unit;
    std::vector<const char*> tags;
};
const TrendGroup kTrendGroups[] = {
    {QT_TRANSLATE_NOOP("ColumnWorkspace", "Flows"), "kmol/h", {"FT-#01", "FT-#03", "FT-#04", "FT-#07"}},
    {QT_TRANSLATE_NOOP("ColumnWorkspace", "Distillate Xd"), "mol/mol", {"AT-#05", "XI-#05"}},
    {QT_TRANSLATE_NOOP("ColumnWorkspace", "Bottoms Xw"), "mol/mol", {"AT-#06", "XI-#06"}},
    {QT_TRANSLATE_NOOP("ColumnWorkspace", "Steam pressure"), "MPa", {"PT-#01", "PC-#01.SP"}},
    {QT_TRANSLATE_NOOP("ColumnWorkspace", "Levels"), "%", {"LT-#01", "LT-#03"}},
};

} // namespace

// ---- construction ------------------------------------------------------------------------

ColumnWorkspace::ColumnWorkspace(QWidget* parent)
    : LiveWorkspace("column", parent)
{
    setObjectName(QStringLiteral("ColumnWorkspace"));
    auto* splitter = new QSplitter(Qt::Horizontal, this);

    // Left: editor and run controls.
    auto* left = new QWidget(splitter);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea(left);
    scroll->setWidgetResizable(true);
    scroll->setWidget(buildEditor());
    scroll->setMinimumWidth(380);
    leftLayout->addWidget(scroll, 1);
    leftLayout->addWidget(validation_);
    leftLayout->addWidget(buildLiveControls());
    leftLayout->addWidget(new TaskProgressPanel(taskRunner(), left));
    splitter->addWidget(left);

    // Centre: P&ID over the tabs of trends, alarms, journals, accounting, comparison.
    auto* centre = new QSplitter(Qt::Vertical, splitter);
    auto* pidHost = new QWidget(centre);
    auto* pidLayout = new QVBoxLayout(pidHost);
    pidLayout->setContentsMargins(0, 0, 0, 0);
    pidLayout->setSpacing(2);
    pidStatus_ = new QLabel(tr("Load a study: its P&ID appears here."), pidHost);
    pidStatus_->setObjectName(QStringLiteral("pidStatus"));
    pidLayout->addWidget(pidStatus_);
    pid_ = new verstak::PidScene(pidHost);
    pidLayout->addWidget(pid_, 1);
    centre->addWidget(pidHost);
    bottomTabs_ = new QTabWidget(centre);
    for (int stage = 0; stage < 2; ++stage) {
        auto* page = new QWidget(bottomTabs_);
        new QGridLayout(page);
        bottomTabs_->addTab(page, tr("Trends, stage %1").arg(stage + 1));
    }
    bottomTabs_->addTab(alarmList(), alarmList()->title());
    connect(alarmList(), &verstak::AlarmList::countChanged, this,
            [this] { bottomTabs_->setTabText(bottomTabs_->indexOf(alarmList()), alarmList()->title()); });
    QWidget* journals = this->journals();
    bottomTabs_->addTab(journals, tr("Journals"));
    // The journals are queries: run them when the user looks at them.
    connect(bottomTabs_, &QTabWidget::currentChanged, this, [this, journals](int index) {
        if (bottomTabs_->widget(index) == journals)
            refreshJournals();
    });
    auto* accountingPage = new QWidget(bottomTabs_);
    auto* accountingLayout = new QVBoxLayout(accountingPage);
    accounting_ = makeTable(accountingPage, {tr("Product"), tr("Produced, t"), tr("Mean purity"), tr("Purity now"),
                                             tr("Steam, t"), tr("Steam per tonne"), tr("Out of spec, h")});
    balance_ = new QLabel(accountingPage);
    accountingLayout->addWidget(accounting_);
    accountingLayout->addWidget(balance_);
    bottomTabs_->addTab(accountingPage, tr("Accounting"));
    comparison_ = new SchemeComparison(bottomTabs_);
    bottomTabs_->addTab(comparison_, tr("Scheme comparison"));
    results_ = new ResultsView(bottomTabs_);
    bottomTabs_->addTab(results_, tr("Comparison figures"));
    centre->addWidget(bottomTabs_);
    centre->setStretchFactor(0, 3);
    centre->setStretchFactor(1, 2);
    centre->setSizes({520, 380});
    splitter->addWidget(centre);

    faceplate_ = new Faceplate(splitter);
    faceplate_->setMinimumWidth(300);
    faceplate_->trend()->setHistoryProvider(historyProvider());
    splitter->addWidget(faceplate_);
    splitter->setStretchFactor(0, 0);
    splitter->setStretchFactor(1, 1);
    splitter->setStretchFactor(2, 0);
    splitter->setSizes({440, 860, 330});
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(splitter);

    connect(pid_, &verstak::PidScene::clicked, this, [this](const QString& tag) {
        faceplate_->showInstrument(tag, pidTags(), pidFrame().loops);
        faceplate_->update(pidFrame(), pidTags());
        // Its trend starts with the last hour from the archive.
        verstak::TrendView* trend = faceplate_->trend();
        if (pidLive_ && historian()->isOpen() && trend->penCount() > 0) {
            historian()->flush();
            for (int pen = 0; pen < trend->penCount(); ++pen)
                for (const QPointF& p : historian()->samples(trend->pen(pen).tag, frame_.time_s - trend->timeWindow(), frame_.time_s, 2000))
                    trend->append(pen, p.x(), p.y());
            trend->flushPending();
        }
    });
    connect(faceplate_, &Faceplate::command, this, &ColumnWorkspace::postCommand);
    previewDelay_ = new QTimer(this);
    previewDelay_->setSingleShot(true);
    previewDelay_->setInterval(300);
    connect(previewDelay_, &QTimer::timeout, this, [this] {
        whenShown([this] {
            Study study;
            if (!isLive() && currentStudy(study, nullptr))
                startDesignPreview(study);
        });
    });
    connect(taskRunner(), &TaskRunner::started, this, [this] { compare_->setEnabled(false); });
    connect(taskRunner(), &TaskRunner::finished, this, [this] { compare_->setEnabled(true); });
    connect(taskRunner(), &TaskRunner::failed, this, [this](const QString& error) {
        validation_->setStyleSheet(QStringLiteral("color: #b00020;"));
        validation_->setText(tr("The comparison failed: %1").arg(error));
    });
}

ColumnWorkspace::~ColumnWorkspace()
{
    stopLive();
    previewDelay_->stop();
    retireDesignPreview();
    for (const QPointer<QThread>& thread : retiredPreviews_)
        if (thread)
            thread->wait();
}

verstak::Json ColumnWorkspace::newStudy() const
{
    const QStringList examples = exampleStudies();
    if (!examples.isEmpty()) {
        verstak::Json study = studyfile::read(examples.first());
        study["name"] = tr("New column study").toStdString();
        return study;
    }
    Study study;
    study.name = tr("New column study").toStdString();
    study.columns.resize(2);
    study.fuzzy.rules = defaultFuzzyRules();
    return toJson(study);
}

verstak::PlotView* ColumnWorkspace::currentPlot() const
{
    if (bottomTabs_->currentWidget() == results_)
        return results_->currentPlot();
    for (verstak::TrendView* trend : trends_)
        if (trend->isVisible() && trend->hasFocus())
            return trend;
    for (verstak::TrendView* trend : trends_)
        if (trend->isVisible())
            return trend;
    return faceplate_->trend();
}

// ---- study editor ------------------------------------------------------------------------

bool ColumnWorkspace::currentStudy(Study& study, QString* error) const
{
    try {
        study = parseStudy(this->study(), source().toStdString());
        return true;
    } catch (const std::exception& e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return false;
    }
}

bool ColumnWorkspace::commitEdited(const Study& edited, const QString& description)
{
    return commitEditedJson(toJson(edited), description);
}

void ColumnWorkspace::commitEdit(const verstak::Json& edited, const QString& description)
{
    if (!updating_)
        commitEditedJson(edited, description);
}

bool ColumnWorkspace::commitEditedJson(const verstak::Json& json, const QString& description)
{
    try {
        validateStudy(json, source()); // the column domain's validator is parseStudy
    } catch (const std::exception& e) {
        validation_->setStyleSheet(QStringLiteral("color: #b00020;"));
        validation_->setText(QString::fromStdString(e.what()));
        showStudy(); // the editors go back to the valid study
        validation_->setText(QString::fromStdString(e.what()));
        return false;
    }
    validation_->setStyleSheet(QString());
    validation_->setText(tr("Study valid."));
    commitStudy(json, description);
    return true;
}

QWidget* ColumnWorkspace::buildEditor()
{
    auto* panel = new QWidget;
    auto* column = new QVBoxLayout(panel);
    column->addWidget(createExamplesBox(panel));
    column->addWidget(createStudyBox(panel));
    validation_ = new QLabel(this);
    validation_->setObjectName(QStringLiteral("validation"));
    validation_->setWordWrap(true);
    validation_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    // A number field bound to one member of the typed study.
    auto numberField = [this](QFormLayout* form, const QString& label, int decimals, double low, double high,
                              std::function<double&(Study&)> member, const QString& suffix = {}) {
        auto* box = new QDoubleSpinBox(form->parentWidget());
        box->setRange(low, high);
        box->setDecimals(decimals);
        box->setKeyboardTracking(false);
        box->setObjectName(label);
        if (!suffix.isEmpty())
            box->setSuffix(QLatin1Char(' ') + suffix);
        form->addRow(label, box);
        refreshers_.append([box, member](const Study& s) {
            const QSignalBlocker block(box);
            Study copy = s;
            box->setValue(member(copy));
        });
        connect(box, &QDoubleSpinBox::valueChanged, this, [this, member, label](double value) {
            Study edited;
            if (updating_ || !currentStudy(edited, nullptr))
                return;
            if (member(edited) == value)
                return;
            member(edited) = value;
            commitEdited(edited, tr("Set %1").arg(label));
        });
    };

    auto* tabs = new QTabWidget(panel);
    // Scenario.
    auto* scenarioPage = new QWidget(tabs);
    auto* scenarioLayout = new QVBoxLayout(scenarioPage);
    auto* formHost = new QWidget(scenarioPage);
    auto* scenarioForm = new QFormLayout(formHost);
    scenarioForm->setContentsMargins(0, 0, 0, 0);
    scenarioLayout->addWidget(formHost);
    numberField(scenarioForm, tr("Duration"), 0, 60, 1e7, [](Study& s) -> double& { return s.scenario.duration_s; }, tr("s"));
    numberField(scenarioForm, tr("Feed flow"), 3, 0.001, 1e4, [](Study& s) -> double& { return s.scenario.feed_kmol_h; }, tr("kmol/h"));
    numberField(scenarioForm, tr("Feed MEA"), 4, 0, 1, [](Study& s) -> double& { return s.scenario.feed[0]; }, tr("mol/mol"));
    numberField(scenarioForm, tr("Feed DEA"), 4, 0, 1, [](Study& s) -> double& { return s.scenario.feed[1]; }, tr("mol/mol"));
    for (int stage = 0; stage < 2; ++stage) {
        auto* targets = new QGroupBox(tr("Stage %1 targets").arg(stage + 1), scenarioPage);
        auto* form = new QFormLayout(targets);
        numberField(form, tr("Xd target (stage %1)").arg(stage + 1), 5, 0, 1,
                    [stage](Study& s) -> double& { return s.columns[std::size_t(stage)].xdTarget; });
        numberField(form, tr("Xw target (stage %1)").arg(stage + 1), 5, 0, 1,
                    [stage](Study& s) -> double& { return s.columns[std::size_t(stage)].xwTarget; });
        numberField(form, tr("Reflux ratio α (stage %1)").arg(stage + 1), 3, 0.01, 100,
                    [stage](Study& s) -> double& { return s.columns[std::size_t(stage)].refluxRatio; });
        scenarioLayout->addWidget(targets);
    }
    auto* disturbanceBox = new QGroupBox(tr("Disturbances of the stage 1 feed"), scenarioPage);
    auto* disturbanceLayout = new QVBoxLayout(disturbanceBox);
    disturbances_ = makeTable(disturbanceBox, {tr("Signal"), tr("Kind"), tr("Start, s"), tr("End, s"), tr("Amplitude"), tr("Period, s")});
    disturbances_->setMinimumHeight(150);
    disturbances_->setToolTip(tr("Signal: F, x_MEA or x_DEA; kind: step, ramp, sine, noise (scripted tables are kept as they are)"));
    disturbanceLayout->addWidget(disturbances_);
    auto* disturbanceButtons = new QHBoxLayout;
    auto* addDisturbance = new QPushButton(tr("Add"), disturbanceBox);
    auto* removeDisturbance = new QPushButton(tr("Remove"), disturbanceBox);
    disturbanceButtons->addWidget(addDisturbance);
    disturbanceButtons->addWidget(removeDisturbance);
    disturbanceButtons->addStretch(1);
    disturbanceLayout->addLayout(disturbanceButtons);
    scenarioLayout->addWidget(disturbanceBox);
    scenarioLayout->addStretch(1);
    tabs->addTab(scenarioPage, tr("Scenario"));

    auto readDisturbances = [this](Study& edited) {
        std::vector<Disturbance> list;
        for (int row = 0; row < disturbances_->rowCount(); ++row) {
            const QString kind = cellText(disturbances_, row, 1).toLower();
            if (kind == QLatin1String("table")) {
                // Scripted tables are not edited here: keep the original by position.
                const std::size_t original = std::size_t(disturbances_->item(row, 0)->data(Qt::UserRole).toInt());
                Study current;
                if (currentStudy(current, nullptr) && original < current.scenario.disturbances.size())
                    list.push_back(current.scenario.disturbances[original]);
                continue;
            }
            Disturbance d;
            d.signal = cellText(disturbances_, row, 0).toStdString();
            d.kind = kind == QLatin1String("ramp")    ? Disturbance::Kind::Ramp
                     : kind == QLatin1String("sine")  ? Disturbance::Kind::Sine
                     : kind == QLatin1String("noise") ? Disturbance::Kind::Noise
                                                      : Disturbance::Kind::Step;
            d.start_s = cellNumber(disturbances_, row, 2);
            d.end_s = cellNumber(disturbances_, row, 3);
            d.amplitude = cellNumber(disturbances_, row, 4);
            const double period = cellNumber(disturbances_, row, 5);
            if (std::isfinite(period))
                d.period_s = period;
            // An empty or unreadable start or amplitude stays NaN: the validator refuses it
            // naming the row, rather than a silent 0.
            list.push_back(d);
        }
        edited.scenario.disturbances = list;
    };
    connect(disturbances_, &QTableWidget::itemChanged, this, [this, readDisturbances] {
        Study edited;
        if (updating_ || !currentStudy(edited, nullptr))
            return;
        readDisturbances(edited);
        QMetaObject::invokeMethod(this, [this, edited] { commitEdited(edited, tr("Edit disturbance")); }, Qt::QueuedConnection);
    });
    connect(addDisturbance, &QPushButton::clicked, this, [this] {
        Study edited;
        if (!currentStudy(edited, nullptr))
            return;
        Disturbance d;
        d.signal = "F";
        d.kind = Disturbance::Kind::Step;
        d.start_s = 3600;
        d.amplitude = 0.1 * edited.scenario.feed_kmol_h;
        edited.scenario.disturbances.push_back(d);
        commitEdited(edited, tr("Add disturbance"));
    });
    connect(removeDisturbance, &QPushButton::clicked, this, [this] {
        Study edited;
        const int row = disturbances_->currentRow();
        if (row < 0 || !currentStudy(edited, nullptr) || std::size_t(row) >= edited.scenario.disturbances.size())
            return;
        edited.scenario.disturbances.erase(edited.scenario.disturbances.begin() + row);
        commitEdited(edited, tr("Remove disturbance"));
    });

    // Regulation limits.
    auto* limitsPage = new QWidget(tabs);
    auto* limitsLayout = new QVBoxLayout(limitsPage);
    // Wrapped: one unbroken line made the whole editor wider than its panel.
    auto* limitsHint = new QLabel(tr("Regulation band per tag (empty = open side); outside it is a violation and an alarm."), limitsPage);
    limitsHint->setWordWrap(true);
    limitsLayout->addWidget(limitsHint);
    limits_ = makeTable(limitsPage, {tr("Tag"), tr("Low"), tr("High")});
    limitsLayout->addWidget(limits_, 1);
    auto* limitButtons = new QHBoxLayout;
    auto* addLimit = new QPushButton(tr("Add"), limitsPage);
    auto* removeLimit = new QPushButton(tr("Remove"), limitsPage);
    limitButtons->addWidget(addLimit);
    limitButtons->addWidget(removeLimit);
    limitButtons->addStretch(1);
    limitsLayout->addLayout(limitButtons);
    tabs->addTab(limitsPage, tr("Limits"));
    auto readLimits = [this](Study& edited) {
        edited.limits.clear();
        for (int row = 0; row < limits_->rowCount(); ++row) {
            const QString tag = cellText(limits_, row, 0);
            if (!tag.isEmpty())
                edited.limits[tag.toStdString()] = {cellNumber(limits_, row, 1), cellNumber(limits_, row, 2)};
        }
    };
    connect(limits_, &QTableWidget::itemChanged, this, [this, readLimits] {
        Study edited;
        if (updating_ || !currentStudy(edited, nullptr))
            return;
        readLimits(edited);
        QMetaObject::invokeMethod(this, [this, edited] { commitEdited(edited, tr("Edit limit")); }, Qt::QueuedConnection);
    });
    connect(addLimit, &QPushButton::clicked, this, [this] {
        const QSignalBlocker block(limits_);
        limits_->insertRow(limits_->rowCount());
        limits_->setCurrentCell(limits_->rowCount() - 1, 0);
        limits_->editItem(limits_->item(limits_->rowCount() - 1, 0));
    });
    connect(removeLimit, &QPushButton::clicked, this, [this, readLimits] {
        Study edited;
        if (limits_->currentRow() < 0 || !currentStudy(edited, nullptr))
            return;
        limits_->removeRow(limits_->currentRow());
        readLimits(edited);
        commitEdited(edited, tr("Remove limit"));
    });

    // Fuzzy regulator P4.
    auto* fuzzyPage = new QWidget(tabs);
    auto* fuzzyLayout = new QVBoxLayout(fuzzyPage);
    fuzzyLayout->addWidget(new QLabel(tr("P4 rule base (fuzzylite syntax, one rule per line). Inputs Xd, Xw: low, ok, high; "
                                         "output dD: decrease_much, decrease, hold, increase, increase_much."),
                                      fuzzyPage));
    fuzzyLayout->itemAt(0)->widget()->setProperty("wordWrap", true);
    rules_ = new QPlainTextEdit(fuzzyPage);
    rules_->setLineWrapMode(QPlainTextEdit::NoWrap);
    QFont mono(QStringLiteral("DejaVu Sans Mono"));
    mono.setPointSize(9);
    rules_->setFont(mono);
    fuzzyLayout->addWidget(rules_, 1);
    auto* applyRules = new QPushButton(tr("Apply rules"), fuzzyPage);
    connect(applyRules, &QPushButton::clicked, this, [this] {
        Study edited;
        if (!currentStudy(edited, nullptr))
            return;
        edited.fuzzy.rules.clear();
        for (const QString& line : rules_->toPlainText().split(QLatin1Char('\n'), Qt::SkipEmptyParts))
            if (!line.trimmed().isEmpty())
                edited.fuzzy.rules.push_back(line.trimmed().toStdString());
        commitEdited(edited, tr("Edit fuzzy rules"));
    });
    fuzzyLayout->addWidget(applyRules);
    auto* fuzzyFormHost = new QWidget(fuzzyPage);
    auto* fuzzyForm = new QFormLayout(fuzzyFormHost);
    numberField(fuzzyForm, tr("Gain"), 4, 0, 100, [](Study& s) -> double& { return s.fuzzy.gain; }, tr("kmol/h per min"));
    numberField(fuzzyForm, tr("Xd scale"), 5, 1e-6, 1, [](Study& s) -> double& { return s.fuzzy.xdScale; });
    numberField(fuzzyForm, tr("Xw scale"), 5, 1e-6, 1, [](Study& s) -> double& { return s.fuzzy.xwScale; });
    numberField(fuzzyForm, tr("ΔD bound"), 3, 0, 1000, [](Study& s) -> double& { return s.fuzzy.deltaMax_kmol_h; }, tr("kmol/h"));
    fuzzyLayout->addWidget(fuzzyFormHost);
    tabs->addTab(fuzzyPage, tr("Fuzzy P4"));
    fuzzyTerms_ = new FuzzyTermsEditor(tabs);
    connect(fuzzyTerms_, &FuzzyTermsEditor::edited, this,
            [this](const std::vector<FuzzyVariable>& variables, const QString& description) {
                Study edited;
                if (updating_ || !currentStudy(edited, nullptr))
                    return;
                edited.fuzzy.variables = variables;
                commitEdited(edited, description);
            });
    tabs->addTab(fuzzyTerms_, tr("P4 terms"));

    // Loop tuning (study defaults; live changes go through the faceplate).
    auto* tuningPage = new QWidget(tabs);
    auto* tuningLayout = new QVBoxLayout(tuningPage);
    tuningLayout->addWidget(new QLabel(tr("Loop tuning at the start of a run (live changes: the faceplate)."), tuningPage));
    tuning_ = makeTable(tuningPage, {tr("Loop"), tr("Kp"), tr("Ti, s"), tr("Td, s"), tr("Mode")});
    tuningLayout->addWidget(tuning_, 1);
    tabs->addTab(tuningPage, tr("Tuning"));
    connect(tuning_, &QTableWidget::itemChanged, this, [this] {
        Study edited;
        if (updating_ || !currentStudy(edited, nullptr))
            return;
        edited.loops.clear();
        for (int row = 0; row < tuning_->rowCount(); ++row) {
            LoopTuning t;
            t.kp = cellNumber(tuning_, row, 1);
            t.ti_s = cellNumber(tuning_, row, 2);
            t.td_s = cellNumber(tuning_, row, 3);
            t.mode = cellText(tuning_, row, 4).toStdString();
            edited.loops[cellText(tuning_, row, 0).toStdString()] = t;
        }
        QMetaObject::invokeMethod(this, [this, edited] { commitEdited(edited, tr("Edit loop tuning")); }, Qt::QueuedConnection);
    });
    column->addWidget(tabs, 1);

    return panel;
}

void ColumnWorkspace::showStudy()
{
    Study study;
    QString error;
    if (!currentStudy(study, &error)) {
        validation_->setText(error);
        return;
    }
    updating_ = true;
    showStudyHeader();
    for (const auto& refresh : refreshers_)
        refresh(study);
    {
        const QSignalBlocker block(disturbances_);
        disturbances_->setRowCount(int(study.scenario.disturbances.size()));
        for (std::size_t i = 0; i < study.scenario.disturbances.size(); ++i) {
            const Disturbance& d = study.scenario.disturbances[i];
            const bool table = d.kind == Disturbance::Kind::Table;
            setRow(disturbances_, int(i),
                   {QString::fromStdString(d.signal), QString::fromLatin1(kindName(d.kind)), table ? QString() : number(d.start_s, 8),
                    table ? QString() : number(d.end_s, 8), table ? tr("%n points", nullptr, int(d.table.size())) : number(d.amplitude, 6),
                    table ? QString() : number(d.period_s, 8)},
                   !table);
            disturbances_->item(int(i), 0)->setData(Qt::UserRole, int(i));
        }
    }
    {
        const QSignalBlocker block(limits_);
        limits_->setRowCount(int(study.limits.size()));
        int row = 0;
        for (const auto& [tag, band] : study.limits)
            setRow(limits_, row++, {QString::fromStdString(tag), number(band.first, 8), number(band.second, 8)}, true);
    }
    {
        const QSignalBlocker block(tuning_);
        tuning_->setRowCount(int(study.loops.size()));
        int row = 0;
        for (const auto& [tag, t] : study.loops) {
            setRow(tuning_, row, {QString::fromStdString(tag), number(t.kp, 8), number(t.ti_s, 8), number(t.td_s, 8), QString::fromStdString(t.mode)}, true);
            tuning_->item(row++, 0)->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        }
    }
    QStringList rules;
    for (const std::string& rule : study.fuzzy.rules)
        rules << QString::fromStdString(rule);
    rules_->setPlainText(rules.join(QLatin1Char('\n')));
    fuzzyTerms_->setVariables(study.fuzzy.variables);
    updating_ = false;
    validation_->setStyleSheet(QString());
    validation_->setText(tr("Study valid."));
    if (!isLive()) {
        // The instruments at once on a first study; its design point after the edits settle.
        if (pidShows_.isEmpty())
            drawPid(tagCatalogue(study), LiveFrame());
        previewDelay_->start();
    }
}

// ---- live run ----------------------------------------------------------------------------

QWidget* ColumnWorkspace::buildLiveControls()
{
    auto* box = new QGroupBox(tr("Live run"), this);
    auto* grid = new QGridLayout(box);
    scheme_ = new QComboBox(box);
    scheme_->setObjectName(QStringLiteral("scheme"));
    scheme_->addItem(QString::fromStdString(schemeLabel(Scheme::Combined)), int(Scheme::Combined));
    scheme_->addItem(QString::fromStdString(schemeLabel(Scheme::Feedback)), int(Scheme::Feedback));
    QList<QPair<QString, double>> speeds;
    for (double factor : {1.0, 10.0, 100.0, 1000.0, 10000.0})
        speeds.append({QStringLiteral("×%1").arg(factor), factor});
    QComboBox* speed = createSpeedBox(box, speeds, 100.0);
    start_ = new QPushButton(tr("Start"), box);
    start_->setToolTip(tr("Start the live simulation of the study (again from its design state)"));
    QPushButton* pause = createPauseButton(box);
    step_ = new QPushButton(tr("Step"), box);
    step_->setToolTip(tr("Advance one archive period while paused"));
    archivePeriod_ = new QDoubleSpinBox(box);
    archivePeriod_->setRange(1, 600);
    archivePeriod_->setValue(5);
    archivePeriod_->setSuffix(tr(" s"));
    archivePeriod_->setToolTip(tr("Simulated time between archived samples (the trends' resolution)"));
    liveStatus_ = new QLabel(tr("Not running."), box);
    liveStatus_->setWordWrap(true);
    compare_ = new QPushButton(tr("Compare schemes (batch run)"), box);
    compare_->setObjectName(QStringLiteral("runButton"));
    compare_->setToolTip(tr("Run the scenario with the combined scheme and with plain feedback; results in the Scheme comparison tab"));
    int row = 0;
    grid->addWidget(new QLabel(tr("Scheme"), box), row, 0);
    grid->addWidget(scheme_, row++, 1, 1, 3);
    grid->addWidget(new QLabel(tr("Speed"), box), row, 0);
    grid->addWidget(speed, row, 1);
    grid->addWidget(new QLabel(tr("Archive every"), box), row, 2);
    grid->addWidget(archivePeriod_, row++, 3);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(start_);
    buttons->addWidget(pause);
    buttons->addWidget(step_);
    grid->addLayout(buttons, row++, 0, 1, 4);
    grid->addWidget(new QLabel(tr("Archive"), box), row, 0);
    grid->addWidget(createArchiveRow(box), row++, 1, 1, 3);
    grid->addWidget(liveStatus_, row++, 0, 1, 4);
    grid->addWidget(compare_, row++, 0, 1, 4);

    connect(start_, &QPushButton::clicked, this, [this] { startLive(Scheme(scheme_->currentData().toInt())); });
    // The schemes have different loops: show the chosen one's design point.
    connect(scheme_, &QComboBox::currentIndexChanged, this, [this] {
        if (!isLive())
            previewDelay_->start();
    });
    connect(step_, &QPushButton::clicked, this, &ColumnWorkspace::singleStep);
    connect(compare_, &QPushButton::clicked, this, [this] {
        bottomTabs_->setCurrentWidget(comparison_);
        // The side-by-side panels need the height more than the P&ID does.
        if (auto* centre = qobject_cast<QSplitter*>(bottomTabs_->parentWidget()))
            centre->setSizes({220, 680});
        runStudy();
    });
    return box;
}

LiveRun* ColumnWorkspace::liveRun() const { return qobject_cast<LiveRun*>(session()->worker()); }

void ColumnWorkspace::startLive(Scheme scheme)
{
    stopLive();
    previewDelay_->stop();
    retireDesignPreview();
    Study study;
    QString error;
    if (!currentStudy(study, &error) || !openHistorian(&error)) {
        liveStatus_->setText(tr("Cannot start: %1").arg(error));
        emit liveFailed(error);
        return;
    }
    const double period = archivePeriod_->value();
    const double last = historian()->lastTime();
    // A new run continues the archive's time axis, so the journals and trends of earlier
    // runs stay where they were.
    const double offset = std::isfinite(last) ? last + period : 0.0;
    auto* run = new LiveRun(study, scheme, historian(), period, offset);
    connect(run, &LiveRun::ready, this, &ColumnWorkspace::onLiveReady);
    connect(run, &LiveRun::failed, this, [this](const QString& message) {
        liveStatus_->setText(tr("Simulation stopped: %1").arg(message));
        emit liveFailed(message);
    });
    connect(run, &LiveRun::commandApplied, this, [this](const QString& text) {
        emit statusMessage(text);
        emit commandResult(true, text);
        refreshJournals();
    });
    connect(run, &LiveRun::commandRejected, this, [this](const QString& text) {
        QMessageBox::warning(this, tr("Faceplate"), text);
        emit commandResult(false, text);
    });
    startWorker(run, QStringLiteral("column-simulation"));
    liveStatus_->setText(tr("Settling the design steady state…"));
    start_->setText(tr("Restart"));
}

void ColumnWorkspace::drawPid(const std::vector<TagInfo>& tags, const LiveFrame& frame)
{
    pidShows_ = buildColumnPid(*pid_, tags, frame.loops);
    pidIndex_.clear();
    QHash<QString, int> indexOfTag;
    for (std::size_t i = 0; i < tags.size(); ++i)
        indexOfTag.insert(QString::fromStdString(tags[i].tag), int(i));
    for (auto it = pidShows_.cbegin(); it != pidShows_.cend(); ++it) {
        const int index = indexOfTag.value(it.value(), -1);
        pidIndex_.insert(it.key(), index);
        if (index >= 0 && std::size_t(index) < frame.values.size())
            pid_->setValue(it.key(), frame.values[std::size_t(index)]);
    }
}

void ColumnWorkspace::startDesignPreview(const Study& study)
{
    retireDesignPreview();
    designTags_.clear();
    designFrame_ = LiveFrame();
    // The instruments at once (from the core's catalogue, values "—"), so the plant can be
    // looked at and clicked while its design point settles on the worker thread.
    pidLive_ = false;
    drawPid(tagCatalogue(study), LiveFrame());
    pidStatus_->setText(tr("Design point of the study is being settled… Press Start (Live run) to simulate the plant."));
    preview_ = new LiveRun(study, Scheme(scheme_->currentData().toInt()), nullptr, archivePeriod_->value(), 0.0);
    previewThread_ = new QThread; // not parented: a retired preview may outlive a study change
    previewThread_->setObjectName(QStringLiteral("column-design-point"));
    preview_->moveToThread(previewThread_);
    connect(previewThread_, &QThread::finished, preview_, &QObject::deleteLater);
    connect(previewThread_, &QThread::finished, previewThread_, &QObject::deleteLater);
    LiveRun* run = preview_;
    connect(preview_, &LiveRun::ready, this, [this, run] { onDesignReady(run); });
    connect(preview_, &LiveRun::failed, this, [this, run](const QString& message) {
        if (run != preview_)
            return;
        retireDesignPreview();
        pidStatus_->setText(tr("The design point could not be settled: %1").arg(message));
    });
    previewThread_->start();
    QMetaObject::invokeMethod(preview_, &LiveRun::initialise, Qt::QueuedConnection);
}

void ColumnWorkspace::retireDesignPreview()
{
    if (!preview_)
        return;
    disconnect(preview_, nullptr, this, nullptr);
    // The worker may be settling: quit() ends its thread once initialise() returns, and the
    // thread's finished() deletes both.
    previewThread_->quit();
    retiredPreviews_.append(QPointer<QThread>(previewThread_));
    preview_ = nullptr;
    previewThread_ = nullptr;
}

void ColumnWorkspace::onDesignReady(LiveRun* run)
{
    if (run != preview_)
        return;
    designTags_ = run->tags();
    std::vector<LiveSampleRow> rows;
    run->take(designFrame_, rows);
    retireDesignPreview();
    if (pidLive_)
        return;
    drawPid(designTags_, designFrame_);
    pidStatus_->setText(tr("Design point of the study (not running). Press Start (Live run) to simulate the plant."));
    faceplate_->update(designFrame_, designTags_);
    emit designShown();
}

void ColumnWorkspace::onLiveReady()
{
    LiveRun* run = liveRun();
    if (!run)
        return;
    tags_ = run->tags();
    // Register every tag (idempotent) and let the worker archive with these ids.
    QList<TagSpec> specs;
    for (const TagInfo& info : tags_)
        specs.append({QString::fromStdString(info.tag), QString::fromStdString(info.unit), QString::fromStdString(info.description)});
    const QVector<int> ids = registerTags(specs);
    LiveFrame initial;
    std::vector<LiveSampleRow> rows;
    run->take(initial, rows);
    frame_ = initial;
    pidLive_ = true;
    drawPid(tags_, frame_);
    pidStatus_->setText(tr("Live run, %1").arg(QString::fromStdString(schemeLabel(run->scheme()))));
    buildTrends();
    alarmList()->clear();
    session()->post<LiveRun>([ids](LiveRun& worker) { worker.setArchiveIds(ids); });
    applyPacing();
    startFrames();
    emit liveStarted();
}

void ColumnWorkspace::singleStep()
{
    if (!isPaused())
        setPaused(true);
    session()->step();
}

void ColumnWorkspace::postCommand(const LoopCommand& command)
{
    if (!liveRun()) {
        emit commandResult(false, tr("Start the live run first."));
        return;
    }
    session()->post<LiveRun>([command](LiveRun& worker) { worker.apply(command); });
}

int ColumnWorkspace::tagIndex(const QString& tag) const
{
    for (std::size_t i = 0; i < tags_.size(); ++i)
        if (QString::fromStdString(tags_[i].tag) == tag)
            return int(i);
    return -1;
}

void ColumnWorkspace::buildTrends()
{
    for (verstak::TrendView* trend : trends_)
        delete trend;
    trends_.clear();
    trendTagIndex_.clear();
    trendTitles_.clear();
    const verstak::TrendView::HistoryProvider history = historyProvider();
    for (int stage = 1; stage <= 2; ++stage) {
        auto* page = bottomTabs_->widget(stage - 1);
        auto* grid = static_cast<QGridLayout*>(page->layout());
        int slot = 0;
        for (const TrendGroup& group : kTrendGroups) {
            auto* trend = new verstak::TrendView(page);
            // No title inside the small charts: the value axis says what they show.
            trend->setLabels(QStringLiteral("trend_%1_%2").arg(stage).arg(slot), QString(),
                             QStringLiteral("%1, %2").arg(tr(group.title), QString::fromLatin1(group.unit)));
            trend->setTimeWindow(4 * 3600);
            trend->setHistoryProvider(history);
            QVector<int> indices;
            for (const char* pattern : group.tags) {
                const QString tag = QString::fromLatin1(pattern).replace(QLatin1Char('#'), QString::number(stage));
                const int index = tagIndex(tag);
                if (index < 0)
                    continue;
                const TagInfo& info = tags_[std::size_t(index)];
                verstak::TrendPen pen;
                pen.tag = tag;
                pen.description = QString::fromStdString(info.description);
                pen.unit = QString::fromStdString(info.unit);
                pen.lowLimit = info.low_limit;
                pen.highLimit = info.high_limit;
                trend->addPen(pen);
                indices.append(index);
            }
            if (indices.isEmpty()) {
                delete trend;
                continue;
            }
            grid->addWidget(trend, slot / 3, slot % 3);
            ++slot;
            trends_.append(trend);
            trendTagIndex_.append(indices);
            trendTitles_.append(tr("%1, stage %2").arg(tr(group.title)).arg(stage));
        }
    }
}

bool ColumnWorkspace::pullFrame()
{
    LiveRun* run = liveRun();
    LiveFrame frame;
    std::vector<LiveSampleRow> rows;
    if (!run || !run->take(frame, rows))
        return false;
    frame_ = std::move(frame);
    // Trends: the rows archived since the last frame (the charts replot on their own timer).
    for (int t = 0; t < trends_.size(); ++t) {
        const QVector<int>& indices = trendTagIndex_[t];
        for (const LiveSampleRow& row : rows)
            for (int p = 0; p < indices.size(); ++p)
                trends_[t]->append(p, row.time_s, row.values[std::size_t(indices[p])]);
    }
    faceplate_->appendRows(rows);
    faceplate_->update(frame_, tags_);
    // P&ID values; alarm colours from the alarm list (active violations + acknowledgements).
    for (auto it = pidIndex_.cbegin(); it != pidIndex_.cend(); ++it)
        if (it.value() >= 0 && std::size_t(it.value()) < frame_.values.size())
            pid_->setValue(it.key(), frame_.values[std::size_t(it.value())]);
    updateAlarms();
    // Several alarms on one tag: the unacknowledged one wins.
    const QHash<QString, const verstak::AlarmEntry*> alarmOf = alarmList()->byTag();
    for (auto it = pidShows_.cbegin(); it != pidShows_.cend(); ++it) {
        const verstak::AlarmEntry* entry = alarmOf.value(it.value());
        if (!entry)
            pid_->setAlarm(it.key(), verstak::PidScene::Alarm::Normal, true);
        else
            pid_->setAlarm(it.key(), entry->kind == QLatin1String("high") ? verstak::PidScene::Alarm::High : verstak::PidScene::Alarm::Low,
                           entry->acknowledged);
    }
    if (frameCount() % 10 == 0)
        updateAccounting();
    liveStatus_->setText(tr("Simulated %1 (archive %2), %3× real time%4")
                             .arg(archiveClock(frame_.simTime_s), archiveClock(frame_.time_s))
                             .arg(frame_.achievedSpeed > 0 ? QString::number(frame_.achievedSpeed, 'g', 3) : QStringLiteral("—"))
                             .arg(frame_.paused ? tr(", paused") : QString()));
    return true;
}

void ColumnWorkspace::updateAlarms()
{
    // Active violations are the alarms; a cleared one leaves the list.
    QList<verstak::AlarmEntry> active;
    for (const Violation& v : frame_.activeViolations) {
        verstak::AlarmEntry entry;
        entry.tag = QString::fromStdString(v.tag);
        entry.key = QStringLiteral("%1|%2|%3").arg(entry.tag, QString::fromStdString(v.side)).arg(v.start_s);
        const int index = tagIndex(entry.tag);
        entry.value = index >= 0 ? number(frame_.values[std::size_t(index)]) : QString();
        entry.description = index >= 0 ? QString::fromStdString(tags_[std::size_t(index)].description) : QString();
        entry.kind = QString::fromStdString(v.side);
        entry.kindText = v.side == "high" ? tr("high") : tr("low");
        entry.severity = v.side == "high" ? verstak::AlarmEntry::Severity::High : verstak::AlarmEntry::Severity::Low;
        entry.limit = number(v.limit);
        entry.since_s = v.start_s + frame_.time_s - frame_.simTime_s;
        active.append(entry);
    }
    alarmList()->setActive(active);
}

void ColumnWorkspace::updateAccounting()
{
    const Accounting& a = frame_.accounting;
    accounting_->setRowCount(int(a.products.size()));
    for (std::size_t i = 0; i < a.products.size(); ++i) {
        const ProductAccount& p = a.products[i];
        setRow(accounting_, int(i),
               {QString::fromStdString(p.product), number(p.produced_t, 4), number(p.purityMean, 6), number(p.purityNow, 6),
                number(p.steam_t, 4), number(p.steamPerTonne, 4), number(p.timeOutOfSpec_s / 3600.0, 3)});
    }
    balance_->setText(tr("Feed %1 kmol, products %2 kmol, holdup change %3 kmol: balance closure %4")
                          .arg(number(a.feed_kmol, 6), number(a.products_kmol, 6), number(a.holdupChange_kmol, 4),
                               number(a.balanceClosure, 3)));
}

// ---- comparison and report ---------------------------------------------------------------

void ColumnWorkspace::showOutput(const verstak::RunOutput& output)
{
    results_->setOutput(output);
    comparison_->setOutput(output);
    validation_->setStyleSheet(QString());
    validation_->setText(tr("Comparison finished."));
}

bool ColumnWorkspace::writeReport(const QString& path, QString* error)
{
    if (!hasOutput() && tags_.empty()) {
        if (error)
            *error = tr("Run the live simulation or the scheme comparison first: the report shows their results.");
        return false;
    }
    verstak::ReportWriter report;
    Study study;
    currentStudy(study, nullptr);
    report.setTitle(tr("Column: %1").arg(QString::fromStdString(study.name)));
    if (hasOutput() && !lastOutput().parameters.empty())
        report.addParameters(lastOutput().parameters);
    if (!tags_.empty()) {
        report.addSection(tr("Live run"));
        report.addImage(pid_->renderImage(QSize(1600, 1100)), tr("Process diagram at %1 (archive time)").arg(archiveClock(frame_.time_s)));
        for (int t = 0; t < trends_.size(); ++t) {
            verstak::Figure figure = trends_[t]->snapshot(true);
            figure.title = trendTitles_[t].toStdString();
            bool any = false;
            for (const verstak::Series& s : figure.series)
                any = any || !s.x.empty();
            if (any)
                report.addFigure(figure);
        }
        updateAccounting();
        report.addTable(tableOf(accounting_, "accounting", tr("Production accounting").toStdString()));
        refreshJournals();
        report.addTable(tableOf(violationJournal(), "violations", tr("Regulation violations").toStdString()));
        report.addTable(tableOf(decisionJournal(), "decisions", tr("Operator decisions").toStdString()));
    }
    if (hasOutput()) {
        const verstak::RunOutput& run = lastOutput();
        report.addSection(tr("Scheme comparison"));
        for (const verstak::Figure& figure : run.figures)
            // The per-scheme panels repeat the two-scheme figures' curves.
            if (figure.id.rfind("combined_", 0) != 0 && figure.id.rfind("feedback_", 0) != 0)
                report.addFigure(figure);
        for (const verstak::Table& table : run.tables)
            if (table.inReport)
                report.addTable(table);
    }
    return report.write(path, error);
}
