#include "lamps/ColourPerceptionPanel.h"

#include <QEvent>
#include <QHelpEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>

#include <algorithm>

namespace {

constexpr int kMargin = 8;
constexpr int kSwatchHeight = 34;
constexpr int kGap = 6;
constexpr int kMinCell = 64;
constexpr int kMaxCell = 130;

int columnOf(const verstak::Table& table, const char* name)
{
    const auto it = std::find(table.columns.begin(), table.columns.end(), std::string(name));
    return it == table.columns.end() ? -1 : static_cast<int>(it - table.columns.begin());
}

} // namespace

ColourPerceptionPanel::ColourPerceptionPanel(QWidget* parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("colourPerceptionPanel"));
    setAutoFillBackground(true);
    setBackgroundRole(QPalette::Base);
    clear(tr("Run the study to see the test colours under each lamp."));
}

void ColourPerceptionPanel::clear(const QString& reason)
{
    colourNames_.clear();
    rows_.clear();
    message_ = reason;
    updateGeometry();
    update();
}

void ColourPerceptionPanel::setTable(const verstak::Table& table)
{
    const int lampColumn = columnOf(table, "lamp");
    const int colourColumn = columnOf(table, "colour");
    const int lampHex = columnOf(table, "sRGB under lamp");
    const int referenceHex = columnOf(table, "sRGB under reference");
    const int gamut = columnOf(table, "out of sRGB gamut");
    const int deltaE = columnOf(table, "ΔE00");
    if (std::min({lampColumn, colourColumn, lampHex, referenceHex, gamut, deltaE}) < 0)
    {
        clear(tr("The test colour table has unexpected columns; see its tab in the results."));
        return;
    }
    colourNames_.clear();
    rows_.clear();
    message_.clear();
    auto cell = [](const std::vector<std::string>& row, int k) {
        return k < static_cast<int>(row.size()) ? QString::fromStdString(row[static_cast<std::size_t>(k)]) : QString();
    };
    for (const auto& row : table.rows)
    {
        const QString colour = cell(row, colourColumn);
        if (!colourNames_.contains(colour))
            colourNames_ << colour;
    }
    for (const auto& row : table.rows)
    {
        const QString lamp = cell(row, lampColumn);
        auto it = std::find_if(rows_.begin(), rows_.end(), [&](const LampRow& r) { return r.lamp == lamp; });
        if (it == rows_.end())
        {
            rows_.push_back({lamp, QVector<Swatch>(colourNames_.size())});
            it = rows_.end() - 1;
        }
        Swatch& swatch = it->swatches[colourNames_.indexOf(cell(row, colourColumn))];
        swatch.present = true;
        swatch.lamp = QColor::fromString(cell(row, lampHex));
        swatch.reference = QColor::fromString(cell(row, referenceHex));
        // The core writes "no", or "lamp: clipped …; reference: clipped …".
        const QString note = cell(row, gamut);
        swatch.lampClipped = note.contains(QLatin1String("lamp: clipped"));
        swatch.referenceClipped = note.contains(QLatin1String("reference: clipped"));
        swatch.gamutNote = note == QLatin1String("no") ? QString() : note;
        swatch.deltaE = cell(row, deltaE);
    }
    if (rows_.isEmpty())
        message_ = tr("The run rendered no test colours.");
    updateGeometry();
    update();
}

int ColourPerceptionPanel::labelWidth() const
{
    int widest = fontMetrics().horizontalAdvance(tr("reference | lamp"));
    for (const LampRow& row : rows_)
        widest = std::max(widest, fontMetrics().horizontalAdvance(row.lamp));
    return std::clamp(widest + 12, 120, 240);
}

int ColourPerceptionPanel::cellWidth() const
{
    if (colourNames_.isEmpty())
        return kMinCell;
    const int available = width() - 2 * kMargin - labelWidth();
    return std::clamp(available / static_cast<int>(colourNames_.size()), kMinCell, kMaxCell);
}

QRect ColourPerceptionPanel::cellRect(int lampRow, int colourColumn) const
{
    const int line = fontMetrics().height();
    const int top = kMargin + 2 * line + kGap;
    const int rowHeight = kSwatchHeight + line + 2 * kGap;
    return {kMargin + labelWidth() + colourColumn * cellWidth(), top + lampRow * rowHeight, cellWidth(), rowHeight};
}

QRect ColourPerceptionPanel::swatchRect(int lampRow, int colourColumn) const
{
    if (lampRow < 0 || lampRow >= rows_.size() || colourColumn < 0 || colourColumn >= colourNames_.size() ||
        !rows_[lampRow].swatches[colourColumn].present)
        return {};
    const QRect cell = cellRect(lampRow, colourColumn);
    return {cell.left() + 3, cell.top(), cell.width() - 6, kSwatchHeight};
}

QSize ColourPerceptionPanel::sizeHint() const
{
    const int line = fontMetrics().height();
    const int rowHeight = kSwatchHeight + line + 2 * kGap;
    const int columns = std::max(8, static_cast<int>(colourNames_.size()));
    return {2 * kMargin + labelWidth() + columns * 96,
            kMargin * 2 + 2 * line + kGap + std::max(1, static_cast<int>(rows_.size())) * rowHeight};
}

