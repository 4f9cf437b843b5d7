#include "cluster/ClusterWorkspace.h"

#include "GanttView.h"
#include "PaintExport.h"
#include "ReportWriter.h"
#include "ResultsView.h"
#include "TaskRunner.h"
#include "cluster/ToolEditor.h"
#include "cluster/study.h"
#include "shell/StudyFile.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

using verstak::Json;

namespace {

QString text(const std::string& s) { return QString::fromStdString(s); }

QString number(double value) { return QString::fromStdString(verstak::formatNumber(value, 8)); }

/// A number typed by the user: decimal point or comma.
std::optional<double> parseNumber(QString typed)
{
    bool ok = false;
    const double value = typed.trimmed().replace(QLatin1Char(','), QLatin1Char('.')).toDouble(&ok);
    return ok ? std::optional<double>(value) : std::nullopt;
}

std::optional<int> parseInteger(const QString& typed)
{
    bool ok = false;
    const int value = typed.trimmed().toInt(&ok);
    return ok ? std::optional<int>(value) : std::nullopt;
}

QTableWidgetItem* readOnlyItem(const QString& value)
{
    auto* item = new QTableWidgetItem(value);
    item->setFlags(item->flags() & ~Qt::ItemIsEditable);
    item->setForeground(QPalette().color(QPalette::PlaceholderText));
    return item;
}

QString orderText(const Json& order)
{
    QStringList types;
    for (const auto& t : order)
        types << text(t.get<std::string>());
    return types.join(QLatin1Char(' '));
}

/// Whether `index` names an element of the JSON array `array`.
bool hasIndex(const Json& array, int index)
{
    return index >= 0 && index < static_cast<int>(array.size());
}

// Robot table columns and the study fields they edit.
enum RobotColumn { kRobotCluster, kRobotPorts, kRobotArms, kRobotOmega, kRobotPick, kRobotPlace, kRobotHome, kRobotColumns };

} // namespace

ClusterWorkspace::ClusterWorkspace(QWidget* parent)
    : Workspace("cluster", parent), searchRunner_(new TaskRunner(this)), results_(new ResultsView(this))
{
    setObjectName(QStringLiteral("ClusterWorkspace"));
    QWidget* editor = buildEditor();

    auto* searchBox = new QGroupBox(tr("Layout search"), this);
    auto* searchLayout = new QVBoxLayout(searchBox);
    searchButton_ = new QPushButton(tr("Search layouts"), searchBox);
    searchButton_->setObjectName(QStringLiteral("searchLayoutsButton"));
    searchButton_->setToolTip(tr("Branch and bound over the permutations of layout_search.movable_modules "
                                 "(the core's search-layout command)"));
    connect(searchButton_, &QPushButton::clicked, this, &ClusterWorkspace::searchLayouts);
    searchSummary_ = new QLabel(tr("Not searched yet."), searchBox);
    searchSummary_->setWordWrap(true);
    searchSummary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    addBestLayout_ = new QPushButton(tr("Add the best layout to the study"), searchBox);
    addBestLayout_->setEnabled(false);
    connect(addBestLayout_, &QPushButton::clicked, this, &ClusterWorkspace::addBestLayout);
    searchLayout->addWidget(searchButton_);
    searchLayout->addWidget(new TaskProgressPanel(searchRunner_, searchBox));
    searchLayout->addWidget(searchSummary_);
    searchLayout->addWidget(addBestLayout_);
    setupLayout(editor, 380, buildResults(), {400, 1000}, tr("Run: all launch orders of every layout  (F5)"), searchBox);
    showRunFailures();
    connect(searchRunner_, &TaskRunner::started, this, [this] { searchButton_->setEnabled(false); });
    connect(searchRunner_, &TaskRunner::finished, this, [this] { searchButton_->setEnabled(true); });
    connect(searchRunner_, &TaskRunner::succeeded, this, [this](const verstak::RunOutput& output) {
        layoutSearch_ = output;
        hasLayoutSearch_ = true;
        showLayoutSearch();
        emit statusMessage(tr("Layout search finished"));
    });
    connect(searchRunner_, &TaskRunner::failed, this, [this](const QString& error) {
        searchSummary_->setText(tr("The layout search failed: %1").arg(error));
    });
    connect(searchRunner_, &TaskRunner::cancelled, this, [this] { searchSummary_->setText(tr("The layout search was cancelled.")); });
}

