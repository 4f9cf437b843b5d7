// SPDX-License-Identifier: GPL-3.0-or-later
#include "SceneRenderer.h"

#include <QByteArray>
#include <QColor>
#include <QCoreApplication>
#include <QLibrary>

#include <vtkActor.h>
#include <vtkAxisActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkCoordinate.h>
#include <vtkCubeAxesActor.h>
#include <vtkImageData.h>
#include <vtkLegendBoxActor.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>

namespace {

// Free functions have no QObject::tr(); this gives them one under the SceneRenderer context.
struct SceneText
{
    Q_DECLARE_TR_FUNCTIONS(SceneRenderer)
};

using Point = std::array<double, 3>;
using Rgb = std::array<double, 3>;

// For polylines without a colour: the 2D plots' palette (Tableau 10), in the same order.
constexpr std::array<const char*, 10> kPalette{"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                               "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
constexpr Rgb kTextColor{0.12, 0.14, 0.18};
constexpr Rgb kAxisColor{0.30, 0.33, 0.40};
constexpr Rgb kGridColor{0.72, 0.75, 0.80};
constexpr Rgb kMarkerColor{0.10, 0.10, 0.12};

// Above this many points a tube would cost millions of triangles; such polylines are
// drawn as wide lines shaded like tubes by the OpenGL backend instead.
constexpr std::size_t kMaxTubePoints = 200000;

// Like PlotView: only polylines without a (valid) colour take the next palette colour.
Rgb colorOf(const std::string& hex, std::size_t* nextPaletteColor)
{
    QColor color(QString::fromStdString(hex));
    if (!color.isValid())
        color = QColor(kPalette[(*nextPaletteColor)++ % kPalette.size()]);
    return {color.redF(), color.greenF(), color.blueF()};
}

bool isFinite(const Point& p)
{
    return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

// Scene labels are often Greek (θ, ω) or Cyrillic; VTK's built-in Arial has neither,
// so prefer a system font with wide coverage when one is installed.
std::string systemFontFile(bool bold)
{
    static const std::array<std::string, 2> found = [] {
        std::array<std::string, 2> files;
        const std::array<std::pair<const char*, const char*>, 3> candidates{{
            {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
             "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf"},
            {"/usr/share/fonts/TTF/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans-Bold.ttf"},
            {"/usr/share/fonts/dejavu/DejaVuSans.ttf", "/usr/share/fonts/dejavu/DejaVuSans-Bold.ttf"},
        }};
        for (const auto& [regular, boldFile] : candidates) {
            std::error_code ec;
            if (std::filesystem::exists(regular, ec) && std::filesystem::exists(boldFile, ec)) {
                files = {regular, boldFile};
                break;
            }
        }
        return files;
    }();
    return found[bold ? 1 : 0];
}

void styleText(vtkTextProperty* text, int pointSize, bool bold = false, const Rgb& color = kTextColor)
{
    text->SetColor(color[0], color[1], color[2]);
    text->SetFontSize(pointSize);
    text->ShadowOff();
    text->ItalicOff();
    const std::string file = systemFontFile(bold);
    if (!file.empty()) {
        text->SetFontFamily(VTK_FONT_FILE);
        text->SetFontFile(file.c_str());
    } else {
        text->SetFontFamilyToArial();
        text->SetBold(bold);
    }
}

struct SceneBounds
{
    std::array<double, 6> box{1, -1, 1, -1, 1, -1}; // xmin, xmax, ymin, ymax, zmin, zmax
    bool valid = false;

    void add(const Point& p)
    {
        if (!isFinite(p))
            return;
        for (int axis = 0; axis < 3; ++axis) {
            box[2 * axis] = valid ? std::min(box[2 * axis], p[axis]) : p[axis];
            box[2 * axis + 1] = valid ? std::max(box[2 * axis + 1], p[axis]) : p[axis];
        }
        valid = true;
    }
    double diagonal() const
    {
        if (!valid)
            return 1.0;
        const double d = std::hypot(box[1] - box[0], box[3] - box[2], box[5] - box[4]);
        return d > 0 ? d : 1.0;
    }
};

// One VTK polyline cell per run of finite points; repeated points are dropped because
// vtkTubeFilter cannot orient a tube along a zero-length segment.
vtkSmartPointer<vtkPolyData> polylineData(const verstak::Polyline3D& line, std::size_t* pointCount)
{
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> cells;
    std::vector<vtkIdType> run;
    auto flush = [&] {
        if (run.size() >= 2)
            cells->InsertNextCell(static_cast<vtkIdType>(run.size()), run.data());
        run.clear();
    };
    const Point* previous = nullptr;
    for (const Point& p : line.points) {
        if (!isFinite(p)) {
            flush();
            previous = nullptr;
            continue;
        }
        if (previous && *previous == p)
            continue;
        run.push_back(points->InsertNextPoint(p.data()));
        previous = &p;
    }
    flush();
    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(points);
    data->SetLines(cells);
    *pointCount = static_cast<std::size_t>(points->GetNumberOfPoints());
    return data;
}

vtkSmartPointer<vtkActor> polylineActor(const verstak::Polyline3D& line, const Rgb& color,
                                        double sceneDiagonal, double dpiScale)
{
    std::size_t pointCount = 0;
    vtkSmartPointer<vtkPolyData> data = polylineData(line, &pointCount);
    if (data->GetNumberOfLines() == 0)
        return nullptr;

    const double width = std::max(line.width, 0.5);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    if (pointCount <= kMaxTubePoints) {
        vtkNew<vtkTubeFilter> tube;
        tube->SetInputData(data);
        // Radius relative to the scene, so a trajectory reads the same at any scale;
        // width is the Figure-style line width (2 = default).
        tube->SetRadius(sceneDiagonal * 0.0016 * width);
        tube->SetNumberOfSides(14);
        tube->SidesShareVerticesOn();
        tube->CappingOn();
        mapper->SetInputConnection(tube->GetOutputPort());
    } else {
        mapper->SetInputData(data);
        actor->GetProperty()->SetRenderLinesAsTubes(true);
        actor->GetProperty()->SetLineWidth(static_cast<float>(1.5 * width * dpiScale));
    }
    actor->SetMapper(mapper);
    vtkProperty* property = actor->GetProperty();
    property->SetColor(color[0], color[1], color[2]);
    property->SetAmbient(0.15);
    property->SetDiffuse(0.85);
    property->SetSpecular(0.35);
    property->SetSpecularPower(40);
    return actor;
}

void addMarker(vtkRenderer* renderer, const std::string& label, const Point& position,
               double sceneDiagonal, double dpiScale)
{
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(position.data());
    sphere->SetRadius(sceneDiagonal * 0.009);
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(16);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(kMarkerColor[0], kMarkerColor[1], kMarkerColor[2]);
    actor->GetProperty()->SetSpecular(0.5);
    actor->GetProperty()->SetSpecularPower(30);
    renderer->AddActor(actor);

    if (label.empty())
        return;
    // A 2D overlay anchored to the 3D point: always drawn on top, so no tube passing in
    // front can hide it, and offset so it never covers the point itself.
    vtkNew<vtkCoordinate> anchor;
    anchor->SetCoordinateSystemToWorld();
    anchor->SetValue(position[0], position[1], position[2]);
    vtkNew<vtkTextActor> text;
    text->SetInput(label.c_str());
    text->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
    text->GetPositionCoordinate()->SetReferenceCoordinate(anchor);
    const double offset = 8.0 * dpiScale;
    text->GetPositionCoordinate()->SetValue(offset, offset);
    vtkTextProperty* property = text->GetTextProperty();
    styleText(property, 11);
    property->SetJustificationToLeft();
    property->SetVerticalJustificationToBottom();
    property->SetBackgroundColor(1.0, 1.0, 1.0);
    property->SetBackgroundOpacity(0.8);
    property->FrameOn();
    property->SetFrameColor(kGridColor[0], kGridColor[1], kGridColor[2]);
    renderer->AddActor2D(text);
}

// vtkCubeAxesActor places 2D-mode axis titles a fixed number of pixels (40, 50) away
// from their axis and keeps the axis actors protected. Scale those offsets with the
// DPI, or on HiDPI screens the titles land on the tick labels.
class DpiAwareCubeAxesActor : public vtkCubeAxesActor
{
public:
    static DpiAwareCubeAxesActor* New();
    vtkTypeMacro(DpiAwareCubeAxesActor, vtkCubeAxesActor)

    void scaleTitleOffsets(double dpiScale)
    {
        for (int i = 0; i < NUMBER_OF_ALIGNED_AXIS; ++i)
            for (vtkAxisActor* axis : {XAxes[i], YAxes[i], ZAxes[i]}) {
                axis->SetVerticalOffsetXTitle2D(-40.0 * dpiScale);
                axis->SetHorizontalOffsetYTitle2D(-50.0 * dpiScale);
            }
    }
};
vtkStandardNewMacro(DpiAwareCubeAxesActor);

void addCubeAxes(vtkRenderer* renderer, const verstak::Scene3D& scene, const SceneBounds& bounds,
                 double dpiScale)
{
    std::array<double, 6> box = bounds.box;
    // A flat scene (e.g. a planar orbit) still needs a non-degenerate axis box.
    const double pad = bounds.diagonal() * 1e-3;
    for (int axis = 0; axis < 3; ++axis) {
        if (box[2 * axis + 1] - box[2 * axis] < pad) {
            box[2 * axis] -= pad;
            box[2 * axis + 1] += pad;
        }
    }
    vtkNew<DpiAwareCubeAxesActor> axes;
    axes->SetBounds(box.data());
    axes->SetCamera(renderer->GetActiveCamera());
    axes->SetXTitle(scene.axisLabels[0].c_str());
    axes->SetYTitle(scene.axisLabels[1].c_str());
    axes->SetZTitle(scene.axisLabels[2].c_str());
    axes->SetXLabelFormat("%-#.3g");
    axes->SetYLabelFormat("%-#.3g");
    axes->SetZLabelFormat("%-#.3g");
    // 2D mode draws titles and tick labels as screen-aligned FreeType text, which stays
    // crisp and readable at every zoom instead of scaling with the scene.
    axes->SetUse2DMode(1);
    axes->scaleTitleOffsets(dpiScale);
    axes->SetFlyModeToOuterEdges();
    axes->SetTickLocationToOutside();
    axes->SetGridLineLocation(vtkCubeAxesActor::VTK_GRID_LINES_FURTHEST);
    axes->DrawXGridlinesOn();
    axes->DrawYGridlinesOn();
    axes->DrawZGridlinesOn();
    axes->XAxisMinorTickVisibilityOff();
    axes->YAxisMinorTickVisibilityOff();
    axes->ZAxisMinorTickVisibilityOff();
    for (int axis = 0; axis < 3; ++axis) {
        styleText(axes->GetTitleTextProperty(axis), 13, true);
        styleText(axes->GetLabelTextProperty(axis), 11);
    }
    const auto lineWidth = static_cast<float>(1.2 * dpiScale);
    for (vtkProperty* lines : {axes->GetXAxesLinesProperty(), axes->GetYAxesLinesProperty(),
                               axes->GetZAxesLinesProperty()}) {
        lines->SetColor(kAxisColor[0], kAxisColor[1], kAxisColor[2]);
        lines->SetLineWidth(lineWidth);
    }
    for (vtkProperty* grid : {axes->GetXAxesGridlinesProperty(), axes->GetYAxesGridlinesProperty(),
                              axes->GetZAxesGridlinesProperty()}) {
        grid->SetColor(kGridColor[0], kGridColor[1], kGridColor[2]);
        grid->SetLineWidth(static_cast<float>(dpiScale));
    }
    renderer->AddActor(axes);
}

void addLegend(vtkRenderer* renderer, const std::vector<std::pair<std::string, Rgb>>& entries,
               double dpiScale)
{
    if (entries.empty())
        return;
    vtkNew<vtkLegendBoxActor> legend;
    legend->SetNumberOfEntries(static_cast<int>(entries.size()));
    constexpr double swatchWidth = 2.0;
    constexpr double swatchHeight = 1.0;
    for (std::size_t i = 0; i < entries.size(); ++i) {
        // The legend paints an entry's text in the entry colour; we want dark text and a
        // coloured swatch, so the colour rides on the swatch as cell scalars instead.
        vtkNew<vtkPoints> corners;
        // Centred on x = 0: the legend scales a symbol about its origin from the middle
        // of the symbol column, so this leaves a gap before the text.
        corners->InsertNextPoint(-swatchWidth / 2, 0.0, 0.0);
        corners->InsertNextPoint(swatchWidth / 2, 0.0, 0.0);
        corners->InsertNextPoint(swatchWidth / 2, swatchHeight, 0.0);
        corners->InsertNextPoint(-swatchWidth / 2, swatchHeight, 0.0);
        vtkNew<vtkCellArray> quad;
        const vtkIdType ids[4] = {0, 1, 2, 3};
        quad->InsertNextCell(4, ids);
        vtkNew<vtkUnsignedCharArray> rgb;
        rgb->SetNumberOfComponents(3);
        const Rgb& color = entries[i].second;
        rgb->InsertNextTuple3(color[0] * 255.0, color[1] * 255.0, color[2] * 255.0);
        vtkNew<vtkPolyData> swatch;
        swatch->SetPoints(corners);
        swatch->SetPolys(quad);
        swatch->GetCellData()->SetScalars(rgb);
        double noColor[3] = {-1.0, -1.0, -1.0};
        legend->SetEntry(static_cast<int>(i), swatch, entries[i].first.c_str(), noColor);
    }
    styleText(legend->GetEntryTextProperty(), 12);
    legend->UseBackgroundOn();
    legend->SetBackgroundColor(1.0, 1.0, 1.0);
    legend->SetBackgroundOpacity(0.8);
    legend->BorderOn();
    legend->GetProperty()->SetColor(kGridColor[0], kGridColor[1], kGridColor[2]);
    const int padding = static_cast<int>(std::lround(6 * dpiScale));
    legend->SetPadding(padding);

    // The legend fits its font to the box, so size the box in pixels for 12 pt text:
    // the widest name at the window's DPI, plus the swatch's share of the width.
    vtkNew<vtkTextProperty> measure;
    measure->ShallowCopy(legend->GetEntryTextProperty());
    const int dpi = static_cast<int>(std::lround(72.0 * dpiScale));
    double textWidth = 1.0;
    double textHeight = 1.0;
    for (const auto& entry : entries) {
        int box[4] = {0, 0, 0, 0};
        if (vtkTextRenderer::GetInstance()->GetBoundingBox(measure, entry.first, box, dpi)) {
            textWidth = std::max(textWidth, static_cast<double>(box[1] - box[0] + 1));
            textHeight = std::max(textHeight, static_cast<double>(box[3] - box[2] + 1));
        }
    }
    const double swatchShare = (swatchWidth / swatchHeight) / (swatchWidth / swatchHeight + textWidth / textHeight);
    const double width = textWidth / (1.0 - swatchShare) + 2 * padding + 2;
    const double height = 1.6 * textHeight * static_cast<double>(entries.size()) + 2 * padding;
    const double margin = 10 * dpiScale;

    // Anchor the box's top-right corner to the viewport's, whatever the viewport size.
    vtkNew<vtkCoordinate> topRight;
    topRight->SetCoordinateSystemToNormalizedViewport();
    topRight->SetValue(1.0, 1.0);
    legend->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
    legend->GetPositionCoordinate()->SetReferenceCoordinate(topRight);
    legend->GetPositionCoordinate()->SetValue(-width - margin, -height - margin);
    legend->GetPosition2Coordinate()->SetCoordinateSystemToDisplay();
    legend->GetPosition2Coordinate()->SetValue(width, height);
    renderer->AddActor2D(legend);
}

void addTitle(vtkRenderer* renderer, const std::string& title)
{
    if (title.empty())
        return;
    vtkNew<vtkTextActor> text;
    text->SetInput(title.c_str());
    styleText(text->GetTextProperty(), 15, true);
    text->GetTextProperty()->SetJustificationToLeft();
    text->GetTextProperty()->SetVerticalJustificationToTop();
    text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    text->GetPositionCoordinate()->SetValue(0.015, 0.975);
    renderer->AddActor2D(text);
}

// VTK's X render window calls abort() when it cannot open the display, so check the
// display (and that it speaks GLX) ourselves first. libX11/libGL are loaded at run
// time because VTK already depends on them and the build need not link them.
bool displayCanRender(QString* why)
{
    const QByteArray display = qgetenv("DISPLAY");
    if (display.isEmpty()) {
        *why = SceneText::tr("3D scenes need an X display to render (DISPLAY is not set); "
                             "run under xvfb-run for headless use.");
        return false;
    }
    QLibrary x11(QStringLiteral("X11"), 6);
    using OpenDisplay = void* (*)(const char*);
    using CloseDisplay = int (*)(void*);
    using QueryGlx = int (*)(void*, int*, int*);
    const auto openDisplay = reinterpret_cast<OpenDisplay>(x11.resolve("XOpenDisplay"));
    const auto closeDisplay = reinterpret_cast<CloseDisplay>(x11.resolve("XCloseDisplay"));
    if (!openDisplay || !closeDisplay)
        return true; // cannot probe; VTK links libX11 itself, so let it try
    void* connection = openDisplay(nullptr);
    if (!connection) {
        *why = SceneText::tr("Cannot connect to the X display \"%1\" to render the 3D scene.")
                   .arg(QString::fromLocal8Bit(display));
        return false;
    }
    QLibrary gl(QStringLiteral("GL"), 1);
    const auto queryGlx = reinterpret_cast<QueryGlx>(gl.resolve("glXQueryExtension"));
    int errorBase = 0;
    int eventBase = 0;
    const bool hasGlx = !queryGlx || queryGlx(connection, &errorBase, &eventBase) != 0;
    closeDisplay(connection);
    if (!hasGlx) {
        *why = SceneText::tr("The X display \"%1\" has no OpenGL (GLX) support; cannot render "
                             "the 3D scene.")
                   .arg(QString::fromLocal8Bit(display));
        return false;
    }
    return true;
}

// Collects VTK error messages from one render so they can be returned instead of printed.
void collectVtkError(vtkObject*, unsigned long, void* clientData, void* callData)
{
    auto* messages = static_cast<std::string*>(clientData);
    if (const auto* text = static_cast<const char*>(callData)) {
        if (!messages->empty())
            messages->append("\n");
        messages->append(text);
    }
}

QImage imageFromVtk(vtkImageData* image)
{
    int dims[3] = {0, 0, 0};
    image->GetDimensions(dims);
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    auto* bytes = vtkUnsignedCharArray::SafeDownCast(scalars);
    if (dims[0] <= 0 || dims[1] <= 0 || !bytes || bytes->GetNumberOfComponents() != 3)
        return {};
    QImage result(dims[0], dims[1], QImage::Format_RGB888);
    const auto rowBytes = static_cast<std::size_t>(dims[0]) * 3;
    const unsigned char* source = bytes->GetPointer(0);
    // VTK's rows run bottom-up, QImage's top-down.
    for (int row = 0; row < dims[1]; ++row)
        std::memcpy(result.scanLine(dims[1] - 1 - row), source + rowBytes * static_cast<std::size_t>(row),
                    rowBytes);
    return result.convertToFormat(QImage::Format_RGB32);
}

} // namespace

void applyDefaultSceneBackground(vtkRenderer* renderer)
{
    renderer->GradientBackgroundOn();
    renderer->SetBackground(0.97, 0.98, 0.99);  // bottom
    renderer->SetBackground2(0.74, 0.80, 0.87); // top
}

void orientCamera(vtkRenderer* renderer, const std::array<double, 3>& towardsCamera,
                  const std::array<double, 3>& viewUp)
{
    vtkCamera* camera = renderer->GetActiveCamera();
    double bounds[6];
    renderer->ComputeVisiblePropBounds(bounds);
    const bool hasBounds = bounds[0] <= bounds[1];
    const double focal[3] = {hasBounds ? 0.5 * (bounds[0] + bounds[1]) : 0.0,
                             hasBounds ? 0.5 * (bounds[2] + bounds[3]) : 0.0,
                             hasBounds ? 0.5 * (bounds[4] + bounds[5]) : 0.0};
    camera->SetFocalPoint(focal);
    camera->SetPosition(focal[0] + towardsCamera[0], focal[1] + towardsCamera[1],
                        focal[2] + towardsCamera[2]);
    camera->SetViewUp(viewUp.data());
    camera->OrthogonalizeViewUp();
    frameCamera(renderer);
}

void frameCamera(vtkRenderer* renderer)
{
    renderer->ResetCamera();
    // ResetCamera() makes the props' bounding sphere touch the top and bottom edges,
    // right under the title and the legend.
    renderer->GetActiveCamera()->Zoom(0.85);
    renderer->ResetCameraClippingRange();
}

void populateRenderer(vtkRenderer* renderer, const verstak::Scene3D& scene)
{
    renderer->RemoveAllViewProps();
    double dpiScale = 1.0;
    if (vtkRenderWindow* window = renderer->GetRenderWindow())
        dpiScale = std::max(1.0, window->GetDPI() / 72.0);

    SceneBounds bounds;
    for (const auto& line : scene.polylines)
        for (const Point& p : line.points)
            bounds.add(p);
    for (const auto& marker : scene.markers)
        bounds.add(marker.second);
    const double diagonal = bounds.diagonal();

    std::vector<std::pair<std::string, Rgb>> legendEntries;
    std::size_t nextPaletteColor = 0;
    for (const auto& line : scene.polylines) {
        const Rgb color = colorOf(line.color, &nextPaletteColor);
        if (auto actor = polylineActor(line, color, diagonal, dpiScale)) {
            renderer->AddActor(actor);
            if (!line.name.empty())
                legendEntries.emplace_back(line.name, color);
        }
    }
    for (const auto& [label, position] : scene.markers)
        if (isFinite(position))
            addMarker(renderer, label, position, diagonal, dpiScale);
    if (bounds.valid)
        addCubeAxes(renderer, scene, bounds, dpiScale);
    addLegend(renderer, legendEntries, dpiScale);
    addTitle(renderer, scene.title);

    orientCamera(renderer, kIsometricViewDirection, kSceneViewUp);
}

QImage renderSceneToImage(const verstak::Scene3D& scene, QSize size, QString* error,
                          double devicePixelRatio)
{
    QString why;
    auto fail = [&](const QString& message) {
        if (error)
            *error = message;
        return QImage();
    };
    const double ratio = devicePixelRatio > 0 ? devicePixelRatio : 1.0;
    const int width = static_cast<int>(std::lround(size.width() * ratio));
    const int height = static_cast<int>(std::lround(size.height() * ratio));
    if (width <= 0 || height <= 0)
        return fail(SceneText::tr("Cannot render a 3D scene into an empty image (%1 × %2).")
                        .arg(size.width())
                        .arg(size.height()));
    if (!displayCanRender(&why))
        return fail(why);

    vtkNew<vtkRenderWindow> window;
    std::string vtkErrors;
    vtkNew<vtkCallbackCommand> errorCollector;
    errorCollector->SetCallback(collectVtkError);
    errorCollector->SetClientData(&vtkErrors);
    window->AddObserver(vtkCommand::ErrorEvent, errorCollector);

    window->SetOffScreenRendering(1);
    window->SetMultiSamples(8);
    window->SetSize(width, height);
    window->SetDPI(static_cast<int>(std::lround(72.0 * ratio)));
    // SupportsOpenGL() builds a throw-away context to find out, so ask once per process;
    // a failed render would otherwise leave VTK drawing with no valid context.
    static bool openGLConfirmed = false;
    if (auto* openGLWindow = vtkOpenGLRenderWindow::SafeDownCast(window); openGLWindow && !openGLConfirmed) {
        if (!openGLWindow->SupportsOpenGL())
            return fail(SceneText::tr("OpenGL 3.2 is not available for rendering the 3D scene: %1")
                            .arg(QString::fromStdString(openGLWindow->GetOpenGLSupportMessage())));
        openGLConfirmed = true;
    }

    vtkNew<vtkRenderer> renderer;
    applyDefaultSceneBackground(renderer);
    window->AddRenderer(renderer);
    populateRenderer(renderer, scene);
    window->Render();

    vtkNew<vtkWindowToImageFilter> grabber;
    grabber->SetInput(window);
    grabber->SetInputBufferTypeToRGB();
    grabber->ReadFrontBufferOff();
    grabber->ShouldRerenderOff();
    grabber->Update();
    QImage image = imageFromVtk(grabber->GetOutput());
    if (image.isNull() || !vtkErrors.empty())
        return fail(SceneText::tr("VTK could not render the 3D scene: %1")
                        .arg(vtkErrors.empty() ? SceneText::tr("no image was produced")
                                               : QString::fromStdString(vtkErrors)));
    image.setDevicePixelRatio(ratio);
    return image;
}
