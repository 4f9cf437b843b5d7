#include "ins/InsWorkspace.h"

#include "ResultsView.h"
#include "ins/InsLogEditor.h"
#include "shell/StudyFile.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QStackedWidget>
#include <QTableWidget>
#include <QVBoxLayout>

namespace {

const char* const kEstimatorIds[] = {"kf", "akf", "nkf", "nakf", "gmdh_nkf"};

verstak::Json::json_pointer pointerOf(const QString& path)
{
    return verstak::Json::json_pointer(path.toStdString());
}

double numberAt(const verstak::Json& study, const QString& path, double fallback)
{
    const auto p = pointerOf(path);
    return study.contains(p) && study.at(p).is_number() ? study.at(p).get<double>() : fallback;
}

/// Rows of numbers from a table of numeric cells.
verstak::Json tableRows(const QTableWidget* table)
{
    verstak::Json rows = verstak::Json::array();
    for (int r = 0; r < table->rowCount(); ++r)
    {
        verstak::Json row = verstak::Json::array();
        for (int c = 0; c < table->columnCount(); ++c)
        {
            const QTableWidgetItem* item = table->item(r, c);
            bool ok = false;
            const double v = item ? item->text().toDouble(&ok) : 0.0;
            row.push_back(ok ? verstak::Json(v) : verstak::Json(item ? item->text().toStdString() : std::string()));
        }
        rows.push_back(row);
    }
    return rows;
}

void setRows(QTableWidget* table, const std::vector<std::vector<QString>>& rows)
{
    table->setRowCount(static_cast<int>(rows.size()));
    for (int r = 0; r < table->rowCount(); ++r)
        for (int c = 0; c < table->columnCount(); ++c)
            table->setItem(r, c, new QTableWidgetItem(rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]));
}

} // namespace

InsWorkspace::InsWorkspace(QWidget* parent) : Workspace("ins", parent), results_(new ResultsView(this))
{
    setObjectName(QStringLiteral("InsWorkspace"));
    setupLayout(buildEditor(), 500, results_, {540, 1060});
}

void InsWorkspace::addNumber(QFormLayout* form, const QString& label, const QString& pointer, double lo, double hi,
                             int decimals, double fallback, const QString& suffix)
{
    numbers_.add(form, label, pointer, lo, hi, decimals, fallback, suffix,
                 [this](const QString& what) { editorsChanged(tr("Change %1").arg(what)); });
}

QTableWidget* InsWorkspace::addTable(QWidget* parent, const QStringList& headers, const QString& addText)
{
    auto* table = new QTableWidget(0, static_cast<int>(headers.size()), parent);
    table->setHorizontalHeaderLabels(headers);
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table->verticalHeader()->setVisible(false);
    table->setMinimumHeight(110);
    table->setMaximumHeight(160);
    connect(table, &QTableWidget::itemChanged, this, [this] { editorsChanged(tr("Edit a table")); });
    auto* buttons = new QWidget(parent);
    auto* row = new QHBoxLayout(buttons);
    row->setContentsMargins(0, 0, 0, 0);
    auto* add = new QPushButton(addText, buttons);
    auto* remove = new QPushButton(tr("Remove"), buttons);
    row->addWidget(add);
    row->addWidget(remove);
    row->addStretch(1);
    connect(add, &QPushButton::clicked, this, [this, table] {
        updating_ = true;
        const int r = table->rowCount();
        table->insertRow(r);
        for (int c = 0; c < table->columnCount(); ++c)
            table->setItem(r, c, new QTableWidgetItem(QStringLiteral("0")));
        if (table == outages_ && table->columnCount() == 2)
            table->item(r, 1)->setText(QStringLiteral("10"));
        if (table == segments_)
            table->item(r, 0)->setText(QStringLiteral("60"));
        updating_ = false;
        editorsChanged(tr("Add a row"));
    });
    connect(remove, &QPushButton::clicked, this, [this, table] {
        const int r = table->currentRow() >= 0 ? table->currentRow() : table->rowCount() - 1;
        if (r < 0)
            return;
        table->removeRow(r);
        editorsChanged(tr("Remove a row"));
    });
    table->setProperty("buttons", QVariant::fromValue<QObject*>(buttons));
    return table;
}

