// SPDX-License-Identifier: GPL-3.0-or-later
#include "VtkView.h"

#include "SceneRenderer.h"

#include <QAction>
#include <QApplication>
#include <QContextMenuEvent>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeyEvent>
#include <QMenu>
#include <QMessageBox>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QScreen>
#include <QSignalBlocker>
#include <QTimer>
#include <QWheelEvent>

#include <vtkAxesActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkCellPicker.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLState.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace {

// Trackball camera without VTK's demo-program keys, which make no sense inside a
// workbench tab: e/q would "exit", 3 turns on red-blue stereo, j/t, p, f and u switch
// styles, pick or fly. r (reset camera), w and s (wireframe/surface) stay.
class WorkbenchInteractorStyle : public vtkInteractorStyleTrackballCamera
{
public:
    static WorkbenchInteractorStyle* New();
    vtkTypeMacro(WorkbenchInteractorStyle, vtkInteractorStyleTrackballCamera)

    void OnChar() override
    {
        switch (this->Interactor->GetKeyCode()) {
        case 'r':
        case 'R':
            // Same framing as the Reset camera action, not VTK's edge-to-edge fit.
            this->FindPokedRenderer(this->Interactor->GetEventPosition()[0],
                                    this->Interactor->GetEventPosition()[1]);
            if (this->CurrentRenderer) {
                frameCamera(this->CurrentRenderer);
                this->Interactor->Render();
            }
            break;
        case 'w':
        case 'W':
        case 's':
        case 'S':
            vtkInteractorStyleTrackballCamera::OnChar();
            break;
        default:
            break;
        }
    }
};
vtkStandardNewMacro(WorkbenchInteractorStyle);

// X11 keysym names, which VTK's interactor styles and widgets compare against.
const char* keySymbol(int key)
{
    switch (key) {
    case Qt::Key_Left: return "Left";
    case Qt::Key_Right: return "Right";
    case Qt::Key_Up: return "Up";
    case Qt::Key_Down: return "Down";
    case Qt::Key_Return: return "Return";
    case Qt::Key_Enter: return "KP_Enter";
    case Qt::Key_Escape: return "Escape";
    case Qt::Key_Tab: return "Tab";
    case Qt::Key_Backspace: return "BackSpace";
    case Qt::Key_Delete: return "Delete";
    case Qt::Key_Insert: return "Insert";
    case Qt::Key_Home: return "Home";
    case Qt::Key_End: return "End";
    case Qt::Key_PageUp: return "Prior";
    case Qt::Key_PageDown: return "Next";
    case Qt::Key_Space: return "space";
    case Qt::Key_Shift: return "Shift_L";
    case Qt::Key_Control: return "Control_L";
    case Qt::Key_Alt: return "Alt_L";
    case Qt::Key_Plus: return "plus";
    case Qt::Key_Minus: return "minus";
    default: return nullptr;
    }
}

Qt::CursorShape cursorShape(int vtkCursor)
{
    switch (vtkCursor) {
    case VTK_CURSOR_SIZENE:
    case VTK_CURSOR_SIZESW: return Qt::SizeBDiagCursor;
    case VTK_CURSOR_SIZENW:
    case VTK_CURSOR_SIZESE: return Qt::SizeFDiagCursor;
    case VTK_CURSOR_SIZENS: return Qt::SizeVerCursor;
    case VTK_CURSOR_SIZEWE: return Qt::SizeHorCursor;
    case VTK_CURSOR_SIZEALL: return Qt::SizeAllCursor;
    case VTK_CURSOR_HAND: return Qt::PointingHandCursor;
    case VTK_CURSOR_CROSSHAIR: return Qt::CrossCursor;
    default: return Qt::ArrowCursor;
    }
}

struct StandardViewDirection
{
    std::array<double, 3> towardsCamera;
    std::array<double, 3> viewUp;
};

