// The multicluster tool drawn as its rings: each cluster a ring of equally spaced ports
// around its robot, the process modules standing in ports (labelled), link buffers
// between rings and the input/output load locks. Dragging a module onto another port
// asks for it to be moved there (swapped with the module standing there); the workspace
// decides, records the edit and redraws.
#pragma once

#include "cluster/study.h"

#include <QGraphicsView>
#include <QMap>

class QGraphicsItem;

class ToolEditor : public QGraphicsView
{
    Q_OBJECT
public:
    explicit ToolEditor(QWidget* parent = nullptr);

    /// Draw `study`'s tool with the module positions of layout `layout`.
    void setTool(const verstak::cluster::Study& study, int layout);
    void clearTool(const QString& message);

    /// Scene position of a port's centre, and of a module's item (for tests and drops).
    QPointF portPosition(int cluster, int port) const;
    QPointF modulePosition(int module) const;
    /// The port nearest to `scenePos` within reach of a drop, as (cluster, port), or (−1, −1).
    std::pair<int, int> portNear(QPointF scenePos) const;

signals:
    /// The user dropped module `module` (index into Study::modules) onto another port.
    void moduleDropped(int module, int cluster, int port);

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    friend class ModuleItem;
    void dropModule(int module, QPointF scenePos);
    void fit();

    QGraphicsScene* scene_;
    std::vector<std::vector<QPointF>> ports_; ///< per cluster, per port: centre in the scene
    QMap<int, QGraphicsItem*> modules_;
    std::vector<std::pair<int, int>> modulePorts_;
};
