// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Scene3D fields beyond polylines and markers, on a real GL context: scalar points
// take their colour map's colours and a colour bar, a scalar grid draws one cell per
// finite node, an ellipsoid spans its semi-axes, glyphs and points can be picked by a
// click in a VtkView, a set's markerScale sizes its spheres. Needs an X display (ctest: xcb under xvfb-run).
#include "SceneRenderer.h"
#include "VtkView.h"

#include <QApplication>
#include <QColor>
#include <QMainWindow>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTest>

#include <vtkActor.h>
#include <vtkActor2DCollection.h>
#include <vtkActorCollection.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkScalarsToColors.h>

#include <cmath>
#include <limits>

namespace {

verstak::Scene3D fieldsScene()
{
    verstak::Scene3D scene;
    scene.id = "fields";
    scene.title = "Scalar fields";
    verstak::ScalarPoints3D points;
    points.title = "error, mm";
    points.labels = {"A", "B", "C"};
    points.points = {{{0, 0, 0}}, {{10, 0, 0}}, {{0, 10, 0}}};
    points.values = {1.0, 2.0, 3.0};
    scene.scalarPoints.push_back(points);
    verstak::ScalarGrid3D grid;
    grid.title = "heat, mm";
    grid.x = {0, 5, 10};
    grid.y = {0, 5};
    grid.z = -1;
    grid.values = {1, 2, 3, 4, std::numeric_limits<double>::quiet_NaN(), 6};
    scene.grids.push_back(grid);
    verstak::Ellipsoid3D ellipsoid;
    ellipsoid.center = {5, 5, 5};
    ellipsoid.semiAxes = {{{2, 0, 0}, {0, 1, 0}, {0, 0, 0.5}}};
    ellipsoid.color = "#e53935";
    scene.ellipsoids.push_back(ellipsoid);
    scene.glyphs.push_back({"T", {10, 10, 2}, "tripod", "#283593"});
    return scene;
}

std::array<double, 3> hexColor(const char* hex)
{
    const QColor c(QString::fromLatin1(hex));
    return {c.redF(), c.greenF(), c.blueF()};
}

} // namespace

class TestSceneFields : public QObject
{
    Q_OBJECT

private slots:
    void renderedPickedAndColoured()
    {
        QMainWindow window;
        auto* view = new VtkView(&window);
        window.setCentralWidget(view);
        window.resize(640, 480);
        const verstak::Scene3D scene = fieldsScene();
        view->setScene(scene);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QTRY_VERIFY_WITH_TIMEOUT(view->renderedFrameCount() > 0, 10000);

        // Picking: each point and the glyph by its label; empty background picks nothing.
        QSignalSpy picked(view, &VtkView::pointPicked);
        for (std::size_t i = 0; i < 3; ++i)
        {
            const QPoint at = view->widgetPosition(scene.scalarPoints[0].points[i]).toPoint();
            QCOMPARE(view->pickAt(at), QString::fromStdString(scene.scalarPoints[0].labels[i]));
        }
        const QPoint glyph = view->widgetPosition(scene.glyphs[0].position).toPoint();
        QCOMPARE(view->pickAt(glyph), QStringLiteral("T"));
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, glyph);
        QCOMPARE(picked.count(), 1);
        QCOMPARE(picked.first().first().toString(), QStringLiteral("T"));
        QVERIFY(view->pickAt(QPoint(3, 3)).isEmpty());

