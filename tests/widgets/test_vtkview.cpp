// SPDX-License-Identifier: GPL-3.0-or-later
//
// VtkView (the Qt6 ↔ VTK bridge) and SceneRenderer on a real GL context. Needs an X
// display: ctest sets QT_QPA_PLATFORM=xcb, and scripts/test runs under xvfb-run, where
// Mesa's llvmpipe renders. A second ctest entry runs it with QT_SCALE_FACTOR=2 so the
// device-pixel-ratio paths (sizes, mouse positions, screenshots) are exercised too.
#include "SceneRenderer.h"
#include "VtkView.h"

#include <QApplication>
#include <QColor>
#include <QMainWindow>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <QWheelEvent>

#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkMath.h>
#include <vtkRenderer.h>

#include <array>
#include <cmath>
#include <numbers>

namespace {

constexpr QSize kViewSize{480, 360};

verstak::Scene3D helixScene()
{
    verstak::Scene3D scene;
    scene.id = "test_helix";
    scene.title = "Helix";
    scene.axisLabels = {"x", "y", "z"};
    verstak::Polyline3D helix{"helix", {}, "#2ca02c", 3.0};
    verstak::Polyline3D axis{"axis", {{0.0, 0.0, 0.0}, {0.0, 0.0, 12.0}}, "#1f77b4", 2.0};
    for (int i = 0; i <= 400; ++i) {
        const double t = 4.0 * std::numbers::pi * i / 400;
        helix.points.push_back({4.0 * std::cos(t), 4.0 * std::sin(t), t});
    }
    scene.polylines = {helix, axis};
    scene.markers.push_back({"start", {4.0, 0.0, 0.0}});
    return scene;
}

std::array<double, 3> directionOfProjection(vtkRenderer* renderer)
{
    std::array<double, 3> direction{};
    renderer->GetActiveCamera()->GetDirectionOfProjection(direction.data());
    return direction;
}

// Angle of the camera around the scene's vertical (z) axis, in degrees.
double cameraAzimuth(vtkRenderer* renderer)
{
    vtkCamera* camera = renderer->GetActiveCamera();
    double position[3];
    double focal[3];
    camera->GetPosition(position);
    camera->GetFocalPoint(focal);
    return vtkMath::DegreesFromRadians(std::atan2(position[1] - focal[1], position[0] - focal[0]));
}

double angleBetween(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
    return vtkMath::DegreesFromRadians(vtkMath::AngleBetweenVectors(a.data(), b.data()));
}

// Fraction of pixels that differ clearly (sum of channel differences > 60) between two
// images of the same size.
double changedFraction(const QImage& a, const QImage& b)
{
    if (a.size() != b.size() || a.isNull())
        return 0.0;
    qint64 changed = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y);
            const QRgb q = b.pixel(x, y);
            const int difference = std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) +
                                   std::abs(qBlue(p) - qBlue(q));
            changed += difference > 60;
        }
    return static_cast<double>(changed) / (static_cast<double>(a.width()) * a.height());
}

// Fraction of saturated pixels with a hue near `hue` (degrees): the tubes, not the
// grey-blue background, grid or text.
double hueFraction(const QImage& image, int hue)
{
    qint64 matching = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor color = QColor::fromRgb(image.pixel(x, y));
            if (color.hsvSaturation() > 100 && color.value() > 60 && std::abs(color.hsvHue() - hue) < 20)
                ++matching;
        }
    return static_cast<double>(matching) / (static_cast<double>(image.width()) * image.height());
}

void sendMouse(QWidget* widget, QEvent::Type type, QPointF position, Qt::MouseButton button,
               Qt::MouseButtons buttons)
{
    QMouseEvent event(type, position, widget->mapToGlobal(position), button, buttons, Qt::NoModifier);
    QCoreApplication::sendEvent(widget, &event);
}

} // namespace

class TestVtkView : public QObject
{
    Q_OBJECT

private slots:
    void init();
    void cleanup();

