// SPDX-License-Identifier: GPL-3.0-or-later
//
// Small helpers for the QTableWidgets of the tabs (alarm lists, journals, editors): a table
// set up the way every tab shows one, rows of text cells, cell reads, and a table's contents
// as a core Table for CSV export and the PDF report.
#pragma once

#include "common/output.h"

#include <QStringList>

class QTableWidget;
class QWidget;

namespace verstak {

/// Read-only-row table with these headers: rows selected whole, last column stretched.
QTableWidget* makeTable(QWidget* parent, const QStringList& headers);
/// Fill row `row` with `cells` (read-only unless `editable`).
void setRow(QTableWidget* table, int row, const QStringList& cells, bool editable = false);
/// Trimmed text of a cell ("" if empty).
QString cellText(const QTableWidget* table, int row, int column);
/// A cell as a number (NaN if empty or not a number).
double cellNumber(const QTableWidget* table, int row, int column);
/// The table's headers and cells as a core Table.
Table tableOf(const QTableWidget* view, const std::string& id, const std::string& title);
/// "1:02:03" for archive seconds ("" for NaN).
QString archiveClock(double seconds);
/// A number with `digits` significant digits ("" for NaN/Inf).
QString shortNumber(double value, int digits = 5);

} // namespace verstak
