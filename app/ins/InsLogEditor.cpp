#include "ins/InsLogEditor.h"

#include "common/error.h"
#include "ins/logs.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace {

const char* const kEstimatorIds[] = {"kf", "akf", "nkf", "nakf"};

QString stringAt(const verstak::Json& s, const char* object, const char* key, const char* fallback)
{
    return QString::fromStdString(s.value(object, verstak::Json::object()).value(key, std::string(fallback)));
}

verstak::ins::ImuFormat imuFormat(const QString& id)
{
    if (id == QLatin1String("rtklib_sf"))
        return verstak::ins::ImuFormat::Sf;
    if (id == QLatin1String("plain_csv"))
        return verstak::ins::ImuFormat::Plain;
    return verstak::ins::ImuFormat::RawWithTag;
}

} // namespace

InsLogEditor::InsLogEditor(QWidget* parent) : QWidget(parent)
{
    auto* column = new QVBoxLayout(this);
    column->setContentsMargins(0, 0, 0, 0);

    auto* files = new QGroupBox(tr("Recorded logs"), this);
    auto* form = new QFormLayout(files);
    auto fileRow = [&](QLineEdit*& edit, QComboBox*& format, const QString& label, const QString& filter, bool imu) {
        edit = new QLineEdit(files);
        edit->setReadOnly(true);
        edit->setObjectName(imu ? QStringLiteral("imu_file") : QStringLiteral("gnss_file"));
        auto* pick = new QPushButton(tr("Import…"), files);
        auto* row = new QWidget(files);
        auto* h = new QHBoxLayout(row);
        h->setContentsMargins(0, 0, 0, 0);
        h->addWidget(edit, 1);
        h->addWidget(pick);
        form->addRow(label, row);
        format = new QComboBox(files);
        form->addRow(imu ? tr("IMU format") : tr("GNSS format"), format);
        connect(pick, &QPushButton::clicked, this, [this, edit, label, filter, imu] {
            const QString path = QFileDialog::getOpenFileName(this, label, absolute(edit->text()), filter);
            if (!path.isEmpty())
                imu ? importImu(path) : importGnss(path);
        });
    };
    fileRow(imuFile_, imuFormat_, tr("IMU log"), tr("IMU logs (*.csv);;All files (*)"), true);
    imuFormat_->addItem(tr("RTKLIB raw CSV + .tag (g, °/s, ms counter)"), QStringLiteral("rtklib_raw"));
    imuFormat_->addItem(tr("RTKLIB _sf.csv (GPST, g, rad/s)"), QStringLiteral("rtklib_sf"));
    imuFormat_->addItem(tr("Plain CSV (t_s, gyro rad/s, accel m/s²)"), QStringLiteral("plain_csv"));
    fileRow(gnssFile_, gnssFormat_, tr("GNSS solution"), tr("GNSS solutions (*.pos *.csv);;All files (*)"), false);
    gnssFormat_->addItem(tr("RTKLIB .pos"), QStringLiteral("rtklib_pos"));
    gnssFormat_->addItem(tr("Plain CSV (t_s, lat, lon, h, v NED)"), QStringLiteral("plain_csv"));
    status_ = new QLabel(files);
    status_->setWordWrap(true);
    status_->setObjectName(QStringLiteral("importStatus"));
    form->addRow(status_);
    column->addWidget(files);

    auto* alignment = new QGroupBox(tr("Alignment"), this);
    auto* alignForm = new QFormLayout(alignment);
    addNumber(alignForm, tr("At rest for"), QStringLiteral("/alignment/static_s"), 0.5, 3600, 1, 10, tr(" s"));
    heading_ = new QComboBox(alignment);
    heading_->addItem(tr("From the GNSS velocity once moving"), QStringLiteral("gnss_velocity"));
    heading_->addItem(tr("Given"), QStringLiteral("given"));
    heading_->addItem(tr("Gyrocompassing (navigation-grade gyros)"), QStringLiteral("gyrocompass"));
    alignForm->addRow(tr("Heading"), heading_);
    addNumber(alignForm, tr("Given heading"), QStringLiteral("/alignment/heading_deg"), -360, 360, 2, 0, tr(" °"));
    addNumber(alignForm, tr("Heading fit over"), QStringLiteral("/alignment/fit_s"), 1, 600, 1, 5, tr(" s"));
    column->addWidget(alignment);

    auto* filter = new QGroupBox(tr("Loosely coupled filter (INS − GNSS position and velocity)"), this);
    auto* filterForm = new QFormLayout(filter);
    addNumber(filterForm, tr("Accel. VRW"), QStringLiteral("/filter/accel_vrw_mps_rthr"), 1e-4, 100, 4, 1.2, tr(" m/s/√h"));
    addNumber(filterForm, tr("Gyro ARW"), QStringLiteral("/filter/gyro_arw_dprh"), 1e-4, 1000, 4, 6.9, tr(" °/√h"));
    addNumber(filterForm, tr("Accel. bias 1σ"), QStringLiteral("/filter/accel_bias_sigma_mg"), 1e-3, 1000, 3, 10, tr(" mg"));
    addNumber(filterForm, tr("Gyro bias 1σ"), QStringLiteral("/filter/gyro_bias_sigma_dps"), 1e-6, 100, 4, 0.11, tr(" °/s"));
    addNumber(filterForm, tr("Initial heading 1σ"), QStringLiteral("/filter/heading_sigma_deg"), 0.01, 90, 2, 5.7, tr(" °"));
    addNumber(filterForm, tr("GNSS position σ at least"), QStringLiteral("/filter/position_floor_m"), 1e-3, 1000, 3, 0.1,
              tr(" m"));
    addNumber(filterForm, tr("GNSS velocity σ at least"), QStringLiteral("/filter/velocity_floor_mps"), 1e-4, 100, 3, 0.05,
              tr(" m/s"));
    column->addWidget(filter);

    auto* est = new QGroupBox(tr("Estimators"), this);
    auto* estForm = new QFormLayout(est);
    for (const QString& label : {tr("KF — open loop, the INS runs free"), tr("AKF — open loop, adaptive"),
                                 tr("NKF — closed loop, the errors fed back"), tr("NAKF — closed loop, adaptive")})
    {
        auto* box = new QCheckBox(label, est);
        estimators_.push_back(box);
        estForm->addRow(box);
        connect(box, &QCheckBox::toggled, this, [this] { changed(tr("Choose estimators")); });
    }
    addNumber(estForm, tr("Innovation window"), QStringLiteral("/adaptive/window"), 0, 100000, 0, 20, tr(" updates"));
    column->addWidget(est);

    auto* outages = new QGroupBox(tr("GNSS outages cut out of the log"), this);
    auto* outageForm = new QFormLayout(outages);
    addNumber(outageForm, tr("Start"), QStringLiteral("/outages/start_s"), 0, 1e6, 1, 40, tr(" s"));
    outageLengths_ = new QLineEdit(outages);
    outageLengths_->setObjectName(QStringLiteral("outage_lengths"));
    outageLengths_->setToolTip(tr("Lengths in seconds, separated by commas; each is a separate run"));
    outageForm->addRow(tr("Lengths, s"), outageLengths_);
    connect(outageLengths_, &QLineEdit::editingFinished, this, [this] { changed(tr("Change the outages")); });
    column->addWidget(outages);

    connect(heading_, &QComboBox::currentIndexChanged, this, [this] {
        if (auto* given = findChild<QDoubleSpinBox*>(QStringLiteral("/alignment/heading_deg")))
            given->setEnabled(heading_->currentData() == QLatin1String("given"));
    });
    for (QComboBox* combo : {imuFormat_, gnssFormat_, heading_})
        connect(combo, &QComboBox::currentIndexChanged, this, [this] { changed(tr("Change a choice")); });
}