    void rendersSceneIntoFramebuffer();
    void standardViewsChangeCameraDirection();
    void mouseDragRotatesCamera();
    void upwardDragLooksFromBelow();
    void wheelZoomsIn();
    void resetCameraFramesAllProps();
    void parallelProjectionKeepsApparentSize();
    void screenshotHasDevicePixelSize();
    void movingToAnotherWindowKeepsRendering();
    void headlessRenderMatchesRequestedSize();
    void headlessRenderWithoutDisplayFails();

private:
    QMainWindow* window_ = nullptr;
    VtkView* view_ = nullptr;
};

void TestVtkView::init()
{
    window_ = new QMainWindow;
    view_ = new VtkView;
    view_->setFixedSize(kViewSize);
    window_->setCentralWidget(view_);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_));
    QTRY_VERIFY_WITH_TIMEOUT(view_->renderedFrameCount() > 0, 10000);
    QVERIFY2(view_->isGraphicsReady(), qPrintable(view_->graphicsError()));
}

void TestVtkView::cleanup()
{
    delete window_;
    window_ = nullptr;
    view_ = nullptr;
}

void TestVtkView::rendersSceneIntoFramebuffer()
{
    const QImage empty = view_->grabImage();
    QCOMPARE(empty.size(), kViewSize * view_->devicePixelRatioF());
    QCOMPARE(empty.devicePixelRatio(), view_->devicePixelRatioF());

    const int framesBefore = view_->renderedFrameCount();
    view_->setScene(helixScene());
    QTRY_VERIFY(view_->renderedFrameCount() > framesBefore);

    const QImage scene = view_->grabImage();
    const double changed = changedFraction(empty, scene);
    // Relative to the empty view, whose orientation axes have a green y arrow.
    const int helixHue = QColor("#2ca02c").hsvHue();
    const double green = hueFraction(scene, helixHue) - hueFraction(empty, helixHue);
    qInfo("changed %.3f, helix-green %.4f of %dx%d pixels", changed, green, scene.width(), scene.height());
    QVERIFY2(changed > 0.05, "the scene should cover a good part of the view");
    QVERIFY2(green > 0.004, "the green helix tube should be visible");
    // Opaque even where VTK writes alpha 0 (a plain background with alpha 0), or a
    // compositor would show what lies behind the window.
    view_->renderer()->GradientBackgroundOff();
    view_->renderer()->SetBackgroundAlpha(0.0);
    const QImage raw = view_->grabFramebuffer();
    QCOMPARE(qAlpha(raw.pixel(2, 2)), 255);
}

void TestVtkView::standardViewsChangeCameraDirection()
{
    populateRenderer(view_->renderer(), helixScene());
    const std::array<std::pair<VtkView::View, std::array<double, 3>>, 7> expected{{
        {VtkView::View::Front, {0.0, 1.0, 0.0}},
        {VtkView::View::Back, {0.0, -1.0, 0.0}},
        {VtkView::View::Left, {1.0, 0.0, 0.0}},
        {VtkView::View::Right, {-1.0, 0.0, 0.0}},
        {VtkView::View::Top, {0.0, 0.0, -1.0}},
        {VtkView::View::Bottom, {0.0, 0.0, 1.0}},
        {VtkView::View::Isometric, {-1.0, 1.0, -1.0}},
    }};
    for (const auto& [view, projection] : expected) {
        view_->setStandardView(view);
        const double angle = angleBetween(directionOfProjection(view_->renderer()), projection);
        QVERIFY2(angle < 1e-3, qPrintable(QStringLiteral("view %1 looks %2° off")
                                                    .arg(static_cast<int>(view))
                                                    .arg(angle)));
    }
    view_->setStandardView(VtkView::View::Front);
    double up[3];
    view_->renderer()->GetActiveCamera()->GetViewUp(up);
    QVERIFY(std::abs(up[2] - 1.0) < 1e-9);
}