StandardViewDirection standardViewDirection(VtkView::View view)
{
    constexpr std::array<double, 3> yUp{0.0, 1.0, 0.0};
    switch (view) {
    case VtkView::View::Front: return {{0.0, -1.0, 0.0}, kSceneViewUp};
    case VtkView::View::Back: return {{0.0, 1.0, 0.0}, kSceneViewUp};
    case VtkView::View::Left: return {{-1.0, 0.0, 0.0}, kSceneViewUp};
    case VtkView::View::Right: return {{1.0, 0.0, 0.0}, kSceneViewUp};
    case VtkView::View::Top: return {{0.0, 0.0, 1.0}, yUp};
    case VtkView::View::Bottom: return {{0.0, 0.0, -1.0}, yUp};
    case VtkView::View::Isometric: break;
    }
    return {kIsometricViewDirection, kSceneViewUp};
}

// Records VTK error messages raised while the context is being set up.
void collectError(vtkObject*, unsigned long, void* clientData, void* callData)
{
    auto* messages = static_cast<QString*>(clientData);
    if (const auto* text = static_cast<const char*>(callData))
        *messages += QString::fromUtf8(text).trimmed() + QLatin1Char('\n');
}

} // namespace

VtkView::VtkView(QWidget* parent) : QOpenGLWidget(parent)
{
    // Ask for what VTK needs unless the application already made it the default.
    const QSurfaceFormat appFormat = QSurfaceFormat::defaultFormat();
    if (appFormat.version() < qMakePair(3, 2) || appFormat.renderableType() == QSurfaceFormat::OpenGLES)
        setFormat(defaultFormat());

    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true); // VTK widgets react to hover, not only to drags
    setAttribute(Qt::WA_Hover);
    setUpdateBehavior(QOpenGLWidget::NoPartialUpdate); // every paintGL redraws everything
    setMinimumSize(120, 90);

    renderWindow_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
    // No GL context until initializeGL(); rendering before that must be a no-op.
    renderWindow_->SetReadyForRendering(false);
    renderWindow_->SetUseOffScreenBuffers(false);
    renderWindow_->SetFrameBlitModeToBlitToCurrent();
    // Known before the first resize, so scenes populated before show() already get
    // line widths and text offsets for this screen.
    renderWindow_->SetDPI(static_cast<int>(std::lround(72.0 * devicePixelRatioF())));

    renderer_ = vtkSmartPointer<vtkRenderer>::New();
    applyDefaultSceneBackground(renderer_);
    renderWindow_->AddRenderer(renderer_);

    interactor_ = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
    interactor_->SetRenderWindow(renderWindow_);
    auto style = vtkSmartPointer<WorkbenchInteractorStyle>::New();
    style->SetDefaultRenderer(renderer_);
    interactor_->SetInteractorStyle(style);
    // Interaction only asks for a frame (RenderEvent → update()); the frame itself is
    // always drawn in paintGL(), where Qt's framebuffer is bound and the state known.
    interactor_->EnableRenderOff();
    // The generic interactor's timers are ours to run, so VTK must not reset them itself.
    interactor_->SetTimerEventResetsTimer(false);

    renderWindowObservers_ = {
        renderWindow_->AddObserver(vtkCommand::WindowMakeCurrentEvent, this, &VtkView::onMakeCurrent),
        renderWindow_->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &VtkView::onIsCurrent),
        renderWindow_->AddObserver(vtkCommand::StartEvent, this, &VtkView::onRenderStart),
        renderWindow_->AddObserver(vtkCommand::WindowFrameEvent, this, &VtkView::onFrameFinished),
        renderWindow_->AddObserver(vtkCommand::CursorChangedEvent, this, &VtkView::onCursorChanged),
    };
    interactorObservers_ = {
        interactor_->AddObserver(vtkCommand::RenderEvent, this, &VtkView::onInteractorRender),
        interactor_->AddObserver(vtkCommand::CreateTimerEvent, this, &VtkView::onCreateTimer),
        interactor_->AddObserver(vtkCommand::DestroyTimerEvent, this, &VtkView::onDestroyTimer),
    };
    interactor_->Initialize();

    orientationAxes_ = vtkSmartPointer<vtkAxesActor>::New();
    orientationAxes_->SetShaftTypeToCylinder();
    orientationAxes_->SetCylinderRadius(0.04);
    orientationAxes_->SetConeRadius(0.35);
    for (vtkCaptionActor2D* caption : {orientationAxes_->GetXAxisCaptionActor2D(),
                                       orientationAxes_->GetYAxisCaptionActor2D(),
                                       orientationAxes_->GetZAxisCaptionActor2D()}) {
        // Fixed point size (scaled by the window DPI) instead of fitting the caption box,
        // which makes the letters tiny in a small corner viewport.
        caption->GetTextActor()->SetTextScaleModeToNone();
        vtkTextProperty* text = caption->GetCaptionTextProperty();
        text->SetFontSize(12);
        text->SetColor(0.12, 0.14, 0.18);
        text->ShadowOff();
        text->BoldOn();
        text->ItalicOff();
    }
    orientationMarker_ = vtkSmartPointer<vtkOrientationMarkerWidget>::New();
    orientationMarker_->SetOrientationMarker(orientationAxes_);
    orientationMarker_->SetInteractor(interactor_);
    orientationMarker_->SetDefaultRenderer(renderer_);
    orientationMarker_->SetViewport(0.0, 0.0, 0.2, 0.2);
    orientationMarker_->SetEnabled(1);
    orientationMarker_->InteractiveOff();

    createActions();
}

