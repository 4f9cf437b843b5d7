// SPDX-License-Identifier: GPL-3.0-or-later
#include "SceneRenderer.h"

#include "CoreText.h"

#include <QByteArray>
#include <QColor>
#include <QCoreApplication>
#include <QLibrary>

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkAxisActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkClipPolyData.h>
#include <vtkCommand.h>
#include <vtkCoordinate.h>
#include <vtkCubeAxesActor.h>
#include <vtkCylinderSource.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkLegendBoxActor.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPlane.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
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

// A 2D overlay anchored to the 3D point: always drawn on top, so no tube passing in
// front can hide it, and offset so it never covers the point itself.
void addLabel(vtkRenderer* renderer, const std::string& label, const Point& position, double dpiScale)
{
    if (label.empty())
        return;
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

// A lit, solid-coloured actor for a shape (markers, glyphs, ellipsoids).
vtkActor* addShadedActor(vtkRenderer* renderer, vtkAlgorithmOutput* shape, const Rgb& color, double specular)
{
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(shape);
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(color[0], color[1], color[2]);
    actor->GetProperty()->SetSpecular(specular);
    actor->GetProperty()->SetSpecularPower(30);
    renderer->AddActor(actor);
    return actor;
}

vtkActor* addMarker(vtkRenderer* renderer, const std::string& label, const Point& position,
                    double sceneDiagonal, double dpiScale, const Rgb& color = kMarkerColor)
{
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(position.data());
    sphere->SetRadius(sceneDiagonal * 0.009);
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(16);
    vtkActor* actor = addShadedActor(renderer, sphere->GetOutputPort(), color, 0.5);
    addLabel(renderer, label, position, dpiScale);
    return actor;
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

// ---- scalar fields, ellipsoids, glyphs ----------------------------------------------

// Colour maps by name: evenly spaced stops, interpolated in RGB.
std::vector<Rgb> colorMapStops(const std::string& name)
{
    // ColorBrewer RdYlGn reversed (small = green), as the 2D heat map figures use.
    static const std::vector<const char*> greenRed{"#1a9850", "#91cf60", "#d9ef8b", "#fee08b", "#fc8d59", "#d73027"};
    static const std::vector<const char*> viridis{"#440154", "#3b528b", "#21918c", "#5ec962", "#fde725"};
    std::vector<Rgb> stops;
    for (const char* hex : name == "viridis" ? viridis : greenRed) {
        const QColor color(QString::fromLatin1(hex));
        stops.push_back({color.redF(), color.greenF(), color.blueF()});
    }
    if (name == "red-green") // small = red: e.g. clearances, where small is what matters
        std::reverse(stops.begin(), stops.end());
    return stops;
}

constexpr Rgb kNoValueColor{0.62, 0.62, 0.62};

struct ScalarRange
{
    double low = 0.0;
    double high = 1.0;
    bool valid = false;
};

ScalarRange finiteRange(const std::vector<double>& values, bool positiveOnly)
{
    ScalarRange range;
    for (const double v : values) {
        if (!std::isfinite(v) || (positiveOnly && v <= 0.0))
            continue;
        range.low = range.valid ? std::min(range.low, v) : v;
        range.high = range.valid ? std::max(range.high, v) : v;
        range.valid = true;
    }
    if (range.valid && range.high <= range.low) {
        // One value: a bar around it, so the colour bar still has a scale.
        const double pad = range.low != 0.0 ? std::abs(range.low) * 0.05 : 1.0;
        range.low = positiveOnly ? range.low / 1.1 : range.low - pad;
        range.high = positiveOnly ? range.high * 1.1 : range.high + pad;
    }
    return range;
}

vtkSmartPointer<vtkLookupTable> lookupTable(const std::string& colorMap, const ScalarRange& range, bool logScale)
{
    const std::vector<Rgb> stops = colorMapStops(colorMap);
    auto table = vtkSmartPointer<vtkLookupTable>::New();
    constexpr int entries = 256;
    table->SetNumberOfTableValues(entries);
    for (int i = 0; i < entries; ++i) {
        const double t = static_cast<double>(i) / (entries - 1) * static_cast<double>(stops.size() - 1);
        const auto k = std::min(static_cast<std::size_t>(t), stops.size() - 2);
        const double f = t - static_cast<double>(k);
        table->SetTableValue(i, stops[k][0] + f * (stops[k + 1][0] - stops[k][0]),
                             stops[k][1] + f * (stops[k + 1][1] - stops[k][1]),
                             stops[k][2] + f * (stops[k + 1][2] - stops[k][2]), 1.0);
    }
    if (logScale)
        table->SetScaleToLog10();
    table->SetRange(range.low, range.high);
    table->SetNanColor(kNoValueColor[0], kNoValueColor[1], kNoValueColor[2], 1.0);
    return table;
}

Rgb mappedColor(vtkLookupTable* table, double value)
{
    if (!std::isfinite(value))
        return kNoValueColor;
    double rgb[3];
    table->GetColor(value, rgb);
    return {rgb[0], rgb[1], rgb[2]};
}

// Colour bars are horizontal strips along the bottom edge, right to left in scene order
// (each 28 % of the view wide, so two fit next to the orientation axes in the lower-left
// corner), a fixed number of pixels high. The title is a text actor of its own above the
// labels: the scalar bar's own title collides with them in the horizontal layout.
void addColorBar(vtkRenderer* renderer, vtkLookupTable* table, const std::string& title, int slot, double dpiScale)
{
    const double right = 0.96 - 0.36 * slot;
    const double left = right - 0.28;
    const double barHeight = 42 * dpiScale;
    const double margin = 12 * dpiScale;
    auto anchor = [](double x) {
        auto c = vtkSmartPointer<vtkCoordinate>::New();
        c->SetCoordinateSystemToNormalizedViewport();
        c->SetValue(x, 0.0);
        return c;
    };
    const vtkSmartPointer<vtkCoordinate> leftAnchor = anchor(left);
    const vtkSmartPointer<vtkCoordinate> rightAnchor = anchor(right);

    vtkNew<vtkScalarBarActor> bar;
    bar->SetLookupTable(table);
    bar->SetOrientationToHorizontal();
    bar->SetNumberOfLabels(5);
    bar->SetLabelFormat("%-#.3g");
    bar->UnconstrainedFontSizeOn();
    bar->SetBarRatio(0.45);
    bar->SetTextPositionToSucceedScalarBar(); // labels above the colours
    styleText(bar->GetLabelTextProperty(), 11);
    bar->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
    bar->GetPositionCoordinate()->SetReferenceCoordinate(leftAnchor);
    bar->GetPositionCoordinate()->SetValue(0.0, margin);
    bar->GetPosition2Coordinate()->SetCoordinateSystemToDisplay();
    bar->GetPosition2Coordinate()->SetReferenceCoordinate(rightAnchor);
    bar->GetPosition2Coordinate()->SetValue(0.0, margin + barHeight);
    renderer->AddActor2D(bar);

    vtkNew<vtkTextActor> caption;
    caption->SetInput(verstak::coreText(title).toStdString().c_str());
    vtkTextProperty* text = caption->GetTextProperty();
    styleText(text, 11, true);
    text->SetJustificationToLeft();
    text->SetVerticalJustificationToBottom();
    text->SetBackgroundColor(1.0, 1.0, 1.0);
    text->SetBackgroundOpacity(0.75);
    caption->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
    caption->GetPositionCoordinate()->SetReferenceCoordinate(leftAnchor);
    caption->GetPositionCoordinate()->SetValue(0.0, margin + barHeight + 4 * dpiScale);
    renderer->AddActor2D(caption);
}

void addScalarPoints(vtkRenderer* renderer, const verstak::ScalarPoints3D& set, int barSlot, double sceneDiagonal,
                     double dpiScale, std::vector<PickableProp>* pickable)
{
    const ScalarRange range = finiteRange(set.values, false);
    vtkSmartPointer<vtkLookupTable> table = lookupTable(set.colorMap, range, false);
    for (std::size_t i = 0; i < set.points.size(); ++i) {
        if (!isFinite(set.points[i]))
            continue;
        const double value = i < set.values.size() ? set.values[i] : std::nan("");
        const std::string label = i < set.labels.size() ? set.labels[i] : std::string();
        // Smaller than plain markers: these usually sit inside ellipsoids or on other geometry.
        vtkActor* actor = addMarker(renderer, set.labelsShown ? label : std::string(), set.points[i],
                                    sceneDiagonal * 0.6 * std::clamp(set.markerScale, 0.05, 4.0), dpiScale,
                                    mappedColor(table, value));
        if (pickable)
            pickable->push_back({actor, label});
    }
    if (range.valid)
        addColorBar(renderer, table, set.title, barSlot, dpiScale);
}

void addEllipsoid(vtkRenderer* renderer, const verstak::Ellipsoid3D& ellipsoid, const Rgb& color)
{
    vtkNew<vtkSphereSource> sphere; // unit sphere, mapped onto the ellipsoid by its axes
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(40);
    sphere->SetPhiResolution(24);
    vtkNew<vtkMatrix4x4> matrix;
    for (int row = 0; row < 3; ++row) {
        for (int axis = 0; axis < 3; ++axis)
            matrix->SetElement(row, axis, ellipsoid.semiAxes[static_cast<std::size_t>(axis)][static_cast<std::size_t>(row)]);
        matrix->SetElement(row, 3, ellipsoid.center[static_cast<std::size_t>(row)]);
    }
    vtkNew<vtkTransform> transform;
    transform->SetMatrix(matrix);
    vtkNew<vtkTransformPolyDataFilter> mapped;
    mapped->SetTransform(transform);
    mapped->SetInputConnection(sphere->GetOutputPort());
    vtkActor* actor = addShadedActor(renderer, mapped->GetOutputPort(), color, 0.3);
    actor->GetProperty()->SetOpacity(std::clamp(ellipsoid.opacity, 0.05, 1.0));
}

void addScalarGrid(vtkRenderer* renderer, const verstak::ScalarGrid3D& grid, int barSlot, double dpiScale)
{
    const std::size_t nx = grid.x.size();
    const std::size_t ny = grid.y.size();
    if (nx == 0 || ny == 0 || grid.values.size() != nx * ny || !std::isfinite(grid.z))
        return;
    const ScalarRange range = finiteRange(grid.values, grid.logScale);
    if (!range.valid)
        return;
    // Cell edges half-way between nodes (and half a spacing beyond the outer nodes).
    auto edges = [](const std::vector<double>& nodes) {
        std::vector<double> e(nodes.size() + 1);
        const double first = nodes.size() > 1 ? nodes[1] - nodes[0] : 1.0;
        const double last = nodes.size() > 1 ? nodes[nodes.size() - 1] - nodes[nodes.size() - 2] : 1.0;
        e.front() = nodes.front() - first / 2;
        e.back() = nodes.back() + last / 2;
        for (std::size_t i = 1; i < nodes.size(); ++i)
            e[i] = (nodes[i - 1] + nodes[i]) / 2;
        return e;
    };
    const std::vector<double> ex = edges(grid.x);
    const std::vector<double> ey = edges(grid.y);
    vtkNew<vtkPoints> points;
    for (const double y : ey)
        for (const double x : ex)
            points->InsertNextPoint(x, y, grid.z);
    vtkNew<vtkCellArray> quads;
    vtkNew<vtkDoubleArray> scalars;
    for (std::size_t iy = 0; iy < ny; ++iy)
        for (std::size_t ix = 0; ix < nx; ++ix) {
            const double value = grid.values[iy * nx + ix];
            if (!std::isfinite(value) || (grid.logScale && value <= 0.0))
                continue;
            const auto corner = static_cast<vtkIdType>(iy * (nx + 1) + ix);
            const vtkIdType ids[4] = {corner, corner + 1, corner + static_cast<vtkIdType>(nx) + 2,
                                      corner + static_cast<vtkIdType>(nx) + 1};
            quads->InsertNextCell(4, ids);
            scalars->InsertNextValue(value);
        }
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetPolys(quads);
    data->GetCellData()->SetScalars(scalars);
    vtkSmartPointer<vtkLookupTable> table = lookupTable(grid.colorMap, range, grid.logScale);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(data);
    mapper->SetScalarModeToUseCellData();
    mapper->SetLookupTable(table);
    mapper->UseLookupTableScalarRangeOn();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->LightingOff(); // the colours are the data: no shading
    renderer->AddActor(actor);
    addColorBar(renderer, table, grid.title, barSlot, dpiScale);
}

// A triangle mesh with smooth shading (normals split at sharp edges such as thread
// crests), cut by its section planes after the normals are computed so that the cut keeps
// them; per-vertex values are coloured through the mesh's map, vertices without a value
// in the mesh's own colour.
void addMesh(vtkRenderer* renderer, const verstak::Mesh3D& mesh, const Rgb& color, int* barSlot, double dpiScale)
{
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    for (const Point& v : mesh.vertices)
        points->InsertNextPoint(v.data());
    const auto count = static_cast<int>(mesh.vertices.size());
    vtkNew<vtkCellArray> triangles;
    for (const auto& t : mesh.triangles) {
        bool usable = true;
        for (const int index : t)
            usable = usable && index >= 0 && index < count && isFinite(mesh.vertices[static_cast<std::size_t>(index)]);
        if (!usable)
            continue;
        const vtkIdType ids[3] = {t[0], t[1], t[2]};
        triangles->InsertNextCell(3, ids);
    }
    if (triangles->GetNumberOfCells() == 0)
        return;
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetPolys(triangles);
    const bool coloured = !mesh.values.empty() && mesh.values.size() == mesh.vertices.size();
    ScalarRange range = coloured ? finiteRange(mesh.values, false) : ScalarRange{};
    if (coloured && mesh.valueMax > mesh.valueMin)
        range = {mesh.valueMin, mesh.valueMax, true};
    if (coloured) {
        vtkNew<vtkDoubleArray> scalars;
        for (const double v : mesh.values)
            scalars->InsertNextValue(std::isfinite(v) ? v : std::nan(""));
        data->GetPointData()->SetScalars(scalars);
    }
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(data);
    normals->SetFeatureAngle(50.0);
    normals->SplittingOn();
    normals->ConsistencyOn();
    vtkAlgorithm* last = normals;
    std::vector<vtkSmartPointer<vtkClipPolyData>> clips;
    for (const auto& section : mesh.sections) {
        vtkNew<vtkPlane> plane;
        plane->SetOrigin(section.origin[0], section.origin[1], section.origin[2]);
        plane->SetNormal(section.normal[0], section.normal[1], section.normal[2]);
        auto clip = vtkSmartPointer<vtkClipPolyData>::New();
        clip->SetInputConnection(last->GetOutputPort());
        clip->SetClipFunction(plane);
        clips.push_back(clip);
        last = clip;
    }
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(last->GetOutputPort());
    vtkSmartPointer<vtkLookupTable> table;
    if (coloured && range.valid) {
        table = lookupTable(mesh.colorMap, range, false);
        table->SetNanColor(color[0], color[1], color[2], 1.0);
        mapper->SetLookupTable(table);
        mapper->SetScalarModeToUsePointData();
        mapper->UseLookupTableScalarRangeOn();
        mapper->InterpolateScalarsBeforeMappingOn();
        mapper->ScalarVisibilityOn();
    } else {
        mapper->ScalarVisibilityOff();
    }
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    vtkProperty* property = actor->GetProperty();
    property->SetColor(color[0], color[1], color[2]);
    property->SetOpacity(std::clamp(mesh.opacity, 0.05, 1.0));
    property->SetAmbient(0.12);
    property->SetDiffuse(0.85);
    property->SetSpecular(0.25);
    property->SetSpecularPower(30);
    renderer->AddActor(actor);
    if (table && !mesh.valueTitle.empty())
        addColorBar(renderer, table, mesh.valueTitle, (*barSlot)++, dpiScale);
}

// A surveying instrument: a head (cylinder, vertical axis) at the working point on three
// splayed legs down to the stand's feet.
vtkActor* addTripod(vtkRenderer* renderer, const verstak::Glyph3D& glyph, const Rgb& color, double sceneDiagonal,
                    double dpiScale)
{
    const double height = sceneDiagonal * 0.03;
    const Point& top = glyph.position;
    vtkNew<vtkAppendPolyData> parts;
    vtkNew<vtkCylinderSource> head;
    head->SetRadius(height * 0.16);
    head->SetHeight(height * 0.34);
    head->SetResolution(24);
    vtkNew<vtkTransform> upright; // vtkCylinderSource is along y: stand it on z, centred on the point
    upright->Translate(top[0], top[1], top[2]);
    upright->RotateX(90.0);
    vtkNew<vtkTransformPolyDataFilter> headPlaced;
    headPlaced->SetTransform(upright);
    headPlaced->SetInputConnection(head->GetOutputPort());
    parts->AddInputConnection(headPlaced->GetOutputPort());
    vtkNew<vtkPoints> legPoints;
    vtkNew<vtkCellArray> legLines;
    for (int leg = 0; leg < 3; ++leg) {
        const double angle = 2.0 * std::acos(-1.0) * leg / 3.0 + 0.5;
        const vtkIdType from = legPoints->InsertNextPoint(top[0], top[1], top[2] - height * 0.17);
        const vtkIdType to = legPoints->InsertNextPoint(top[0] + 0.45 * height * std::cos(angle),
                                                        top[1] + 0.45 * height * std::sin(angle), top[2] - height);
        const vtkIdType ids[2] = {from, to};
        legLines->InsertNextCell(2, ids);
    }
    vtkNew<vtkPolyData> legs;
    legs->SetPoints(legPoints);
    legs->SetLines(legLines);
    vtkNew<vtkTubeFilter> legTubes;
    legTubes->SetInputData(legs);
    legTubes->SetRadius(height * 0.035);
    legTubes->SetNumberOfSides(10);
    legTubes->CappingOn();
    parts->AddInputConnection(legTubes->GetOutputPort());
    vtkActor* actor = addShadedActor(renderer, parts->GetOutputPort(), color, 0.4);
    addLabel(renderer, glyph.label, top, dpiScale);
    return actor;
}

// VTK's X render window calls abort() when it cannot open the display, so check the
// display (and that it speaks GLX) ourselves first. libX11/libGL are loaded at run
// time because VTK already depends on them and the build need not link them. The
// probe's connection stays open for the life of the process: an X server resets when
// its last client disconnects, and VTK connecting during that reset failed (and
// aborted) about every second CLI run on a loaded machine.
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
    using QueryGlx = int (*)(void*, int*, int*);
    const auto openDisplay = reinterpret_cast<OpenDisplay>(x11.resolve("XOpenDisplay"));
    if (!openDisplay)
        return true; // cannot probe; VTK links libX11 itself, so let it try
    static void* connection = nullptr;
    if (!connection)
        connection = openDisplay(nullptr);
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

void populateRenderer(vtkRenderer* renderer, const verstak::Scene3D& scene, std::vector<PickableProp>* pickable)
{
    if (pickable)
        pickable->clear();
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
    for (const auto& set : scene.scalarPoints)
        for (const Point& p : set.points)
            bounds.add(p);
    for (const auto& ellipsoid : scene.ellipsoids)
        for (int sign : {-1, 1})
            for (const auto& axis : ellipsoid.semiAxes)
                bounds.add({ellipsoid.center[0] + sign * axis[0], ellipsoid.center[1] + sign * axis[1],
                            ellipsoid.center[2] + sign * axis[2]});
    for (const auto& grid : scene.grids)
        if (!grid.x.empty() && !grid.y.empty()) {
            bounds.add({grid.x.front(), grid.y.front(), grid.z});
            bounds.add({grid.x.back(), grid.y.back(), grid.z});
        }
    for (const auto& glyph : scene.glyphs)
        bounds.add(glyph.position);
    for (const auto& mesh : scene.meshes)
        for (const Point& v : mesh.vertices)
            bounds.add(v);
    const double diagonal = bounds.diagonal();

    std::vector<std::pair<std::string, Rgb>> legendEntries;
    std::size_t nextPaletteColor = 0;
    for (const auto& line : scene.polylines) {
        const Rgb color = colorOf(line.color, &nextPaletteColor);
        if (auto actor = polylineActor(line, color, diagonal, dpiScale)) {
            renderer->AddActor(actor);
            if (!line.name.empty())
                legendEntries.emplace_back(verstak::coreText(line.name).toStdString(), color);
        }
    }
    for (const auto& [label, position] : scene.markers)
        if (isFinite(position)) {
            vtkActor* actor = addMarker(renderer, label, position, diagonal, dpiScale);
            if (pickable && !label.empty())
                pickable->push_back({actor, label});
        }
    for (const auto& ellipsoid : scene.ellipsoids) {
        if (!isFinite(ellipsoid.center))
            continue;
        const Rgb color = colorOf(ellipsoid.color, &nextPaletteColor);
        addEllipsoid(renderer, ellipsoid, color);
        if (!ellipsoid.name.empty())
            legendEntries.emplace_back(verstak::coreText(ellipsoid.name).toStdString(), color);
    }
    for (const auto& glyph : scene.glyphs)
        if (isFinite(glyph.position)) {
            vtkActor* actor = addTripod(renderer, glyph, colorOf(glyph.color, &nextPaletteColor), diagonal, dpiScale);
            if (pickable && !glyph.label.empty())
                pickable->push_back({actor, glyph.label});
        }
    int colorBars = 0;
    for (const auto& set : scene.scalarPoints)
        addScalarPoints(renderer, set, colorBars++, diagonal, dpiScale, pickable);
    for (const auto& grid : scene.grids)
        addScalarGrid(renderer, grid, colorBars++, dpiScale);
    for (const auto& mesh : scene.meshes) {
        const Rgb color = colorOf(mesh.color, &nextPaletteColor);
        addMesh(renderer, mesh, color, &colorBars, dpiScale);
        if (!mesh.name.empty())
            legendEntries.emplace_back(verstak::coreText(mesh.name).toStdString(), color);
    }
    if (bounds.valid)
        addCubeAxes(renderer, scene, bounds, dpiScale);
    addLegend(renderer, legendEntries, dpiScale);
    addTitle(renderer, verstak::coreText(scene.title).toStdString());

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
