// SPDX-License-Identifier: GPL-3.0-or-later
#include "HeatMapView.h"

#include "FigureExport.h"
#include "PaintExport.h"
#include "common/output.h"

#include <QContextMenuEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace verstak {

namespace {

// ColorBrewer RdYlGn reversed (small = green), as the 3D views' "green-red" map.
const std::array<QColor, 6> kStops{QColor(0x1a, 0x98, 0x50), QColor(0x91, 0xcf, 0x60), QColor(0xd9, 0xef, 0x8b),
                                   QColor(0xfe, 0xe0, 0x8b), QColor(0xfc, 0x8d, 0x59), QColor(0xd7, 0x30, 0x27)};

QColor colourAt(double t, bool smallIsGreen)
{
    t = std::clamp(smallIsGreen ? t : 1.0 - t, 0.0, 1.0) * static_cast<double>(kStops.size() - 1);
    const auto k = std::min(static_cast<std::size_t>(t), kStops.size() - 2);
    const double f = t - static_cast<double>(k);
    const QColor& a = kStops[k];
    const QColor& b = kStops[k + 1];
    return QColor::fromRgbF(static_cast<float>(a.redF() + f * (b.redF() - a.redF())),
                            static_cast<float>(a.greenF() + f * (b.greenF() - a.greenF())),
                            static_cast<float>(a.blueF() + f * (b.blueF() - a.blueF())));
}

} // namespace

struct HeatMapView::Layout
{
    QRectF cells;
    QRectF bar;
    double cellWidth = 0, cellHeight = 0;
};

HeatMapView::HeatMapView(QWidget* parent) : QWidget(parent)
{
    setMouseTracking(true);
    setMinimumSize(320, 160);
}

void HeatMapView::setData(Data data)
{
    if (data.values.size() != static_cast<std::size_t>(data.rows.size()) * static_cast<std::size_t>(data.columns.size()))
        throw std::invalid_argument("heat map: " + std::to_string(data.values.size()) + " values for " +
                                    std::to_string(data.rows.size()) + " × " + std::to_string(data.columns.size()) +
                                    " cells");
    data_ = std::move(data);
    bool any = false;
    for (const double v : data_.values)
        if (std::isfinite(v))
        {
            low_ = any ? std::min(low_, v) : v;
            high_ = any ? std::max(high_, v) : v;
            any = true;
        }
    if (!any)
        low_ = 0, high_ = 1;
    if (high_ <= low_)
    {
        const double pad = low_ != 0 ? 0.05 * std::abs(low_) : 1.0;
        low_ -= pad;
        high_ += pad;
    }
    hover_.clear();
    update();
}

HeatMapView::Layout HeatMapView::layoutFor(QSize size) const
{
    Layout l;
    const double left = 86, right = 92, top = 30, bottom = 46;
    l.cells = QRectF(left, top, std::max(10.0, size.width() - left - right), std::max(10.0, size.height() - top - bottom));
    l.bar = QRectF(l.cells.right() + 22, top, 14, l.cells.height());
    const auto columns = std::max<qsizetype>(1, data_.columns.size());
    const auto rows = std::max<qsizetype>(1, data_.rows.size());
    l.cellWidth = l.cells.width() / static_cast<double>(columns);
    l.cellHeight = l.cells.height() / static_cast<double>(rows);
    return l;
}

std::pair<int, int> HeatMapView::cellAt(QPoint position) const
{
    const Layout l = layoutFor(size());
    if (!l.cells.contains(position) || data_.rows.isEmpty() || data_.columns.isEmpty())
        return {-1, -1};
    const int column = std::min(static_cast<int>((position.x() - l.cells.left()) / l.cellWidth),
                                static_cast<int>(data_.columns.size()) - 1);
    const int row = std::min(static_cast<int>((position.y() - l.cells.top()) / l.cellHeight),
                             static_cast<int>(data_.rows.size()) - 1);
    return {row, column};
}

