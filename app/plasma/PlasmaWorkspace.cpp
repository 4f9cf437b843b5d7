#include "plasma/PlasmaWorkspace.h"

#include "AlarmList.h"
#include "Historian.h"
#include "HistorianJournals.h"
#include "LiveSession.h"
#include "PlotView.h"
#include "ReportWriter.h"
#include "ResultsView.h"
#include "TableWidgets.h"
#include "TaskRunner.h"
#include "TrendView.h"
#include "plasma/SoundCardCapture.h"
#include "shell/StudyFile.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSlider>
#include <QSplitter>
#include <QStandardPaths>
#include <QTabWidget>
#include <QVBoxLayout>

#include <qcustomplot.h>

#include <cmath>
#include <limits>

using namespace verstak::plasma;

namespace {

QString number(double v, int digits = 4) { return verstak::shortNumber(v, digits); }

/// The files a study refers to relative to itself (the replayed recording, the trials'
/// series and every frame of their frame folders, listed in `studyDir`).
QStringList referencedFiles(const verstak::Json& s, const QDir& studyDir)
{
    QStringList files;
    auto relative = [&files](const std::string& path) {
        const QString file = QString::fromStdString(path);
        if (!file.isEmpty() && QFileInfo(file).isRelative())
            files << file;
    };
    if (s.contains("acquisition") && s["acquisition"].value("source", std::string()) == "replay")
        relative(s["acquisition"].value("replay_file", std::string()));
    if (s.contains("trials") && s["trials"].is_array())
        for (const verstak::Json& trial : s["trials"]) {
            if (!trial.is_object())
                continue;
            for (const char* series : {"temperature", "diameters"})
                if (trial.contains(series) && trial[series].is_object())
                    relative(trial[series].value("file", std::string()));
            if (trial.contains("frames") && trial["frames"].is_object()) {
                const QString folder = QString::fromStdString(trial["frames"].value("folder", std::string()));
                if (!folder.isEmpty() && QFileInfo(folder).isRelative())
                    for (const QString& frame : QDir(studyDir.filePath(folder)).entryList(QDir::Files, QDir::Name))
                        files << folder + QLatin1Char('/') + frame;
            }
        }
    return files;
}

QLabel* readout(QWidget* parent, const QString& name)
{
    auto* label = new QLabel(QStringLiteral("—"), parent);
    label->setObjectName(name);
    QFont font = label->font();
    font.setPointSizeF(font.pointSizeF() * 1.5);
    font.setBold(true);
    label->setFont(font);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return label;
}

verstak::TrendPen pen(const QString& tag, const QString& description, const QString& unit)
{
    verstak::TrendPen p;
    p.tag = tag;
    p.description = description;
    p.unit = unit;
    return p;
}

verstak::Figure figure(const std::string& id, const QString& title, const std::string& x, const std::string& y)
{
    verstak::Figure f;
    f.id = id;
    f.title = title.toStdString();
    f.xLabel = x;
    f.yLabel = y;
    return f;
}

verstak::Series series(const std::string& name, std::vector<double> x, std::vector<double> y)
{
    verstak::Series s;
    s.name = name;
    s.x = std::move(x);
    s.y = std::move(y);
    return s;
}

} // namespace

PlasmaWorkspace::PlasmaWorkspace(QWidget* parent) : LiveWorkspace("plasma", parent)
{
    setObjectName(QStringLiteral("PlasmaWorkspace"));
    tabs_ = new QTabWidget(this);
    tabs_->addTab(buildLiveViews(), tr("Live"));
    tabs_->addTab(alarmList(), alarmList()->title());
    connect(alarmList(), &verstak::AlarmList::countChanged, this,
            [this] { tabs_->setTabText(tabs_->indexOf(alarmList()), alarmList()->title()); });
    tabs_->addTab(journals(), tr("Journals"));
    connect(tabs_, &QTabWidget::currentChanged, this, [this](int index) {
        if (tabs_->widget(index) == journals())
            refreshJournals();
    });
    results_ = new ResultsView(tabs_);
    tabs_->addTab(results_, tr("Run results"));
    setupLayout(buildEditor(), 360, tabs_, {380, 1220}, tr("Run the study (batch, F5)"), buildLiveControls());
    connect(taskRunner(), &TaskRunner::finished, this, [this] { tabs_->setCurrentWidget(results_); });
}

