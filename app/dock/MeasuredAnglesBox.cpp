#include "dock/MeasuredAnglesBox.h"

#include "dock/study.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <numbers>

namespace {

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

} // namespace

MeasuredAnglesBox::MeasuredAnglesBox(QWidget* parent) : QGroupBox(tr("Measured angles"), parent)
{
    auto* layout = new QVBoxLayout(this);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("measuredStatus"));
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    convention_ = new QLabel(this);
    convention_->setObjectName(QStringLiteral("measuredConvention"));
    convention_->setWordWrap(true);
    table_ = new QTableWidget(this);
    table_->setObjectName(QStringLiteral("measuredAngles"));
    table_->setColumnCount(5);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setMaximumHeight(170);
    auto* import = new QPushButton(tr("Import CSV…"), this);
    import->setObjectName(QStringLiteral("importAngles"));
    import->setToolTip(tr("Rows point, station, horizontal, vertical separated by ',', ';' or tab; choose how the "
                          "angles are given (A or azimuth or circle readings, elevation or zenith, degrees or gon)"));
    clear_ = new QPushButton(tr("Clear"), this);
    connect(import, &QPushButton::clicked, this, &MeasuredAnglesBox::importRequested);
    connect(clear_, &QPushButton::clicked, this, &MeasuredAnglesBox::clearRequested);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(import);
    buttons->addWidget(clear_);
    buttons->addStretch(1);
    layout->addWidget(status_);
    layout->addWidget(convention_);
    layout->addWidget(table_);
    layout->addLayout(buttons);
}

void MeasuredAnglesBox::setMessage(const QString& text, bool error)
{
    status_->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
    status_->setText(text);
}

QString MeasuredAnglesBox::message() const
{
    return status_->text();
}

int MeasuredAnglesBox::rowCount() const
{
    return table_->rowCount();
}

void MeasuredAnglesBox::showStudy(const verstak::Json& study, const QString& source)
{
    using namespace verstak::dock;
    table_->setRowCount(0);
    table_->setHorizontalHeaderLabels({tr("line"), tr("point"), tr("station"), tr("horizontal, °"), tr("vertical, °")});
    convention_->clear();
    const verstak::Json measured = study.value("measured_angles", verstak::Json::object());
    if (measured.empty())
    {
        setMessage(tr("No measured angles: the points are not measured (the error analysis is the plan). Import a "
                      "CSV file of the angles read on the instruments."),
                   false);
        clear_->setEnabled(false);
        return;
    }
    clear_->setEnabled(true);
    std::vector<MeasuredAngle> rows;
    try
    {
        rows = parseStudy(study, source.toStdString()).measured;
    }
    catch (const std::exception&)
    {
        setMessage(tr("The measured angles cannot be read until the study is valid (see below)."), false);
        return;
    }
    if (!rows.empty())
    {
        // One file reads one convention: name it in the headers.
        const MeasuredAngle& first = rows.front();
        const QString horizontal = first.horizontalKind == HorizontalKind::Azimuth         ? tr("A, °")
                                   : first.horizontalKind == HorizontalKind::SurveyAzimuth ? tr("azimuth α, °")
                                                                                           : tr("circle Hz, °");
        const QString vertical = first.verticalKind == VerticalKind::Elevation ? tr("φ, °") : tr("zenith z, °");
        table_->setHorizontalHeaderLabels({tr("line"), tr("point"), tr("station"), horizontal, vertical});
        convention_->setText(
            first.horizontalKind == HorizontalKind::Azimuth
                ? tr("Read as A (from +x towards +y) and %1.")
                      .arg(first.verticalKind == VerticalKind::Elevation ? tr("φ (elevation)") : tr("z (zenith angle)"))
            : first.horizontalKind == HorizontalKind::SurveyAzimuth
                ? tr("Read as surveying azimuths α (from north = +y, clockwise; A = 90° − α) and %1.")
                      .arg(first.verticalKind == VerticalKind::Elevation ? tr("φ (elevation)") : tr("z (zenith angle)"))
                : tr("Read as horizontal-circle readings Hz (A = ω − Hz, ω from the backsights) and %1.")
                      .arg(first.verticalKind == VerticalKind::Elevation ? tr("φ (elevation)") : tr("z (zenith angle)")));
    }
    table_->setRowCount(static_cast<int>(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i)
    {
        const auto& r = rows[i];
        const QString cells[] = {QString::number(r.line), QString::fromStdString(r.point),
                                 QString::fromStdString(r.station), QString::number(r.horizontal * kDegreesPerRadian, 'f', 8),
                                 QString::number(r.vertical * kDegreesPerRadian, 'f', 8)};
        for (int k = 0; k < 5; ++k)
        {
            auto* item = new QTableWidgetItem(cells[k]);
            if (k >= 3 || k == 0)
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            table_->setItem(static_cast<int>(i), k, item);
        }
    }
    setMessage(measured.contains("csv_file")
                   ? tr("%n measured angle(s) from %1.", nullptr, static_cast<int>(rows.size()))
                         .arg(QString::fromStdString(measured["csv_file"].get<std::string>()))
                   : tr("%n measured angle(s), kept in the study.", nullptr, static_cast<int>(rows.size())),
               false);
}