QWidget* ClusterWorkspace::buildEditor()
{
    auto* panel = new QWidget;
    auto* column = new QVBoxLayout(panel);
    column->addWidget(createExamplesBox(panel));
    column->addWidget(createStudyBox(panel));

    // Layouts: which one the tool picture shows and edits.
    auto* layoutBox = new QGroupBox(tr("Layout (module positions)"), panel);
    auto* layoutRows = new QVBoxLayout(layoutBox);
    layouts_ = new QComboBox(layoutBox);
    layouts_->setObjectName(QStringLiteral("editedLayout"));
    layouts_->setToolTip(tr("The layout shown in the tool picture; drag a module there onto another port to move or swap it"));
    duplicateLayout_ = new QPushButton(tr("Duplicate"), layoutBox);
    removeLayout_ = new QPushButton(tr("Remove"), layoutBox);
    auto* layoutButtons = new QHBoxLayout;
    layoutButtons->addWidget(layouts_, 1);
    layoutButtons->addWidget(duplicateLayout_);
    layoutButtons->addWidget(removeLayout_);
    layoutRows->addLayout(layoutButtons);
    // Queued: showing the layout refills this combo box, which must not happen inside its own signal.
    connect(layouts_, &QComboBox::activated, this, [this](int index) {
        QMetaObject::invokeMethod(this, [this, index] { setEditedLayout(index); }, Qt::QueuedConnection);
    });
    connect(duplicateLayout_, &QPushButton::clicked, this, [this] { duplicateLayout(editedLayout()); });
    connect(removeLayout_, &QPushButton::clicked, this, [this] { removeLayout(editedLayout()); });
    column->addWidget(layoutBox);

    auto* robotBox = new QGroupBox(tr("Clusters and robots"), panel);
    auto* robotLayout = new QVBoxLayout(robotBox);
    robots_ = new QTableWidget(0, kRobotColumns, robotBox);
    robots_->setObjectName(QStringLiteral("robotTable"));
    robots_->setHorizontalHeaderLabels(
        {tr("cluster"), tr("ports"), tr("arms"), tr("ω, rad/s"), tr("pick, s"), tr("place, s"), tr("rests at")});
    robots_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    robots_->horizontalHeader()->setMinimumSectionSize(30);
    robots_->verticalHeader()->hide();
    robots_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    robots_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    robots_->setToolTip(tr("Ports are equally spaced; a move takes rotation angle / ω + pick + place"));
    connect(robots_, &QTableWidget::cellChanged, this, [this](int row, int cell) {
        if (!updating_)
            QMetaObject::invokeMethod(this, [this, row, cell] { onRobotCellChanged(row, cell); }, Qt::QueuedConnection);
    });
    robotLayout->addWidget(robots_);
    column->addWidget(robotBox);

    lotBox_ = new QGroupBox(tr("Lot (wafers per type)"), panel);
    lotForm_ = new QFormLayout(lotBox_);
    column->addWidget(lotBox_);

    auto* recipeBox = new QGroupBox(tr("Recipes (route and operation durations)"), panel);
    auto* recipeLayout = new QVBoxLayout(recipeBox);
    recipes_ = new QTableWidget(0, 4, recipeBox);
    recipes_->setObjectName(QStringLiteral("recipeTable"));
    recipes_->setHorizontalHeaderLabels({tr("type"), tr("step"), tr("module"), tr("duration, s")});
    recipes_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    recipes_->verticalHeader()->hide();
    recipes_->setSelectionBehavior(QAbstractItemView::SelectRows);
    recipes_->setSelectionMode(QAbstractItemView::SingleSelection);
    recipes_->setMinimumHeight(240);
    connect(recipes_, &QTableWidget::cellChanged, this, [this](int row, int cell) {
        if (!updating_)
            QMetaObject::invokeMethod(this, [this, row, cell] { onRecipeCellChanged(row, cell); }, Qt::QueuedConnection);
    });
    recipeLayout->addWidget(recipes_);
    addOperation_ = new QPushButton(tr("Add operation"), recipeBox);
    addOperation_->setToolTip(tr("Append an operation to the route of the selected row's wafer type"));
    removeOperation_ = new QPushButton(tr("Remove operation"), recipeBox);
    auto selectedOperation = [this]() -> std::pair<int, int> {
        const int row = recipes_->currentRow();
        if (row < 0 || !recipes_->item(row, 0))
            return {-1, -1};
        return {recipes_->item(row, 0)->data(Qt::UserRole).toInt(), recipes_->item(row, 0)->data(Qt::UserRole + 1).toInt()};
    };
    connect(addOperation_, &QPushButton::clicked, this, [this, selectedOperation] {
        addOperation(std::max(selectedOperation().first, 0));
    });
    connect(removeOperation_, &QPushButton::clicked, this, [this, selectedOperation] {
        const auto [recipe, step] = selectedOperation();
        if (recipe >= 0)
            removeOperation(recipe, step);
    });
    auto* addType = new QPushButton(tr("Add wafer type"), recipeBox);
    addType->setToolTip(tr("A new wafer type with the route of the selected row's type"));
    auto* removeType = new QPushButton(tr("Remove wafer type"), recipeBox);
    connect(addType, &QPushButton::clicked, this, [this, selectedOperation] { addWaferType(std::max(selectedOperation().first, 0)); });
    connect(removeType, &QPushButton::clicked, this, [this, selectedOperation] {
        if (selectedOperation().first >= 0)
            removeWaferType(selectedOperation().first);
    });
    auto* recipeButtons = new QGridLayout;
    recipeButtons->addWidget(addOperation_, 0, 0);
    recipeButtons->addWidget(removeOperation_, 0, 1);
    recipeButtons->addWidget(addType, 1, 0);
    recipeButtons->addWidget(removeType, 1, 1);
    recipeLayout->addLayout(recipeButtons);
    column->addWidget(recipeBox);
    column->addStretch(1);

    return panel;
}