PlasmaWorkspace::~PlasmaWorkspace()
{
    stopLive();
    if (capture_)
        capture_->stop();
}

verstak::Json PlasmaWorkspace::newStudy() const
{
    const QStringList examples = exampleStudies();
    for (const QString& path : examples)
        if (path.contains(QLatin1String("hardening_run"))) {
            verstak::Json study = studyfile::read(path);
            study["name"] = tr("New plasma study").toStdString();
            return study;
        }
    Study study;
    study.name = tr("New plasma study").toStdString();
    return toJson(study);
}

verstak::PlotView* PlasmaWorkspace::currentPlot() const
{
    if (tabs_->currentWidget() == results_)
        return results_->currentPlot();
    for (verstak::PlotView* view : {static_cast<verstak::PlotView*>(spectrum_), signal_, spectrogram_,
                                    static_cast<verstak::PlotView*>(bands_), static_cast<verstak::PlotView*>(features_),
                                    static_cast<verstak::PlotView*>(stateTrend_)})
        if (view->hasFocus())
            return view;
    return spectrum_;
}

// ---- study editor ----------------------------------------------------------------------

bool PlasmaWorkspace::currentStudy(Study& study, QString* error) const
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

void PlasmaWorkspace::editStudy(const std::function<void(verstak::Json&)>& edit, const QString& description)
{
    if (updating_)
        return;
    verstak::Json edited = study();
    edit(edited);
    if (edited != study())
        commitIfValid(edited, description);
}

QWidget* PlasmaWorkspace::buildEditor()
{
    auto* panel = new QWidget;
    auto* column = new QVBoxLayout(panel);
    column->addWidget(createExamplesBox(panel));
    column->addWidget(createStudyBox(panel));
    // A number bound to a JSON path of the study ("acquisition", "sample_rate_hz").
    auto numberField = [this](QFormLayout* form, const QString& label, const char* group, const char* key, double lo, double hi,
                              int decimals, const QString& suffix) {
        auto* box = new QDoubleSpinBox(form->parentWidget());
        box->setRange(lo, hi);
        box->setDecimals(decimals);
        box->setKeyboardTracking(false);
        box->setSuffix(QLatin1Char(' ') + suffix);
        box->setObjectName(QString::fromLatin1(key));
        form->addRow(label, box);
        refreshers_.append([box, group, key](const verstak::Json& s) {
            const QSignalBlocker block(box);
            if (s.contains(group) && s[group].contains(key) && s[group][key].is_number())
                box->setValue(s[group][key].get<double>());
        });
        connect(box, &QDoubleSpinBox::valueChanged, this, [this, group, key, label](double value) {
            editStudy([&](verstak::Json& s) { s[group][key] = value; }, tr("Set %1").arg(label));
        });
    };
    auto* acquisition = new QGroupBox(tr("Acquisition (simulator)"), panel);
    auto* aForm = new QFormLayout(acquisition);
    numberField(aForm, tr("Sample rate"), "acquisition", "sample_rate_hz", 1000, 50e6, 0, tr("S/s"));
    numberField(aForm, tr("Duration"), "acquisition", "duration_s", 1, 86400, 1, tr("s"));
    numberField(aForm, tr("ADC bits"), "acquisition", "adc_bits", 8, 24, 0, tr("bit"));
    numberField(aForm, tr("ADC full scale"), "acquisition", "full_scale_v", 0.001, 1000, 3, tr("V"));
    numberField(aForm, tr("Shunt"), "acquisition", "shunt_ohm", 1, 1e9, 0, tr("Ω"));
    column->addWidget(acquisition);
    auto* records = new QGroupBox(tr("Records"), panel);
    auto* rForm = new QFormLayout(records);
    numberField(rForm, tr("Record length"), "records", "length_s", 0.05, 60, 2, tr("s"));
    numberField(rForm, tr("Record period"), "records", "period_s", 0.05, 600, 2, tr("s"));
    column->addWidget(records);
    auto* analysis = new QGroupBox(tr("Analysis"), panel);
    auto* nForm = new QFormLayout(analysis);
    numberField(nForm, tr("Band from"), "analysis", "low_hz", 0, 1e6, 1, tr("Hz"));
    numberField(nForm, tr("Band to"), "analysis", "high_hz", 1, 1e6, 0, tr("Hz"));
    numberField(nForm, tr("Welch segment"), "analysis", "segment_s", 0.001, 10, 3, tr("s"));
    auto* window = new QComboBox(analysis);
    window->setObjectName(QStringLiteral("window"));
    for (const char* w : {"hann", "hamming", "blackman", "flattop", "rectangular"})
        window->addItem(QString::fromLatin1(w));
    nForm->addRow(tr("Window"), window);
    refreshers_.append([window](const verstak::Json& s) {
        const QSignalBlocker block(window);
        window->setCurrentText(QString::fromStdString(s.value("analysis", verstak::Json::object()).value("window", std::string("hann"))));
    });
    connect(window, &QComboBox::currentTextChanged, this, [this](const QString& w) {
        editStudy([&](verstak::Json& s) { s["analysis"]["window"] = w.toStdString(); }, tr("Set window"));
    });
    column->addWidget(analysis);
    auto* states = new QLabel(panel);
    states->setWordWrap(true);
    refreshers_.append([states](const verstak::Json& s) {
        QStringList names;
        for (const auto& st : s.value("states", verstak::Json::array()))
            names << QString::fromStdString(st.value("name", std::string()));
        states->setText(tr("Process states of the simulator: %1. Their signatures and the schedule are edited in the study file.")
                            .arg(names.join(QStringLiteral(", "))));
    });
    column->addWidget(states);
    column->addStretch(1);
    return panel;
}

