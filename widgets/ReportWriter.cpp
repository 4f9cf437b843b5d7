// SPDX-License-Identifier: GPL-3.0-or-later
#include "ReportWriter.h"

#include "CoreText.h"
#include "PlotView.h"

#include <QAbstractTextDocumentLayout>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFont>
#include <QFontMetricsF>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QPdfWriter>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextOption>
#include <QTextFrame>
#include <QTextLayout>
#include <QTextTable>
#include <QUrl>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace verstak {

namespace {

// Page geometry in millimetres (A4 portrait) and print resolution.
constexpr double kPrintDpi = 300.0;
constexpr double kMarginLeftMm = 22.0;
constexpr double kMarginRightMm = 20.0;
constexpr double kMarginTopMm = 20.0;
constexpr double kMarginBottomMm = 22.0;
constexpr double kFigureWidthMm = 160.0;
constexpr double kFigureHeightMm = 100.0;
constexpr double kImageMaxHeightMm = 125.0;

const char* const kAccent = "#1f4e79";
const char* const kMuted = "#5a6470";
const char* const kRule = "#c5cdd6";
const char* const kHeaderFill = "#e7edf4";
const char* const kStripeFill = "#f5f7fa";

// Device pixels of the PDF writer, for what this file paints itself (header, footer).
double devicePixels(double mm) { return mm / 25.4 * kPrintDpi; }

// QTextDocument takes lengths (margins, padding, image sizes) in 1/96-inch pixels and
// scales them to its paint device itself.
double documentPixels(double mm) { return mm / 25.4 * 96.0; }

QString px(double mm) { return QString::number(qRound(documentPixels(mm))); }

QString escaped(const std::string& text) { return QString::fromStdString(text).toHtmlEscaped(); }

bool looksNumeric(const std::string& cell)
{
    bool ok = false;
    QString::fromStdString(cell).trimmed().toDouble(&ok);
    return ok;
}

// Everything the HTML needs besides the blocks' own text: fonts and paragraph spacing.
QString documentStyleSheet()
{
    return QStringLiteral("body { font-family: 'DejaVu Sans'; font-size: 9.5pt; color: #1e2329; }"
                          "h2 { font-size: 12.5pt; font-weight: 600; color: %1; }"
                          "th { font-weight: 600; }")
        .arg(QLatin1String(kAccent));
}

QString heading(const QString& text)
{
    return QStringLiteral("<h2 style=\"margin-top:%1px; margin-bottom:%2px;\">%3</h2>")
        .arg(px(6.0), px(2.5), text.toHtmlEscaped());
}

QString caption(const QString& label, const QString& text)
{
    QString html = QStringLiteral("<p align=\"center\" style=\"font-size:8.5pt; color:#2f3740; margin-top:%1px; "
                                  "margin-bottom:%2px;\"><b>%3</b>")
                       .arg(px(1.5), px(5.0), label.toHtmlEscaped());
    if (!text.isEmpty())
        html += QLatin1Char(' ') + text.toHtmlEscaped();
    return html + QStringLiteral("</p>");
}

constexpr double kTableFontPt = 8.5;
constexpr double kTableFontFloorPt = 6.5; // smallest print a wide table is shrunk to
constexpr double kTableSplitFontPt = 7.5; // the parts of a table split over its columns
constexpr double kCellPaddingMm = 1.3;     // htmlTable's cellpadding, px(1.3), per side

// A table with a shaded header row (repeated on each page), light rules and zebra rows;
// in result tables numbers are right-aligned so that their digits line up.
QString htmlTable(const std::vector<std::string>& columns, const std::vector<std::vector<std::string>>& rows,
                  const QString& width, bool alignNumbers, double fontPt = kTableFontPt)
{
    QString html = QStringLiteral("<table width=\"%1\" cellspacing=\"0\" cellpadding=\"%2\" border=\"1\" "
                                  "style=\"border-collapse:collapse; border-style:solid; border-color:%3; "
                                  "font-size:%5pt; margin-bottom:%4px;\">")
                       .arg(width, px(1.3), QLatin1String(kRule), px(2.0), QString::number(fontPt));
    html += QStringLiteral("<thead><tr bgcolor=\"%1\">").arg(QLatin1String(kHeaderFill));
    for (const std::string& column : columns)
        html += QStringLiteral("<th align=\"left\">%1</th>").arg(coreText(column).toHtmlEscaped());
    html += QStringLiteral("</tr></thead>");
    for (std::size_t r = 0; r < rows.size(); ++r) {
        html += QStringLiteral("<tr bgcolor=\"%1\">").arg(r % 2 ? QLatin1String(kStripeFill) : QLatin1String("#ffffff"));
        for (std::size_t c = 0; c < std::max(columns.size(), rows[r].size()); ++c) {
            const std::string cell = c < rows[r].size() ? rows[r][c] : std::string();
            html += QStringLiteral("<td align=\"%1\">%2</td>")
                        .arg(alignNumbers && looksNumeric(cell) ? QLatin1String("right") : QLatin1String("left"),
                             escaped(cell));
        }
        html += QStringLiteral("</tr>");
    }
    return html + QStringLiteral("</table>");
}

// The columns of a result table as they are printed: which columns, at what size.
struct TablePart
{
    std::vector<std::size_t> columns;
    double fontPt = kTableFontPt;
};

// Qt's table layout breaks words (a "point" header as "poi/nt", numbers mid-digit) once
// the columns' widest words do not fit across the page. So: the widest word of every
// column (header bold) is measured at print resolution; a table that does not fit is
// printed smaller, down to a floor, and beyond that split into column groups that each
// repeat the first (key) column. Words then break only at spaces.
std::vector<TablePart> fitTable(const std::vector<QString>& headers, const std::vector<std::vector<std::string>>& rows)
{
    QImage device(1, 1, QImage::Format_ARGB32);
    device.setDotsPerMeterX(qRound(kPrintDpi / 0.0254));
    device.setDotsPerMeterY(qRound(kPrintDpi / 0.0254));
    const double available = 210.0 - kMarginLeftMm - kMarginRightMm;
    const std::size_t n = headers.size();
    auto widthsAt = [&](double pt) {
        QFont font(QStringLiteral("DejaVu Sans"));
        font.setPointSizeF(pt);
        QFont bold = font;
        bold.setWeight(QFont::DemiBold);
        const QFontMetricsF plain(font, &device), strong(bold, &device);
        auto widest = [](const QFontMetricsF& metrics, const QString& text) {
            double w = 0.0;
            for (const QString& word : text.split(QLatin1Char(' '), Qt::SkipEmptyParts))
                w = std::max(w, metrics.horizontalAdvance(word));
            return w / kPrintDpi * 25.4;
        };
        std::vector<double> widths(n, 0.0);
        for (std::size_t c = 0; c < n; ++c) {
            widths[c] = widest(strong, headers[c]);
            for (const auto& row : rows)
                if (c < row.size())
                    widths[c] = std::max(widths[c], widest(plain, QString::fromStdString(row[c])));
            widths[c] += 2.0 * kCellPaddingMm + 0.6; // padding and rules
        }
        return widths;
    };
    std::vector<std::size_t> all(n);
    for (std::size_t c = 0; c < n; ++c)
        all[c] = c;
    for (double pt = kTableFontPt; pt >= kTableFontFloorPt - 1e-9; pt -= 0.5) {
        const std::vector<double> widths = widthsAt(pt);
        double total = 0.0;
        for (const double w : widths)
            total += w;
        if (total <= available)
            return {{all, pt}};
    }
    const std::vector<double> widths = widthsAt(kTableSplitFontPt);
    std::vector<TablePart> parts;
    TablePart part{{0}, kTableSplitFontPt};
    double used = widths[0];
    for (std::size_t c = 1; c < n; ++c) {
        if (part.columns.size() > 1 && used + widths[c] > available) {
            parts.push_back(part);
            part.columns = {0};
            used = widths[0];
        }
        part.columns.push_back(c);
        used += widths[c];
    }
    parts.push_back(part);
    return parts;
}

QString paragraphs(const QString& text)
{
    QString html;
    const QStringList blocks = text.split(QStringLiteral("\n\n"), Qt::SkipEmptyParts);
    for (const QString& block : blocks) {
        html += QStringLiteral("<p style=\"margin-bottom:%1px;\">%2</p>")
                    .arg(px(2.0), block.trimmed().toHtmlEscaped().replace(QLatin1Char('\n'), QStringLiteral("<br/>")));
    }
    return html;
}

// An image placed on the page: its resource name and its size in device pixels.
struct PlacedImage
{
    QUrl url;
    QSizeF size;
};

QString imageParagraph(const PlacedImage& placed)
{
    // An <h5>: headings are the blocks keepWithNext() keeps with what follows them.
    return QStringLiteral("<h5 align=\"center\" style=\"margin-top:%1px; margin-bottom:0px;\">"
                          "<img src=\"%2\" width=\"%3\" height=\"%4\"/></h5>")
        .arg(px(3.0), placed.url.toString())
        .arg(qRound(placed.size.width()))
        .arg(qRound(placed.size.height()));
}

void drawPageDecorations(QPainter& painter, QSizeF page, int pageNumber, int pageCount, const QString& title,
                         const QString& date)
{
    painter.save();
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPointSizeF(7.5);
    painter.setFont(font);
    painter.setPen(QColor(QLatin1String(kMuted)));
    const double left = devicePixels(kMarginLeftMm);
    const double right = page.width() - devicePixels(kMarginRightMm);
    const double lineHeight = painter.fontMetrics().height();

    // Footer: a thin rule, the program on the left, the page on the right.
    const double footerTop = page.height() - devicePixels(kMarginBottomMm) + devicePixels(7.0);
    painter.setPen(QPen(QColor(QLatin1String(kRule)), devicePixels(0.25)));
    painter.drawLine(QPointF(left, footerTop), QPointF(right, footerTop));
    painter.setPen(QColor(QLatin1String(kMuted)));
    const QRectF footer(left, footerTop + devicePixels(1.5), right - left, lineHeight);
    painter.drawText(footer, Qt::AlignLeft | Qt::AlignVCenter,
                     ReportWriter::tr("Verstak %1").arg(QStringLiteral(VERSTAK_VERSION)) + QStringLiteral(" · ") + date);
    painter.drawText(footer, Qt::AlignRight | Qt::AlignVCenter,
                     ReportWriter::tr("Page %1 of %2").arg(pageNumber).arg(pageCount));

    // Running header from the second page on (the first page has the title block).
    if (pageNumber > 1) {
        const double headerBottom = devicePixels(kMarginTopMm) - devicePixels(5.0);
        const QRectF header(left, headerBottom - lineHeight - devicePixels(1.0), right - left, lineHeight);
        painter.drawText(header, Qt::AlignLeft | Qt::AlignVCenter,
                         painter.fontMetrics().elidedText(title, Qt::ElideRight, int(header.width())));
        painter.setPen(QPen(QColor(QLatin1String(kRule)), devicePixels(0.25)));
        painter.drawLine(QPointF(left, headerBottom), QPointF(right, headerBottom));
    }
    painter.restore();
}

// Moves a heading-level block to the next page when what must follow it on the same page
// does not fit below it any more: a section heading keeps the first line after it, a figure
// (<h5>) its caption, a table caption (<h4>) its whole table, or the header and three rows
// of a long one. Qt's rich text has no "keep with next", so this is a layout pass.
void keepWithNext(QTextDocument& document, double pageHeight, double bodyHeight)
{
    QAbstractTextDocumentLayout* layout = document.documentLayout();
    auto pageOf = [pageHeight](double y) { return int(std::floor(y / pageHeight)); };
    // The bottom of what must share a heading's page; a heading followed by another
    // heading (section, then a table caption) keeps what that one keeps.
    std::function<double(const QTextBlock&)> keepUntil = [&](const QTextBlock& block) -> double {
        const int level = block.blockFormat().headingLevel();
        const QTextBlock next = block.next();
        if (!next.isValid())
            return layout->blockBoundingRect(block).bottom();
        if (level == 4) {
            if (QTextTable* table = QTextCursor(next).currentTable()) {
                const int lastRow = table->rows() <= 12 ? table->rows() - 1 : 3;
                const QTextBlock lastCell = table->cellAt(lastRow, 0).lastCursorPosition().block();
                return layout->blockBoundingRect(lastCell).bottom();
            }
        }
        if (next.blockFormat().headingLevel() > 0 && !QTextCursor(next).currentTable())
            return keepUntil(next);
        const QRectF nextRect = layout->blockBoundingRect(next);
        const QTextLayout* lines = next.layout();
        return level == 2 && lines && lines->lineCount() > 0 ? nextRect.top() + lines->lineAt(0).rect().bottom()
                                                             : nextRect.bottom();
    };
    for (QTextBlock block = document.begin(); block.isValid(); block = block.next()) {
        if (block.blockFormat().headingLevel() == 0 || !block.next().isValid())
            continue;
        const QRectF headingRect = layout->blockBoundingRect(block);
        const double bottom = keepUntil(block);
        const bool split = pageOf(headingRect.top()) != pageOf(bottom - 1);
        if (split && bottom - headingRect.top() < bodyHeight) {
            QTextBlockFormat format;
            format.setPageBreakPolicy(QTextFormat::PageBreak_AlwaysBefore);
            QTextCursor(block).mergeBlockFormat(format);
        }
    }
}

} // namespace

