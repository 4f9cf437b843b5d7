// SPDX-License-Identifier: GPL-3.0-or-later
//
// PidScene: a piping-and-instrumentation diagram drawn from code, with live instrument
// values. It knows drawing symbols, not processes: a workspace lays its plant out with
//
//   verstak::PidScene pid;
//   pid.addColumn({0, 0, 60, 300}, "K-1");
//   pid.addPipe({{30, -40}, {30, 0}}, PidScene::Line::Process);        // arrow at the end
//   pid.addInstrument("FT-101", {100, 20}, PidScene::Mounting::Field, "kmol/h");
//   pid.setValue("FT-101", 98.6);
//   pid.setAlarm("FT-101", PidScene::Alarm::High, /*acknowledged=*/false);  // blinks red
//
// Instruments are ISA 5.1 bubbles: the tag's letters over its loop number, a line through
// the middle for panel (control room) instruments, the live value and unit beside it.
// Alarm colours: normal dark grey, high red, low amber; an unacknowledged alarm blinks.
// A click on an instrument emits clicked(tag). Export: PNG, SVG or PDF by file suffix.
#pragma once

#include <QGraphicsView>
#include <QHash>
#include <QPolygonF>

class QGraphicsItem;
class QGraphicsSimpleTextItem;
class QGraphicsEllipseItem;
class QTimer;

namespace verstak {

class PidScene : public QGraphicsView
{
    Q_OBJECT

public:
    enum class Line { Process, Signal };
    enum class Mounting { Field, Panel };
    enum class Alarm { Normal, Low, High };

    explicit PidScene(QWidget* parent = nullptr);
    ~PidScene() override;

    void clear();

    // Equipment (scene units are nominal pixels; the view scales to fit).
    /// Packed column: shell with domed ends and a cross-hatched packing bed.
    QGraphicsItem* addColumn(const QRectF& shell, const QString& label);
    /// Kettle reboiler (horizontal shell with a heating bundle) centred at `centre`.
    QGraphicsItem* addReboiler(const QPointF& centre, const QString& label);
    /// Shell-and-tube condenser (horizontal, coolant coil) centred at `centre`.
    QGraphicsItem* addCondenser(const QPointF& centre, const QString& label);
    /// Horizontal reflux drum / vessel.
    QGraphicsItem* addDrum(const QRectF& body, const QString& label);
    QGraphicsItem* addPump(const QPointF& centre, const QString& label);
    /// Control valve (bow-tie with an actuator dome); `vertical` turns it by 90°.
    QGraphicsItem* addValve(const QPointF& centre, const QString& label, bool vertical = false);
    /// Polyline; process lines are solid with an arrow at the end, signal lines dashed.
    QGraphicsItem* addPipe(const QPolygonF& points, Line kind = Line::Process, bool arrow = true);
    QGraphicsItem* addText(const QPointF& position, const QString& text, bool bold = false);

    // Instruments.
    void addInstrument(const QString& tag, const QPointF& centre, Mounting mounting, const QString& unit,
                       const QString& description = {});
    bool hasInstrument(const QString& tag) const { return instruments_.contains(tag); }
    QStringList instrumentTags() const;
    QPointF instrumentPosition(const QString& tag) const;
    /// Show `value` (significant digits) with the instrument's unit; NaN shows "—".
    void setValue(const QString& tag, double value, int digits = 4);
    QString valueText(const QString& tag) const;
    void setAlarm(const QString& tag, Alarm alarm, bool acknowledged);
    Alarm alarm(const QString& tag) const;
    bool isAcknowledged(const QString& tag) const;
    /// The colour the bubble outline has now (blinking alternates it with the normal one).
    QColor instrumentColor(const QString& tag) const;
    void setSelectedInstrument(const QString& tag);

    void zoomToFit();
    /// Render the whole diagram; the format comes from the suffix (png, svg, pdf).
    bool exportImage(const QString& path, QString* error = nullptr);
    QImage renderImage(const QSize& size);

signals:
    void clicked(const QString& tag);

protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    struct Instrument
    {
        QGraphicsEllipseItem* bubble = nullptr;
        QGraphicsSimpleTextItem* value = nullptr;
        QString unit;
        QString text;
        Alarm alarm = Alarm::Normal;
        bool acknowledged = true;
    };
    void applyColour(Instrument& instrument);
    QString tagAt(const QPoint& viewPos) const;

    QGraphicsScene* scene_;
    QHash<QString, Instrument> instruments_;
    QString selected_;
    QTimer* blinkTimer_;
    bool blinkOn_ = false;
    bool userZoomed_ = false;
};

} // namespace verstak