void PlasmaWorkspace::showStudy()
{
    // An example from the resources whose recording, series or frames the core must read as
    // real files: mirror the study and those files into the temporary folder (keeping the
    // relative paths between them) and load that copy instead.
    const verstak::Json& s = study();
    const QStringList files = source().startsWith(QLatin1Char(':')) ? referencedFiles(s, QFileInfo(source()).dir()) : QStringList();
    if (!files.isEmpty()) {
        const QDir mirror(QDir::temp().filePath(QStringLiteral("verstak-examples")));
        const QString studyCopy = mirror.filePath(source().mid(2));
        bool complete = true;
        for (const QString& relative : files) {
            const QString resource = QDir::cleanPath(QFileInfo(source()).dir().filePath(relative));
            const QString copy = QDir::cleanPath(QFileInfo(studyCopy).dir().filePath(relative));
            QDir().mkpath(QFileInfo(copy).path());
            if (!QFile::exists(resource) || (!QFile::exists(copy) && !QFile::copy(resource, copy)))
                complete = false;
            QFile::setPermissions(copy, QFile::ReadOwner | QFile::WriteOwner);
        }
        if (complete) {
            QFile::remove(studyCopy);
            QFile::copy(source(), studyCopy);
            const verstak::Json copy = s;
            QMetaObject::invokeMethod(this, [this, copy, studyCopy] { loadStudy(copy, studyCopy); }, Qt::QueuedConnection);
        }
    }
    if (s.contains("acquisition") && s["acquisition"].value("source", std::string()) == "replay" && !source().startsWith(QLatin1Char(':'))) {
        const QString file = QString::fromStdString(s["acquisition"].value("replay_file", std::string()));
        setReplayFile(QFileInfo(file).isRelative() ? QDir::cleanPath(QFileInfo(source()).dir().filePath(file)) : file);
        source_->setCurrentIndex(source_->findData(int(Source::Replay)));
    }
    updating_ = true;
    showStudyHeader();
    for (const auto& refresh : refreshers_)
        refresh(study());
    updating_ = false;
    updateValidation();
}

// ---- live controls -----------------------------------------------------------------------

