// GUI test of the PRS tab under Xvfb: the published standard PRS runs; the 3D view holds
// the thread surfaces as helicoid meshes (screw, five rollers, nut: tens of thousands of
// triangles each, not cylinders) and one marker per loaded contact; the heat maps carry the
// core's loads (they add up to the axial load); a section plane cuts the meshes; a bad edit
// marks the field it names; the report is a valid PDF; a long Monte Carlo shows progress
// and stops on Cancel.
#include "HeatMapView.h"
#include "PlotView.h"
#include "SceneRenderer.h"
#include "TaskRunner.h"
#include "VtkView.h"
#include "io/json.h"
#include "prs/PrsEditor.h"
#include "prs/PrsWorkspace.h"

#include <QApplication>
#include <QFile>
#include <QSignalSpy>
#include <QSpinBox>
#include <QSplitter>
#include <QSurfaceFormat>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

namespace {

verstak::Json example(const char* name)
{
    return verstak::loadJsonFile(std::string(VERSTAK_SOURCE_DIR "/resources/studies/prs/") + name);
}

/// Triangle counts of the surface actors (meshes), largest first, and the number of small
/// sphere-like actors (contact markers).
std::vector<vtkIdType> meshSizes(vtkRenderer* renderer)
{
    std::vector<vtkIdType> sizes;
    vtkActorCollection* actors = renderer->GetActors();
    actors->InitTraversal();
    while (vtkActor* actor = actors->GetNextActor())
    {
        vtkMapper* mapper = actor->GetMapper();
        if (!mapper)
            continue;
        mapper->Update();
        if (auto* data = vtkPolyData::SafeDownCast(mapper->GetInput()))
            sizes.push_back(data->GetNumberOfPolys());
    }
    std::sort(sizes.rbegin(), sizes.rend());
    return sizes;
}

} // namespace

class TestPrsWorkspace : public QObject
{
    Q_OBJECT

private slots:
    void publishedExampleRunsAndShowsTheThreads();
    void badEditMarksTheField();
    void monteCarloShowsProgressAndCancels();
};

void TestPrsWorkspace::publishedExampleRunsAndShowsTheThreads()
{
    PrsWorkspace workspace;
    workspace.resize(1500, 950);
    workspace.show();
    QVERIFY(QTest::qWaitForWindowExposed(&workspace));
    verstak::Json study = example("standard_published.json");
    study["monte_carlo"]["samples"] = 40;
    workspace.loadStudy(study, QStringLiteral("standard_published.json"));
    workspace.runStudy();
    QVERIFY(QTest::qWaitFor([&] { return workspace.hasOutput() && !workspace.taskRunner()->isRunning(); }, 300000));
    const verstak::Json& result = workspace.lastOutput().result;
    QCOMPARE(result["contact_points"].size(), std::size_t(4));

    // 3D: seven helicoid meshes (screw, 5 rollers, nut), each with thousands of triangles.
    workspace.tabs()->setCurrentIndex(0);
    QVERIFY(QTest::qWaitFor([&] { return workspace.sceneView()->renderedFrameCount() > 0; }, 30000));
    const verstak::Scene3D scene = workspace.shownScene();
    QCOMPARE(scene.meshes.size(), std::size_t(7));
    for (const auto& mesh : scene.meshes)
        QVERIFY2(mesh.triangles.size() > 20000, mesh.name.c_str());
    // A helicoid, not a cylinder: the screw's radius varies along x at a fixed angle.
    double low = 1e9, high = 0;
    for (const auto& v : scene.meshes.front().vertices)
        if (std::abs(v[2]) < 1e-9 && v[1] > 0)
        {
            low = std::min(low, v[1]);
            high = std::max(high, v[1]);
        }
    QVERIFY(high - low > 0.5); // crest 10.125 vs root 9.5 mm
    const std::vector<vtkIdType> sizes = meshSizes(workspace.sceneView()->renderer());
    QVERIFY(sizes.size() >= 7);
    QVERIFY(sizes[6] > 10000);
    // One marker per loaded contact: 5 rollers × 31 turns on the screw and on the nut.
    QCOMPARE(scene.scalarPoints.size(), std::size_t(1));
    QCOMPARE(scene.scalarPoints.front().points.size(), std::size_t(2 * 5 * 31));
    // The contact ellipses are outlines (one closed ring each), so the flank's clearance
    // colour under them stays visible.
    QVERIFY(scene.ellipsoids.empty());
    QCOMPARE(scene.polylines.size(), std::size_t(2));
    const auto& rings = scene.polylines[1].points;
    QCOMPARE(std::count_if(rings.begin(), rings.end(), [](const auto& p) { return !std::isfinite(p[0]); }),
             std::ptrdiff_t(2 * 5 * 31));
    QVERIFY(scene.scalarPoints.front().markerScale < 0.5); // small: the flank colour shows around them

    // The section in the plane of the axes cuts every mesh: fewer triangles drawn.
    const vtkIdType before = sizes[0];
    workspace.setSection(2);
    QVERIFY(QTest::qWaitFor([&] { return meshSizes(workspace.sceneView()->renderer())[0] < before; }, 30000));

    // Heat maps: 5 rollers × 31 turns, summing to the axial load on each side.
    for (const verstak::HeatMapView* map : {workspace.screwLoadMap(), workspace.nutLoadMap()})
    {
        QCOMPARE(map->data().rows.size(), 5);
        QCOMPARE(map->data().columns.size(), 31);
        double sum = 0;
        for (const double v : map->data().values)
            sum += v;
        QVERIFY(std::abs(sum - 5467.0) < 1e-6);
    }
    // The Loads page: each heat map readable (its five rows), the line plots below not
    // squeezed to a strip: they get the largest share of the height.
    workspace.tabs()->setCurrentIndex(2);
    auto* loads = qobject_cast<QSplitter*>(workspace.tabs()->currentWidget());
    QVERIFY(loads);
    QTRY_VERIFY(loads->isVisible());
    const QList<int> heights = loads->sizes();
    QCOMPARE(heights.size(), 3);
    const int total = heights[0] + heights[1] + heights[2];
    QVERIFY2(heights[0] >= 160 && heights[1] >= 160, qPrintable(QStringLiteral("%1 %2").arg(heights[0]).arg(heights[1])));
    QVERIFY2(heights[2] > 0.4 * total, qPrintable(QStringLiteral("%1 of %2").arg(heights[2]).arg(total)));
    workspace.tabs()->setCurrentIndex(0);
    QVERIFY(workspace.plot(QStringLiteral("force_displacement"))->figure().series.size() >= 4);
    QVERIFY(!workspace.plot(QStringLiteral("mc_stiffness"))->figure().series.empty());

    QTemporaryDir dir;
    const QString report = dir.filePath(QStringLiteral("report.pdf"));
    QString error;
    QVERIFY2(workspace.writeReport(report, &error), qPrintable(error));
    QFile pdf(report);
    QVERIFY(pdf.open(QIODevice::ReadOnly));
    QVERIFY(pdf.read(5) == "%PDF-");
    QVERIFY(pdf.size() > 100000);
    if (const QByteArray shot = qgetenv("VERSTAK_SCREENSHOT"); !shot.isEmpty())
    {
        // Every result tab next to the screenshot (shot_tab1.png …), to look at.
        const QString path = QString::fromLocal8Bit(shot);
        for (int tab = 1; tab < workspace.tabs()->count(); ++tab)
        {
            workspace.tabs()->setCurrentIndex(tab);
            QTest::qWait(300);
            workspace.grab().save(QString(path).replace(QStringLiteral(".png"), QStringLiteral("_tab%1.png").arg(tab)));
        }
        workspace.setSection(1);
        workspace.tabs()->setCurrentIndex(0);
        QTest::qWait(1500);
        workspace.grab().save(path);
        QFile::copy(report, QString(path).replace(QStringLiteral(".png"), QStringLiteral(".pdf")));
    }
}

