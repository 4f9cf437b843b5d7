#include "lamps/LampsWorkspace.h"

#include "ResultsView.h"
#include "PlotView.h"
#include "lamps/ColourPerceptionPanel.h"
#include "lamps/PhotonBandShading.h"
#include "shell/StudyFile.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QLineEdit>
#include <QLocale>
#include <QSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QMimeData>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace {

/// The CIE illuminants the core knows, with what each stands for (for the Add menu).
struct CieChoice
{
    const char* id;
    const char* what;
};
const CieChoice kCieChoices[] = {
    {"F1", QT_TRANSLATE_NOOP("LampsWorkspace", "daylight halophosphate, 6430 K")},
    {"F2", QT_TRANSLATE_NOOP("LampsWorkspace", "cool white halophosphate, 4230 K")},
    {"F3", QT_TRANSLATE_NOOP("LampsWorkspace", "white halophosphate, 3450 K")},
    {"F4", QT_TRANSLATE_NOOP("LampsWorkspace", "warm white halophosphate, 2940 K")},
    {"F5", QT_TRANSLATE_NOOP("LampsWorkspace", "daylight halophosphate, 6350 K")},
    {"F6", QT_TRANSLATE_NOOP("LampsWorkspace", "lite white halophosphate, 4150 K")},
    {"F7", QT_TRANSLATE_NOOP("LampsWorkspace", "broadband D65 simulator, 6500 K")},
    {"F8", QT_TRANSLATE_NOOP("LampsWorkspace", "broadband D50 simulator, 5000 K")},
    {"F9", QT_TRANSLATE_NOOP("LampsWorkspace", "broadband cool white deluxe, 4150 K")},
    {"F10", QT_TRANSLATE_NOOP("LampsWorkspace", "narrow tri-band, 5000 K")},
    {"F11", QT_TRANSLATE_NOOP("LampsWorkspace", "narrow tri-band, 4000 K")},
    {"F12", QT_TRANSLATE_NOOP("LampsWorkspace", "narrow tri-band, 3000 K")},
    {"A", QT_TRANSLATE_NOOP("LampsWorkspace", "incandescent (Planckian 2856 K)")},
    {"D65", QT_TRANSLATE_NOOP("LampsWorkspace", "average daylight, 6504 K")},
};

bool isSpectrumFile(const QString& path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    return QFileInfo(path).isFile() &&
           QStringList{QStringLiteral("csv"), QStringLiteral("tsv"), QStringLiteral("txt"), QStringLiteral("dat")}.contains(suffix);
}

} // namespace

LampsWorkspace::LampsWorkspace(QWidget* parent)
    : Workspace("lamps", parent), results_(new ResultsView(this)), colourPanel_(new ColourPerceptionPanel(this))
{
    setObjectName(QStringLiteral("LampsWorkspace"));
    QWidget* editor = buildEditor();
    // Right: the core's figures and tables above, the colour perception panel below.
    auto* right = new QSplitter(Qt::Vertical, this);
    right->addWidget(results_);
    auto* colourBox = new QGroupBox(tr("Colour perception — the eight test colours (reflectance models)"), right);
    auto* colourLayout = new QVBoxLayout(colourBox);
    colourLayout->setContentsMargins(2, 2, 2, 2);
    auto* colourScroll = new QScrollArea(colourBox);
    colourScroll->setWidgetResizable(true);
    colourScroll->setFrameShape(QFrame::NoFrame);
    colourScroll->setWidget(colourPanel_);
    colourLayout->addWidget(colourScroll);
    right->addWidget(colourBox);
    right->setStretchFactor(0, 3);
    right->setStretchFactor(1, 2);
    right->setSizes({500, 420});
    setupLayout(editor, 360, right, {390, 1010});
    showRunFailures();
    // Runs take well under a second: every valid edit, undo and redo shows its results right away.
    runAfterEveryValidEdit();
}