QWidget* PlasmaWorkspace::buildLiveControls()
{
    auto* box = new QGroupBox(tr("Live acquisition"), this);
    auto* grid = new QGridLayout(box);
    source_ = new QComboBox(box);
    source_->setObjectName(QStringLiteral("source"));
    source_->addItem(tr("Process simulator"), int(Source::Simulator));
    source_->addItem(tr("Replay a recording"), int(Source::Replay));
    source_->addItem(tr("Sound-card capture"), int(Source::Capture));
    replay_ = new QLineEdit(box);
    replay_->setPlaceholderText(tr("recording (.h5) to replay"));
    auto* browse = new QPushButton(tr("…"), box);
    browse->setMaximumWidth(30);
    QComboBox* speed = createSpeedBox(
        box, {{tr("real time"), 1.0}, {QStringLiteral("×4"), 4.0}, {tr("as fast as possible"), std::numeric_limits<double>::infinity()}}, 1.0);
    start_ = new QPushButton(tr("Start"), box);
    QPushButton* pause = createPauseButton(box);
    stop_ = new QPushButton(tr("Stop"), box);
    record_ = new QCheckBox(tr("Record to HDF5"), box);
    recordPath_ = new QLineEdit(box);
    recordPath_->setPlaceholderText(tr("next to the study, or the documents folder"));
    liveStatus_ = new QLabel(tr("Not acquiring."), box);
    liveStatus_->setWordWrap(true);
    sourceStatus_ = new QLabel(SoundCardCapture::availability(), box);
    sourceStatus_->setWordWrap(true);
    sourceStatus_->setObjectName(QStringLiteral("sourceStatus"));
    int row = 0;
    grid->addWidget(new QLabel(tr("Source"), box), row, 0);
    grid->addWidget(source_, row++, 1, 1, 2);
    grid->addWidget(replay_, row, 0, 1, 2);
    grid->addWidget(browse, row++, 2);
    grid->addWidget(sourceStatus_, row++, 0, 1, 3);
    grid->addWidget(new QLabel(tr("Speed"), box), row, 0);
    grid->addWidget(speed, row++, 1, 1, 2);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(start_);
    buttons->addWidget(pause);
    buttons->addWidget(stop_);
    grid->addLayout(buttons, row++, 0, 1, 3);
    grid->addWidget(record_, row, 0);
    grid->addWidget(recordPath_, row++, 1, 1, 2);
    grid->addWidget(new QLabel(tr("Archive"), box), row, 0);
    grid->addWidget(createArchiveRow(box), row++, 1, 1, 2);
    grid->addWidget(liveStatus_, row++, 0, 1, 3);
    connect(start_, &QPushButton::clicked, this, [this] { startLive(Source(source_->currentData().toInt())); });
    connect(stop_, &QPushButton::clicked, this, [this] {
        stopLive();
        if (capture_)
            capture_->stop();
        liveStatus_->setText(tr("Stopped after %1 s, %2 records.").arg(number(frame_.time_s)).arg(frame_.records));
    });
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Recording"), replay_->text(), tr("HDF5 recordings (*.h5)"));
        if (!path.isEmpty()) {
            setReplayFile(path);
            source_->setCurrentIndex(source_->findData(int(Source::Replay)));
        }
    });
    return box;
}

void PlasmaWorkspace::setReplayFile(const QString& path) { replay_->setText(path); }

void PlasmaWorkspace::setRecordingPath(const QString& path)
{
    record_->setChecked(!path.isEmpty());
    recordPath_->setText(path);
}

// ---- live views --------------------------------------------------------------------------