QSize ColourPerceptionPanel::minimumSizeHint() const
{
    // All rows stay reachable: a scroll area scrolls rather than squeezing the swatches.
    return {2 * kMargin + labelWidth() + std::max(8, static_cast<int>(colourNames_.size())) * kMinCell,
            rows_.isEmpty() ? 4 * fontMetrics().height() : sizeHint().height()};
}

void ColourPerceptionPanel::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    const QPalette& pal = palette();
    const int line = fontMetrics().height();
    if (!message_.isEmpty())
    {
        painter.setPen(pal.color(QPalette::PlaceholderText));
        painter.drawText(rect().adjusted(kMargin, kMargin, -kMargin, -kMargin), Qt::AlignCenter | Qt::TextWordWrap,
                         message_);
        return;
    }
    painter.setPen(pal.color(QPalette::PlaceholderText));
    painter.drawText(QRect(kMargin, kMargin, width() - 2 * kMargin, line), Qt::AlignLeft | Qt::AlignVCenter,
                     tr("Left half: under the lamp's reference illuminant · right half: under the lamp · "
                        "number: CIEDE2000 ΔE00 · ◤ colour clipped to the sRGB gamut (shown inexactly)"));

    // Header: colour names over their columns.
    painter.setPen(pal.color(QPalette::Text));
    QFont bold = font();
    bold.setBold(true);
    painter.setFont(bold);
    for (int k = 0; k < colourNames_.size(); ++k)
    {
        const QRect cell = cellRect(0, k);
        painter.drawText(QRect(cell.left(), kMargin + line, cell.width(), line + kGap), Qt::AlignCenter,
                         fontMetrics().elidedText(colourNames_[k], Qt::ElideRight, cell.width() - 4));
    }
    painter.setFont(font());

    for (int i = 0; i < rows_.size(); ++i)
    {
        const LampRow& row = rows_[i];
        const QRect first = cellRect(i, 0);
        painter.setPen(pal.color(QPalette::Text));
        painter.drawText(QRect(kMargin, first.top(), labelWidth() - 8, kSwatchHeight), Qt::AlignLeft | Qt::AlignVCenter,
                         fontMetrics().elidedText(row.lamp, Qt::ElideMiddle, labelWidth() - 8));
        for (int k = 0; k < row.swatches.size(); ++k)
        {
            const Swatch& s = row.swatches[k];
            if (!s.present)
                continue;
            const QRect swatch = swatchRect(i, k);
            const QRect left(swatch.left(), swatch.top(), swatch.width() / 2, swatch.height());
            const QRect right(left.right() + 1, swatch.top(), swatch.width() - left.width(), swatch.height());
            painter.fillRect(left, s.reference);
            painter.fillRect(right, s.lamp);
            painter.setPen(QPen(pal.color(QPalette::Mid), 1));
            painter.drawRect(swatch.adjusted(0, 0, -1, -1));
            // A corner triangle on the clipped half, in black or white for contrast.
            auto markClipped = [&](const QRect& half, const QColor& under) {
                const QColor mark = under.lightnessF() > 0.5 ? Qt::black : Qt::white;
                QPainterPath corner;
                corner.moveTo(half.topLeft());
                corner.lineTo(half.topLeft() + QPoint(11, 0));
                corner.lineTo(half.topLeft() + QPoint(0, 11));
                corner.closeSubpath();
                painter.fillPath(corner, mark);
            };
            if (s.referenceClipped)
                markClipped(left, s.reference);
            if (s.lampClipped)
                markClipped(right, s.lamp);
            painter.setPen(pal.color(QPalette::Text));
            painter.drawText(QRect(swatch.left(), swatch.bottom() + 2, swatch.width(), line + 2), Qt::AlignCenter,
                             tr("ΔE %1").arg(s.deltaE));
        }
    }
}

bool ColourPerceptionPanel::event(QEvent* event)
{
    if (event->type() == QEvent::ToolTip)
    {
        const auto* help = static_cast<QHelpEvent*>(event);
        for (int i = 0; i < rows_.size(); ++i)
            for (int k = 0; k < colourNames_.size(); ++k)
                if (swatchRect(i, k).contains(help->pos()))
                {
                    const Swatch& s = rows_[i].swatches[k];
                    QString text = tr("<b>%1</b> under <b>%2</b><br>reference %3 · lamp %4<br>ΔE00 = %5")
                                       .arg(colourNames_[k].toHtmlEscaped(), rows_[i].lamp.toHtmlEscaped(),
                                            s.reference.name(), s.lamp.name(), s.deltaE);
                    if (!s.gamutNote.isEmpty())
                        text += tr("<br>out of the sRGB gamut: %1").arg(s.gamutNote.toHtmlEscaped());
                    QToolTip::showText(help->globalPos(), text, this);
                    return true;
                }
        QToolTip::hideText();
        event->ignore();
        return true;
    }
    return QWidget::event(event);
}