void TestVtkView::mouseDragRotatesCamera()
{
    populateRenderer(view_->renderer(), helixScene());
    view_->setStandardView(VtkView::View::Front);
    QTRY_VERIFY(view_->renderedFrameCount() > 1);
    const double azimuthBefore = cameraAzimuth(view_->renderer());
    const auto directionBefore = directionOfProjection(view_->renderer());

    const QPointF start(kViewSize.width() / 2.0, kViewSize.height() / 2.0);
    sendMouse(view_, QEvent::MouseButtonPress, start, Qt::LeftButton, Qt::LeftButton);
    for (int step = 1; step <= 10; ++step)
        sendMouse(view_, QEvent::MouseMove, start + QPointF(10.0 * step, 0.0), Qt::NoButton, Qt::LeftButton);
    sendMouse(view_, QEvent::MouseButtonRelease, start + QPointF(100.0, 0.0), Qt::LeftButton, Qt::NoButton);

    const double azimuthAfter = cameraAzimuth(view_->renderer());
    double turned = std::abs(azimuthAfter - azimuthBefore);
    turned = std::min(turned, 360.0 - turned);
    qInfo("horizontal drag turned the camera by %.1f° of azimuth", turned);
    // The trackball turns 200° per view width; positions must be in device pixels (as
    // VTK's window size is), so the angle does not depend on the device pixel ratio.
    const double expected = 100.0 / kViewSize.width() * 200.0;
    QVERIFY2(std::abs(turned - expected) < 2.0, qPrintable(QStringLiteral("expected about %1°").arg(expected)));
    QVERIFY(angleBetween(directionBefore, directionOfProjection(view_->renderer())) > 10.0);
    // The drag only asked for a frame; the frame itself comes from paintGL().
    const int frames = view_->renderedFrameCount();
    QTRY_VERIFY(view_->renderedFrameCount() > frames);
}

void TestVtkView::upwardDragLooksFromBelow()
{
    // Checks the y flip: Qt's y grows downwards, VTK's upwards. Dragging the scene up
    // tilts its top away, so the camera ends up below the focal point.
    populateRenderer(view_->renderer(), helixScene());
    view_->setStandardView(VtkView::View::Front);
    const QPointF start(kViewSize.width() / 2.0, kViewSize.height() / 2.0);
    sendMouse(view_, QEvent::MouseButtonPress, start, Qt::LeftButton, Qt::LeftButton);
    for (int step = 1; step <= 6; ++step)
        sendMouse(view_, QEvent::MouseMove, start - QPointF(0.0, 10.0 * step), Qt::NoButton, Qt::LeftButton);
    sendMouse(view_, QEvent::MouseButtonRelease, start - QPointF(0.0, 60.0), Qt::LeftButton, Qt::NoButton);
    vtkCamera* camera = view_->renderer()->GetActiveCamera();
    QVERIFY(camera->GetPosition()[2] < camera->GetFocalPoint()[2] - 0.1 * camera->GetDistance());
}

void TestVtkView::wheelZoomsIn()
{
    populateRenderer(view_->renderer(), helixScene());
    const double distanceBefore = view_->renderer()->GetActiveCamera()->GetDistance();
    const QPointF centre(kViewSize.width() / 2.0, kViewSize.height() / 2.0);
    QWheelEvent wheel(centre, view_->mapToGlobal(centre), QPoint(), QPoint(0, 3 * 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(view_, &wheel);
    QVERIFY(view_->renderer()->GetActiveCamera()->GetDistance() < 0.9 * distanceBefore);
}

void TestVtkView::resetCameraFramesAllProps()
{
    populateRenderer(view_->renderer(), helixScene());
    vtkCamera* camera = view_->renderer()->GetActiveCamera();
    camera->Dolly(8.0);
    camera->SetFocalPoint(40.0, -25.0, 3.0);
    view_->resetCamera();

    vtkRenderer* renderer = view_->renderer();
    double bounds[6];
    renderer->ComputeVisiblePropBounds(bounds);
    QVERIFY(bounds[0] <= bounds[1]);
    const int* size = view_->renderWindow()->GetSize();
    QCOMPARE(size[0], qRound(kViewSize.width() * view_->devicePixelRatioF()));
    for (int corner = 0; corner < 8; ++corner) {
        renderer->SetWorldPoint(bounds[corner & 1 ? 1 : 0], bounds[corner & 2 ? 3 : 2],
                                bounds[corner & 4 ? 5 : 4], 1.0);
        renderer->WorldToDisplay();
        double display[3];
        renderer->GetDisplayPoint(display);
        QVERIFY2(display[0] >= 0 && display[0] <= size[0] && display[1] >= 0 && display[1] <= size[1],
                 qPrintable(QStringLiteral("corner %1 at (%2, %3) is outside the view")
                                .arg(corner)
                                .arg(display[0])
                                .arg(display[1])));
    }
}

void TestVtkView::parallelProjectionKeepsApparentSize()
{
    populateRenderer(view_->renderer(), helixScene());
    vtkCamera* camera = view_->renderer()->GetActiveCamera();
    QVERIFY(!view_->isParallelProjection());
    view_->setParallelProjection(true);
    QVERIFY(view_->isParallelProjection());
    const double expectedScale =
        camera->GetDistance() * std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle() / 2));
    QVERIFY(std::abs(camera->GetParallelScale() - expectedScale) < 1e-9 * expectedScale);
    // The menu action follows the state.
    const QList<QAction*> actions = view_->viewActions();
    const auto parallel = std::find_if(actions.begin(), actions.end(), [](QAction* a) { return a->isCheckable(); });
    QVERIFY(parallel != actions.end());
    QVERIFY((*parallel)->isChecked());
    (*parallel)->trigger();
    QVERIFY(!view_->isParallelProjection());
}