QWidget* PlasmaWorkspace::buildLiveViews()
{
    auto* page = new QWidget(this);
    auto* layout = new QVBoxLayout(page);
    auto* readouts = new QGridLayout;
    currentLabel_ = readout(page, QStringLiteral("current"));
    stateLabel_ = readout(page, QStringLiteral("state"));
    temperatureLabel_ = readout(page, QStringLiteral("temperature"));
    bandLabel_ = new QLabel(QStringLiteral("—"), page);
    bandLabel_->setWordWrap(true);
    latencyLabel_ = new QLabel(QStringLiteral("—"), page);
    latencyLabel_->setWordWrap(true);
    readouts->addWidget(new QLabel(tr("Current"), page), 0, 0);
    readouts->addWidget(currentLabel_, 1, 0);
    readouts->addWidget(new QLabel(tr("Process state"), page), 0, 1);
    readouts->addWidget(stateLabel_, 1, 1);
    readouts->addWidget(new QLabel(tr("Temperature, cloud"), page), 0, 2);
    readouts->addWidget(temperatureLabel_, 1, 2);
    readouts->addWidget(new QLabel(tr("Band powers"), page), 0, 3);
    readouts->addWidget(bandLabel_, 1, 3);
    readouts->addWidget(new QLabel(tr("Acquisition"), page), 0, 4);
    readouts->addWidget(latencyLabel_, 1, 4);
    // The three large readouts get equal shares so a long state name never runs into the
    // temperature; the band powers and acquisition text wrap in the wider columns.
    for (int c = 0; c < 3; ++c)
        readouts->setColumnStretch(c, 1);
    readouts->setColumnStretch(3, 2);
    readouts->setColumnStretch(4, 2);
    readouts->setHorizontalSpacing(18);
    layout->addLayout(readouts);
    auto* grid = new QSplitter(Qt::Vertical, page);
    auto* top = new QSplitter(Qt::Horizontal, grid);
    signal_ = new verstak::PlotView(top);
    spectrum_ = new verstak::PlotView(top);
    spectrogram_ = new verstak::PlotView(top);
    top->addWidget(signal_);
    top->addWidget(spectrum_);
    top->addWidget(spectrogram_);
    grid->addWidget(top);
    auto* bottom = new QSplitter(Qt::Horizontal, grid);
    bands_ = new verstak::TrendView(bottom);
    const QString runTime = tr("time since start");
    bands_->setLabels(QStringLiteral("band_trend"), tr("Band powers"), tr("power, mA²"), runTime);
    features_ = new verstak::TrendView(bottom);
    features_->setLabels(QStringLiteral("feature_trend"), tr("Features"), tr("value"), runTime);
    stateTrend_ = new verstak::TrendView(bottom);
    stateTrend_->setLabels(QStringLiteral("state_trend"), tr("State timeline"), tr("state"), runTime);
    for (verstak::TrendView* t : {bands_, features_, stateTrend_}) {
        t->setTimeWindow(120);
        t->setHistoryProvider(historyProvider());
        bottom->addWidget(t);
    }
    grid->addWidget(bottom);
    layout->addWidget(grid, 1);
    // The spectrogram: a colour map over (time, frequency) on the PlotView's QCustomPlot.
    QCustomPlot* plot = spectrogram_->customPlot();
    plot->xAxis->setLabel(tr("time, s"));
    plot->yAxis->setLabel(tr("frequency, Hz"));
    plot->yAxis->setScaleType(QCPAxis::stLogarithmic);
    colorMap_ = new QCPColorMap(plot->xAxis, plot->yAxis);
    colorMap_->setGradient(QCPColorGradient::gpJet);
    colorMap_->setInterpolate(false);
    auto* scrubRow = new QHBoxLayout;
    scrub_ = new QSlider(Qt::Horizontal, page);
    scrub_->setObjectName(QStringLiteral("scrub"));
    scrub_->setEnabled(false);
    scrub_->setToolTip(tr("Scrub back through the records of the run; to the right end to follow the live data"));
    scrubRow->addWidget(new QLabel(tr("Record"), page));
    scrubRow->addWidget(scrub_, 1);
    layout->addLayout(scrubRow);
    connect(scrub_, &QSlider::valueChanged, this, [this](int value) {
        following_ = value >= scrub_->maximum();
        scrubTo(value);
    });
    return page;
}

QString PlasmaWorkspace::stateText(int index) const
{
    return index >= 0 && std::size_t(index) < states_.size() ? QString::fromStdString(states_[std::size_t(index)]) : tr("unknown");
}

PlasmaLiveRun* PlasmaWorkspace::liveRun() const { return qobject_cast<PlasmaLiveRun*>(session()->worker()); }

