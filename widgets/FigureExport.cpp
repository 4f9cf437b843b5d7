// SPDX-License-Identifier: GPL-3.0-or-later
#include "FigureExport.h"

#include "PlotView.h"

#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QSaveFile>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace verstak {

namespace {

// lupdate files the tr() calls of this file under the enclosing namespace's context.
QString tr(const char* text) { return QCoreApplication::translate("verstak", text); }

std::string quoted(const std::string& name) { return "'" + name + "'"; }

bool isHexColour(const std::string& colour)
{
    if (colour.size() != 7 || colour[0] != '#')
        return false;
    for (std::size_t i = 1; i < colour.size(); ++i) {
        if (!std::isxdigit(static_cast<unsigned char>(colour[i])))
            return false;
    }
    return true;
}

// Shortest text that reads back as the same double (std::to_chars round-trip guarantee).
void appendNumber(QByteArray& out, double value)
{
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr - buffer);
}

void appendRecord(QByteArray& out, const std::vector<std::string>& fields)
{
    for (std::size_t i = 0; i < fields.size(); ++i) {
        if (i > 0)
            out.append(',');
        appendCsvField(out, fields[i]);
    }
    out.append("\r\n");
}

bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* error)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        if (error)
            *error = tr("Cannot write %1: %2").arg(QDir::toNativeSeparators(path), file.errorString());
        return false;
    }
    return true;
}

std::string seriesColumnName(const Series& series, std::size_t index)
{
    return series.name.empty() ? "series " + std::to_string(index + 1) : series.name;
}

} // namespace

void appendCsvField(QByteArray& out, const std::string& field)
{
    if (field.find_first_of(",\"\r\n") == std::string::npos) {
        out.append(field.data(), qsizetype(field.size()));
        return;
    }
    out.append('"');
    for (char c : field) {
        if (c == '"')
            out.append('"');
        out.append(c);
    }
    out.append('"');
}

void validateFigure(const Figure& figure)
{
    for (const Series& series : figure.series) {
        const std::string name = quoted(series.name);
        if (series.x.size() != series.y.size()) {
            throw std::invalid_argument(tr("series %1 has %2 x values but %3 y values")
                                            .arg(QString::fromStdString(name))
                                            .arg(series.x.size())
                                            .arg(series.y.size())
                                            .toStdString());
        }
        for (std::size_t i = 0; i < series.x.size(); ++i) {
            if (!std::isfinite(series.x[i]) || !std::isfinite(series.y[i])) {
                throw std::invalid_argument(
                    tr("series %1 point %2 is not finite").arg(QString::fromStdString(name)).arg(i).toStdString());
            }
            if (figure.logY && series.y[i] <= 0) {
                throw std::invalid_argument(tr("series %1 point %2 has y = %3, which a logarithmic axis cannot show")
                                                .arg(QString::fromStdString(name))
                                                .arg(i)
                                                .arg(series.y[i])
                                                .toStdString());
            }
        }
        if (!series.color.empty() && !isHexColour(series.color)) {
            throw std::invalid_argument(tr("series %1 has colour '%2', expected #rrggbb")
                                            .arg(QString::fromStdString(name), QString::fromStdString(series.color))
                                            .toStdString());
        }
    }
}