void ReportWriter::addSection(const QString& heading) { blocks_.emplace_back(Section{heading}); }

void ReportWriter::addParameters(const Parameters& parameters, const QString& heading)
{
    blocks_.emplace_back(ParameterTable{heading.isEmpty() ? tr("Study parameters") : heading, parameters});
}

void ReportWriter::addFigure(const Figure& figure, const QString& caption)
{
    blocks_.emplace_back(FigureBlock{figure, caption});
}

void ReportWriter::addImage(const QImage& image, const QString& caption)
{
    blocks_.emplace_back(ImageBlock{image, caption});
}

void ReportWriter::addTable(const Table& table) { blocks_.emplace_back(TableBlock{table}); }

void ReportWriter::addText(const QString& heading, const QString& text) { blocks_.emplace_back(TextBlock{heading, text}); }

bool ReportWriter::write(const QString& path, QString* error) const
{
    auto fail = [error](const QString& message) {
        if (error)
            *error = message;
        return false;
    };
    if (!qobject_cast<QGuiApplication*>(QCoreApplication::instance()))
        return fail(tr("Writing a PDF report needs a QGuiApplication (e.g. on the offscreen platform)"));

    const QString title = title_.isEmpty() ? tr("Verstak report") : title_;
    const QString date = (timestamp_.isValid() ? timestamp_ : QDateTime::currentDateTime())
                             .toString(QStringLiteral("yyyy-MM-dd HH:mm"));

    QTextDocument document;
    // QTextDocument wraps "at word boundary or anywhere" by default, so a table column's
    // minimum width is one character and Qt shares the width out by the cells' full
    // lengths, breaking "130000" as "13000/0". At word boundaries only, a column is never
    // narrower than its widest word, which fitTable has made fit the page.
    QTextOption wrapAtWords = document.defaultTextOption();
    wrapAtWords.setWrapMode(QTextOption::WordWrap);
    document.setDefaultTextOption(wrapAtWords);
    int figureNumber = 0;
    int tableNumber = 0;
    int imageResources = 0;
    auto placeImage = [&](const QImage& image, QSizeF maxSizeMm) {
        const QUrl url(QStringLiteral("verstak-image:%1").arg(++imageResources));
        document.addResource(QTextDocument::ImageResource, url, image);
        const QSizeF size = QSizeF(image.size())
                                .scaled(QSizeF(documentPixels(maxSizeMm.width()), documentPixels(maxSizeMm.height())),
                                        Qt::KeepAspectRatio);
        return PlacedImage{url, size};
    };

    QString html = QStringLiteral("<html><body>");
    html += QStringLiteral("<p style=\"font-size:20pt; font-weight:600; color:%1; margin-top:0px; margin-bottom:%2px;\">"
                           "%3</p>")
                .arg(QLatin1String(kAccent), px(1.5), title.toHtmlEscaped());
    html += QStringLiteral("<p style=\"font-size:9pt; color:%1; margin-bottom:%2px;\">%3</p>")
                .arg(QLatin1String(kMuted), px(2.0),
                     tr("Generated %1 by Verstak %2").arg(date, QStringLiteral(VERSTAK_VERSION)).toHtmlEscaped());
    html += QStringLiteral("<hr/>");

    for (const Block& block : blocks_) {
        if (const auto* section = std::get_if<Section>(&block)) {
            html += heading(section->heading);
        } else if (const auto* parameters = std::get_if<ParameterTable>(&block)) {
            html += heading(parameters->heading);
            std::vector<std::vector<std::string>> rows;
            rows.reserve(parameters->parameters.size());
            for (const auto& [name, value] : parameters->parameters)
                rows.push_back({coreText(name).toStdString(), value});
            html += htmlTable({tr("Parameter").toStdString(), tr("Value").toStdString()}, rows, QStringLiteral("70%"),
                              false);
        } else if (const auto* figureBlock = std::get_if<FigureBlock>(&block)) {
            // The caption carries the title, so the plot itself is drawn without one.
            Figure figure = figureBlock->figure;
            const QString captionText = !figureBlock->caption.isEmpty() ? figureBlock->caption
                                        : !figure.title.empty()         ? coreText(figure.title)
                                                                        : QString::fromStdString(figure.id);
            figure.title.clear();
            if (!qobject_cast<QApplication*>(QCoreApplication::instance()))
                return fail(tr("Figures in a report need a QApplication (e.g. on the offscreen platform)"));
            PlotView view;
            try {
                view.setFigure(std::move(figure));
            } catch (const std::invalid_argument& invalid) {
                return fail(tr("figure '%1': %2")
                                .arg(QString::fromStdString(figureBlock->figure.id), QString::fromUtf8(invalid.what())));
            }
            // Layout size in 1/96-inch pixels = the printed size, so plot fonts come out at 9 pt.
            const QSize layoutSize(qRound(kFigureWidthMm / 25.4 * 96.0), qRound(kFigureHeightMm / 25.4 * 96.0));
            const QImage image = view.renderImage(layoutSize, kPrintDpi / 96.0);
            ++figureNumber;
            html += imageParagraph(placeImage(image, {kFigureWidthMm, kFigureHeightMm}));
            html += caption(tr("Figure %1.").arg(figureNumber), captionText);
        } else if (const auto* imageBlock = std::get_if<ImageBlock>(&block)) {
            if (imageBlock->image.isNull())
                return fail(tr("The image \"%1\" for the report is empty").arg(imageBlock->caption));
            ++figureNumber;
            html += imageParagraph(placeImage(imageBlock->image, {kFigureWidthMm, kImageMaxHeightMm}));
            html += caption(tr("Figure %1.").arg(figureNumber), imageBlock->caption);
        } else if (const auto* tableBlock = std::get_if<TableBlock>(&block)) {
            ++tableNumber;
            const Table& table = tableBlock->table;
            std::vector<QString> headers;
            for (const std::string& column : table.columns)
                headers.push_back(coreText(column));
            const std::vector<TablePart> parts = fitTable(headers, table.rows);
            for (std::size_t p = 0; p < parts.size(); ++p) {
                const TablePart& part = parts[p];
                // An <h4> styled as a caption, so that it stays with its table (keepWithNext()).
                const QString label = p == 0 ? tr("Table %1.").arg(tableNumber)
                                             : tr("Table %1 (continued, part %2 of %3).").arg(tableNumber).arg(p + 1).arg(parts.size());
                html += QStringLiteral("<h4 style=\"font-size:8.5pt; font-weight:normal; color:#2f3740; margin-top:%1px; "
                                       "margin-bottom:%2px;\"><b>%3</b> %4</h4>")
                            .arg(px(3.0), px(1.2), label.toHtmlEscaped(), coreText(table.title).toHtmlEscaped());
                std::vector<std::string> columns;
                for (const std::size_t c : part.columns)
                    columns.push_back(c < table.columns.size() ? table.columns[c] : std::string());
                std::vector<std::vector<std::string>> rows;
                rows.reserve(table.rows.size());
                for (const auto& row : table.rows) {
                    std::vector<std::string> cells;
                    for (const std::size_t c : part.columns)
                        cells.push_back(c < row.size() ? row[c] : std::string());
                    rows.push_back(std::move(cells));
                }
                html += htmlTable(columns, rows, QStringLiteral("100%"), true, part.fontPt);
            }
        } else if (const auto* text = std::get_if<TextBlock>(&block)) {
            if (!text->heading.isEmpty())
                html += heading(text->heading);
            html += paragraphs(text->text);
        }
    }
    html += QStringLiteral("</body></html>");

    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return fail(tr("Cannot write %1: %2").arg(QDir::toNativeSeparators(path), file.errorString()));
    QPdfWriter writer(&file);
    writer.setResolution(int(kPrintDpi));
    writer.setTitle(title);
    writer.setCreator(tr("Verstak %1").arg(QStringLiteral(VERSTAK_VERSION)));
    writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));
    const QSizeF page(writer.width(), writer.height());

    // Lay the document out on whole pages (page size in device pixels); the root frame's
    // margins repeat on every page, which is how QTextDocument::print paginates too.
    document.documentLayout()->setPaintDevice(&writer);
    QFont bodyFont(QStringLiteral("DejaVu Sans"));
    bodyFont.setPointSizeF(9.5);
    document.setDefaultFont(bodyFont);
    document.setDefaultStyleSheet(documentStyleSheet());
    document.setHtml(html);
    document.setPageSize(page);
    QTextFrameFormat rootFormat = document.rootFrame()->frameFormat();
    rootFormat.setLeftMargin(documentPixels(kMarginLeftMm));
    rootFormat.setRightMargin(documentPixels(kMarginRightMm));
    rootFormat.setTopMargin(documentPixels(kMarginTopMm));
    rootFormat.setBottomMargin(documentPixels(kMarginBottomMm));
    document.rootFrame()->setFrameFormat(rootFormat);
    keepWithNext(document, page.height(),
                 page.height() - devicePixels(kMarginTopMm) - devicePixels(kMarginBottomMm));

    QPainter painter;
    if (!painter.begin(&writer))
        return fail(tr("Cannot write %1: the PDF writer did not start").arg(QDir::toNativeSeparators(path)));
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::SmoothPixmapTransform);
    // Flate instead of JPEG for the figures: plots are line art, JPEG would blur them.
    painter.setRenderHint(QPainter::LosslessImageRendering);
    const int pageCount = document.pageCount();
    for (int pageIndex = 0; pageIndex < pageCount; ++pageIndex) {
        if (pageIndex > 0)
            writer.newPage();
        painter.save();
        painter.translate(0, -pageIndex * page.height());
        QAbstractTextDocumentLayout::PaintContext context;
        context.clip = QRectF(0, pageIndex * page.height(), page.width(), page.height());
        painter.setClipRect(context.clip);
        document.documentLayout()->draw(&painter, context);
        painter.restore();
        drawPageDecorations(painter, page, pageIndex + 1, pageCount, title, date);
    }
    painter.end();
    file.close();
    if (file.error() != QFileDevice::NoError)
        return fail(tr("Cannot write %1: %2").arg(QDir::toNativeSeparators(path), file.errorString()));
    return true;
}

bool writeRunReport(const RunOutput& run, const QList<QImage>& sceneImages, const QString& path, QString* error)
{
    ReportWriter report;
    report.setTitle(run.title.empty() ? ReportWriter::tr("Run report") : QString::fromStdString(run.title));
    if (!run.parameters.empty())
        report.addParameters(run.parameters);
    if (!run.figures.empty() || !sceneImages.isEmpty())
        report.addSection(ReportWriter::tr("Figures"));
    for (const Figure& figure : run.figures)
        report.addFigure(figure);
    for (qsizetype i = 0; i < sceneImages.size(); ++i) {
        const auto index = static_cast<std::size_t>(i);
        const QString caption = index < run.scenes.size() && !run.scenes[index].title.empty()
                                    ? coreText(run.scenes[index].title)
                                    : ReportWriter::tr("3D view %1").arg(i + 1);
        report.addImage(sceneImages[i], caption);
    }
    bool anyTable = false;
    for (const Table& table : run.tables) {
        if (!table.inReport)
            continue;
        if (!anyTable)
            report.addSection(ReportWriter::tr("Results"));
        anyTable = true;
        report.addTable(table);
    }
    return report.write(path, error);
}

} // namespace verstak