void PlasmaWorkspace::startLive(Source source)
{
    stopLive();
    Study study;
    QString error;
    if (!currentStudy(study, &error) || !openHistorian(&error)) {
        liveStatus_->setText(tr("Cannot start: %1").arg(error));
        emit liveFailed(error);
        return;
    }
    if (source == Source::Simulator && (study.states.empty() || study.schedule.empty())) {
        error = tr("The study simulates no discharge (no states and schedule): its trials and loop run with Run (F5).");
        liveStatus_->setText(error);
        emit liveFailed(error);
        return;
    }
    std::shared_ptr<PushSource> capture;
    if (source == Source::Capture) {
        if (!capture_)
            capture_ = new SoundCardCapture(this);
        if (!capture_->start(study.acquisition.full_scale_v, study.acquisition.shunt_ohm, &error)) {
            liveStatus_->setText(error);
            sourceStatus_->setText(error);
            emit liveFailed(error);
            return;
        }
        capture = capture_->queue();
    }
    if (source == Source::Replay && replay_->text().trimmed().isEmpty()) {
        error = tr("Choose the recording to replay.");
        liveStatus_->setText(error);
        emit liveFailed(error);
        return;
    }
    QString recording;
    if (record_->isChecked()) {
        recording = recordPath_->text().trimmed();
        if (recording.isEmpty()) {
            const QFileInfo file(this->source());
            const QString dir = !this->source().isEmpty() && !this->source().startsWith(QLatin1Char(':')) && file.dir().exists()
                                    ? file.dir().path()
                                    : QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
            recording = QDir(dir).filePath(QStringLiteral("plasma-%1.h5").arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"))));
        }
    }
    const double last = historian()->lastTime();
    timeOffset_ = std::isfinite(last) ? last + 1.0 : 0.0;
    auto* run = new PlasmaLiveRun(study, PlasmaLiveRun::SourceKind(int(source)), replay_->text().trimmed(), capture, recording,
                                  historian(), timeOffset_);
    connect(run, &PlasmaLiveRun::ready, this, &PlasmaWorkspace::onLiveReady);
    connect(run, &PlasmaLiveRun::failed, this, [this](const QString& message) {
        liveStatus_->setText(tr("Acquisition stopped: %1").arg(message));
        emit liveFailed(message);
    });
    startWorker(run, QStringLiteral("plasma-acquisition"));
    liveStatus_->setText(tr("Learning the states' signatures…"));
    start_->setText(tr("Restart"));
}

void PlasmaWorkspace::onLiveReady()
{
    PlasmaLiveRun* run = liveRun();
    if (!run)
        return;
    states_ = run->stateNames();
    alarmStates_ = run->alarmStates();
    bins_ = run->spectrogramBins();
    rows_.clear();
    frame_ = PlasmaFrame();
    following_ = true;
    Study study;
    currentStudy(study, nullptr);
    QList<TagSpec> specs;
    const QStringList tags = PlasmaLiveRun::archiveTags(study);
    for (const QString& tag : tags)
        specs.append({tag, tag == QLatin1String("PL-I") || tag == QLatin1String("PL-RMS") ? QStringLiteral("mA") : QString(), tag});
    const QVector<int> ids = registerTags(specs);
    session()->post<PlasmaLiveRun>([ids](PlasmaLiveRun& worker) { worker.setArchiveIds(ids); });
    // Pens: band powers; RMS and centroid; the state index.
    for (verstak::TrendView* t : {bands_, features_, stateTrend_}) {
        t->clearPens();
        t->clearData();
    }
    for (std::size_t b = 0; b < study.analysis.bands.size(); ++b) {
        bands_->addPen(pen(QStringLiteral("PL-BAND%1").arg(b + 1),
                           QStringLiteral("%1–%2 Hz").arg(study.analysis.bands[b].low_hz).arg(study.analysis.bands[b].high_hz),
                           QStringLiteral("mA²")));
    }
    features_->addPen(pen(QStringLiteral("PL-RMS"), tr("RMS in band"), QStringLiteral("mA")));
    features_->addPen(pen(QStringLiteral("PL-CENTROID"), tr("centroid / 10 kHz"), QString()));
    verstak::TrendPen state = pen(QStringLiteral("PL-STATE"), tr("state"), QString());
    state.held = true; // a state holds until the next record's decision
    stateTrend_->addPen(state);
    // The state axis names the states (the index is what is archived and exported).
    auto stateTicks = QSharedPointer<QCPAxisTickerText>::create();
    stateTicks->addTick(-1, stateText(-1));
    for (std::size_t i = 0; i < states_.size(); ++i)
        stateTicks->addTick(double(i), stateText(int(i)));
    stateTrend_->customPlot()->yAxis->setTicker(stateTicks);
    // Spectrogram grid: records along x, the log-spaced bins along y.
    colorMap_->data()->clear();
    alarmList()->clear();
    scrub_->setEnabled(false);
    applyPacing();
    startFrames();
    liveStatus_->setText(tr("Acquiring."));
    emit liveStarted();
}

bool PlasmaWorkspace::pullFrame()
{
    PlasmaLiveRun* run = liveRun();
    std::vector<PlasmaRecordRow> rows;
    if (!run || !run->take(frame_, rows))
        return false;
    for (PlasmaRecordRow& row : rows) {
        const verstak::plasma::RecordFeatures& f = row.outcome.features;
        const double t = timeOffset_ + f.end_s;
        for (std::size_t b = 0; b < f.bandPower_ma2.size() && int(b) < bands_->penCount(); ++b)
            bands_->append(int(b), t, f.bandPower_ma2[b]);
        features_->append(0, t, f.rms_ma);
        features_->append(1, t, f.centroid_hz / 10000.0);
        stateTrend_->append(0, t, row.outcome.decision.state);
        if (row.event) {
            verstak::AlarmEntry alarm;
            alarm.key = QStringLiteral("state|%1").arg(f.start_s, 0, 'f', 3);
            alarm.tag = QStringLiteral("PL-STATE");
            alarm.description = tr("Process state changed: %1 → %2").arg(stateText(row.from), stateText(row.outcome.decision.state));
            alarm.kind = QStringLiteral("state");
            alarm.kindText = row.alarm ? tr("alarm state") : tr("state change");
            alarm.severity = row.alarm ? verstak::AlarmEntry::Severity::High : verstak::AlarmEntry::Severity::Event;
            alarm.value = stateText(row.outcome.decision.state);
            alarm.since_s = timeOffset_ + f.start_s;
            alarmList()->raise(alarm);
        }
        if (!row.spectrum_db.empty())
            appendSpectrogram(row);
        rows_.push_back(std::move(row));
    }
    // Readouts and the plots of the newest data (unless scrubbing back).
    if (!rows_.empty()) {
        const QSignalBlocker block(scrub_);
        scrub_->setEnabled(true);
        scrub_->setRange(0, int(rows_.size()) - 1);
        if (following_)
            scrub_->setValue(scrub_->maximum());
    }
    currentLabel_->setText(tr("%1 mA").arg(number(frame_.current_ma, 5)));
    temperatureLabel_->setText(std::isfinite(frame_.temperature_c)
                                   ? tr("%1 °C, %2 mm").arg(number(frame_.temperature_c, 4), number(frame_.cloud_mm, 3))
                                   : tr("no temperature channel"));
    if (following_) {
        stateLabel_->setText(stateText(frame_.state));
        QStringList bands;
        for (std::size_t b = 0; b < frame_.bandPower_ma2.size(); ++b)
            bands << QStringLiteral("%1: %2").arg(bands_->penCount() > int(b) ? bands_->pen(int(b)).description : QString(),
                                                  number(frame_.bandPower_ma2[b], 3));
        bandLabel_->setText(bands.join(QStringLiteral("; ")) + (bands.isEmpty() ? QString() : tr(" mA²")));
        if (!frame_.frequency_hz.empty())
            showSpectrum(frame_.frequency_hz, frame_.amplitude_ma, tr("Spectrum of the last record"));
    }
    latencyLabel_->setText(tr("%1 s, %2 MS, %3 records; latency %4 ms (max %5); dropped %6; recorded %7 MS")
                               .arg(number(frame_.time_s, 5), number(double(frame_.samples) * 1e-6, 4))
                               .arg(frame_.records)
                               .arg(number(frame_.latency_ms, 3), number(frame_.maxLatency_ms, 3))
                               .arg(frame_.dropped)
                               .arg(number(double(frame_.recorded) * 1e-6, 4)));
    if (!frame_.raw_ma.empty()) {
        verstak::Figure shown = figure("signal", tr("Signal (newest samples)"), "time, ms", "current, mA");
        std::vector<double> x(frame_.raw_ma.size());
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] = 1e3 * double(i) / frame_.rawRate;
        shown.series.push_back(series("current", std::move(x), frame_.raw_ma));
        signal_->setFigure(std::move(shown));
        signal_->resetView();
    }
    if (frame_.finished) {
        liveStatus_->setText(tr("Finished: %1 s, %2 records.").arg(number(frame_.time_s, 5)).arg(frame_.records));
        session()->stopFrames();
        emit liveFinished();
    }
    return true;
}

