// SPDX-License-Identifier: GPL-3.0-or-later
#include "PidScene.h"

#include <QContextMenuEvent>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QGraphicsEllipseItem>
#include <QGraphicsItemGroup>
#include <QGraphicsPathItem>
#include <QGraphicsPolygonItem>
#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QImageWriter>
#include <QMenu>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>
#include <QRegularExpression>
#include <QSvgGenerator>
#include <QTimer>
#include <QWheelEvent>

#include <cmath>

namespace verstak {

namespace {

constexpr double kBubbleRadius = 17.0;
constexpr int kBlinkMs = 500;

const QColor kEquipmentPen(0x3a, 0x40, 0x48);
const QColor kEquipmentFill(0xf2, 0xf4, 0xf6);
const QColor kPipeColour(0x2b, 0x4f, 0x7a);
const QColor kSignalColour(0x6c, 0x74, 0x7d);
const QColor kNormalColour(0x2f, 0x35, 0x3b);
const QColor kHighColour(0xd0, 0x21, 0x21);
const QColor kLowColour(0xe0, 0x8a, 0x00);
const QColor kSelectedFill(0xdc, 0xea, 0xfb);

QFont diagramFont(double pixelSize, bool bold = false)
{
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPixelSize(int(pixelSize));
    font.setBold(bold);
    return font;
}

QGraphicsSimpleTextItem* centredText(QGraphicsItem* parent, const QString& text, QPointF centre, double size,
                                     bool bold = false, QColor colour = kNormalColour)
{
    auto* item = new QGraphicsSimpleTextItem(text, parent);
    item->setFont(diagramFont(size, bold));
    item->setBrush(colour);
    const QRectF bounds = item->boundingRect();
    item->setPos(centre - bounds.center());
    return item;
}

// "FT-101" → ("FT", "101"); "PC-101.SP" keeps the suffix with the number.
std::pair<QString, QString> splitTag(const QString& tag)
{
    const int dash = tag.indexOf(QLatin1Char('-'));
    if (dash < 0)
        return {tag, QString()};
    return {tag.left(dash), tag.mid(dash + 1)};
}

} // namespace

PidScene::PidScene(QWidget* parent) : QGraphicsView(parent), scene_(new QGraphicsScene(this)), blinkTimer_(new QTimer(this))
{
    setScene(scene_);
    setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
    setBackgroundBrush(Qt::white);
    setDragMode(QGraphicsView::ScrollHandDrag);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setViewportUpdateMode(QGraphicsView::BoundingRectViewportUpdate);
    setMouseTracking(true);
    setMinimumSize(320, 220);
    blinkTimer_->setInterval(kBlinkMs);
    connect(blinkTimer_, &QTimer::timeout, this, [this] {
        blinkOn_ = !blinkOn_;
        bool anyBlinking = false;
        for (Instrument& instrument : instruments_) {
            if (instrument.alarm != Alarm::Normal && !instrument.acknowledged) {
                applyColour(instrument);
                anyBlinking = true;
            }
        }
        if (!anyBlinking)
            blinkTimer_->stop();
    });
}

PidScene::~PidScene() = default;

void PidScene::clear()
{
    scene_->clear();
    instruments_.clear();
    selected_.clear();
    userZoomed_ = false;
}

QGraphicsItem* PidScene::addColumn(const QRectF& shell, const QString& label)
{
    auto* group = new QGraphicsItemGroup;
    const double cap = std::min(shell.width() * 0.5, shell.height() * 0.1);
    QPainterPath outline;
    outline.moveTo(shell.left(), shell.top() + cap);
    outline.arcTo(QRectF(shell.left(), shell.top(), shell.width(), 2 * cap), 180, -180);
    outline.lineTo(shell.right(), shell.bottom() - cap);
    outline.arcTo(QRectF(shell.left(), shell.bottom() - 2 * cap, shell.width(), 2 * cap), 0, -180);
    outline.closeSubpath();
    auto* body = new QGraphicsPathItem(outline);
    body->setPen(QPen(kEquipmentPen, 2));
    body->setBrush(kEquipmentFill);
    group->addToGroup(body);
    // Packing bed: a cross-hatched band between support plates, as packed columns are drawn.
    const QRectF bed(shell.left(), shell.top() + cap + shell.height() * 0.12, shell.width(),
                     shell.height() - 2 * cap - shell.height() * 0.24);
    auto* packing = new QGraphicsRectItem(bed);
    packing->setPen(QPen(kEquipmentPen, 1.2));
    packing->setBrush(QBrush(QColor(0x9a, 0xa3, 0xad), Qt::DiagCrossPattern));
    group->addToGroup(packing);
    auto* text = centredText(nullptr, label, {shell.center().x(), shell.top() + cap + shell.height() * 0.06}, 13, true);
    group->addToGroup(text);
    scene_->addItem(group);
    return group;
}

QGraphicsItem* PidScene::addReboiler(const QPointF& centre, const QString& label)
{
    auto* group = new QGraphicsItemGroup;
    const QRectF shellRect(centre.x() - 45, centre.y() - 20, 90, 40);
    auto* shell = new QGraphicsRectItem(shellRect);
    shell->setPen(QPen(kEquipmentPen, 2));
    shell->setBrush(kEquipmentFill);
    group->addToGroup(shell);
    // Heating bundle: a U-tube entering from the left.
    QPainterPath bundle;
    bundle.moveTo(shellRect.left() - 8, centre.y() - 7);
    bundle.lineTo(shellRect.right() - 14, centre.y() - 7);
    bundle.arcTo(QRectF(shellRect.right() - 21, centre.y() - 7, 14, 14), 90, -180);
    bundle.lineTo(shellRect.left() - 8, centre.y() + 7);
    auto* tubes = new QGraphicsPathItem(bundle);
    tubes->setPen(QPen(kHighColour.darker(130), 1.6));
    group->addToGroup(tubes);
    group->addToGroup(centredText(nullptr, label, {centre.x(), shellRect.bottom() + 10}, 12, true));
    scene_->addItem(group);
    return group;
}

QGraphicsItem* PidScene::addCondenser(const QPointF& centre, const QString& label)
{
    auto* group = new QGraphicsItemGroup;
    const QRectF shellRect(centre.x() - 40, centre.y() - 16, 80, 32);
    QPainterPath outline;
    outline.addRoundedRect(shellRect, 16, 16);
    auto* shell = new QGraphicsPathItem(outline);
    shell->setPen(QPen(kEquipmentPen, 2));
    shell->setBrush(kEquipmentFill);
    group->addToGroup(shell);
    // Coolant coil: a zig-zag across the shell.
    QPolygonF coil;
    for (int i = 0; i <= 8; ++i)
        coil << QPointF(shellRect.left() + 8 + i * (shellRect.width() - 16) / 8, centre.y() + (i % 2 ? -9 : 9));
    auto* coolant = new QGraphicsPathItem;
    QPainterPath coilPath;
    coilPath.addPolygon(coil);
    coolant->setPath(coilPath);
    coolant->setPen(QPen(QColor(0x1f, 0x77, 0xb4), 1.5));
    group->addToGroup(coolant);
    group->addToGroup(centredText(nullptr, label, {centre.x(), shellRect.top() - 10}, 12, true));
    scene_->addItem(group);
    return group;
}

QGraphicsItem* PidScene::addDrum(const QRectF& body, const QString& label)
{
    auto* group = new QGraphicsItemGroup;
    QPainterPath outline;
    outline.addRoundedRect(body, body.height() / 2, body.height() / 2);
    auto* shell = new QGraphicsPathItem(outline);
    shell->setPen(QPen(kEquipmentPen, 2));
    shell->setBrush(kEquipmentFill);
    group->addToGroup(shell);
    group->addToGroup(centredText(nullptr, label, body.center(), 12, true));
    scene_->addItem(group);
    return group;
}

QGraphicsItem* PidScene::addPump(const QPointF& centre, const QString& label)
{
    auto* group = new QGraphicsItemGroup;
    constexpr double r = 13;
    auto* casing = new QGraphicsEllipseItem(centre.x() - r, centre.y() - r, 2 * r, 2 * r);
    casing->setPen(QPen(kEquipmentPen, 2));
    casing->setBrush(kEquipmentFill);
    group->addToGroup(casing);
    // Centrifugal pump: a tangential discharge and the impeller triangle.
    auto* discharge = new QGraphicsPolygonItem(
        QPolygonF{{centre.x(), centre.y() - r}, {centre.x() + r + 6, centre.y() - r}, {centre.x() + r + 6, centre.y() - r + 7},
                  {centre.x() + r * 0.8, centre.y() - r * 0.45}});
    discharge->setPen(QPen(kEquipmentPen, 1.5));
    discharge->setBrush(kEquipmentFill);
    group->addToGroup(discharge);
    auto* impeller = new QGraphicsPolygonItem(
        QPolygonF{{centre.x() - r * 0.5, centre.y() - r * 0.55}, {centre.x() + r * 0.6, centre.y()}, {centre.x() - r * 0.5, centre.y() + r * 0.55}});
    impeller->setPen(QPen(kEquipmentPen, 1.2));
    impeller->setBrush(QColor(0xc8, 0xcd, 0xd3));
    group->addToGroup(impeller);
    group->addToGroup(centredText(nullptr, label, {centre.x(), centre.y() + r + 9}, 11));
    scene_->addItem(group);
    return group;
}

QGraphicsItem* PidScene::addValve(const QPointF& centre, const QString& label, bool vertical)
{
    auto* group = new QGraphicsItemGroup;
    constexpr double w = 11;
    constexpr double h = 8;
    QPolygonF bowTie{{-w, -h}, {w, h}, {w, -h}, {-w, h}};
    auto* body = new QGraphicsPolygonItem(bowTie);
    body->setPen(QPen(kEquipmentPen, 1.6));
    body->setBrush(Qt::white);
    group->addToGroup(body);
    // Diaphragm actuator: a stem and a dome above the body.
    auto* stem = new QGraphicsLineItem(0, 0, 0, -16);
    stem->setPen(QPen(kEquipmentPen, 1.4));
    group->addToGroup(stem);
    QPainterPath dome;
    dome.moveTo(-9, -16);
    dome.arcTo(QRectF(-9, -25, 18, 18), 180, -180);
    dome.closeSubpath();
    auto* actuator = new QGraphicsPathItem(dome);
    actuator->setPen(QPen(kEquipmentPen, 1.4));
    actuator->setBrush(Qt::white);
    group->addToGroup(actuator);
    if (vertical)
        group->setRotation(90);
    group->setPos(centre);
    scene_->addItem(group);
    if (!label.isEmpty()) {
        auto* text = centredText(nullptr, label, centre + QPointF(vertical ? 26 : 0, vertical ? 0 : 16), 10);
        scene_->addItem(text);
    }
    return group;
}

QGraphicsItem* PidScene::addPipe(const QPolygonF& points, Line kind, bool arrow)
{
    if (points.size() < 2)
        return nullptr;
    auto* group = new QGraphicsItemGroup;
    QPainterPath path;
    path.addPolygon(points);
    auto* line = new QGraphicsPathItem(path);
    QPen pen(kind == Line::Process ? kPipeColour : kSignalColour, kind == Line::Process ? 2.2 : 1.1);
    if (kind == Line::Signal)
        pen.setDashPattern({4.0, 3.0});
    line->setPen(pen);
    group->addToGroup(line);
    if (arrow) {
        // Flow arrow at the end, along the last segment.
        const QPointF tip = points.last();
        const QPointF from = points[points.size() - 2];
        const double angle = std::atan2(tip.y() - from.y(), tip.x() - from.x());
        const double size = kind == Line::Process ? 9 : 6;
        QPolygonF head{tip, tip - QPointF(size * std::cos(angle - 0.4), size * std::sin(angle - 0.4)),
                       tip - QPointF(size * std::cos(angle + 0.4), size * std::sin(angle + 0.4))};
        auto* headItem = new QGraphicsPolygonItem(head);
        headItem->setPen(Qt::NoPen);
        headItem->setBrush(pen.color());
        group->addToGroup(headItem);
    }
    group->setZValue(-1); // under equipment and instruments
    scene_->addItem(group);
    return group;
}

QGraphicsItem* PidScene::addText(const QPointF& position, const QString& text, bool bold)
{
    auto* item = new QGraphicsSimpleTextItem(text);
    item->setFont(diagramFont(11, bold));
    item->setBrush(kNormalColour);
    item->setPos(position);
    scene_->addItem(item);
    return item;
}

void PidScene::addInstrument(const QString& tag, const QPointF& centre, Mounting mounting, const QString& unit,
                             const QString& description)
{
    if (instruments_.contains(tag))
        return;
    Instrument instrument;
    instrument.unit = unit;
    auto* bubble = new QGraphicsEllipseItem(-kBubbleRadius, -kBubbleRadius, 2 * kBubbleRadius, 2 * kBubbleRadius);
    bubble->setPos(centre);
    bubble->setBrush(Qt::white);
    bubble->setData(0, tag);
    bubble->setCursor(Qt::PointingHandCursor);
    bubble->setToolTip(description.isEmpty() ? tag : QStringLiteral("%1 — %2").arg(tag, description));
    bubble->setZValue(2);
    const auto [letters, number] = splitTag(tag);
    centredText(bubble, letters, {0, number.isEmpty() ? 0.0 : -6.5}, 10.5, true);
    if (!number.isEmpty())
        centredText(bubble, number, {0, 7.5}, 9.5);
    if (mounting == Mounting::Panel) {
        auto* divider = new QGraphicsLineItem(-kBubbleRadius, 0, kBubbleRadius, 0, bubble);
        divider->setPen(QPen(kNormalColour, 1));
    }
    scene_->addItem(bubble);
    auto* value = new QGraphicsSimpleTextItem(QStringLiteral("—"));
    value->setFont(diagramFont(11, true));
    value->setPos(centre + QPointF(kBubbleRadius + 3, -7));
    value->setData(0, tag);
    value->setZValue(2);
    scene_->addItem(value);
    instrument.bubble = bubble;
    instrument.value = value;
    instruments_.insert(tag, instrument);
    applyColour(instruments_[tag]);
}

QStringList PidScene::instrumentTags() const
{
    QStringList tags = instruments_.keys();
    tags.sort();
    return tags;
}

QPointF PidScene::instrumentPosition(const QString& tag) const
{
    auto it = instruments_.constFind(tag);
    return it == instruments_.constEnd() ? QPointF() : it->bubble->pos();
}

void PidScene::setValue(const QString& tag, double value, int digits)
{
    auto it = instruments_.find(tag);
    if (it == instruments_.end())
        return;
    // Round-off around zero (1e-17 from a cancelled sum) reads as 0, not as a tiny number.
    if (std::abs(value) < 1e-12)
        value = 0.0;
    QString text = std::isfinite(value) ? QString::number(value, 'g', digits) : QStringLiteral("—");
    if (!it->unit.isEmpty())
        text += QLatin1Char(' ') + it->unit;
    if (text == it->text)
        return; // unchanged: no repaint
    it->text = text;
    it->value->setText(text);
}

QString PidScene::valueText(const QString& tag) const
{
    auto it = instruments_.constFind(tag);
    return it == instruments_.constEnd() ? QString() : it->text;
}

void PidScene::setAlarm(const QString& tag, Alarm alarm, bool acknowledged)
{
    auto it = instruments_.find(tag);
    if (it == instruments_.end())
        return;
    if (alarm == Alarm::Normal)
        acknowledged = true;
    if (it->alarm == alarm && it->acknowledged == acknowledged)
        return;
    it->alarm = alarm;
    it->acknowledged = acknowledged;
    applyColour(*it);
    if (alarm != Alarm::Normal && !acknowledged && !blinkTimer_->isActive())
        blinkTimer_->start();
}

PidScene::Alarm PidScene::alarm(const QString& tag) const
{
    auto it = instruments_.constFind(tag);
    return it == instruments_.constEnd() ? Alarm::Normal : it->alarm;
}

bool PidScene::isAcknowledged(const QString& tag) const
{
    auto it = instruments_.constFind(tag);
    return it == instruments_.constEnd() || it->acknowledged;
}

QColor PidScene::instrumentColor(const QString& tag) const
{
    auto it = instruments_.constFind(tag);
    return it == instruments_.constEnd() ? QColor() : it->bubble->pen().color();
}

void PidScene::applyColour(Instrument& instrument)
{
    QColor colour = instrument.alarm == Alarm::High  ? kHighColour
                    : instrument.alarm == Alarm::Low ? kLowColour
                                                     : kNormalColour;
    // Unacknowledged: the outline blinks between the alarm colour and the normal one.
    if (instrument.alarm != Alarm::Normal && !instrument.acknowledged && !blinkOn_)
        colour = kNormalColour;
    const bool selected = instrument.bubble->data(0).toString() == selected_;
    instrument.bubble->setPen(QPen(colour, instrument.alarm == Alarm::Normal ? 1.5 : 3.0));
    QColor fill = selected ? kSelectedFill : QColor(Qt::white);
    if (instrument.alarm != Alarm::Normal && (instrument.acknowledged || blinkOn_))
        fill = (instrument.alarm == Alarm::High ? kHighColour : kLowColour).lighter(190);
    instrument.bubble->setBrush(fill);
    instrument.value->setBrush(instrument.alarm == Alarm::Normal ? QColor(0x1b, 0x5e, 0x20)
                                                                  : (instrument.alarm == Alarm::High ? kHighColour : kLowColour));
}

void PidScene::setSelectedInstrument(const QString& tag)
{
    const QString previous = std::exchange(selected_, tag);
    for (const QString& t : {previous, tag}) {
        auto it = instruments_.find(t);
        if (it != instruments_.end())
            applyColour(*it);
    }
}

QString PidScene::tagAt(const QPoint& viewPos) const
{
    for (QGraphicsItem* item : items(viewPos)) {
        for (QGraphicsItem* candidate = item; candidate; candidate = candidate->parentItem()) {
            const QString tag = candidate->data(0).toString();
            if (!tag.isEmpty())
                return tag;
        }
    }
    return {};
}

void PidScene::mousePressEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton) {
        const QString tag = tagAt(event->position().toPoint());
        if (!tag.isEmpty()) {
            setSelectedInstrument(tag);
            emit clicked(tag);
            event->accept();
            return;
        }
    }
    QGraphicsView::mousePressEvent(event);
}

