// SPDX-License-Identifier: GPL-3.0-or-later
//
// VtkView: a Qt6 widget that shows a VTK scene and lets the user turn it.
//
// Debian's VTK 9.1 ships its Qt bridge (QVTKOpenGLNativeWidget) built for Qt5, and Qt5
// and Qt6 cannot share a process, so this is our own bridge. A QOpenGLWidget owns the
// GL context; a vtkGenericOpenGLRenderWindow renders into it through observers (make
// current / is current / frame done) and blits its image into the widget's framebuffer
// during paintGL(). Qt input events are forwarded to a vtkGenericRenderWindowInteractor
// with a trackball-camera style. Every frame is drawn from paintGL(), so scene changes
// only need update() and coalesce into one render per frame.
//
// Call QSurfaceFormat::setDefaultFormat(VtkView::defaultFormat()) before the
// QApplication is created: VTK needs an OpenGL 3.2 core context, and the window's
// context must be compatible with it to share resources.
#pragma once

#include <QImage>
#include <QList>
#include <QOpenGLWidget>
#include <QPointF>
#include <QString>
#include <QSurfaceFormat>

#include <vtkSmartPointer.h>

#include "SceneRenderer.h"

#include <array>
#include <map>
#include <vector>

class QAction;
class QMenu;
class QTimer;
class vtkAxesActor;
class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkObject;
class vtkOrientationMarkerWidget;
class vtkRenderer;

namespace verstak {
struct Scene3D;
}

class VtkView : public QOpenGLWidget
{
    Q_OBJECT
public:
    /// Camera directions of the standard engineering views (z up except Top/Bottom).
    enum class View { Front, Back, Left, Right, Top, Bottom, Isometric };
    Q_ENUM(View)

    explicit VtkView(QWidget* parent = nullptr);
    ~VtkView() override;

    /// OpenGL 3.2 core, double-buffered RGBA8 with depth and stencil and no
    /// multisampling (VTK does its own antialiasing in its offscreen buffers).
    static QSurfaceFormat defaultFormat();

    vtkRenderer* renderer() const;
    vtkGenericOpenGLRenderWindow* renderWindow() const;
    vtkGenericRenderWindowInteractor* interactor() const;

    /// Show a core run's scene: populateRenderer() plus the scene's axis labels on the
    /// orientation axes. Its labelled markers, scalar points and glyphs can be picked.
    void setScene(const verstak::Scene3D& scene);

    /// The label of the pickable prop (see setScene) under `position` (widget
    /// coordinates), or an empty string.
    QString pickAt(const QPoint& position);
    /// Where the scene point `world` is drawn, in widget coordinates (for tests and
    /// overlays); meaningful once the view has its size.
    QPointF widgetPosition(const std::array<double, 3>& world) const;

    /// Keep the view direction, move the camera so every visible prop fits.
    void resetCamera();
    void setStandardView(View view);
    bool isParallelProjection() const;
    void setParallelProjection(bool parallel);
    /// Labels of the small orientation axes in the lower-left corner.
    void setOrientationAxisLabels(const QString& x, const QString& y, const QString& z);

    /// The current frame as rendered, size() × devicePixelRatio pixels, with that ratio
    /// set on the image. Null if the widget has no GL context yet (never shown).
    QImage grabImage();
    /// grabImage() written to `path`; the format follows the suffix (PNG if none).
    bool saveScreenshot(const QString& path);

    /// Reset camera, standard views, parallel projection and Save screenshot…: the
    /// actions of the view's context menu, for hosts that want them on a toolbar.
    QList<QAction*> viewActions() const;

    /// Frames VTK has finished in this widget (tests wait for the first one).
    int renderedFrameCount() const { return renderedFrames_; }
    /// False if the GL context could not be set up for VTK; graphicsError() says why.
    bool isGraphicsReady() const { return graphicsReady_; }
    QString graphicsError() const { return graphicsError_; }

signals:
    /// VTK finished drawing a frame into the widget.
    void frameRendered();
    /// A left click (no drag) landed on a pickable prop of the scene with this label.
    void pointPicked(const QString& label);

public slots:
    /// Schedule a repaint; several requests before the next frame make one render.
    void requestRender();
    /// Ask for a file name and save a screenshot there.
    void saveScreenshotInteractively();

protected:
    void initializeGL() override;
    void resizeGL(int width, int height) override;
    void paintGL() override;

    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void enterEvent(QEnterEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    void createActions();
    void syncRenderWindowSize();
    void releaseGraphics();
    void forwardMouseEvent(QMouseEvent* event, unsigned long vtkEvent, int repeatCount = 0);
    void forwardKeyEvent(QKeyEvent* event, bool pressed);

    // Observers of the render window and the interactor.
    void onMakeCurrent(vtkObject*, unsigned long, void*);
    void onIsCurrent(vtkObject*, unsigned long, void*);
    void onRenderStart(vtkObject*, unsigned long, void*);
    void onFrameFinished(vtkObject*, unsigned long, void*);
    void onCursorChanged(vtkObject*, unsigned long, void* callData);
    void onInteractorRender(vtkObject*, unsigned long, void*);
    void onCreateTimer(vtkObject*, unsigned long, void*);
    void onDestroyTimer(vtkObject*, unsigned long, void*);

    vtkSmartPointer<vtkGenericOpenGLRenderWindow> renderWindow_;
    vtkSmartPointer<vtkRenderer> renderer_;
    vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
    vtkSmartPointer<vtkAxesActor> orientationAxes_;
    vtkSmartPointer<vtkOrientationMarkerWidget> orientationMarker_;
    std::vector<unsigned long> renderWindowObservers_; ///< tags, removed in the destructor
    std::vector<unsigned long> interactorObservers_;
    std::map<int, QTimer*> timers_; ///< VTK platform timer id → Qt timer
    int nextTimerId_ = 1;

    bool graphicsReady_ = false;
    QString graphicsError_;
    bool inPaint_ = false;
    int renderedFrames_ = 0;
    double wheelAccumulator_ = 0; ///< eighths of a degree not yet sent to VTK
    QPointF rightPressPosition_;
    QPointF leftPressPosition_;
    std::vector<PickableProp> pickable_; ///< of the scene set by setScene()

    QMenu* contextMenu_ = nullptr;
    QAction* resetCameraAction_ = nullptr;
    QAction* parallelProjectionAction_ = nullptr;
    QAction* screenshotAction_ = nullptr;
    QList<QAction*> standardViewActions_;
};