QWidget* InsWorkspace::buildEditor()
{
    auto* panel = new QWidget;
    auto* column = new QVBoxLayout(panel);
    column->addWidget(createExamplesBox(panel));
    kind_ = new QComboBox(panel);
    kind_->setObjectName(QStringLiteral("studyKind"));
    kind_->addItem(tr("Simulated INS errors and GNSS aiding"));
    kind_->addItem(tr("Recorded IMU and GNSS logs"));
    column->addWidget(kind_);
    column->addWidget(createStudyBox(panel));
    editors_ = new QStackedWidget(panel);
    editors_->addWidget(buildSimulationEditor(editors_));
    logEditor_ = new InsLogEditor(editors_);
    editors_->addWidget(logEditor_);
    column->addWidget(editors_);
    column->addStretch(1);
    // The stack is as tall as the page shown, not as the tallest page.
    connect(editors_, &QStackedWidget::currentChanged, this, [this](int current) {
        for (int i = 0; i < editors_->count(); ++i)
            editors_->widget(i)->setSizePolicy(QSizePolicy::Preferred, i == current ? QSizePolicy::Preferred : QSizePolicy::Ignored);
        editors_->adjustSize();
    });
    connect(logEditor_, &InsLogEditor::edited, this,
            [this](const verstak::Json& edited, const QString& description) { commitIfValid(edited, description); });
    // Long choices must not widen the editor past its column.
    for (QComboBox* combo : panel->findChildren<QComboBox*>())
    {
        combo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        combo->setMinimumContentsLength(18);
    }
    // Another kind of study starts from its template: a new simulation or the walking-log example.
    connect(kind_, &QComboBox::activated, this, [this](int index) {
        if (index == editors_->currentIndex())
            return;
        try
        {
            const QString example = QStringLiteral(":/studies/ins/walk.json");
            index == 0 ? loadStudy(newStudy(), QString()) : loadStudy(studyfile::read(example), example);
        }
        catch (const std::exception& e)
        {
            kind_->setCurrentIndex(editors_->currentIndex());
            emit statusMessage(QString::fromStdString(e.what()));
        }
    });
    return panel;
}