QWidget* LampsWorkspace::buildEditor()
{
    auto* panel = new QWidget;
    auto* column = new QVBoxLayout(panel);

    column->addWidget(createExamplesBox(panel));
    column->addWidget(createStudyBox(panel));

    auto* lampBox = new QGroupBox(tr("Lamps"), panel);
    auto* lampLayout = new QVBoxLayout(lampBox);
    lamps_ = new QListWidget(lampBox);
    lamps_->setObjectName(QStringLiteral("lampList"));
    lamps_->setToolTip(tr("Double-click a lamp to rename it; drop spectrum files (CSV, TSV, text) here to import them"));
    lamps_->setAcceptDrops(true);
    lamps_->viewport()->setAcceptDrops(true);
    lamps_->viewport()->installEventFilter(this);
    lamps_->setMinimumHeight(150);
    lampLayout->addWidget(lamps_);

    addCie_ = new QToolButton(lampBox);
    addCie_->setText(tr("Add CIE lamp"));
    addCie_->setToolButtonStyle(Qt::ToolButtonTextOnly);
    addCie_->setPopupMode(QToolButton::InstantPopup);
    auto* cieMenu = new QMenu(addCie_);
    for (const CieChoice& choice : kCieChoices)
    {
        const QString id = QString::fromLatin1(choice.id);
        cieMenu->addAction(tr("CIE %1 — %2").arg(id, tr(choice.what)), this, [this, id] { addCieLamp(id); });
        if (id == QLatin1String("F6") || id == QLatin1String("F9") || id == QLatin1String("F12"))
            cieMenu->addSeparator();
    }
    addCie_->setMenu(cieMenu);
    import_ = new QPushButton(tr("Import spectrum file…"), lampBox);
    connect(import_, &QPushButton::clicked, this, &LampsWorkspace::importDialog);
    auto* addRow = new QHBoxLayout;
    addRow->addWidget(addCie_);
    addRow->addWidget(import_);
    addRow->addStretch(1);
    lampLayout->addLayout(addRow);

    remove_ = new QPushButton(tr("Remove"), lampBox);
    up_ = new QPushButton(tr("Move up"), lampBox);
    down_ = new QPushButton(tr("Move down"), lampBox);
    connect(remove_, &QPushButton::clicked, this, [this] { removeLamp(lamps_->currentRow()); });
    connect(up_, &QPushButton::clicked, this, [this] { moveLamp(lamps_->currentRow(), lamps_->currentRow() - 1); });
    connect(down_, &QPushButton::clicked, this, [this] { moveLamp(lamps_->currentRow(), lamps_->currentRow() + 1); });
    auto* editRow = new QHBoxLayout;
    editRow->addWidget(remove_);
    editRow->addWidget(up_);
    editRow->addWidget(down_);
    editRow->addStretch(1);
    lampLayout->addLayout(editRow);

    sourceDetails_ = new QLabel(lampBox);
    sourceDetails_->setWordWrap(true);
    sourceDetails_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    sourceDetails_->setForegroundRole(QPalette::PlaceholderText);
    lampLayout->addWidget(sourceDetails_);
    column->addWidget(lampBox);
    column->addWidget(buildLampDataBox(panel));

    auto* optionsBox = new QGroupBox(tr("Options"), panel);
    auto* optionsForm = new QFormLayout(optionsBox);
    whitePoint_ = new QComboBox(optionsBox);
    whitePoint_->setObjectName(QStringLiteral("whitePoint"));
    whitePoint_->addItem(tr("E — equal-energy white"), QStringLiteral("E"));
    whitePoint_->addItem(tr("D65 — average daylight"), QStringLiteral("D65"));
    whitePoint_->setToolTip(tr("The white the dominant wavelength and excitation purity are measured from"));
    renderColours_ = new QCheckBox(tr("Render the eight test colours (sRGB, ΔE00)"), optionsBox);
    optionsForm->addRow(tr("White point"), whitePoint_);
    optionsForm->addRow(renderColours_);
    column->addWidget(optionsBox);
    column->addStretch(1);

    connect(lamps_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        if (updating_)
            return;
        // Queued: the edit rebuilds the list, which must not delete the item inside its own signal.
        QMetaObject::invokeMethod(
            this, [this, row = lamps_->row(item), text = item->text()] { renameLamp(row, text); }, Qt::QueuedConnection);
    });
    connect(lamps_, &QListWidget::currentRowChanged, this, [this] {
        updateButtons();
        showSelectedSource();
    });
    connect(whitePoint_, &QComboBox::activated, this,
            [this] { setWhitePoint(whitePoint_->currentData().toString()); });
    connect(renderColours_, &QCheckBox::toggled, this, [this](bool on) {
        if (updating_)
            return;
        verstak::Json edited = study();
        edited["render_colours"] = on;
        commitIfValid(edited, on ? tr("Render test colours") : tr("Do not render test colours"));
    });
    return panel;
}