VtkView::~VtkView()
{
    // The context outlives this part of the object (QOpenGLWidget's destructor frees it),
    // so detach from it now and let VTK free its GL objects while it is still usable.
    if (QOpenGLContext* glContext = context())
        disconnect(glContext, &QOpenGLContext::aboutToBeDestroyed, this, &VtkView::releaseGraphics);
    makeCurrent();
    releaseGraphics();
    doneCurrent();

    for (unsigned long tag : renderWindowObservers_)
        renderWindow_->RemoveObserver(tag);
    for (unsigned long tag : interactorObservers_)
        interactor_->RemoveObserver(tag);
    orientationMarker_->SetEnabled(0);
    for (const auto& entry : timers_)
        delete entry.second;
}

QSurfaceFormat VtkView::defaultFormat()
{
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 2);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
    format.setRedBufferSize(8);
    format.setGreenBufferSize(8);
    format.setBlueBufferSize(8);
    format.setAlphaBufferSize(8);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    format.setSamples(0);
    return format;
}

vtkRenderer* VtkView::renderer() const
{
    return renderer_;
}

vtkGenericOpenGLRenderWindow* VtkView::renderWindow() const
{
    return renderWindow_;
}

vtkGenericRenderWindowInteractor* VtkView::interactor() const
{
    return interactor_;
}

void VtkView::createActions()
{
    resetCameraAction_ = new QAction(tr("Reset camera"), this);
    resetCameraAction_->setToolTip(tr("Fit the whole scene into the view"));
    connect(resetCameraAction_, &QAction::triggered, this, &VtkView::resetCamera);

    const std::array<std::pair<View, QString>, 7> views{{
        {View::Front, tr("Front")},
        {View::Back, tr("Back")},
        {View::Left, tr("Left")},
        {View::Right, tr("Right")},
        {View::Top, tr("Top")},
        {View::Bottom, tr("Bottom")},
        {View::Isometric, tr("Isometric")},
    }};
    for (const auto& [view, label] : views) {
        auto* action = new QAction(label, this);
        connect(action, &QAction::triggered, this, [this, view = view] { setStandardView(view); });
        standardViewActions_.append(action);
    }

    parallelProjectionAction_ = new QAction(tr("Parallel projection"), this);
    parallelProjectionAction_->setCheckable(true);
    parallelProjectionAction_->setToolTip(tr("Switch between parallel and perspective projection"));
    connect(parallelProjectionAction_, &QAction::toggled, this, &VtkView::setParallelProjection);

    screenshotAction_ = new QAction(tr("Save screenshot…"), this);
    screenshotAction_->setToolTip(tr("Save the view as an image"));
    connect(screenshotAction_, &QAction::triggered, this, &VtkView::saveScreenshotInteractively);

    contextMenu_ = new QMenu(this);
    contextMenu_->addAction(resetCameraAction_);
    QMenu* viewsMenu = contextMenu_->addMenu(tr("Standard view"));
    viewsMenu->addActions(standardViewActions_);
    contextMenu_->addAction(parallelProjectionAction_);
    contextMenu_->addSeparator();
    contextMenu_->addAction(screenshotAction_);
}