void InsLogEditor::addNumber(QFormLayout* form, const QString& label, const QString& pointer, double lo, double hi,
                             int decimals, double fallback, const QString& suffix)
{
    numbers_.add(form, label, pointer, lo, hi, decimals, fallback, suffix,
                 [this](const QString& what) { changed(tr("Change %1").arg(what)); });
}

QString InsLogEditor::absolute(const QString& file) const
{
    if (file.isEmpty() || QFileInfo(file).isAbsolute() || studyPath_.isEmpty())
        return file;
    return QDir::cleanPath(QFileInfo(studyPath_).dir().filePath(file));
}

void InsLogEditor::show(const verstak::Json& study, const QString& studyPath)
{
    study_ = study;
    studyPath_ = studyPath;
    updating_ = true;
    numbers_.show(study);
    imuFile_->setText(stringAt(study, "log", "imu_file", ""));
    gnssFile_->setText(stringAt(study, "log", "gnss_file", ""));
    imuFormat_->setCurrentIndex(std::max(0, imuFormat_->findData(stringAt(study, "log", "imu_format", "rtklib_raw"))));
    gnssFormat_->setCurrentIndex(std::max(0, gnssFormat_->findData(stringAt(study, "log", "gnss_format", "rtklib_pos"))));
    heading_->setCurrentIndex(std::max(0, heading_->findData(stringAt(study, "alignment", "heading", "gnss_velocity"))));
    QStringList lengths;
    for (const auto& l : study.value("outages", verstak::Json::object()).value("lengths_s", verstak::Json::array()))
        if (l.is_number())
            lengths << QString::number(l.get<double>());
    outageLengths_->setText(lengths.join(QStringLiteral(", ")));
    if (auto* given = findChild<QDoubleSpinBox*>(QStringLiteral("/alignment/heading_deg")))
        given->setEnabled(heading_->currentData() == QLatin1String("given"));
    const verstak::Json chosen =
        study.value("estimators", verstak::Json(std::vector<std::string>(std::begin(kEstimatorIds), std::end(kEstimatorIds))));
    for (int i = 0; i < estimators_.size(); ++i)
        estimators_[i]->setChecked(std::find(chosen.begin(), chosen.end(), kEstimatorIds[i]) != chosen.end());
    updating_ = false;
}