QGroupBox* LampsWorkspace::buildLampDataBox(QWidget* parent)
{
    lampData_ = new QGroupBox(tr("Selected lamp — measured data"), parent);
    auto* form = new QFormLayout(lampData_);
    auto numberEdit = [this](const char* name, const QString& placeholder, const QString& tip) {
        auto* edit = new QLineEdit(lampData_);
        edit->setObjectName(QLatin1String(name));
        edit->setPlaceholderText(placeholder);
        edit->setToolTip(tip);
        return edit;
    };
    power_ = numberEdit("lampPower", tr("not measured"), tr("Active electrical power P drawn by the lamp (with its ballast), W"));
    voltage_ = numberEdit("lampVoltage", tr("not measured"), tr("Supply voltage U, V (RMS)"));
    current_ = numberEdit("lampCurrent", tr("not measured"), tr("Supply current I, A (RMS)"));
    powerFactor_ = new QLabel(lampData_);
    powerFactor_->setObjectName(QStringLiteral("lampPowerFactor"));
    form->addRow(tr("Power P, W"), power_);
    form->addRow(tr("Voltage U, V"), voltage_);
    form->addRow(tr("Current I, A"), current_);
    form->addRow(tr("Power factor"), powerFactor_);
    const std::pair<QLineEdit*, const char*> electrical[] = {{power_, "power_W"}, {voltage_, "voltage_V"}, {current_, "current_A"}};
    for (const auto& [edit, field] : electrical)
        connect(edit, &QLineEdit::editingFinished, this, [this, edit = edit, field = QLatin1String(field)] {
            if (!updating_ && edit->isModified())
                setLampNumber(lamps_->currentRow(), field, edit->text());
        });

    scaleKind_ = new QComboBox(lampData_);
    scaleKind_->setObjectName(QStringLiteral("lampScale"));
    scaleKind_->addItem(tr("as given (relative or W/nm)"), QString());
    scaleKind_->addItem(tr("to a measured luminous flux, lm"), QStringLiteral("scale_to_flux_lm"));
    scaleKind_->addItem(tr("to a measured radiant flux, W"), QStringLiteral("scale_to_radiant_W"));
    scaleKind_->setToolTip(tr("A relative spectrum becomes absolute (W/nm) when scaled to the flux a sphere or "
                              "goniophotometer measured: then PPF, µmol/J and luminous flux are known"));
    scaleValue_ = numberEdit("lampScaleValue", tr("measured flux"), tr("The measured luminous (lm) or radiant (W) flux"));
    form->addRow(tr("Scale spectrum"), scaleKind_);
    form->addRow(tr("Measured flux"), scaleValue_);
    connect(scaleKind_, &QComboBox::activated, this, [this] {
        const QString field = scaleKind_->currentData().toString();
        scaleValue_->setEnabled(!field.isEmpty());
        if (field.isEmpty() || !scaleValue_->text().trimmed().isEmpty())
            setLampScale(lamps_->currentRow(), field, scaleValue_->text());
        else
            scaleValue_->setFocus(); // the scale applies once the measured value is entered
    });
    connect(scaleValue_, &QLineEdit::editingFinished, this, [this] {
        if (!updating_ && scaleValue_->isModified() && !scaleKind_->currentData().toString().isEmpty())
            setLampScale(lamps_->currentRow(), scaleKind_->currentData().toString(), scaleValue_->text());
    });

    importBox_ = new QGroupBox(tr("Spectrum file import"), lampData_);
    auto* importForm = new QFormLayout(importBox_);
    column_ = new QSpinBox(importBox_);
    column_->setObjectName(QStringLiteral("importColumn"));
    column_->setRange(1, 1000);
    column_->setToolTip(tr("The column holding the values (the wavelengths are column 0)"));
    wavelengthUnit_ = new QComboBox(importBox_);
    wavelengthUnit_->setObjectName(QStringLiteral("importWavelengthUnit"));
    wavelengthUnit_->addItem(tr("nm"), QStringLiteral("nm"));
    wavelengthUnit_->addItem(tr("µm"), QStringLiteral("um"));
    valueUnit_ = new QComboBox(importBox_);
    valueUnit_->setObjectName(QStringLiteral("importUnit"));
    valueUnit_->addItem(tr("from the file's header (W/nm, mW/nm … or relative)"), QString());
    valueUnit_->addItem(tr("relative"), QStringLiteral("relative"));
    valueUnit_->addItem(tr("W/nm"), QStringLiteral("W/nm"));
    importForm->addRow(tr("Value column"), column_);
    importForm->addRow(tr("Wavelengths in"), wavelengthUnit_);
    importForm->addRow(tr("Values"), valueUnit_);
    form->addRow(importBox_);
    connect(column_, &QSpinBox::editingFinished, this, [this] {
        if (!updating_)
            setImportOption(lamps_->currentRow(), QStringLiteral("column"), column_->value() == 1 ? QVariant() : QVariant(column_->value()));
    });
    connect(wavelengthUnit_, &QComboBox::activated, this, [this] {
        const QString unit = wavelengthUnit_->currentData().toString();
        setImportOption(lamps_->currentRow(), QStringLiteral("wavelength_unit"), unit == QLatin1String("nm") ? QVariant() : QVariant(unit));
    });
    connect(valueUnit_, &QComboBox::activated, this, [this] {
        const QString unit = valueUnit_->currentData().toString();
        setImportOption(lamps_->currentRow(), QStringLiteral("unit"), unit.isEmpty() ? QVariant() : QVariant(unit));
    });
    return lampData_;
}