QList<QAction*> VtkView::viewActions() const
{
    QList<QAction*> actions{resetCameraAction_};
    actions += standardViewActions_;
    actions << parallelProjectionAction_ << screenshotAction_;
    return actions;
}

void VtkView::requestRender()
{
    update();
}

void VtkView::setScene(const verstak::Scene3D& scene)
{
    populateRenderer(renderer_, scene, &pickable_);
    const auto& labels = scene.axisLabels;
    setOrientationAxisLabels(QString::fromStdString(labels[0]), QString::fromStdString(labels[1]),
                             QString::fromStdString(labels[2]));
}

QString VtkView::pickAt(const QPoint& position)
{
    if (pickable_.empty())
        return {};
    // Ray casting on the CPU against the pickable props only: no render pass, so it
    // works whatever the state of the GL context.
    syncRenderWindowSize();
    vtkNew<vtkCellPicker> picker;
    picker->SetTolerance(0.004);
    picker->PickFromListOn();
    for (const PickableProp& p : pickable_)
        picker->AddPickList(p.prop);
    const qreal ratio = devicePixelRatioF();
    const double x = position.x() * ratio;
    const double y = (height() - 1 - position.y()) * ratio; // VTK's origin is bottom left
    if (!picker->Pick(x, y, 0.0, renderer_))
        return {};
    vtkProp* hit = picker->GetViewProp();
    for (const PickableProp& p : pickable_)
        if (p.prop == hit)
            return QString::fromStdString(p.label);
    return {};
}

QPointF VtkView::widgetPosition(const std::array<double, 3>& world) const
{
    renderer_->SetWorldPoint(world[0], world[1], world[2], 1.0);
    renderer_->WorldToDisplay();
    double display[3];
    renderer_->GetDisplayPoint(display);
    const qreal ratio = devicePixelRatioF();
    return {display[0] / ratio, height() - 1 - display[1] / ratio};
}

void VtkView::resetCamera()
{
    frameCamera(renderer_);
    update();
}

void VtkView::setStandardView(View view)
{
    const StandardViewDirection direction = standardViewDirection(view);
    orientCamera(renderer_, direction.towardsCamera, direction.viewUp);
    update();
}

bool VtkView::isParallelProjection() const
{
    return renderer_->GetActiveCamera()->GetParallelProjection() != 0;
}

void VtkView::setParallelProjection(bool parallel)
{
    vtkCamera* camera = renderer_->GetActiveCamera();
    if (parallel && !camera->GetParallelProjection()) {
        // Keep the apparent size: the parallel half-height that matches the perspective
        // frustum at the focal point.
        const double halfAngle = vtkMath::RadiansFromDegrees(camera->GetViewAngle() / 2.0);
        camera->SetParallelScale(camera->GetDistance() * std::tan(halfAngle));
    }
    camera->SetParallelProjection(parallel);
    renderer_->ResetCameraClippingRange();
    const QSignalBlocker blocker(parallelProjectionAction_);
    parallelProjectionAction_->setChecked(parallel);
    update();
}