void PlasmaWorkspace::showSpectrum(const std::vector<double>& f, const std::vector<double>& a, const QString& title)
{
    verstak::Figure shown = figure("spectrum", title, "frequency, Hz", "amplitude, mA");
    shown.logY = true;
    shown.series.push_back(series("amplitude", f, a));
    const auto x = spectrum_->xRange();
    const auto y = spectrum_->yRange();
    // Rescaled to each new spectrum unless the user is zooming or panning it right now.
    const bool keep = !spectrum_->figure().series.empty() && spectrum_->underMouse();
    spectrum_->setFigure(std::move(shown));
    if (!keep)
        spectrum_->resetView();
    else {
        spectrum_->customPlot()->xAxis->setRange(x.first, x.second);
        spectrum_->customPlot()->yAxis->setRange(y.first, y.second);
        spectrum_->customPlot()->replot(QCustomPlot::rpQueuedReplot);
    }
}

void PlasmaWorkspace::appendSpectrogram(const PlasmaRecordRow& row)
{
    // One column per record; the map is rebuilt at double size when it fills.
    QCPColorMapData* data = colorMap_->data();
    const int column = int(rows_.size());
    const int ny = int(bins_.size());
    int nx = data->keySize();
    if (nx <= column) {
        const int grown = std::max(64, 2 * (column + 1));
        auto* bigger = new QCPColorMapData(grown, ny, QCPRange(0, 1), QCPRange(bins_.front(), bins_.back()));
        for (int x = 0; x < nx && x < grown; ++x)
            for (int y = 0; y < ny; ++y)
                bigger->setCell(x, y, data->cell(x, y));
        for (int x = nx; x < grown; ++x)
            for (int y = 0; y < ny; ++y)
                bigger->setAlpha(x, y, 0);
        colorMap_->setData(bigger);
        data = colorMap_->data();
        nx = grown;
    }
    for (int y = 0; y < ny; ++y) {
        data->setCell(column, y, row.spectrum_db[std::size_t(y)]);
        data->setAlpha(column, y, 255);
    }
    data->setRange(QCPRange(0, double(nx)), QCPRange(bins_.front(), bins_.back()));
    colorMap_->setDataRange(QCPRange(-100, 0));
    QCustomPlot* plot = spectrogram_->customPlot();
    plot->xAxis->setLabel(tr("record"));
    plot->xAxis->setRange(0, double(column + 1));
    plot->yAxis->setRange(bins_.front(), bins_.back());
    plot->replot(QCustomPlot::rpQueuedReplot);
}

