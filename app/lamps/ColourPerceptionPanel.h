// The eight test colours as they look under each lamp, next to the same colours under the
// lamp's reference illuminant: one row per lamp, one column per colour; each swatch is
// split into the reference (left half) and the lamp (right half), with ΔE00 below it.
// Colours clipped to the sRGB gamut are marked with a corner triangle, never silently.
//
// Everything shown comes from the core's "test_colours" table; nothing is computed here.
#pragma once

#include "common/output.h"

#include <QColor>
#include <QStringList>
#include <QVector>
#include <QWidget>

class ColourPerceptionPanel : public QWidget
{
    Q_OBJECT
public:
    explicit ColourPerceptionPanel(QWidget* parent = nullptr);

    /// Show the core's "test_colours" table (columns lamp, colour, sRGB under lamp, sRGB
    /// under reference, out of sRGB gamut, ΔE00). An unexpected layout shows why instead.
    void setTable(const verstak::Table& table);
    /// Nothing to show (no run yet, or render_colours is off): say so in `reason`.
    void clear(const QString& reason);

    int lampCount() const { return static_cast<int>(rows_.size()); }
    int colourCount() const { return static_cast<int>(colourNames_.size()); }
    /// The swatch of a lamp row and colour column in widget coordinates (empty if none).
    QRect swatchRect(int lampRow, int colourColumn) const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;
    bool event(QEvent* event) override;

private:
    struct Swatch
    {
        bool present = false;
        QColor lamp;
        QColor reference;
        bool lampClipped = false;
        bool referenceClipped = false;
        QString deltaE;
        QString gamutNote;
    };
    struct LampRow
    {
        QString lamp;
        QVector<Swatch> swatches; ///< in colourNames_ order
    };

    int labelWidth() const;
    int cellWidth() const;
    QRect cellRect(int lampRow, int colourColumn) const;

    QStringList colourNames_;
    QVector<LampRow> rows_;
    QString message_;
};