void HeatMapView::paint(QPainter& painter, QSize size) const
{
    painter.fillRect(QRect(QPoint(0, 0), size), Qt::white);
    painter.setRenderHint(QPainter::Antialiasing, false);
    const Layout l = layoutFor(size);
    const QFont text = plotFont(12), small = plotFont(11), bold = plotFont(14, QFont::DemiBold);
    painter.setPen(QColor(0x20, 0x24, 0x2c));
    painter.setFont(bold);
    painter.drawText(QRectF(0, 4, size.width(), 22), Qt::AlignHCenter | Qt::AlignVCenter, data_.title);
    const auto columns = static_cast<int>(data_.columns.size());
    const auto rows = static_cast<int>(data_.rows.size());
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c)
        {
            const double v = data_.values[static_cast<std::size_t>(r * columns + c)];
            const QRectF cell(l.cells.left() + c * l.cellWidth, l.cells.top() + r * l.cellHeight, l.cellWidth + 0.5,
                              l.cellHeight + 0.5);
            if (std::isfinite(v))
                painter.fillRect(cell, colourAt((v - low_) / (high_ - low_), data_.smallIsGreen));
            else
                painter.fillRect(cell, QBrush(QColor(0xb0, 0xb0, 0xb0), Qt::BDiagPattern));
        }
    painter.setPen(QColor(0x70, 0x76, 0x80));
    painter.drawRect(l.cells);
    // Labels: as many as fit without overlapping.
    painter.setFont(small);
    const QFontMetricsF metrics(small);
    double widest = 1;
    for (const QString& label : data_.columns)
        widest = std::max(widest, metrics.horizontalAdvance(label));
    const int everyColumn = std::max(1, static_cast<int>(std::ceil((widest + 6) / l.cellWidth)));
    for (int c = 0; c < columns; c += everyColumn)
        painter.drawText(QRectF(l.cells.left() + c * l.cellWidth - 20, l.cells.bottom() + 2, l.cellWidth + 40, 16),
                         Qt::AlignHCenter | Qt::AlignTop, data_.columns[c]);
    const int everyRow = std::max(1, static_cast<int>(std::ceil(16.0 / l.cellHeight)));
    for (int r = 0; r < rows; r += everyRow)
        painter.drawText(QRectF(0, l.cells.top() + r * l.cellHeight, l.cells.left() - 6, l.cellHeight),
                         Qt::AlignRight | Qt::AlignVCenter, data_.rows[r]);
    painter.setFont(text);
    painter.drawText(QRectF(l.cells.left(), l.cells.bottom() + 20, l.cells.width(), 20), Qt::AlignHCenter, data_.columnAxis);
    painter.save();
    painter.translate(12, l.cells.center().y());
    painter.rotate(-90);
    painter.drawText(QRectF(-l.cells.height() / 2, -8, l.cells.height(), 18), Qt::AlignHCenter, data_.rowAxis);
    painter.restore();
    // Colour bar with five labels.
    const int steps = 64;
    for (int k = 0; k < steps; ++k)
    {
        const double t = static_cast<double>(k) / (steps - 1);
        painter.fillRect(QRectF(l.bar.left(), l.bar.bottom() - (k + 1) * l.bar.height() / steps, l.bar.width(),
                                l.bar.height() / steps + 0.5),
                         colourAt(t, data_.smallIsGreen));
    }
    painter.setPen(QColor(0x70, 0x76, 0x80));
    painter.drawRect(l.bar);
    painter.setFont(small);
    for (int k = 0; k <= 4; ++k)
    {
        const double v = low_ + (high_ - low_) * k / 4.0;
        const double y = l.bar.bottom() - l.bar.height() * k / 4.0;
        painter.drawText(QRectF(l.bar.right() + 4, y - 8, 60, 16), Qt::AlignLeft | Qt::AlignVCenter,
                         QString::fromStdString(formatNumber(v, 4)));
    }
    painter.drawText(QRectF(l.bar.left() - 10, l.bar.top() - 18, 80, 16), Qt::AlignLeft, data_.unit);
}

void HeatMapView::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    paint(painter, size());
}

void HeatMapView::mouseMoveEvent(QMouseEvent* event)
{
    const auto [row, column] = cellAt(event->position().toPoint());
    if (row < 0)
    {
        hover_.clear();
        QToolTip::hideText();
        return;
    }
    const double v = data_.values[static_cast<std::size_t>(row) * static_cast<std::size_t>(data_.columns.size()) +
                                  static_cast<std::size_t>(column)];
    hover_ = tr("%1 %2, %3 %4: %5 %6")
                 .arg(data_.rowAxis, data_.rows[row], data_.columnAxis, data_.columns[column],
                      std::isfinite(v) ? QString::fromStdString(formatNumber(v, 5)) : tr("no value"), data_.unit);
    QToolTip::showText(event->globalPosition().toPoint(), hover_, this);
}

void HeatMapView::leaveEvent(QEvent*)
{
    hover_.clear();
}

void HeatMapView::contextMenuEvent(QContextMenuEvent* event)
{
    QMenu menu(this);
    menu.addAction(tr("Export image…"), this, &HeatMapView::exportImageInteractively);
    menu.addAction(tr("Export values as CSV…"), this, &HeatMapView::exportCsvInteractively);
    menu.exec(event->globalPos());
}

PaintPicture HeatMapView::picture() const
{
    return [this](QPainter& painter, QSize layoutSize) { paint(painter, layoutSize); };
}

QImage HeatMapView::renderImage(QSize layoutSize, double devicePixelRatio) const
{
    return renderPicture(layoutSize, devicePixelRatio, picture());
}

bool HeatMapView::exportPng(const QString& path, QSize layoutSize, double scale, QString* error) const
{
    return writePicturePng(path, layoutSize, scale, picture(), error);
}

bool HeatMapView::exportSvg(const QString& path, QSize layoutSize, QString* error) const
{
    return writePictureSvg(path, layoutSize, data_.title, picture(), error);
}

bool HeatMapView::exportPdf(const QString& path, QSizeF sizeMm, QString* error) const
{
    return writePicturePdf(path, sizeMm, data_.title, picture(), error);
}

bool HeatMapView::exportCsv(const QString& path, QString* error) const
{
    Table table{"heat_map", data_.title.toStdString(), {data_.rowAxis.toStdString()}, {}, false};
    for (const QString& c : data_.columns)
        table.columns.push_back(c.toStdString());
    const auto columns = static_cast<std::size_t>(data_.columns.size());
    for (qsizetype r = 0; r < data_.rows.size(); ++r)
    {
        std::vector<std::string> row{data_.rows[r].toStdString()};
        for (std::size_t c = 0; c < columns; ++c)
        {
            const double v = data_.values[static_cast<std::size_t>(r) * columns + c];
            row.push_back(std::isfinite(v) ? formatNumber(v, 12) : std::string());
        }
        table.rows.push_back(std::move(row));
    }
    return writeTableCsv(table, path, error);
}

void HeatMapView::exportImageInteractively()
{
    exportPictureWithDialog(this, size(), QStringLiteral("heat_map"), data_.title, picture());
}

void HeatMapView::exportCsvInteractively()
{
    exportCsvWithDialog(this, tr("Export values as CSV"), QStringLiteral("heat_map"),
                        [this](const QString& path, QString* error) { return exportCsv(path, error); });
}

} // namespace verstak
