// SPDX-License-Identifier: GPL-3.0-or-later
//
// HeatMapView: a grid of values as coloured cells (rows × columns, e.g. the load of every
// thread turn of every roller), with row and column labels, a colour bar, a hover readout
// and the exports every view has (PNG/SVG/PDF through PaintExport, CSV). Domain-free.
//
//   verstak::HeatMapView view;
//   view.setData({"Load per thread", "thread turn", "roller", columns, rows, values, "N"});
//   view.exportPng("loads.png", {900, 400});
#pragma once

#include "PaintExport.h"

#include <QImage>
#include <QSize>
#include <QString>
#include <QStringList>
#include <QWidget>

#include <vector>

namespace verstak {

class HeatMapView : public QWidget
{
    Q_OBJECT
public:
    struct Data
    {
        QString title;
        QString columnAxis;           ///< e.g. "thread turn from the loaded end"
        QString rowAxis;              ///< e.g. "roller"
        QStringList columns;          ///< one label per column
        QStringList rows;             ///< one label per row
        std::vector<double> values;   ///< row-major; non-finite = no value (hatched grey)
        QString unit;                 ///< colour bar and readout unit
        bool smallIsGreen = true;     ///< green → red with the value (false: red → green)
    };

    explicit HeatMapView(QWidget* parent = nullptr);

    /// Throws std::invalid_argument if values.size() != rows × columns.
    void setData(Data data);
    const Data& data() const { return data_; }
    /// The cell under a widget position: (row, column), or (−1, −1).
    std::pair<int, int> cellAt(QPoint position) const;
    QString hoverReadout() const { return hover_; }

    QImage renderImage(QSize layoutSize, double devicePixelRatio = 1.0) const;
    bool exportPng(const QString& path, QSize layoutSize, double scale = 1.0, QString* error = nullptr) const;
    bool exportSvg(const QString& path, QSize layoutSize, QString* error = nullptr) const;
    bool exportPdf(const QString& path, QSizeF sizeMm, QString* error = nullptr) const;

public slots:
    void exportImageInteractively();
    void exportCsvInteractively();

public:
    /// row label, then one column per grid column, header from the column labels.
    bool exportCsv(const QString& path, QString* error = nullptr) const;

    QSize sizeHint() const override { return {720, 300}; }

protected:
    void paintEvent(QPaintEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    struct Layout;
    Layout layoutFor(QSize size) const;
    void paint(QPainter& painter, QSize size) const;
    /// The map as exported, for PaintExport.
    PaintPicture picture() const;

    Data data_;
    double low_ = 0, high_ = 1;
    QString hover_;
};

} // namespace verstak
