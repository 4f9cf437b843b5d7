#include "dock/AngleImportDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace {

void select(QComboBox* box, const verstak::Json& format, const char* key)
{
    const auto found = format.find(key);
    if (found != format.end() && found->is_string())
        box->setCurrentIndex(std::max(0, box->findData(QString::fromStdString(found->get<std::string>()))));
}

} // namespace

AngleImportDialog::AngleImportDialog(const QString& directory, const verstak::Json& format, QWidget* parent)
    : QDialog(parent), directory_(directory)
{
    setWindowTitle(tr("Import measured angles"));
    auto* layout = new QVBoxLayout(this);

    auto* fileRow = new QHBoxLayout;
    path_ = new QLineEdit(this);
    path_->setObjectName(QStringLiteral("anglesPath"));
    auto* browse = new QPushButton(tr("Browse…"), this);
    fileRow->addWidget(path_, 1);
    fileRow->addWidget(browse);
    layout->addLayout(fileRow);
    connect(browse, &QPushButton::clicked, this, &AngleImportDialog::browse);
    connect(path_, &QLineEdit::editingFinished, this, &AngleImportDialog::showPreview);

    auto* form = new QFormLayout;
    horizontal_ = new QComboBox(this);
    horizontal_->addItem(tr("A: from +x towards +y (counter-clockwise)"), QStringLiteral("A"));
    horizontal_->addItem(tr("surveying azimuth α: from north (+y) clockwise"), QStringLiteral("azimuth"));
    horizontal_->addItem(tr("Hz: raw horizontal-circle readings (clockwise) with backsights"), QStringLiteral("hz"));
    vertical_ = new QComboBox(this);
    vertical_->addItem(tr("φ: elevation above the horizon"), QStringLiteral("phi"));
    vertical_->addItem(tr("z: zenith angle"), QStringLiteral("zenith"));
    auto unitBox = [this] {
        auto* box = new QComboBox(this);
        box->addItem(tr("degrees (41.9476 or 41°56'51.4\" or 41 56 51.4)"), QStringLiteral("deg"));
        box->addItem(tr("gon (400 to the circle)"), QStringLiteral("gon"));
        return box;
    };
    horizontalUnit_ = unitBox();
    verticalUnit_ = unitBox();
    horizontal_->setObjectName(QStringLiteral("horizontalKind"));
    vertical_->setObjectName(QStringLiteral("verticalKind"));
    form->addRow(tr("Horizontal angle"), horizontal_);
    form->addRow(tr("   in"), horizontalUnit_);
    form->addRow(tr("Vertical angle"), vertical_);
    form->addRow(tr("   in"), verticalUnit_);
    layout->addLayout(form);

    auto* conventions = new QLabel(
        tr("<p>Rows: <b>point, station, horizontal, vertical</b>, separated by ',', ';' or tab (with ';' or tab a "
           "decimal comma is fine); '#' starts a comment. The workbench's own convention is A from the +x axis "
           "towards +y and φ up from the horizon; a surveying azimuth α counts from north (+y) clockwise, so "
           "A = 90° − α, and the zenith angle z = 90° − φ. Circle readings Hz need a backsight from every station "
           "to a known point (a row whose point is another station, or a common point on the network): the "
           "station's orientation is solved in the adjustment.</p>"
           "<p>A header line names the columns in any order and overrides the choice above: point, station, "
           "A / azimuth / hz and phi / zenith, each with _deg, _dms or _gon (e.g. <tt>point,station,hz_gon,"
           "zenith_gon</tt>).</p>"),
        this);
    conventions->setObjectName(QStringLiteral("angleConventions"));
    conventions->setWordWrap(true);
    layout->addWidget(conventions);

    preview_ = new QPlainTextEdit(this);
    preview_->setReadOnly(true);
    preview_->setMaximumBlockCount(12);
    preview_->setPlaceholderText(tr("The first lines of the file appear here."));
    preview_->setFixedHeight(150);
    layout->addWidget(preview_);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Import"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    setFormat(format);
    resize(640, 520);
}

QString AngleImportDialog::path() const
{
    return path_->text();
}

void AngleImportDialog::setPath(const QString& path)
{
    path_->setText(path);
    showPreview();
}

verstak::Json AngleImportDialog::format() const
{
    return {{"horizontal", horizontal_->currentData().toString().toStdString()},
            {"vertical", vertical_->currentData().toString().toStdString()},
            {"horizontal_unit", horizontalUnit_->currentData().toString().toStdString()},
            {"vertical_unit", verticalUnit_->currentData().toString().toStdString()}};
}

void AngleImportDialog::setFormat(const verstak::Json& format)
{
    select(horizontal_, format, "horizontal");
    select(vertical_, format, "vertical");
    select(horizontalUnit_, format, "horizontal_unit");
    select(verticalUnit_, format, "vertical_unit");
}

void AngleImportDialog::browse()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Import measured angles"),
                                                      path_->text().isEmpty() ? directory_ : QFileInfo(path_->text()).path(),
                                                      tr("Measured angles (*.csv *.tsv *.txt);;All files (*)"));
    if (!path.isEmpty())
        setPath(path);
}

void AngleImportDialog::showPreview()
{
    QFile file(path_->text());
    // Only a regular file: a FIFO or a device would block the dialog.
    if (!QFileInfo(path_->text()).isFile() || !file.open(QIODevice::ReadOnly))
    {
        preview_->setPlainText(path_->text().isEmpty() ? QString() : tr("(cannot read %1)").arg(path_->text()));
        return;
    }
    QStringList lines;
    while (lines.size() < 12 && !file.atEnd())
        lines << QString::fromUtf8(file.readLine(4096)).trimmed();
    preview_->setPlainText(lines.join(QLatin1Char('\n')));
}
