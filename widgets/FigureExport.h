// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writing figures and tables to files without any window: the CLI, the report and the
// PlotView context menu all go through these functions, so the files are the same
// whichever way they were made. A QApplication must exist for the image formats.
#pragma once

#include "common/output.h"

#include <QSize>
#include <QByteArray>
#include <QString>
#include <QStringList>

namespace verstak {

/// Check that `figure` can be plotted and exported: every series has as many x as y values,
/// all finite ("series 'x(t)' point 17 is not finite"), y > 0 on a logarithmic y axis and
/// a colour that is empty or "#rrggbb". Throws std::invalid_argument naming the problem.
void validateFigure(const Figure& figure);

/// Render `figure` off-screen and write <directory>/<figure.id>.<format> for each of
/// `formats` ("png", "svg", "pdf", "csv"); the directory is created if needed. `size` is the
/// layout size in pixels of 1/96 inch (the PDF page gets the same physical size).
/// Returns the paths written; on failure stops, sets *error and returns what was written.
QStringList exportFigureFiles(const Figure& figure, const QString& directory, const QStringList& formats,
                              QSize size = {1000, 650}, QString* error = nullptr);

/// CSV of a figure's data (RFC 4180, CRLF line ends, numbers in the shortest form that
/// reads back to the same double). When every series has the same x values there is one
/// x column (named by the x label) followed by one column per series; otherwise each
/// series has its own "<series> x","<series> y" pair and shorter series leave empty fields.
bool writeFigureCsv(const Figure& figure, const QString& path, QString* error = nullptr);

/// Append one CSV field (RFC 4180): quoted when it holds a comma, a quote or a line
/// break, quotes doubled. Every CSV writer of the project goes through this.
void appendCsvField(QByteArray& out, const std::string& field);

/// CSV of a table (RFC 4180): a header of the column names, then the rows; fields with a
/// comma, a quote or a line break are quoted, quotes doubled. Short rows are padded.
bool writeTableCsv(const Table& table, const QString& path, QString* error = nullptr);

} // namespace verstak