bool writeFigureCsv(const Figure& figure, const QString& path, QString* error)
{
    try {
        validateFigure(figure);
    } catch (const std::invalid_argument& invalid) {
        if (error)
            *error = QString::fromStdString(invalid.what());
        return false;
    }

    const std::vector<Series>& series = figure.series;
    bool sharedX = !series.empty();
    for (const Series& s : series)
        sharedX = sharedX && s.x == series.front().x;

    QByteArray out;
    std::vector<std::string> header;
    if (sharedX) {
        header.push_back(figure.xLabel.empty() ? "x" : figure.xLabel);
        for (std::size_t i = 0; i < series.size(); ++i)
            header.push_back(seriesColumnName(series[i], i));
        appendRecord(out, header);
        const std::vector<double>& x = series.front().x;
        for (std::size_t row = 0; row < x.size(); ++row) {
            appendNumber(out, x[row]);
            for (const Series& s : series) {
                out.append(',');
                appendNumber(out, s.y[row]);
            }
            out.append("\r\n");
        }
    } else {
        std::size_t rows = 0;
        for (std::size_t i = 0; i < series.size(); ++i) {
            header.push_back(seriesColumnName(series[i], i) + " x");
            header.push_back(seriesColumnName(series[i], i) + " y");
            rows = std::max(rows, series[i].x.size());
        }
        if (series.empty())
            header.push_back(figure.xLabel.empty() ? "x" : figure.xLabel);
        appendRecord(out, header);
        for (std::size_t row = 0; row < rows; ++row) {
            for (std::size_t i = 0; i < series.size(); ++i) {
                if (i > 0)
                    out.append(',');
                if (row < series[i].x.size()) { // shorter series leave their fields empty
                    appendNumber(out, series[i].x[row]);
                    out.append(',');
                    appendNumber(out, series[i].y[row]);
                } else {
                    out.append(',');
                }
            }
            out.append("\r\n");
        }
    }
    return writeFileAtomically(path, out, error);
}

bool writeTableCsv(const Table& table, const QString& path, QString* error)
{
    QByteArray out;
    appendRecord(out, table.columns);
    for (const std::vector<std::string>& row : table.rows) {
        std::vector<std::string> fields = row;
        if (fields.size() < table.columns.size())
            fields.resize(table.columns.size());
        appendRecord(out, fields);
    }
    return writeFileAtomically(path, out, error);
}

QStringList exportFigureFiles(const Figure& figure, const QString& directory, const QStringList& formats, QSize size,
                              QString* error)
{
    QStringList written;
    auto fail = [&](const QString& message) {
        if (error)
            *error = message;
        return written;
    };
    const QString figureName = QString::fromStdString(figure.id.empty() ? figure.title : figure.id);
    try {
        validateFigure(figure);
    } catch (const std::invalid_argument& invalid) {
        return fail(tr("figure '%1': %2").arg(figureName, QString::fromStdString(invalid.what())));
    }
    if (!QDir().mkpath(directory))
        return fail(tr("Cannot create the directory %1").arg(QDir::toNativeSeparators(directory)));

    // The id is a file stem by contract; keep a stray separator from escaping the directory.
    QString stem = QString::fromStdString(figure.id);
    stem.replace(QLatin1Char('/'), QLatin1Char('_')).replace(QLatin1Char('\\'), QLatin1Char('_'));
    if (stem.isEmpty())
        stem = QStringLiteral("figure");

    std::unique_ptr<PlotView> view; // built on the first image format: CSV needs no widget
    for (const QString& requested : formats) {
        const QString format = requested.trimmed().toLower();
        const QString path = QDir(directory).filePath(stem + QLatin1Char('.') + format);
        QString problem;
        bool ok = false;
        if (format == QLatin1String("csv")) {
            ok = writeFigureCsv(figure, path, &problem);
        } else if (format == QLatin1String("png") || format == QLatin1String("svg") || format == QLatin1String("pdf")) {
            if (!qobject_cast<QApplication*>(QCoreApplication::instance()))
                return fail(tr("Exporting figures as images needs a QApplication (e.g. on the offscreen platform)"));
            if (!view) {
                view = std::make_unique<PlotView>();
                view->resize(size);
                view->setFigure(figure);
            }
            if (format == QLatin1String("png"))
                ok = view->exportPng(path, size, 1.0, &problem);
            else if (format == QLatin1String("svg"))
                ok = view->exportSvg(path, size, &problem);
            else
                ok = view->exportPdf(path, QSizeF(size), PlotView::PageUnit::Pixel, &problem);
        } else {
            return fail(tr("Unknown figure format '%1' (expected png, svg, pdf or csv)").arg(requested));
        }
        if (!ok)
            return fail(problem);
        if (!written.contains(path))
            written.push_back(path);
    }
    return written;
}

} // namespace verstak
