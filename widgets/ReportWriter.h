// SPDX-License-Identifier: GPL-3.0-or-later
//
// ReportWriter: an A4 PDF report of a run, laid out by Qt's rich-text engine.
//
//   verstak::ReportWriter report;
//   report.setTitle("SDRE: article case");
//   report.addParameters({{"horizon", "20 s"}, {"Q", "diag(1, 1)"}});
//   report.addFigure(figure);                 // rendered by PlotView at 300 dpi
//   report.addImage(screenshot, "3D view");   // e.g. a VTK scene grabbed by the caller
//   report.addTable(table);
//   if (!report.write("report.pdf", &error)) ...
//
// The blocks appear in the order they were added, below a title block with the date and the
// program version; figures and tables are numbered, every page has a footer with the page
// number. Needs a QApplication when figures are added (PlotView is a widget), otherwise a
// QGuiApplication.
#pragma once

#include "common/output.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QImage>
#include <QList>
#include <QString>

#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace verstak {

class ReportWriter
{
    Q_DECLARE_TR_FUNCTIONS(verstak::ReportWriter)

public:
    using Parameters = std::vector<std::pair<std::string, std::string>>;

    void setTitle(const QString& title) { title_ = title; }
    /// The "generated" date; by default the time write() is called.
    void setTimestamp(const QDateTime& timestamp) { timestamp_ = timestamp; }

    void addSection(const QString& heading);
    /// A two-column "Parameter | Value" table; the heading defaults to "Study parameters".
    void addParameters(const Parameters& parameters, const QString& heading = {});
    /// The caption defaults to the figure's title (which is then not repeated inside the plot).
    void addFigure(const Figure& figure, const QString& caption = {});
    void addImage(const QImage& image, const QString& caption);
    void addTable(const Table& table);
    /// A heading (may be empty) and plain text; blank lines separate paragraphs.
    void addText(const QString& heading, const QString& text);

    /// Write the PDF. Fails with a message naming the problem (unwritable file, a figure
    /// with NaN data, no GUI application).
    bool write(const QString& path, QString* error = nullptr) const;

private:
    struct Section
    {
        QString heading;
    };
    struct ParameterTable
    {
        QString heading;
        Parameters parameters;
    };
    struct FigureBlock
    {
        Figure figure;
        QString caption;
    };
    struct ImageBlock
    {
        QImage image;
        QString caption;
    };
    struct TableBlock
    {
        Table table;
    };
    struct TextBlock
    {
        QString heading;
        QString text;
    };
    using Block = std::variant<Section, ParameterTable, FigureBlock, ImageBlock, TableBlock, TextBlock>;

    QString title_;
    QDateTime timestamp_;
    std::vector<Block> blocks_;
};

/// The standard report of a run: its title and parameters, the figures, the 3D scene images
/// (captioned with RunOutput::scenes' titles, in order) and the tables marked inReport.
bool writeRunReport(const RunOutput& run, const QList<QImage>& sceneImages, const QString& path,
                    QString* error = nullptr);

} // namespace verstak
