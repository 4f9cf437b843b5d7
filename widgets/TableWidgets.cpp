// SPDX-License-Identifier: GPL-3.0-or-later
#include "TableWidgets.h"

#include <QHeaderView>
#include <QTableWidget>

#include <cmath>
#include <limits>

namespace verstak {

QTableWidget* makeTable(QWidget* parent, const QStringList& headers)
{
    auto* table = new QTableWidget(0, int(headers.size()), parent);
    table->setHorizontalHeaderLabels(headers);
    table->horizontalHeader()->setStretchLastSection(true);
    table->verticalHeader()->setVisible(false);
    table->setSelectionBehavior(QAbstractItemView::SelectRows);
    return table;
}

void setRow(QTableWidget* table, int row, const QStringList& cells, bool editable)
{
    for (int c = 0; c < cells.size(); ++c) {
        auto* item = new QTableWidgetItem(cells[c]);
        if (!editable)
            item->setFlags(item->flags() & ~Qt::ItemIsEditable);
        table->setItem(row, c, item);
    }
}

QString cellText(const QTableWidget* table, int row, int column)
{
    const QTableWidgetItem* item = table->item(row, column);
    return item ? item->text().trimmed() : QString();
}

double cellNumber(const QTableWidget* table, int row, int column)
{
    const QTableWidgetItem* item = table->item(row, column);
    bool ok = false;
    const double value = item ? item->text().trimmed().toDouble(&ok) : 0.0;
    return ok ? value : std::numeric_limits<double>::quiet_NaN();
}

Table tableOf(const QTableWidget* view, const std::string& id, const std::string& title)
{
    Table table;
    table.id = id;
    table.title = title;
    for (int c = 0; c < view->columnCount(); ++c)
        table.columns.push_back(view->horizontalHeaderItem(c)->text().toStdString());
    for (int r = 0; r < view->rowCount(); ++r) {
        std::vector<std::string> row;
        for (int c = 0; c < view->columnCount(); ++c)
            row.push_back(cellText(view, r, c).toStdString());
        table.rows.push_back(std::move(row));
    }
    return table;
}

QString archiveClock(double seconds)
{
    if (!std::isfinite(seconds))
        return QString();
    const qint64 s = qint64(std::floor(seconds));
    return QStringLiteral("%1:%2:%3").arg(s / 3600).arg((s / 60) % 60, 2, 10, QLatin1Char('0')).arg(s % 60, 2, 10, QLatin1Char('0'));
}

QString shortNumber(double value, int digits)
{
    return std::isfinite(value) ? QString::number(value, 'g', digits) : QString();
}

} // namespace verstak