QString ClusterWorkspace::waitingText()
{
    return tr("waiting (blocked in a module, held on an arm)");
}

QWidget* ClusterWorkspace::buildResults()
{
    auto* right = new QSplitter(Qt::Vertical);
    auto* top = new QSplitter(Qt::Horizontal, right);
    tool_ = new ToolEditor(top);
    connect(tool_, &ToolEditor::moduleDropped, this, &ClusterWorkspace::moveModule);
    top->addWidget(tool_);
    top->addWidget(results_);
    top->setSizes({480, 520});

    auto* ganttBox = new QWidget(right);
    auto* ganttLayout = new QVBoxLayout(ganttBox);
    ganttLayout->setContentsMargins(0, 0, 0, 0);
    auto* header = new QHBoxLayout;
    header->addWidget(new QLabel(tr("Gantt charts of layout"), ganttBox));
    ganttLayouts_ = new QComboBox(ganttBox);
    ganttLayouts_->setObjectName(QStringLiteral("ganttLayout"));
    connect(ganttLayouts_, &QComboBox::activated, this, [this] { showGantt(); });
    header->addWidget(ganttLayouts_, 1);
    auto* hint = new QLabel(tr("wheel: zoom · drag: pan · double-click: all"), ganttBox);
    hint->setForegroundRole(QPalette::PlaceholderText);
    header->addWidget(hint);
    auto* exportImage = new QPushButton(tr("Export image…"), ganttBox);
    auto* exportCsv = new QPushButton(tr("Export events CSV…"), ganttBox);
    header->addWidget(exportImage);
    header->addWidget(exportCsv);
    ganttLayout->addLayout(header);
    staleNote_ = new QLabel(ganttBox);
    staleNote_->setStyleSheet(QStringLiteral("color: #8a5a00;"));
    staleNote_->setWordWrap(true);
    staleNote_->setText(tr("Press Run (F5) to search the launch orders of every layout."));
    ganttLayout->addWidget(staleNote_);
    gantt_ = new verstak::GanttView(ganttBox);
    gantt_->setObjectName(QStringLiteral("gantt"));
    gantt_->setWaitingLabel(waitingText());
    gantt_->setPlaceholderText(tr("The Gantt charts of the best and the worst launch order appear here after a run."));
    ganttLayout->addWidget(gantt_, 1);
    connect(exportImage, &QPushButton::clicked, gantt_, &verstak::GanttView::exportImageInteractively);
    connect(exportCsv, &QPushButton::clicked, gantt_, &verstak::GanttView::exportCsvInteractively);

    right->addWidget(top);
    right->addWidget(ganttBox);
    right->setStretchFactor(0, 2);
    right->setStretchFactor(1, 3);
    right->setSizes({330, 560});
    return right;
}

Json ClusterWorkspace::newStudy() const
{
    Json study = studyfile::read(QStringLiteral(":/studies/cluster/small.json"));
    study["name"] = tr("New cluster tool").toStdString();
    return study;
}

verstak::PlotView* ClusterWorkspace::currentPlot() const
{
    return results_->currentPlot();
}

// ---- edits -------------------------------------------------------------------------------

void ClusterWorkspace::commitEdit(const Json& edited, const QString& description)
{
    commitIfValid(edited, description);
}

int ClusterWorkspace::editedLayout() const
{
    return editedLayout_;
}

void ClusterWorkspace::setEditedLayout(int layout)
{
    const int count = static_cast<int>(study().value("layouts", Json::array()).size());
    editedLayout_ = std::clamp(layout, 0, std::max(count - 1, 0));
    showStudy();
}

bool ClusterWorkspace::moveModule(int module, int cluster, int port)
{
    Json edited = study();
    const Json& modules = edited.value("modules", Json::array());
    const Json& clusters = edited["tool"].value("clusters", Json::array());
    if (!hasIndex(modules, module) || !hasIndex(clusters, cluster) || !hasIndex(edited["layouts"], editedLayout_))
        return false;
    Json& assignment = edited["layouts"][static_cast<std::size_t>(editedLayout_)]["assignment"];
    const std::string name = modules[static_cast<std::size_t>(module)].get<std::string>();
    const Json target = {{"cluster", clusters[static_cast<std::size_t>(cluster)]["id"]}, {"port", port}};
    const Json old = assignment.value(name, Json());
    std::string other;
    for (const auto& item : assignment.items())
        if (item.key() != name && item.value() == target)
            other = item.key();
    assignment[name] = target;
    if (!other.empty())
        assignment[other] = old;
    const QString where = QStringLiteral("%1:%2").arg(text(target["cluster"].get<std::string>())).arg(port);
    return commitIfValid(edited, other.empty() ? tr("Move module %1 to port %2").arg(text(name), where)
                                               : tr("Swap modules %1 and %2").arg(text(name), text(other)));
}