void PidScene::mouseMoveEvent(QMouseEvent* event)
{
    if (event->buttons() != Qt::NoButton)
        userZoomed_ = true; // panned: keep the user's view on resize
    QGraphicsView::mouseMoveEvent(event);
}

void PidScene::wheelEvent(QWheelEvent* event)
{
    const double factor = std::pow(1.0015, event->angleDelta().y());
    scale(factor, factor);
    userZoomed_ = true;
    event->accept();
}

void PidScene::resizeEvent(QResizeEvent* event)
{
    QGraphicsView::resizeEvent(event);
    if (!userZoomed_)
        zoomToFit();
}

void PidScene::zoomToFit()
{
    const QRectF bounds = scene_->itemsBoundingRect().adjusted(-12, -12, 12, 12);
    if (bounds.isEmpty())
        return;
    setSceneRect(bounds);
    fitInView(bounds, Qt::KeepAspectRatio);
    userZoomed_ = false;
}

void PidScene::contextMenuEvent(QContextMenuEvent* event)
{
    QMenu menu(this);
    menu.addAction(tr("Zoom to fit"), this, &PidScene::zoomToFit);
    menu.addAction(tr("Export diagram…"), this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export diagram"), QDir::home().filePath(QStringLiteral("pid.png")),
                                                          tr("PNG image (*.png);;SVG vector image (*.svg);;PDF document (*.pdf)"));
        if (path.isEmpty())
            return;
        QString error;
        if (!exportImage(path, &error))
            QMessageBox::warning(this, tr("Export diagram"), error);
    });
    menu.exec(event->globalPos());
}

