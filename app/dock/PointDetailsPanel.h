// The numbers behind one thing of the Dock 3D view, straight from the core's result
// JSON: for a characteristic point its setting-out angles, the intersection, the
// deviation from the drawing, the worst case of (7), the first-order σ and ellipsoid and
// the Monte Carlo interval; for a station the angles it sets out; for a common point the
// ties it takes part in. Picking in the 3D view or the combo box chooses what is shown.
#pragma once

#include "io/json.h"

#include <QWidget>

class QComboBox;
class QTextBrowser;

class PointDetailsPanel : public QWidget
{
    Q_OBJECT
public:
    explicit PointDetailsPanel(QWidget* parent = nullptr);

    /// A run's result.json; keeps showing the same item if it is still there.
    void setResult(const verstak::Json& result);
    void clear(const QString& message);
    /// Show a point, station ("T1") or common point ("common C1") by its 3D-view label.
    /// Returns false if the result has no such thing.
    bool showItem(const QString& label);
    QString currentItem() const { return current_; }
    /// What the panel shows, as plain text.
    QString text() const;

private:
    QString pointHtml(const verstak::Json& point) const;
    QString stationHtml(const QString& station) const;
    QString commonPointHtml(const QString& name) const;

    QComboBox* chooser_;
    QTextBrowser* browser_;
    verstak::Json result_;
    QString current_;
};