void TestVtkView::screenshotHasDevicePixelSize()
{
    populateRenderer(view_->renderer(), helixScene());
    QTemporaryDir directory;
    QVERIFY(directory.isValid());
    const QString path = directory.filePath(QStringLiteral("view.png"));
    QVERIFY(view_->saveScreenshot(path));
    const QImage saved(path);
    QVERIFY(!saved.isNull());
    QCOMPARE(saved.size(), kViewSize * view_->devicePixelRatioF());
    QVERIFY(!view_->saveScreenshot(directory.filePath(QStringLiteral("missing/dir/view.png"))));
}

void TestVtkView::movingToAnotherWindowKeepsRendering()
{
    // A detached tab or dock: the widget gets a new top-level window and a new context,
    // so VTK must release the old one's resources and initialise again.
    populateRenderer(view_->renderer(), helixScene());
    const QImage before = view_->grabImage();
    QMainWindow other;
    other.setCentralWidget(view_); // reparents the view out of window_
    other.show();
    QVERIFY(QTest::qWaitForWindowExposed(&other));
    const int frames = view_->renderedFrameCount();
    view_->requestRender();
    QTRY_VERIFY(view_->renderedFrameCount() > frames);
    QVERIFY(view_->isGraphicsReady());
    const QImage after = view_->grabImage();
    QCOMPARE(after.size(), before.size());
    QVERIFY2(changedFraction(before, after) < 0.01, "the same scene should render the same in the new window");
    // Hand the view back so cleanup() deletes it with its first window.
    window_->setCentralWidget(other.takeCentralWidget());
}

void TestVtkView::headlessRenderMatchesRequestedSize()
{
    QString error;
    const QImage image = renderSceneToImage(helixScene(), QSize(320, 240), &error, 2.0);
    QVERIFY2(!image.isNull(), qPrintable(error));
    QCOMPARE(image.size(), QSize(640, 480));
    QCOMPARE(image.devicePixelRatio(), 2.0);
    QVERIFY(hueFraction(image, QColor("#2ca02c").hsvHue()) > 0.004);
    // Deterministic: the same scene renders the same pixels again.
    QCOMPARE(renderSceneToImage(helixScene(), QSize(320, 240), &error, 2.0), image);
}

void TestVtkView::headlessRenderWithoutDisplayFails()
{
    const QByteArray display = qgetenv("DISPLAY");
    qunsetenv("DISPLAY");
    QString error;
    const QImage image = renderSceneToImage(helixScene(), QSize(320, 240), &error);
    qputenv("DISPLAY", display);
    QVERIFY(image.isNull());
    QVERIFY(error.contains(QStringLiteral("DISPLAY")));
    QVERIFY(renderSceneToImage(helixScene(), QSize(0, 240), &error).isNull());
    QVERIFY(!error.isEmpty());
}

int main(int argc, char** argv)
{
    // VTK needs a 3.2 core context; the default format must be set before QApplication.
    QSurfaceFormat::setDefaultFormat(VtkView::defaultFormat());
    QApplication app(argc, argv);
    TestVtkView test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_vtkview.moc"