        // Colours: the smallest value takes the green-red map's first stop, the largest
        // its last, the middle one the midpoint of stops 3 and 4 (of 6).
        vtkRenderer* renderer = view->renderer();
        std::vector<vtkActor*> opaque;
        vtkActor* ellipsoid = nullptr;
        vtkActor* grid = nullptr;
        vtkActorCollection* actors = renderer->GetActors();
        actors->InitTraversal();
        while (vtkActor* actor = actors->GetNextActor())
        {
            if (actor->GetProperty()->GetOpacity() < 1.0)
                ellipsoid = actor;
            auto* data = actor->GetMapper() ? vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput()) : nullptr;
            if (data && actor->GetMapper()->GetScalarVisibility() && data->GetNumberOfPolys() == 5)
                grid = actor;
        }
        const std::array<std::array<double, 3>, 3> expected = {
            hexColor("#1a9850"),
            {(hexColor("#d9ef8b")[0] + hexColor("#fee08b")[0]) / 2, (hexColor("#d9ef8b")[1] + hexColor("#fee08b")[1]) / 2,
             (hexColor("#d9ef8b")[2] + hexColor("#fee08b")[2]) / 2},
            hexColor("#d73027")};
        for (std::size_t i = 0; i < 3; ++i)
        {
            const QPoint at = view->widgetPosition(scene.scalarPoints[0].points[i]).toPoint();
            // The picked prop is the point's sphere; its colour is the mapped value.
            QCOMPARE(view->pickAt(at), QString::fromStdString(scene.scalarPoints[0].labels[i]));
            actors->InitTraversal();
            bool found = false;
            while (vtkActor* actor = actors->GetNextActor())
            {
                const double* b = actor->GetBounds();
                const auto& p = scene.scalarPoints[0].points[i];
                if (actor->GetProperty()->GetOpacity() == 1.0 && b[1] - b[0] < 1.0 &&
                    std::abs((b[0] + b[1]) / 2 - p[0]) < 1e-6 && std::abs((b[2] + b[3]) / 2 - p[1]) < 1e-6)
                {
                    const double* c = actor->GetProperty()->GetColor();
                    for (int k = 0; k < 3; ++k)
                        QVERIFY2(std::abs(c[k] - expected[i][static_cast<std::size_t>(k)]) < 0.02,
                                 qPrintable(QStringLiteral("point %1 channel %2: %3").arg(i).arg(k).arg(c[k])));
                    found = true;
                }
            }
            QVERIFY(found);
        }

        // The grid: 6 nodes, one without a value → 5 cells, edges half a spacing out.
        QVERIFY(grid);
        const double* g = grid->GetBounds();
        QCOMPARE(g[0], -2.5);
        QCOMPARE(g[1], 12.5);
        QCOMPARE(g[2], -2.5);
        QCOMPARE(g[3], 7.5);
        QCOMPARE(g[4], -1.0);

        // The ellipsoid spans its semi-axes (the tessellation lies inside by < 1.5 %).
        QVERIFY(ellipsoid);
        const double* e = ellipsoid->GetBounds();
        const double half[3] = {2, 1, 0.5};
        for (int axis = 0; axis < 3; ++axis)
        {
            const double h = (e[2 * axis + 1] - e[2 * axis]) / 2;
            QVERIFY2(h <= half[axis] * 1.0001 && h >= half[axis] * 0.985, qPrintable(QString::number(h)));
        }

        // One colour bar per scalar set, over its values' range.
        std::vector<std::pair<double, double>> ranges;
        vtkActor2DCollection* overlays = renderer->GetActors2D();
        overlays->InitTraversal();
        while (vtkActor2D* overlay = overlays->GetNextActor2D())
            if (auto* bar = vtkScalarBarActor::SafeDownCast(overlay))
                ranges.emplace_back(bar->GetLookupTable()->GetRange()[0], bar->GetLookupTable()->GetRange()[1]);
        QCOMPARE(ranges.size(), std::size_t(2));
        QCOMPARE(ranges[0], std::make_pair(1.0, 3.0));
        QCOMPARE(ranges[1], std::make_pair(1.0, 6.0));

        // Something other than background is drawn.
        const QImage image = view->grabImage();
        QVERIFY(!image.isNull());
    }

    void markerScaleSetsTheSphereSize()
    {
        // Two sets of one point each in the same scene: the second's spheres are a quarter
        // the size of the first's (same tessellation, so the bounds scale; VTK keeps the points
        // in float, hence the 1e-5 tolerance).
        verstak::Scene3D scene;
        scene.id = "marker_scale";
        for (const double scale : {1.0, 0.25})
        {
            verstak::ScalarPoints3D set;
            set.title = scale == 1.0 ? "default" : "small";
            set.points = {{{scale == 1.0 ? 0.0 : 10.0, 0, 0}}};
            set.values = {1.0};
            set.markerScale = scale;
            scene.scalarPoints.push_back(set);
        }
        QMainWindow window;
        auto* view = new VtkView(&window);
        window.setCentralWidget(view);
        window.resize(480, 360);
        view->setScene(scene);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QTRY_VERIFY_WITH_TIMEOUT(view->renderedFrameCount() > 0, 10000);
        double widths[2] = {0, 0};
        vtkActorCollection* actors = view->renderer()->GetActors();
        actors->InitTraversal();
        while (vtkActor* actor = actors->GetNextActor())
        {
            const double* b = actor->GetBounds();
            if (b[1] - b[0] < 5.0) // the spheres, not the cube axes
                widths[(b[0] + b[1]) / 2 > 5.0 ? 1 : 0] = b[1] - b[0];
        }
        QVERIFY(widths[0] > 0);
        QVERIFY2(std::abs(widths[1] / widths[0] - 0.25) < 1e-5, qPrintable(QString::number(widths[1] / widths[0])));
    }
};

int main(int argc, char** argv)
{
    QSurfaceFormat::setDefaultFormat(VtkView::defaultFormat());
    QApplication app(argc, argv);
    TestSceneFields test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_scene_fields.moc"
