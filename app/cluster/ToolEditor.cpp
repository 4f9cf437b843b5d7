#include "cluster/ToolEditor.h"

#include "PaintExport.h"

#include <QGraphicsEllipseItem>
#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QGraphicsSceneMouseEvent>
#include <QGraphicsSimpleTextItem>
#include <QMetaObject>

#include <cmath>
#include <numbers>

namespace {

constexpr double kRingRadius = 120.0;
constexpr double kRingSpacing = 2 * kRingRadius + 150.0; // room for the link buffers between rings
constexpr double kStationWidth = 48.0;
constexpr double kStationHeight = 32.0;
constexpr double kDropReach = 45.0;

const QColor kModuleFill(0xd6, 0xe6, 0xf5);
const QColor kModuleEdge(0x1f, 0x5f, 0x9f);
const QColor kFixedFill(0xe4, 0xe7, 0xeb);
const QColor kFixedEdge(0x5f, 0x66, 0x6e);
const QColor kText(0x22, 0x26, 0x2b);

QFont editorFont(int pixelSize, bool bold = false)
{
    return verstak::plotFont(pixelSize, bold ? QFont::Bold : QFont::Normal);
}

QGraphicsSimpleTextItem* centredText(const QString& text, const QFont& font, QGraphicsItem* parent)
{
    auto* item = new QGraphicsSimpleTextItem(text, parent);
    item->setFont(font);
    item->setBrush(kText);
    const QRectF box = item->boundingRect();
    item->setPos(-box.width() / 2, -box.height() / 2);
    return item;
}

QGraphicsRectItem* stationBox(QGraphicsScene* scene, QPointF centre, const QString& text, const QColor& fill,
                              const QColor& edge, bool dashed = false)
{
    auto* box = scene->addRect(QRectF(-kStationWidth / 2, -kStationHeight / 2, kStationWidth, kStationHeight),
                               QPen(edge, 1.5, dashed ? Qt::DashLine : Qt::SolidLine), fill);
    box->setPos(centre);
    if (!text.isEmpty())
        centredText(text, editorFont(11), box);
    return box;
}

} // namespace

/// A process module standing in a port; dragging it onto another port asks the editor to
/// move it there.
class ModuleItem : public QGraphicsRectItem
{
public:
    ModuleItem(ToolEditor* editor, int module, const QString& name)
        : QGraphicsRectItem(QRectF(-kStationWidth / 2, -kStationHeight / 2, kStationWidth, kStationHeight)),
          editor_(editor), module_(module)
    {
        setPen(QPen(kModuleEdge, 1.8));
        setBrush(kModuleFill);
        setFlag(ItemIsMovable);
        setCursor(Qt::OpenHandCursor);
        setZValue(2);
        centredText(name, editorFont(13, true), this);
    }

protected:
    void mousePressEvent(QGraphicsSceneMouseEvent* event) override
    {
        start_ = pos();
        setZValue(3);
        QGraphicsRectItem::mousePressEvent(event);
    }
    void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override
    {
        QGraphicsRectItem::mouseReleaseEvent(event);
        setZValue(2);
        const QPointF dropped = pos();
        setPos(start_); // the study decides where it ends up; the redraw shows it
        if (QLineF(dropped, start_).length() > 4)
            editor_->dropModule(module_, dropped);
    }

private:
    ToolEditor* editor_;
    int module_;
    QPointF start_;
};

ToolEditor::ToolEditor(QWidget* parent) : QGraphicsView(parent), scene_(new QGraphicsScene(this))
{
    setObjectName(QStringLiteral("toolEditor"));
    setScene(scene_);
    setRenderHint(QPainter::Antialiasing);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setMinimumHeight(220);
    setBackgroundBrush(Qt::white);
}

void ToolEditor::clearTool(const QString& message)
{
    scene_->clear();
    ports_.clear();
    modules_.clear();
    modulePorts_.clear();
    auto* text = scene_->addSimpleText(message, editorFont(12));
    text->setBrush(kText);
    fit();
}