bool ClusterWorkspace::setLotSize(int recipe, int count)
{
    Json edited = study();
    if (!hasIndex(edited.value("recipes", Json::array()), recipe))
        return false;
    Json& entry = edited["recipes"][static_cast<std::size_t>(recipe)];
    entry["count"] = count;
    return commitIfValid(edited, tr("%1 wafers of type %2").arg(count).arg(text(entry.value("type", std::string()))));
}

bool ClusterWorkspace::setOperation(int recipe, int step, const QString& module, double duration)
{
    Json edited = study();
    if (!hasIndex(edited.value("recipes", Json::array()), recipe))
        return false;
    Json& route = edited["recipes"][static_cast<std::size_t>(recipe)]["route"];
    if (!hasIndex(route, step))
        return false;
    route[static_cast<std::size_t>(step)] = {{"module", module.trimmed().toStdString()}, {"duration_s", duration}};
    return commitIfValid(edited, tr("Type %1 step %2: module %3, %4 s")
                                     .arg(text(edited["recipes"][static_cast<std::size_t>(recipe)].value("type", std::string())))
                                     .arg(step + 1)
                                     .arg(module.trimmed(), number(duration)));
}

bool ClusterWorkspace::addOperation(int recipe)
{
    Json edited = study();
    if (!hasIndex(edited.value("recipes", Json::array()), recipe))
        return false;
    Json& route = edited["recipes"][static_cast<std::size_t>(recipe)]["route"];
    // The first module that is not the route's last one (no module twice in a row).
    const std::string last = route.empty() ? std::string() : route.back().value("module", std::string());
    std::string module;
    for (const auto& m : edited.value("modules", Json::array()))
        if (m.get<std::string>() != last)
        {
            module = m.get<std::string>();
            break;
        }
    route.push_back({{"module", module}, {"duration_s", 10.0}});
    return commitIfValid(edited, tr("Add an operation to type %1")
                                     .arg(text(edited["recipes"][static_cast<std::size_t>(recipe)].value("type", std::string()))));
}

bool ClusterWorkspace::removeOperation(int recipe, int step)
{
    Json edited = study();
    if (!hasIndex(edited.value("recipes", Json::array()), recipe))
        return false;
    Json& route = edited["recipes"][static_cast<std::size_t>(recipe)]["route"];
    if (!hasIndex(route, step))
        return false;
    route.erase(static_cast<std::size_t>(step));
    return commitIfValid(edited, tr("Remove step %1 of type %2")
                                     .arg(step + 1)
                                     .arg(text(edited["recipes"][static_cast<std::size_t>(recipe)].value("type", std::string()))));
}

bool ClusterWorkspace::addWaferType(int recipe)
{
    Json edited = study();
    Json& recipes = edited["recipes"];
    if (!hasIndex(recipes, recipe))
        return false;
    // The next free number as the type id ("3" after "1" and "2").
    QStringList taken;
    for (const auto& r : recipes)
        taken << text(r.value("type", std::string()));
    int id = static_cast<int>(recipes.size()) + 1;
    while (taken.contains(QString::number(id)))
        ++id;
    Json added = recipes[static_cast<std::size_t>(recipe)];
    added["type"] = QString::number(id).toStdString();
    added["count"] = 1;
    recipes.push_back(added);
    return commitIfValid(edited, tr("Add wafer type %1").arg(id));
}

bool ClusterWorkspace::removeWaferType(int recipe)
{
    Json edited = study();
    Json& recipes = edited["recipes"];
    if (!hasIndex(recipes, recipe))
        return false;
    const QString type = text(recipes[static_cast<std::size_t>(recipe)].value("type", std::string()));
    recipes.erase(static_cast<std::size_t>(recipe));
    return commitIfValid(edited, tr("Remove wafer type %1").arg(type));
}

bool ClusterWorkspace::duplicateLayout(int layout)
{
    Json edited = study();
    Json& layouts = edited["layouts"];
    if (!hasIndex(layouts, layout))
        return false;
    Json copy = layouts[static_cast<std::size_t>(layout)];
    copy["name"] = tr("%1 (copy)").arg(text(copy.value("name", std::string()))).toStdString();
    layouts.insert(layouts.begin() + layout + 1, copy);
    const int previous = editedLayout_;
    editedLayout_ = layout + 1;
    if (commitIfValid(edited, tr("Duplicate layout %1").arg(text(study()["layouts"][static_cast<std::size_t>(layout)].value("name", std::string())))))
        return true;
    editedLayout_ = previous;
    showStudy();
    return false;
}