QWidget* InsWorkspace::buildSimulationEditor(QWidget* parent)
{
    auto* panel = new QWidget(parent);
    auto* column = new QVBoxLayout(panel);
    column->setContentsMargins(0, 0, 0, 0);

    auto* scenario = new QGroupBox(tr("Scenario"), panel);
    auto* form = new QFormLayout(scenario);
    model_ = new QComboBox(scenario);
    model_->addItem(tr("One horizontal channel (δV, Φ, ε, B)"), QStringLiteral("channel"));
    model_->addItem(tr("Platform, 8 states (δV_E, δV_N, Φ_E, Φ_N, Φ_H, ε)"), QStringLiteral("platform"));
    form->addRow(tr("Error model"), model_);
    truthModel_ = new QComboBox(scenario);
    truthModel_->addItem(tr("Nonlinear (RK4 + sensor noise)"), QStringLiteral("nonlinear"));
    truthModel_->addItem(tr("Linear Gaussian (what a KF assumes)"), QStringLiteral("linear"));
    form->addRow(tr("True errors"), truthModel_);
    addNumber(form, tr("Duration"), QStringLiteral("/duration_s"), 1, 1e6, 1, 350, tr(" s"));
    addNumber(form, tr("Step"), QStringLiteral("/step_s"), 1e-4, 10, 4, 0.01, tr(" s"));
    addNumber(form, tr("Seed"), QStringLiteral("/seed"), 0, 2e9, 0, 1);
    addNumber(form, tr("Monte Carlo runs"), QStringLiteral("/monte_carlo_runs"), 1, 10000, 0, 1);
    addNumber(form, tr("Stored series"), QStringLiteral("/output_rate_hz"), 0.001, 1000, 3, 10, tr(" Hz"));
    column->addWidget(scenario);

    auto* motion = new QGroupBox(tr("Trajectory"), panel);
    auto* motionForm = new QFormLayout(motion);
    addNumber(motionForm, tr("Latitude"), QStringLiteral("/trajectory/latitude_deg"), -85, 85, 4, 55.75, tr(" °"));
    addNumber(motionForm, tr("Speed"), QStringLiteral("/trajectory/speed_mps"), 0, 3000, 2, 0, tr(" m/s"));
    addNumber(motionForm, tr("Heading"), QStringLiteral("/trajectory/heading_deg"), -360, 360, 2, 0, tr(" °"));
    segments_ = addTable(motion, {tr("duration, s"), tr("accel., m/s²"), tr("turn, °/s")}, tr("Add segment"));
    segments_->setToolTip(tr("Segments of constant along-track acceleration and turn rate; after the last one the "
                             "motion goes on uniformly"));
    motionForm->addRow(segments_);
    motionForm->addRow(qobject_cast<QWidget*>(segments_->property("buttons").value<QObject*>()));
    column->addWidget(motion);

    auto sensors = [&](const QString& title, const QString& root, bool filter) {
        auto* box = new QGroupBox(title, panel);
        auto* f = new QFormLayout(box);
        if (filter)
        {
            discretisation_ = new QComboBox(box);
            discretisation_->addItem(tr("Euler, Φ = I + F·T (the article's (11))"), QStringLiteral("euler"));
            discretisation_->addItem(tr("Exact, e^(F·T) and Van Loan"), QStringLiteral("exact"));
            f->addRow(tr("Discretisation"), discretisation_);
        }
        addNumber(f, filter ? tr("Accel. bias 1σ") : tr("Accel. bias"), root + "/accel_bias_mg", -100, 100, 4, 0,
                  tr(" mg"));
        addNumber(f, tr("Accel. VRW"), root + "/accel_vrw_mps_rthr", 0, 100, 4, 0, tr(" m/s/√h"));
        addNumber(f, filter ? tr("Gyro bias 1σ") : tr("Gyro bias"), root + "/gyro_bias_dph", -36000, 36000, 4, 0,
                  tr(" °/h"));
        addNumber(f, tr("Gyro ARW"), root + "/gyro_arw_dprh", 0, 100, 4, 0, tr(" °/√h"));
        addNumber(f, tr("Markov drift σ"), root + "/gyro_markov_sigma_dph", 0, 36000, 4, 0, tr(" °/h"));
        addNumber(f, tr("Markov drift τ"), root + "/gyro_markov_tau_s", 1, 1e7, 1, 3600, tr(" s"));
        if (filter)
        {
            addNumber(f, tr("Initial σ of δV"), QStringLiteral("/filter/initial_sigma/velocity_mps"), 1e-4, 1000, 4, 0.1,
                      tr(" m/s"));
            addNumber(f, tr("Initial σ of tilt"), QStringLiteral("/filter/initial_sigma/tilt_arcmin"), 1e-4, 600, 3, 1,
                      tr(" ′"));
            addNumber(f, tr("Initial σ of azimuth"), QStringLiteral("/filter/initial_sigma/azimuth_arcmin"), 1e-4, 3600,
                      3, 10, tr(" ′"));
            addNumber(f, tr("GNSS σ assumed"), QStringLiteral("/filter/gnss_velocity_sigma_mps"), 1e-4, 100, 4, 0.1,
                      tr(" m/s"));
        }
        else
        {
            addNumber(f, tr("Initial δV"), QStringLiteral("/initial_errors/velocity_mps"), -1000, 1000, 4, 0, tr(" m/s"));
            addNumber(f, tr("Initial tilt"), QStringLiteral("/initial_errors/tilt_arcmin"), -600, 600, 3, 0, tr(" ′"));
            addNumber(f, tr("Initial azimuth"), QStringLiteral("/initial_errors/azimuth_arcmin"), -3600, 3600, 3, 0,
                      tr(" ′"));
        }
        column->addWidget(box);
    };
    sensors(tr("True sensors and initial errors"), QStringLiteral("/truth/sensors"), false);

    auto* gnss = new QGroupBox(tr("GNSS aiding (INS − GNSS velocity)"), panel);
    auto* gnssForm = new QFormLayout(gnss);
    addNumber(gnssForm, tr("Period"), QStringLiteral("/gnss/period_s"), 0, 3600, 3, 1, tr(" s"));
    addNumber(gnssForm, tr("Velocity noise σ"), QStringLiteral("/gnss/velocity_sigma_mps"), 1e-4, 100, 4, 0.1,
              tr(" m/s"));
    outages_ = addTable(gnss, {tr("outage start, s"), tr("end, s")}, tr("Add outage"));
    gnssForm->addRow(outages_);
    gnssForm->addRow(qobject_cast<QWidget*>(outages_->property("buttons").value<QObject*>()));
    column->addWidget(gnss);

    sensors(tr("What the filters assume"), QStringLiteral("/filter/sensors"), true);

    auto* est = new QGroupBox(tr("Estimators"), panel);
    auto* estForm = new QFormLayout(est);
    const QStringList labels = {tr("KF"), tr("AKF — adaptive covariance (17)–(19)"), tr("NKF — EKF on the nonlinear model"),
                                tr("NAKF — adaptive NKF"), tr("GMDH-NKF — GMDH model switched in by the divergence indicator")};
    for (const QString& label : labels)
    {
        auto* box = new QCheckBox(label, est);
        estimators_.push_back(box);
        estForm->addRow(box);
        connect(box, &QCheckBox::toggled, this, [this] { editorsChanged(tr("Choose estimators")); });
    }
    adapt_ = new QComboBox(est);
    adapt_->addItem(tr("Q from the innovations (17)"), QStringLiteral("Q"));
    adapt_->addItem(tr("R from the innovations"), QStringLiteral("R"));
    estForm->addRow(tr("Adaptive filters estimate"), adapt_);
    addNumber(estForm, tr("Innovation window (0 = all)"), QStringLiteral("/adaptive/window"), 0, 100000, 0, 0);
    addNumber(estForm, tr("Indicator window"), QStringLiteral("/indicator/window"), 1, 10000, 0, 10, tr(" updates"));
    addNumber(estForm, tr("Indicator false alarm"), QStringLiteral("/indicator/false_alarm"), 1e-12, 0.5, 8, 1e-4);
    addNumber(estForm, tr("GMDH sample"), QStringLiteral("/gmdh/sample_s"), 1, 3600, 1, 30, tr(" s"));
    addNumber(estForm, tr("GMDH renewal"), QStringLiteral("/gmdh/renewal_s"), 0.01, 3600, 2, 3, tr(" s"));
    addNumber(estForm, tr("GMDH horizon"), QStringLiteral("/gmdh/horizon_s"), 0, 3600, 1, 30, tr(" s"));
    column->addWidget(est);

    for (QComboBox* combo : {model_, truthModel_, discretisation_, adapt_})
        connect(combo, &QComboBox::currentIndexChanged, this, [this] { editorsChanged(tr("Change a choice")); });
    return panel;
}