void ToolEditor::setTool(const verstak::cluster::Study& study, int layout)
{
    using verstak::cluster::PortRef;
    scene_->clear();
    modules_.clear();
    ports_.assign(study.clusters.size(), {});
    const auto& assignment = study.layouts[static_cast<std::size_t>(layout)].modulePorts;
    modulePorts_.clear();
    for (const PortRef& ref : assignment)
        modulePorts_.emplace_back(ref.cluster, ref.port);

    // Each ring is turned so that its first link port faces the neighbouring ring.
    for (std::size_t c = 0; c < study.clusters.size(); ++c)
    {
        const auto& ring = study.clusters[c];
        const QPointF centre(static_cast<double>(c) * kRingSpacing, 0.0);
        const double step = 2 * std::numbers::pi / ring.ports;
        double offset = std::numbers::pi; // port 0 on the left
        for (const auto& link : study.links)
        {
            const PortRef mine = link.a.cluster == static_cast<int>(c) ? link.a : link.b;
            const PortRef other = link.a.cluster == static_cast<int>(c) ? link.b : link.a;
            if (mine.cluster != static_cast<int>(c))
                continue;
            offset = (other.cluster > static_cast<int>(c) ? 0.0 : std::numbers::pi) - mine.port * step;
            break;
        }
        scene_->addEllipse(QRectF(centre.x() - kRingRadius, centre.y() - kRingRadius, 2 * kRingRadius, 2 * kRingRadius),
                           QPen(kFixedEdge.lighter(150), 1, Qt::DashLine));
        auto* robot = scene_->addEllipse(QRectF(-34, -34, 68, 68), QPen(kFixedEdge, 1.5), kFixedFill);
        robot->setPos(centre);
        centredText(tr("%1\n%n arm(s)", nullptr, ring.robot.arms).arg(QString::fromStdString(ring.id)), editorFont(11), robot);
        robot->setToolTip(tr("Robot of %1: %2 arm(s), ω = %3 rad/s, pick %4 s, place %5 s")
                              .arg(QString::fromStdString(ring.id))
                              .arg(ring.robot.arms)
                              .arg(ring.robot.omega, 0, 'g', 6)
                              .arg(ring.robot.pickTime)
                              .arg(ring.robot.placeTime));
        for (int p = 0; p < ring.ports; ++p)
        {
            const double angle = offset + p * step; // clockwise on screen (y points down)
            const QPointF at = centre + kRingRadius * QPointF(std::cos(angle), std::sin(angle));
            ports_[c].push_back(at);
            auto* number = scene_->addSimpleText(QString::number(p), editorFont(10));
            number->setBrush(kFixedEdge);
            const QPointF label = centre + (kRingRadius + 34) * QPointF(std::cos(angle), std::sin(angle));
            number->setPos(label - number->boundingRect().center());
            // Free ports are drop targets; stations below cover them.
            auto* free = stationBox(scene_, at, QString(), Qt::white, kFixedEdge.lighter(140), true);
            free->setToolTip(tr("Port %1:%2 (free)").arg(QString::fromStdString(ring.id)).arg(p));
            free->setZValue(0);
        }
    }

    auto portOf = [&](const PortRef& ref) { return ports_[static_cast<std::size_t>(ref.cluster)][static_cast<std::size_t>(ref.port)]; };
    auto fixedStation = [&](const PortRef& ref, const QString& text, const QString& tip) {
        auto* box = stationBox(scene_, portOf(ref), text, kFixedFill, kFixedEdge);
        box->setZValue(1);
        box->setToolTip(tip);
    };
    fixedStation(study.input, tr("IN"), tr("Input load lock (the whole lot, in launch order)"));
    fixedStation(study.output, tr("OUT"), tr("Output load lock"));
    for (const auto& link : study.links)
    {
        const QString id = QString::fromStdString(link.id);
        const QString tip = tr("Link buffer %1: holds one wafer, dwell %2 s").arg(id).arg(link.dwellTime);
        fixedStation(link.a, id, tip);
        fixedStation(link.b, id, tip);
        const QPointF a = portOf(link.a);
        const QPointF b = portOf(link.b);
        const QLineF line(a, b);
        if (line.length() > kStationWidth)
        {
            // The transfer between the two rings' ports.
            const QPointF unit = (b - a) / line.length();
            auto* path = scene_->addLine(QLineF(a + unit * (kStationWidth / 2), b - unit * (kStationWidth / 2)),
                                         QPen(kFixedEdge, 3));
            path->setZValue(0.5);
            path->setToolTip(tip);
        }
    }

    for (std::size_t m = 0; m < study.modules.size(); ++m)
    {
        auto* item = new ModuleItem(this, static_cast<int>(m), QString::fromStdString(study.modules[m]));
        item->setPos(portOf(assignment[m]));
        QStringList uses;
        for (const auto& recipe : study.recipes)
            for (std::size_t k = 0; k < recipe.route.size(); ++k)
                if (recipe.route[k].module == static_cast<int>(m))
                    uses << tr("type %1 step %2 (%3 s)")
                                .arg(QString::fromStdString(recipe.type))
                                .arg(k + 1)
                                .arg(recipe.route[k].duration);
        item->setToolTip(tr("Module %1 at port %2:%3 — %4. Drag it onto another port to move or swap it.")
                             .arg(QString::fromStdString(study.modules[m]),
                                  QString::fromStdString(study.clusters[static_cast<std::size_t>(assignment[m].cluster)].id))
                             .arg(assignment[m].port)
                             .arg(uses.isEmpty() ? tr("not used by any recipe") : uses.join(QStringLiteral(", "))));
        scene_->addItem(item);
        modules_.insert(static_cast<int>(m), item);
    }
    fit();
}