verstak::Json LampsWorkspace::newStudy() const
{
    return verstak::Json::parse(R"({
      "verstak": 1, "domain": "lamps", "name": "New lamp comparison",
      "description": "Two CIE fluorescent reference lamps to start from: add, import or drop spectra.",
      "white_point": "E", "render_colours": true,
      "lamps": [{"name": "CIE F2", "spectrum": {"cie": "F2"}}, {"name": "CIE F11", "spectrum": {"cie": "F11"}}]})");
}

verstak::PlotView* LampsWorkspace::currentPlot() const
{
    return results_->currentPlot();
}

QString LampsWorkspace::uniqueLampName(const QString& wanted) const
{
    QStringList taken;
    for (const auto& lamp : study().value("lamps", verstak::Json::array()))
        taken << QString::fromStdString(lamp.value("name", std::string()));
    QString name = wanted;
    for (int n = 2; taken.contains(name); ++n)
        name = QStringLiteral("%1 (%2)").arg(wanted).arg(n);
    return name;
}

QString LampsWorkspace::storedSpectrumPath(const QString& path) const
{
    const QString absolute = QFileInfo(path).absoluteFilePath();
    const QFileInfo studyFile(source());
    if (source().startsWith(QLatin1Char(':')) || !studyFile.isFile())
        return absolute; // a resource or an unsaved study has no folder of its own
    return studyFile.absoluteDir().relativeFilePath(absolute);
}