void VtkView::setOrientationAxisLabels(const QString& x, const QString& y, const QString& z)
{
    orientationAxes_->SetXAxisLabelText(x.toUtf8().constData());
    orientationAxes_->SetYAxisLabelText(y.toUtf8().constData());
    orientationAxes_->SetZAxisLabelText(z.toUtf8().constData());
    update();
}

QImage VtkView::grabImage()
{
    // grabFramebuffer() runs paintGL() into the widget's framebuffer and reads it back
    // at device resolution, with the device pixel ratio set on the image.
    const QImage frame = grabFramebuffer();
    if (frame.isNull())
        return frame;
    QImage opaque = frame.convertToFormat(QImage::Format_RGB32);
    opaque.setDevicePixelRatio(frame.devicePixelRatio());
    return opaque;
}

bool VtkView::saveScreenshot(const QString& path)
{
    const QImage image = grabImage();
    if (image.isNull() || path.isEmpty())
        return false;
    const QString suffix = QFileInfo(path).suffix();
    return image.save(path, suffix.isEmpty() ? "PNG" : nullptr);
}

void VtkView::saveScreenshotInteractively()
{
    QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"),
                                                QDir::home().filePath(QStringLiteral("view.png")),
                                                tr("PNG images (*.png);;JPEG images (*.jpg *.jpeg)"));
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".png");
    if (!saveScreenshot(path))
        QMessageBox::warning(this, tr("Save screenshot"),
                             tr("Could not save the screenshot to %1.").arg(QDir::toNativeSeparators(path)));
}

// ---- GL context lifecycle -------------------------------------------------------

void VtkView::initializeGL()
{
    // Runs again with a fresh context whenever the widget moves to another top-level
    // window (detached tab, dock), so the previous context's resources were released.
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &VtkView::releaseGraphics,
            static_cast<Qt::ConnectionType>(Qt::DirectConnection | Qt::UniqueConnection));

    QOpenGLFunctions* gl = context()->functions();
    GLint maxSamples = 0;
    gl->glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    // VTK renders into its own multisampled framebuffer and resolves when blitting.
    renderWindow_->SetMultiSamples(maxSamples >= 2 ? std::min(8, static_cast<int>(maxSamples)) : 0);

    QString errors;
    vtkNew<vtkCallbackCommand> errorCollector;
    errorCollector->SetCallback(collectError);
    errorCollector->SetClientData(&errors);
    const unsigned long errorTag = renderWindow_->AddObserver(vtkCommand::ErrorEvent, errorCollector);
    renderWindow_->SetOwnContext(false);
    const bool initialized = renderWindow_->InitializeFromCurrentContext();
    renderWindow_->RemoveObserver(errorTag);

    graphicsReady_ = initialized && errors.isEmpty();
    graphicsError_.clear();
    if (!graphicsReady_) {
        graphicsError_ = tr("The 3D view cannot use this OpenGL context (VTK needs OpenGL 3.2): %1")
                             .arg(errors.trimmed().isEmpty() ? tr("initialisation failed") : errors.trimmed());
        qWarning("VtkView: %s", qPrintable(graphicsError_));
    }
    renderWindow_->SetReadyForRendering(graphicsReady_);
    syncRenderWindowSize();
}

void VtkView::resizeGL(int, int)
{
    syncRenderWindowSize();
}

void VtkView::syncRenderWindowSize()
{
    // VTK works in device pixels; Qt's framebuffer is size() × devicePixelRatio.
    const qreal ratio = devicePixelRatioF();
    const QSize deviceSize = size() * ratio;
    interactor_->UpdateSize(deviceSize.width(), deviceSize.height());
    renderWindow_->SetSize(deviceSize.width(), deviceSize.height());
    // Text is sized in points at this DPI, so labels keep their size on HiDPI screens.
    renderWindow_->SetDPI(static_cast<int>(std::lround(72.0 * ratio)));
    if (const QScreen* display = screen()) {
        const QSize screenSize = display->size() * ratio;
        renderWindow_->SetScreenSize(screenSize.width(), screenSize.height());
    }
}