verstak::Json InsWorkspace::newStudy() const
{
    return verstak::Json::parse(R"({
      "verstak": 1, "domain": "ins", "name": "New INS study",
      "description": "One horizontal channel at rest, GNSS velocity every second.",
      "model": "channel", "duration_s": 300, "step_s": 0.01, "seed": 1,
      "truth": {"sensors": {"accel_bias_mg": 0.1, "gyro_bias_dph": 0.05, "gyro_markov_sigma_dph": 0.05,
                            "gyro_markov_tau_s": 600, "accel_vrw_mps_rthr": 0.02, "gyro_arw_dprh": 0.005}},
      "initial_errors": {"velocity_mps": 0.2, "tilt_arcmin": 1},
      "gnss": {"period_s": 1, "velocity_sigma_mps": 0.1},
      "estimators": ["kf", "akf", "nkf", "nakf", "gmdh_nkf"]})");
}

verstak::PlotView* InsWorkspace::currentPlot() const
{
    return results_->currentPlot();
}

bool InsWorkspace::mirrorResourceExample()
{
    const verstak::Json& s = study();
    if (!source().startsWith(QLatin1Char(':')) || !s.contains("log"))
        return false;
    const QDir mirror(QDir::temp().filePath(QStringLiteral("verstak-examples")));
    const QString studyCopy = mirror.filePath(source().mid(2));
    QStringList files;
    for (const char* key : {"imu_file", "gnss_file"})
        files << QString::fromStdString(s["log"].value(key, std::string()));
    if (s["log"].value("imu_format", std::string("rtklib_raw")) == "rtklib_raw")
        files << files.front() + QStringLiteral(".tag");
    for (const QString& relative : files)
    {
        const QString resource = QDir::cleanPath(QFileInfo(source()).dir().filePath(relative));
        const QString copy = QDir::cleanPath(QFileInfo(studyCopy).dir().filePath(relative));
        QDir().mkpath(QFileInfo(copy).path());
        if (!QFile::exists(resource) || (!QFile::exists(copy) && !QFile::copy(resource, copy)))
            return false;
        QFile::setPermissions(copy, QFile::ReadOwner | QFile::WriteOwner);
    }
    QDir().mkpath(QFileInfo(studyCopy).path());
    QFile::remove(studyCopy);
    QFile::copy(source(), studyCopy);
    const verstak::Json copy = s;
    QMetaObject::invokeMethod(this, [this, copy, studyCopy] { loadStudy(copy, studyCopy); }, Qt::QueuedConnection);
    return true;
}