void LampsWorkspace::commitEdit(const verstak::Json& edited, const QString& description)
{
    commitIfValid(edited, description);
}

bool LampsWorkspace::addCieLamp(const QString& illuminant)
{
    verstak::Json edited = study();
    if (!edited.contains("lamps"))
        edited["lamps"] = verstak::Json::array();
    verstak::Json lamp = {{"name", uniqueLampName(tr("CIE %1").arg(illuminant)).toStdString()},
                          {"spectrum", {{"cie", illuminant.toStdString()}}}};
    edited["lamps"].push_back(std::move(lamp));
    if (!commitIfValid(edited, tr("Add CIE %1").arg(illuminant)))
        return false;
    lamps_->setCurrentRow(lamps_->count() - 1);
    return true;
}

bool LampsWorkspace::importSpectrumFile(const QString& path)
{
    verstak::Json edited = study();
    if (!edited.contains("lamps"))
        edited["lamps"] = verstak::Json::array();
    const QString name = uniqueLampName(QFileInfo(path).completeBaseName());
    verstak::Json lamp = {{"name", name.toStdString()}, {"spectrum", {{"file", storedSpectrumPath(path).toStdString()}}}};
    edited["lamps"].push_back(std::move(lamp));
    if (!commitIfValid(edited, tr("Import %1").arg(QFileInfo(path).fileName())))
        return false;
    lamps_->setCurrentRow(lamps_->count() - 1);
    return true;
}

void LampsWorkspace::importDialog()
{
    QSettings settings;
    const QString studyDir = source().startsWith(QLatin1Char(':')) ? QDir::homePath() : QFileInfo(source()).absolutePath();
    const QString dir = settings.value(QStringLiteral("files/spectrumDir"), studyDir).toString();
    const QStringList paths = QFileDialog::getOpenFileNames(
        this, tr("Import spectrum files"), dir,
        tr("Spectra (*.csv *.tsv *.txt *.dat);;All files (*)"));
    if (paths.isEmpty())
        return;
    settings.setValue(QStringLiteral("files/spectrumDir"), QFileInfo(paths.first()).absolutePath());
    for (const QString& path : paths)
        importSpectrumFile(path);
}

bool LampsWorkspace::removeLamp(int index)
{
    verstak::Json edited = study();
    const int count = static_cast<int>(edited.value("lamps", verstak::Json::array()).size());
    if (index < 0 || index >= count)
        return false;
    const QString name = QString::fromStdString(edited["lamps"][static_cast<std::size_t>(index)].value("name", std::string()));
    edited["lamps"].erase(static_cast<std::size_t>(index));
    if (!commitIfValid(edited, tr("Remove %1").arg(name)))
        return false;
    lamps_->setCurrentRow(std::min(index, lamps_->count() - 1));
    return true;
}

bool LampsWorkspace::moveLamp(int from, int to)
{
    verstak::Json edited = study();
    const int count = static_cast<int>(edited.value("lamps", verstak::Json::array()).size());
    if (from < 0 || from >= count || to < 0 || to >= count || from == to)
        return false;
    verstak::Json& entries = edited["lamps"];
    verstak::Json moved = entries[static_cast<std::size_t>(from)];
    entries.erase(static_cast<std::size_t>(from));
    entries.insert(entries.begin() + to, moved);
    if (!commitIfValid(edited, tr("Move %1").arg(QString::fromStdString(moved.value("name", std::string())))))
        return false;
    lamps_->setCurrentRow(to);
    return true;
}

bool LampsWorkspace::renameLamp(int index, const QString& name)
{
    verstak::Json edited = study();
    const int count = static_cast<int>(edited.value("lamps", verstak::Json::array()).size());
    if (index < 0 || index >= count)
        return false;
    edited["lamps"][static_cast<std::size_t>(index)]["name"] = name.trimmed().toStdString();
    if (!commitIfValid(edited, tr("Rename lamp to %1").arg(name.trimmed())))
        return false;
    lamps_->setCurrentRow(index);
    return true;
}