QImage PidScene::renderImage(const QSize& size)
{
    QImage image(size, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
    const QRectF source = scene_->itemsBoundingRect().adjusted(-12, -12, 12, 12);
    scene_->render(&painter, QRectF(QPointF(0, 0), QSizeF(size)), source, Qt::KeepAspectRatio);
    return image;
}

bool PidScene::exportImage(const QString& path, QString* error)
{
    const QRectF source = scene_->itemsBoundingRect().adjusted(-12, -12, 12, 12);
    const QString suffix = QFileInfo(path).suffix().toLower();
    auto fail = [&](const QString& why) {
        if (error)
            *error = tr("Cannot write %1: %2").arg(QDir::toNativeSeparators(path), why);
        return false;
    };
    if (source.isEmpty())
        return fail(tr("the diagram is empty"));
    const QSize size = (source.size() * 1.5).toSize();
    if (suffix == QLatin1String("svg")) {
        QSvgGenerator generator;
        generator.setFileName(path);
        generator.setSize(size);
        generator.setViewBox(QRect(QPoint(0, 0), size));
        generator.setTitle(tr("Process diagram"));
        QPainter painter;
        if (!painter.begin(&generator))
            return fail(tr("cannot open the file"));
        scene_->render(&painter, QRectF(QPointF(0, 0), QSizeF(size)), source, Qt::KeepAspectRatio);
        return painter.end() ? true : fail(tr("rendering failed"));
    }
    if (suffix == QLatin1String("pdf")) {
        QPdfWriter writer(path);
        writer.setResolution(96);
        writer.setPageSize(QPageSize(QSizeF(size) / 96.0 * 25.4, QPageSize::Millimeter));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0));
        QPainter painter;
        if (!painter.begin(&writer))
            return fail(tr("cannot open the file"));
        scene_->render(&painter, QRectF(QPointF(0, 0), QSizeF(size)), source, Qt::KeepAspectRatio);
        return painter.end() ? true : fail(tr("rendering failed"));
    }
    if (suffix != QLatin1String("png"))
        return fail(tr("unknown format '%1' (png, svg or pdf)").arg(suffix));
    QImageWriter writer(path, "png");
    if (!writer.write(renderImage(size * 2)))
        return fail(writer.errorString());
    return true;
}

} // namespace verstak