verstak::Json InsLogEditor::fromEditors() const
{
    verstak::Json s = study_;
    // The heading is given only when chosen (the study refuses heading_deg otherwise unused).
    const bool given = heading_->currentData() == QLatin1String("given");
    if (!given && s.contains("alignment"))
        s["alignment"].erase("heading_deg");
    numbers_.write(s, [given](const QString& p) { return !given && p == QLatin1String("/alignment/heading_deg"); });
    s["log"]["imu_format"] = imuFormat_->currentData().toString().toStdString();
    s["log"]["gnss_format"] = gnssFormat_->currentData().toString().toStdString();
    s["alignment"]["heading"] = heading_->currentData().toString().toStdString();
    verstak::Json lengths = verstak::Json::array();
    for (const QString& part : outageLengths_->text().split(QLatin1Char(','), Qt::SkipEmptyParts))
    {
        bool ok = false;
        const double v = part.trimmed().toDouble(&ok);
        lengths.push_back(ok ? verstak::Json(v) : verstak::Json(part.trimmed().toStdString()));
    }
    s["outages"]["lengths_s"] = lengths;
    verstak::Json chosen = verstak::Json::array();
    for (int i = 0; i < estimators_.size(); ++i)
        if (estimators_[i]->isChecked())
            chosen.push_back(kEstimatorIds[i]);
    s["estimators"] = chosen;
    return s;
}

void InsLogEditor::changed(const QString& description)
{
    if (!updating_)
        emit edited(fromEditors(), description);
}

bool InsLogEditor::importFile(const QString& path, const char* key, const QString& description,
                              const std::function<QString()>& read)
{
    try
    {
        const QString summary = read();
        status_->setStyleSheet(QString());
        status_->setText(summary);
        verstak::Json study = fromEditors();
        study["log"][key] = path.toStdString();
        emit edited(study, description);
        return true;
    }
    catch (const verstak::InputError& e)
    {
        status_->setStyleSheet(QStringLiteral("color: #b00020;"));
        status_->setText(QString::fromStdString(e.what()));
        return false;
    }
}

bool InsLogEditor::importImu(const QString& path)
{
    return importFile(path, "imu_file", tr("Import the IMU log"), [&] {
        const auto log = verstak::ins::readImuLog(path.toStdString(), imuFormat(imuFormat_->currentData().toString()));
        const auto& s = log.samples;
        const double duration = s.back().t - s.front().t;
        return tr("IMU: %1 samples, %2 Hz, %3 s")
            .arg(s.size())
            .arg(duration > 0 ? static_cast<double>(s.size() - 1) / duration : 0.0, 0, 'f', 1)
            .arg(duration, 0, 'f', 1);
    });
}

bool InsLogEditor::importGnss(const QString& path)
{
    return importFile(path, "gnss_file", tr("Import the GNSS solution"), [&] {
        const bool plain = gnssFormat_->currentData() == QLatin1String("plain_csv");
        const auto log = verstak::ins::readGnssLog(path.toStdString(),
                                                   plain ? verstak::ins::GnssFormat::Plain : verstak::ins::GnssFormat::Pos);
        return tr("GNSS: %1 fixes over %2 s").arg(log.fixes.size()).arg(log.fixes.back().t - log.fixes.front().t, 0, 'f', 1);
    });
}