bool LampsWorkspace::setWhitePoint(const QString& white)
{
    verstak::Json edited = study();
    edited["white_point"] = white.toStdString();
    return commitIfValid(edited, tr("White point %1").arg(white));
}

std::optional<double> LampsWorkspace::parseNumberText(const QString& text, const QString& what)
{
    // A decimal point, or a decimal comma as Russian users write it (never a digit group).
    QString plain = text.trimmed();
    if (!plain.contains(QLatin1Char('.')))
        plain.replace(QLatin1Char(','), QLatin1Char('.'));
    bool ok = false;
    const double value = QLocale::c().toDouble(plain, &ok);
    if (!ok || !std::isfinite(value))
    {
        rejectEdit(tr("%1: “%2” is not a number").arg(what, text.trimmed().left(40)));
        return std::nullopt;
    }
    return value;
}

bool LampsWorkspace::setLampNumber(int index, const QString& field, const QString& text)
{
    verstak::Json edited = study();
    if (index < 0 || index >= static_cast<int>(edited.value("lamps", verstak::Json::array()).size()))
        return false;
    verstak::Json& lamp = edited["lamps"][static_cast<std::size_t>(index)];
    const QString name = QString::fromStdString(lamp.value("name", std::string()));
    const std::string key = field.toStdString();
    if (text.trimmed().isEmpty())
    {
        if (!lamp.contains(key))
            return true;
        lamp.erase(key);
        return commitIfValid(edited, tr("Clear %1 of %2").arg(field, name));
    }
    const auto value = parseNumberText(text, QStringLiteral("lamps[%1].%2").arg(index).arg(field));
    if (!value)
        return false;
    lamp[key] = *value;
    return commitIfValid(edited, tr("Set %1 of %2 to %3").arg(field, name, text.trimmed()));
}

bool LampsWorkspace::setLampScale(int index, const QString& field, const QString& text)
{
    verstak::Json edited = study();
    if (index < 0 || index >= static_cast<int>(edited.value("lamps", verstak::Json::array()).size()))
        return false;
    verstak::Json& lamp = edited["lamps"][static_cast<std::size_t>(index)];
    const QString name = QString::fromStdString(lamp.value("name", std::string()));
    verstak::Json& spectrum = lamp["spectrum"];
    const bool had = spectrum.contains("scale_to_flux_lm") || spectrum.contains("scale_to_radiant_W");
    spectrum.erase("scale_to_flux_lm");
    spectrum.erase("scale_to_radiant_W");
    if (field.isEmpty())
        return !had || commitIfValid(edited, tr("Use the spectrum of %1 as given").arg(name));
    const auto value = parseNumberText(text, QStringLiteral("lamps[%1].spectrum.%2").arg(index).arg(field));
    if (!value)
        return false;
    spectrum[field.toStdString()] = *value;
    return commitIfValid(edited, tr("Scale %1 to %2 %3")
                                     .arg(name, text.trimmed(),
                                          field == QLatin1String("scale_to_flux_lm") ? tr("lm") : tr("W")));
}

bool LampsWorkspace::setImportOption(int index, const QString& key, const QVariant& value)
{
    verstak::Json edited = study();
    if (index < 0 || index >= static_cast<int>(edited.value("lamps", verstak::Json::array()).size()))
        return false;
    verstak::Json& lamp = edited["lamps"][static_cast<std::size_t>(index)];
    verstak::Json& spectrum = lamp["spectrum"];
    const std::string k = key.toStdString();
    if (!value.isValid())
    {
        if (!spectrum.contains(k))
            return true;
        spectrum.erase(k);
    }
    else if (value.typeId() == QMetaType::Int)
        spectrum[k] = value.toInt();
    else
        spectrum[k] = value.toString().toStdString();
    if (edited == study())
        return true; // e.g. the column spin box left without a change
    return commitIfValid(edited, tr("Import option %1 of %2").arg(key, QString::fromStdString(lamp.value("name", std::string()))));
}