bool ClusterWorkspace::removeLayout(int layout)
{
    Json edited = study();
    Json& layouts = edited["layouts"];
    if (!hasIndex(layouts, layout))
        return false;
    const QString name = text(layouts[static_cast<std::size_t>(layout)].value("name", std::string()));
    layouts.erase(static_cast<std::size_t>(layout));
    // The layout search's base layout keeps pointing at the same layout (or the first one).
    if (edited.contains("layout_search") && edited["layout_search"].contains("base_layout"))
    {
        const int base = edited["layout_search"]["base_layout"].get<int>();
        edited["layout_search"]["base_layout"] = base > layout ? base - 1 : base == layout ? 0 : base;
    }
    const int previous = editedLayout_;
    editedLayout_ = std::max(0, std::min(layout, static_cast<int>(layouts.size()) - 1));
    if (commitIfValid(edited, tr("Remove layout %1").arg(name)))
        return true;
    editedLayout_ = previous;
    showStudy();
    return false;
}

bool ClusterWorkspace::addBestLayout()
{
    if (!hasLayoutSearch_ || !layoutSearch_.result.value("found", false))
        return false;
    Json edited = study();
    const Json& best = layoutSearch_.result["best_layout"];
    const QString name = tr("best of the layout search (%1 s)").arg(number(layoutSearch_.result.value("best_lot_time", 0.0)));
    edited["layouts"].push_back({{"name", name.toStdString()}, {"assignment", best["assignment"]}});
    const int previous = editedLayout_;
    editedLayout_ = static_cast<int>(edited["layouts"].size()) - 1;
    if (commitIfValid(edited, tr("Add layout %1").arg(name)))
        return true;
    editedLayout_ = previous;
    showStudy();
    return false;
}

void ClusterWorkspace::onRecipeCellChanged(int row, int column)
{
    QTableWidgetItem* key = recipes_->item(row, 0);
    if (!key || (column != 2 && column != 3))
        return;
    const int recipe = key->data(Qt::UserRole).toInt();
    const int step = key->data(Qt::UserRole + 1).toInt();
    const QString module = recipes_->item(row, 2) ? recipes_->item(row, 2)->text() : QString();
    const QString typed = recipes_->item(row, 3) ? recipes_->item(row, 3)->text() : QString();
    const std::optional<double> duration = parseNumber(typed);
    if (!duration)
    {
        rejectEdit(tr("Not applied: the duration of type %1 step %2 must be a number of seconds, not “%3”.")
                   .arg(key->text())
                   .arg(step + 1)
                   .arg(typed));
        return;
    }
    setOperation(recipe, step, module, *duration);
}

void ClusterWorkspace::onRobotCellChanged(int row, int column)
{
    Json edited = study();
    Json& clusters = edited["tool"]["clusters"];
    if (!hasIndex(clusters, row) || column == kRobotCluster || !robots_->item(row, column))
        return;
    Json& cluster = clusters[static_cast<std::size_t>(row)];
    const QString typed = robots_->item(row, column)->text();
    const QString header = robots_->horizontalHeaderItem(column)->text();
    const bool integer = column == kRobotPorts || column == kRobotArms || column == kRobotHome;
    const std::optional<double> value = integer ? std::optional<double>(parseInteger(typed).value_or(std::nan("")))
                                                : parseNumber(typed);
    if (!value || std::isnan(*value))
    {
        rejectEdit(tr("Not applied: %1 of cluster %2 must be %3, not “%4”.")
                   .arg(header, text(cluster.value("id", std::string())),
                        integer ? tr("a whole number") : tr("a number"), typed));
        return;
    }
    switch (column)
    {
    case kRobotPorts: cluster["ports"] = static_cast<int>(*value); break;
    case kRobotArms: cluster["robot"]["arms"] = static_cast<int>(*value); break;
    case kRobotOmega: cluster["robot"]["omega_rad_s"] = *value; break;
    case kRobotPick: cluster["robot"]["pick_s"] = *value; break;
    case kRobotPlace: cluster["robot"]["place_s"] = *value; break;
    case kRobotHome: cluster["robot"]["home_port"] = static_cast<int>(*value); break;
    default: return;
    }
    commitIfValid(edited, tr("Cluster %1: %2 = %3").arg(text(cluster.value("id", std::string())), header, typed.trimmed()));
}

// ---- showing the study -------------------------------------------------------------------

void ClusterWorkspace::showStudy()
{
    const Json& s = study();
    showStudyHeader();
    updating_ = true;

    const Json layouts = s.value("layouts", Json::array());
    editedLayout_ = std::clamp(editedLayout_, 0, std::max(static_cast<int>(layouts.size()) - 1, 0));
    layouts_->clear();
    for (const auto& layout : layouts)
        layouts_->addItem(text(layout.value("name", std::string())));
    layouts_->setCurrentIndex(editedLayout_);
    removeLayout_->setEnabled(layouts.size() > 1);
    try
    {
        const verstak::cluster::Study parsed = verstak::cluster::parseStudy(s, source().toStdString());
        tool_->setTool(parsed, editedLayout_);
    }
    catch (const std::exception& e)
    {
        tool_->clearTool(tr("The tool cannot be drawn:\n%1").arg(text(e.what())));
    }
    fillRobotTable();
    fillLotSizes();
    fillRecipeTable();
    updating_ = false;
    updateValidation();
    if (hasOutput())
        staleNote_->setText(outputStudy_ == s
                                ? QString()
                                : tr("The study has changed since the last run: press Run (F5) to update the results."));
    staleNote_->setVisible(!staleNote_->text().isEmpty());
}