QPointF ToolEditor::portPosition(int cluster, int port) const
{
    if (cluster < 0 || cluster >= static_cast<int>(ports_.size()) || port < 0 ||
        port >= static_cast<int>(ports_[static_cast<std::size_t>(cluster)].size()))
        return {};
    return ports_[static_cast<std::size_t>(cluster)][static_cast<std::size_t>(port)];
}

QPointF ToolEditor::modulePosition(int module) const
{
    const QGraphicsItem* item = modules_.value(module);
    return item ? item->pos() : QPointF();
}

std::pair<int, int> ToolEditor::portNear(QPointF scenePos) const
{
    std::pair<int, int> best{-1, -1};
    double bestDistance = kDropReach;
    for (std::size_t c = 0; c < ports_.size(); ++c)
        for (std::size_t p = 0; p < ports_[c].size(); ++p)
        {
            const double distance = QLineF(scenePos, ports_[c][p]).length();
            if (distance < bestDistance)
            {
                bestDistance = distance;
                best = {static_cast<int>(c), static_cast<int>(p)};
            }
        }
    return best;
}

void ToolEditor::dropModule(int module, QPointF scenePos)
{
    const auto [cluster, port] = portNear(scenePos);
    if (cluster < 0 || modulePorts_[static_cast<std::size_t>(module)] == std::pair{cluster, port})
        return;
    // Queued: the edit redraws the scene, which must not delete the item inside its own event.
    QMetaObject::invokeMethod(
        this, [this, module, cluster = cluster, port = port] { emit moduleDropped(module, cluster, port); },
        Qt::QueuedConnection);
}

void ToolEditor::fit()
{
    const QRectF bounds = scene_->itemsBoundingRect().adjusted(-12, -12, 12, 12);
    scene_->setSceneRect(bounds);
    fitInView(bounds, Qt::KeepAspectRatio);
}

void ToolEditor::resizeEvent(QResizeEvent* event)
{
    QGraphicsView::resizeEvent(event);
    fit();
}