bool LampsWorkspace::eventFilter(QObject* watched, QEvent* event)
{
    // Spectrum files dropped on the lamp list are imported (study files still go to the
    // main window, which opens them).
    if (watched == lamps_->viewport() && (event->type() == QEvent::DragEnter || event->type() == QEvent::DragMove))
    {
        auto* drag = static_cast<QDragMoveEvent*>(event);
        bool any = false;
        for (const QUrl& url : drag->mimeData()->urls())
            any = any || (url.isLocalFile() && isSpectrumFile(url.toLocalFile()));
        if (any)
            drag->acceptProposedAction();
        else
            drag->ignore();
        return true;
    }
    if (watched == lamps_->viewport() && event->type() == QEvent::Drop)
    {
        auto* drop = static_cast<QDropEvent*>(event);
        for (const QUrl& url : drop->mimeData()->urls())
            if (url.isLocalFile() && isSpectrumFile(url.toLocalFile()))
                importSpectrumFile(url.toLocalFile());
        drop->acceptProposedAction();
        return true;
    }
    return Workspace::eventFilter(watched, event);
}

void LampsWorkspace::showStudy()
{
    const verstak::Json& s = study();
    showStudyHeader();
    updating_ = true;
    const int selected = lamps_->currentRow();
    lamps_->clear();
    for (const auto& lamp : s.value("lamps", verstak::Json::array()))
    {
        auto* item = new QListWidgetItem(QString::fromStdString(lamp.value("name", std::string())), lamps_);
        item->setFlags(item->flags() | Qt::ItemIsEditable);
        const verstak::Json spectrum = lamp.value("spectrum", verstak::Json::object());
        if (spectrum.contains("model"))
            item->setToolTip(tr("Spectral MODEL (mercury lines + phosphor bands), not a measurement"));
    }
    lamps_->setCurrentRow(std::min(std::max(selected, 0), lamps_->count() - 1));
    const int white = whitePoint_->findData(QString::fromStdString(s.value("white_point", std::string("E"))));
    whitePoint_->setCurrentIndex(std::max(white, 0));
    renderColours_->setChecked(s.value("render_colours", true));
    updating_ = false;
    updateButtons();
    showSelectedSource();
    updateValidation();
}

void LampsWorkspace::updateButtons()
{
    const int row = lamps_->currentRow();
    remove_->setEnabled(row >= 0);
    up_->setEnabled(row > 0);
    down_->setEnabled(row >= 0 && row + 1 < lamps_->count());
}

void LampsWorkspace::showSelectedSource()
{
    const verstak::Json lamps = study().value("lamps", verstak::Json::array());
    const int row = lamps_->currentRow();
    if (row < 0 || row >= static_cast<int>(lamps.size()))
    {
        sourceDetails_->setText(tr("No lamp selected."));
        return;
    }
    const verstak::Json spectrum = lamps[static_cast<std::size_t>(row)].value("spectrum", verstak::Json::object());
    QString text;
    if (spectrum.contains("cie"))
        text = tr("Spectrum: CIE standard illuminant %1 (tabulated CIE data)")
                   .arg(QString::fromStdString(spectrum["cie"].get<std::string>()));
    else if (spectrum.contains("file"))
        text = tr("Spectrum: file %1").arg(QString::fromStdString(spectrum["file"].get<std::string>()));
    else if (spectrum.contains("model"))
    {
        const verstak::Json model = spectrum["model"];
        QStringList bands;
        for (const auto& band : model.value("bands", verstak::Json::array()))
            bands << tr("%1 at %2 nm").arg(QString::fromStdString(band.value("name", std::string())))
                         .arg(band.value("peak_nm", 0.0));
        text = tr("Spectrum: MODEL (mercury lines + phosphor bands), not a measurement. Bands: %1")
                   .arg(bands.isEmpty() ? tr("none") : bands.join(QStringLiteral("; ")));
    }
    else if (spectrum.contains("planckian_K"))
        text = tr("Spectrum: Planckian radiator at %1 K").arg(spectrum["planckian_K"].get<double>());
    else if (spectrum.contains("daylight_K"))
        text = tr("Spectrum: CIE daylight at %1 K").arg(spectrum["daylight_K"].get<double>());
    sourceDetails_->setText(text);
    showSelectedLampData();
}