void ClusterWorkspace::fillRobotTable()
{
    const Json clusters = study().value("tool", Json::object()).value("clusters", Json::array());
    robots_->setRowCount(static_cast<int>(clusters.size()));
    for (std::size_t c = 0; c < clusters.size(); ++c)
    {
        const Json& cluster = clusters[c];
        const Json robot = cluster.value("robot", Json::object());
        const int row = static_cast<int>(c);
        robots_->setItem(row, kRobotCluster, readOnlyItem(text(cluster.value("id", std::string()))));
        robots_->setItem(row, kRobotPorts, new QTableWidgetItem(QString::number(cluster.value("ports", 0))));
        robots_->setItem(row, kRobotArms, new QTableWidgetItem(QString::number(robot.value("arms", 0))));
        auto* omega = new QTableWidgetItem(QString::fromStdString(verstak::formatNumber(robot.value("omega_rad_s", 0.0), 5)));
        omega->setToolTip(tr("ω = %1 rad/s = %2π rad/s")
                              .arg(number(robot.value("omega_rad_s", 0.0)))
                              .arg(QString::fromStdString(verstak::formatNumber(robot.value("omega_rad_s", 0.0) / std::numbers::pi, 6))));
        robots_->setItem(row, kRobotOmega, omega);
        robots_->setItem(row, kRobotPick, new QTableWidgetItem(number(robot.value("pick_s", 0.0))));
        robots_->setItem(row, kRobotPlace, new QTableWidgetItem(number(robot.value("place_s", 0.0))));
        robots_->setItem(row, kRobotHome, new QTableWidgetItem(QString::number(robot.value("home_port", 0))));
    }
    // Show every row without a scroll bar: a tool has a handful of clusters.
    robots_->resizeRowsToContents();
    int height = robots_->horizontalHeader()->height() + 2 * robots_->frameWidth();
    for (int r = 0; r < robots_->rowCount(); ++r)
        height += robots_->rowHeight(r);
    robots_->setFixedHeight(height);
}

void ClusterWorkspace::fillLotSizes()
{
    const Json recipes = study().value("recipes", Json::array());
    if (lotSizes_.size() != recipes.size())
    {
        // Rebuilt only when the number of types changes, never from a spin box's own signal.
        while (lotForm_->rowCount() > 0)
            lotForm_->removeRow(0);
        lotSizes_.clear();
        lotLabels_.clear();
        for (std::size_t r = 0; r < recipes.size(); ++r)
        {
            auto* box = new QSpinBox(lotBox_);
            box->setObjectName(QStringLiteral("lotSize%1").arg(r));
            box->setRange(0, 100000);
            box->setKeyboardTracking(false);
            box->setSuffix(tr(" wafers"));
            connect(box, &QSpinBox::valueChanged, this, [this, r](int value) {
                if (!updating_)
                    setLotSize(static_cast<int>(r), value);
            });
            auto* label = new QLabel(lotBox_);
            lotForm_->addRow(label, box);
            lotSizes_.push_back(box);
            lotLabels_.push_back(label);
        }
    }
    for (std::size_t r = 0; r < recipes.size(); ++r)
    {
        lotSizes_[r]->setValue(recipes[r].value("count", 0));
        lotLabels_[r]->setText(tr("Type %1").arg(text(recipes[r].value("type", std::string()))));
    }
}

void ClusterWorkspace::fillRecipeTable()
{
    const Json recipes = study().value("recipes", Json::array());
    int rows = 0;
    for (const auto& r : recipes)
        rows += static_cast<int>(r.value("route", Json::array()).size());
    const int selected = recipes_->currentRow();
    recipes_->setRowCount(rows);
    int row = 0;
    for (std::size_t r = 0; r < recipes.size(); ++r)
    {
        const Json route = recipes[r].value("route", Json::array());
        for (std::size_t k = 0; k < route.size(); ++k, ++row)
        {
            auto* type = readOnlyItem(text(recipes[r].value("type", std::string())));
            type->setData(Qt::UserRole, static_cast<int>(r));
            type->setData(Qt::UserRole + 1, static_cast<int>(k));
            recipes_->setItem(row, 0, type);
            recipes_->setItem(row, 1, readOnlyItem(QString::number(k + 1)));
            recipes_->setItem(row, 2, new QTableWidgetItem(text(route[k].value("module", std::string()))));
            recipes_->setItem(row, 3, new QTableWidgetItem(number(route[k].value("duration_s", 0.0))));
        }
    }
    if (selected >= 0 && selected < rows)
        recipes_->setCurrentCell(selected, 0);
}

// ---- results -----------------------------------------------------------------------------