void VtkView::releaseGraphics()
{
    if (!graphicsReady_)
        return;
    // VTK frees its buffers, textures and shaders, so the context must be current.
    if (QOpenGLContext::currentContext() != context())
        makeCurrent();
    renderWindow_->Finalize();
    renderWindow_->SetReadyForRendering(false);
    graphicsReady_ = false;
}

void VtkView::paintGL()
{
    QOpenGLFunctions* gl = context()->functions();
    if (!graphicsReady_) {
        gl->glClearColor(0.85f, 0.87f, 0.9f, 1.0f);
        gl->glClear(GL_COLOR_BUFFER_BIT);
        return;
    }
    const QSize deviceSize = size() * devicePixelRatioF();
    if (renderWindow_->GetSize()[0] != deviceSize.width() || renderWindow_->GetSize()[1] != deviceSize.height())
        syncRenderWindowSize(); // the ratio changed (window moved to another screen)

    // VTK caches GL state; Qt has changed the real state since VTK's last frame. Record
    // Qt's state (with its framebuffer bound, which VTK blits "to current"), save it,
    // let VTK render, and restore it for Qt.
    gl->glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
    vtkOpenGLState* state = renderWindow_->GetState();
    state->Reset();
    state->Push();
    state->vtkglDepthFunc(GL_LEQUAL); // Qt leaves GL_LESS; VTK's passes expect LEQUAL
    inPaint_ = true;
    renderWindow_->Render();
    inPaint_ = false;
    state->Pop();
}

// ---- observers ------------------------------------------------------------------

void VtkView::onMakeCurrent(vtkObject*, unsigned long, void*)
{
    // Re-making a current context would rebind Qt's framebuffer under VTK's feet.
    if (QOpenGLContext::currentContext() != context())
        makeCurrent();
}

void VtkView::onIsCurrent(vtkObject*, unsigned long, void*)
{
    renderWindow_->SetIsCurrent(context() && QOpenGLContext::currentContext() == context());
}

void VtkView::onRenderStart(vtkObject*, unsigned long, void*)
{
    if (inPaint_ || !graphicsReady_)
        return;
    // Someone called Render() directly, outside paintGL(): bind Qt's framebuffer and
    // resync VTK's state so the blit lands in the widget. update() follows in
    // onFrameFinished(), so Qt shows the new frame.
    makeCurrent();
    context()->functions()->glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
    renderWindow_->GetState()->Reset();
}

void VtkView::onFrameFinished(vtkObject*, unsigned long, void*)
{
    // VTK's image was just blitted into Qt's framebuffer with VTK's alpha (0 where the
    // background is). Force alpha to 1, or a compositor shows what is behind the window.
    vtkOpenGLState* state = renderWindow_->GetState();
    {
        vtkOpenGLState::ScopedglColorMask colorMask(state);
        vtkOpenGLState::ScopedglClearColor clearColor(state);
        vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
        state->vtkglDisable(GL_SCISSOR_TEST);
        state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
        state->vtkglClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        context()->functions()->glClear(GL_COLOR_BUFFER_BIT);
    }
    ++renderedFrames_;
    emit frameRendered();
    if (!inPaint_)
        update();
}

void VtkView::onCursorChanged(vtkObject*, unsigned long, void* callData)
{
    if (const auto* shape = static_cast<const int*>(callData))
        setCursor(cursorShape(*shape));
}

void VtkView::onInteractorRender(vtkObject*, unsigned long, void*)
{
    update();
}