void LampsWorkspace::showSelectedLampData()
{
    const verstak::Json lamps = study().value("lamps", verstak::Json::array());
    const int row = lamps_->currentRow();
    const bool selected = row >= 0 && row < static_cast<int>(lamps.size());
    lampData_->setEnabled(selected);
    const verstak::Json lamp = selected ? lamps[static_cast<std::size_t>(row)] : verstak::Json::object();
    const verstak::Json spectrum = lamp.value("spectrum", verstak::Json::object());
    const bool wasUpdating = updating_;
    updating_ = true;
    auto number = [&](const verstak::Json& object, const char* key) {
        return object.contains(key) && object[key].is_number() ? QLocale().toString(object[key].get<double>(), 'g', 10)
                                                               : QString();
    };
    power_->setText(number(lamp, "power_W"));
    voltage_->setText(number(lamp, "voltage_V"));
    current_->setText(number(lamp, "current_A"));
    for (QLineEdit* edit : {power_, voltage_, current_})
        edit->setModified(false);
    if (lamp.contains("power_W") && lamp.contains("voltage_V") && lamp.contains("current_A"))
        powerFactor_->setText(tr("λ = P/(U·I) = %1")
                                  .arg(QLocale().toString(lamp["power_W"].get<double>() /
                                                              (lamp["voltage_V"].get<double>() * lamp["current_A"].get<double>()),
                                                          'f', 4)));
    else
        powerFactor_->setText(tr("needs P, U and I"));
    const QString scale = spectrum.contains("scale_to_flux_lm")    ? QStringLiteral("scale_to_flux_lm")
                          : spectrum.contains("scale_to_radiant_W") ? QStringLiteral("scale_to_radiant_W")
                                                                    : QString();
    scaleKind_->setCurrentIndex(std::max(scaleKind_->findData(scale), 0));
    scaleValue_->setText(scale.isEmpty() ? QString() : number(spectrum, scale.toLatin1().constData()));
    scaleValue_->setEnabled(!scale.isEmpty());
    scaleValue_->setModified(false);
    const bool file = spectrum.contains("file");
    importBox_->setVisible(file);
    column_->setValue(spectrum.contains("column") && spectrum["column"].is_number_integer() ? spectrum["column"].get<int>() : 1);
    const QString wavelengthUnit = QString::fromStdString(spectrum.value("wavelength_unit", std::string("nm")));
    wavelengthUnit_->setCurrentIndex(std::max(wavelengthUnit_->findData(wavelengthUnit == QLatin1String("µm") ? QStringLiteral("um") : wavelengthUnit), 0));
    valueUnit_->setCurrentIndex(std::max(valueUnit_->findData(QString::fromStdString(spectrum.value("unit", std::string()))), 0));
    updating_ = wasUpdating;
}

void LampsWorkspace::showOutput(const verstak::RunOutput& output)
{
    results_->setOutput(output);
    for (const char* id : {"spectrum", "spectrum_absolute", "photon_spectrum"})
        shadePhotonBands(results_->plot(QLatin1String(id)));
    const auto colours = std::find_if(output.tables.begin(), output.tables.end(),
                                      [](const verstak::Table& t) { return t.id == "test_colours"; });
    if (colours != output.tables.end())
        colourPanel_->setTable(*colours);
    else if (!study().value("render_colours", true))
        colourPanel_->clear(tr("Test colours are not rendered: switch on “Render the eight test colours” in Options."));
    else
        colourPanel_->clear(tr("This run has no lamps, so there are no test colours to show."));
}