void TestPrsWorkspace::badEditMarksTheField()
{
    PrsWorkspace workspace;
    workspace.show();
    workspace.loadStudy(example("standard_published.json"), QStringLiteral("standard_published.json"));
    auto* count = qobject_cast<QSpinBox*>(workspace.editor()->fieldWidget("rollers.count"));
    QVERIFY(count);
    count->setValue(12); // twelve rollers of 7.25 mm do not fit around the screw
    QVERIFY(count->styleSheet().contains(QStringLiteral("#b00020")));
    QVERIFY(count->toolTip().contains(QStringLiteral("at most 11 fit")));
    QVERIFY(workspace.validationMessage().contains(QStringLiteral("rollers.count")));
    workspace.undoStack()->undo();
    QCOMPARE(count->value(), 5);
    QVERIFY(count->styleSheet().isEmpty());
}

void TestPrsWorkspace::monteCarloShowsProgressAndCancels()
{
    PrsWorkspace workspace;
    workspace.show();
    verstak::Json study = example("standard_published.json");
    study["monte_carlo"]["samples"] = 4500; // about half a minute: it must stop on Cancel well before
    workspace.loadStudy(study, QStringLiteral("standard_published.json"));
    QSignalSpy progress(workspace.taskRunner(), &TaskRunner::progressChanged);
    QSignalSpy cancelled(workspace.taskRunner(), &TaskRunner::cancelled);
    workspace.runStudy();
    // Progress moves on within the Monte Carlo (not only at its start and end).
    QTRY_VERIFY_WITH_TIMEOUT(std::any_of(progress.cbegin(), progress.cend(),
                                         [](const QList<QVariant>& args) {
                                             const double f = args.at(0).toDouble();
                                             return f > 0.0 && f < 1.0;
                                         }),
                             60000);
    workspace.taskRunner()->cancel();
    QTRY_COMPARE_WITH_TIMEOUT(cancelled.count(), 1, 30000);
    QVERIFY(!workspace.taskRunner()->isRunning());
    QVERIFY(!workspace.hasOutput());
}

int main(int argc, char** argv)
{
    QSurfaceFormat::setDefaultFormat(VtkView::defaultFormat());
    QApplication app(argc, argv);
    TestPrsWorkspace test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_prs_workspace.moc"