void InsWorkspace::showStudy()
{
    const verstak::Json& s = study();
    showStudyHeader();
    const bool log = s.contains("log");
    kind_->setCurrentIndex(log ? 1 : 0);
    editors_->setCurrentIndex(log ? 1 : 0);
    if (log)
    {
        if (!mirrorResourceExample())
            logEditor_->show(s, source());
        updateValidation();
        return;
    }
    updating_ = true;
    // The filter's grade defaults to the truth's, its GNSS σ to the simulated one.
    numbers_.show(s, [&s](const QString& pointer, double fallback) {
        if (pointer.startsWith(QLatin1String("/filter/sensors/")))
            return numberAt(s, QStringLiteral("/truth/sensors/") + pointer.section(QLatin1Char('/'), -1), fallback);
        if (pointer == QLatin1String("/filter/gnss_velocity_sigma_mps"))
            return numberAt(s, QStringLiteral("/gnss/velocity_sigma_mps"), fallback);
        return fallback;
    });
    model_->setCurrentIndex(s.value("model", std::string("platform")) == "channel" ? 0 : 1);
    truthModel_->setCurrentIndex(s.value("truth", verstak::Json::object()).value("model", std::string()) == "linear");
    discretisation_->setCurrentIndex(s.value("filter", verstak::Json::object()).value("discretisation", std::string()) ==
                                     "exact");
    adapt_->setCurrentIndex(s.value("adaptive", verstak::Json::object()).value("adapt", std::string("Q")) == "R");
    std::vector<std::vector<QString>> rows;
    for (const auto& seg : s.value("trajectory", verstak::Json::object()).value("segments", verstak::Json::array()))
        rows.push_back({QString::number(seg.value("duration_s", 0.0)), QString::number(seg.value("accel_mps2", 0.0)),
                        QString::number(seg.value("turn_rate_dps", 0.0))});
    setRows(segments_, rows);
    rows.clear();
    for (const auto& o : s.value("gnss", verstak::Json::object()).value("outages", verstak::Json::array()))
        if (o.is_array() && o.size() == 2)
            rows.push_back({QString::number(o[0].get<double>()), QString::number(o[1].get<double>())});
    setRows(outages_, rows);
    const verstak::Json chosen = s.value("estimators", verstak::Json(std::vector<std::string>(std::begin(kEstimatorIds),
                                                                                            std::end(kEstimatorIds))));
    for (int i = 0; i < estimators_.size(); ++i)
        estimators_[i]->setChecked(std::find(chosen.begin(), chosen.end(), kEstimatorIds[i]) != chosen.end());
    updating_ = false;
    updateValidation();
}

verstak::Json InsWorkspace::studyFromEditors() const
{
    verstak::Json s = study(); // keep what this editor does not show
    numbers_.write(s);
    s["model"] = model_->currentData().toString().toStdString();
    s["truth"]["model"] = truthModel_->currentData().toString().toStdString();
    s["filter"]["discretisation"] = discretisation_->currentData().toString().toStdString();
    s["adaptive"]["adapt"] = adapt_->currentData().toString().toStdString();
    verstak::Json segments = verstak::Json::array();
    for (const auto& row : tableRows(segments_))
        segments.push_back({{"duration_s", row[0]}, {"accel_mps2", row[1]}, {"turn_rate_dps", row[2]}});
    s["trajectory"]["segments"] = segments;
    s["gnss"]["outages"] = tableRows(outages_);
    verstak::Json chosen = verstak::Json::array();
    for (int i = 0; i < estimators_.size(); ++i)
        if (estimators_[i]->isChecked())
            chosen.push_back(kEstimatorIds[i]);
    s["estimators"] = chosen;
    return s;
}

void InsWorkspace::editorsChanged(const QString& description)
{
    if (updating_)
        return;
    commitEdit(studyFromEditors(), description);
}

void InsWorkspace::commitEdit(const verstak::Json& edited, const QString& description)
{
    commitIfValid(edited, description);
}

void InsWorkspace::showOutput(const verstak::RunOutput& output)
{
    results_->setOutput(output);
}