void VtkView::onCreateTimer(vtkObject*, unsigned long, void*)
{
    // The generic interactor asks us to run its timers (VTK widgets and animations).
    const int platformId = nextTimerId_++;
    auto* timer = new QTimer(this);
    timer->setSingleShot(interactor_->GetTimerEventType() == vtkRenderWindowInteractor::OneShotTimer);
    timer->setInterval(std::max(1, interactor_->GetTimerEventDuration()));
    connect(timer, &QTimer::timeout, this, [this, platformId] {
        if (!timers_.count(platformId))
            return;
        const bool oneShot = timers_[platformId]->isSingleShot();
        interactor_->SetTimerEventPlatformId(platformId);
        interactor_->TimerEvent();
        if (oneShot)
            interactor_->DestroyTimer(interactor_->GetVTKTimerId(platformId));
    });
    timers_[platformId] = timer;
    interactor_->SetTimerEventPlatformId(platformId);
    timer->start();
}

void VtkView::onDestroyTimer(vtkObject*, unsigned long, void*)
{
    const auto found = timers_.find(interactor_->GetTimerEventPlatformId());
    if (found == timers_.end())
        return;
    found->second->stop();
    found->second->deleteLater(); // may be inside this timer's own timeout
    timers_.erase(found);
}

// ---- input ----------------------------------------------------------------------

void VtkView::forwardMouseEvent(QMouseEvent* event, unsigned long vtkEvent, int repeatCount)
{
    if (!interactor_->GetEnabled())
        return;
    // VTK wants device pixels with the origin at the bottom left.
    const qreal ratio = devicePixelRatioF();
    const QPointF position = event->position() * ratio;
    const Qt::KeyboardModifiers modifiers = event->modifiers();
    interactor_->SetEventInformationFlipY(qRound(position.x()), qRound(position.y()),
                                          modifiers.testFlag(Qt::ControlModifier),
                                          modifiers.testFlag(Qt::ShiftModifier), 0, repeatCount);
    interactor_->SetAltKey(modifiers.testFlag(Qt::AltModifier));
    interactor_->InvokeEvent(vtkEvent, nullptr);
    event->accept();
}

void VtkView::mousePressEvent(QMouseEvent* event)
{
    switch (event->button()) {
    case Qt::LeftButton:
        leftPressPosition_ = event->position();
        forwardMouseEvent(event, vtkCommand::LeftButtonPressEvent);
        break;
    case Qt::MiddleButton: forwardMouseEvent(event, vtkCommand::MiddleButtonPressEvent); break;
    case Qt::RightButton:
        rightPressPosition_ = event->position();
        forwardMouseEvent(event, vtkCommand::RightButtonPressEvent);
        break;
    default: QOpenGLWidget::mousePressEvent(event); break;
    }
}

void VtkView::mouseDoubleClickEvent(QMouseEvent* event)
{
    // Qt replaces the second press by this event; VTK expects a press with repeat count 1.
    switch (event->button()) {
    case Qt::LeftButton: forwardMouseEvent(event, vtkCommand::LeftButtonPressEvent, 1); break;
    case Qt::MiddleButton: forwardMouseEvent(event, vtkCommand::MiddleButtonPressEvent, 1); break;
    case Qt::RightButton: forwardMouseEvent(event, vtkCommand::RightButtonPressEvent, 1); break;
    default: QOpenGLWidget::mouseDoubleClickEvent(event); break;
    }
}

void VtkView::mouseReleaseEvent(QMouseEvent* event)
{
    switch (event->button()) {
    case Qt::LeftButton: {
        forwardMouseEvent(event, vtkCommand::LeftButtonReleaseEvent);
        // Left-drag turns the camera; a left click without a drag picks.
        const QPointF moved = event->position() - leftPressPosition_;
        if (moved.manhattanLength() <= QApplication::startDragDistance()) {
            const QString label = pickAt(event->position().toPoint());
            if (!label.isEmpty())
                emit pointPicked(label);
        }
        break;
    }
    case Qt::MiddleButton: forwardMouseEvent(event, vtkCommand::MiddleButtonReleaseEvent); break;
    case Qt::RightButton: {
        forwardMouseEvent(event, vtkCommand::RightButtonReleaseEvent);
        // Right-drag zooms; a right click without a drag opens the menu.
        const QPointF moved = event->position() - rightPressPosition_;
        if (moved.manhattanLength() <= QApplication::startDragDistance())
            contextMenu_->popup(event->globalPosition().toPoint());
        break;
    }
    default: QOpenGLWidget::mouseReleaseEvent(event); break;
    }
}