void ClusterWorkspace::showOutput(const verstak::RunOutput& output)
{
    results_->setOutput(output);
    // The Table 2-like summary is what one looks at first.
    for (int i = 0; i < results_->count(); ++i)
        if (results_->widget(i) == results_->table(QStringLiteral("summary")))
            results_->setCurrentIndex(i);
    const int shown = ganttLayouts_->currentIndex();
    ganttLayouts_->clear();
    for (const auto& layout : output.result.value("layouts", Json::array()))
        ganttLayouts_->addItem(tr("%1 — min %2 s, max %3 s")
                                   .arg(text(layout.value("name", std::string())), number(layout.value("min_lot_time", 0.0)),
                                        number(layout.value("max_lot_time", 0.0))));
    ganttLayouts_->setCurrentIndex(std::clamp(shown, 0, ganttLayouts_->count() - 1));
    showGantt();
    outputStudy_ = study();
    staleNote_->clear();
    staleNote_->hide();
}

int ClusterWorkspace::ganttLayout() const
{
    return ganttLayouts_->currentIndex();
}

void ClusterWorkspace::setGanttLayout(int layout)
{
    ganttLayouts_->setCurrentIndex(layout);
    showGantt();
}

namespace {

/// The wafer types of a run's result (the routes' keys, the same for every layout).
QStringList resultTypes(const Json& result)
{
    QStringList types;
    const Json layouts = result.value("layouts", Json::array());
    if (layouts.empty())
        return types;
    const Json routes = layouts[0].value("routes", Json::object());
    for (const auto& item : routes.items())
        types << text(item.key());
    return types;
}

std::vector<verstak::GanttCategory> typeCategories(const QStringList& types)
{
    std::vector<verstak::GanttCategory> categories;
    for (int i = 0; i < types.size(); ++i)
        categories.push_back({ClusterWorkspace::tr("type %1").arg(types[i]),
                              QColor(verstak::kPlotPalette[static_cast<std::size_t>(i) % verstak::kPlotPalette.size()])});
    return categories;
}

} // namespace

std::vector<verstak::GanttChart> ClusterWorkspace::ganttCharts(int layout) const
{
    const Json& result = lastOutput().result;
    const Json layouts = result.value("layouts", Json::array());
    if (!hasOutput() || !hasIndex(layouts, layout))
        return {};
    const Json& entry = layouts[static_cast<std::size_t>(layout)];
    const QStringList types = resultTypes(result);
    QStringList rows;
    for (const auto& r : result.value("resources", Json::array()))
        rows << text(r.get<std::string>());

    auto chartOf = [&](const char* which, const QString& title, double lotTime) {
        verstak::GanttChart chart;
        chart.title = title;
        chart.rows = rows;
        chart.horizon = lotTime;
        chart.horizonLabel = tr("lot time %1 s").arg(number(lotTime));
        for (const auto& e : entry.value("gantt", Json::object()).value(which, Json::array()))
        {
            const QString resource = text(e.value("resource", std::string()));
            int row = static_cast<int>(chart.rows.indexOf(resource));
            if (row < 0)
            {
                chart.rows << resource; // a resource the list does not name still gets its row
                row = static_cast<int>(chart.rows.size()) - 1;
            }
            const QString type = text(e.value("type", std::string()));
            const int wafer = e.value("wafer", 0);
            const QString action = text(e.value("action", std::string()));
            QString details = tr("wafer %1 (type %2): %3").arg(wafer).arg(type, action);
            if (e.contains("port"))
                details += tr(" at port %1").arg(e["port"].get<int>());
            verstak::GanttBar bar;
            bar.row = row;
            bar.start = e.value("start", 0.0);
            bar.end = e.value("end", 0.0);
            bar.label = QString::number(wafer);
            bar.category = std::max(static_cast<int>(types.indexOf(type)), 0);
            bar.tooltip = details;
            bar.busy = e.value("kind", std::string()) != "wait";
            chart.bars.push_back(bar);
        }
        return chart;
    };
    const QString name = text(entry.value("name", std::string()));
    std::vector<verstak::GanttChart> charts;
    charts.push_back(chartOf("best",
                             tr("Layout %1, best launch order (%2): lot time %3 s")
                                 .arg(name, orderText(entry.value("best_order", Json::array())),
                                      number(entry.value("min_lot_time", 0.0))),
                             entry.value("min_lot_time", 0.0)));
    charts.push_back(chartOf("worst",
                             tr("Layout %1, worst launch order (%2): lot time %3 s")
                                 .arg(name, orderText(entry.value("worst_order", Json::array())),
                                      number(entry.value("max_lot_time", 0.0))),
                             entry.value("max_lot_time", 0.0)));
    // Both charts share the rows (a resource only one of them named is added to the other).
    QStringList all = charts[0].rows;
    for (const QString& row : charts[1].rows)
        if (!all.contains(row))
            all << row;
    for (auto& chart : charts)
    {
        for (auto& bar : chart.bars)
            bar.row = static_cast<int>(all.indexOf(chart.rows[bar.row]));
        chart.rows = all;
    }
    return charts;
}