void PlasmaWorkspace::scrubTo(int index)
{
    if (index < 0 || std::size_t(index) >= rows_.size())
        return;
    const PlasmaRecordRow& row = rows_[std::size_t(index)];
    const double t = timeOffset_ + row.outcome.features.end_s;
    for (verstak::TrendView* trend : {bands_, features_, stateTrend_})
        trend->setCursorTime(t);
    if (following_)
        return;
    stateLabel_->setText(tr("%1 (record at %2 s)").arg(stateText(row.outcome.decision.state), number(row.outcome.features.start_s, 5)));
    // The record's spectrum as kept for the spectrogram (log-spaced bins, dB → mA).
    std::vector<double> a;
    for (float db : row.spectrum_db)
        a.push_back(std::pow(10.0, db / 20.0));
    if (!a.empty())
        showSpectrum(bins_, a, tr("Spectrum of the record at %1 s").arg(number(row.outcome.features.start_s, 5)));
}

// ---- batch run and report ----------------------------------------------------------------

void PlasmaWorkspace::showOutput(const verstak::RunOutput& output) { results_->setOutput(output); }

bool PlasmaWorkspace::writeReport(const QString& path, QString* error)
{
    if (!hasOutput() && rows_.empty()) {
        if (error)
            *error = tr("Run the study or acquire live first: the report shows their results.");
        return false;
    }
    verstak::ReportWriter report;
    report.setTitle(tr("Plasma: %1").arg(QString::fromStdString(study().value("name", std::string()))));
    if (!rows_.empty()) {
        report.addSection(tr("Live acquisition"));
        report.addImage(spectrum_->renderImage(QSize(900, 500)), tr("Spectrum"));
        report.addImage(spectrogram_->renderImage(QSize(900, 500)), tr("Spectrogram over the run"));
        for (verstak::TrendView* trend : {bands_, features_, stateTrend_})
            report.addFigure(trend->snapshot(false));
        refreshJournals();
        report.addTable(verstak::tableOf(violationJournal(), "state_changes", tr("State changes").toStdString()));
        report.addTable(verstak::tableOf(decisionJournal(), "decisions", tr("Operator decisions").toStdString()));
    }
    if (hasOutput()) {
        const verstak::RunOutput& run = lastOutput();
        report.addSection(tr("Batch run"));
        report.addParameters(run.parameters);
        for (const verstak::Figure& figure : run.figures)
            report.addFigure(figure);
        for (const verstak::Table& table : run.tables)
            if (table.inReport)
                report.addTable(table);
    }
    return report.write(path, error);
}