void VtkView::mouseMoveEvent(QMouseEvent* event)
{
    forwardMouseEvent(event, vtkCommand::MouseMoveEvent);
}

void VtkView::wheelEvent(QWheelEvent* event)
{
    if (!interactor_->GetEnabled())
        return;
    // One VTK wheel step per 15° notch; touchpads deliver fractions of a notch.
    wheelAccumulator_ += event->angleDelta().y();
    const qreal ratio = devicePixelRatioF();
    const QPointF position = event->position() * ratio;
    const Qt::KeyboardModifiers modifiers = event->modifiers();
    interactor_->SetEventInformationFlipY(qRound(position.x()), qRound(position.y()),
                                          modifiers.testFlag(Qt::ControlModifier),
                                          modifiers.testFlag(Qt::ShiftModifier));
    interactor_->SetAltKey(modifiers.testFlag(Qt::AltModifier));
    constexpr double notch = 120.0;
    while (wheelAccumulator_ >= notch) {
        interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent, nullptr);
        wheelAccumulator_ -= notch;
    }
    while (wheelAccumulator_ <= -notch) {
        interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, nullptr);
        wheelAccumulator_ += notch;
    }
    event->accept();
}

void VtkView::forwardKeyEvent(QKeyEvent* event, bool pressed)
{
    if (!interactor_->GetEnabled())
        return;
    const QString text = event->text();
    const char ascii = text.size() == 1 && text.at(0).unicode() < 128 ? static_cast<char>(text.at(0).unicode()) : 0;
    std::string symbol;
    if (const char* named = keySymbol(event->key()))
        symbol = named;
    else if (ascii > ' ')
        symbol = std::string(1, ascii);
    else
        symbol = "None";
    const Qt::KeyboardModifiers modifiers = event->modifiers();
    interactor_->SetKeyEventInformation(modifiers.testFlag(Qt::ControlModifier),
                                        modifiers.testFlag(Qt::ShiftModifier), ascii,
                                        event->isAutoRepeat() ? event->count() : 0, symbol.c_str());
    interactor_->SetAltKey(modifiers.testFlag(Qt::AltModifier));
    if (pressed) {
        interactor_->InvokeEvent(vtkCommand::KeyPressEvent, nullptr);
        if (ascii)
            interactor_->InvokeEvent(vtkCommand::CharEvent, nullptr);
    } else {
        interactor_->InvokeEvent(vtkCommand::KeyReleaseEvent, nullptr);
    }
    event->accept();
}

void VtkView::keyPressEvent(QKeyEvent* event)
{
    forwardKeyEvent(event, true);
}

void VtkView::keyReleaseEvent(QKeyEvent* event)
{
    forwardKeyEvent(event, false);
}

void VtkView::enterEvent(QEnterEvent* event)
{
    if (interactor_->GetEnabled()) {
        const QPointF position = event->position() * devicePixelRatioF();
        interactor_->SetEventInformationFlipY(qRound(position.x()), qRound(position.y()));
        interactor_->InvokeEvent(vtkCommand::EnterEvent, nullptr);
    }
    QOpenGLWidget::enterEvent(event);
}

void VtkView::leaveEvent(QEvent* event)
{
    if (interactor_->GetEnabled())
        interactor_->InvokeEvent(vtkCommand::LeaveEvent, nullptr);
    QOpenGLWidget::leaveEvent(event);
}

void VtkView::contextMenuEvent(QContextMenuEvent* event)
{
    // Mouse-triggered menus open on release (see mouseReleaseEvent) so that a right
    // drag can zoom; only the keyboard's menu key opens it here.
    if (event->reason() != QContextMenuEvent::Mouse)
        contextMenu_->popup(event->globalPos());
    event->accept();
}