void ClusterWorkspace::showGantt()
{
    const int layout = ganttLayouts_->currentIndex();
    try
    {
        gantt_->setCategories(typeCategories(resultTypes(lastOutput().result)));
        gantt_->setCharts(ganttCharts(layout));
        gantt_->setExportStem(QStringLiteral("gantt_layout_%1").arg(layout + 1));
    }
    catch (const std::exception& e)
    {
        gantt_->clear();
        emit statusMessage(tr("The Gantt chart cannot be shown: %1").arg(text(e.what())));
    }
}

void ClusterWorkspace::searchLayouts()
{
    const verstak::Command* command = verstak::findCommand(domain(), "search-layout");
    if (!command || searchRunner_->isRunning())
        return;
    try
    {
        validateStudy(study(), source());
    }
    catch (const std::exception& e)
    {
        searchSummary_->setText(tr("Cannot search: %1").arg(text(e.what())));
        return;
    }
    searchSummary_->setText(tr("Searching…"));
    addBestLayout_->setEnabled(false);
    searchRunner_->start(tr("Searching layouts…"), [run = command->run, input = commandInput()](
                                                       verstak::Progress& progress) { return run(input, progress); });
}

void ClusterWorkspace::showLayoutSearch()
{
    const Json& r = layoutSearch_.result;
    const bool found = r.value("found", false);
    addBestLayout_->setEnabled(found);
    if (!found)
    {
        searchSummary_->setText(tr("None of the %1 layouts can finish the lot.").arg(r.value("layouts_total", 0)));
        return;
    }
    const double time = r.value("best_lot_time", 0.0);
    const double bound = r.value("lower_bound", 0.0);
    searchSummary_->setText(tr("Best layout: %1\nlot time %2 s with order %3; its lower bound %4 s (gap %5 %)\n"
                               "%6 layouts: %7 searched, %8 cut by their bound, %9 symmetric to another")
                                .arg(text(r["best_layout"].value("name", std::string())), number(time),
                                     orderText(r.value("best_order", Json::array())), number(bound),
                                     QString::number(bound > 0 ? 100.0 * (time - bound) / bound : 0.0, 'f', 2))
                                .arg(r.value("layouts_total", 0))
                                .arg(r.value("searched", 0))
                                .arg(r.value("cut_by_bound", 0))
                                .arg(r.value("symmetric", 0)) +
                            QStringLiteral("\n") +
                            (r.value("complete", false) ? tr("Proven optimal over all layouts.")
                                                        : tr("Searched part of the layouts only.")));
}

bool ClusterWorkspace::writeReport(const QString& path, QString* error)
{
    if (!hasOutput())
    {
        if (error)
            *error = tr("Run the study first: the report shows the results of the last run.");
        return false;
    }
    const verstak::RunOutput& output = lastOutput();
    verstak::ReportWriter report;
    report.setTitle(text(output.title));
    report.addParameters(output.parameters);
    report.addSection(tr("Results"));
    for (const auto& table : output.tables)
        if (table.id == "summary")
        {
            // The long routes go to a table of their own, so the lot times stay readable.
            verstak::Table times = table;
            verstak::Table routes{"routes", tr("Routes of the wafer types per layout (module(ring))").toStdString(),
                                  {table.columns.front(), table.columns.back()}, {}, true};
            if (times.columns.size() > 2 && times.columns.back().rfind("routes", 0) == 0)
            {
                times.columns.pop_back();
                for (auto& row : times.rows)
                {
                    routes.rows.push_back({row.front(), row.back()});
                    row.pop_back();
                }
            }
            report.addTable(times);
            if (!routes.rows.empty())
                report.addTable(routes);
        }
    for (const auto& figure : output.figures)
        report.addFigure(figure);

    // The Gantt charts of every layout, best order above worst, as in the article.
    verstak::GanttView offscreen;
    offscreen.setCategories(typeCategories(resultTypes(output.result)));
    offscreen.setWaitingLabel(waitingText());
    const int layouts = static_cast<int>(output.result.value("layouts", Json::array()).size());
    for (int i = 0; i < layouts; ++i)
    {
        try
        {
            offscreen.setCharts(ganttCharts(i));
        }
        catch (const std::exception& e)
        {
            if (error)
                *error = text(e.what());
            return false;
        }
        const QString name = text(output.result["layouts"][static_cast<std::size_t>(i)].value("name", std::string()));
        report.addImage(offscreen.renderImage(offscreen.naturalSize(1000), 2.0),
                        tr("Gantt charts of layout %1: the best launch order above, the worst below. Rows: modules, "
                           "link buffers, robot arms with their utilisation; bars: wafers by type (thin: waiting); "
                           "highlighted: the bottleneck row.")
                            .arg(name));
    }
    for (const auto& table : output.tables)
        if (table.inReport && table.id != "summary")
            report.addTable(table);

    if (hasLayoutSearch_)
    {
        report.addSection(tr("Layout search"));
        for (const auto& figure : layoutSearch_.figures)
            report.addFigure(figure);
        for (const auto& table : layoutSearch_.tables)
            if (table.inReport)
                report.addTable(table);
    }
    return report.write(path, error);
}
